#pragma once
// Regulators of the suspension channels, paper §2.
//
// The regulator transfer function is v(p) = G(p)/P(p) (paper (2.1); the print's −G/P has the
// wrong sign, docs/model.md §5 erratum 1). Kinds (2.4):
//   static:   v = (1+τp)(1+T1 p) / [(1+ετp)(1+εT1 p)(1+Tp)]
//   astatic:  the static v times (1+T3 p)/(T3 p)
//   passive:  v = 0 (the channel is the passive stiffness k0 alone)
//   rational: v = numerator/denominator, coefficients in ascending powers of p
// An optional selective filter in the feedback (2.12), Φ1/Φ2 = pT4/(1 + pT4/Q + p²T4²), turns
// v into G' / P' with G' = GΦ2 and P' = PΦ2 + n0 G Φ1.
// Time constants are in seconds; Q and n0 are dimensionless.

#include <optional>
#include <string_view>
#include <vector>

#include "model/polynomial.h"

namespace gyrophase {

enum class RegulatorKind { kPassive, kStatic, kAstatic, kRational };

std::string_view ToString(RegulatorKind kind);

struct SelectiveFilter {
  double Q = 10.0;   // quality factor
  double T4 = 0.02;  // s, 1/T4 is the tuning frequency
  double n0 = 0.1;   // feedback level
};

struct RegulatorParameters {
  RegulatorKind kind = RegulatorKind::kStatic;
  double tau = 0.2;                      // s, first lead stage
  double T = 0.05;                       // s, actuator
  double T1 = 0.0;                       // s, second lead stage (0: absent)
  double eps = 0.05;                     // lead-stage quality, 0 < ε < 1
  double T3 = 5.0;                       // s, integrator (astatic only)
  std::vector<double> numerator{1.0};    // rational only, ascending powers
  std::vector<double> denominator{1.0};  // rational only, ascending powers
  std::optional<SelectiveFilter> filter;
};

// v(p) = G(p) / P(p) after the filter, if any.
struct Regulator {
  Polynomial G;
  Polynomial P;
};

// Builds G and P. Throws InputError for parameters outside their range (the scene parser
// reports those with file positions first; this is the library's own check).
Regulator MakeRegulator(const RegulatorParameters& parameters);

}  // namespace gyrophase
