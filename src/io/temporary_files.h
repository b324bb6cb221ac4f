#pragma once
// The temporaries of gyrophase's writers (`.NAME.tmp-PID` files beside a target, the
// `.NAME.tmp-PID/` folder of PNG frames) are removed even when the process is interrupted:
//   - a registry of live temporaries: LiveTemporary registers a path for its lifetime; the
//     first registration installs handlers for SIGINT, SIGTERM and SIGHUP that remove every
//     registered temporary (a folder with the files directly inside it) using only
//     async-signal-safe calls, then restore the default action and re-raise the signal, so
//     the process still ends as the signal says;
//   - a sweep for what a killed process (SIGKILL, a power cut) left: SweepStaleTemporaries
//     removes the entries `.NAME.tmp-PID` beside a target whose PID is no live process
//     (kill(pid, 0) fails with ESRCH). Another live process's temporaries are left alone.
// The registry holds at most kMaxLiveTemporaries paths of at most PATH_MAX bytes; beyond that
// a temporary is not registered (it is still removed by its owner on a normal failure).

#include <filesystem>
#include <string>

namespace gyrophase {

inline constexpr int kMaxLiveTemporaries = 64;

class LiveTemporary {
 public:
  LiveTemporary() = default;
  // `directory`: the temporary is a folder of files (removed with its direct content).
  LiveTemporary(const std::filesystem::path& path, bool directory) { Track(path, directory); }
  LiveTemporary(const LiveTemporary&) = delete;
  LiveTemporary& operator=(const LiveTemporary&) = delete;
  ~LiveTemporary() { Forget(); }
  // Starts tracking `path` (after Forget() of what was tracked before).
  void Track(const std::filesystem::path& path, bool directory);
  // Stops tracking the path (after it was renamed into place or removed).
  void Forget();

 private:
  int slot_ = -1;
};

// The name of this process's temporary for `name` (a file name): ".NAME.tmp-PID".
std::string TemporaryName(const std::string& name);

// Removes stale temporaries of `name` in `folder` (files or folders) left by dead processes.
void SweepStaleTemporaries(const std::filesystem::path& folder, const std::string& name);

}  // namespace gyrophase
