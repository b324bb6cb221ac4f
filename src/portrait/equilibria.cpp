#include "portrait/equilibria.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "model/error.h"
#include "model/option_check.h"
#include "model/polynomial.h"
#include "model/real_roots.h"

namespace gyrophase {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// A failed Euler check with an equilibrium this flat (smallest |tangent-Hessian eigenvalue| over
// the scale of U2) is a bifurcation: its neighbours lie within ~sqrt(ratio) = 1e-3 rad, where
// Newton's accuracy (~eps/ratio) and the merge distance no longer separate them. The separatrix
// tracer refuses curvature ratios below 1e-6 too (separatrix.h, min_curvature_ratio).
constexpr double kBifurcationRatio = 1e-6;

// Q − (offset + c)·I = s·V diag(t) Vᵀ and b = 2s·Vβ: the secular problem in the shifted, scaled
// variable t = (λ − c)/s, where t_i and β_i are O(1). Clusters of equal t_i are rotated so that β
// is concentrated on the cluster's first index (the others get β = 0 exactly).
struct SecularProblem {
  double c = 0.0, s = 1.0;
  Eigen::Matrix3d V;
  Eigen::Vector3d t, beta;
  int cluster[3] = {0, 1, 2};  // index of the first member of each index's cluster
  // The rounding floor of t: Q_traceless = Q − offset·I carries the rounding of ‖Q‖ ~ |offset|,
  // so its eigenvalues (in units of s) are known to ~eps·(|offset| + ‖Q_traceless‖)/s only.
  double t_noise = 0.0;
  // |β_i| at or below this is indistinguishable from 0 (the eigenvector error times |β|), and
  // was set to 0 exactly (docs/model.md §4: the exact hard case, or a circle).
  Eigen::Vector3d beta_noise = Eigen::Vector3d::Zero();
};

SecularProblem MakeSecularProblem(const Energy& energy) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(energy.Q_traceless);
  SecularProblem p;
  const Eigen::Vector3d q = solver.eigenvalues();
  p.V = solver.eigenvectors();
  p.c = q.mean();
  p.s = 0.5 * std::max(q.maxCoeff() - q.minCoeff(), energy.b.norm());
  if (!(p.s > 0.0)) {
    throw InputError(
        "portrait: U2 is constant on the sphere (spherical rotor, no gravity or suspension "
        "term): every direction is an equilibrium");
  }
  p.t = (q.array() - p.c) / p.s;
  // Eigenvalues of Q are accurate to a few ulps of ‖Q‖ (Q_traceless = Q − offset·I carries the
  // rounding of ‖Q‖ ~ |offset|, not of its own size); closer than that they are equal.
  p.t_noise =
      kEps * (1.0 + (std::abs(energy.offset) + std::abs(p.c)) / p.s + p.t.cwiseAbs().maxCoeff());
  const double equal = 64.0 * p.t_noise;
  // Beyond double precision: the variation of U2 over the sphere (the spread of Q and |b|, 2s)
  // is below ten times what the rounding of its constant part leaves of it, so not even the
  // number of equilibria is determined by the doubles (docs/model.md §4).
  if (equal > 0.1) {
    std::ostringstream message;
    message.precision(3);
    message << "portrait: U2 varies over the sphere by " << 2.0 * p.s
            << " only, below the rounding of its constant part L²/(2I) ~ " << energy.offset
            << " in double precision (relative resolution " << equal
            << "): the equilibria cannot be resolved";
    throw InputError(message.str());
  }
  for (int i = 1; i < 3; ++i) {
    if (p.t[i] - p.t[p.cluster[i - 1]] <= equal)
      p.cluster[i] = p.cluster[i - 1];
    else
      p.cluster[i] = i;
  }
  Eigen::Vector3d beta = p.V.transpose() * energy.b / (2.0 * p.s);
  for (int first = 0; first < 3; ++first) {
    std::vector<int> members;
    for (int i = 0; i < 3; ++i)
      if (p.cluster[i] == first) members.push_back(i);
    if (members.size() < 2) continue;
    double mean = 0.0;
    for (int i : members) mean += p.t[i] / static_cast<double>(members.size());
    for (int i : members) p.t[i] = mean;
    // Householder-free rotation: the new first vector is V·β̂ within the cluster, the rest an
    // orthonormal completion of the cluster's span.
    Eigen::MatrixXd span(3, members.size());
    Eigen::VectorXd coefficients(members.size());
    for (size_t j = 0; j < members.size(); ++j) {
      span.col(static_cast<Eigen::Index>(j)) = p.V.col(members[j]);
      coefficients[static_cast<Eigen::Index>(j)] = beta[members[j]];
    }
    const double norm = coefficients.norm();
    if (norm == 0.0) continue;
    Eigen::MatrixXd basis(3, members.size());
    basis.col(0) = span * coefficients / norm;
    for (Eigen::Index j = 1; j < static_cast<Eigen::Index>(members.size()); ++j) {
      Eigen::Vector3d v = span.col(j);
      for (Eigen::Index k = 0; k < j; ++k) v -= basis.col(k).dot(v) * basis.col(k);
      if (v.norm() < 0.5) {  // span.col(j) nearly along an earlier vector: use another column
        v = span.col(0);
        for (Eigen::Index k = 0; k < j; ++k) v -= basis.col(k).dot(v) * basis.col(k);
      }
      basis.col(j) = v.normalized();
    }
    for (size_t j = 0; j < members.size(); ++j) {
      p.V.col(members[j]) = basis.col(static_cast<Eigen::Index>(j));
      beta[members[j]] = j == 0 ? norm : 0.0;
    }
  }
  // The rounding floor of β: an eigenvector whose eigenvalue is a gap g (units of s) from the
  // other clusters is known to ~t_noise/g, so b's component on it (|β| in size) is known to
  // ~|β|·t_noise/g, plus the ulps of the projection. Below that β_i is 0 to working precision:
  // set it to 0 exactly, so that the symmetric cases of docs/model.md §4 (d on a principal axis,
  // a spherical rotor, an axisymmetric one with d on its axis) are recognised as such however
  // large |offset|/s is (a spherical rotor at 1e3 rad/s has |offset|/s ~ 1e11).
  for (int i = 0; i < 3; ++i) {
    double gap = INFINITY;
    for (int k = 0; k < 3; ++k)
      if (p.cluster[k] != p.cluster[i]) gap = std::min(gap, std::abs(p.t[k] - p.t[i]));
    p.beta_noise[i] = 16.0 * (p.t_noise / std::max(gap, p.t_noise) + kEps) * beta.norm();
    if (std::abs(beta[i]) <= p.beta_noise[i]) beta[i] = 0.0;
  }
  p.beta = beta;
  return p;
}

