#include "io/temporary_files.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <mutex>

namespace gyrophase {
namespace fs = std::filesystem;
namespace {

enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  bool directory = false;
  char path[PATH_MAX] = {};
};

Slot g_slots[kMaxLiveTemporaries];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Async-signal-safe: removes the entries directly inside `path` (raw getdents64), then it.
void RemoveFolderSignalSafe(const char* path) {
  for (int pass = 0; pass < 3; ++pass) {
    const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    alignas(8) char buffer[8192];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long offset = 0; offset < n;) {
        // struct linux_dirent64: ino (8), off (8), reclen (2), type (1), name.
        unsigned short reclen;
        std::memcpy(&reclen, buffer + offset + 16, sizeof reclen);
        const char* name = buffer + offset + 19;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0) ::unlinkat(fd, name, 0);
        offset += reclen;
      }
    }
    ::close(fd);
    if (::rmdir(path) == 0 || errno != ENOTEMPTY) return;
  }
}

void RemoveLiveTemporaries(int signal) {
  for (Slot& slot : g_slots) {
    if (slot.state.load() != kLive) continue;
    if (slot.directory)
      RemoveFolderSignalSafe(slot.path);
    else
      ::unlink(slot.path);
  }
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  ::sigaction(signal, &action, nullptr);
  ::raise(signal);
}

void InstallHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int signal : kSignals) {
      struct sigaction previous {};
      ::sigaction(signal, nullptr, &previous);
      if (previous.sa_handler == SIG_IGN) continue;  // e.g. nohup: keep ignoring it
      struct sigaction action {};
      action.sa_handler = RemoveLiveTemporaries;
      sigemptyset(&action.sa_mask);
      for (int s : kSignals) sigaddset(&action.sa_mask, s);
      ::sigaction(signal, &action, nullptr);
    }
  });
}

bool ProcessIsGone(const std::string& digits) {
  if (digits.empty() || digits.size() > 9 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return false;
  const long pid = std::stol(digits);
  if (pid <= 0 || pid == ::getpid()) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

void LiveTemporary::Track(const fs::path& path, bool directory) {
  Forget();
  InstallHandlers();
  const std::string text = fs::absolute(path).string();
  if (text.size() >= PATH_MAX) return;
  for (int i = 0; i < kMaxLiveTemporaries; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
    g_slots[i].directory = directory;
    g_slots[i].state.store(kLive);
    slot_ = i;
    return;
  }
}

void LiveTemporary::Forget() {
  if (slot_ >= 0) g_slots[slot_].state.store(kFree);
  slot_ = -1;
}

std::string TemporaryName(const std::string& name) {
  return "." + name + ".tmp-" + std::to_string(::getpid());
}

void SweepStaleTemporaries(const fs::path& folder, const std::string& name) {
  const std::string prefix = "." + name + ".tmp-";
  std::error_code ec;
  for (fs::directory_iterator it(folder.empty() ? fs::path(".") : folder, ec), end;
       !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    if (entry.rfind(prefix, 0) != 0 || !ProcessIsGone(entry.substr(prefix.size()))) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

}  // namespace gyrophase
