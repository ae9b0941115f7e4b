// Compiled element-wise kernels for the serial N_Vector (why: sundials_vector_ops.hpp). Each
// computes the same expression per element as the library kernel it replaces; x86-64 without
// -march has no fused multiply-add, so a * x + y is rounded twice here as there.
#include "sundials_vector_ops.hpp"

#include <nvector/nvector_serial.h>

#include <cmath>
#include <cstddef>

namespace fdi::sundials {
namespace {

using Index = sunindextype;

inline Index length(N_Vector v) { return NV_LENGTH_S(v); }
inline sunrealtype* data(N_Vector v) { return NV_DATA_S(v); }

// z = a x + b y, with the library's special cases (which change the rounding only where they
// factor a coefficient out: a (x + y), a (x - y)). The in-place forms come first, as there.
void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const Index n = length(x);
  const sunrealtype* xd = data(x);
  const sunrealtype* yd = data(y);
  sunrealtype* zd = data(z);
  if (b == 1.0 && z == y) {  // y += a x
    for (Index i = 0; i < n; ++i) zd[i] = yd[i] + a * xd[i];
    return;
  }
  if (a == 1.0 && z == x) {  // x += b y
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] + b * yd[i];
    return;
  }
  if (a == 1.0 && b == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
  } else if (a == 1.0 && b == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
  } else if (a == -1.0 && b == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
  } else if (a == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = b * yd[i] + xd[i];
  } else if (b == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = a * xd[i] + yd[i];
  } else if (a == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = b * yd[i] - xd[i];
  } else if (b == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = a * xd[i] - yd[i];
  } else if (a == b) {
    for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b) {
    for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (Index i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

// z = c x (the library's copy and negation for c = +-1 are the same numbers).
void scale(sunrealtype c, N_Vector x, N_Vector z) {
  const Index n = length(x);
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = c * xd[i];
}

void constant(sunrealtype c, N_Vector z) {
  const Index n = length(z);
  sunrealtype* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = c;
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const Index n = length(x);
  const sunrealtype *xd = data(x), *yd = data(y);
  sunrealtype* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void quotient(N_Vector x, N_Vector y, N_Vector z) {
  const Index n = length(x);
  const sunrealtype *xd = data(x), *yd = data(y);
  sunrealtype* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const Index n = length(x);
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = std::abs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const Index n = length(x);
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, sunrealtype b, N_Vector z) {
  const Index n = length(x);
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

// Sum of (x_i w_i)^2 in index order (the order fixes the rounding).
sunrealtype weighted_square_sum(N_Vector x, N_Vector w) {
  const Index n = length(x);
  const sunrealtype *xd = data(x), *wd = data(w);
  sunrealtype sum = 0.0;
  for (Index i = 0; i < n; ++i) {
    const sunrealtype p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

sunrealtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<sunrealtype>(length(x)));
}

sunrealtype max_norm(N_Vector x) {
  const Index n = length(x);
  const sunrealtype* xd = data(x);
  sunrealtype m = 0.0;
  for (Index i = 0; i < n; ++i)
    if (std::abs(xd[i]) > m) m = std::abs(xd[i]);
  return m;
}

sunrealtype minimum(N_Vector x) {
  const Index n = length(x);
  const sunrealtype* xd = data(x);
  sunrealtype m = xd[0];
  for (Index i = 1; i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}

// The library leaves the fused operations unset; its generic fallback then calls scale and
// linear_sum in this order (z = c0 X0, then z += c_i X_i), which per element is exactly this.
// Each element depends on that element alone, so one pass over the elements gives the same
// numbers even where z is one of the X_i.
int linear_combination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  const Index n = length(z);
  sunrealtype* zd = data(z);
  const sunrealtype* x0 = data(X[0]);
  for (Index j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; ++i) {
    const sunrealtype* xi = data(X[i]);
    const sunrealtype ci = c[i];
    for (Index j = 0; j < n; ++j) zd[j] = zd[j] + ci * xi[j];
  }
  return 0;
}

// Fallback of the library: Z_i = a_i x + Y_i for each i (linear_sum with b = 1).
int scale_add_multi(int nvec, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) linear_sum(a[i], x, 1.0, Y[i], Z[i]);
  return 0;
}

}  // namespace

void use_compiled_serial_ops(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = product;
  o->nvdiv = quotient;
  o->nvscale = scale;
  o->nvabs = absolute;
  o->nvinv = inverse;
  o->nvaddconst = add_constant;
  o->nvmaxnorm = max_norm;
  o->nvmaxnormlocal = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwsqrsumlocal = weighted_square_sum;
  o->nvmin = minimum;
  o->nvminlocal = minimum;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
}

void use_library_serial_ops(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = N_VLinearSum_Serial;
  o->nvconst = N_VConst_Serial;
  o->nvprod = N_VProd_Serial;
  o->nvdiv = N_VDiv_Serial;
  o->nvscale = N_VScale_Serial;
  o->nvabs = N_VAbs_Serial;
  o->nvinv = N_VInv_Serial;
  o->nvaddconst = N_VAddConst_Serial;
  o->nvmaxnorm = N_VMaxNorm_Serial;
  o->nvmaxnormlocal = N_VMaxNorm_Serial;
  o->nvwrmsnorm = N_VWrmsNorm_Serial;
  o->nvwsqrsumlocal = N_VWSqrSumLocal_Serial;
  o->nvmin = N_VMin_Serial;
  o->nvminlocal = N_VMin_Serial;
  o->nvlinearcombination = nullptr;
  o->nvscaleaddmulti = nullptr;
}

}  // namespace fdi::sundials
