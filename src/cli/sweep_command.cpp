// gyrophase sweep [SCENE] --vary KEY=SPEC … | --points FILE.csv  --compute WHAT[,WHAT…]
//                 [-o FILE.csv|FILE.json] [--jobs N] [--refine Q] [--shard K/N]
//                 [--emit parallel|slurm --shards N [--parts DIR]]
// A parameter study: the scene evaluated at every point of a grid or list (sweep/), as one
// tidy table; sharded runs write parts that gyrophase sweep-merge joins (sweep_merge_command).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "cli/command.h"
#include "cli/scene_options.h"
#include "cli/sweep_plot.h"
#include "cli/verbosity.h"
#include "io/atomic_output.h"
#include "io/contained_path.h"
#include "io/csv_sidecar.h"
#include "io/input_file.h"
#include "io/scene_file.h"
#include "io/sha256.h"
#include "model/error.h"
#include "sweep/sweep_emit.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_output.h"
#include "sweep/sweep_run.h"

namespace gyrophase::cli {
namespace {

using namespace gyrophase::sweep;

struct SweepArguments {
  std::unique_ptr<SceneCliOptions> scene;
  std::vector<std::string> vary;
  std::optional<std::string> points;
  std::vector<std::string> compute;
  std::optional<std::string> output;
  int jobs = 0;
  std::optional<std::string> refine;
  std::optional<double> refine_tolerance;
  std::vector<double> drift_from;
  std::optional<std::string> shard;
  std::optional<std::string> emit;
  std::optional<std::size_t> shards;
  std::optional<std::string> parts;
  ValidationOptions validate;
  std::string method = "auto";
  std::unique_ptr<SweepPlotOptions> plot;
};

std::size_t DefaultJobs() { return std::max(1u, std::thread::hardware_concurrency()); }

ShardSpec ParseShard(const std::string& text) {
  const std::string allowed = "K/N with 0 <= K < N <= 1000000 (K counts from 0)";
  const std::size_t slash = text.find('/');
  ShardSpec s;
  const auto number = [&](std::string_view part, std::size_t& out) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), out);
    return r.ec == std::errc() && r.ptr == part.data() + part.size() && !part.empty();
  };
  if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), s.index) ||
      !number(std::string_view(text).substr(slash + 1), s.count) || s.count < 1 ||
      s.count > kMaxShards || s.index >= s.count)
    throw InputError("--shard " + text + ": allowed: " + allowed);
  return s;
}

enum class TableFormat { kCsv, kJson };

TableFormat FormatOf(const std::string& option, const std::string& path) {
  if (path == "-") return TableFormat::kCsv;
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".csv") return TableFormat::kCsv;
  if (ext == ".json") return TableFormat::kJson;
  throw InputError(option + " " + path + ": unknown extension '" + ext +
                   "'; allowed: FILE.csv, FILE.json or '-' (CSV on stdout)");
}

