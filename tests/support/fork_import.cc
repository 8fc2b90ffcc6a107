#include "tests/support/fork_import.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "snookie/error.h"

namespace snookie::mesh {

TriangleMesh import_in_child(const std::string& file, const MeshLimits& limits,
                             const std::function<void(MeshStreamWriter&)>& import) {
  const auto fds = open_import_pipe(file);
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error(file, 0, 0, "", std::string("fork: ") + std::strerror(err));
  }
  if (pid == 0) {
    ::close(fds[0]);
    serve_import(fds[1], limits, import);
  }
  ::close(fds[1]);
  return receive_import(file, limits, pid, fds[0]);
}

}  // namespace snookie::mesh
