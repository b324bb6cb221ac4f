#include "regress/manifest.h"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/atomic_output.h"
#include "model/error.h"
#include "regress/perceptual_hash.h"
#include "regress/pixel_hash.h"

namespace gyrophase::regress {
namespace {

// ---- Reading ------------------------------------------------------------------------------

std::string Position(const std::filesystem::path& file, const toml::source_region& where) {
  return file.string() + ":" + std::to_string(where.begin.line) + ":" +
         std::to_string(where.begin.column);
}

std::string Shown(const toml::node& node) {
  std::ostringstream s;
  if (const auto* str = node.as_string())
    s << '"' << str->get() << '"';
  else if (node.is_table())
    s << "(a table)";
  else if (node.is_array())
    s << "(an array)";
  else
    node.visit([&](auto&& v) { s << v; });
  return s.str();
}

// One table of the manifest, with its dotted name for messages.
class Table {
 public:
  Table(const toml::table& table, std::string name, const std::filesystem::path& file)
      : table_(table), name_(std::move(name)), file_(file) {}

  [[noreturn]] void Fail(std::string_view key, const std::string& problem,
                         const std::string& allowed) const {
    const toml::node* node = table_.get(key);
    std::string msg = Position(file_, node ? node->source() : table_.source()) + ": " + name_ +
                      (name_.empty() ? "" : ".") + std::string(key);
    if (node) msg += " = " + Shown(*node);
    throw InputError(msg + ": " + problem + "; allowed: " + allowed);
  }

  void CheckKeys(std::initializer_list<std::string_view> allowed) const {
    for (auto&& [key, node] : table_)
      if (std::find(allowed.begin(), allowed.end(), key.str()) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(key.str(), "unknown key", list);
      }
  }

  const toml::node* Find(std::string_view key) const { return table_.get(key); }

  std::string String(std::string_view key, const std::string& allowed) const {
    const toml::node* node = Find(key);
    if (node == nullptr) Fail(key, "missing", allowed);
    if (!node->is_string()) Fail(key, "not a string", allowed);
    return node->as_string()->get();
  }
  std::optional<std::string> OptionalString(std::string_view key,
                                            const std::string& allowed) const {
    if (Find(key) == nullptr) return std::nullopt;
    return String(key, allowed);
  }
  const toml::table& Root() const { return table_; }
  const std::string& Name() const { return name_; }