// The request from the command line over the scene's [sweep] table.
SweepRequest BuildRequest(const SweepArguments& args) {
  SweepRequest request;
  const SceneText text = ReadSceneText(args.scene->Path());
  request.scene_text = text.text;
  request.scene_source = text.source;
  request.overrides = args.scene->Overrides();
  const std::optional<SweepTableSpec> table = ReadSweepTable(text.text, text.source);

  std::optional<std::string> points = args.points;
  std::string points_origin = "--points";
  std::filesystem::path points_path;
  if (!args.vary.empty() || points) {
    for (const std::string& v : args.vary) request.axes.push_back(ParseVary(v, "--vary"));
    if (points) points_path = *points;
  } else if (table) {
    request.axes = table->vary;
    if (table->points) {
      const std::filesystem::path folder = std::filesystem::absolute(text.source).parent_path();
      const auto contained = ContainedPath(RepositoryRoot(folder), folder, *table->points);
      if (!contained)
        throw InputError(table->points_origin + ": [sweep] points = \"" + *table->points +
                         "\": the path leaves the scene file's tree; allowed: a path inside it");
      points = table->points;
      points_origin = table->points_origin + ": [sweep] points";
      points_path = *contained;
    }
  }
  if (points) {
    if (!request.axes.empty())
      throw InputError(points_origin + " " + *points +
                       ": a point list and --vary axes together; allowed: one of them");
    const std::string csv = ReadInputFile(points_path, "the point list (CSV)", kMaxPointsFileBytes);
    request.axes = ParsePoints(csv, *points);
    request.list = true;
    request.points_sha256 =
        io::Sha256Hex(std::span(reinterpret_cast<const std::uint8_t*>(csv.data()), csv.size()));
  }

  if (!args.compute.empty()) {
    for (const std::string& c : args.compute) {
      const auto q = ParseQuantity(c);
      if (!q)
        throw InputError("--compute " + c +
                         ": unknown quantity; allowed: " + std::string(kQuantityNames));
      request.compute.push_back(*q);
    }
  } else if (table) {
    request.compute = table->compute;
  }
  std::sort(request.compute.begin(), request.compute.end());
  request.compute.erase(std::unique(request.compute.begin(), request.compute.end()),
                        request.compute.end());

  std::optional<SweepQuantity> refine = table ? table->refine : std::nullopt;
  if (args.refine) {
    refine = ParseQuantity(*args.refine);
    if (!refine)
      throw InputError("--refine " + *args.refine + ": allowed: topology, speeds or closed_loop");
  }
  if (refine) {
    request.refine = RefineRequest{*refine};
    if (table && table->refine_tolerance) request.refine->tolerance = *table->refine_tolerance;
    if (args.refine_tolerance) request.refine->tolerance = *args.refine_tolerance;
  } else if (args.refine_tolerance) {
    throw InputError("--refine-tolerance: allowed: only with --refine");
  }

  if (!args.drift_from.empty()) {
    for (std::size_t i = 0; i + 2 < args.drift_from.size(); i += 3) {
      const Eigen::Vector3d n(args.drift_from[i], args.drift_from[i + 1], args.drift_from[i + 2]);
      if (!std::isfinite(n.norm()) || !(n.norm() > 0.0))
        throw InputError("--drift-from: allowed: x,y,z, three finite numbers, not all zero");
      request.drift_from.push_back(n);
    }
  } else if (table) {
    request.drift_from = table->drift_from;
  }
  request.validate = args.validate;
  if (args.method != "auto")
    request.validate.method = ParseIntegrationMethod(args.method).value();  // by IsMember
  if (request.Computes(SweepQuantity::kValidate) && !(request.validate.t_end > 0.0))
    throw InputError(
        "--compute validate: no --t-end; allowed: --t-end T (s, after the settle "
        "time)");
  CheckRequest(request);
  return request;
}

// The `gyrophase sweep` words of the request for --emit (its shards add --shard, -o, --jobs).
std::vector<std::string> RequestArguments(const SweepArguments& args) {
  std::vector<std::string> w;
  if (args.scene->Path()) w.push_back(std::filesystem::absolute(*args.scene->Path()).string());
  for (const std::string& s : args.scene->Overrides()) w.insert(w.end(), {"--set", s});
  for (const std::string& v : args.vary) w.insert(w.end(), {"--vary", v});
  if (args.points)
    w.insert(w.end(), {"--points", std::filesystem::absolute(*args.points).string()});
  if (!args.compute.empty()) {
    std::string c;
    for (const std::string& q : args.compute) c += (c.empty() ? "" : ",") + q;
    w.insert(w.end(), {"--compute", c});
  }
  if (args.refine) w.insert(w.end(), {"--refine", *args.refine});
  if (args.refine_tolerance)
    w.insert(w.end(), {"--refine-tolerance", ShortestDecimal(*args.refine_tolerance)});
  for (std::size_t i = 0; i + 2 < args.drift_from.size(); i += 3)
    w.insert(w.end(), {"--drift-from", ShortestDecimal(args.drift_from[i]) + "," +
                                           ShortestDecimal(args.drift_from[i + 1]) + "," +
                                           ShortestDecimal(args.drift_from[i + 2])});
  const ValidationOptions& v = args.validate;
  if (v.t_end > 0.0) w.insert(w.end(), {"--t-end", ShortestDecimal(v.t_end)});
  const ValidationOptions defaults;
  if (v.window != defaults.window) w.insert(w.end(), {"--window", std::to_string(v.window)});
  if (v.dt) w.insert(w.end(), {"--dt", ShortestDecimal(*v.dt)});
  if (v.settle) w.insert(w.end(), {"--settle", ShortestDecimal(*v.settle)});
  if (v.spin_phase != defaults.spin_phase)
    w.insert(w.end(), {"--spin-phase", ShortestDecimal(v.spin_phase)});
  if (v.rtol != defaults.rtol) w.insert(w.end(), {"--rtol", ShortestDecimal(v.rtol)});
  if (args.method != "auto") w.insert(w.end(), {"--method", args.method});
  if (v.max_steps != defaults.max_steps)
    w.insert(w.end(), {"--max-steps", std::to_string(v.max_steps)});
  return w;
}

