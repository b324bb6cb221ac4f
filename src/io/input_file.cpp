#include "io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "model/error.h"

namespace gyrophase {
namespace {

const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a directory";
  if (S_ISFIFO(mode)) return "it is a FIFO";
  if (S_ISCHR(mode)) return "it is a character device";
  if (S_ISBLK(mode)) return "it is a block device";
  if (S_ISSOCK(mode)) return "it is a socket";
  return "it is not a regular file";
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

// Appends what `fd` has left to `text`; `fail` (which throws) beyond `max_bytes` in all.
template <typename Fail>
void AppendToEnd(int fd, std::string& text, std::uintmax_t max_bytes, const Fail& fail,
                 const std::string& over_limit) {
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(std::strerror(errno));
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) fail(over_limit);
    text.append(chunk, static_cast<std::size_t>(n));
  }
}

}  // namespace

std::string ReadInputFile(const std::filesystem::path& path, std::string_view what,
                          std::uintmax_t max_bytes) {
  auto fail = [&](const std::string& reason) -> void {
    throw InputError(path.string() + ": cannot read " + std::string(what) + ": " + reason +
                     "; allowed: a regular file of at most " + std::to_string(max_bytes) +
                     " bytes");
  };
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused below).
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) fail(std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) fail(std::strerror(errno));
  if (!S_ISREG(st.st_mode)) fail(KindOf(st.st_mode));
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    fail("it has " + std::to_string(st.st_size) + " bytes, over the limit");
  // Back to blocking reads for a regular file (O_NONBLOCK has no effect on them anyway).
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(fd.get(), text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(std::strerror(errno));
    if (n == 0) break;  // the file shrank while being read
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);
  // A file that grew while being read: the bytes beyond its stat size, up to the limit.
  AppendToEnd(fd.get(), text, max_bytes, fail, "it grew over the limit");
  return text;
}

std::string ReadStandardInput(std::string_view name, std::string_view what,
                              std::uintmax_t max_bytes) {
  auto fail = [&](const std::string& reason) -> void {
    throw InputError(std::string(name) + ": cannot read " + std::string(what) + ": " + reason +
                     "; allowed: at most " + std::to_string(max_bytes) + " bytes");
  };
  std::string text;
  AppendToEnd(STDIN_FILENO, text, max_bytes, fail,
              "it has more than " + std::to_string(max_bytes) + " bytes, over the limit");
  return text;
}

}  // namespace gyrophase
