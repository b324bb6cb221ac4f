#pragma once
// One control channel of the suspension along a suspension axis ξ_i, paper (1.1), (1.4), (2.2).
//
//   V(p) = k0 + k1 v(p) = k0 (P + κG)/P,   κ = k1/k0,   T0 = sqrt(M/k0)
//   W(p) = p² V / (p² + V/M) = k0 T0² p² (P + κG) / [(1 + T0²p²)P + κG]      (1.4), (2.2)
//
// W is the closed-loop transfer function from the unbalance e to the suspension force
// (F = −Mg − W(p)e). An optional gain factor g multiplies W (gain-only anisotropy of §4:
// W_i = (1 + δ_i) W_1 with g = 1 + δ_i). Units: k0 in N/m, M in kg, W in N/m.

#include <array>
#include <complex>
#include <vector>

#include "model/polynomial.h"
#include "model/regulator.h"

namespace gyrophase {

struct ChannelParameters {
  double k0 = 1.0;       // passive stiffness
  double kappa = 100.0;  // k1/k0
  double gain = 1.0;     // multiplies W (gain-only anisotropy, §4); > 0
  RegulatorParameters regulator;
};

// The closed loop W(p) = gain · numerator(p) / characteristic(p) of one channel.
class Channel {
 public:
  Channel(const ChannelParameters& parameters, double mass);

  const ChannelParameters& Parameters() const { return parameters_; }
  const Regulator& Regulation() const { return regulator_; }
  double T0() const { return t0_; }

  // k0 T0² p² (P + κG), without the gain.
  const Polynomial& Numerator() const { return numerator_; }
  // (1 + T0² p²) P + κG: its roots are the closed-loop poles.
  const Polynomial& Characteristic() const { return characteristic_; }

  std::complex<double> V(std::complex<double> p) const;
  std::complex<double> W(std::complex<double> p) const;
  // W(jΩ) on the imaginary axis: the same value as W(p) at p = jΩ to rounding, with real
  // arithmetic only. With y = −Ω², P(jΩ) = Σ c_2m y^m + jΩ Σ c_2m+1 y^m: the even and odd
  // parts of the numerator and of the characteristic polynomial are four Horner chains in y,
  // run side by side; then one reciprocal of |D|² (Smith's division where |D| is outside
  // [1e-150, 1e150], so that |D|² cannot overflow or underflow). This is the inner loop of the
  // averaged equations' right-hand side.
  std::complex<double> W(double omega) const;

  // Same closed-loop dynamics (numerator and characteristic polynomials), gains aside.
  bool SameDynamics(const Channel& other) const;

 private:
  ChannelParameters parameters_;
  Regulator regulator_;
  double t0_;
  Polynomial numerator_;
  Polynomial characteristic_;
  // Rows from the highest power of y down: {numerator even, numerator odd, characteristic even,
  // characteristic odd} coefficients, zero where a part is shorter.
  std::vector<std::array<double, 4>> axis_terms_;
};

}  // namespace gyrophase
