#include "io/atomic_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "model/error.h"

namespace gyrophase {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxSymlinkHops = 40;

}  // namespace

fs::path ResolvedOutputPath(const std::string& target) {
  std::error_code ec;
  fs::path p = fs::absolute(target, ec);
  for (int hop = 0; hop < kMaxSymlinkHops && fs::is_symlink(fs::symlink_status(p, ec)); ++hop) {
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) break;
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  // The folder resolved too (its links followed), the name kept.
  const fs::path folder = fs::weakly_canonical(p.parent_path(), ec);
  return ec ? p.lexically_normal() : folder / p.filename();
}

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  if (target_.empty()) throw InputError("output path is empty; allowed: a file path");
  if (target_ == "-")
    throw InputError(
        "output '-': standard output is not allowed for this output; allowed: a file path "
        "(./- names a file '-')");
  real_ = ResolvedOutputPath(target_);
  struct stat st {};
  if (::stat(real_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode))
      throw InputError("output '" + target_ + "' is a directory; allowed: a file path");
    if (S_ISSOCK(st.st_mode))
      throw InputError("output '" + target_ + "' is a socket; allowed: a file path");
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      direct_ = true;  // written in place: never replaced by a regular file
      temporary_ = real_.string();
      return;
    }
  }
  const fs::path dir = real_.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError("output '" + target_ + "': directory '" + dir.string() + "' does not exist");
  if (access(dir.c_str(), W_OK) != 0)
    throw InputError("output '" + target_ + "': directory '" + dir.string() +
                     "' is not writable (" + std::strerror(errno) + ")");
  SweepStaleTemporaries(dir, real_.filename().string());
  temporary_ = (dir / TemporaryName(real_.filename().string())).string();
  live_.Track(temporary_, false);  // also when another library writes it (video_writer.h)
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !direct_) std::remove(temporary_.c_str());
}

void AtomicFile::Commit() {
  if (direct_) {
    committed_ = true;
    return;
  }
  if (std::rename(temporary_.c_str(), real_.c_str()) != 0)
    throw InputError("cannot write '" + target_ + "': " + std::strerror(errno));
  committed_ = true;
  live_.Forget();
}

void AtomicFile::Write(std::string_view bytes) {
  auto fail = [&] { throw InputError("cannot write '" + target_ + "': " + std::strerror(errno)); };
  const int flags = direct_ ? O_WRONLY | O_CLOEXEC | O_NOCTTY
                            : O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW;
  const int fd = ::open(temporary_.c_str(), flags, 0666);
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

void RequireDistinctOutputs(
    const std::vector<std::pair<std::string, std::optional<std::string>>>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [option_a, a] = outputs[i];
    if (!a || *a == "-") continue;
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      const auto& [option_b, b] = outputs[j];
      if (!b || *b == "-") continue;
      if (ResolvedOutputPath(*a) == ResolvedOutputPath(*b))
        throw InputError(option_a + " " + *a + " and " + option_b + " " + *b +
                         " name the same file; allowed: a different file for each output");
    }
  }
}

void WriteFileAtomically(const std::string& target, std::string_view bytes) {
  AtomicFile file(target);
  file.Write(bytes);
  file.Commit();
}

void WriteTextOutput(const std::string& target, const std::string& text) {
  if (target == "-") {
    // Through stdio, not std::cout: an output asked for is written even where the report stream
    // is silenced (cli/verbosity.h, --quiet).
    std::cout.flush();
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
      throw InputError("cannot write the output to standard output");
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
