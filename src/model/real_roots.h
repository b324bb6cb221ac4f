#pragma once
// Certified isolation of the real roots of a real polynomial (CGAL's Algebraic_kernel_d_1,
// Descartes' method over exact integers). Each double coefficient is converted exactly to a
// rational, so the roots found are exactly those of the polynomial as given; no grid scan and
// no tolerance decides how many there are. This is the only translation unit that includes
// CGAL: its headers are slow to compile.

#include <vector>

#include "model/polynomial.h"

namespace gyrophase {

struct RealRoot {
  double value = 0.0;  // the root to full double precision: for a root where p changes sign,
                       // the one toward zero of the two adjacent doubles around it (exact sign
                       // tests); else the midpoint of an isolating interval of relative width
                       // 2^-64, truncated to a double
  double lower = 0.0;  // an isolating interval [lower, upper] (rounded outward; for a sign
                       // change, the two adjacent doubles around the root)
  double upper = 0.0;
  int multiplicity = 1;
};

struct RealRootIsolation {
  std::vector<RealRoot> roots;  // ascending
  // Exact sign (-1, 0, +1) of the polynomial on the open intervals between consecutive roots:
  // interval_signs[0] on (-inf, r0), interval_signs[i] on (r_{i-1}, r_i), the last on (r_k, inf).
  std::vector<int> interval_signs;
};

// Throws std::invalid_argument for the zero polynomial (every x is a root) and for
// non-finite coefficients.
RealRootIsolation IsolateRealRoots(const Polynomial& p);

// Only the roots in the open interval (lo, hi), with the signs between them as above
// (interval_signs[0] on (lo, r0), the last on (r_k, hi)).
RealRootIsolation IsolateRealRoots(const Polynomial& p, double lo, double hi);

// Makes this thread's first root isolation now (of x² − 2), so that later ones need no lock.
// A thread's first isolation registers two CGAL thread_local objects with destructors, and
// glibc registers those under the dynamic loader's lock (__cxa_thread_atexit_impl), which a
// dlopen on another thread holds for its whole load. A caller about to load a large library
// in the background (the renderer's OSMesa and LLVM: about 50 ms) calls this first, so that
// its own first isolation does not wait for that load.
void PrepareRootIsolationOnThisThread();

}  // namespace gyrophase
