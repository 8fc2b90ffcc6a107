#include "snookie/error.h"

#include "world/input_error.h"

namespace snookie {

// The message is formatted by world::InputError, so that it reads exactly as the tool's.
Error::Error(std::string file, int line, int column, std::string key, std::string message)
    : std::runtime_error(world::InputError(file, line, column, key, message).what()),
      file_(std::move(file)),
      key_(std::move(key)),
      message_(std::move(message)),
      line_(line),
      column_(column) {}

}  // namespace snookie
