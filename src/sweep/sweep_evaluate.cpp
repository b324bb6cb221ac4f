#include "sweep/sweep_evaluate.h"

#include <sstream>

#include "dynamics/full_rotor.h"
#include "dynamics/validation.h"
#include "io/scene_file.h"
#include "model/error.h"
#include "pipeline/scene_drift.h"
#include "pipeline/scene_energy.h"
#include "pipeline/scene_problem.h"
#include "pipeline/scene_suspension.h"
#include "pipeline/scene_validity.h"
#include "portrait/portrait.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase::sweep {
namespace {

constexpr const char* kError = "error";

// The row every row of a point starts from: its index and key values, result, status ok.
SweepRow PointRow(const SweepColumns& columns, const SweepRequest& request, std::size_t point,
                  SweepQuantity quantity) {
  SweepRow row = columns.EmptyRow();
  columns.Set(row, "point", static_cast<std::int64_t>(point));
  const std::vector<std::size_t> c = request.Coordinates(point);
  for (std::size_t i = 0; i < request.axes.size(); ++i) {
    const SweepValue& v = request.axes[i].values[c[i]];
    columns.Set(row, request.axes[i].key, v.number ? SweepCell(*v.number) : SweepCell(v.toml));
  }
  columns.Set(row, "result", std::string(ToString(quantity)));
  columns.Set(row, "status", std::string("ok"));
  return row;
}

char VerdictLetter(StabilityVerdict v) {
  switch (v) {
    case StabilityVerdict::kStable:
      return 's';
    case StabilityVerdict::kMarginal:
      return 'm';
    case StabilityVerdict::kUnstable:
      break;
  }
  return 'u';
}

std::string ClosedLoop(const Scene& scene, const SweepColumns& columns, const SweepRow& base,
                       std::vector<SweepRow>* rows) {
  const Suspension suspension = MakeSuspension(scene);
  std::string signature;
  const char* axes[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    const ClosedLoopStability s = AnalyzeClosedLoop(suspension.Axis(static_cast<int>(i)));
    signature += VerdictLetter(s.verdict);
    if (!rows) continue;
    SweepRow row = base;
    columns.Set(row, "axis", std::string(axes[i]));
    columns.Set(row, "verdict", std::string(ToString(s.verdict)));
    columns.Set(row, "margin", s.margin);
    columns.Set(row, "poles", static_cast<std::int64_t>(s.poles.size()));
    rows->push_back(std::move(row));
  }
  return signature;
}

std::string Speeds(const Scene& scene, const SweepColumns& columns, const SweepRow& base,
                   std::vector<SweepRow>* rows) {
  const Suspension suspension = MakeSuspension(scene);
  const SpinUpAnalysis a = AnalyzeSpinUp(suspension, {scene.spin.rho, scene.spin.sigma});
  bool holds = true;
  for (const ClosedLoopStability& s : a.closed_loop)
    holds = holds && s.verdict != StabilityVerdict::kUnstable;
  int stable = 0, unstable = 0, semi = 0;
  for (const StationarySpeed& s : a.speeds) {
    stable += s.stability == SpeedStability::kStable;
    unstable += s.stability == SpeedStability::kUnstable;
    semi += s.stability == SpeedStability::kSemiStable;
  }
  std::string signature = std::to_string(stable) + "s" + std::to_string(unstable) + "u";
  if (semi > 0) signature += std::to_string(semi) + "t";
  if (!holds) signature += "-invalid";
  if (!rows) return signature;
  SweepRow head = base;
  columns.Set(head, "speeds", static_cast<std::int64_t>(a.speeds.size()));
  columns.Set(head, "stable_speeds", static_cast<std::int64_t>(holds ? stable : 0));
  columns.Set(head, "suspension_holds", holds);
  if (a.speeds.empty()) {
    if (a.torque_vanishes)
      columns.Set(head, "message",
                  std::string("Im N1(jΩ) vanishes identically: no spin torque, every speed is "
                              "stationary"));
    rows->push_back(std::move(head));
    return signature;
  }
  for (std::size_t i = 0; i < a.speeds.size(); ++i) {
    const StationarySpeed& s = a.speeds[i];
    SweepRow row = head;
    columns.Set(row, "speed", static_cast<std::int64_t>(i));
    columns.Set(row, "omega", s.omega);
    columns.Set(row, "stability",
                holds ? std::string(ToString(s.stability)) : std::string("invalid"));
    columns.Set(row, "multiplicity", static_cast<std::int64_t>(s.multiplicity));
    columns.Set(row, "slope", s.slope);
    columns.Set(row, "regime_valid", ValidityAtSpeed(scene, suspension, s.omega).AllOk());
    rows->push_back(std::move(row));
  }
  return signature;
}

std::string Topology(const Scene& scene, const SweepColumns& columns, const SweepRow& base,
                     std::vector<SweepRow>* rows) {
  PortraitOptions options;
  options.orbits_per_family = 0;
  const Portrait p = TracePortrait(EnergyFromScene(scene), options);
  std::int64_t minima = 0, maxima = 0, saddles = 0, homoclinic = 0, heteroclinic = 0;
  std::int64_t centre_families = 0, seam_families = 0;
  for (const Equilibrium& e : p.equilibria.equilibria) {
    minima += e.type == EquilibriumType::kMinimum;
    maxima += e.type == EquilibriumType::kMaximum;
    saddles += e.type == EquilibriumType::kSaddle;
  }
  for (const Separatrix& s : p.separatrices) (s.homoclinic ? homoclinic : heteroclinic) += 1;
  for (const OrbitFamily& f : p.reeb_graph.families)
    (f.orbit_class == OrbitClass::kSeam ? seam_families : centre_families) += 1;
  const auto circles = static_cast<std::int64_t>(p.equilibria.circles.size());
  std::string signature = std::to_string(minima + maxima) + "c" + std::to_string(saddles) + "s";
  if (homoclinic > 0 && heteroclinic == 0) signature += "-hom";
  if (heteroclinic > 0 && homoclinic == 0) signature += "-het";
  if (homoclinic > 0 && heteroclinic > 0) signature += "-mix";
  if (seam_families > 0) signature += "-seam";
  if (circles > 0) signature += "-" + std::to_string(circles) + "circ";
  if (!rows) return signature;
  SweepRow row = base;
  columns.Set(row, "signature", signature);
  columns.Set(row, "minima", minima);
  columns.Set(row, "maxima", maxima);
  columns.Set(row, "saddles", saddles);
  columns.Set(row, "circles", circles);
  columns.Set(row, "homoclinic", homoclinic);
  columns.Set(row, "heteroclinic", heteroclinic);
  columns.Set(row, "centre_families", centre_families);
  columns.Set(row, "seam_families", seam_families);
  rows->push_back(std::move(row));
  return signature;
}

void Drift(const Scene& scene, const SweepRequest& request, const SweepColumns& columns,
           const SweepRow& base, std::vector<SweepRow>& rows) {
  std::vector<std::optional<Eigen::Vector3d>> starts(request.drift_from.begin(),
                                                     request.drift_from.end());
  if (starts.empty()) starts.emplace_back();
  for (std::size_t i = 0; i < starts.size(); ++i) {
    SweepRow row = base;
    columns.Set(row, "start", static_cast<std::int64_t>(i));
    try {
      const SceneDrift d = DriftOfScene(scene, starts[i]);
      const OrbitDrift& o = d.drift;
      columns.Set(row, "nx", o.n0.x());
      columns.Set(row, "ny", o.n0.y());
      columns.Set(row, "nz", o.n0.z());
      columns.Set(row, "start_kind", std::string(ToString(o.start)));
      if (o.orbit) columns.Set(row, "orbit_class", std::string(ToString(o.orbit->orbit_class)));
      if (o.period) columns.Set(row, "period", *o.period);
      if (o.mean_sigma_rate) columns.Set(row, "mean_sigma_rate", *o.mean_sigma_rate);
      columns.Set(row, "periodic_amplitude", o.PeriodicAmplitude());
    } catch (const SceneError&) {
      throw;
    } catch (const InputError& e) {
      columns.Set(row, "status", std::string(kError));
      columns.Set(row, "message", std::string(e.what()));
    }
    rows.push_back(std::move(row));
  }
}

void Validation(const Scene& scene, const SweepRequest& request, const SweepColumns& columns,
                const SweepRow& base, std::vector<SweepRow>& rows) {
  const Validity validity = ValidityOfScene(scene, ValidityScope::kRotor);
  if (!validity.SuspensionHolds())
    throw InputError(
        "validate: an axis of the suspension is unstable, so the un-averaged rotor runs away; "
        "allowed: a point where the suspension holds the rotor");
  const SceneProblem problem = MakeSceneProblem(scene);
  const FullRotorEquations full(scene.rotor, scene.suspension);
  const ValidationResult r =
      Validate(full, problem.equations, {problem.initial.K, problem.initial.n}, request.validate);
  SweepRow row = base;
  columns.Set(row, "max_rel_error_L", r.max_rel_error_L);
  columns.Set(row, "max_error_rho", r.max_error_rho);
  columns.Set(row, "max_error_sigma", r.max_error_sigma);
  columns.Set(row, "max_error_n", r.max_error_n);
  columns.Set(row, "full_delta_sigma", r.full.delta_sigma);
  columns.Set(row, "averaged_delta_sigma", r.averaged.delta_sigma);
  rows.push_back(std::move(row));
}

}  // namespace

