#include "io/csv_sidecar.h"

#include <filesystem>

namespace gyrophase::io {

std::string CsvSidecar(std::string_view csv_path, const std::vector<CsvField>& fields,
                       const nlohmann::json& provenance) {
  nlohmann::ordered_json j;
  j["profile"] = "tabular-data-resource";
  j["path"] = std::filesystem::path(csv_path).filename().string();
  j["format"] = "csv";
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const CsvField& f : fields)
    list.push_back(
        {{"name", f.name}, {"type", f.type}, {"unit", f.unit}, {"description", f.description}});
  j["schema"] = {{"fields", list}};
  j["provenance"] = provenance;
  return j.dump(2) + "\n";
}

}  // namespace gyrophase::io