// Π_{i∈S} (t_i − t)² − Σ_{i∈S} β_i² Π_{k∈S, k≠i} (t_k − t)² over the index set S.
Polynomial SecularPolynomial(const SecularProblem& p, const std::vector<int>& indices) {
  Polynomial product({1.0});
  for (int i : indices) {
    const Polynomial factor({p.t[i], -1.0});
    product = product * factor * factor;
  }
  Polynomial result = product;
  for (int i : indices) {
    Polynomial others({p.beta[i] * p.beta[i]});
    for (int k : indices) {
      if (k == i) continue;
      const Polynomial factor({p.t[k], -1.0});
      others = others * factor * factor;
    }
    result = result - others;
  }
  return result;
}

struct Candidate {
  Eigen::Vector3d m;  // in the eigenbasis
  double t;
};

// Newton on F(n, λ) = [(2(Q − λI)n + b)/(2s); (1 − nᵀn)/2] with Q and λ less the offset, in the
// unknowns (n, λ/s): both Jacobian blocks are then O(1) whatever the size of s (a step in λ
// itself would give the column −n/s, which LU's pivot threshold reads as 0 when s ~ 1e16, and
// Newton would never move λ). Returns false if it did not converge.
bool Polish(const Energy& energy, const SecularProblem& p, const EquilibriumOptions& options,
            Eigen::Vector3d& n, double& lambda, double& residual) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  auto F = [&](const Eigen::Vector3d& x, double l) {
    Eigen::Vector4d f;
    f.head<3>() = (2.0 * (energy.Q_traceless - l * I) * x + energy.b) / (2.0 * p.s);
    f[3] = 0.5 * (1.0 - x.squaredNorm());
    return f;
  };
  Eigen::Vector4d f = F(n, lambda);
  for (int iteration = 0; iteration < options.max_newton_iterations; ++iteration) {
    Eigen::Matrix4d J = Eigen::Matrix4d::Zero();
    J.topLeftCorner<3, 3>() = (energy.Q_traceless - lambda * I) / p.s;
    J.topRightCorner<3, 1>() = -n;
    J.bottomLeftCorner<1, 3>() = -n.transpose();
    const Eigen::Vector4d step = J.fullPivLu().solve(-f);
    if (!step.allFinite()) break;
    n += step.head<3>();
    lambda += p.s * step[3];
    f = F(n, lambda);
    if (step.head<3>().norm() <= options.newton_step_tolerance &&
        std::abs(step[3]) <= options.newton_step_tolerance * (1.0 + std::abs(p.c) / p.s))
      break;
  }
  n.normalize();
  residual = F(n, lambda).head<3>().norm();
  // Converged: the residual is at the rounding level of ‖Q‖ (relative to the scale s).
  return std::isfinite(residual) &&
         residual <= 1e-10 * (1.0 + std::abs(p.c) / p.s + energy.b.norm() / p.s);
}

