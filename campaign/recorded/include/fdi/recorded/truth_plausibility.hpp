#pragma once
// A recorded truth read with a wrong sign or a wrong unit passes every check of its format, and
// then makes every estimator false-alarm (a user's fz_cg written as the load factor, +1 g, did).
// Three physical checks over the whole file, each on a median, so that a manoeuvre, a gust or a
// few odd rows do not move it, and each naming the likely mistake:
//  - the specific force along gravity. f = a - g, so f . g_hat = -g + a_down, where g_hat is the
//    unit vector of gravity in body axes, (-sin theta, sin phi cos theta, cos phi cos theta): about
//    -g in any flight, in a steady turn too, since the vertical acceleration averages out. +g is
//    the load factor's sign convention, -g/9.81 a file in g read as m/s2, -3.28 g one in ft/s2.
//  - alpha against theta - gamma on the wings-level rows (|phi| < 10 deg), gamma the flight-path
//    angle of the ground velocity: they differ by the vertical wind's incidence and beta's small
//    share, a few degrees; degrees read as radians put alpha tens of degrees away.
//  - V_tas against the ground speed: their difference is at most the wind, 120 m/s (above the
//    strongest jet streams measured, about 110 m/s); kt read as m/s is 1.94 V.
// The checks that need the ground velocity are made only when the file gives it (vn, ve, vd):
// otherwise it is derived from V_tas and the wind, and agrees by construction.
#include <optional>
#include <string>

#include "fdi/recorded/recorded_flight.hpp"

namespace fdi {

struct PlausibilityProblem {
  std::string column;   // the CSV column the problem is seen in
  std::string message;  // what was found, what was expected, the likely cause and the fix
};

// `rec`: a truth_csv flight, its columns in SI; `gravity_mps2`: the flight's gravity.
std::optional<PlausibilityProblem> truth_plausibility_problem(const RecordedFlight& rec, double gravity_mps2);

}  // namespace fdi
