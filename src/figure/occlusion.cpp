#include "figure/occlusion.h"

#include <cmath>
#include <cstddef>
#include <variant>

#include "figure/view.h"

namespace gyrophase::figure {

bool HiddenBySphere(const Figure& figure, int frame, const Point& p) {
  if (frame == kPageFrame) return false;
  const ViewBasis basis = BasisOf(figure.views[static_cast<std::size_t>(frame)].camera);
  for (const Item& item : figure.items) {
    const auto* sphere = std::get_if<Sphere>(&item);
    if (!sphere || sphere->view != frame) continue;
    const Point d = p - sphere->center;
    const double x = d.dot(basis.right), y = d.dot(basis.up), z = d.dot(basis.toward_viewer);
    const double R = sphere->radius;
    if (d.norm() <= R * (1.0 + kOcclusionSlack)) {
      if (z < -kOcclusionSlack * R) return true;
      continue;
    }
    const double r2 = R * R - x * x - y * y;
    if (r2 > 0.0 && z < std::sqrt(r2)) return true;
  }
  return false;
}

}  // namespace gyrophase::figure
