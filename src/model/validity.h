#pragma once
// Whether the averaged equations (docs/model.md §3, the corrected (1.12)) may be trusted for a
// rotor and its suspension at the spin Ω: the guards of docs/model.md §6.
//
// 1. The suspension holds the rotor. Per axis ξ_i the closed loop (1 + T0²p²)P + κG (with a
//    filter P', G') must have every pole in the open left half-plane (model/stability.h).
//    Otherwise the free solution F0 that (1.4) drops grows instead of decaying: the rotor is
//    not held, and nothing computed from W_i(jΩ) (stationary speeds, averaged motion) applies.
//    A marginal axis (poles on the imaginary axis, e.g. a passive channel) holds the rotor but
//    never damps its free oscillation: a warning, not a refusal.
//
// 2. The averaging checks. (1.12) is the first-order average over the spin angle α (1.3): the
//    slow variables L, ρ, σ, n change little during one spin period 2π/Ω. By the first theorem
//    of averaging (Bogoliubov–Mitropolsky; Sanders & Verhulst, Averaging Methods, Thm. 2.8.1)
//    the error of the averaged solution is O(μ) over slow times O(1/μ), μ the ratio of the slow
//    rates to the spin rate. Each check is one such ratio, dimensionless:
//
//      inertia splitting     (max − min of A, B, C) / I0        the paper's §1 small parameter
//      nutation rate         L (1/J_min − 1/J_max) / Ω          free-body term of n': bounds the
//                                                               nutation frequency of n
//      precession rate       (Mge / L) / Ω                      σ' = −Mge h / L, |h| ≤ 1 (1.12)
//      spin-up rate          (e² |Im N1(jΩ)| / L) / Ω           |L'| / L of (1.12), 1 − h² ≤ 1
//      suspension bandwidth  relative change of W over Ω ± ν    see below
//
//    with the bound 0.1 for each: there the neglected first-order terms are a tenth of the
//    retained ones, and the averaged answers stop being quantitative (docs/model.md §7 measures
//    the error of ΔL as about 0.4 μ: 4.1 % at a splitting of 0.095, halving with μ).
//
//    Suspension bandwidth. In the suspension axes the unbalance e(t) spins at Ω, and the slow
//    motion modulates it: its spectrum is spread over Ω ± ν, with ν the rate of the slow motion,
//    ν = L (1/J_min − 1/J_max) + (Mge + e²(|Re N1| + |Im N1|)) / L (rad/s: the angular-speed
//    bound of n of dynamics/simulation.h, plus the spin-up rate). (1.4) and (1.10) take the
//    suspension's response at jΩ alone. The check is the largest relative change of that
//    response over the band,
//      max_i max_± |W_i(j(Ω ± ν)) − W_i(jΩ)| / max_i |W_i(jΩ)|,
//    the relative error of the averaged suspension torques (to first order ν |dW/dΩ| / |W|).
//    It is small when the suspension's transfer function is flat across the band (poles far
//    from jΩ compared with ν) and large near a lightly damped closed-loop pole or a narrow
//    selective filter tuned to Ω (2.12), whose width 1/(Q T4) may be below ν.
//
// Units: SI; Ω, ν and the slow rates in rad/s, margins in 1/s.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "model/stability.h"
#include "model/suspension.h"

namespace gyrophase {

inline constexpr double kMaxInertiaSplitting = 0.1;  // (max − min of A, B, C) / I0
inline constexpr double kMaxSlowToSpinRatio = 0.1;   // nutation, precession, spin-up over Ω
inline constexpr double kMaxResponseChange = 0.1;    // the suspension bandwidth check

enum class AveragingQuantity {
  kInertiaSplitting,
  kNutationRate,
  kPrecessionRate,
  kSpinUpRate,
  kSuspensionBandwidth,
};
// "inertia_splitting", "nutation_rate", "precession_rate", "spin_up_rate",
// "suspension_bandwidth" (the JSON keys).
std::string_view ToString(AveragingQuantity quantity);

struct AveragingCheck {
  AveragingQuantity quantity = AveragingQuantity::kInertiaSplitting;
  double value = 0.0;  // dimensionless; +inf for a closed-loop pole on the band Ω ± ν
  double bound = 0.0;
  bool ok = true;  // value <= bound
};

struct ValidityOptions {
  Eigen::Vector3d inertia{1.0, 1.05, 1.1};  // A, B, C, kg·m²
  double mean_inertia = 1.05;               // I0, kg·m²; L = I0 Ω
  // Ω, rad/s; without it only the closed loop is assessed (no speed to check averaging at).
  std::optional<double> omega;
  double gravity_moment = 0.0;    // M g e, N·m
  double unbalance = 0.0;         // e, m
  double rho = 0.0, sigma = 0.0;  // direction of L in the suspension axes, rad (for N1)
};

struct Validity {
  bool suspension_used = false;                    // closed_loop and the suspension checks set
  std::array<ClosedLoopStability, 3> closed_loop;  // axes ξ1, ξ2, ξ3
  std::optional<double> omega;                     // Ω the checks were made at, rad/s
  std::vector<AveragingCheck> checks;              // in the order of AveragingQuantity
  std::optional<double> modulation_rate;           // ν of the bandwidth check, rad/s

  // No axis is unstable (a marginal axis holds the rotor).
  bool SuspensionHolds() const;
  // Nothing to warn about: every axis stable (when used) and every check ok.
  bool AllOk() const;
};

// `suspension` null: the suspension is not used (a portrait whose [portrait] suspension_term
// is given): no closed-loop verdicts, no spin-up and no bandwidth check. e² Re N1 is then taken
// as 0 in ν (it enters only the bandwidth check, which is not made).
Validity AssessValidity(const Suspension* suspension, const ValidityOptions& options);

}  // namespace gyrophase
