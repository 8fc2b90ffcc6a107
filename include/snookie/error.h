// The exception every API call throws for bad input: a world or vehicle file, an obstacle built
// in code, or a simulation option. what() is the message the `snookie` tool prints:
// "FILE:LINE:COLUMN: key 'KEY': what was expected".
#pragma once

#include <stdexcept>
#include <string>

namespace snookie {

class Error : public std::runtime_error {
 public:
  // line and column are 1-based, 0 when unknown; key is the dotted path ("obstacles[2].radius").
  // For input that is not a file, `file` names its source ("<options>", "<world>").
  Error(std::string file, int line, int column, std::string key, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }  // what was expected, unlocated

 private:
  std::string file_, key_, message_;
  int line_, column_;
};

}  // namespace snookie
