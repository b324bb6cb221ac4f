#pragma once
// Closed-loop stability of a suspension channel from the roots of its characteristic
// polynomial (1 + T0²p²)P + κG (with the filter: P', G'), docs/model.md §2. The stability
// conditions printed in the paper ((2.15), with its sign error) are not used to decide.

#include <complex>
#include <string_view>
#include <vector>

#include "model/channel.h"

namespace gyrophase {

enum class StabilityVerdict {
  kStable,    // every pole has Re < 0
  kMarginal,  // the largest Re is zero within rounding (e.g. a passive, undamped channel)
  kUnstable,  // some pole has Re > 0
};

std::string_view ToString(StabilityVerdict verdict);

struct ClosedLoopStability {
  StabilityVerdict verdict = StabilityVerdict::kStable;
  bool stable = false;                      // verdict == kStable
  std::vector<std::complex<double>> poles;  // 1/s, sorted by decreasing real part
  double margin = 0.0;                      // largest real part of a pole, 1/s
};

// A pole counts as on the imaginary axis when |Re| <= 64 ε |pole| (the backward error of the
// companion-matrix eigenvalues is a few ulps of the pole's size).
ClosedLoopStability AnalyzeClosedLoop(const Channel& channel);

}  // namespace gyrophase
