#include "mesh/fd_io.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace snookie::mesh {

ReadStatus read_all_before(int fd, void* data, std::size_t size,
                           std::chrono::steady_clock::time_point deadline) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return ReadStatus::kTimedOut;
    pollfd pfd{fd, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::min<long long>(left.count(), 1 << 30)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return ReadStatus::kEnd;
    if (ready == 0) continue;  // the loop's check decides whether time is up
    const ssize_t r = ::read(fd, p, size);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return ReadStatus::kEnd;
    p += r;
    size -= static_cast<std::size_t>(r);
  }
  return ReadStatus::kDone;
}

bool read_all(int fd, void* data, std::size_t size) {
  return read_all_before(fd, data, size, std::chrono::steady_clock::time_point::max()) ==
         ReadStatus::kDone;
}

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t w = ::write(fd, p, size);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    size -= static_cast<std::size_t>(w);
  }
  return true;
}

}  // namespace snookie::mesh
