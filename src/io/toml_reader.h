#pragma once
// The TOML reading layer of gyrophase's input files (scene files, golden-set manifests): it
// parses a document and hands out its tables and values, each knowing its name and where it
// was written, so that a reader checks keys, types and ranges and every failure reads
//
//   FILE:LINE:COLUMN: KEY = VALUE: problem; allowed: what is allowed
//
//   FILE:LINE:COLUMN  where the value was written; for an unknown or misplaced key, where the
//                     key was; for a missing key, where its table starts
//   KEY               the key's name in the document, in the reader's KeyNaming
//   VALUE             the value as TOML writes it (Shown); " = VALUE" is left out for a
//                     missing key
// An unknown key's problem names the nearest allowed key when one is near enough:
// "unknown key (did you mean 'mass'?)". A syntax error reads
//   FILE:LINE:COLUMN: TOML syntax error: description; allowed: <the reader's document>
// Failures throw through the reader's Raise function (its own error type), else InputError.
//
// Overrides (TomlReading::overrides_option, e.g. "--set") set values over the parsed document
// before any table is read: each is KEY=VALUE, KEY a dotted TOML key (suspension.x.kappa,
// "quoted.part".key), VALUE one TOML value (a number, a "string", an array, a boolean, an
// inline table), applied in order (a later one wins). VALUE replaces whatever the document
// has at KEY; the tables on the way are made when the document lacks them. A value, key or
// table that an override wrote is at "(from --set)" in messages instead of FILE:LINE:COLUMN.
// A malformed override (no '=', not a key, not one value, a path through a non-table) reads
//   --set KEY=VALUE: problem; allowed: KEY=VALUE with ...
//
// Tables and values refer into their document and must not outlive it. toml++ is used in
// toml_reader.cpp only; this header does not expose it.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gyrophase::io {

// "FILE:LINE:COLUMN", lines and columns counted from 1.
std::string FormatPosition(std::string_view file, std::uint32_t line, std::uint32_t column);

// The allowed key that `key` probably misspells: one that differs only in case, else the one
// with the fewest single-character edits (the first of equals) when they are few enough: at
// most max(2, |key| / 3) and fewer than |key|. nullopt when none is near.
std::optional<std::string_view> NearestKey(std::string_view key,
                                           std::span<const std::string_view> allowed);

// How messages name a key.
enum class KeyNaming {
  kDotted,       // case[0].baseline[1].environment, environments."a.b".vector_width
  kTableAndKey,  // [suspension.y] eps (the table as its header names it, then the key)
};
// Top-level keys are bare in both: version, rotor.

// Throws the reader's error for `message` (it must not return).
using Raise = void (*)(const std::string& message);

// How one kind of file is read.
struct TomlReading {
  std::string file = {};  // the path in messages
  KeyNaming naming = KeyNaming::kDotted;
  std::string document = {};  // what a syntax error says is allowed, e.g. "a TOML document"
  Raise raise = nullptr;      // nullptr: InputError
  std::string overrides_option = "--set";  // how messages name the overrides
};

struct TomlDocumentData;  // the parsed document (toml_reader.cpp)
class TomlTable;

// One value of a document.
class TomlValue {
 public:
  bool IsString() const;
  bool IsInteger() const;
  bool IsFloat() const;
  bool IsNumber() const;  // an integer or a float
  bool IsBoolean() const;
  bool IsArray() const;
  bool IsTable() const;  // a table or an inline table

  // The value when it has that type (Number: an integer or a float, as a double).
  std::optional<std::string> String() const;
  std::optional<std::int64_t> Integer() const;
  std::optional<double> Number() const;
  std::optional<bool> Boolean() const;
  // The elements of an array; empty for any other value.
  std::vector<TomlValue> Elements() const;

  // The value as TOML writes it: "paper", 12, 1.5, true, [1.0, 1.0, 3.0]; a table as
  // "(a table)"; an array longer than about 80 characters as its first elements and a count:
  // [1, 2, 3, …] (25 elements).
  std::string Shown() const;
  // FILE:LINE:COLUMN of the value.
  std::string Position() const;

