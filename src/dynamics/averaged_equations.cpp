#include "dynamics/averaged_equations.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "model/error.h"

namespace gyrophase {
namespace {

void Require(bool ok, const char* key, double value, const char* allowed) {
  if (ok) return;
  std::ostringstream msg;
  msg.precision(10);
  msg << "[rotor] " << key << " = " << value << "; allowed: " << allowed;
  throw InputError(msg.str());
}

void CheckRotor(const RotorParameters& r) {
  for (int i = 0; i < 3; ++i)
    Require(r.inertia[i] > 0.0 && std::isfinite(r.inertia[i]), "inertia (a moment)", r.inertia[i],
            "moments > 0 (kg·m²)");
  Require(r.mean_inertia > 0.0 && std::isfinite(r.mean_inertia), "mean inertia I0", r.mean_inertia,
          "I0 > 0 (kg·m²)");
  Require(r.unbalance >= 0.0 && std::isfinite(r.unbalance), "unbalance", r.unbalance, "e >= 0 (m)");
  Require(r.mass >= 0.0 && std::isfinite(r.mass), "mass", r.mass, "M >= 0 (kg)");
  Require(r.unbalance_direction.norm() > 0.0 && r.unbalance_direction.allFinite(),
          "|unbalance_direction|", r.unbalance_direction.norm(), "a finite non-zero vector");
}

}  // namespace

AveragedEquations::AveragedEquations(const RotorParameters& rotor, Suspension suspension)
    : rotor_(rotor), suspension_(std::move(suspension)) {
  CheckRotor(rotor_);
  rotor_.unbalance_direction.normalize();
  isotropic_ = suspension_.IsIsotropic();
  inverse_inertia_ = rotor_.inertia.cwiseInverse();
  inverse_mean_inertia_ = 1.0 / rotor_.mean_inertia;
  gravity_moment_ = rotor_.mass * rotor_.gravity * rotor_.unbalance;
}

std::array<std::complex<double>, 3> AveragedEquations::W(double omega) const {
  if (isotropic_) {
    const std::complex<double> w = suspension_.Axis(0).W(omega);
    return {w, w, w};
  }
  return {suspension_.Axis(0).W(omega), suspension_.Axis(1).W(omega), suspension_.Axis(2).W(omega)};
}

EnergyCoefficients AveragedEquations::Coefficients(double L, double cos_rho, double re_n1) const {
  EnergyCoefficients c;
  c.inertia = rotor_.inertia;
  c.kinetic_moment = L;
  c.gravity_moment = gravity_moment_;
  c.cos_rho = cos_rho;
  c.suspension_term = rotor_.unbalance * rotor_.unbalance * re_n1;
  c.unbalance_direction = rotor_.unbalance_direction;
  return c;
}

EnergyCoefficients AveragedEquations::FrozenEnergy(const AveragedState& state) const {
  const AveragedObservables o = Observe(state);
  return Coefficients(o.L, std::cos(o.rho), o.N1.real());
}

AveragedRates AveragedEquations::Rates(const AveragedState& state) const {
  // One division each for 1/L and 1/|n|, products after (the right-hand side is the inner
  // loop of every integration).
  const double L = state.K.norm(), inverse_L = 1.0 / L;
  const Eigen::Vector3d l = state.K * inverse_L;
  const double n_norm = state.n.norm();
  const Eigen::Vector3d n = state.n * (1.0 / n_norm);
  const Eigen::Vector3d& d = rotor_.unbalance_direction;
  const auto w = W(L * inverse_mean_inertia_);
  const Eigen::Vector3d re(w[0].real(), w[1].real(), w[2].real());
  const Eigen::Vector3d im(w[0].imag(), w[1].imag(), w[2].imag());
  // N1 = ½ Σ W_i (1 − l_i²), the weights of (1.10).
  const Eigen::Vector3d weights = 0.5 * (Eigen::Vector3d::Ones() - l.cwiseProduct(l));
  const double re_n1 = weights.dot(re), im_n1 = weights.dot(im);
  const double h = n.dot(d);
  const double e2 = rotor_.unbalance * rotor_.unbalance;

  AveragedRates rates;
  const Eigen::Vector3d suspension_part =
      l.cross(re.cwiseProduct(l)) + im.cwiseProduct(l) - im.sum() * l;
  rates.K_dot = 0.5 * e2 * (1.0 - h * h) * suspension_part +
                gravity_moment_ * h * l.cross(Eigen::Vector3d::UnitZ());
  // ∇U2 = L² J⁻¹ n − Mge cosρ d − e² Re N1 h d.
  const Eigen::Vector3d grad_u2 =
      L * L * inverse_inertia_.cwiseProduct(n) - (gravity_moment_ * l.z() + e2 * re_n1 * h) * d;
  rates.n_dot = inverse_L * (n.cross(grad_u2) + (e2 * im_n1 * h) * (d - h * n));
  rates.N1 = {re_n1, im_n1};
  rates.L = L;
  rates.n_norm = n_norm;
  return rates;
}

AveragedObservables AveragedEquations::Observe(const AveragedState& state) const {
  AveragedObservables o;
  const Eigen::Vector3d& K = state.K;
  o.L = K.norm();
  o.omega = o.L / rotor_.mean_inertia;
  o.rho = std::atan2(std::hypot(K.x(), K.y()), K.z());
  o.sigma = std::atan2(K.y(), K.x());
  const Eigen::Vector3d n = state.n.normalized();
  o.h = n.dot(rotor_.unbalance_direction);
  const Eigen::Vector3d l = K / o.L;
  const auto w = W(o.omega);
  for (int i = 0; i < 3; ++i) o.N1 += 0.5 * (1.0 - l[i] * l[i]) * w[static_cast<size_t>(i)];
  o.U2 = MakeEnergy(Coefficients(o.L, l.z(), o.N1.real())).U(n);
  return o;
}

}  // namespace gyrophase