SweepEvaluator::SweepEvaluator(const SweepRequest& request)
    : request_(request),
      columns_(request),
      base_(ParseScene(request.scene_text, request.scene_source, request.overrides)) {}

Scene SweepEvaluator::SceneAt(std::size_t point, std::optional<std::size_t> axis,
                              double value) const {
  std::vector<std::string> overrides = request_.overrides;
  std::vector<std::string> values = request_.PointOverrides(point);
  if (axis) values[*axis] = request_.axes[*axis].key + "=" + ShortestDecimal(value);
  overrides.insert(overrides.end(), values.begin(), values.end());
  return ParseScene(request_.scene_text, request_.scene_source, overrides, "--vary");
}

PointResult SweepEvaluator::Evaluate(std::size_t point) const {
  const Scene scene = SceneAt(point);
  PointResult result;
  for (SweepQuantity q : request_.compute) {
    const SweepRow base = PointRow(columns_, request_, point, q);
    const std::size_t first = result.rows.size();
    std::string signature;
    try {
      switch (q) {
        case SweepQuantity::kClosedLoop:
          signature = ClosedLoop(scene, columns_, base, &result.rows);
          break;
        case SweepQuantity::kSpeeds:
          signature = Speeds(scene, columns_, base, &result.rows);
          break;
        case SweepQuantity::kTopology:
          signature = Topology(scene, columns_, base, &result.rows);
          break;
        case SweepQuantity::kDrift:
          Drift(scene, request_, columns_, base, result.rows);
          break;
        case SweepQuantity::kValidate:
          Validation(scene, request_, columns_, base, result.rows);
          break;
      }
    } catch (const SceneError&) {
      throw;
    } catch (const InputError& e) {
      result.rows.resize(first);
      SweepRow row = base;
      columns_.Set(row, "status", std::string(kError));
      columns_.Set(row, "message", std::string(e.what()));
      result.rows.push_back(std::move(row));
      signature = kError;
    }
    if (request_.refine && request_.refine->quantity == q) result.signature = signature;
  }
  return result;
}

std::string SweepEvaluator::SignatureAt(std::size_t point, std::optional<std::size_t> axis,
                                        double value) const {
  const Scene scene = SceneAt(point, axis, value);
  const SweepRow unused;
  try {
    switch (request_.refine->quantity) {
      case SweepQuantity::kClosedLoop:
        return ClosedLoop(scene, columns_, unused, nullptr);
      case SweepQuantity::kSpeeds:
        return Speeds(scene, columns_, unused, nullptr);
      case SweepQuantity::kTopology:
        return Topology(scene, columns_, unused, nullptr);
      case SweepQuantity::kDrift:
      case SweepQuantity::kValidate:
        break;
    }
  } catch (const SceneError&) {
    throw;
  } catch (const InputError&) {
    return kError;
  }
  throw std::logic_error("sweep: no signature for " +
                         std::string(ToString(request_.refine->quantity)));
}

}  // namespace gyrophase::sweep
