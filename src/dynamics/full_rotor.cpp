#include "dynamics/full_rotor.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <string>

#include "model/error.h"
#include "model/regulator.h"

namespace gyrophase {
namespace {

constexpr int kKinetic = 0;    // K: 3 components
constexpr int kAttitude = 3;   // q = (w, x, y, z): 4 components
constexpr int kFirstAxis = 7;  // the axes' w, one after the other

// Row 1 of w is R_i'': gravity enters there.
Eigen::VectorXd GravityInput(const AxisLoop& axis, double g_i) {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(axis.Size());
  u(1) = g_i;
  return u;
}

AxisLoop MakeAxis(const ChannelParameters& channel, double mass, int offset) {
  const Regulator regulator = MakeRegulator(channel.regulator);
  const StateSpace v = Realise(regulator.G, regulator.P);
  const int m = v.Order();
  const double k0 = channel.k0, k1 = channel.kappa * channel.k0;
  const double stiffness = k0 + k1 * v.D;  // the direct part of V(p) = k0 + k1 v(p)
  AxisLoop a;
  a.gain = channel.gain;
  a.offset = offset;
  StateSpace& w = a.system;
  w.A = Eigen::MatrixXd::Zero(2 + m, 2 + m);
  w.B = Eigen::VectorXd::Zero(2 + m);
  w.C = Eigen::RowVectorXd::Zero(2 + m);
  w.A(0, 1) = 1.0;                // R' = velocity
  w.A(1, 0) = -stiffness / mass;  // R'' = g + F/M
  w.A.block(1, 2, 1, m) = -k1 / mass * v.C;
  w.A.block(2, 0, m, 1) = v.B;  // z' = A z + B x, x = R + e
  w.A.block(2, 2, m, m) = v.A;
  w.B(1) = -stiffness / mass;
  w.B.segment(2, m) = v.B;
  w.C(0) = -stiffness;  // F = −k0 x − k1 (C z + D x)
  w.C.segment(2, m) = -k1 * v.C;
  w.D = -stiffness;
  return a;
}

}  // namespace

FullRotorEquations::FullRotorEquations(const RotorParameters& rotor,
                                       const std::array<ChannelParameters, 3>& suspension)
    : rotor_(rotor) {
  if (!(rotor.inertia.minCoeff() > 0.0))
    throw InputError("un-averaged rotor: the principal moments must be positive");
  if (!(rotor.unbalance_direction.norm() > 0.0))
    throw InputError("un-averaged rotor: the unbalance direction must not be zero");
  rotor_.unbalance_direction.normalize();
  inverse_inertia_ = rotor.inertia.cwiseInverse();
  int offset = kFirstAxis;
  double largest_re = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    AxisLoop& a = axes_[static_cast<std::size_t>(i)];
    a = MakeAxis(suspension[static_cast<std::size_t>(i)], rotor.mass, offset);
    offset += a.Size();
    const Eigen::VectorXcd poles = a.system.A.eigenvalues();
    for (Eigen::Index k = 0; k < poles.size(); ++k) {
      fastest_pole_ = std::max(fastest_pole_, std::abs(poles(k)));
      largest_re = std::max(largest_re, poles(k).real());
    }
  }
  slowest_decay_ = -largest_re;
  size_ = offset;
}

std::vector<double> FullRotorEquations::InitialState(const SlowState& slow, double phase) const {
  const double L = slow.K.norm();
  if (!(L > 0.0)) throw InputError("un-averaged rotor: the kinetic moment must not be zero");
  const Eigen::Vector3d l = slow.K / L;
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(phase, l) * Eigen::Quaterniond::FromTwoVectors(slow.n.normalized(), l);
  std::vector<double> y(static_cast<std::size_t>(size_), 0.0);
  for (int k = 0; k < 3; ++k) y[static_cast<std::size_t>(kKinetic + k)] = slow.K(k);
  y[kAttitude] = q.w();
  y[kAttitude + 1] = q.x();
  y[kAttitude + 2] = q.y();
  y[kAttitude + 3] = q.z();
  const Eigen::Vector3d e = q.toRotationMatrix() * (rotor_.unbalance * rotor_.unbalance_direction);
  const Eigen::Vector3d g(0.0, 0.0, -rotor_.gravity);
  for (int i = 0; i < 3; ++i) {
    const AxisLoop& a = axes_[static_cast<std::size_t>(i)];
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(a.system.A);
    if (!lu.isInvertible())
      throw InputError("un-averaged rotor: axis ξ" + std::to_string(i + 1) +
                       " has no static equilibrium (its closed loop has a pole at the origin)");
    const Eigen::VectorXd w = lu.solve(-(a.system.B * e(i) + GravityInput(a, g(i))));
    for (int k = 0; k < a.Size(); ++k) y[static_cast<std::size_t>(a.offset + k)] = w(k);
  }
  return y;
}

void FullRotorEquations::Rates(const double* y, double* ydot) const {
  const Eigen::Map<const Eigen::Vector3d> K(y + kKinetic);
  const Eigen::Quaterniond q_raw(y[kAttitude], y[kAttitude + 1], y[kAttitude + 2],
                                 y[kAttitude + 3]);
  const double q_norm2 = q_raw.squaredNorm();
  const Eigen::Quaterniond q = q_raw.normalized();
  const Eigen::Matrix3d rot = q.toRotationMatrix();  // body → suspension axes
  const Eigen::Vector3d e = rot * (rotor_.unbalance * rotor_.unbalance_direction);
  const Eigen::Vector3d g(0.0, 0.0, -rotor_.gravity);
  Eigen::Vector3d F_eff;
  for (int i = 0; i < 3; ++i) {
    const AxisLoop& a = axes_[static_cast<std::size_t>(i)];
    const Eigen::Map<const Eigen::VectorXd> w(y + a.offset, a.Size());
    Eigen::Map<Eigen::VectorXd> w_dot(ydot + a.offset, a.Size());
    w_dot = a.system.A * w + a.system.B * e(i);
    w_dot(1) += g(i);
    const double F = a.system.C.dot(w) + a.system.D * e(i);
    F_eff(i) = a.gain * F + (a.gain - 1.0) * rotor_.mass * g(i);
  }
  Eigen::Map<Eigen::Vector3d>(ydot + kKinetic) = e.cross(F_eff);
  // q' = ½ q ⊗ (0, ω) with ω in body axes, plus −λ(|q|² − 1) q at λ = |ω|: |q| = 1 attracts
  // at the spin rate and the rotation is untouched.
  const Eigen::Vector3d omega = inverse_inertia_.cwiseProduct(rot.transpose() * K);
  const Eigen::Vector3d v = q.vec();
  const double relax = omega.norm() * (q_norm2 - 1.0);
  ydot[kAttitude] = -0.5 * v.dot(omega) - relax * q.w();
  const Eigen::Vector3d v_dot = 0.5 * (q.w() * omega + v.cross(omega)) - relax * v;
  for (int k = 0; k < 3; ++k) ydot[kAttitude + 1 + k] = v_dot(k);
}

SlowState FullRotorEquations::Slow(const double* y) const {
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(y[kAttitude], y[kAttitude + 1], y[kAttitude + 2], y[kAttitude + 3])
          .normalized();
  SlowState s;
  s.K = Eigen::Vector3d(y[kKinetic], y[kKinetic + 1], y[kKinetic + 2]);
  s.n = (q.toRotationMatrix().transpose() * s.K).normalized();
  return s;
}

}  // namespace gyrophase
