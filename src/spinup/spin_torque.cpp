#include "spinup/spin_torque.h"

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
  std::vector<Polynomial> im_cross;  // Im(Num Den̄) on the imaginary axis
  for (const Channel* ch : dynamics) {
    const auto [nr, ni] = ch->Numerator().OnImaginaryAxis();
    const auto [dr, di] = ch->Characteristic().OnImaginaryAxis();
    im_cross.push_back(ni * dr - nr * di);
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
