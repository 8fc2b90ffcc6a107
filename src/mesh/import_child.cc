#include "mesh/import_child.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>

#include "mesh/fd_io.h"
#include "mesh/importer_paths.h"  // generated: where this build's snookie-mesh-import is
#include "snookie/error.h"

namespace snookie::mesh {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw Error(file, 0, 0, "", message);
}

// The stream is a sequence of records, each a one-byte tag and a 64-bit count:
//   'M' n: a mesh of at most n vertices follows (so that the reader can reserve)
//   'V' n: n vertices, 3 floats each, in the importer's single precision (converted exactly)
//   'T' n: n triangles, 3 int32 each, indices counted across meshes
//   'E' n: an error message of n bytes; the end
//   'D' 0: done
// Both ends are this process's code on this machine, so the byte order is the native one.
struct RecordHeader {
  char tag;
  std::uint64_t count;
};

bool write_record(int fd, char tag, std::uint64_t count, const void* data, std::size_t size) {
  return write_all(fd, &tag, 1) && write_all(fd, &count, sizeof count) &&
         (size == 0 || write_all(fd, data, size));
}

constexpr std::size_t kChunk = 1 << 15;  // vertices or triangles per record

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// Set by the child's new-handler when an allocation fails: whatever the importer then makes of
// it (an exception, an error string, an abort), the message says that memory ran out.
bool out_of_memory = false;
void note_out_of_memory() {
  out_of_memory = true;
  std::set_new_handler(nullptr);  // the allocation is retried once more, and throws
}

// The child's address space may grow by `extra` bytes beyond its size now. False when the
// size cannot be read.
bool limit_address_space(std::size_t extra) {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  if (!(statm >> pages)) return false;
  const std::size_t now = pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  const rlimit limit{now + extra, now + extra};
  return ::setrlimit(RLIMIT_AS, &limit) == 0;
}

constexpr const char* kProtocol = "snookie-mesh-import/1";
constexpr const char* kImporterName = "snookie-mesh-import";

bool parse_number(const char* text, std::size_t& value) {
  const char* end = text + std::strlen(text);
  const auto [at, ec] = std::from_chars(text, end, value);
  return ec == std::errc() && at == end;
}

bool is_executable_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// posix_spawn's attributes and file actions, released on every path out.
struct SpawnSetup {
  posix_spawnattr_t attr;
  posix_spawn_file_actions_t actions;
  SpawnSetup() {
    posix_spawnattr_init(&attr);
    posix_spawn_file_actions_init(&actions);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

// Starts `program` with `args` and the pipe's write end as its standard output, every signal
// at its default and none blocked; the child's pid, or the error number.
pid_t spawn_importer(const std::string& program, const std::vector<std::string>& args, int write_fd,
                     int& error) {
  SpawnSetup setup;
  sigset_t all, none;
  sigfillset(&all);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&setup.attr, &all);
  posix_spawnattr_setsigmask(&setup.attr, &none);
  posix_spawnattr_setflags(&setup.attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  // dup2 clears close-on-exec on the copy; the pipe's own ends close at the exec.
  posix_spawn_file_actions_adddup2(&setup.actions, write_fd, STDOUT_FILENO);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  error = ::posix_spawn(&pid, program.c_str(), &setup.actions, &setup.attr, argv.data(), environ);
  return error == 0 ? pid : -1;
}

// The child and our end of its pipe; the child is killed and reaped if the parent leaves early
// (an exception while reading), so that no zombie is left behind.
class Child {
 public:
  Child(pid_t pid, int fd) : pid_(pid), fd_(fd) {}
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    close_pipe();
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      (void)wait();
    }
  }
  int fd() const { return fd_; }
  void kill() {
    if (pid_ > 0) ::kill(pid_, SIGKILL);
  }
  void close_pipe() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  // The child's wait status, once; -1 if it cannot be had (SIGCHLD ignored, say).
  int wait() {
    int status = 0;
    pid_t r;
    do {
      r = ::waitpid(pid_, &status, 0);
    } while (r < 0 && errno == EINTR);
    pid_ = -1;
    return r < 0 ? -1 : status;
  }

 private:
  pid_t pid_;
  int fd_;
};

// The pipe's two ends, close-on-exec, its write end above the standard three descriptors so
// that a spawn's dup2 onto the child's standard output always makes a copy.
std::array<int, 2> open_pipe_impl(const std::string& file) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    fail(file, fmt::format("cannot start the mesh importer: pipe: {}", std::strerror(errno)));
  }
  if (fds[1] <= STDERR_FILENO) {
    const int moved = ::fcntl(fds[1], F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
    const int err = errno;
    ::close(fds[1]);
    if (moved < 0) {
      ::close(fds[0]);
      fail(file, fmt::format("cannot start the mesh importer: fcntl: {}", std::strerror(err)));
    }
    fds[1] = moved;
  }
  // A larger pipe means fewer switches between the two processes for a large mesh (Linux;
  // the default 64 KiB works too).
#ifdef F_SETPIPE_SZ
  (void)::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);
