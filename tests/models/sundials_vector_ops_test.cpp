// The compiled serial-vector kernels (models/src/sundials_vector_ops.hpp) give bit for bit the
// numbers of the library's own: each operation with every special case of its coefficients and
// every aliasing of its arguments, and whole integrations by CVODE (Adams, BDF) and ARKODE (ERK)
// of the Lorenz system, where a change of one ulp of the initial state shows in the outputs.
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include "../../models/src/sundials_vector_ops.hpp"
#include "fdi/models/random.hpp"

namespace fdi {
namespace sundials_vector_ops_test {

constexpr int kLength = 29;  // the turbulent cruise's state size

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

class Context {
 public:
  Context() { SUNContext_Create(nullptr, &ctx_); }
  ~Context() { SUNContext_Free(&ctx_); }
  SUNContext get() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

// Vectors with library or compiled ops, filled with the same draws.
struct VectorSet {
  std::vector<N_Vector> v;
  VectorSet(SUNContext ctx, bool compiled, int count, std::uint64_t seed) {
    Rng rng(seed);
    for (int k = 0; k < count; ++k) {
      N_Vector x = N_VNew_Serial(kLength, ctx);
      if (compiled) sundials::use_compiled_serial_ops(x);
      else sundials::use_library_serial_ops(x);
      for (int i = 0; i < kLength; ++i) NV_Ith_S(x, i) = (rng.uniform01() - 0.3) * 7.0;
      v.push_back(x);
    }
  }
  ~VectorSet() {
    for (N_Vector x : v) N_VDestroy(x);
  }
};

// Runs `op` on both sets (library first) and compares every element of every vector.
void expect_same(SUNContext ctx, const std::function<double(std::vector<N_Vector>&)>& op, const char* what) {
  VectorSet lib(ctx, false, 6, 42), fast(ctx, true, 6, 42);
  const double r_lib = op(lib.v), r_fast = op(fast.v);
  EXPECT_TRUE(same_bits(r_lib, r_fast)) << what << ": " << r_lib << " vs " << r_fast;
  for (size_t k = 0; k < lib.v.size(); ++k)
    for (int i = 0; i < kLength; ++i)
      ASSERT_TRUE(same_bits(NV_Ith_S(lib.v[k], i), NV_Ith_S(fast.v[k], i)))
          << what << ": vector " << k << " element " << i;
}

TEST(SundialsVectorOps, LinearSumEveryCoefficientCaseAndAliasing) {
  Context ctx;
  const double coefficients[] = {1.0, -1.0, 0.3, -0.3, 2.5, 0.0};
  for (double a : coefficients)
    for (double b : coefficients)
      for (int alias = 0; alias < 3; ++alias) {  // z distinct, z = x, z = y
        const std::string what = "linear sum a=" + std::to_string(a) + " b=" + std::to_string(b) +
                                 " alias=" + std::to_string(alias);
        expect_same(
            ctx.get(),
            [&](std::vector<N_Vector>& v) {
              N_Vector z = alias == 0 ? v[2] : alias == 1 ? v[0] : v[1];
              N_VLinearSum(a, v[0], b, v[1], z);
              return 0.0;
            },
            what.c_str());
      }
}

TEST(SundialsVectorOps, ElementwiseOperationsAndNorms) {
  Context ctx;
  using V = std::vector<N_Vector>;
  for (double c : {1.0, -1.0, 0.7}) {
    expect_same(ctx.get(), [c](V& v) { N_VScale(c, v[0], v[1]); return 0.0; }, "scale");
    expect_same(ctx.get(), [c](V& v) { N_VScale(c, v[0], v[0]); return 0.0; }, "scale in place");
    expect_same(ctx.get(), [c](V& v) { N_VAddConst(v[0], c, v[1]); return 0.0; }, "add constant");
    expect_same(ctx.get(), [c](V& v) { N_VConst(c, v[0]); return 0.0; }, "constant");
  }
  expect_same(ctx.get(), [](V& v) { N_VProd(v[0], v[1], v[2]); return 0.0; }, "product");
  expect_same(ctx.get(), [](V& v) { N_VDiv(v[0], v[1], v[2]); return 0.0; }, "quotient");
  expect_same(ctx.get(), [](V& v) { N_VAbs(v[0], v[1]); return 0.0; }, "abs");
  expect_same(ctx.get(), [](V& v) { N_VInv(v[0], v[1]); return 0.0; }, "inverse");
  expect_same(ctx.get(), [](V& v) { return N_VWrmsNorm(v[0], v[1]); }, "wrms norm");
  expect_same(ctx.get(), [](V& v) { return N_VWSqrSumLocal(v[0], v[1]); }, "weighted square sum");
  expect_same(ctx.get(), [](V& v) { return N_VMaxNorm(v[0]); }, "max norm");
  expect_same(ctx.get(), [](V& v) { return N_VMin(v[0]); }, "min");
}

// The fused operations against the library's fallback (they are unset in its serial vector).
TEST(SundialsVectorOps, FusedOperationsMatchTheLibraryFallback) {
  Context ctx;
  using V = std::vector<N_Vector>;
  for (int nvec = 1; nvec <= 5; ++nvec) {
    std::vector<double> c = {1.0, -0.5, 0.25, -1.0, 3.0};
    c.resize(static_cast<size_t>(nvec));
    expect_same(ctx.get(), [&](V& v) { N_VLinearCombination(nvec, c.data(), v.data(), v[5]); return 0.0; },
                "linear combination");
    expect_same(ctx.get(), [&](V& v) { N_VLinearCombination(nvec, c.data(), v.data(), v[0]); return 0.0; },
                "linear combination into X[0]");
    expect_same(ctx.get(),
                [&](V& v) { N_VScaleAddMulti(nvec, c.data(), v[5], v.data(), v.data()); return 0.0; },
                "scale add multi in place");
    expect_same(ctx.get(),
                [&](V& v) {
                  N_Vector z[5];
                  for (int i = 0; i < nvec; ++i) z[i] = v[static_cast<size_t>(4 - i)];
                  N_VScaleAddMulti(nvec, c.data(), v[5], v.data(), z);
                  return 0.0;
                },
                "scale add multi");
  }
}

// Lorenz (sigma 10, rho 28, beta 8/3), padded to the cruise's size with decaying states.
int lorenz(double, N_Vector y, N_Vector ydot, void*) {
  const double* x = N_VGetArrayPointer(y);
  double* d = N_VGetArrayPointer(ydot);
  d[0] = 10.0 * (x[1] - x[0]);
  d[1] = x[0] * (28.0 - x[2]) - x[1];
  d[2] = x[0] * x[1] - 8.0 / 3.0 * x[2];
  for (int i = 3; i < kLength; ++i) d[i] = -0.1 * i * x[i] + 0.01 * x[0];
  return 0;
}

enum class Method { adams, bdf, erk };

struct Integration {
  std::vector<double> out;
  long steps = 0;
};

Integration integrate(Method m, bool compiled, bool perturb = false) {
  Context ctx;
  N_Vector y = N_VNew_Serial(kLength, ctx.get());
  if (compiled) sundials::use_compiled_serial_ops(y);
  for (int i = 0; i < kLength; ++i) NV_Ith_S(y, i) = i < 3 ? 1.0 + 0.1 * i : 0.5;
  if (perturb) NV_Ith_S(y, 0) = std::nextafter(NV_Ith_S(y, 0), 2.0);
  Integration r;
  void* mem = nullptr;
  SUNNonlinearSolver nls = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver ls = nullptr;
  if (m == Method::erk) {
    mem = ERKStepCreate(lorenz, 0.0, y, ctx.get());
    ERKStepSStolerances(mem, 1e-8, 1e-10);
    ERKStepSetMaxNumSteps(mem, 200000);
  } else {
    mem = CVodeCreate(m == Method::adams ? CV_ADAMS : CV_BDF, ctx.get());
    CVodeInit(mem, lorenz, 0.0, y);
    CVodeSStolerances(mem, 1e-8, 1e-10);
    CVodeSetMaxNumSteps(mem, 200000);
    if (m == Method::adams) {
      nls = SUNNonlinSol_FixedPoint(y, 0, ctx.get());
      CVodeSetNonlinearSolver(mem, nls);
    } else {
      A = SUNDenseMatrix(kLength, kLength, ctx.get());
      ls = SUNLinSol_Dense(y, A, ctx.get());
      CVodeSetLinearSolver(mem, ls, A);
    }
  }
  double t = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double tout = 0.1 * k;
    const int flag = m == Method::erk ? ERKStepEvolve(mem, tout, y, &t, ARK_NORMAL) : CVode(mem, tout, y, &t, CV_NORMAL);
    EXPECT_GE(flag, 0) << "t = " << tout;
    for (int i = 0; i < kLength; ++i) r.out.push_back(NV_Ith_S(y, i));
  }
  if (m == Method::erk) {
    ERKStepGetNumSteps(mem, &r.steps);
    ERKStepFree(&mem);
  } else {
    CVodeGetNumSteps(mem, &r.steps);
    CVodeFree(&mem);
  }
  if (nls) SUNNonlinSolFree(nls);
  if (ls) SUNLinSolFree(ls);
  if (A) SUNMatDestroy(A);
  N_VDestroy(y);
  return r;
}

TEST(SundialsVectorOps, WholeIntegrationsAreBitIdentical) {
  for (Method m : {Method::adams, Method::bdf, Method::erk}) {
    const Integration lib = integrate(m, false), fast = integrate(m, true);
    ASSERT_EQ(lib.out.size(), fast.out.size());
    EXPECT_GT(lib.steps, 1000) << "the test should take many steps";
    EXPECT_EQ(lib.steps, fast.steps) << "method " << static_cast<int>(m);
    size_t differing = 0;
    for (size_t i = 0; i < lib.out.size(); ++i) differing += same_bits(lib.out[i], fast.out[i]) ? 0 : 1;
    EXPECT_EQ(differing, 0u) << "method " << static_cast<int>(m);
    // The check has teeth: one ulp of the initial state changes outputs.
    const Integration nudged = integrate(m, false, true);
    size_t moved = 0;
    for (size_t i = 0; i < lib.out.size(); ++i) moved += same_bits(lib.out[i], nudged.out[i]) ? 0 : 1;
    EXPECT_GT(moved, lib.out.size() / 2) << "method " << static_cast<int>(m);
  }
}

}  // namespace sundials_vector_ops_test
}  // namespace fdi
