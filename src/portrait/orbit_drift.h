#pragma once
// The long-run σ drift of the stationary regime from the orbit of n (docs/model.md §4, "Long-run
// σ drift"). At a stable stationary speed of an isotropic suspension L and ρ are constant, n
// runs along the closed level curve of U2 through its start n0 with period T, and the σ line of
// (1.12) (corrected, errata 7; N2 = N3 = 0) is σ' = −(M g e / L) h(t), h = n·d. Hence, exactly,
//
//   σ(t) = σ0 + ⟨σ'⟩ t + P(t mod T),     ⟨σ'⟩ = −(M g e / L) ⟨h⟩_T,
//   P(τ) = −(M g e / L) (∫_0^τ h dt − ⟨h⟩_T τ),   P(0) = P(T) = 0,
//
// P the bounded T-periodic part. The orbit is traced once (portrait/orbit.h, keeping its Taylor
// steps); P(τ) and n(τ) at any phase are then the dense output of the step holding τ (found by
// binary search among the steps of one period), so a prediction costs the same for any t.
//
// Degenerate starts, reported rather than refused:
//   * an equilibrium (IsEquilibrium): n stays at n0, σ' = −(M g e / L) h0 for all t, P ≡ 0, no
//     period;
//   * next to a centre c, at a level that double precision cannot tell from c's (within the
//     rounding errors of U, DeviationRoundingError, and within 4 sqrt(2 · rounding / μ_min) of
//     c): the orbit is too small to trace (OrbitThrough refuses it); n circles c at a distance
//     r = |n0 − c|, ⟨σ'⟩ = −(M g e / L) h_c to O(r²), the period is the small-orbit limit
//     2πL/√(μ0 μ1) (docs/model.md §4), and |P| ≤ (M g e / L) r T / π is neglected (P ≡ 0);
//   * a separatrix level (SeparatrixSaddleOf): the period is infinite; n tends to a saddle of
//     that level, where σ' = −(M g e / L) h_saddle; no prediction.
// Accuracy: the period and ⟨h⟩ are the tracer's (~1e-13 relative); P to ~1e-16 · T · M g e / L.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "model/energy.h"
#include "portrait/equilibria.h"
#include "portrait/orbit_family.h"
#include "portrait/taylor_flow.h"

namespace gyrophase {

enum class DriftStart { kOrbit, kEquilibrium, kCentre, kSeparatrix };
// "orbit", "equilibrium", "centre", "separatrix"
const char* ToString(DriftStart start);

// σ and n at one time t of the stationary regime.
struct DriftPrediction {
  double t = 0.0;         // time since the start, in the time unit of L
  double phase = 0.0;     // t mod T, in [0, T) (0 for an equilibrium)
  double sigma = 0.0;     // σ(t), rad, continuous (not wrapped)
  double periodic = 0.0;  // P(phase), rad
  // n(t), body axes: n0 at an equilibrium and, to within 2|n0 − c|, next to a centre c.
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
};

class OrbitDrift {
 public:
  DriftStart start = DriftStart::kOrbit;
  Eigen::Vector3d n0 = Eigen::Vector3d::Zero();  // the start point, normalised
  double h0 = 0.0;                               // n0·d
  // kOrbit: the orbit through n0 (class, family, period, ⟨h⟩, ⟨σ'⟩); its polyline not kept.
  std::optional<Orbit> orbit;
  // kOrbit: the orbit's period; kCentre: the small-orbit limit. In the time unit of L.
  std::optional<double> period;
  int centre = -1;  // kCentre: the centre n0 lies next to (index into the equilibria)
  // kSeparatrix: the saddles at the level of n0, one of which n tends to, with the rate σ' tends
  // to there.
  struct SaddleLimit {
    int index = -1;  // into the equilibria
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    double h = 0.0;
    double sigma_rate = 0.0;  // −(M g e / L) h
  };
  std::vector<SaddleLimit> saddles;
  // ⟨σ'⟩ (rad per time unit of L): the orbit's −(M g e / L)⟨h⟩, at an equilibrium its exact
  // constant rate −(M g e / L) h0, next to a centre −(M g e / L) h_c; not set for a separatrix.
  std::optional<double> mean_sigma_rate;
  // The extremes of P over one period (P(0) = 0 lies between them); 0 at an equilibrium.
  double periodic_min = 0.0, periodic_max = 0.0;
  // Peak to peak: periodic_max − periodic_min (the width of the band σ − σ0 − ⟨σ'⟩t stays in).
  double PeriodicAmplitude() const { return periodic_max - periodic_min; }

  // σ(t) and n(t) from σ(0) = sigma0 (rad) for a finite t ≥ 0; std::nullopt for a separatrix.
  // Throws InputError for a negative or non-finite t, or a σ(t) that overflows a double.
  std::optional<DriftPrediction> Predict(double sigma0, double t) const;

 private:
  friend OrbitDrift DriftAlongOrbit(const Energy&, const EquilibriumSet&, const ReebGraph&,
                                    const Eigen::Vector3d&, const OrbitOptions&);
  // P(τ) and n(τ) at a phase τ in [0, T].
  void AtPhase(double tau, double& periodic, Eigen::Vector3d& n) const;

  Energy energy_;
  std::vector<TaylorStepStart> steps_;  // one period of the orbit
  std::vector<TaylorFlow> flows_;       // the expansion of each step
};

// The drift from n0 = start / |start| (contract above). Throws InputError as OrbitThrough does
// for a start of zero or non-finite length, or a level that cannot be placed in a family.
OrbitDrift DriftAlongOrbit(const Energy& energy, const EquilibriumSet& equilibria,
                           const ReebGraph& graph, const Eigen::Vector3d& start,
                           const OrbitOptions& options = {});

}  // namespace gyrophase
