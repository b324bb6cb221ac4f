#include "dynamics/serial_vector_ops.h"

#include <nvector/nvector_serial.h>

#include <cmath>

namespace gyrophase {

void DirectLinearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  const sunrealtype* yd = NV_DATA_S(y);
  sunrealtype* zd = NV_DATA_S(z);
  // The serial library's cases, in its order (an alias z = x or z = y is element-wise safe).
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
  } else if (a == 1.0 && b == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
  } else if (a == -1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
  } else if (a == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = b * yd[i] + xd[i];
  } else if (b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + yd[i];
  } else if (a == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = b * yd[i] - xd[i];
  } else if (b == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] - yd[i];
  } else if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

sunrealtype DirectWrmsNorm(N_Vector x, N_Vector w) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  const sunrealtype* wd = NV_DATA_S(w);
  sunrealtype sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    const sunrealtype p = xd[i] * wd[i];
    sum += p * p;
  }
  const sunrealtype mean = sum / static_cast<sunrealtype>(n);
  return mean <= 0.0 ? 0.0 : std::sqrt(mean);  // SUNRsqrt
}

namespace {

// z = Σ c_i X_i for nvec >= 3 and z none of X_1.., element by element with the sum in the
// library's order (c_0 X_0, then + c_i X_i for i = 1, 2, ...). kN > 0: that many components,
// held in registers; kN = 0: any length.
template <sunindextype kN>
void Combine(int nvec, const sunrealtype* c, const N_Vector* X, sunindextype n, sunrealtype* zd) {
  if constexpr (kN > 0) {
    sunrealtype acc[kN];
    const sunrealtype* x0 = NV_DATA_S(X[0]);
    for (sunindextype j = 0; j < kN; ++j) acc[j] = c[0] * x0[j];
    for (int i = 1; i < nvec; ++i) {
      const sunrealtype ci = c[i];
      if (ci == 0.0) continue;  // + 0·x changes no finite sum (see the header)
      const sunrealtype* xi = NV_DATA_S(X[i]);
      for (sunindextype j = 0; j < kN; ++j) acc[j] += ci * xi[j];
    }
    for (sunindextype j = 0; j < kN; ++j) zd[j] = acc[j];
  } else {
    const sunrealtype* x0 = NV_DATA_S(X[0]);
    for (sunindextype j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
    for (int i = 1; i < nvec; ++i) {
      if (c[i] == 0.0) continue;
      const sunrealtype* xi = NV_DATA_S(X[i]);
      for (sunindextype j = 0; j < n; ++j) zd[j] += c[i] * xi[j];
    }
  }
}

}  // namespace

int DirectLinearCombination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  // The library's dispatch: a scale for one vector, a linear sum for two.
  if (nvec == 2) {
    DirectLinearSum(c[0], X[0], c[1], X[1], z);
    return 0;
  }
  bool z_is_a_later_term = false;
  for (int i = 1; i < nvec; ++i) z_is_a_later_term = z_is_a_later_term || X[i] == z;
  if (nvec < 3 || z_is_a_later_term) return N_VLinearCombination_Serial(nvec, c, X, z);
  // With z = X_0 the library scales z in place by c_0 (or skips that when c_0 = 1: the same
  // bits, 1·x = x) and adds the other terms in order: the sums below.
  const sunindextype n = NV_LENGTH_S(z);
  if (n == 6)
    Combine<6>(nvec, c, X, n, NV_DATA_S(z));
  else
    Combine<0>(nvec, c, X, n, NV_DATA_S(z));
  return 0;
}

void InstallDirectSerialOps(N_Vector serial) {
  serial->ops->nvlinearsum = DirectLinearSum;
  serial->ops->nvwrmsnorm = DirectWrmsNorm;
  serial->ops->nvlinearcombination = DirectLinearCombination;
}

}  // namespace gyrophase
