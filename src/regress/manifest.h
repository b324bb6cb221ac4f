#pragma once
// Golden-set manifests (TOML): the cases of a regression set and, per rendering environment
// (environment_key.h), the pixel hashes accepted for each case. Paths in a manifest are
// relative to the manifest's directory and confined: golden_dir and golden images to the
// manifest's folder tree, scenes to its repository tree (see Manifest::ResolveInside,
// ResolveScene); the files are read only when regular (io/input_file.h).
//
// clang-format off
//   version = 1                      # manifest format
//   golden_dir = "golden"            # optional: golden images at <golden_dir>/<env key>/<case>.png
//   threshold = 16                   # optional: difference threshold of the metrics (0..254)
//   tolerance = { max_fraction_over_threshold = 0.002, max_perceptual_distance = 8 }
//                                    # optional, and per case (which wins): an environment
//                                    # without a baseline for a case passes it when its image
//                                    # is within both bounds of the nearest environment's golden
//                                    # image (same size; fraction of the pixels over the
//                                    # threshold, 0..1; luminance DCT Hamming distance, 0..256)
//
//   [environments."llvmpipe-llvm15.0.6-w128-mesa22.3.6-ft2.12.1-r1-0123456789ab"]
//   gl_renderer = "llvmpipe (LLVM 15.0.6, 128 bits)"   # every component, as recorded
//   ...
//
//   [[case]]
//   name = "portrait-free-body"      # [A-Za-z0-9_-]+, unique
//   kind = "portrait"                # portrait | spinup | animate | demo
//   format = "pdf"                   # optional: png (the GL render, default) | pdf (the vector
//                                    # file, rasterised by poppler at the case's dpi: pdf_raster.h)
//   scene = "../assets/scenes/free_body.toml"   # optional: the built-in default scene
//   options = { style = "paper" }    # optional, kind-specific: strings, integers, floats, booleans
//   tolerance = { ... }              # optional: this case's tolerance rule (as above)
//
//   [[case.baseline]]                # one per environment
//   environment = "llvmpipe-…"
//   pixel_hashes = ["…"]             # accepted pixel hashes (pixel_hash.h), at least one
//   perceptual_hash = "…"            # luminance DCT hash of the last accepted image
//   golden = "golden/llvmpipe-…/portrait-free-body.png"   # optional
// clang-format on
//
// Bad input throws InputError: "FILE:LINE:COLUMN: KEY = VALUE: problem; allowed: …", KEY a
// dotted name such as case[0].kind; an unknown key names the nearest allowed one
// (io/toml_reader.h).
// FormatManifest writes the same schema back (keys in the order above, a fixed header
// comment; other comments are not kept). An update (`--update`) edits the manifest's text
// instead (EditManifest), keeping its comments and order.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "regress/environment_key.h"
#include "regress/image_comparison.h"

namespace gyrophase::regress {

inline constexpr int kManifestVersion = 1;
inline constexpr std::string_view kCaseKinds[] = {"portrait", "spinup", "animate", "demo"};
inline constexpr std::string_view kCaseFormats[] = {"png", "pdf"};

using OptionValue = std::variant<bool, std::int64_t, double, std::string>;

// How an environment without a baseline may pass a case (see above): both bounds hold against
// the nearest environment's golden image.
struct Tolerance {
  double max_fraction_over_threshold = 0.0;
  int max_perceptual_distance = 0;
  friend bool operator==(const Tolerance&, const Tolerance&) = default;
};

struct Baseline {
  std::string environment;                // key
  std::vector<std::string> pixel_hashes;  // accepted; at least one
  std::string perceptual_hash;            // 64 hex digits, or "" when not recorded
  std::optional<std::string> golden;      // relative to the manifest's directory
};

struct Case {
  std::string name;
  std::string kind;                  // one of kCaseKinds
  std::string format = "png";        // one of kCaseFormats
  std::optional<std::string> scene;  // as written (relative to the manifest's directory)
  std::map<std::string, OptionValue> options;
  std::optional<Tolerance> tolerance;  // the case's own rule; else the manifest's
  std::vector<Baseline> baselines;
  std::string where;  // "FILE:LINE:COLUMN" of the case, for messages

  const Baseline* FindBaseline(const std::string& environment_key) const;
  Baseline* FindBaseline(const std::string& environment_key);
};

struct Manifest {
  std::filesystem::path path;             // the manifest file
  std::optional<std::string> golden_dir;  // relative to the manifest's directory
  int threshold = kDefaultDifferenceThreshold;
  std::optional<Tolerance> tolerance;     // the default rule of the cases
  std::vector<Environment> environments;  // recorded, in key order
  std::vector<Case> cases;
  // The text the manifest was read from (ReadManifest), for an update that keeps its comments.
  std::optional<std::string> source_text;

  // The folder of the real manifest file (symbolic links followed): relative paths start here.
  std::filesystem::path Folder() const;
  // A path of the manifest resolved against Folder(), lexically (not confined).
  std::filesystem::path Resolve(const std::string& relative) const;
  // A path the manifest controls (golden_dir, golden images), resolved (io/contained_path.h)
  // and confined to Folder()'s tree; InputError naming the manifest and `key` otherwise.
  std::filesystem::path ResolveInside(const std::string& relative, const std::string& key) const;
  // The scene of `c` (a case of this manifest, with a scene), resolved and confined to the
  // manifest's repository tree (RepositoryRoot of Folder()); InputError naming the case's
  // position and key otherwise.
  std::filesystem::path ResolveScene(const Case& c) const;
  const Environment* FindEnvironment(const std::string& key) const;
  // Whether a case is a rasterised vector file (format other than png): the environment then
  // has the vector components (environment_key.h).
  bool HasVectorCases() const;
};

// `path` is used in messages and to resolve relative paths.
Manifest ParseManifest(std::string_view text, const std::filesystem::path& path);
// Throws InputError naming the file when it cannot be read.
Manifest ReadManifest(const std::filesystem::path& path);

std::string FormatManifest(const Manifest& manifest);
// Atomically replaces manifest.path with FormatManifest(manifest).
void WriteManifest(const Manifest& manifest);

// The TOML of one environment table and of one baseline, as FormatManifest writes them.
std::string FormatEnvironment(const Environment& environment);
std::string FormatBaseline(const Baseline& baseline);

// The manifest's text (`original`, as read) with the table of environment `environment_key`
// and every case's baseline for it set to those of `updated` (the manifest after the update),
// everything else — comments, blank lines, order, other environments' baselines — as it was:
// a baseline block is replaced in place (its own comments go), a new one is appended to its
// case, a new environment table follows the last one (or precedes the first case).
std::string EditManifest(const std::string& original, const Manifest& updated,
                         const std::string& environment_key);

// `gyrophase check --update`'s write: EditManifest of the text read, when that reads back as
// `manifest` (else, and for a manifest not read from a file, WriteManifest).
void WriteUpdatedManifest(const Manifest& manifest, const std::string& environment_key);

}  // namespace gyrophase::regress
