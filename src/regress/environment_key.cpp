#include "regress/environment_key.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "io/sha256.h"
#include "model/error.h"

namespace gyrophase::regress {
namespace {

constexpr std::size_t kKeyHashDigits = 12;  // 48 bits: collisions among a few keys are moot

const EnvironmentComponent* Find(const Environment& environment, const std::string& name) {
  for (const auto& c : environment.components)
    if (c.name == name) return &c;
  return nullptr;
}

std::string Value(const std::vector<EnvironmentComponent>& components, const std::string& name) {
  for (const auto& c : components)
    if (c.name == name) return c.value;
  return "none";
}

// Lower case, [a-z0-9.] kept, anything else dropped.
std::string Slug(const std::string& text) {
  std::string out;
  for (unsigned char ch : text) {
    const char lower = static_cast<char>(std::tolower(ch));
    if ((lower >= 'a' && lower <= 'z') || (lower >= '0' && lower <= '9') || lower == '.')
      out += lower;
  }
  return out.empty() ? "unknown" : out;
}

std::string FontDigest(std::vector<std::filesystem::path> files) {
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return a.filename() < b.filename(); });
  io::Sha256 sha;
  for (const auto& file : files)
    sha.Update(file.filename().string() + ": " + io::Sha256OfFile(file) + "\n");
  return sha.Finish();
}

// "-cairo1.16.0-poppler22.02.0" for an environment with vector components, "" otherwise.
std::string VectorPart(const std::vector<EnvironmentComponent>& components) {
  const bool vector = std::any_of(components.begin(), components.end(), [](const auto& c) {
    return c.name == "cairo_version" || c.name == "poppler_version";
  });
  if (!vector) return "";
  return "-cairo" + Slug(Value(components, "cairo_version")) + "-poppler" +
         Slug(Value(components, "poppler_version"));
}

}  // namespace

std::string VersionAfter(const std::string& text, const std::string& marker) {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos) return "none";
  std::size_t begin = at + marker.size();
  while (begin < text.size() && text[begin] == ' ') ++begin;
  std::size_t end = begin;
  while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) ||
                               text[end] == '.' || text[end] == '-' || text[end] == '_'))
    ++end;
  return end > begin ? text.substr(begin, end - begin) : "none";
}

std::vector<EnvironmentComponent> CanonicalOrder(std::vector<EnvironmentComponent> components) {
  auto rank = [](const EnvironmentComponent& c) {
    const auto* begin = std::begin(kEnvironmentComponentNames);
    const auto* end = std::end(kEnvironmentComponentNames);
    return std::find_if(begin, end, [&](const char* name) { return c.name == name; }) - begin;
  };
  std::stable_sort(components.begin(), components.end(),
                   [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  return components;
}

std::string EnvironmentKey(const std::vector<EnvironmentComponent>& components) {
  io::Sha256 sha;
  for (const auto& c : components) sha.Update(c.name + "=" + c.value + "\n");
  const std::string digest = sha.Finish();
  const std::string renderer = Value(components, "gl_renderer");
  const std::string first_word = renderer.substr(0, renderer.find_first_of(" ("));
  return Slug(first_word) + "-llvm" + Slug(Value(components, "llvm_version")) + "-w" +
         Slug(Value(components, "vector_width")) + "-mesa" +
         Slug(Value(components, "mesa_version")) + "-ft" +
         Slug(Value(components, "freetype_version")) + VectorPart(components) + "-r" +
         Slug(Value(components, "rendering_version")) + "-" + digest.substr(0, kKeyHashDigits);
}

Environment DeriveEnvironment(const EnvironmentInputs& in) {
  if (in.gl_renderer.empty() || in.gl_version.empty())
    throw InputError("rendering environment: GL_RENDERER = \"" + in.gl_renderer +
                     "\", GL_VERSION = \"" + in.gl_version + "\"; both must be non-empty");
  Environment e;
  e.components = {
      {"gl_renderer", in.gl_renderer},
      {"gl_version", in.gl_version},
      {"mesa_version", VersionAfter(in.gl_version, "Mesa")},
      {"llvm_version", VersionAfter(in.gl_renderer, "LLVM")},
      {"vector_width", in.vector_width.empty() ? "unset" : in.vector_width},
      {"freetype_version", in.freetype_version.empty() ? "unknown" : in.freetype_version},
      {"fonts", FontDigest(in.font_files)},
      {"rendering_version", std::to_string(in.rendering_version)},
  };
  if (in.cairo_version.empty() != in.poppler_version.empty())
    throw std::invalid_argument("EnvironmentInputs: cairo_version and poppler_version go together");
  if (!in.cairo_version.empty()) {
    e.components.push_back({"cairo_version", in.cairo_version});
    e.components.push_back({"poppler_version", in.poppler_version});
  }
  e.key = EnvironmentKey(e.components);
  return e;
}

std::vector<std::string> DifferingComponents(const Environment& a, const Environment& b) {
  std::vector<std::string> names;
  for (const auto& c : a.components) {
    const EnvironmentComponent* other = Find(b, c.name);
    if (other == nullptr || other->value != c.value) names.push_back(c.name);
  }
  for (const auto& c : b.components)
    if (Find(a, c.name) == nullptr) names.push_back(c.name);
  return names;
}

std::string FreeTypeVersion() {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FT_Init_FreeType failed");
  FT_Int major = 0, minor = 0, patch = 0;
  FT_Library_Version(library, &major, &minor, &patch);
  FT_Done_FreeType(library);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

}  // namespace gyrophase::regress
