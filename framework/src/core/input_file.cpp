#include <demir/core/error.hpp>
#include <demir/core/input_file.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace demir {

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw InputError(SourceLocation{path, 0, 0}, why);
}

const char* special_kind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string read_input_file(const std::string& path, std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) refuse(path, "cannot read: no such file");
    refuse(path, std::string("cannot read: ") + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) refuse(path, "cannot read: is a directory");
  if (!S_ISREG(st.st_mode)) refuse(path, std::string("cannot read: not a regular file (") + special_kind(st.st_mode) + ")");
  // O_NONBLOCK: should the path be swapped for a FIFO after the check, open still returns at
  // once, and fstat below refuses it.
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) refuse(path, std::string("cannot read: ") + std::strerror(errno));
  if (::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode)) refuse(path, "cannot read: not a regular file");
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes)
    refuse(path, "file too large (" + std::to_string(size) + " bytes, limit " + std::to_string(max_bytes) + ")");
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) refuse(path, std::string("cannot read: ") + std::strerror(errno));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    // The file may grow while being read; the limit holds for what is read, too.
    if (text.size() > max_bytes)
      refuse(path, "file too large (more than " + std::to_string(max_bytes) + " bytes, limit " +
                       std::to_string(max_bytes) + ")");
  }
  return text;
}

}  // namespace demir