#endif
  return {fds[0], fds[1]};
}

// Reads the mesh the child `pid` streams into `read_fd`.
TriangleMesh receive(const std::string& file, const MeshLimits& limits, pid_t pid, int read_fd) {
  Child child(pid, read_fd);

  // Every read waits at most until the import's deadline; a child that has not sent the whole
  // mesh by then is killed.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(limits.import_timeout));
  bool timed_out = false;
  auto read = [&](void* data, std::size_t size) {
    const ReadStatus r = read_all_before(child.fd(), data, size, deadline);
    timed_out = r == ReadStatus::kTimedOut;
    return r == ReadStatus::kDone;
  };
  TriangleMesh mesh;
  std::vector<float> buffer;
  RecordHeader h{};
  bool done = false;
  std::string error;
  while (!done && read(&h.tag, 1) && read(&h.count, sizeof h.count)) {
    switch (h.tag) {
      case 'M':
        // A reservation only, never more than the limit allows.
        mesh.vertices.reserve(mesh.vertices.size() +
                              std::min<std::uint64_t>(h.count, 3 * limits.max_triangles));
        continue;
      case 'V': {
        if (h.count > (1U << 20) || mesh.vertices.size() + h.count > 3 * limits.max_triangles)
          break;
        buffer.resize(3 * h.count);
        if (!read(buffer.data(), buffer.size() * sizeof(float))) break;
        for (std::size_t i = 0; i < buffer.size(); i += 3)
          mesh.vertices.emplace_back(buffer[i], buffer[i + 1], buffer[i + 2]);
        continue;
      }
      case 'T': {
        if (h.count > (1U << 20) || mesh.triangles.size() + h.count > limits.max_triangles) break;
        const std::size_t at = mesh.triangles.size();
        mesh.triangles.resize(at + h.count);  // std::array<int, 3> is three packed ints
        if (!read(mesh.triangles.data() + at, h.count * sizeof(mesh.triangles[0]))) break;
        continue;
      }
      case 'E':
        if (h.count > (1U << 16)) break;
        error.resize(h.count);
        if (!read(error.data(), error.size())) break;
        fail(file, error);
      case 'D':
        done = true;
        continue;
      default:
        break;
    }
    break;  // a record that makes no sense: treated like the child's end
  }
  if (timed_out) {
    child.kill();
    fail(file, fmt::format("the mesh importer (assimp) did not finish the file within {:g} s; "
                           "expected a file it can read (a malformed file can make it loop)",
                           limits.import_timeout));
  }
  child.close_pipe();
  const int status = child.wait();
  if (done) return mesh;
  if (status >= 0 && WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbrev = ::sigabbrev_np(sig);  // glibc: "ABRT" for SIGABRT
    fail(file, fmt::format("the mesh importer (assimp) crashed on the file, killed by signal {} "
                           "(SIG{}); expected a file it can read",
                           sig, abbrev ? abbrev : "?"));
  }
  if (status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    fail(file, fmt::format("the mesh importer (assimp) failed on the file, exit status {}; "
                           "expected a file it can read",
                           WEXITSTATUS(status)));
  }
  fail(file,
       "the mesh importer (assimp) ended without sending the mesh; expected a file it can read");
}

}  // namespace

// The child's whole life: run the importer, stream what it hands over, and leave through
// _exit, which runs no atexit handlers or static destructors (in a bare fork, the parent's).
[[noreturn]] void serve_import(int fd, const MeshLimits& limits,
                               const std::function<void(MeshStreamWriter&)>& import) {
  // A fault dies of its signal, for the parent to name: handlers installed before (in a bare
  // fork, the parent's: a crash reporter, a sanitizer's, a fuzzer's) must not run.
  for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGILL, SIGFPE}) ::signal(sig, SIG_DFL);
  const bool limited = !kSanitized && limit_address_space(limits.import_memory);
  std::set_new_handler(note_out_of_memory);
  std::string error;
  try {
    MeshStreamWriter out(fd);
    import(out);
    out.flush();
    ::_exit(write_record(fd, 'D', 0, nullptr, 0) ? 0 : 3);
  } catch (const ImportError& e) {
    error = e.what();
  } catch (const std::exception& e) {
    error = std::string("cannot read the mesh: ") + e.what();
  } catch (...) {
    error = "cannot read the mesh: the importer threw an unknown exception";
  }
  if (out_of_memory && limited) {
    error = fmt::format(
        "the mesh importer (assimp) needed more than the {} MiB it may take for a file; expected "
        "a file it can read (a malformed file can make it ask for far more memory than its mesh "
        "needs)",
        limits.import_memory >> 20);
  }
  ::_exit(write_record(fd, 'E', error.size(), error.data(), error.size()) ? 0 : 3);
}

std::vector<std::string> importer_arguments(const std::string& file, const MeshLimits& limits) {
  // fmt's shortest form of a double reads back to the same double.
  return {kProtocol, fmt::format("{}", limits.max_triangles),
          fmt::format("{}", limits.max_coordinate), fmt::format("{}", limits.import_memory), file};
}

