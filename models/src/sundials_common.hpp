#pragma once
// Private: what the CVODE and ARKODE wrappers share — context, vectors, tolerances, the
// right-hand-side trampoline and the error text.
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <span>
#include <stdexcept>
#include <string>

#include "fdi/models/ode_solver.hpp"
#include "sundials_vector_ops.hpp"

namespace fdi::sundials {

// The SUNDIALS context and the vectors a solver works on.
class SolverVectors {
 public:
  SolverVectors(int n, const IntegratorOptions& o, std::span<const double> typical) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
    y_ = N_VNew_Serial(n, ctx_);
    atol_ = N_VNew_Serial(n, ctx_);
    if (y_ == nullptr || atol_ == nullptr) throw std::runtime_error("N_VNew_Serial failed");
    // The solver clones its vectors from these, ops included (sundials_vector_ops.hpp).
    use_compiled_serial_ops(y_);
    use_compiled_serial_ops(atol_);
    for (int i = 0; i < n; ++i)
      NV_Ith_S(atol_, i) = o.rtol * o.atol_scale * std::max(typical[static_cast<size_t>(i)], 1e-12);
  }
  ~SolverVectors() {
    N_VDestroy(atol_);
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }
  SolverVectors(const SolverVectors&) = delete;
  SolverVectors& operator=(const SolverVectors&) = delete;

  SUNContext ctx() const { return ctx_; }
  N_Vector y() const { return y_; }
  N_Vector atol() const { return atol_; }
  std::span<double> data() const {
    return {N_VGetArrayPointer(y_), static_cast<size_t>(N_VGetLength(y_))};
  }
  void set(std::span<const double> v) const { std::copy(v.begin(), v.end(), N_VGetArrayPointer(y_)); }

 private:
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  N_Vector atol_ = nullptr;
};

// The solver's user data: the system and the last error message of SUNDIALS.
struct UserData {
  OdeSystem* system = nullptr;
  std::string last_message;
};

// y' = f(t, y) for SUNDIALS: 0 ok, > 0 recoverable (the solver retries with a smaller step),
// < 0 unrecoverable.
inline int rhs_trampoline(double t, N_Vector y, N_Vector ydot, void* user) {
  auto* u = static_cast<UserData*>(user);
  const auto n = static_cast<size_t>(N_VGetLength(y));
  switch (u->system->rhs(t, {N_VGetArrayPointer(y), n}, {N_VGetArrayPointer(ydot), n})) {
    case RhsResult::ok: return 0;
    case RhsResult::retry: return 1;
    case RhsResult::fail: return -1;
  }
  return -1;
}

// Keeps the last error (warnings, error_code > 0, are not failures).
inline void error_handler(int error_code, const char* module, const char* function, char* msg,
                          void* user) {
  if (error_code > 0) return;
  auto* u = static_cast<UserData*>(user);
  u->last_message = std::string(module) + "::" + function + ": " + msg;
}

// A SUNDIALS set-up call that must succeed.
inline void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("SUNDIALS: ") + what + " failed (flag " + std::to_string(flag) + ")");
}

}  // namespace fdi::sundials
