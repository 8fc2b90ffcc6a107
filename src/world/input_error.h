// Errors in user input (world, vehicle files), located by file, line, column and key.
#pragma once

#include <stdexcept>
#include <string>

namespace snookie::world {

class InputError : public std::runtime_error {
 public:
  // line and column are 1-based; 0 when unknown. key is the dotted path ("obstacles[2].radius").
  InputError(std::string file, int line, int column, std::string key, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_, key_, message_;
  int line_, column_;
};

}  // namespace snookie::world