std::optional<ImporterRequest> parse_importer_arguments(int argc, const char* const* argv) {
  if (argc != 6 || std::strcmp(argv[1], kProtocol) != 0) return std::nullopt;
  ImporterRequest r;
  char* end = nullptr;
  r.limits.max_coordinate = std::strtod(argv[3], &end);
  if (*end != '\0' || !parse_number(argv[2], r.limits.max_triangles) ||
      !parse_number(argv[4], r.limits.import_memory)) {
    return std::nullopt;
  }
  r.file = argv[5];
  return r;
}

std::vector<std::string> mesh_importer_candidates() {
  namespace fs = std::filesystem;
  std::vector<std::string> candidates;
  auto add = [&](const fs::path& dir) {
    candidates.push_back((dir / kImporterName).lexically_normal().string());
    candidates.push_back(
        (dir / ".." / "libexec" / "snookie" / kImporterName).lexically_normal().string());
  };
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) add(self.parent_path());
  // The library's own folder: an installed libsnookie.so finds the helper of its own install,
  // whatever program uses it and wherever the prefix was moved.
  Dl_info info{};
  if (::dladdr(reinterpret_cast<const void*>(&mesh_importer_candidates), &info) != 0 &&
      info.dli_fname != nullptr) {
    const fs::path library = fs::weakly_canonical(info.dli_fname, ec);
    if (!ec && library != self) {
      candidates.push_back((library.parent_path() / ".." / "libexec" / "snookie" / kImporterName)
                               .lexically_normal()
                               .string());
    }
  }
  candidates.emplace_back(kMeshImporterBuilt);
  candidates.emplace_back(kMeshImporterInstalled);
  return candidates;
}

const std::string& mesh_importer_program() {
  static const std::string program = [] {
    if (const char* chosen = std::getenv("SNOOKIE_MESH_IMPORTER"); chosen && *chosen)
      return std::string(chosen);
    for (const std::string& c : mesh_importer_candidates()) {
      if (is_executable_file(c)) return c;
    }
    return std::string();
  }();
  return program;
}

std::string missing_importer_message() {
  std::string where;
  for (const std::string& c : mesh_importer_candidates()) where += (where.empty() ? "" : ", ") + c;
  return "cannot read the mesh: the mesh importer snookie-mesh-import was not found (looked for " +
         where + "); expected it installed beside snookie, or named by SNOOKIE_MESH_IMPORTER";
}

MeshStreamWriter::MeshStreamWriter(int fd) : fd_(fd) {
  verts_.reserve(3 * kChunk);
  tris_.reserve(3 * kChunk);
}

void MeshStreamWriter::begin_mesh(std::size_t vertices) {
  flush();
  send('M', vertices, nullptr, 0);
}

void MeshStreamWriter::vertex(float x, float y, float z) {
  if (!tris_.empty()) flush();
  verts_.insert(verts_.end(), {x, y, z});
  ++vertices_;
  if (verts_.size() >= 3 * kChunk) flush();
}

void MeshStreamWriter::triangle(const std::array<int, 3>& t) {
  if (!verts_.empty()) flush();
  tris_.insert(tris_.end(), t.begin(), t.end());
  ++triangles_;
  if (tris_.size() >= 3 * kChunk) flush();
}

void MeshStreamWriter::flush() {
  if (!verts_.empty()) send('V', verts_.size() / 3, verts_.data(), verts_.size() * sizeof(float));
  if (!tris_.empty())
    send('T', tris_.size() / 3, tris_.data(), tris_.size() * sizeof(std::int32_t));
  verts_.clear();
  tris_.clear();
}

void MeshStreamWriter::send(char tag, std::uint64_t count, const void* data, std::size_t size) {
  // The parent stopped reading (it threw, or was interrupted): nothing left to do.
  if (!write_record(fd_, tag, count, data, size)) ::_exit(3);
}

std::array<int, 2> open_import_pipe(const std::string& file) { return open_pipe_impl(file); }

TriangleMesh receive_import(const std::string& file, const MeshLimits& limits, int pid,
                            int read_fd) {
  return receive(file, limits, static_cast<pid_t>(pid), read_fd);
}

TriangleMesh import_in_program(const std::string& file, const MeshLimits& limits,
                               const std::string& program, const std::vector<std::string>& args) {
  const auto fds = open_import_pipe(file);
  int err = 0;
  const pid_t pid = spawn_importer(program, args, fds[1], err);
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    fail(file,
         fmt::format(
             "cannot start the mesh importer {}: {}; expected the snookie-mesh-import program "
             "of this build (the environment variable SNOOKIE_MESH_IMPORTER names it, if set)",
             program, std::strerror(err)));
  }
  return receive(file, limits, pid, fds[0]);
}

bool import_memory_is_limited() { return !kSanitized; }

}  // namespace snookie::mesh
