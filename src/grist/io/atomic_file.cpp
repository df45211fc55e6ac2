#include "grist/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "grist/core/error.hpp"

namespace grist {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* what, int err) {
  throw Error(fmt::format("cannot write '{}': {} failed: {}", path.string(), what, std::strerror(err)));
}

// Owns a file descriptor so every early exit closes it.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  // Explicit close so its error (e.g. deferred NFS write failure) is seen.
  int release() {
    const int rc = ::close(fd);
    fd = -1;
    return rc;
  }
};

// write(2) may write less than asked or be interrupted; loop until done.
bool writeAll(int fd, std::string_view data, int& err) {
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      err = errno;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// fsync of the containing directory makes the rename durable. Some
// filesystems cannot fsync a directory (EINVAL); the data itself is already
// synced then, so that is not worth failing a run over.
void syncDirectory(const std::filesystem::path& target, const std::filesystem::path& dir) {
  Fd d{::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (d.fd < 0) fail(target, "opening directory for fsync", errno);
  if (::fsync(d.fd) != 0 && errno != EINVAL && errno != ENOTSUP) fail(target, "fsync of directory", errno);
}

}  // namespace

void writeFileAtomic(const std::filesystem::path& path, std::string_view content) {
  if (path.filename().empty()) throw Error(fmt::format("cannot write '{}': not a file name", path.string()));
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const std::filesystem::path tmp =
      dir / fmt::format(".{}.tmp.{}", path.filename().string(), static_cast<long>(::getpid()));

  // No O_EXCL: a stale temp from a crashed run with a recycled pid is ours to
  // overwrite. Only a temp this call created is removed on failure, so a
  // foreign object that happens to have the name is never deleted.
  Fd f{::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666)};
  if (f.fd < 0) {
    const int e = errno;  // capture before fmt::format can clobber it
    fail(path, fmt::format("creating temp file '{}'", tmp.string()).c_str(), e);
  }

  const auto bail = [&](const char* what, int err) {
    if (f.fd >= 0) f.release();
    ::unlink(tmp.c_str());
    fail(path, what, err);
  };

  int err = 0;
  if (!writeAll(f.fd, content, err)) bail("write", err);
  if (::fsync(f.fd) != 0) bail("fsync", errno);
  if (f.release() != 0) bail("close", errno);
  // Test hook: a crash between the write and the rename (kill -9 there).
  if (atomicWriteCrashHook()) throw Error("simulated crash before rename of " + path.string());
  if (::rename(tmp.c_str(), path.c_str()) != 0) bail("rename", errno);
  syncDirectory(path, dir);
}

void ensureDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec)) {
    if (!std::filesystem::is_directory(dir, ec))
      throw Error(fmt::format("cannot create directory '{}': it exists and is not a directory", dir.string()));
    return;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("cannot create directory '{}': {}", dir.string(), ec.message()));
}

}  // namespace grist
