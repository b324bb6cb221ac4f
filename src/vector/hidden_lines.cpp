#include "vector/hidden_lines.h"

#include <cmath>
#include <cstddef>
#include <utility>
#include <variant>

#include "figure/occlusion.h"

namespace gyrophase::vector {

std::vector<VisibilityRun> SplitByVisibility(const figure::Figure& figure,
                                             const figure::Polyline& line) {
  std::vector<VisibilityRun> runs;
  const std::size_t n = line.points.size();
  if (n < 2) return runs;
  const auto hidden = [&](const figure::Point& p) {
    return figure::HiddenBySphere(figure, line.view, p);
  };
  const std::size_t segments = line.closed ? n : n - 1;
  VisibilityRun run{{line.points[0]}, hidden(line.points[0]), 0.0};
  for (std::size_t k = 0; k < segments; ++k) {
    const figure::Point& a = line.points[k];
    const figure::Point& b = line.points[(k + 1) % n];
    const bool hb = hidden(b);
    if (hb != run.hidden) {
      // Bisect for the crossing: lo keeps a's visibility, hi b's.
      double lo = 0.0, hi = 1.0;
      while (hi - lo > kCrossingTolerance) {
        const double mid = 0.5 * (lo + hi);
        (hidden(a + mid * (b - a)) == run.hidden ? lo : hi) = mid;
      }
      const double t = 0.5 * (lo + hi);
      const figure::Point crossing = a + t * (b - a);
      run.points.push_back(crossing);
      if (run.points.size() >= 2) runs.push_back(std::move(run));
      run = VisibilityRun{{crossing}, hb, static_cast<double>(k) + t};
    }
    run.points.push_back(b);
  }
  if (run.points.size() >= 2) runs.push_back(std::move(run));
  // A closed curve: the last run ends where the first began; join them when both are alike.
  if (line.closed && runs.size() >= 2 && runs.front().hidden == runs.back().hidden) {
    VisibilityRun& last = runs.back();
    last.points.insert(last.points.end(), runs.front().points.begin() + 1,
                       runs.front().points.end());
    runs.front() = std::move(last);
    runs.pop_back();
  }
  return runs;
}

}  // namespace gyrophase::vector
