#pragma once
// Output files appear whole or not at all: content is written to a temporary file beside the
// target (same directory, so the final rename is atomic) and renamed over it on Commit().
// An AtomicFile destroyed without Commit() removes its temporary file, so a failure anywhere
// leaves no partial output and the old target untouched; an interrupted run (SIGINT, SIGTERM,
// SIGHUP) removes it too, and a run sweeps the stale temporaries that killed processes left
// beside its target (io/temporary_files.h).
//
// The output goes to what the user named:
//   - a symbolic link is followed (the chain, to its last target, which may not exist yet):
//     the temporary is written beside the real target and renamed over it; the link stays;
//   - a character device or FIFO (/dev/null, a named pipe) is written directly: no
//     temporary, no rename (Commit does nothing);
//   - "-" is standard output for text writers only (WriteTextOutput); AtomicFile refuses it,
//     so a binary output named "-" is an InputError, never a file named "-" (name one ./-).
// CreateDirectories prepares the directories that outputs go into.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/temporary_files.h"

namespace gyrophase {

class AtomicFile {
 public:
  // Throws InputError (naming the path and the reason) when the target is "-" or empty, its
  // directory does not exist or is not writable, or the target is a directory or socket.
  explicit AtomicFile(std::string target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  // As given (for messages).
  const std::string& Target() const { return target_; }
  // Where the writer puts the bytes until Commit() (the device or FIFO itself when direct).
  const std::string& TemporaryPath() const { return temporary_; }
  // Writes `bytes` as the whole content of the temporary file (every write and the close are
  // checked: a full disk or a file-size limit throws InputError naming the target).
  void Write(std::string_view bytes);
  // Renames the temporary file over the (resolved) target. Throws InputError on failure.
  void Commit();

 private:
  std::string target_;
  std::filesystem::path real_;  // symbolic links followed
  std::string temporary_;
  bool direct_ = false;  // a character device or FIFO
  bool committed_ = false;
  LiveTemporary live_;
};

// Where the output `target` really goes: the last target of its chain of symbolic links,
// absolute and normalised (weakly_canonical).
std::filesystem::path ResolvedOutputPath(const std::string& target);

// Throws InputError when two of the outputs (option, path) resolve to the same file (e.g.
// `-o X.png --json X.png`, or a symbolic link to the other). Absent outputs and "-" (standard
// output, which each command restricts itself) are skipped.
void RequireDistinctOutputs(
    const std::vector<std::pair<std::string, std::optional<std::string>>>& outputs);

// Writes `bytes` to `target` atomically (AtomicFile: Write, then Commit): the one way gyrophase
// writes a file whose content it holds in memory.
void WriteFileAtomically(const std::string& target, std::string_view bytes);

// Writes text to `target` atomically, or to standard output when target is "-" (a failed
// write to standard output is an InputError too).
void WriteTextOutput(const std::string& target, const std::string& text);

// Creates `directory` and any missing parents (nothing when it exists). Throws InputError
// naming the directory and the reason when it cannot.
void CreateDirectories(const std::filesystem::path& directory);

}  // namespace gyrophase
