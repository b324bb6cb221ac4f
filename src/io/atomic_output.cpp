#include "io/atomic_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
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

void WriteTextOutput(const std::string& target, const std::string& text) {
  if (target == "-") {
    std::cout << text << std::flush;
    return;
  }
  AtomicFile file(target);
  {
    std::ofstream out(file.TemporaryPath(), std::ios::binary);
    out << text;
    out.close();
    if (!out) throw InputError("cannot write '" + target + "': " + std::strerror(errno));
  }
  file.Commit();
}

void CreateDirectories(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw InputError(directory.string() + ": cannot create the directory: " + error.message());
}

}  // namespace gyrophase