std::vector<Candidate> PolynomialCandidates(const SecularProblem& p, const std::vector<int>& S,
                                            int& roots_found) {
  std::vector<Candidate> candidates;
  if (S.empty()) return candidates;
  const Polynomial secular = SecularPolynomial(p, S);
  if (secular.IsZero()) return candidates;
  const RealRootIsolation isolation = IsolateRealRoots(secular);
  roots_found += static_cast<int>(isolation.roots.size());
  for (const RealRoot& root : isolation.roots) {
    Candidate candidate{Eigen::Vector3d::Zero(), root.value};
    for (int k : S) candidate.m[k] = -p.beta[k] / (p.t[k] - root.value);
    if (!candidate.m.allFinite() || candidate.m.norm() == 0.0) continue;
    candidate.m.normalize();
    candidates.push_back(candidate);
  }
  return candidates;
}

// The secular function f(t) = Σ β_i²/(t_i − t)² − 1 over the poles t_i with β_i ≠ 0, evaluated
// directly (t_i − t is exact near a pole, which the expanded polynomial's coefficients are not:
// they cannot resolve roots within ~1e-5 of a pole, nor two poles closer than that).
double SecularFunction(const SecularProblem& p, double t) {
  double f = -1.0;
  for (int i = 0; i < 3; ++i)
    if (p.beta[i] != 0.0) f += p.beta[i] * p.beta[i] / ((p.t[i] - t) * (p.t[i] - t));
  return f;
}

double SecularSlope(const SecularProblem& p, double t) {
  double g = 0.0;
  for (int i = 0; i < 3; ++i)
    if (p.beta[i] != 0.0) {
      const double r = p.t[i] - t;
      g += 2.0 * p.beta[i] * p.beta[i] / (r * r * r);
    }
  return g;
}

