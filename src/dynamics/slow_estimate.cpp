#include "dynamics/slow_estimate.h"

#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gyrophase {

Eigen::VectorXd SlowEstimate(const std::vector<double>& t, const Eigen::MatrixXd& values, double tc,
                             double omega, const SlowEstimateOptions& options) {
  const int d = options.degree, H = options.harmonics;
  const int columns = d + 1 + 2 * H;
  const int rows = static_cast<int>(t.size());
  if (rows < columns || values.rows() != rows)
    throw std::invalid_argument("SlowEstimate: " + std::to_string(rows) + " samples for " +
                                std::to_string(columns) + " coefficients");
  const double half = std::max(tc - t.front(), t.back() - tc);
  if (!(half > 0.0)) throw std::invalid_argument("SlowEstimate: an empty window");
  Eigen::MatrixXd basis(rows, columns);
  for (int r = 0; r < rows; ++r) {
    const double tau = (t[static_cast<std::size_t>(r)] - tc) / half;
    // Legendre recurrence: (j + 1) P_{j+1} = (2j + 1) τ P_j − j P_{j−1}.
    double previous = 1.0, current = tau;
    basis(r, 0) = 1.0;
    if (d >= 1) basis(r, 1) = tau;
    for (int j = 1; j < d; ++j) {
      const double next = ((2.0 * j + 1.0) * tau * current - j * previous) / (j + 1.0);
      previous = current;
      current = next;
      basis(r, j + 1) = next;
    }
    const double phi = omega * (t[static_cast<std::size_t>(r)] - tc);
    for (int k = 1; k <= H; ++k) {
      basis(r, d + 2 * k - 1) = std::cos(k * phi);
      basis(r, d + 2 * k) = std::sin(k * phi);
    }
  }
  const Eigen::MatrixXd c = basis.colPivHouseholderQr().solve(values);
  // P_j(0): 1, 0, −1/2, 0, 3/8, …  ((j + 1) P_{j+1}(0) = −j P_{j−1}(0)).
  Eigen::VectorXd at_centre = Eigen::VectorXd::Zero(values.cols());
  double p_even = 1.0;
  for (int j = 0; j <= d; j += 2) {
    at_centre += c.row(j).transpose() * p_even;
    p_even *= -(j + 1.0) / (j + 2.0);
  }
  return at_centre;
}

}  // namespace gyrophase
