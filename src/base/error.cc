#include "snookie/error.h"

namespace snookie {
namespace {

std::string format(const std::string& file, int line, int column, const std::string& key,
                   const std::string& message) {
  // Appended piecewise: gcc 12 at -O3 warns falsely on "literal" + std::string (GCC PR 105329).
  std::string s = file;
  if (line > 0) (s += ':') += std::to_string(line);
  if (line > 0 && column > 0) (s += ':') += std::to_string(column);
  s += ": ";
  if (!key.empty()) ((s += "key '") += key) += "': ";
  return s += message;
}

}  // namespace

Error::Error(std::string file, int line, int column, std::string key, std::string message)
    : std::runtime_error(format(file, line, column, key, message)),
      file_(std::move(file)),
      key_(std::move(key)),
      message_(std::move(message)),
      line_(line),
      column_(column) {}

}  // namespace snookie
