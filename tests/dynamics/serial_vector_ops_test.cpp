// The direct serial vector operations (dynamics/serial_vector_ops.h) against SUNDIALS' own
// serial ones, the oracle: every result bit for bit the same (linear sum, WRMS norm, linear
// combination), for every case of the
// coefficients the serial library tells apart (±1, a = b, a = -b, else), with z a third vector
// or an alias of x or y, and for 6 components (this project's systems) and 13.
#include "dynamics/serial_vector_ops.h"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>

#include <cstring>
#include <random>
#include <vector>

namespace gyrophase {
namespace {

class SerialVectors : public testing::TestWithParam<int> {
 protected:
  void SetUp() override { ASSERT_EQ(SUNContext_Create(nullptr, &context_), 0); }
  void TearDown() override {
    for (N_Vector v : vectors_) N_VDestroy(v);
    SUNContext_Free(&context_);
  }
  N_Vector Random(std::mt19937_64& rng) {
    N_Vector v = N_VNew_Serial(GetParam(), context_);
    vectors_.push_back(v);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int i = 0; i < GetParam(); ++i) NV_Ith_S(v, i) = u(rng);
    return v;
  }
  N_Vector CopyOf(N_Vector from) {
    N_Vector v = N_VClone(from);
    vectors_.push_back(v);
    N_VScale_Serial(1.0, from, v);
    return v;
  }
  bool SameBits(N_Vector a, N_Vector b) const {
    return std::memcmp(NV_DATA_S(a), NV_DATA_S(b), sizeof(double) * GetParam()) == 0;
  }
  SUNContext context_ = nullptr;
  std::vector<N_Vector> vectors_;
};

TEST_P(SerialVectors, LinearSumIsTheSerialLibrarysBitForBit) {
  std::mt19937_64 rng(20261224);
  const double r = 0.7390851332151607;
  const std::vector<double> coefficients = {1.0, -1.0, 0.0, 0.5, -0.5, r, -r, 2.75, 1e-300};
  for (double a : coefficients)
    for (double b : coefficients)
      for (int alias = 0; alias < 3; ++alias) {  // z separate, z = x, z = y
        N_Vector x = Random(rng), y = Random(rng);
        N_Vector x2 = CopyOf(x), y2 = CopyOf(y);
        N_Vector z = alias == 1 ? x : alias == 2 ? y : Random(rng);
        N_Vector z2 = alias == 1 ? x2 : alias == 2 ? y2 : CopyOf(z);
        N_VLinearSum_Serial(a, x, b, y, z);
        DirectLinearSum(a, x2, b, y2, z2);
        EXPECT_TRUE(SameBits(z, z2)) << "a " << a << " b " << b << " alias " << alias;
      }
}

TEST_P(SerialVectors, WrmsNormIsTheSerialLibrarysBitForBit) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    N_Vector x = Random(rng), w = Random(rng);
    const double serial = N_VWrmsNorm_Serial(x, w), direct = DirectWrmsNorm(x, w);
    EXPECT_EQ(std::memcmp(&serial, &direct, sizeof serial), 0) << serial << " " << direct;
  }
  N_Vector zero = Random(rng), w = Random(rng);
  N_VConst_Serial(0.0, zero);
  EXPECT_EQ(DirectWrmsNorm(zero, w), 0.0);
  EXPECT_EQ(N_VWrmsNorm_Serial(zero, w), 0.0);
}

TEST_P(SerialVectors, LinearCombinationIsTheSerialLibrarysBitForBit) {
  // 1 to 17 terms (Verner's 16 stages and the solution), some coefficients exactly 0 (skipped
  // by the direct sum: the same bits for these finite vectors), c_0 = 1 or not, and z a separate
  // vector, X_0 (the library's in-place cases) or a later term (its loops then read partial
  // sums); nvec = 2 goes through the linear sum's cases. For 13 components the direct
  // operation hands every call to the library's routine: that case checks the dispatch only.
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int nvec = 1; nvec <= 17; ++nvec)
    for (int first = 0; first < 3; ++first)      // c_0 = 1, c_0 = -1, c_0 random
      for (int alias = 0; alias < 3; ++alias) {  // z separate, z = X_0, z = X_last
        if (alias == 2 && nvec < 2) continue;
        std::vector<double> c(static_cast<size_t>(nvec));
        for (double& ci : c) ci = u(rng) < -1.0 ? 0.0 : u(rng);  // a quarter exactly 0
        c[0] = first == 0 ? 1.0 : first == 1 ? -1.0 : c[0];
        std::vector<N_Vector> X, X2;
        for (int i = 0; i < nvec; ++i) {
          X.push_back(Random(rng));
          X2.push_back(CopyOf(X.back()));
        }
        const size_t k = alias == 2 ? X.size() - 1 : 0;
        N_Vector z = alias == 0 ? Random(rng) : X[k];
        N_Vector z2 = alias == 0 ? CopyOf(z) : X2[k];
        ASSERT_EQ(N_VLinearCombination_Serial(nvec, c.data(), X.data(), z), 0);
        ASSERT_EQ(DirectLinearCombination(nvec, c.data(), X2.data(), z2), 0);
        EXPECT_TRUE(SameBits(z, z2)) << "nvec " << nvec << " c0 " << c[0] << " alias " << alias;
      }
}

// CVODE makes its vectors by cloning the one it is given: the clones carry the operations.
TEST_P(SerialVectors, ClonesCarryTheInstalledOperations) {
  std::mt19937_64 rng(1);
  N_Vector v = Random(rng);
  InstallDirectSerialOps(v);
  N_Vector clone = N_VClone(v);
  vectors_.push_back(clone);
  EXPECT_EQ(clone->ops->nvlinearsum, &DirectLinearSum);
  EXPECT_EQ(clone->ops->nvwrmsnorm, &DirectWrmsNorm);
  EXPECT_EQ(clone->ops->nvlinearcombination, &DirectLinearCombination);
}

INSTANTIATE_TEST_SUITE_P(Lengths, SerialVectors, testing::Values(6, 13));

}  // namespace
}  // namespace gyrophase
