#pragma once
// Paths that a file (a manifest) controls stay inside the folder tree they belong to.
// ContainedPath resolves `relative` against `base` with std::filesystem::weakly_canonical
// (symbolic links of the existing part are followed, "." and ".." removed) and accepts the
// result only when it lies inside weakly_canonical(root): an absolute path, "../" that climbs
// out, or a symbolic link that points out are escapes. RepositoryRoot names the tree of a
// file's folder: the nearest ancestor (the folder itself included) that holds a .git entry,
// else the folder itself.

#include <filesystem>
#include <optional>
#include <string>

namespace gyrophase {

// The resolved path, or std::nullopt when it escapes `root`.
std::optional<std::filesystem::path> ContainedPath(const std::filesystem::path& root,
                                                   const std::filesystem::path& base,
                                                   const std::string& relative);

// Whether the resolved `path` lies inside (or is) the resolved `root`.
bool IsInside(const std::filesystem::path& root, const std::filesystem::path& path);

std::filesystem::path RepositoryRoot(const std::filesystem::path& folder);

}  // namespace gyrophase