SweepProvenance ProvenanceOf(const SweepRequest& request, const SweepEvaluator& evaluator) {
  SweepProvenance p;
  p.version = GYROPHASE_VERSION;
  p.scene = evaluator.BaseScene().name;
  p.scene_sha256 = evaluator.BaseScene().sha256;
  p.overrides = request.overrides;
  p.request = CanonicalRequest(request, GYROPHASE_VERSION);
  p.request_hash = RequestHash(request, GYROPHASE_VERSION);
  return p;
}

// Whether `path` already holds the complete part of `shard` of this request (resume).
bool PartComplete(const std::string& path, const SweepProvenance& provenance, ShardSpec shard) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    const ParsedPart part = ParsePart(ReadInputFile(path, "a sweep part", kMaxPartFileBytes), path);
    return part.provenance.request_hash == provenance.request_hash &&
           part.part.shard.index == shard.index && part.part.shard.count == shard.count;
  } catch (const InputError&) {
    return false;  // damaged or another request's: computed again and replaced
  }
}

void Run(const SweepArguments& args) {
  if (args.jobs < 0) throw InputError("--jobs " + std::to_string(args.jobs) + ": allowed: N >= 1");
  const int jobs = args.jobs > 0 ? args.jobs : static_cast<int>(DefaultJobs());
  if (args.emit && args.shard)
    throw InputError(
        "--emit with --shard: allowed: one of them (--emit prints the script that "
        "runs every shard)");
  if (!args.emit && (args.shards || args.parts))
    throw InputError(std::string(args.shards ? "--shards" : "--parts") +
                     ": allowed: only with --emit parallel|slurm");
  if (args.emit && args.scene->Path() == "-")
    throw InputError(
        "--emit with SCENE '-': the shards cannot read standard input again; "
        "allowed: a scene file or the built-in scene");
  const std::optional<ShardSpec> shard =
      args.shard ? std::optional(ParseShard(*args.shard)) : std::nullopt;
  if (shard && !args.output)
    throw InputError("--shard " + *args.shard + ": no -o; allowed: -o PART.json (the part)");
  if (args.emit && !args.output)
    throw InputError("--emit: no -o; allowed: -o FILE.csv|FILE.json (the merged table)");
  if (args.output && !shard) FormatOf("-o", *args.output);
  if (args.plot->Given() && (shard || args.emit))
    throw InputError(std::string("--plot with ") + (shard ? "--shard" : "--emit") +
                     ": a part is not the whole table; allowed: gyrophase sweep-merge PARTS... "
                     "-o FILE --plot FIGURE");

  const SweepRequest request = BuildRequest(args);
  const SweepEvaluator evaluator(request);  // parses the base scene: --set errors here
  const SweepProvenance provenance = ProvenanceOf(request, evaluator);

  if (args.emit) {
    EmitRequest e;
    e.engine = *args.emit == "slurm" ? EmitEngine::kSlurm : EmitEngine::kParallel;
    e.executable = std::filesystem::read_symlink("/proc/self/exe").string();
    e.arguments = RequestArguments(args);
    e.shards = args.shards.value_or(DefaultJobs());
    if (e.shards < 1 || e.shards > kMaxShards)
      throw InputError("--shards " + std::to_string(e.shards) + ": allowed: 1..1000000");
    e.output = *args.output;
    e.parts = args.parts.value_or(*args.output + ".parts");
    e.request_hash = provenance.request_hash;
    WriteTextOutput("-", EmitScript(e));
    return;
  }

  if (shard) {
    if (PartComplete(*args.output, provenance, *shard)) {
      std::cout << "Shard " << shard->index << "/" << shard->count << ": " << *args.output
                << " is already complete for request " << provenance.request_hash.substr(0, 12)
                << "; skipped\n";
      return;
    }
    AtomicFile target(*args.output);  // a bad path fails before the work
    const SweepPart part = RunShard(evaluator, *shard, jobs);
    target.Write(PartJson(evaluator.Columns().All(), part, provenance));
    target.Commit();
    std::cout << "Shard " << shard->index << "/" << shard->count << ": points " << part.first_point
              << ".." << part.end_point << " of " << request.PointCount() << ", "
              << part.point_rows.size() + part.boundary_rows.size() << " rows -> " << *args.output
              << "\n";
    return;
  }

  std::optional<AtomicFile> target;
  if (args.output && *args.output != "-") target.emplace(*args.output);
  args.plot->Prepare();
  const std::vector<AtlasAxis> atlas_axes =
      args.plot->Given() ? AtlasAxesOf(request) : std::vector<AtlasAxis>{};
  const SweepPart part = RunShard(evaluator, {0, 1}, jobs);
  const std::vector<SweepRow> rows = Assemble({part});
  const auto& columns = evaluator.Columns().All();
  const TableFormat format = args.output ? FormatOf("-o", *args.output) : TableFormat::kCsv;
  const std::string text =
      format == TableFormat::kCsv ? SweepCsv(columns, rows) : SweepJson(columns, rows, provenance);
  std::string figure;
  if (args.plot->Given())
    figure = args.plot->Write(columns, rows, atlas_axes, evaluator.BaseScene());
  if (!target) {
    WriteTextOutput("-", text);
    if (!figure.empty()) Warnings() << figure;
    return;
  }
  target->Write(text);
  target->Commit();
  if (format == TableFormat::kCsv)
    WriteTextOutput(io::CsvSidecarPath(*args.output),
                    SweepCsvSidecar(*args.output, columns, rows, provenance));
  std::cout << "Sweep of scene '" << provenance.scene << "': " << request.PointCount()
            << " points, " << rows.size() << " rows (" << part.boundary_rows.size()
            << " boundaries) -> " << *args.output << "\n"
            << figure;
}

}  // namespace

void RegisterSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArguments>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "A parameter study: the scene at every point of a grid (--vary) or list (--points), "
      "computing closed_loop, speeds, topology, drift or validate, as one tidy CSV/JSON table "
      "(docs/sweep.md); --shard and --emit run it on GNU parallel or Slurm.");
  args->scene = std::make_unique<SceneCliOptions>(*cmd);
  cmd->add_option("--vary", args->vary,
                  "A scene key and its values: KEY=start:stop:count, "
                  "KEY=start:stop:count:log or KEY=[a,b,c]; repeatable (a grid, first key "
                  "slowest)")
      ->type_name("KEY=SPEC")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--points", args->points,
                  "A point list instead of --vary: CSV, a header of scene keys, one point per "
                  "line");
  cmd->add_option("--compute", args->compute,
                  "What to compute at each point: closed_loop, speeds, topology, drift, "
                  "validate (comma-separated)")
      ->delimiter(',');
  cmd->add_option("-o,--output", args->output,
                  "The table: FILE.csv or FILE.json ('-' or none: CSV on stdout); with "
                  "--shard the part, PART.json; with --emit the merged table");
  cmd->add_option("--jobs", args->jobs, "Threads (default: the machine's cores)");
  cmd->add_option("--refine", args->refine,
                  "Locate the boundaries between grid neighbours whose topology, speeds or "
                  "closed_loop signature differs, by bisection")
      ->check(CLI::IsMember({"topology", "speeds", "closed_loop"}));
  cmd->add_option("--refine-tolerance", args->refine_tolerance,
                  "Bisect until the bracket is this fraction of its grid spacing (default "
                  "1e-6)");
  cmd->add_option("--drift-from", args->drift_from,
                  "drift: a start point n0 in body axes, x,y,z; repeatable (default: the "
                  "scene's [spin] n)")
      ->delimiter(',')
      ->expected(3)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--t-end", args->validate.t_end, "validate: end time T, s");
  cmd->add_option("--window", args->validate.window,
                  "validate: spin periods per slow-state window (3..64)")
      ->capture_default_str();
  cmd->add_option("--dt", args->validate.dt, "validate: row interval, s");
  cmd->add_option("--settle", args->validate.settle, "validate: settle time, s");
  cmd->add_option("--spin-phase", args->validate.spin_phase, "validate: initial spin phase, rad")
      ->capture_default_str();
  cmd->add_option("--rtol", args->validate.rtol, "validate: relative tolerance, [1e-13, 1e-4]")
      ->capture_default_str();
  cmd->add_option("--method", args->method, "validate: auto, adams or bdf")
      ->check(CLI::IsMember({"auto", "adams", "bdf"}))
      ->capture_default_str();
  cmd->add_option("--max-steps", args->validate.max_steps, "validate: step budget")
      ->capture_default_str();
  cmd->add_option("--shard", args->shard,
                  "Run only the K-th of N slices of the points (0 <= K < N) and write its part "
                  "to -o; a complete part of the same request is kept (resume)")
      ->type_name("K/N");
  cmd->add_option("--emit", args->emit,
                  "Print a script that runs the shards: parallel (GNU parallel) or slurm (a job "
                  "array and the merge)")
      ->check(CLI::IsMember({"parallel", "slurm"}));
  cmd->add_option("--shards", args->shards, "--emit: the number of shards (default: the cores)");
  cmd->add_option("--parts", args->parts, "--emit: the folder of the parts (default: FILE.parts)");
  args->plot = std::make_unique<SweepPlotOptions>(*cmd);
  cmd->callback([args] { Run(*args); });
}

}  // namespace gyrophase::cli
