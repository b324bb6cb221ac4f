#pragma once
// The slow part of a signal sampled from the un-averaged rotor (dynamics/full_rotor.h) over a
// window of a few spin periods: what the averaged equations' variables are at the window's
// centre.
//
// Model of the samples over the window [tc − T/2, tc + T/2]:
//   s(t) = Σ_{j≤d} c_j P_j(τ) + Σ_{k=1..H} (a_k cos kφ + b_k sin kφ),
//   τ = (t − tc)/(T/2),  φ = ω (t − tc),
// a polynomial of degree d (Legendre P_j, for conditioning) for the slow motion, and the first
// H harmonics of the spin ω for what the spin puts into it. The estimate is the polynomial at
// the centre, Σ c_j P_j(0), by least squares (column-pivoting Householder QR).
//
// Why not a plain mean: over a window of K spin periods the slow motion turns by the nutation
// phase K · 2π ν/ω (ν the nutation rate); a mean of a sinusoid over ±θ keeps only sin θ/θ of
// it: over 4 periods at ν/ω = 0.1 (a 5 % triaxial rotor) θ = 1.26 and the mean misses 24 % of
// the nutation's swing. A degree-d polynomial follows a sinusoid of phase extent 2θ to
// θ^(d+1)/(d+1)! of its amplitude: 2e-5 for d = 8, θ = 1.26 (tests/dynamics checks this on a
// synthetic signal with a known slow part).

#include <Eigen/Core>
#include <vector>

namespace gyrophase {

struct SlowEstimateOptions {
  int degree = 8;     // d
  int harmonics = 2;  // H
};

// `t` ascending; `values` one row per t and one column per signal (all fitted with the same
// basis); at least degree + 1 + 2 harmonics samples; ω in rad/s; T/2 is the larger distance
// from tc to an end of t. Returns one estimate per column. Throws std::invalid_argument for
// too few samples.
Eigen::VectorXd SlowEstimate(const std::vector<double>& t, const Eigen::MatrixXd& values, double tc,
                             double omega, const SlowEstimateOptions& options = {});

}  // namespace gyrophase
