#pragma once
// The one way gyrophase reads a file it is given (scene, manifest, PNG): the path is opened
// without blocking (a FIFO does not wait for a writer), checked with fstat to be a regular
// file no larger than `max_bytes`, and only then read whole. A directory, FIFO, socket or
// device, a missing or unreadable file and a file over the limit are InputErrors naming the
// file, what it was meant to be and the reason ("PATH: cannot read the scene file: it is a
// directory; allowed: a regular file"), never an empty read, a block or a bad_alloc.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace gyrophase {

// Size limits of the inputs (bytes), checked before reading.
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{1} << 20;      // 1 MiB
inline constexpr std::uintmax_t kMaxManifestFileBytes = std::uintmax_t{16} << 20;  // 16 MiB
inline constexpr std::uintmax_t kMaxPngFileBytes = std::uintmax_t{256} << 20;      // 256 MiB

// The whole content of the regular file `path`. `what` names it in messages ("the scene file").
std::string ReadInputFile(const std::filesystem::path& path, std::string_view what,
                          std::uintmax_t max_bytes);

// The whole of standard input, read until its end, at most `max_bytes` (more is an InputError
// as for a file, naming it `name`, e.g. "<stdin>: cannot read the scene (TOML): ...").
std::string ReadStandardInput(std::string_view name, std::string_view what,
                              std::uintmax_t max_bytes);

}  // namespace gyrophase
