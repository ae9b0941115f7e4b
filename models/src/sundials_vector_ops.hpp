#pragma once
// Private: compiled replacements for the serial N_Vector's element-wise kernels.
//
// Why: Debian 12's libsundials (6.4.1) is built without optimisation (its kernels keep their
// loop counters on the stack: `objdump -d libsundials_cvode.so.6.4.1`), and on a flight's ~30
// states CVODE's per-step vector work then cost more than the right-hand side itself (callgrind
// on the turbulent cruise: 39 % of the instructions in N_VLinearSum alone). SUNDIALS lets a
// vector's operations be replaced through its ops table, which every clone copies, so one call
// on the vectors a solver is created from reaches all the vectors it makes.
//
// The replacements compute, element by element, exactly the floating-point expressions of the
// library's serial kernels, including its special cases of the coefficients (a * (x + y) when
// a == b rounds differently from a * x + b * y) and, for the fused operations the library leaves
// unset, the sequence of scale and linear-sum calls its generic fallback makes. Sums are taken in
// index order. Results are therefore bit-identical to the library's (tested on a whole flight,
// tests/models/sundials_vector_ops_test.cpp); only the instructions change.
#include <sundials/sundials_nvector.h>

namespace fdi::sundials {

// Replaces the hot element-wise operations of a serial vector (N_VNew_Serial) by compiled ones.
void use_compiled_serial_ops(N_Vector v);

// Puts the library's own serial kernels back (for the tests that compare the two).
void use_library_serial_ops(N_Vector v);

}  // namespace fdi::sundials