 private:
  const toml::table& table_;
  std::string name_;
  const std::filesystem::path& file_;
};

bool IsCaseName(std::string_view name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::string KindList() {
  std::string list;
  for (auto kind : kCaseKinds) list += (list.empty() ? "" : ", ") + std::string(kind);
  return list;
}

const toml::array* ArrayOfTables(const Table& t, std::string_view key) {
  const toml::node* node = t.Find(key);
  if (node == nullptr) return nullptr;
  const toml::array* array = node->as_array();
  if (array == nullptr || !array->is_array_of_tables())
    t.Fail(key, "not an array of tables", "[[" + std::string(key) + "]] sections");
  return array;
}

Baseline ParseBaseline(const Table& t) {
  t.CheckKeys({"environment", "pixel_hashes", "perceptual_hash", "golden"});
  Baseline b;
  b.environment = t.String("environment", "an environment key (gyrophase check prints it)");
  const toml::node* hashes = t.Find("pixel_hashes");
  const std::string allowed = "a non-empty array of pixel hashes (64 lower-case hex digits)";
  if (hashes == nullptr) t.Fail("pixel_hashes", "missing", allowed);
  const toml::array* array = hashes->as_array();
  if (array == nullptr || array->empty()) t.Fail("pixel_hashes", "not a non-empty array", allowed);
  for (const toml::node& h : *array) {
    if (!h.is_string() || !IsPixelHash(h.as_string()->get()))
      t.Fail("pixel_hashes", "element " + Shown(h) + " is not a pixel hash", allowed);
    b.pixel_hashes.push_back(h.as_string()->get());
  }
  if (auto p = t.OptionalString("perceptual_hash", "64 lower-case hex digits")) {
    try {
      ParseDctHash(*p, "perceptual_hash");
    } catch (const InputError&) {
      t.Fail("perceptual_hash", "not a perceptual hash", "64 lower-case hex digits");
    }
    b.perceptual_hash = *p;
  }
  b.golden = t.OptionalString("golden", "a PNG path relative to the manifest");
  return b;
}

OptionValue ParseOption(const Table& t, std::string_view key, const toml::node& node) {
  if (const auto* v = node.as_boolean()) return v->get();
  if (const auto* v = node.as_integer()) return v->get();
  if (const auto* v = node.as_floating_point()) return v->get();
  if (const auto* v = node.as_string()) return v->get();
  t.Fail(key, "not a scalar", "a string, an integer, a float or a boolean");
}

Case ParseCase(const Table& t, const std::filesystem::path& file) {
  t.CheckKeys({"name", "kind", "scene", "options", "baseline"});
  Case c;
  c.where = Position(file, t.Root().source());
  // Also a directory and file name in reports and golden_dir: no '.', '/' or spaces.
  c.name = t.String("name", "[A-Za-z0-9_-]+");
  if (!IsCaseName(c.name)) t.Fail("name", "not a case name", "[A-Za-z0-9_-]+");
  c.kind = t.String("kind", KindList());
  if (std::find(std::begin(kCaseKinds), std::end(kCaseKinds), c.kind) == std::end(kCaseKinds))
    t.Fail("kind", "unknown case kind", KindList());
  c.scene = t.OptionalString("scene", "a scene file path relative to the manifest");
  if (const toml::node* options = t.Find("options")) {
    if (!options->is_table()) t.Fail("options", "not a table", "a table of option = value");
    const Table o(*options->as_table(), t.Name() + ".options", file);
    for (auto&& [key, value] : *options->as_table())
      c.options.emplace(key.str(), ParseOption(o, key.str(), value));
  }
  if (const toml::array* baselines = ArrayOfTables(t, "baseline")) {
    for (std::size_t i = 0; i < baselines->size(); ++i) {
      const Table b(*baselines->get(i)->as_table(),
                    t.Name() + ".baseline[" + std::to_string(i) + "]", file);
      Baseline parsed = ParseBaseline(b);
      if (c.FindBaseline(parsed.environment) != nullptr)
        b.Fail("environment", "a second baseline for this environment",
               "one [[case.baseline]] per environment");
      c.baselines.push_back(std::move(parsed));
    }
  }
  return c;
}

std::vector<Environment> ParseEnvironments(const Table& root, const std::filesystem::path& file) {
  std::vector<Environment> environments;
  const toml::node* node = root.Find("environments");
  if (node == nullptr) return environments;
  if (!node->is_table())
    root.Fail("environments", "not a table", "[environments.\"KEY\"] sections");
  for (auto&& [key, value] : *node->as_table()) {
    const std::string name = "environments.\"" + std::string(key.str()) + "\"";
    if (!value.is_table()) root.Fail("environments", name + " is not a table", "tables of strings");
    const Table t(*value.as_table(), name, file);
    Environment e;
    e.key = key.str();
    for (auto&& [component, v] : *value.as_table()) {
      if (!v.is_string()) t.Fail(component.str(), "not a string", "component = \"value\"");
      e.components.push_back({std::string(component.str()), v.as_string()->get()});
    }
    e.components = CanonicalOrder(std::move(e.components));
    environments.push_back(std::move(e));
  }
  return environments;
}

// ---- Writing ------------------------------------------------------------------------------

std::string Quoted(std::string_view text) {
  std::string out = "\"";
  for (unsigned char ch : text) {
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (ch < 0x20 || ch == 0x7f) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", ch);
          out += buffer;
        } else {
          out += static_cast<char>(ch);
        }
    }
  }
  return out + "\"";
}

std::string Key(std::string_view key) {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  return bare ? std::string(key) : Quoted(key);
}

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
    std::string operator()(const std::string& s) const { return Quoted(s); }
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

std::filesystem::path Manifest::Resolve(const std::string& relative) const {
  return (path.parent_path() / relative).lexically_normal();
}

const Environment* Manifest::FindEnvironment(const std::string& key) const {
  for (const Environment& e : environments)
    if (e.key == key) return &e;
  return nullptr;
}

Manifest ParseManifest(std::string_view text, const std::filesystem::path& path) {
  toml::table root_table;
  try {
    root_table = toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(Position(path, e.source()) + ": " + std::string(e.description()) +
                     "; allowed: a TOML golden-set manifest (see src/regress/manifest.h)");
  }
  const Table root(root_table, "", path);
  root.CheckKeys({"version", "golden_dir", "threshold", "environments", "case"});
  Manifest m;
  m.path = path;
  const toml::node* version = root.Find("version");
  if (version == nullptr || version->value<std::int64_t>() != kManifestVersion)
    root.Fail("version", version ? "unsupported manifest version" : "missing",
              std::to_string(kManifestVersion));
  m.golden_dir = root.OptionalString("golden_dir", "a directory relative to the manifest");
  if (const toml::node* threshold = root.Find("threshold")) {
    const auto value = threshold->value<std::int64_t>();
    if (!threshold->is_integer() || *value < 0 || *value > 254)
      root.Fail("threshold", "out of range", "an integer 0..254 (levels of 255)");
    m.threshold = static_cast<int>(*value);
  }
  m.environments = ParseEnvironments(root, path);
  if (const toml::array* cases = ArrayOfTables(root, "case")) {
    for (std::size_t i = 0; i < cases->size(); ++i) {
      const Table t(*cases->get(i)->as_table(), "case[" + std::to_string(i) + "]", path);
      Case c = ParseCase(t, path);
      for (const Case& earlier : m.cases)
        if (earlier.name == c.name)
          t.Fail("name", "a second case of this name (the first is at " + earlier.where + ")",
                 "unique case names");
      m.cases.push_back(std::move(c));
    }
  }
  return m;
}

Manifest ReadManifest(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string() +
                     ": cannot read the manifest; allowed: a TOML golden-set "
                     "manifest file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseManifest(text.str(), path);
}

std::string FormatManifest(const Manifest& m) {
  std::ostringstream out;
  out << "# gyrophase golden set. `gyrophase check FILE` renders every case and compares its\n"
         "# pixel hash with the ones accepted for the current rendering environment;\n"
         "# `gyrophase check FILE --update` rewrites them (this file is regenerated: comments\n"
         "# other than this header are not kept).\n";
  out << "version = " << kManifestVersion << "\n";
  if (m.golden_dir) out << "golden_dir = " << Quoted(*m.golden_dir) << "\n";
  if (m.threshold != kDefaultDifferenceThreshold) out << "threshold = " << m.threshold << "\n";
  std::vector<const Environment*> environments;
  for (const Environment& e : m.environments) environments.push_back(&e);
  std::sort(environments.begin(), environments.end(),
            [](const auto* a, const auto* b) { return a->key < b->key; });
  for (const Environment* e : environments) {
    out << "\n[environments." << Quoted(e->key) << "]\n";
    for (const auto& c : e->components) out << Key(c.name) << " = " << Quoted(c.value) << "\n";
  }
  for (const Case& c : m.cases) {
    out << "\n[[case]]\nname = " << Quoted(c.name) << "\nkind = " << Quoted(c.kind) << "\n";
    if (c.scene) out << "scene = " << Quoted(*c.scene) << "\n";
    if (!c.options.empty()) {
      out << "options = {";
      bool first = true;
      for (const auto& [key, value] : c.options) {
        out << (first ? " " : ", ") << Key(key) << " = " << Formatted(value);
        first = false;
      }
      out << " }\n";
    }
    for (const Baseline& b : c.baselines) {
      out << "\n[[case.baseline]]\nenvironment = " << Quoted(b.environment)
          << "\npixel_hashes = [\n";
      for (const auto& h : b.pixel_hashes) out << "  " << Quoted(h) << ",\n";
      out << "]\n";
      if (!b.perceptual_hash.empty())
        out << "perceptual_hash = " << Quoted(b.perceptual_hash) << "\n";
      if (b.golden) out << "golden = " << Quoted(*b.golden) << "\n";
    }
  }
  return out.str();
}

void WriteManifest(const Manifest& manifest) {
  WriteTextOutput(manifest.path.string(), FormatManifest(manifest));
}

}  // namespace gyrophase::regress
