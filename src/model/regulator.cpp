#include "model/regulator.h"

#include <string>

#include "model/error.h"

namespace gyrophase {

std::string_view ToString(RegulatorKind kind) {
  switch (kind) {
    case RegulatorKind::kPassive:
      return "passive";
    case RegulatorKind::kStatic:
      return "static";
    case RegulatorKind::kAstatic:
      return "astatic";
    case RegulatorKind::kRational:
      return "rational";
  }
  return "?";
}

namespace {

// 1 + a p
Polynomial Lead(double a) { return Polynomial({1.0, a}); }

// The static regulator of (2.4); a stage with a zero time constant is the constant 1.
Regulator StaticRegulator(const RegulatorParameters& r) {
  return {Lead(r.tau) * Lead(r.T1), Lead(r.eps * r.tau) * Lead(r.eps * r.T1) * Lead(r.T)};
}

void Check(bool ok, const std::string& what) {
  if (!ok) throw InputError("regulator: " + what);
}

}  // namespace

Regulator MakeRegulator(const RegulatorParameters& r) {
  Regulator v;
  switch (r.kind) {
    case RegulatorKind::kPassive:
      v = {Polynomial(), Polynomial({1.0})};
      break;
    case RegulatorKind::kStatic:
    case RegulatorKind::kAstatic:
      Check(r.tau >= 0 && r.T >= 0 && r.T1 >= 0, "time constants must be >= 0");
      Check(r.eps > 0 && r.eps < 1, "eps must lie in (0, 1)");
      v = StaticRegulator(r);
      if (r.kind == RegulatorKind::kAstatic) {
        Check(r.T3 > 0, "T3 must be > 0");
        v.G = v.G * Lead(r.T3);
        v.P = v.P * Polynomial::Monomial(r.T3, 1);
      }
      break;
    case RegulatorKind::kRational:
      v = {Polynomial(r.numerator), Polynomial(r.denominator)};
      Check(!v.P.IsZero(), "the denominator must not be zero");
      Check(v.P.Degree() >= v.G.Degree(), "the denominator's degree must be >= the numerator's");
      break;
  }
  if (r.filter) {
    const SelectiveFilter& f = *r.filter;
    Check(f.Q > 0 && f.T4 > 0 && f.n0 >= 0, "filter needs Q > 0, T4 > 0, n0 >= 0");
    const Polynomial phi1({0.0, f.T4});                     // Φ1 = pT4
    const Polynomial phi2({1.0, f.T4 / f.Q, f.T4 * f.T4});  // Φ2 = 1 + pT4/Q + p²T4²
    v = {v.G * phi2, v.P * phi2 + f.n0 * (v.G * phi1)};     // (2.12)
  }
  return v;
}

}  // namespace gyrophase
