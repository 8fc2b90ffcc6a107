// Whole reads and writes on a POSIX file descriptor, retried across partial transfers and
// signals: the mesh importer's pipe and the binary STL reader.
#pragma once

#include <chrono>
#include <cstddef>

namespace snookie::mesh {

// Reads exactly `size` bytes; false at the end of the file or stream, or on an error.
bool read_all(int fd, void* data, std::size_t size);

// The same, waiting for the data no later than `deadline`.
enum class ReadStatus { kDone, kEnd, kTimedOut };
ReadStatus read_all_before(int fd, void* data, std::size_t size,
                           std::chrono::steady_clock::time_point deadline);

// Writes all `size` bytes; false on an error.
bool write_all(int fd, const void* data, std::size_t size);

}  // namespace snookie::mesh
