#include "io/atomic_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "model/error.h"

namespace gyrophase {
namespace fs = std::filesystem;

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  const fs::path path(target_);
  if (target_.empty()) throw InputError("output path is empty; allowed: a file path");
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError("output '" + target_ + "' is a directory; allowed: a file path");
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw InputError("output '" + target_ + "': directory '" + dir.string() + "' does not exist");
  if (access(dir.c_str(), W_OK) != 0)
    throw InputError("output '" + target_ + "': directory '" + dir.string() +
                     "' is not writable (" + std::strerror(errno) + ")");
  temporary_ =
      (dir / ("." + path.filename().string() + ".tmp-" + std::to_string(getpid()))).string();
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temporary_.c_str());
}

void AtomicFile::Commit() {
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0)
    throw InputError("cannot write '" + target_ + "': " + std::strerror(errno));
  committed_ = true;
}

void AtomicFile::Write(std::string_view bytes) {
  auto fail = [&] { throw InputError("cannot write '" + target_ + "': " + std::strerror(errno)); };
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail();
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      errno = error;
      fail();
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  if (::close(fd) != 0) fail();
}

void WriteFileAtomically(const std::string& target, std::string_view bytes) {
  AtomicFile file(target);
  file.Write(bytes);
  file.Commit();
}

void WriteTextOutput(const std::string& target, const std::string& text) {
  if (target == "-") {
    std::cout << text << std::flush;
    return;
  }
  WriteFileAtomically(target, text);
}

void CreateDirectories(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw InputError(directory.string() + ": cannot create the directory: " + error.message());
}

}  // namespace gyrophase
