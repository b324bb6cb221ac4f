// gyrophase sweep-merge PART… -o FILE.csv|FILE.json: the parts of a sharded sweep (gyrophase
// sweep --shard K/N) joined into exactly the table the single run writes (byte for byte).
// Every part must be intact and of one request (the same request hash), and the shards
// 0..N−1 each present once: a missing, duplicated or foreign part is an error naming it.

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "cli/command.h"
#include "cli/sweep_plot.h"
#include "cli/verbosity.h"
#include "io/atomic_output.h"
#include "io/csv_sidecar.h"
#include "io/input_file.h"
#include "model/error.h"
#include "sweep/sweep_atlas.h"
#include "sweep/sweep_output.h"

namespace gyrophase::cli {
namespace {

using namespace gyrophase::sweep;

struct MergeArguments {
  std::vector<std::string> parts;
  std::string output;
  std::unique_ptr<SweepPlotOptions> plot;
};

void Merge(const MergeArguments& args) {
  const std::string ext = std::filesystem::path(args.output).extension().string();
  if (args.output != "-" && ext != ".csv" && ext != ".json")
    throw InputError("-o " + args.output + ": unknown extension '" + ext +
                     "'; allowed: FILE.csv, FILE.json or '-' (CSV on stdout)");
  std::optional<AtomicFile> target;
  if (args.output != "-") target.emplace(args.output);
  args.plot->Prepare();
  std::map<std::size_t, ParsedPart> by_shard;
  std::map<std::size_t, std::string> files;
  std::optional<ParsedPart> first;
  std::string first_file;
  for (const std::string& file : args.parts) {
    ParsedPart part = ParsePart(ReadInputFile(file, "a sweep part", kMaxPartFileBytes), file);
    if (!first) {
      first = part;
      first_file = file;
    } else if (part.provenance.request_hash != first->provenance.request_hash) {
      throw InputError(file + ": a part of request " + part.provenance.request_hash.substr(0, 12) +
                       ", not of " + first->provenance.request_hash.substr(0, 12) + " (" +
                       first_file + "); allowed: the parts of one sweep request");
    } else if (part.part.shard.count != first->part.shard.count) {
      throw InputError(file + ": shard " + std::to_string(part.part.shard.index) + " of " +
                       std::to_string(part.part.shard.count) + ", while " + first_file + " is of " +
                       std::to_string(first->part.shard.count) +
                       "; allowed: the parts of one sharding");
    }
    const std::size_t k = part.part.shard.index;
    if (files.count(k))
      throw InputError(file + ": shard " + std::to_string(k) + " again (also " + files[k] +
                       "); allowed: each shard once");
    files[k] = file;
    by_shard.emplace(k, std::move(part));
  }
  const std::size_t n = first->part.shard.count;
  std::vector<SweepPart> parts;
  for (std::size_t k = 0; k < n; ++k) {
    const auto it = by_shard.find(k);
    if (it == by_shard.end())
      throw InputError("sweep-merge: shard " + std::to_string(k) + " of " + std::to_string(n) +
                       " is missing (request " + first->provenance.request_hash.substr(0, 12) +
                       "); allowed: all N parts, shards 0.." + std::to_string(n - 1));
    if (k > 0 && it->second.part.first_point != parts.back().end_point)
      throw InputError(files[k] + ": its points do not follow shard " + std::to_string(k - 1) +
                       "'s; allowed: the parts of one sharding");
    parts.push_back(std::move(it->second.part));
  }
  const std::vector<SweepRow> rows = Assemble(parts);
  const std::string text = ext == ".json" ? SweepJson(first->columns, rows, first->provenance)
                                          : SweepCsv(first->columns, rows);
  std::string figure;
  if (args.plot->Given()) {
    Scene scene;  // the base scene as the parts name it, for the figure's provenance
    scene.name = first->provenance.scene;
    scene.sha256 = first->provenance.scene_sha256;
    scene.overrides = first->provenance.overrides;
    figure = args.plot->Write(first->columns, rows, AtlasAxesOfCanonical(first->provenance.request),
                              scene);
  }
  if (!target) {
    WriteTextOutput("-", text);
    if (!figure.empty()) Warnings() << figure;
    return;
  }
  target->Write(text);
  target->Commit();
  if (ext != ".json")  // a file here (stdout returned above)
    WriteTextOutput(io::CsvSidecarPath(args.output),
                    SweepCsvSidecar(args.output, first->columns, rows, first->provenance));
  std::cout << "Merged " << n << " parts of request "
            << first->provenance.request_hash.substr(0, 12) << ": " << parts.back().end_point
            << " points, " << rows.size() << " rows -> " << args.output << "\n";
}

}  // namespace

void RegisterSweepMergeCommand(CLI::App& app) {
  auto args = std::make_shared<MergeArguments>();
  CLI::App* cmd = app.add_subcommand(
      "sweep-merge",
      "Join the parts of a sharded sweep (gyrophase sweep --shard K/N) into the single run's "
      "table, checking that they are intact, of one request, and each shard present once.");
  cmd->add_option("parts", args->parts, "The parts (PART.json), in any order")->required();
  cmd->add_option("-o,--output", args->output,
                  "The table: FILE.csv or FILE.json ('-': CSV on stdout)")
      ->required();
  args->plot = std::make_unique<SweepPlotOptions>(*cmd);
  cmd->callback([args] { Merge(*args); });
}

}  // namespace gyrophase::cli
