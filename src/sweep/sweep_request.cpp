#include "sweep/sweep_request.h"

#include <array>
#include <nlohmann/json.hpp>
#include <set>

#include "io/sha256.h"
#include "model/error.h"

namespace gyrophase::sweep {
namespace {

constexpr std::array<std::string_view, 5> kNames = {"closed_loop", "speeds", "topology", "drift",
                                                    "validate"};

std::string_view SpacingName(AxisSpacing s) {
  switch (s) {
    case AxisSpacing::kLinear:
      return "linear";
    case AxisSpacing::kLog:
      return "log";
    case AxisSpacing::kList:
      break;
  }
  return "list";
}

}  // namespace

std::string_view ToString(SweepQuantity q) { return kNames[static_cast<std::size_t>(q)]; }

std::optional<SweepQuantity> ParseQuantity(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<SweepQuantity>(i);
  return std::nullopt;
}

std::size_t SweepRequest::PointCount() const {
  if (axes.empty()) return 0;
  if (list) return axes.front().values.size();
  std::size_t n = 1;
  for (const SweepAxis& a : axes) n *= a.values.size();  // CheckRequest bounds the product
  return n;
}

std::vector<std::size_t> SweepRequest::Coordinates(std::size_t point) const {
  std::vector<std::size_t> c(axes.size(), point);
  if (list) return c;
  for (std::size_t i = axes.size(); i-- > 0;) {
    c[i] = point % axes[i].values.size();
    point /= axes[i].values.size();
  }
  return c;
}

std::vector<std::string> SweepRequest::PointOverrides(std::size_t point) const {
  const std::vector<std::size_t> c = Coordinates(point);
  std::vector<std::string> out;
  out.reserve(axes.size());
  for (std::size_t i = 0; i < axes.size(); ++i)
    out.push_back(axes[i].key + "=" + axes[i].values[c[i]].toml);
  return out;
}

bool SweepRequest::Computes(SweepQuantity q) const {
  for (SweepQuantity c : compute)
    if (c == q) return true;
  return false;
}

void CheckRequest(const SweepRequest& request) {
  if (request.axes.empty())
    throw InputError(
        "sweep: nothing varies; allowed: at least one --vary KEY=SPEC, a --points FILE.csv or a "
        "[sweep] vary list");
  if (request.compute.empty())
    throw InputError(
        "sweep: nothing to compute; allowed: --compute WHAT[,WHAT...] with WHAT one of " +
        std::string(kQuantityNames));
  std::set<std::string> keys;
  for (const SweepAxis& a : request.axes)
    if (!keys.insert(a.key).second)
      throw InputError("sweep: the key " + a.key +
                       " varies twice; allowed: each key in one --vary (or one column)");
  if (request.list) {
    for (const SweepAxis& a : request.axes)
      if (a.values.size() != request.axes.front().values.size())
        throw InputError("sweep: the point list's columns differ in length (internal)");
  } else {
    std::size_t n = 1;
    for (const SweepAxis& a : request.axes) {
      if (a.values.empty()) throw InputError("sweep: --vary " + a.key + " has no values");
      if (n > kMaxSweepPoints / a.values.size())
        throw InputError(
            "sweep: the grid of the --vary axes has more than 10000000 points; "
            "allowed: at most 10000000 (split it with --shard or coarsen it)");
      n *= a.values.size();
    }
  }
  if (request.PointCount() > kMaxSweepPoints)
    throw InputError("sweep: more than 10000000 points; allowed: at most 10000000");
  if (request.refine) {
    if (request.list)
      throw InputError("--refine " + std::string(ToString(request.refine->quantity)) +
                       ": a point list has no neighbours; allowed: --refine with --vary grids");
    if (request.refine->quantity != SweepQuantity::kTopology &&
        request.refine->quantity != SweepQuantity::kSpeeds &&
        request.refine->quantity != SweepQuantity::kClosedLoop)
      throw InputError("--refine " + std::string(ToString(request.refine->quantity)) +
                       ": allowed: topology, speeds or closed_loop");
    if (!request.Computes(request.refine->quantity))
      throw InputError("--refine " + std::string(ToString(request.refine->quantity)) +
                       ": it is not computed; allowed: a quantity of --compute");
    if (!(request.refine->tolerance > 0.0 && request.refine->tolerance < 1.0))
      throw InputError("--refine-tolerance " + std::to_string(request.refine->tolerance) +
                       ": allowed: a fraction of the grid spacing in (0, 1)");
    bool numeric = false;
    for (const SweepAxis& a : request.axes) {
      bool all = a.values.size() > 1;
      for (const SweepValue& v : a.values) all = all && v.number.has_value();
      numeric = numeric || all;
    }
    if (!numeric)
      throw InputError(
          "--refine: no --vary axis has two or more numbers; allowed: a numeric axis "
          "to bisect along");
  }
  if (request.Computes(SweepQuantity::kValidate)) ValidateValidationOptions(request.validate);
}

std::string CanonicalRequest(const SweepRequest& request, std::string_view version) {
  nlohmann::json j;
  j["gyrophase"] = version;
  j["scene_sha256"] = io::Sha256Hex(std::span(
      reinterpret_cast<const std::uint8_t*>(request.scene_text.data()), request.scene_text.size()));
  j["set"] = request.overrides;
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepAxis& a : request.axes) {
    nlohmann::json values = nlohmann::json::array();
    for (const SweepValue& v : a.values) values.push_back(v.toml);
    axes.push_back({{"key", a.key}, {"spacing", SpacingName(a.spacing)}, {"values", values}});
  }
  j["axes"] = axes;
  j["points"] = request.list ? "list" : "grid";
  if (request.list) j["points_sha256"] = request.points_sha256;
  nlohmann::json compute = nlohmann::json::array();
  for (SweepQuantity q : request.compute) compute.push_back(ToString(q));
  j["compute"] = compute;
  if (request.Computes(SweepQuantity::kDrift)) {
    nlohmann::json from = nlohmann::json::array();
    for (const Eigen::Vector3d& n : request.drift_from) from.push_back({n.x(), n.y(), n.z()});
    j["drift_from"] = from;
  }
  if (request.Computes(SweepQuantity::kValidate)) {
    const ValidationOptions& o = request.validate;
    nlohmann::json v;
    v["t_end"] = o.t_end;
    v["settle"] = o.settle ? nlohmann::json(*o.settle) : nlohmann::json();
    v["window"] = o.window;
    v["dt"] = o.dt ? nlohmann::json(*o.dt) : nlohmann::json();
    v["spin_phase"] = o.spin_phase;
    v["rtol"] = o.rtol;
    v["method"] = !o.method ? std::string("auto") : std::string(ToString(*o.method));
    v["max_steps"] = o.max_steps;
    v["samples_per_period"] = o.samples_per_period;
    j["validate"] = v;
  }
  if (request.refine)
    j["refine"] = {{"quantity", ToString(request.refine->quantity)},
                   {"tolerance", request.refine->tolerance}};
  return j.dump();
}

std::string RequestHash(const SweepRequest& request, std::string_view version) {
  const std::string text = CanonicalRequest(request, version);
  return io::Sha256Hex(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace gyrophase::sweep
