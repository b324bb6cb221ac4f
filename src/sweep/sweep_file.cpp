#include "sweep/sweep_file.h"

#include <cmath>

#include "io/toml_reader.h"
#include "model/error.h"

namespace gyrophase::sweep {
namespace {

// Splits one CSV line into cells ("…" quotes a cell; "" inside is one quote). Returns false
// for an unterminated quote.
bool SplitCsvLine(std::string_view line, std::vector<std::string>& cells) {
  cells.clear();
  std::string cell;
  bool quoted = false, was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"' && !was_quoted && cell.find_first_not_of(" \t") == std::string::npos) {
      quoted = was_quoted = true;
      cell.clear();
    } else if (c == ',') {
      cells.push_back(std::move(cell));
      cell.clear();
      was_quoted = false;
    } else {
      cell += c;
    }
  }
  if (quoted) return false;
  cells.push_back(std::move(cell));
  return true;
}

std::string Trimmed(std::string s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace

std::optional<SweepTableSpec> ReadSweepTable(std::string_view text, const std::string& source) {
  const io::TomlDocument document(text, {.file = source,
                                         .naming = io::KeyNaming::kTableAndKey,
                                         .document = "a TOML document (toml.io)"});
  const auto table = document.Root().Subtable("sweep");
  if (!table) return std::nullopt;
  table->CheckKeys({"vary", "points", "compute", "refine", "refine_tolerance", "drift_from"});
  SweepTableSpec spec;
  if (const auto vary = table->Find("vary")) {
    if (!vary->IsArray()) table->Fail("vary", "not an array", "an array of \"KEY=SPEC\" strings");
    for (const io::TomlValue& e : vary->Elements()) {
      const auto s = e.String();
      if (!s) table->Fail("vary", "an element is not a string", "an array of \"KEY=SPEC\" strings");
      spec.vary.push_back(ParseVary(*s, e.Position() + ": [sweep] vary"));
    }
  }
  if (const auto points = table->String("points", "a CSV file, relative to the scene file")) {
    spec.points = points;
    spec.points_origin = table->Find("points")->Position();
  }
  if (const auto compute = table->Find("compute")) {
    const std::string allowed = "an array of " + std::string(kQuantityNames);
    if (!compute->IsArray()) table->Fail("compute", "not an array", allowed);
    for (const io::TomlValue& e : compute->Elements()) {
      const auto s = e.String();
      const auto q = s ? ParseQuantity(*s) : std::nullopt;
      if (!q) table->Fail("compute", "unknown quantity " + e.Shown(), allowed);
      spec.compute.push_back(*q);
    }
  }
  if (const auto refine = table->String("refine", "topology, speeds or closed_loop")) {
    spec.refine = ParseQuantity(*refine);
    if (!spec.refine) table->Fail("refine", "unknown quantity", "topology, speeds or closed_loop");
  }
  spec.refine_tolerance = table->Number(
      "refine_tolerance", [](double x) { return x > 0.0 && x < 1.0; },
      "a fraction of the grid spacing in (0, 1)");
  if (const auto from = table->Find("drift_from")) {
    const std::string allowed = "an array of [x, y, z] arrays (body axes, not all zero)";
    if (!from->IsArray()) table->Fail("drift_from", "not an array", allowed);
    for (const io::TomlValue& e : from->Elements()) {
      const std::vector<io::TomlValue> xyz = e.Elements();
      if (xyz.size() != 3) table->Fail("drift_from", "an element is not [x, y, z]", allowed);
      Eigen::Vector3d n;
      for (int i = 0; i < 3; ++i) {
        const auto x = xyz[i].Number();
        if (!x || !std::isfinite(*x))
          table->Fail("drift_from", "a coordinate is not a finite number", allowed);
        n[i] = *x;
      }
      if (!(n.norm() > 0.0)) table->Fail("drift_from", "a start point is zero", allowed);
      spec.drift_from.push_back(n);
    }
  }
  return spec;
}

std::vector<SweepAxis> ParsePoints(std::string_view csv, const std::string& file) {
  std::vector<SweepAxis> axes;
  std::vector<std::string> cells;
  std::size_t line_number = 0, begin = 0;
  bool header = true;
  while (begin < csv.size()) {
    std::size_t end = csv.find('\n', begin);
    if (end == std::string_view::npos) end = csv.size();
    const std::string_view line = csv.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    const std::string where = file + ":" + std::to_string(line_number);
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    if (!SplitCsvLine(line, cells))
      throw InputError(where + ": an unterminated quote; allowed: CSV cells, \"…\" quoted");
    if (header) {
      header = false;
      if (cells.size() > kMaxPointColumns)
        throw InputError(where + ": " + std::to_string(cells.size()) +
                         " columns; allowed: at most 64 scene keys");
      for (const std::string& c : cells) {
        axes.push_back({});
        axes.back().key = Trimmed(c);
        axes.back().spec = "points " + file;
        axes.back().spacing = AxisSpacing::kList;
        if (axes.back().key.empty())
          throw InputError(where + ": an empty column name; allowed: a header of scene keys");
      }
      continue;
    }
    if (cells.size() != axes.size())
      throw InputError(where + ": " + std::to_string(cells.size()) + " cells; allowed: " +
                       std::to_string(axes.size()) + ", one per column of the header");
    if (axes.front().values.size() >= kMaxSweepPoints)
      throw InputError(where + ": more than 10000000 points; allowed: at most 10000000");
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string cell = Trimmed(cells[i]);
      std::optional<io::TomlDocument> document;
      try {
        document.emplace("v = " + cell, io::TomlReading{.file = where});
      } catch (const InputError&) {
      }
      const auto value = document ? document->Root().Find("v") : std::nullopt;
      if (!value)
        throw InputError(where + ": " + axes[i].key + " = " + cell +
                         ": not one TOML value; allowed: a number, a \"string\" or an [array] "
                         "(quote a cell that holds commas)");
      axes[i].values.push_back(SweepValueOf(*value));
    }
  }
  if (axes.empty())
    throw InputError(file + ": no header; allowed: a header of scene keys, then points");
  if (axes.front().values.empty())
    throw InputError(file + ": no points; allowed: one point per line after the header");
  return axes;
}

}  // namespace gyrophase::sweep
