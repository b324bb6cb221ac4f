#pragma once
// Direct replacements for three of SUNDIALS' serial N_Vector operations, the ones the
// integrators spend most of their vector time in on this project's 6-component systems: the
// linear sum z = a·x + b·y (CVODE's predictor: q(q+1)/2 sums of the Nordsieck history), the
// weighted RMS norm (every error test and iteration) and the linear combination (ARKODE's
// stages and solutions). N_Vector_Serial reaches each through a
// dispatch on the coefficients into small helpers; for 6 components the calls cost more than
// the arithmetic. These do the same arithmetic in the same order with the same case analysis
// (a = b = 1, a = 1 and b = -1, a = ±1, b = ±1, a = b, a = -b, else), so every result is
// bit-identical to the serial library's (tests/dynamics/serial_vector_ops_test.cpp): the
// solver takes exactly the same steps, faster (10⁴ nutation periods: 2.9 s -> 1.9 s).

#include <nvector/nvector_serial.h>
#include <sundials/sundials_nvector.h>

namespace gyrophase {

// Installs the three operations in a serial vector's operation table. CVODE clones its
// vectors from the one given to CVodeInit, and a clone copies the table, so installing them
// in that vector before CVodeInit covers all of CVODE's vectors.
void InstallDirectSerialOps(N_Vector serial);

// The data of a serial vector (NV_DATA_S): what N_VGetArrayPointer returns for one, without
// its two calls through the operation table. For the vectors the integrators hand to the
// right-hand side and root callbacks, all clones of the serial vector they were made with.
inline sunrealtype* SerialData(N_Vector serial) { return NV_DATA_S(serial); }

// The operations themselves (for tests).
void DirectLinearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z);
sunrealtype DirectWrmsNorm(N_Vector x, N_Vector w);
// z = Σ c_i X_i, bit-identical to N_VLinearCombination_Serial (ARKODE's stages and solutions,
// CVODE's interpolation) for finite vectors: for this project's 6 components summed in
// registers; other lengths, and z one of X_1, X_2, ... (the library's loops then read partial
// sums), go to the library's own routine. A term with c_i = 0 (i ≥ 1) is skipped — Verner's
// tableau has 50 of its 135 stage terms zero, and ARKODE passes them all; the library adds
// 0·x_i, which changes no finite sum other than −0 + 0 = +0, and turns the sum into NaN where
// x_i is infinite or NaN (here the result stays the other terms', which ARKODE's error test
// then judges).
int DirectLinearCombination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z);

}  // namespace gyrophase
