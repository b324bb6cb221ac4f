#include "regress/manifest.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/atomic_output.h"
#include "io/contained_path.h"
#include "io/input_file.h"
#include "io/toml_literal.h"
#include "io/toml_reader.h"
#include "model/error.h"
#include "regress/perceptual_hash.h"
#include "regress/pixel_hash.h"

namespace gyrophase::regress {
namespace {

// ---- Reading ------------------------------------------------------------------------------

using Table = io::TomlTable;

bool IsCaseName(std::string_view name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

template <std::size_t N>
std::string ListOf(const std::string_view (&names)[N]) {
  std::string list;
  for (auto name : names) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

std::string KindList() { return ListOf(kCaseKinds); }
std::string FormatList() { return ListOf(kCaseFormats); }

constexpr const char* kInsideFolder =
    "a path inside the manifest's folder tree (no absolute path, no '..' or symbolic link that "
    "leads out)";

// Throws (naming the key's line) when `relative` resolves outside `folder`.
void RequireInside(const Table& t, const std::string& key, const std::filesystem::path& folder,
                   const std::string& relative) {
  if (!ContainedPath(folder, folder, relative))
    t.Fail(key, "leads outside the manifest's folder " + folder.string(), kInsideFolder);
}

Baseline ParseBaseline(const Table& t, const std::filesystem::path& folder) {
  t.CheckKeys({"environment", "pixel_hashes", "perceptual_hash", "golden"});
  Baseline b;
  b.environment = t.RequiredString("environment", "an environment key (gyrophase check prints it)");
  const std::string allowed = "a non-empty array of pixel hashes (64 lower-case hex digits)";
  const auto hashes = t.Find("pixel_hashes");
  if (!hashes) t.Fail("pixel_hashes", "missing", allowed);
  const std::vector<io::TomlValue> elements = hashes->Elements();
  if (elements.empty()) t.Fail("pixel_hashes", "not a non-empty array", allowed);
  for (const io::TomlValue& h : elements) {
    const auto hash = h.String();
    if (!hash || !IsPixelHash(*hash))
      t.Fail("pixel_hashes", "element " + h.Shown() + " is not a pixel hash", allowed);
    b.pixel_hashes.push_back(*hash);
  }
  if (auto p = t.String("perceptual_hash", "64 lower-case hex digits")) {
    try {
      ParseDctHash(*p, "perceptual_hash");
    } catch (const InputError&) {
      t.Fail("perceptual_hash", "not a perceptual hash", "64 lower-case hex digits");
    }
    b.perceptual_hash = *p;
  }
  b.golden = t.String("golden", "a PNG path relative to the manifest");
  if (b.golden) RequireInside(t, "golden", folder, *b.golden);
  return b;
}

OptionValue ParseOption(const Table& t, const io::TomlEntry& option) {
  const io::TomlValue& v = option.value;
  if (auto b = v.Boolean()) return *b;
  if (auto i = v.Integer()) return *i;
  if (v.IsFloat()) return *v.Number();
  if (auto s = v.String()) return *s;
  t.Fail(option.key, "not a scalar", "a string, an integer, a float or a boolean");
}

// A tolerance table (manifest.h): both bounds required.
Tolerance ParseTolerance(const Table& parent, std::string_view key) {
  const auto t =
      parent.Subtable(key, "a table { max_fraction_over_threshold, max_perceptual_distance }");
  t->CheckKeys({"max_fraction_over_threshold", "max_perceptual_distance"});
  Tolerance tolerance;
  const auto fraction = t->Number(
      "max_fraction_over_threshold", [](double x) { return x >= 0.0 && x <= 1.0; },
      "a fraction of the pixels in [0, 1]");
  const auto distance = t->Integer("max_perceptual_distance", 0, 256,
                                   "an integer 0..256 (luminance DCT Hamming distance)");
  if (!fraction)
    t->Fail("max_fraction_over_threshold", "missing", "a fraction of the pixels in [0, 1]");
  if (!distance) t->Fail("max_perceptual_distance", "missing", "an integer 0..256");
  tolerance.max_fraction_over_threshold = *fraction;
  tolerance.max_perceptual_distance = static_cast<int>(*distance);
  return tolerance;
}

Case ParseCase(const Table& t, const std::filesystem::path& folder) {
  t.CheckKeys({"name", "kind", "format", "scene", "options", "tolerance", "baseline"});
  Case c;
  c.where = t.Position();
  // Also a directory and file name in reports and golden_dir: no '.', '/' or spaces.
  c.name = t.RequiredString("name", "[A-Za-z0-9_-]+");
  if (!IsCaseName(c.name)) t.Fail("name", "not a case name", "[A-Za-z0-9_-]+");
  c.kind = t.RequiredString("kind", KindList());
  if (std::find(std::begin(kCaseKinds), std::end(kCaseKinds), c.kind) == std::end(kCaseKinds))
    t.Fail("kind", "unknown case kind", KindList());
  if (auto format = t.String("format", FormatList())) {
    if (std::find(std::begin(kCaseFormats), std::end(kCaseFormats), *format) ==
        std::end(kCaseFormats))
      t.Fail("format", "unknown case format", FormatList());
    c.format = *format;
  }
  c.scene = t.String("scene", "a scene file path relative to the manifest");
  if (auto options = t.Subtable("options", "a table of option = value"))
    for (const io::TomlEntry& option : options->Entries())
      c.options.emplace(option.key, ParseOption(*options, option));
  if (t.Has("tolerance")) c.tolerance = ParseTolerance(t, "tolerance");
  for (const Table& b : t.ArrayOfTables("baseline", "[[case.baseline]] sections")) {
    Baseline parsed = ParseBaseline(b, folder);
    if (c.FindBaseline(parsed.environment) != nullptr)
      b.Fail("environment", "a second baseline for this environment",
             "one [[case.baseline]] per environment");
    c.baselines.push_back(std::move(parsed));
  }
  return c;
}

std::vector<Environment> ParseEnvironments(const Table& root) {
  std::vector<Environment> environments;
  const auto all = root.Subtable("environments", "[environments.\"KEY\"] sections");
  if (!all) return environments;
  for (const io::TomlEntry& entry : all->Entries()) {
    const Table t = *all->Subtable(entry.key, "a table of component = \"value\"");
    Environment e;
    e.key = entry.key;
    for (const io::TomlEntry& component : t.Entries()) {
      const auto value = component.value.String();
      if (!value) t.Fail(component.key, "expected a string", "component = \"value\"");
      e.components.push_back({component.key, *value});
    }
    e.components = CanonicalOrder(std::move(e.components));
    environments.push_back(std::move(e));
  }
  return environments;
}

// ---- Writing ------------------------------------------------------------------------------

using io::TomlKey;
using io::TomlString;

std::string Formatted(const OptionValue& value) {
  struct {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      if (std::isnan(d)) return "nan";
      if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
      char buffer[64];
      const auto end = std::to_chars(buffer, buffer + sizeof buffer, d).ptr;
      std::string text(buffer, end);
      if (text.find_first_of(".e") == std::string::npos) text += ".0";
      return text;
    }
    std::string operator()(const std::string& s) const { return TomlString(s); }
  } visitor;
  return std::visit(visitor, value);
}

}  // namespace

const Baseline* Case::FindBaseline(const std::string& environment_key) const {
  for (const Baseline& b : baselines)
    if (b.environment == environment_key) return &b;
  return nullptr;
}

Baseline* Case::FindBaseline(const std::string& environment_key) {
  for (Baseline& b : baselines)
    if (b.environment == environment_key) return &b;
  return nullptr;
}

std::filesystem::path Manifest::Folder() const {
  std::error_code ec;
  std::filesystem::path real =
      std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec);
  if (ec) real = std::filesystem::absolute(path).lexically_normal();
  return real.parent_path();
}

std::filesystem::path Manifest::Resolve(const std::string& relative) const {
  return (Folder() / relative).lexically_normal();
}

std::filesystem::path Manifest::ResolveInside(const std::string& relative,
                                              const std::string& key) const {
  const std::filesystem::path folder = Folder();
  if (auto inside = ContainedPath(folder, folder, relative)) return *inside;
  throw InputError(path.string() + ": " + key + " = " + TomlString(relative) +
                   ": leads outside the manifest's folder " + folder.string() +
                   "; allowed: " + kInsideFolder);
}

std::filesystem::path Manifest::ResolveScene(const Case& c) const {
  const std::filesystem::path folder = Folder(), tree = RepositoryRoot(folder);
  const std::size_t index = static_cast<std::size_t>(&c - cases.data());
  if (auto inside = ContainedPath(tree, folder, c.scene.value_or("")); inside) return *inside;
  throw InputError(c.where + ": case[" + std::to_string(index) +
                   "].scene = " + TomlString(c.scene.value_or("")) +
                   ": leads outside the manifest's tree " + tree.string() +
                   "; allowed: a scene file inside it (the nearest folder above the manifest "
                   "that holds .git, else the manifest's folder)");
}

const Environment* Manifest::FindEnvironment(const std::string& key) const {
  for (const Environment& e : environments)
    if (e.key == key) return &e;
  return nullptr;
}

bool Manifest::HasVectorCases() const {
  return std::any_of(cases.begin(), cases.end(), [](const Case& c) { return c.format != "png"; });
}

Manifest ParseManifest(std::string_view text, const std::filesystem::path& path) {
  const io::TomlDocument document(
      text, {.file = path.string(),
             .naming = io::KeyNaming::kDotted,
             .document = "a TOML golden-set manifest (see src/regress/manifest.h)"});
  const Table root = document.Root();
  root.CheckKeys({"version", "golden_dir", "threshold", "tolerance", "environments", "case"});
  Manifest m;
  m.path = path;
  const auto version = root.Find("version");
  if (!version || version->Integer() != kManifestVersion)
    root.Fail("version", version ? "unsupported manifest version" : "missing",
              std::to_string(kManifestVersion));
  m.golden_dir = root.String("golden_dir", "a directory relative to the manifest");
  if (m.golden_dir) RequireInside(root, "golden_dir", m.Folder(), *m.golden_dir);
  if (auto threshold = root.Integer("threshold", 0, 254, "an integer 0..254 (levels of 255)"))
    m.threshold = static_cast<int>(*threshold);
  if (root.Has("tolerance")) m.tolerance = ParseTolerance(root, "tolerance");
  m.environments = ParseEnvironments(root);
  for (const Table& t : root.ArrayOfTables("case", "[[case]] sections")) {
    Case c = ParseCase(t, m.Folder());
    for (const Case& earlier : m.cases)
      if (earlier.name == c.name)
        t.Fail("name", "a second case of this name (the first is at " + earlier.where + ")",
               "unique case names");
    m.cases.push_back(std::move(c));
  }
  return m;
}

Manifest ReadManifest(const std::filesystem::path& path) {
  std::string text =
      ReadInputFile(path, "the manifest (a TOML golden-set manifest file)", kMaxManifestFileBytes);
  Manifest m = ParseManifest(text, path);
  m.source_text = std::move(text);
  return m;
}

std::string FormattedTolerance(const Tolerance& t) {
  return "{ max_fraction_over_threshold = " +
         Formatted(OptionValue{t.max_fraction_over_threshold}) +
         ", max_perceptual_distance = " + std::to_string(t.max_perceptual_distance) + " }";
}

std::string FormatEnvironment(const Environment& e) {
  std::string out = "[environments." + TomlString(e.key) + "]\n";
  for (const auto& c : e.components) out += TomlKey(c.name) + " = " + TomlString(c.value) + "\n";
  return out;
}

std::string FormatBaseline(const Baseline& b) {
  std::string out =
      "[[case.baseline]]\nenvironment = " + TomlString(b.environment) + "\npixel_hashes = [\n";
  for (const auto& h : b.pixel_hashes) out += "  " + TomlString(h) + ",\n";
  out += "]\n";
  if (!b.perceptual_hash.empty())
    out += "perceptual_hash = " + TomlString(b.perceptual_hash) + "\n";
  if (b.golden) out += "golden = " + TomlString(*b.golden) + "\n";
  return out;
}

std::string FormatManifest(const Manifest& m) {
  std::ostringstream out;
  out << "# gyrophase golden set. `gyrophase check FILE` renders every case and compares its\n"
         "# pixel hash with the ones accepted for the current rendering environment;\n"
         "# `gyrophase check FILE --update` rewrites them in place (comments are kept).\n";
  out << "version = " << kManifestVersion << "\n";
  if (m.golden_dir) out << "golden_dir = " << TomlString(*m.golden_dir) << "\n";
  if (m.threshold != kDefaultDifferenceThreshold) out << "threshold = " << m.threshold << "\n";
  if (m.tolerance) out << "tolerance = " << FormattedTolerance(*m.tolerance) << "\n";
  std::vector<const Environment*> environments;
  for (const Environment& e : m.environments) environments.push_back(&e);
  std::sort(environments.begin(), environments.end(),
            [](const auto* a, const auto* b) { return a->key < b->key; });
  for (const Environment* e : environments) out << "\n" << FormatEnvironment(*e);
  for (const Case& c : m.cases) {
    out << "\n[[case]]\nname = " << TomlString(c.name) << "\nkind = " << TomlString(c.kind) << "\n";
    if (c.format != "png") out << "format = " << TomlString(c.format) << "\n";
    if (c.scene) out << "scene = " << TomlString(*c.scene) << "\n";
    if (!c.options.empty()) {
      out << "options = {";
      bool first = true;
      for (const auto& [key, value] : c.options) {
        out << (first ? " " : ", ") << TomlKey(key) << " = " << Formatted(value);
        first = false;
      }
      out << " }\n";
    }
    if (c.tolerance) out << "tolerance = " << FormattedTolerance(*c.tolerance) << "\n";
    for (const Baseline& b : c.baselines) out << "\n" << FormatBaseline(b);
  }
  return out.str();
}

void WriteManifest(const Manifest& manifest) {
  WriteTextOutput(manifest.path.string(), FormatManifest(manifest));
}

void WriteUpdatedManifest(const Manifest& manifest, const std::string& environment_key) {
  if (manifest.source_text) {
    const std::string edited = EditManifest(*manifest.source_text, manifest, environment_key);
    // The line editor keeps comments and order; it is checked: the edited text must read back
    // as the updated manifest, else the manifest is written whole (FormatManifest).
    const Manifest back = ParseManifest(edited, manifest.path);
    bool same =
        back.environments == manifest.environments && back.cases.size() == manifest.cases.size();
    for (std::size_t i = 0; same && i < back.cases.size(); ++i) {
      const auto& a = back.cases[i].baselines;
      const auto& b = manifest.cases[i].baselines;
      same = a.size() == b.size();
      for (std::size_t k = 0; same && k < a.size(); ++k)
        same = a[k].environment == b[k].environment && a[k].pixel_hashes == b[k].pixel_hashes &&
               a[k].perceptual_hash == b[k].perceptual_hash && a[k].golden == b[k].golden;
    }
    if (same) {
      WriteTextOutput(manifest.path.string(), edited);
      return;
    }
  }
  WriteManifest(manifest);
}

}  // namespace gyrophase::regress
