#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "wisp/io.h"

namespace wisp {
namespace {

Error io_error(const std::string& path, const std::string& what) {
  return Error{Error::Kind::io, path, what};
}

Status write_all(int fd, std::string_view bytes, const std::string& path) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return io_error(path, fmt::format("cannot write: {}", std::strerror(errno)));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return std::nullopt;
}

// The temporary file being written, for remove_unfinished_file(), which a
// signal handler may call: it reads the name only while it is whole.
char g_pending[4096];
volatile std::sig_atomic_t g_pending_whole = 0;

void set_pending(const std::string& tmp) {
  g_pending_whole = 0;
  if (tmp.size() >= sizeof g_pending) return;
  std::memcpy(g_pending, tmp.c_str(), tmp.size() + 1);
  g_pending_whole = 1;
}

}  // namespace

void remove_unfinished_file() {
  if (g_pending_whole) ::unlink(g_pending);
}

std::string begin_file_atomic(const std::string& path) {
  std::string tmp = fmt::format("{}.tmp-{}", path, ::getpid());
  set_pending(tmp);
  return tmp;
}

Status finish_file_atomic(const std::string& tmp, const std::string& path, Status written) {
  if (!written && std::rename(tmp.c_str(), path.c_str()) != 0) {
    written = io_error(path, fmt::format("cannot rename into place: {}", std::strerror(errno)));
  }
  if (written) ::unlink(tmp.c_str());
  g_pending_whole = 0;
  return written;
}

Status write_file_atomic(const std::string& path, std::string_view bytes) {
  const std::string tmp = begin_file_atomic(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    g_pending_whole = 0;
    return io_error(path, fmt::format("cannot create: {}", std::strerror(errno)));
  }
  Status st = write_all(fd, bytes, path);
  if (!st && ::fsync(fd) != 0) st = io_error(path, fmt::format("cannot flush: {}", std::strerror(errno)));
  if (::close(fd) != 0 && !st) st = io_error(path, fmt::format("cannot close: {}", std::strerror(errno)));
  return finish_file_atomic(tmp, path, st);
}

Status append_line(const std::string& path, std::string_view line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return io_error(path, fmt::format("cannot open: {}", std::strerror(errno)));
  std::string buf(line);
  buf += '\n';
  // A write that fails part-way (a full disk) is cut back, so the file never
  // ends in half a line.
  const off_t before = ::lseek(fd, 0, SEEK_END);
  Status st = write_all(fd, buf, path);
  if (st && before >= 0 && ::ftruncate(fd, before) != 0) st->message += " (and could not cut the partial line back)";
  if (!st && ::fdatasync(fd) != 0) st = io_error(path, fmt::format("cannot flush: {}", std::strerror(errno)));
  ::close(fd);
  return st;
}

}  // namespace wisp