 private:
  friend class TomlTable;
  TomlValue(const TomlDocumentData* document, const void* node)
      : document_(document), node_(node) {}
  const TomlDocumentData* document_;
  const void* node_;  // the toml++ node
};

struct TomlEntry {
  std::string key;
  TomlValue value;
};

// One table of a document, with its name. Every accessor of a key that is present but not of
// the accessor's kind fails ("expected a string", "out of range"); a missing key gives nullopt
// (or an empty vector) unless the accessor says Required.
class TomlTable {
 public:
  // The table's own dotted name: "" for the root, "suspension.y", "case[0].options".
  const std::string& Name() const { return name_; }
  // The dotted name of `key` in this table: "case[0].kind" (keys quoted where TOML needs it).
  std::string DottedName(std::string_view key) const;
  // FILE:LINE:COLUMN where the table starts.
  std::string Position() const;

  bool Has(std::string_view key) const;
  std::optional<TomlValue> Find(std::string_view key) const;
  // Every key and value, in key order.
  std::vector<TomlEntry> Entries() const;

  // Fails on the first key (in key order) that is not `allowed` ("unknown key", with the
  // nearest allowed key suggested); `allowed`, comma-separated, is the message's allowed list.
  void CheckKeys(std::initializer_list<std::string_view> allowed) const;
  void CheckKeys(std::span<const std::string_view> allowed) const;

  std::optional<std::string> String(std::string_view key, const std::string& allowed) const;
  std::string RequiredString(std::string_view key, const std::string& allowed) const;
  // An integer in [min, max].
  std::optional<std::int64_t> Integer(std::string_view key, std::int64_t min, std::int64_t max,
                                      const std::string& allowed) const;
  // A finite number (integer or float) for which `ok` holds. An integer beyond ±2^53 fails
  // (it is not exactly a double): a float must be written for it.
  std::optional<double> Number(std::string_view key, const std::function<bool(double)>& ok,
                               const std::string& allowed) const;
  // An array of min_size..max_size finite numbers (integers within ±2^53, as Number).
  std::optional<std::vector<double>> Numbers(std::string_view key, std::size_t min_size,
                                             std::size_t max_size,
                                             const std::string& allowed) const;
  // A table (or inline table), named after `key`.
  std::optional<TomlTable> Subtable(std::string_view key,
                                    const std::string& allowed = "a table") const;
  // An array of tables ([[key]] sections), named key[0], key[1], …; empty when missing.
  std::vector<TomlTable> ArrayOfTables(std::string_view key, const std::string& allowed) const;

  // Fails at the value of `key` ("KEY = VALUE: problem"), or at the table when it is missing.
  [[noreturn]] void Fail(std::string_view key, const std::string& problem,
                         const std::string& allowed) const;
  // Fails at `key` itself (a key that does not belong here), showing its value.
  [[noreturn]] void FailKey(std::string_view key, const std::string& problem,
                            const std::string& allowed) const;

 private:
  friend class TomlDocument;
  TomlTable(const TomlDocumentData* document, const void* table, std::string name)
      : document_(document), table_(table), name_(std::move(name)) {}
  std::string MessageName(std::string_view key) const;
  const TomlDocumentData* document_;
  const void* table_;  // the toml++ table
  std::string name_;
};

// A parsed document with `overrides` ("KEY=VALUE", see above) applied. Throws
// (TomlReading::raise) on a syntax error or a malformed override.
class TomlDocument {
 public:
  TomlDocument(std::string_view text, TomlReading reading,
               std::span<const std::string> overrides = {});
  TomlDocument(TomlDocument&&) noexcept;
  TomlDocument& operator=(TomlDocument&&) noexcept;
  ~TomlDocument();

  TomlTable Root() const;

 private:
  std::unique_ptr<TomlDocumentData> data_;
};

}  // namespace gyrophase::io
