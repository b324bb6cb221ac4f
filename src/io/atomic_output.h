#pragma once
// Output files appear whole or not at all: content is written to a temporary file beside the
// target (same directory, so the final rename is atomic) and renamed over it on Commit().
// An AtomicFile destroyed without Commit() removes its temporary file, so a failure anywhere
// leaves no partial output. The target "-" means standard output (text writers only).
// CreateDirectories prepares the directories that outputs go into.

#include <filesystem>
#include <string>
#include <string_view>

namespace gyrophase {

class AtomicFile {
 public:
  // Throws InputError (naming the path and the reason) when the target's directory does not
  // exist or is not writable, or the target is a directory.
  explicit AtomicFile(std::string target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  const std::string& Target() const { return target_; }
  // Where the writer puts the bytes until Commit().
  const std::string& TemporaryPath() const { return temporary_; }
  // Writes `bytes` as the whole content of the temporary file (every write and the close are
  // checked: a full disk or a file-size limit throws InputError naming the target).
  void Write(std::string_view bytes);
  // Renames the temporary file over the target. Throws InputError on failure.
  void Commit();

 private:
  std::string target_;
  std::string temporary_;
  bool committed_ = false;
};

// Writes `bytes` to `target` atomically (AtomicFile: Write, then Commit): the one way gyrophase
// writes a file whose content it holds in memory.
void WriteFileAtomically(const std::string& target, std::string_view bytes);

// Writes text to `target` atomically, or to standard output when target is "-".
void WriteTextOutput(const std::string& target, const std::string& text);

// Creates `directory` and any missing parents (nothing when it exists). Throws InputError
// naming the directory and the reason when it cannot.
void CreateDirectories(const std::filesystem::path& directory);

}  // namespace gyrophase
