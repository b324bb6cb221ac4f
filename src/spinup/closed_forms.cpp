#include "spinup/closed_forms.h"

#include <cmath>
#include <complex>

namespace gyrophase {
namespace {

void AddIfReal(std::vector<ClosedFormSpeed>& out, const char* formula, double omega_squared,
               bool approximate) {
  if (omega_squared > 0 && std::isfinite(omega_squared))
    out.push_back({formula, std::sqrt(omega_squared), approximate});
}

}  // namespace

std::vector<ClosedFormSpeed> ClosedFormSpeeds(const RegulatorParameters& r) {
  std::vector<ClosedFormSpeed> out;
  const double tau = r.tau, T = r.T, eps = r.eps, T3 = r.T3;
  if (r.filter) {
    RegulatorParameters plain = r;
    plain.filter.reset();
    const Regulator v = MakeRegulator(plain);
    const auto& f = *r.filter;
    const std::complex<double> p(0.0, 1.0 / f.T4);
    const std::complex<double> P = v.P(p), G = v.G(p);
    const double im_pg = (P * std::conj(G)).imag();
    if (f.n0 > 0 && std::norm(G) > 0) {
      const double delta = im_pg / (f.Q * f.Q * 2.0 * f.n0 * std::norm(G));
      const double omega = (1.0 + delta) / f.T4;
      if (std::isfinite(omega))  // overflowing terms give no closed form (never NaN in JSON)
        out.push_back({"(2.14) filter: Ω ≈ (1 + Δ)/T4, Δ = Q⁻² Im PḠ/(2 n0 |G|²)", omega, true});
    }
    return out;
  }
  const bool t1_zero = r.T1 == 0.0, t1_equals_t = r.T1 == r.T;
  if (r.kind == RegulatorKind::kStatic && t1_zero)
    AddIfReal(out, "(2.10), T1 = 0: Ω1² = (τ(1−ε) − T)/(τ²Tε)",
              (tau * (1 - eps) - T) / (tau * tau * T * eps), false);
  if (r.kind == RegulatorKind::kStatic && t1_equals_t)
    AddIfReal(out, "(2.10), T1 = T: Ω1² = (τ(1−ε) − εT)/(τ²Tε²)",
              (tau * (1 - eps) - eps * T) / (tau * tau * T * eps * eps), false);
  if (r.kind == RegulatorKind::kAstatic && t1_equals_t) {
    // 1 + b u + c u² = 0 with u = Ω², (2.9) corrected.
    const double b = (1 - eps) * (tau * T * eps - tau * T3) + (tau * tau + T * T3) * eps;
    const double c = tau * tau * T3 * T * eps * eps;
    const double disc = b * b - 4 * c;
    if (disc >= 0) {
      const double q = -0.5 * (b - std::sqrt(disc));  // b < 0 for a working regulator
      AddIfReal(out, "(2.9), T1 = T: Ω0, the smaller zero", 1.0 / q, false);
      AddIfReal(out, "(2.9), T1 = T: Ω1, the larger zero", q / c, false);
    }
    AddIfReal(out, "(2.11): Ω0² ≈ [T3(τ − ετ − εT)]⁻¹ for T3 ≫ τ, T",
              1.0 / (T3 * (tau - eps * tau - eps * T)), true);
  }
  return out;
}

}  // namespace gyrophase
