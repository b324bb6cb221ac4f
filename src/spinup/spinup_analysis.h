#pragma once
// Spin-up analysis of the suspension, paper §2 and §4 (docs/model.md §2).
//
// L' = −e²(1 − h²) Im N1(jΩ): the control system spins the rotor up where Im N1 < 0 and brakes
// it where Im N1 > 0. A stationary speed is a positive zero of Im N1(jΩ) at the given (ρ, σ);
// it is stable iff d Im N1/dΩ > 0 there (spin-up below, braking above). The zeros are found
// with CGAL's certified real-root isolation of the torque numerator (spinup/spin_torque.h);
// no grid scan decides how many there are.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "model/stability.h"
#include "model/suspension.h"
#include "spinup/spin_torque.h"

namespace gyrophase {

struct SpinUpOptions {
  double rho = 0.0;    // polar angle of L in the suspension axes, rad
  double sigma = 0.0;  // azimuth, rad
};

enum class SpeedStability {
  kStable,      // Im N1 changes sign from − (spin-up) to + (braking)
  kUnstable,    // from + to −
  kSemiStable,  // no sign change (a root of even multiplicity): a degenerate, tangent zero
};
std::string_view ToString(SpeedStability s);

struct StationarySpeed {
  double omega = 0.0;               // rad/s, to full double precision
  double lower = 0.0, upper = 0.0;  // certified isolating interval, rad/s
  int multiplicity = 1;             // > 1: a degenerate (multiple) zero
  SpeedStability stability = SpeedStability::kUnstable;
  bool stable = false;  // stability == kStable
  double slope = 0.0;   // d Im N1/dΩ at the zero, N/m per rad/s (0 when multiple)
};

enum class TorqueEffect { kSpinUp, kBraking, kNone };
std::string_view ToString(TorqueEffect e);

struct SpeedBand {
  double from = 0.0;  // rad/s
  double to = 0.0;    // rad/s; +inf for the last band
  TorqueEffect effect = TorqueEffect::kNone;
};

// A closed form of the paper that applies to this regulator, beside the numeric result.
struct ClosedFormSpeed {
  std::string formula;  // e.g. "(2.10), T1 = 0: Ω1² = (τ(1−ε) − T)/(τ²Tε)"
  double omega = 0.0;   // rad/s
  bool approximate = false;
};

struct SpinUpAnalysis {
  SpinUpOptions options;
  bool isotropic = false;
  std::array<ClosedLoopStability, 3> closed_loop;  // axes ξ1, ξ2, ξ3
  SpinTorque torque;
  bool torque_vanishes = false;  // Im N1 ≡ 0 (e.g. a passive suspension): no spin-up at all
  std::vector<StationarySpeed> speeds;        // ascending
  std::vector<SpeedBand> bands;               // cover (0, inf)
  std::vector<ClosedFormSpeed> closed_forms;  // isotropic suspensions only

  std::vector<const StationarySpeed*> StableSpeeds() const;
};

SpinUpAnalysis AnalyzeSpinUp(const Suspension& suspension, const SpinUpOptions& options);

}  // namespace gyrophase
