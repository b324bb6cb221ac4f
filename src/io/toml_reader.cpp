#include "io/toml_reader.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "io/toml_literal.h"
#include "model/error.h"

namespace gyrophase::io {

struct TomlDocumentData {
  TomlReading reading;
  toml::table root;

  [[noreturn]] void Throw(const std::string& message) const {
    if (reading.raise) reading.raise(message);
    throw InputError(message);  // a Raise that returned
  }
  // Nodes that an override wrote have no source (toml++ does not copy it; parsed nodes start
  // at line 1).
  std::string At(const toml::source_region& where) const {
    if (where.begin.line == 0) return "(from " + reading.overrides_option + ")";
    return FormatPosition(reading.file, where.begin.line, where.begin.column);
  }
};

namespace {

// Arrays are shown in messages up to about this many characters.
constexpr std::size_t kMaxShownArray = 80;

// Integers of larger magnitude are not all doubles: 2^53 + 1 would silently become 2^53.
constexpr std::int64_t kMaxExactInteger = std::int64_t{1} << 53;
const std::string kInexactInteger =
    "an integer beyond ±2^53 = 9007199254740992 is not exactly a number of double precision; "
    "write it as a float (e.g. 9.007199254740993e15) if that is meant";

bool ExactInDouble(const TomlValue& v) {
  const auto i = v.Integer();
  return !i || (*i >= -kMaxExactInteger && *i <= kMaxExactInteger);
}

const toml::node& Node(const void* node) { return *static_cast<const toml::node*>(node); }
const toml::table& Table(const void* table) { return *static_cast<const toml::table*>(table); }

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string Shown(const toml::node& node) {
  if (const auto* s = node.as_string()) return TomlString(s->get());
  if (node.is_table()) return "(a table)";
  if (const auto* array = node.as_array()) {
    // Elements while they fit (at least one), then how many there are.
    std::string out = "[";
    for (std::size_t i = 0; i < array->size(); ++i) {
      const std::string element = (i ? ", " : "") + Shown(*array->get(i));
      if (i > 0 && out.size() + element.size() + 1 > kMaxShownArray)
        return out + ", …] (" + std::to_string(array->size()) + " elements)";
      out += element;
    }
    return out + "]";
  }
  std::ostringstream s;
  node.visit([&](auto&& v) { s << v; });
  return s.str();
}

std::string List(std::span<const std::string_view> allowed) {
  std::string list;
  for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
  return list;
}

// ---- Overrides (KEY=VALUE) ------------------------------------------------------------------

const std::string kOverrideAllowed =
    "KEY=VALUE with KEY a dotted TOML key through tables (suspension.x.kappa) and VALUE one TOML "
    "value: a number, a string in double quotes (quote the argument for the shell: "
    "'spin.omega=\"stationary\"'), an array [0, 1, 0.1], true or false";

// `text` parsed as a TOML document; nullopt on a syntax error.
std::optional<toml::table> ParseOrNothing(const std::string& text) {
  try {
    return toml::parse(text);
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

// The parts of the dotted key `key` ("a.\"b.c\"" -> a, b.c), parsed as "KEY = 0" on one line:
// a chain of single-key tables ending in 0. Empty when `key` is not a key.
std::vector<std::string> KeyPath(const std::string& key) {
  if (key.find_first_of("\r\n") != std::string::npos) return {};
  const auto parsed = ParseOrNothing(key + " = 0");
  if (!parsed) return {};
  std::vector<std::string> path;
  const toml::table* level = &*parsed;
  while (level != nullptr) {
    if (level->size() != 1) return {};
    for (auto&& [name, node] : *level) {
      path.push_back(std::string(name.str()));
      level = node.as_table();
      if (level == nullptr && !node.is_integer()) return {};
    }
  }
  return path;
}

// Applies one override to `root`; fails through `document` naming the argument.
void ApplyOverride(const TomlDocumentData& document, toml::table& root,
                   const std::string& argument) {
  const auto fail = [&](const std::string& problem) {
    document.Throw(document.reading.overrides_option + " " + argument + ": " + problem +
                   "; allowed: " + kOverrideAllowed);
  };
  const std::size_t equals = argument.find('=');
  if (equals == std::string::npos) fail("no '=' between the key and the value");
  const std::string key = argument.substr(0, equals);
  const std::vector<std::string> path = KeyPath(key);
  if (path.empty()) fail("'" + key + "' is not a TOML key");
  const auto value = ParseOrNothing("value = " + argument.substr(equals + 1));
  if (!value || value->size() != 1 || !value->contains("value"))
    fail("'" + argument.substr(equals + 1) + "' is not one TOML value");
  toml::table* table = &root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    walked += (i ? "." : "") + TomlKey(path[i]);
    toml::node* next = table->get(path[i]);
    if (next == nullptr) next = &table->insert(path[i], toml::table{}).first->second;
    if (!next->is_table()) fail(walked + " is " + Shown(*next) + ", not a table");
    table = next->as_table();
  }
  table->erase(path.back());                         // the key too: it is where an override put it
  table->insert(path.back(), *value->get("value"));  // a copy: no source
}

}  // namespace

std::string FormatPosition(std::string_view file, std::uint32_t line, std::uint32_t column) {
  return std::string(file) + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::optional<std::string_view> NearestKey(std::string_view key,
                                           std::span<const std::string_view> allowed) {
  const auto lower = [](std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
  };
  for (auto a : allowed)
    if (lower(a) == lower(key)) return a;
  if (allowed.empty()) return std::nullopt;
  std::string_view nearest = allowed.front();
  std::size_t distance = EditDistance(key, nearest);
  for (auto a : allowed) {
    const std::size_t d = EditDistance(key, a);
    if (d < distance) nearest = a, distance = d;
  }
  if (distance > std::max<std::size_t>(2, key.size() / 3) || distance >= key.size())
    return std::nullopt;
  return nearest;
}

// ---- TomlValue ------------------------------------------------------------------------------

bool TomlValue::IsString() const { return Node(node_).is_string(); }
bool TomlValue::IsInteger() const { return Node(node_).is_integer(); }
bool TomlValue::IsFloat() const { return Node(node_).is_floating_point(); }
bool TomlValue::IsNumber() const { return Node(node_).is_number(); }
bool TomlValue::IsBoolean() const { return Node(node_).is_boolean(); }
bool TomlValue::IsArray() const { return Node(node_).is_array(); }
bool TomlValue::IsTable() const { return Node(node_).is_table(); }

std::optional<std::string> TomlValue::String() const {
  if (const auto* v = Node(node_).as_string()) return v->get();
  return std::nullopt;
}

std::optional<std::int64_t> TomlValue::Integer() const {
  if (const auto* v = Node(node_).as_integer()) return v->get();
  return std::nullopt;
}

std::optional<double> TomlValue::Number() const {
  if (const auto* v = Node(node_).as_integer()) return static_cast<double>(v->get());
  if (const auto* v = Node(node_).as_floating_point()) return v->get();
  return std::nullopt;
}

std::optional<bool> TomlValue::Boolean() const {
  if (const auto* v = Node(node_).as_boolean()) return v->get();
  return std::nullopt;
}

std::vector<TomlValue> TomlValue::Elements() const {
  std::vector<TomlValue> elements;
  if (const auto* array = Node(node_).as_array())
    for (const toml::node& element : *array) elements.push_back(TomlValue(document_, &element));
  return elements;
}

std::string TomlValue::Shown() const { return io::Shown(Node(node_)); }

std::string TomlValue::Position() const { return document_->At(Node(node_).source()); }

// ---- TomlTable ------------------------------------------------------------------------------

std::string TomlTable::DottedName(std::string_view key) const {
  return name_.empty() ? TomlKey(key) : name_ + "." + TomlKey(key);
}

std::string TomlTable::MessageName(std::string_view key) const {
  if (name_.empty() || document_->reading.naming == KeyNaming::kDotted) return DottedName(key);
  return "[" + name_ + "] " + TomlKey(key);
}

std::string TomlTable::Position() const { return document_->At(Table(table_).source()); }

bool TomlTable::Has(std::string_view key) const { return Table(table_).contains(key); }

std::optional<TomlValue> TomlTable::Find(std::string_view key) const {
  if (const toml::node* node = Table(table_).get(key)) return TomlValue(document_, node);
  return std::nullopt;
}

std::vector<TomlEntry> TomlTable::Entries() const {
  std::vector<TomlEntry> entries;
  for (auto&& [key, node] : Table(table_))
    entries.push_back({std::string(key.str()), TomlValue(document_, &node)});
  return entries;
}

void TomlTable::CheckKeys(std::initializer_list<std::string_view> allowed) const {
  CheckKeys(std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

void TomlTable::CheckKeys(std::span<const std::string_view> allowed) const {
  for (auto&& [key, node] : Table(table_)) {
    if (std::find(allowed.begin(), allowed.end(), key.str()) != allowed.end()) continue;
    std::string problem = "unknown key";
    if (auto nearest = NearestKey(key.str(), allowed))
      problem += " (did you mean '" + std::string(*nearest) + "'?)";
    FailKey(key.str(), problem, List(allowed));
  }
}

std::optional<std::string> TomlTable::String(std::string_view key,
                                             const std::string& allowed) const {
  const auto value = Find(key);
  if (!value) return std::nullopt;
  if (!value->IsString()) Fail(key, "expected a string", allowed);
  return value->String();
}

std::string TomlTable::RequiredString(std::string_view key, const std::string& allowed) const {
  if (!Has(key)) Fail(key, "missing", allowed);
  return *String(key, allowed);
}

std::optional<std::int64_t> TomlTable::Integer(std::string_view key, std::int64_t min,
                                               std::int64_t max, const std::string& allowed) const {
  const auto value = Find(key);
  if (!value) return std::nullopt;
  if (!value->IsInteger()) Fail(key, "expected an integer", allowed);
  const std::int64_t v = *value->Integer();
  if (v < min || v > max) Fail(key, "out of range", allowed);
  return v;
}

std::optional<double> TomlTable::Number(std::string_view key, const std::function<bool(double)>& ok,
                                        const std::string& allowed) const {
  const auto value = Find(key);
  if (!value) return std::nullopt;
  if (!value->IsNumber()) Fail(key, "expected a number", allowed);
  if (!ExactInDouble(*value)) Fail(key, kInexactInteger, allowed);
  const double v = *value->Number();
  if (!std::isfinite(v) || !ok(v)) Fail(key, "out of range", allowed);
  return v;
}

std::optional<std::vector<double>> TomlTable::Numbers(std::string_view key, std::size_t min_size,
                                                      std::size_t max_size,
                                                      const std::string& allowed) const {
  const auto value = Find(key);
  if (!value) return std::nullopt;
  if (!value->IsArray()) Fail(key, "expected an array of numbers", allowed);
  std::vector<double> v;
  for (const TomlValue& element : value->Elements()) {
    if (!element.IsNumber()) Fail(key, "every element must be a number", allowed);
    if (!ExactInDouble(element)) Fail(key, kInexactInteger, allowed);
    v.push_back(*element.Number());
    if (!std::isfinite(v.back())) Fail(key, "every element must be finite", allowed);
  }
  if (v.size() < min_size || v.size() > max_size)
    Fail(key, "has " + std::to_string(v.size()) + " elements", allowed);
  return v;
}

std::optional<TomlTable> TomlTable::Subtable(std::string_view key,
                                             const std::string& allowed) const {
  const toml::node* node = Table(table_).get(key);
  if (node == nullptr) return std::nullopt;
  if (!node->is_table()) Fail(key, "expected a table", allowed);
  return TomlTable(document_, node->as_table(), DottedName(key));
}

std::vector<TomlTable> TomlTable::ArrayOfTables(std::string_view key,
                                                const std::string& allowed) const {
  std::vector<TomlTable> tables;
  const toml::node* node = Table(table_).get(key);
  if (node == nullptr) return tables;
  const toml::array* array = node->as_array();
  if (array == nullptr || !array->is_array_of_tables())
    Fail(key, "expected an array of tables", allowed);
  for (std::size_t i = 0; i < array->size(); ++i)
    tables.push_back(TomlTable(document_, array->get(i)->as_table(),
                               DottedName(key) + "[" + std::to_string(i) + "]"));
  return tables;
}

void TomlTable::Fail(std::string_view key, const std::string& problem,
                     const std::string& allowed) const {
  const toml::node* node = Table(table_).get(key);
  std::string message =
      document_->At(node ? node->source() : Table(table_).source()) + ": " + MessageName(key);
  if (node) message += " = " + io::Shown(*node);
  document_->Throw(message + ": " + problem + "; allowed: " + allowed);
}

void TomlTable::FailKey(std::string_view key, const std::string& problem,
                        const std::string& allowed) const {
  const auto found = Table(table_).find(key);
  if (found == Table(table_).end()) Fail(key, problem, allowed);
  document_->Throw(document_->At(found->first.source()) + ": " + MessageName(key) + " = " +
                   io::Shown(found->second) + ": " + problem + "; allowed: " + allowed);
}

// ---- TomlDocument ---------------------------------------------------------------------------

TomlDocument::TomlDocument(std::string_view text, TomlReading reading,
                           std::span<const std::string> overrides)
    : data_(std::make_unique<TomlDocumentData>()) {
  data_->reading = std::move(reading);
  try {
    data_->root = toml::parse(text, data_->reading.file);
  } catch (const toml::parse_error& e) {
    data_->Throw(data_->At(e.source()) + ": TOML syntax error: " + std::string(e.description()) +
                 "; allowed: " + data_->reading.document);
  }
  for (const std::string& argument : overrides) ApplyOverride(*data_, data_->root, argument);
}

TomlDocument::TomlDocument(TomlDocument&&) noexcept = default;
TomlDocument& TomlDocument::operator=(TomlDocument&&) noexcept = default;
TomlDocument::~TomlDocument() = default;

TomlTable TomlDocument::Root() const { return TomlTable(data_.get(), &data_->root, ""); }

}  // namespace gyrophase::io
