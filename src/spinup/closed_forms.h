#pragma once
// Closed forms of the paper for the stationary speeds of an isotropic suspension (zeros of
// Im PḠ), corrected as in docs/model.md §2 and §5. They are reported beside the numeric result;
// the numeric result never depends on them.
//   (2.10) static, T1 = 0:  Ω1² = (τ(1−ε) − T)/(τ²Tε)                        (from (2.7))
//   (2.10) static, T1 = T:  Ω1² = (τ(1−ε) − εT)/(τ²Tε²)                      (from (2.6))
//   (2.9)  astatic, T1 = T: the two roots of 1 + Ω²[(1−ε)(τTε − τT3) + (τ² + TT3)ε]
//                           + Ω⁴τ²T3Tε² = 0, and (2.11) Ω0² ≈ [T3(τ − ετ − εT)]⁻¹
//   (2.14) filter:          Ω ≈ (1 + Δ)/T4, Δ = +Q⁻² Im PḠ / (2 n0 |G|²) at Ω = 1/T4,
//                           P, G of the regulator without the filter
// Only finite speeds are reported: a form whose terms overflow (or whose Ω² is not positive) is
// left out.

#include <vector>

#include "model/regulator.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase {

std::vector<ClosedFormSpeed> ClosedFormSpeeds(const RegulatorParameters& regulator);

}  // namespace gyrophase
