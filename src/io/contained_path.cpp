#include "io/contained_path.h"

#include <algorithm>

namespace gyrophase {
namespace fs = std::filesystem;
namespace {

fs::path Resolved(const fs::path& path) {
  std::error_code ec;
  fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) resolved = fs::absolute(path, ec).lexically_normal();
  return resolved;
}

}  // namespace

bool IsInside(const fs::path& root, const fs::path& path) {
  const fs::path r = Resolved(root), p = Resolved(path);
  auto ri = r.begin(), pi = p.begin();
  for (; ri != r.end(); ++ri, ++pi) {
    if (ri->empty() && std::next(ri) == r.end()) return true;  // root with a trailing '/'
    if (pi == p.end() || *ri != *pi) return false;
  }
  return true;
}

std::optional<fs::path> ContainedPath(const fs::path& root, const fs::path& base,
                                      const std::string& relative) {
  if (relative.empty() || fs::path(relative).is_absolute()) return std::nullopt;
  const fs::path resolved = Resolved(base / relative);
  if (!IsInside(root, resolved)) return std::nullopt;
  return resolved;
}

fs::path RepositoryRoot(const fs::path& folder) {
  const fs::path start = Resolved(folder);
  std::error_code ec;
  for (fs::path p = start;; p = p.parent_path()) {
    if (fs::exists(p / ".git", ec)) return p;
    if (p == p.parent_path()) break;
  }
  return start;
}

}  // namespace gyrophase
