#include "spinup/spin_torque.h"

#include <cmath>

namespace gyrophase {

double SpinTorque::Denominator(double omega) const {
  double d = 1.0;
  for (const Polynomial& p : denominators) d *= p(omega);
  return d;
}

double SpinTorque::SlopeAtZero(double omega) const {
  return numerator.Derivative()(omega) / Denominator(omega);
}

SpinTorque MakeSpinTorque(const Suspension& suspension, double rho, double sigma) {
  const auto weights = N1Weights(rho, sigma);
  // Distinct dynamics, each with its summed weight a_i g_i.
  std::vector<const Channel*> dynamics;
  std::vector<double> weight;
  for (int i = 0; i < 3; ++i) {
    const Channel& ch = suspension.Axis(i);
    const double w = weights[static_cast<size_t>(i)] * ch.Parameters().gain;
    size_t c = 0;
    while (c < dynamics.size() && !dynamics[c]->SameDynamics(ch)) ++c;
    if (c == dynamics.size()) {
      dynamics.push_back(&ch);
      weight.push_back(0.0);
    }
    weight[c] += w;
  }
  SpinTorque torque;
  // Im(Num Den̄) = −k0 κ T0⁴ Ω⁴ Im(PḠ) (docs/model.md §2): the identical cancellation of the
  // |P|² and κ²|G|² terms is done algebraically, so no rounding residue can leave spurious
  // coefficients (and spurious roots) behind.
  std::vector<Polynomial> im_cross;
  for (const Channel* ch : dynamics) {
    const auto [pr, pi] = ch->Regulation().P.OnImaginaryAxis();
    const auto [gr, gi] = ch->Regulation().G.OnImaginaryAxis();
    const auto& c = ch->Parameters();
    const double t04 = std::pow(ch->T0(), 4);
    im_cross.push_back(Polynomial::Monomial(-c.k0 * c.kappa * t04, 4) * (pi * gr - pr * gi));
    const auto [dr, di] = ch->Characteristic().OnImaginaryAxis();
    torque.denominators.push_back(dr * dr + di * di);
  }
  for (size_t c = 0; c < dynamics.size(); ++c) {
    if (weight[c] == 0.0) continue;
    Polynomial term = weight[c] * im_cross[c];
    for (size_t k = 0; k < dynamics.size(); ++k)
      if (k != c) term = term * torque.denominators[k];
    torque.numerator = torque.numerator + term;
  }
  return torque;
}

}  // namespace gyrophase
