#include "sweep/sweep_output.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/csv_sidecar.h"
#include "io/sha256.h"
#include "model/error.h"

namespace gyrophase::sweep {
namespace {

constexpr std::string_view kPartFormat = "gyrophase sweep part";

nlohmann::json CellJson(const SweepCell& cell) {
  struct Visitor {
    nlohmann::json operator()(std::monostate) const { return nullptr; }
    nlohmann::json operator()(bool b) const { return b; }
    nlohmann::json operator()(std::int64_t i) const { return i; }
    nlohmann::json operator()(double d) const {
      if (std::isfinite(d)) return d;
      return ShortestDecimal(d);
    }
    nlohmann::json operator()(const std::string& s) const { return s; }
  };
  return std::visit(Visitor{}, cell);
}

nlohmann::json RowsJson(const std::vector<SweepRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const SweepRow& row : rows) {
    nlohmann::json r = nlohmann::json::array();
    for (const SweepCell& c : row) r.push_back(CellJson(c));
    out.push_back(std::move(r));
  }
  return out;
}

nlohmann::json ProvenanceJson(const SweepProvenance& p) {
  return {{"gyrophase", p.version},         {"scene", p.scene},
          {"scene_sha256", p.scene_sha256}, {"set", p.overrides},
          {"request_hash", p.request_hash}, {"request", nlohmann::json::parse(p.request)}};
}

nlohmann::json ColumnsJson(const std::vector<SweepColumn>& columns) {
  nlohmann::json out = nlohmann::json::array();
  for (const SweepColumn& c : columns)
    out.push_back({{"name", c.name}, {"unit", c.unit}, {"description", c.description}});
  return out;
}

std::string Sha256Of(const std::string& text) {
  return io::Sha256Hex(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

[[noreturn]] void Damaged(const std::string& file, const std::string& problem) {
  throw InputError(file + ": not an intact gyrophase sweep part: " + problem +
                   "; allowed: a part written by gyrophase sweep --shard K/N");
}

SweepCell CellOf(const nlohmann::ordered_json& j, const std::string& file) {
  if (j.is_null()) return std::monostate{};
  if (j.is_boolean()) return j.get<bool>();
  if (j.is_number_integer()) return j.get<std::int64_t>();
  if (j.is_number_float()) return j.get<double>();
  if (j.is_string()) return j.get<std::string>();
  Damaged(file, "a cell is neither null, a boolean, a number nor a string");
}

std::vector<SweepRow> RowsOf(const nlohmann::ordered_json& j, std::size_t width,
                             const std::string& file) {
  if (!j.is_array()) Damaged(file, "rows are not an array");
  std::vector<SweepRow> rows;
  rows.reserve(j.size());
  for (const nlohmann::ordered_json& r : j) {
    if (!r.is_array() || r.size() != width)
      Damaged(file, "a row does not have one cell per column");
    SweepRow row;
    row.reserve(width);
    for (const nlohmann::ordered_json& c : r) row.push_back(CellOf(c, file));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

std::string SweepCsv(const std::vector<SweepColumn>& columns, const std::vector<SweepRow>& rows) {
  std::string out;
  for (std::size_t i = 0; i < columns.size(); ++i) out += (i ? "," : "") + CsvCell(columns[i].name);
  out += '\n';
  for (const SweepRow& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ',';
      out += CsvCell(row[i]);
    }
    out += '\n';
  }
  return out;
}

std::string SweepJson(const std::vector<SweepColumn>& columns, const std::vector<SweepRow>& rows,
                      const SweepProvenance& provenance) {
  nlohmann::ordered_json j;
  j["provenance"] = ProvenanceJson(provenance);
  j["columns"] = ColumnsJson(columns);
  j["rows"] = RowsJson(rows);
  return j.dump() + "\n";
}

std::string SweepCsvSidecar(const std::string& csv_path, const std::vector<SweepColumn>& columns,
                            const std::vector<SweepRow>& rows, const SweepProvenance& provenance) {
  std::vector<io::CsvField> fields;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    std::string type = "any";
    for (const SweepRow& row : rows) {
      const SweepCell& c = row[i];
      if (std::holds_alternative<std::monostate>(c)) continue;
      type = std::holds_alternative<bool>(c)           ? "boolean"
             : std::holds_alternative<std::int64_t>(c) ? "integer"
             : std::holds_alternative<double>(c)       ? "number"
                                                       : "string";
      break;
    }
    fields.push_back({columns[i].name, type, columns[i].unit, columns[i].description});
  }
  return io::CsvSidecar(csv_path, fields, ProvenanceJson(provenance));
}

std::string PartJson(const std::vector<SweepColumn>& columns, const SweepPart& part,
                     const SweepProvenance& provenance) {
  nlohmann::ordered_json j;
  j["format"] = kPartFormat;
  j["provenance"] = ProvenanceJson(provenance);
  j["columns"] = ColumnsJson(columns);
  j["shard"] = {{"index", part.shard.index},
                {"count", part.shard.count},
                {"first_point", part.first_point},
                {"end_point", part.end_point}};
  j["point_rows"] = RowsJson(part.point_rows);
  j["boundary_rows"] = RowsJson(part.boundary_rows);
  j["content_sha256"] = Sha256Of(j.dump());
  return j.dump() + "\n";
}

ParsedPart ParsePart(std::string_view text, const std::string& file) {
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::exception&) {
    Damaged(file, "not JSON");
  }
  try {
    if (!j.is_object() || j.value("format", "") != kPartFormat) Damaged(file, "no part format");
    nlohmann::ordered_json content = j;
    content.erase("content_sha256");
    if (Sha256Of(content.dump()) != j.at("content_sha256").get<std::string>())
      Damaged(file, "its content does not match content_sha256");
    ParsedPart out;
    const nlohmann::ordered_json& p = j.at("provenance");
    out.provenance.version = p.at("gyrophase").get<std::string>();
    out.provenance.scene = p.at("scene").get<std::string>();
    out.provenance.scene_sha256 = p.at("scene_sha256").get<std::string>();
    out.provenance.overrides = p.at("set").get<std::vector<std::string>>();
    out.provenance.request_hash = p.at("request_hash").get<std::string>();
    out.provenance.request = nlohmann::json(p.at("request")).dump();
    if (Sha256Of(out.provenance.request) != out.provenance.request_hash)
      Damaged(file, "its request does not match its request_hash");
    for (const nlohmann::ordered_json& c : j.at("columns"))
      out.columns.push_back({c.at("name").get<std::string>(), c.at("unit").get<std::string>(),
                             c.at("description").get<std::string>()});
    const nlohmann::ordered_json& s = j.at("shard");
    out.part.shard.index = s.at("index").get<std::size_t>();
    out.part.shard.count = s.at("count").get<std::size_t>();
    out.part.first_point = s.at("first_point").get<std::size_t>();
    out.part.end_point = s.at("end_point").get<std::size_t>();
    if (out.part.shard.count < 1 || out.part.shard.count > kMaxShards ||
        out.part.shard.index >= out.part.shard.count || out.part.first_point > out.part.end_point)
      Damaged(file, "its shard is out of range");
    out.part.point_rows = RowsOf(j.at("point_rows"), out.columns.size(), file);
    out.part.boundary_rows = RowsOf(j.at("boundary_rows"), out.columns.size(), file);
    return out;
  } catch (const nlohmann::ordered_json::exception& e) {
    Damaged(file, std::string("a field is missing or of the wrong type (") + e.what() + ")");
  }
}

}  // namespace gyrophase::sweep