// Bisection to adjacent doubles of a sign change of g on [lo, hi], g(lo) < 0 < g(hi) (or the
// reverse when `rising` is false).
template <typename G>
double Bisect(G g, double lo, double hi, bool rising) {
  for (int iteration = 0; iteration < 2100; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    ((g(mid) < 0.0) == rising ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Every root of the secular equation, bracketed on the intervals between its poles (the t_i with
// β_i ≠ 0, docs/model.md §4): f is convex on each, so the outer two hold one root each and an
// inner one holds two where f is negative at its minimum (the zero of the increasing f') and
// none otherwise. Independent of the polynomial's conditioning; a candidate per root.
std::vector<Candidate> BracketedCandidates(const SecularProblem& p) {
  std::vector<double> poles;
  for (int i = 0; i < 3; ++i)
    if (p.beta[i] != 0.0) poles.push_back(p.t[i]);
  std::vector<Candidate> candidates;
  if (poles.empty()) return candidates;
  std::sort(poles.begin(), poles.end());
  const double reach = 2.0 * p.beta.norm();  // f(t) < 0 farther than |β| from every pole
  auto f = [&](double t) { return SecularFunction(p, t); };
  std::vector<double> roots;
  roots.push_back(Bisect(f, poles.front() - reach, poles.front(), true));
  roots.push_back(Bisect(f, poles.back(), poles.back() + reach, false));
  for (size_t j = 0; j + 1 < poles.size(); ++j) {
    const double lo = poles[j], hi = poles[j + 1];
    if (!(hi > lo)) continue;
    const double lowest = Bisect([&](double t) { return SecularSlope(p, t); }, lo, hi, true);
    if (!(f(lowest) < 0.0)) continue;
    roots.push_back(Bisect(f, lo, lowest, false));
    roots.push_back(Bisect(f, lowest, hi, true));
  }
  for (double root : roots) {
    Candidate candidate{Eigen::Vector3d::Zero(), root};
    for (int k = 0; k < 3; ++k)
      if (p.beta[k] != 0.0) candidate.m[k] = -p.beta[k] / (p.t[k] - root);
    if (!candidate.m.allFinite() || candidate.m.norm() == 0.0) continue;
    candidate.m.normalize();
    candidates.push_back(candidate);
  }
  return candidates;
}

Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d seed =
      std::abs(n.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return (seed - seed.dot(n) * n).normalized();
}

}  // namespace

const char* ToString(EquilibriumType type) {
  switch (type) {
    case EquilibriumType::kMinimum:
      return "min";
    case EquilibriumType::kMaximum:
      return "max";
    case EquilibriumType::kSaddle:
      return "saddle";
  }
  return "?";
}

Eigen::Vector3d EquilibriumCircle::Point(double angle) const {
  const Eigen::Vector3d u = AnyPerpendicular(axis);
  const Eigen::Vector3d v = axis.cross(u);
  const double radius = std::sqrt(std::max(0.0, 1.0 - height * height));
  return height * axis + radius * (std::cos(angle) * u + std::sin(angle) * v);
}

void TangentHessian(const Energy& energy, const Eigen::Vector3d& n, double lambda,
                    Eigen::Vector2d& curvature, Eigen::Vector3d tangent[2]) {
  const Eigen::Vector3d u = AnyPerpendicular(n);
  const Eigen::Vector3d v = n.cross(u);
  const Eigen::Matrix3d H =
      2.0 * (energy.Q_traceless - (lambda - energy.offset) * Eigen::Matrix3d::Identity());
  Eigen::Matrix2d h;
  h << u.dot(H * u), u.dot(H * v), v.dot(H * u), v.dot(H * v);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(h);
  curvature = solver.eigenvalues();
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector2d e = solver.eigenvectors().col(j);
    tangent[j] = (e[0] * u + e[1] * v).normalized();
  }
}

void Validate(const EquilibriumOptions& o) {
  auto small = [](double v) { return std::isfinite(v) && v > 0.0 && v < 1.0; };
  const std::string positive = "a positive number below 1";
  RequireOption(small(o.hard_case_threshold), "EquilibriumOptions", "hard_case_threshold",
                o.hard_case_threshold, positive);
  RequireOption(small(o.newton_step_tolerance), "EquilibriumOptions", "newton_step_tolerance",
                o.newton_step_tolerance, positive);
  RequireOption(o.max_newton_iterations >= 1, "EquilibriumOptions", "max_newton_iterations",
                o.max_newton_iterations, "at least 1");
  RequireOption(small(o.merge_distance), "EquilibriumOptions", "merge_distance", o.merge_distance,
                positive);
  RequireOption(small(o.degeneracy_tolerance), "EquilibriumOptions", "degeneracy_tolerance",
                o.degeneracy_tolerance, positive);
}

EquilibriumSet FindEquilibria(const Energy& energy, const EquilibriumOptions& options) {
  Validate(options);
  const SecularProblem p = MakeSecularProblem(energy);
  EquilibriumSet result;

  std::vector<int> all = {0, 1, 2}, regular;
  std::vector<bool> hard(3, false);
  for (int i = 0; i < 3; ++i) {
    hard[static_cast<size_t>(i)] = std::abs(p.beta[i]) <= options.hard_case_threshold;
    if (!hard[static_cast<size_t>(i)]) regular.push_back(i);
  }
  result.hard_case_indices = 3 - static_cast<int>(regular.size());

  // Candidates: the roots of the full secular polynomial and, when some index is hard, of the
  // polynomial without the hard indices (their b̃ is neglected; Newton restores it).
  // When every hard b̃_i is exactly 0 the full polynomial is the reduced one times Π(t_i − t)²
  // (whose roots are the hard case below) and is not needed.
  bool exact_hard_case = true;
  for (int i = 0; i < 3; ++i)
    if (hard[static_cast<size_t>(i)] && p.beta[i] != 0.0) exact_hard_case = false;
  std::vector<Candidate> candidates;
  if (regular.size() == 3 || !exact_hard_case) {
    candidates = PolynomialCandidates(p, all, result.secular_roots);
  }
  if (regular.size() < 3) {
    std::vector<Candidate> reduced = PolynomialCandidates(p, regular, result.secular_roots);
    candidates.insert(candidates.end(), reduced.begin(), reduced.end());
  }
  // The same roots bracketed on the secular function itself, which resolves what the expanded
  // polynomial cannot: roots within ~1e-5 of a pole (a small b̃_i above the hard-case threshold)
  // and near-equal q_i (poles closer than ~1e-4). Duplicates merge after polishing.
  {
    std::vector<Candidate> bracketed = BracketedCandidates(p);
    candidates.insert(candidates.end(), bracketed.begin(), bracketed.end());
  }
  // The hard case λ = q_i; a cluster whose b̃ vanishes exactly is a circle of equilibria.
  std::vector<double> circle_distance;  // per circle: the on-circle distance below
  for (int i = 0; i < 3; ++i) {
    if (!hard[static_cast<size_t>(i)]) continue;
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    bool feasible = true;
    int cluster_size = 0;
    bool exact_cluster = true;
    for (int k = 0; k < 3; ++k) {
      if (p.cluster[k] == p.cluster[i]) {
        ++cluster_size;
        if (k != i && p.beta[k] != 0.0) feasible = false;
        // b̃ on the cluster's span below its rounding floor was set to 0 (MakeSecularProblem):
        // exactly 0 in exact arithmetic (a spherical rotor, or an axisymmetric one with d on
        // its axis), so a circle (docs/model.md §4).
        exact_cluster = exact_cluster && p.beta[k] == 0.0;
        continue;
      }
      m[k] = -p.beta[k] / (p.t[k] - p.t[i]);
    }
    const double r2 = 1.0 - m.squaredNorm();
    if (!feasible || !std::isfinite(r2)) continue;
    if (cluster_size >= 2 && exact_cluster) {
      if (cluster_size == 3 || i != p.cluster[i] || r2 <= 0.0) continue;
      // A circle: the other (non-cluster) index carries m; the cluster's span is the circle.
      int k_axis = 0;
      while (p.cluster[k_axis] == p.cluster[i]) ++k_axis;
      EquilibriumCircle circle;
      circle.axis = p.V.col(k_axis);
      circle.height = m[k_axis];
      circle.lambda = energy.offset + p.c + p.s * p.t[i];
      const Eigen::Vector3d point = circle.Point(0.0);
      circle.U = energy.U(point);
      Eigen::Vector2d curvature;
      Eigen::Vector3d tangent[2];
      TangentHessian(energy, point, circle.lambda, curvature, tangent);
      circle.curvature =
          std::abs(curvature[0]) > std::abs(curvature[1]) ? curvature[0] : curvature[1];
      circle.type = circle.curvature > 0.0 ? EquilibriumType::kMinimum : EquilibriumType::kMaximum;
      result.circles.push_back(circle);
      // Its height −β/(t_axis − t_i) is known to the rounding floor of t over that gap: a
      // polished point of the (rounded, no longer exactly symmetric) Q this close to the
      // circle's plane is one of the circle's points.
      circle_distance.push_back(1e-8 + 64.0 * p.t_noise / std::abs(p.t[k_axis] - p.t[i]));
      continue;
    }
    if (r2 < -1e-6) continue;
    for (double sign : {1.0, -1.0}) {
      Candidate candidate{m, p.t[i]};
      candidate.m[i] = sign * std::sqrt(std::max(r2, 0.0));
      candidate.m.normalize();
      candidates.push_back(candidate);
    }
  }

  // Polish, merge, type.
  const double scale = energy.Scale();
  for (const Candidate& candidate : candidates) {
    Eigen::Vector3d n = p.V * candidate.m;
    double lambda = p.c + p.s * candidate.t;
    double residual = 0.0;
    if (!Polish(energy, p, options, n, lambda, residual)) continue;
    bool on_circle = false;
    for (size_t c = 0; c < result.circles.size(); ++c) {
      const EquilibriumCircle& circle = result.circles[c];
      on_circle = on_circle || std::abs(n.dot(circle.axis) - circle.height) <= circle_distance[c];
    }
    if (on_circle) continue;
    auto same = std::find_if(
        result.equilibria.begin(), result.equilibria.end(),
        [&](const Equilibrium& e) { return (e.n - n).norm() <= options.merge_distance; });
    if (same != result.equilibria.end()) {
      if (residual < same->residual) {
        same->n = n;
        same->lambda = energy.offset + lambda;
        same->residual = residual;
      }
      continue;
    }
    Equilibrium e;
    e.n = n;
    e.lambda = energy.offset + lambda;
    e.residual = residual;
    result.equilibria.push_back(e);
  }
  for (Equilibrium& e : result.equilibria) {
    e.U = energy.U(e.n);
    TangentHessian(energy, e.n, e.lambda, e.curvature, e.tangent);
    if (std::min(std::abs(e.curvature[0]), std::abs(e.curvature[1])) <=
        options.degeneracy_tolerance * scale) {
      std::ostringstream message;
      message.precision(17);
      message << "portrait: degenerate equilibrium at n = (" << e.n.x() << ", " << e.n.y() << ", "
              << e.n.z() << "), U = " << e.U << ": the tangent Hessian has eigenvalues "
              << e.curvature[0] << ", " << e.curvature[1]
              << " (the coefficients are at a bifurcation of the portrait)";
      throw InputError(message.str());
    }
    if (e.curvature[0] > 0.0)
      e.type = EquilibriumType::kMinimum;
    else if (e.curvature[1] < 0.0)
      e.type = EquilibriumType::kMaximum;
    else
      e.type = EquilibriumType::kSaddle;
    (IsCentre(e.type) ? result.centres : result.saddles) += 1;
    result.max_residual = std::max(result.max_residual, e.residual * 2.0 * p.s / scale);
  }
  std::sort(result.equilibria.begin(), result.equilibria.end(),
            [](const Equilibrium& a, const Equilibrium& b) {
              if (a.U != b.U) return a.U < b.U;
              return std::lexicographical_compare(a.n.data(), a.n.data() + 3, b.n.data(),
                                                  b.n.data() + 3);
            });
  if (result.centres - result.saddles != 2) {
    // Near a bifurcation two or three equilibria lie within the Newton accuracy of each other
    // (a fold pair ~sqrt(ratio) apart, ratio = the smallest |curvature| / scale) and merge, or
    // one of them is missed: the count is then not determined by the doubles, an InputError
    // (docs/model.md §4). Away from one a failed count is a bug of this finder.
    const Equilibrium* flattest = nullptr;
    for (const Equilibrium& e : result.equilibria) {
      if (flattest == nullptr ||
          e.curvature.cwiseAbs().minCoeff() < flattest->curvature.cwiseAbs().minCoeff())
        flattest = &e;
    }
    std::ostringstream message;
    message.precision(17);
    message << "portrait: Euler check failed: " << result.centres << " centres and "
            << result.saddles << " saddles (#centres − #saddles must be 2)";
    const double ratio =
        flattest != nullptr ? flattest->curvature.cwiseAbs().minCoeff() / scale : INFINITY;
    if (ratio <= kBifurcationRatio) {
      message << ": the portrait is at a bifurcation to working precision (the equilibrium at "
              << "n = (" << flattest->n.x() << ", " << flattest->n.y() << ", " << flattest->n.z()
              << ") has tangent-Hessian eigenvalues " << flattest->curvature[0] << ", "
              << flattest->curvature[1] << ", " << ratio
              << " of the scale of U2, so equilibria near it cannot be told apart)";
      throw InputError(message.str());
    }
    throw std::logic_error(message.str());
  }
  return result;
}

}  // namespace gyrophase
