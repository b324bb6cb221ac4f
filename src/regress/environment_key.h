#pragma once
// The rendering environment: what decides the pixels of a render besides the scene and the
// options. Golden pixel hashes are stored per environment key, so a render in an environment
// nobody has accepted images for is reported as such instead of failing (or passing) by
// accident.
//
// Components, in this order (name: value):
//   gl_renderer        GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 128 bits)"
//   gl_version         GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
//   mesa_version       parsed from gl_version ("Mesa 22.3.6" -> "22.3.6"), "none" if absent
//   llvm_version       parsed from gl_renderer ("LLVM 15.0.6" -> "15.0.6"), "none" if absent
//   vector_width       LP_NATIVE_VECTOR_WIDTH as the renderer ran with it, "unset" if none
//   freetype_version   e.g. "2.12.1" (FreeTypeVersion())
//   fonts              SHA-256 over the lines "file name: SHA-256 of the file\n" of the font
//                      files, sorted by file name
//   rendering_version  gyrophase's rendering version (bumped when the renderer's output is
//                      meant to change)
// and, only for a manifest with vector cases (manifest.h, format = "pdf"), what decides the
// pixels of a rasterised PDF:
//   cairo_version      the Cairo that writes the PDF, e.g. "1.16.0"
//   poppler_version    the pdftoppm that rasterises it, e.g. "22.02.0" (pdf_raster.h)
// The backend (OSMesa or EGL) is not a component: on Mesa both reach the same llvmpipe, and
// the renderer string tells a different driver apart.
//
// The key is readable and names the main versions, and ends with 12 hex digits of the SHA-256
// of all components, so that any difference (a font file, a renderer string) changes it:
//   llvmpipe-llvm15.0.6-w128-mesa22.3.6-ft2.12.1-r1-0123456789ab
//   llvmpipe-llvm15.0.6-w128-mesa22.3.6-ft2.12.1-cairo1.16.0-poppler22.02.0-r1-0123456789ab
// It uses only [a-z0-9.-], so it is also a directory name.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gyrophase::regress {

// The component names, in their order.
inline constexpr const char* kEnvironmentComponentNames[] = {
    "gl_renderer",      "gl_version", "mesa_version",      "llvm_version",  "vector_width",
    "freetype_version", "fonts",      "rendering_version", "cairo_version", "poppler_version"};

// Filled by the render module from its live GL context and font set.
struct EnvironmentInputs {
  std::string gl_renderer;
  std::string gl_version;
  std::string vector_width = "unset";
  std::string freetype_version;
  std::vector<std::filesystem::path> font_files;
  int rendering_version = 0;
  // Both set for a manifest with vector cases, both empty otherwise.
  std::string cairo_version;
  std::string poppler_version;
};

struct EnvironmentComponent {
  std::string name;
  std::string value;
  friend bool operator==(const EnvironmentComponent&, const EnvironmentComponent&) = default;
};

struct Environment {
  std::string key;
  std::vector<EnvironmentComponent> components;  // in the order listed above
  friend bool operator==(const Environment&, const Environment&) = default;
};

// Hashes the font files; throws InputError naming a font file that cannot be read, or when a
// GL string is empty.
Environment DeriveEnvironment(const EnvironmentInputs& inputs);

// Components in the order above (unknown names after them, in their given order), for
// environments read back from a manifest.
std::vector<EnvironmentComponent> CanonicalOrder(std::vector<EnvironmentComponent> components);

// The key of a list of components (as DeriveEnvironment computes it), for environments read
// back from a manifest.
std::string EnvironmentKey(const std::vector<EnvironmentComponent>& components);

// The names of the components whose values differ (or that only one of them has).
std::vector<std::string> DifferingComponents(const Environment& a, const Environment& b);

// FreeType's run-time version (FT_Library_Version), e.g. "2.12.1".
std::string FreeTypeVersion();

// "Mesa 22.3.6" -> "22.3.6" in text: the token after `marker`, or "none".
std::string VersionAfter(const std::string& text, const std::string& marker);

}  // namespace gyrophase::regress
