// Numerics at the edges of the portrait (docs/model.md §4): start points walked towards every
// separatrix (1e-3 … 1e-12 of |U| away) and every centre (1e-3 … 1e-7 rad away), the near-
// symmetric rotors A = B with d = (0.6ε, 0.8ε, 1) over ε = 1e-2 … 1e-14, and spherical rotors.
// Contract: no exception other than InputError (an honest "cannot resolve" with its reason), and
// every answer given is right against independent oracles: the linear-limit period 2πL/√(k1k2)
// (k_i the tangent-Hessian eigenvalues at the centre, computed here from Q and b alone), the free
// body's elliptic-integral periods (oracles.h, Landau & Lifshitz §37), U conservation, and the
// extrema of h = n·d from an independent Newton solve of the Lagrange condition on the level.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <exception>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "model/error.h"
#include "oracles.h"
#include "portrait/portrait.h"
#include "test_energies.h"

namespace gyrophase {
namespace {

// Points on both surfaces: |n| = 1 and U to a few ulps of |U| (dense output and projection).
constexpr double kSurfaceTolerance = 1e-12;

// Runs f; an InputError is an accepted, honest refusal (returns false), any other exception fails
// the test with its message.
template <typename F>
bool Answers(F&& f, const std::string& what) {
  try {
    f();
    return true;
  } catch (const InputError&) {
    return false;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": " << e.what();
    return false;
  }
}

void ExpectOnSurfaces(const Energy& energy, const ClosedOrbit& o, const std::string& what) {
  for (const Eigen::Vector3d& p : o.points) {
    ASSERT_NEAR(p.norm(), 1.0, kSurfaceTolerance) << what;
    ASSERT_NEAR(energy.U(p), o.U, kSurfaceTolerance * std::abs(o.U)) << what;
  }
}

// Tangent-Hessian eigenvalues at an equilibrium c, from Q and b alone: λ = (c·∇U)/2 with
// ∇U = 2Qc + b, and 2(Q − λI) on the plane orthogonal to c.
Eigen::Vector2d OracleCurvatures(const Energy& energy, const Eigen::Vector3d& c) {
  const double lambda = 0.5 * c.dot(2.0 * energy.Q * c + energy.b);
  Eigen::Vector3d u = c.unitOrthogonal(), v = c.cross(u);
  const Eigen::Matrix3d H = 2.0 * (energy.Q - lambda * Eigen::Matrix3d::Identity());
  Eigen::Matrix2d h;
  h << u.dot(H * u), u.dot(H * v), v.dot(H * u), v.dot(H * v);
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(h).eigenvalues();
}

// Extremum of h = d·n on the level curve {|n| = 1, U2 − offset = u} nearest to `guess`: Newton
// on F(n) = (|n|² − 1, Deviation(n) − u, d·(n × ∇U)) (d, n, ∇U coplanar: the Lagrange condition
// for an extremum of d·n on the curve), Jacobian rows 2n, ∇U, ∇U × d + 2Q'(d × n).
double OracleHExtremum(const Energy& energy, Eigen::Vector3d n, double u) {
  const Eigen::Vector3d& d = energy.d;
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d g = energy.Gradient(n);
    const Eigen::Vector3d F(n.squaredNorm() - 1.0, energy.Deviation(n) - u, d.dot(n.cross(g)));
    Eigen::Matrix3d J;
    J.row(0) = 2.0 * n.transpose();
    J.row(1) = g.transpose();
    J.row(2) = (g.cross(d) + 2.0 * energy.Q_traceless * d.cross(n)).transpose();
    const Eigen::Vector3d step = J.fullPivLu().solve(-F);
    n += step;
    if (step.norm() < 1e-16) break;
  }
  return d.dot(n.normalized());
}

// h_min and h_max of an orbit: every polyline vertex lies within them, and they agree with
// OracleHExtremum started at the polyline's extreme vertices. The oracle solves the extremum
// condition on the rounded level u = U − offset, whose rounding ρ (DeviationRoundingError, a few
// ulps of |U|) moves the curve by ρ/|G| (G the tangent gradient) and so h by up to that; beyond
// it, 1e-12 is the target (a polyline vertex misses an extremum by up to
// spacing²·curvature ~ 1e-4). On a nearly axisymmetric orbit (d along the axis: h almost
// constant, range < 1e-6) the extremum condition holds along the whole curve to ~range and the
// Newton oracle is singular: the vertex bracket alone applies there.
constexpr double kHExtremumTolerance = 1e-12;
void ExpectHExtrema(const Energy& energy, const ClosedOrbit& o, const std::string& what) {
  size_t lo = 0, hi = 0;
  for (size_t i = 0; i < o.points.size(); ++i) {
    const double h = o.points[i].dot(energy.d);
    EXPECT_GE(h, o.h_min - 1e-15) << what;
    EXPECT_LE(h, o.h_max + 1e-15) << what;
    if (h < o.points[lo].dot(energy.d)) lo = i;
    if (h > o.points[hi].dot(energy.d)) hi = i;
  }
  EXPECT_EQ(o.h_changes_sign, o.h_min < 0.0 && o.h_max > 0.0) << what;
  if (o.h_max - o.h_min < 1e-6) return;
  const double u = o.U - energy.offset;
  for (const auto& [index, value] : {std::pair{lo, o.h_min}, std::pair{hi, o.h_max}}) {
    const Eigen::Vector3d& n = o.points[index];
    const Eigen::Vector3d g = 2.0 * energy.Q * n + energy.b;
    const double G = (g - g.dot(n) * n).norm();
    const double rounding = 8.0 * 0x1p-53 * (std::abs(energy.offset) + energy.Scale());
    EXPECT_NEAR(value, OracleHExtremum(energy, n, u), kHExtremumTolerance + 2.0 * rounding / G)
        << what;
  }
}

PortraitOptions WithOrbits(int per_family) {
  PortraitOptions options;
  options.orbits_per_family = per_family;
  return options;
}

// The scenes walked: the paper's Fig. 2 setting with d in general position, along the middle
// axis (two figure-eights and a seam) and along the major axis (heteroclinic), and a free body.
std::vector<Energy> Scenes() {
  return {testing::MakeScene(Eigen::Vector3d(0.3, 0.5, 0.8)),
          testing::MakeScene(Eigen::Vector3d(0.0, 1.0, 0.0)),
          testing::MakeScene(Eigen::Vector3d(0.0, 0.0, 1.0)),
          testing::MakeScene(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0, 0.0)};
}

// Towards each centre along its tangent eigen-directions, r = 1e-3 … 1e-7 rad: the period tends
// to the linear limit 2πL/√(k1 k2) as T = T0 (1 + O(r²)).
TEST(Edges, SmallOrbitsTendToTheLinearLimit) {
  for (const Energy& energy : Scenes()) {
    const Portrait p = TracePortrait(energy, WithOrbits(0));
    for (size_t i = 0; i < p.equilibria.equilibria.size(); ++i) {
      const Equilibrium& c = p.equilibria.equilibria[i];
      if (!IsCentre(c.type)) continue;
      const Eigen::Vector2d k = OracleCurvatures(energy, c.n);
      const double T0 = 2.0 * std::numbers::pi * energy.L / std::sqrt(k[0] * k[1]);
      for (int j = 0; j < 2; ++j) {
        for (double r = 1e-3; r >= 0.99e-7; r /= 10.0) {
          const Eigen::Vector3d start = c.n * std::cos(r) + c.tangent[j] * std::sin(r);
          const std::string what = "centre " + std::to_string(i) + " r " + std::to_string(r);
          Orbit o;
          if (!Answers([&] { o = OrbitThrough(energy, p.equilibria, p.reeb_graph, start); }, what))
            continue;
          ExpectOnSurfaces(energy, o, what);
          ExpectHExtrema(energy, o, what);
          // T = T0 (1 + c r² + …): |c| = 0.3 … 1.1 in these scenes (measured from the r² law at
          // r = 1e-3 … 1e-5), so 2r² bounds the amplitude correction; 1e-10 is the issue's
          // target for the tracer itself, down to r = 1e-6. Below, the orbit's offset from the
          // centre's level is ~k r²/2 ≈ 5e-14·|U|, a few hundred ulps, and the start point's own
          // level is rounded by ~1e-16·|U| / (k r²) relatively (2.7e-11 measured at 1e-7).
          const double tolerance = (r >= 0.99e-6 ? 1e-10 : 1e-9) + 2.0 * r * r;
          EXPECT_NEAR(o.period / T0, 1.0, tolerance) << what;
        }
      }
    }
  }
}

// Towards each separatrix from both sides, |U − U_s| = δ|U_s| for δ = 1e-3 … 1e-12, along the
// saddle's descending and ascending directions. The free body's periods against Landau–Lifshitz:
// the level's rounding (a few ulps of U) moves δ by ~4e-16/δ relatively, and T ∝ log(1/δ), so the
// two may differ by 4e-16/(δ log(1/δ)) besides the integrator's 1e-10.
TEST(Edges, OrbitsNearEverySeparatrix) {
  int answered = 0, refused = 0;
  const std::vector<Energy> scenes = Scenes();
  for (size_t scene = 0; scene < scenes.size(); ++scene) {
    const Energy& energy = scenes[scene];
    const bool free_body = energy.b.norm() == 0.0 && energy.Q.isDiagonal();
    const Portrait p = TracePortrait(energy, WithOrbits(0));
    for (size_t i = 0; i < p.equilibria.equilibria.size(); ++i) {
      const Equilibrium& s = p.equilibria.equilibria[i];
      if (s.type != EquilibriumType::kSaddle) continue;
      for (int j = 0; j < 2; ++j) {
        for (double sign : {1.0, -1.0}) {
          for (double delta = 1e-3; delta >= 0.99e-12; delta /= 10.0) {
            const double r = std::sqrt(2.0 * delta * std::abs(s.U) / std::abs(s.curvature[j]));
            const Eigen::Vector3d start = s.n * std::cos(r) + sign * s.tangent[j] * std::sin(r);
            const std::string what = "scene " + std::to_string(scene) + " saddle " +
                                     std::to_string(i) + " j " + std::to_string(j) + " delta " +
                                     std::to_string(delta);
            Orbit o;
            if (!Answers([&] { o = OrbitThrough(energy, p.equilibria, p.reeb_graph, start); },
                         what)) {
              ++refused;
              continue;
            }
            ++answered;
            ExpectOnSurfaces(energy, o, what);
            ExpectHExtrema(energy, o, what);
            EXPECT_LT(o.closing_error, 1e-10) << what;
            if (free_body) {
              const double d = std::abs(o.U - s.U) / std::abs(s.U);
              const double T =
                  testing::LandauLifshitz(energy.Q.diagonal(), o.points[0], energy.L).period;
              EXPECT_NEAR(o.period, T, (1e-10 + 4e-16 / (d * std::log(1.0 / d))) * T) << what;
            }
          }
        }
      }
    }
  }
  std::printf("near separatrices: %d answered, %d refused\n", answered, refused);
  EXPECT_GT(answered, 10 * refused);
}

// The near-symmetric rotor A = B, d = (0.6ε, 0.8ε, 1): for ε → 0 a circle of equilibria (at
// h = −g/s) splits into two centres and two saddles with tangential curvature ~ε·scale.
TEST(Edges, NearSymmetricRotors) {
  for (double epsilon = 1e-2; epsilon >= 0.99e-14; epsilon /= 10.0) {
    const Energy energy = testing::MakeScene(Eigen::Vector3d(0.6 * epsilon, 0.8 * epsilon, 1.0),
                                             2.0, 0.4, {1.0, 1.0, 1.1});
    const std::string what = "epsilon " + std::to_string(epsilon);
    Portrait p;
    const bool ok = Answers([&] { p = TracePortrait(energy, WithOrbits(2)); }, what);
    std::printf("eps %.0e: %s, %zu equilibria, %zu circles\n", epsilon, ok ? "answered" : "refused",
                p.equilibria.equilibria.size(), p.equilibria.circles.size());
    if (!ok) continue;
    EXPECT_EQ(p.equilibria.centres - p.equilibria.saddles, 2) << what;
    for (const Orbit& o : p.orbits) {
      ExpectOnSurfaces(energy, o, what);
      ExpectHExtrema(energy, o, what);
    }
  }
}

// A spherical rotor (A = B = C) with gravity and suspension terms and any d: U2 depends on h = n·d
// alone, so {h = −Mge cosρ / (e² Re N1)} = {h = −0.25} is a circle of equilibria, reported every
// time.
TEST(Edges, SphericalRotorsHaveACircleOfEquilibria) {
  const Eigen::Vector3d directions[] = {
      {1, 0, 0},  {0, 1, 0},    {0, 0, 1},     {1, 1, 0},  {1, 1, 1},  {0.3, 0.5, 0.8},
      {-2, 1, 3}, {1e-3, 0, 1}, {0.6, 0.8, 0}, {5, -1, 2}, {1, 2, -3}, {0.1, 0.2, 0.97}};
  for (const Eigen::Vector3d& d : directions) {
    const Energy energy = testing::MakeScene(d, 0.2, 0.4, {1.0, 1.0, 1.0});
    std::ostringstream what;
    what << "d = " << d.transpose();
    EquilibriumSet set;
    const bool ok = Answers([&] { set = FindEquilibria(energy); }, what.str());
    std::printf("%s: %s %zu circles\n", what.str().c_str(), ok ? "ok" : "refused",
                set.circles.size());
    EXPECT_TRUE(ok) << what.str();
    if (!ok) continue;
    ASSERT_EQ(set.circles.size(), 1u) << what.str();
    EXPECT_EQ(set.equilibria.size(), 2u) << what.str();
  }
}

// Saddles whose levels differ by less than the separatrix tracer's level resolution (d on a
// principal axis up to 1e-12: the symmetry that equalises them is broken at 1e-12) have their
// branches merged and the gap recorded; the Reeb graph, decided from the levels (reeb_graph.h),
// has the seam band there unless the gap is within the rounding of U. A start point inside the
// gap is answered or refused with the reason (InputError), never an internal error.
TEST(Edges, MergedSaddleLevelsAreRefusedWithTheReason) {
  int merged = 0, refused = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (double tilt : {1e-12, 3e-12, 1e-11}) {
      const Eigen::Vector3d d =
          Eigen::Vector3d::Unit(axis) + tilt * Eigen::Vector3d(0.6, 0.8, -0.5);
      const Energy energy = testing::MakeScene(d);
      Portrait p;
      if (!Answers([&] { p = TracePortrait(energy, WithOrbits(0)); }, "scene")) continue;
      for (const Separatrix& s : p.separatrices) {
        if (s.level_gap == 0.0) continue;
        ++merged;
        const Equilibrium& a = p.equilibria.equilibria[static_cast<size_t>(s.saddle)];
        const Equilibrium& b = p.equilibria.equilibria[static_cast<size_t>(s.to)];
        for (double fraction : {0.25, 0.5, 0.75}) {
          const double U = a.U + fraction * (b.U - a.U);
          for (int j = 0; j < 2; ++j) {
            const double r = std::sqrt(2.0 * std::abs(U - a.U) / std::abs(a.curvature[j]));
            const Eigen::Vector3d start = a.n * std::cos(r) + a.tangent[j] * std::sin(r);
            try {
              OrbitThrough(energy, p.equilibria, p.reeb_graph, start);
            } catch (const InputError& e) {
              ++refused;
              EXPECT_NE(std::string(e.what()).find("saddle"), std::string::npos) << e.what();
            } catch (const std::exception& e) {
              ADD_FAILURE() << "axis " << axis << " tilt " << tilt << ": " << e.what();
            }
          }
        }
      }
    }
  }
  std::printf("merged saddle pairs %d, band start points refused %d\n", merged, refused);
}

}  // namespace
}  // namespace gyrophase
