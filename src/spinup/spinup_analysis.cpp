#include "spinup/spinup_analysis.h"

#include <cmath>
#include <limits>

#include "model/real_roots.h"
#include "spinup/closed_forms.h"

namespace gyrophase {

std::string_view ToString(SpeedStability s) {
  switch (s) {
    case SpeedStability::kStable:
      return "stable";
    case SpeedStability::kUnstable:
      return "unstable";
    case SpeedStability::kSemiStable:
      return "semi-stable (degenerate double zero)";
  }
  return "?";
}

std::string_view ToString(TorqueEffect e) {
  switch (e) {
    case TorqueEffect::kSpinUp:
      return "spin-up";
    case TorqueEffect::kBraking:
      return "braking";
    case TorqueEffect::kNone:
      return "none";
  }
  return "?";
}

std::vector<const StationarySpeed*> SpinUpAnalysis::StableSpeeds() const {
  std::vector<const StationarySpeed*> stable;
  for (const auto& s : speeds)
    if (s.stable) stable.push_back(&s);
  return stable;
}

namespace {

// Im N1 < 0 spins up (L' > 0), Im N1 > 0 brakes.
TorqueEffect EffectOfSign(int sign_of_im_n1) {
  return sign_of_im_n1 < 0   ? TorqueEffect::kSpinUp
         : sign_of_im_n1 > 0 ? TorqueEffect::kBraking
                             : TorqueEffect::kNone;
}

// The positive roots of p, with the signs of p between them on (0, inf). Im N1(jΩ) is odd in
// Ω (docs/model.md §2: Im PḠ is odd, |Den|² even), so with the origin factored out p is even:
// p(Ω) = q(Ω²) exactly (its odd coefficients are exact zeros), and isolating the roots of q
// halves the degree.
RealRootIsolation PositiveRoots(const Polynomial& p) {
  const auto& c = p.Coefficients();
  bool even = true;
  for (size_t k = 1; k < c.size(); k += 2) even = even && c[k] == 0.0;
  RealRootIsolation iso;
  if (even) {
    std::vector<double> q;
    for (size_t k = 0; k < c.size(); k += 2) q.push_back(c[k]);
    const RealRootIsolation in_u =
        IsolateRealRoots(Polynomial(q), 0.0, std::numeric_limits<double>::max());
    iso.interval_signs = in_u.interval_signs;
    for (RealRoot r : in_u.roots) {
      r.value = std::sqrt(r.value);
      r.lower = std::nextafter(std::sqrt(r.lower), 0.0);  // outward after the rounded sqrt
      r.upper = std::nextafter(std::sqrt(r.upper), std::numeric_limits<double>::infinity());
      iso.roots.push_back(r);
    }
    return iso;
  }
  return IsolateRealRoots(p, 0.0, std::numeric_limits<double>::max());
}

}  // namespace

SpinUpAnalysis AnalyzeSpinUp(const Suspension& suspension, const SpinUpOptions& options) {
  SpinUpAnalysis a;
  a.options = options;
  a.isotropic = suspension.IsIsotropic();
  for (int i = 0; i < 3; ++i)
    a.closed_loop[static_cast<size_t>(i)] = AnalyzeClosedLoop(suspension.Axis(i));
  a.torque = MakeSpinTorque(suspension, options.rho, options.sigma);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (a.torque.numerator.IsZero()) {
    a.torque_vanishes = true;
    a.bands.push_back({0.0, kInf, TorqueEffect::kNone});
    return a;
  }
  // Ω = 0 is always a zero (W ∝ p²); only the positive zeros are stationary speeds.
  const RealRootIsolation iso = PositiveRoots(a.torque.numerator.FactorOutOrigin().second);
  const size_t first = 0;
  double from = 0.0;
  for (size_t i = first; i < iso.roots.size(); ++i) {
    const RealRoot& r = iso.roots[i];
    // FactorOutOrigin removed Ω^k; its sign for Ω > 0 is +, so the interval signs hold as is.
    const int below = iso.interval_signs[i], above = iso.interval_signs[i + 1];
    StationarySpeed s;
    s.omega = r.value;
    s.lower = r.lower;
    s.upper = r.upper;
    s.multiplicity = r.multiplicity;
    s.stability = below == above ? SpeedStability::kSemiStable
                  : below < 0    ? SpeedStability::kStable
                                 : SpeedStability::kUnstable;
    s.stable = s.stability == SpeedStability::kStable;
    s.slope = r.multiplicity == 1 ? a.torque.SlopeAtZero(r.value) : 0.0;
    a.speeds.push_back(s);
    a.bands.push_back({from, r.value, EffectOfSign(below)});
    from = r.value;
  }
  a.bands.push_back({from, kInf, EffectOfSign(iso.interval_signs.back())});
  if (a.isotropic) a.closed_forms = ClosedFormSpeeds(suspension.Axis(0).Parameters().regulator);
  return a;
}

}  // namespace gyrophase
