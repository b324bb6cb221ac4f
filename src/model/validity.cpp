#include "model/validity.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace gyrophase {
namespace {

AveragingCheck Check(AveragingQuantity quantity, double value, double bound) {
  return {quantity, value, bound, value <= bound};
}

// The largest relative change of the suspension's response over the band Ω ± ν:
// max over axes and ± of |W_i(j(Ω ± ν)) − W_i(jΩ)|, over max_i |W_i(jΩ)|; +inf where W is
// not finite there (a pole on the band).
double ResponseChange(const Suspension& suspension, double omega, double nu) {
  double change = 0.0, size = 0.0;
  for (const Channel& axis : suspension.Channels()) {
    const std::complex<double> at_spin = axis.W(omega);
    size = std::max(size, std::abs(at_spin));
    for (double side : {omega - nu, omega + nu})
      change = std::max(change, std::abs(axis.W(side) - at_spin));
  }
  const double ratio = change / size;
  return std::isfinite(ratio) ? ratio : std::numeric_limits<double>::infinity();
}

}  // namespace

std::string_view ToString(AveragingQuantity quantity) {
  switch (quantity) {
    case AveragingQuantity::kInertiaSplitting:
      return "inertia_splitting";
    case AveragingQuantity::kNutationRate:
      return "nutation_rate";
    case AveragingQuantity::kPrecessionRate:
      return "precession_rate";
    case AveragingQuantity::kSpinUpRate:
      return "spin_up_rate";
    case AveragingQuantity::kSuspensionBandwidth:
      return "suspension_bandwidth";
  }
  return "?";
}

bool Validity::SuspensionHolds() const {
  if (!suspension_used) return true;
  return std::none_of(closed_loop.begin(), closed_loop.end(), [](const ClosedLoopStability& s) {
    return s.verdict == StabilityVerdict::kUnstable;
  });
}

bool Validity::AllOk() const {
  if (suspension_used)
    for (const ClosedLoopStability& s : closed_loop)
      if (!s.stable) return false;
  return std::all_of(checks.begin(), checks.end(), [](const AveragingCheck& c) { return c.ok; });
}

Validity AssessValidity(const Suspension* suspension, const ValidityOptions& o) {
  Validity v;
  v.suspension_used = suspension != nullptr;
  if (suspension)
    for (int i = 0; i < 3; ++i)
      v.closed_loop[static_cast<size_t>(i)] = AnalyzeClosedLoop(suspension->Axis(i));
  if (!o.omega) return v;
  const double omega = *o.omega;
  v.omega = omega;
  const double L = o.mean_inertia * omega;
  const Eigen::Vector3d inverse = o.inertia.cwiseInverse();
  const double nutation = L * (inverse.maxCoeff() - inverse.minCoeff());  // rad/s
  const double precession = std::abs(o.gravity_moment) / L;               // rad/s
  v.checks.push_back(Check(AveragingQuantity::kInertiaSplitting,
                           (o.inertia.maxCoeff() - o.inertia.minCoeff()) / o.mean_inertia,
                           kMaxInertiaSplitting));
  v.checks.push_back(
      Check(AveragingQuantity::kNutationRate, nutation / omega, kMaxSlowToSpinRatio));
  v.checks.push_back(
      Check(AveragingQuantity::kPrecessionRate, precession / omega, kMaxSlowToSpinRatio));
  if (!suspension) return v;
  const double e2 = o.unbalance * o.unbalance;
  const std::complex<double> N1 = suspension->N(omega, o.rho, o.sigma).N1;
  const double spin_up = e2 * std::abs(N1.imag()) / L;  // rad/s
  v.checks.push_back(Check(AveragingQuantity::kSpinUpRate, spin_up / omega, kMaxSlowToSpinRatio));
  const double modulation =
      nutation + precession + e2 * (std::abs(N1.real()) + std::abs(N1.imag())) / L;
  v.modulation_rate = modulation;
  v.checks.push_back(Check(AveragingQuantity::kSuspensionBandwidth,
                           ResponseChange(*suspension, omega, modulation), kMaxResponseChange));
  return v;
}

}  // namespace gyrophase
