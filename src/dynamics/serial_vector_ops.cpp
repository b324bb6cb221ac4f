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

int DirectLinearCombination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  // The library's own routine for one term, for lengths other than 6 and where z is one of
  // X_1, X_2, ... (its loops then read partial sums); a linear sum for two terms, as there.
  bool z_is_a_later_term = false;
  for (int i = 1; i < nvec; ++i) z_is_a_later_term = z_is_a_later_term || X[i] == z;
  if (nvec < 2 || NV_LENGTH_S(z) != 6 || z_is_a_later_term)
    return N_VLinearCombination_Serial(nvec, c, X, z);
  if (nvec == 2) {
    DirectLinearSum(c[0], X[0], c[1], X[1], z);
    return 0;
  }
  // z = c_0 X_0 + c_1 X_1 + ... in the library's order, held in registers. With z = X_0 the
  // library scales z in place by c_0 (or skips that when c_0 = 1: the same bits, 1·x = x).
  constexpr int kN = 6;
  sunrealtype acc[kN];
  const sunrealtype* x0 = NV_DATA_S(X[0]);
  for (int j = 0; j < kN; ++j) acc[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; ++i) {
    const sunrealtype ci = c[i];
    if (ci == 0.0) continue;  // + 0·x changes no finite sum (see the header)
    const sunrealtype* xi = NV_DATA_S(X[i]);
    for (int j = 0; j < kN; ++j) acc[j] += ci * xi[j];
  }
  sunrealtype* zd = NV_DATA_S(z);
  for (int j = 0; j < kN; ++j) zd[j] = acc[j];
  return 0;
}

void InstallDirectSerialOps(N_Vector serial) {
  serial->ops->nvlinearsum = DirectLinearSum;
  serial->ops->nvwrmsnorm = DirectWrmsNorm;
  serial->ops->nvlinearcombination = DirectLinearCombination;
}

}  // namespace gyrophase
