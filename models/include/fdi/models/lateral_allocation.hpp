#pragma once
// The aileron and rudder of the lateral law when one of them is on its stop.
#include <Eigen/Core>

namespace fdi {

// The law's inverse of the control effectiveness splits a roll and a yaw demand between the two
// surfaces so that each cancels the other's cross moment: a roll demand moves the rudder by
// -N_a/N_r per unit of aileron (it cancels the aileron's yaw), a yaw demand the aileron by
// -L_r/L_a per unit of rudder (it cancels the rudder's roll). Column j of the result is what one
// unit of surface j carries: itself and that share of the other surface. lateral:
// d(p_dot, r_dot) / d(aileron, rudder).
Eigen::Matrix2d lateral_cross_shares(const Eigen::Matrix2d& lateral);

// What a stop clips from a surface takes its share of the other surface with it, in the command
// and in the back-calculation of the integrators that built it. Without that, an aileron
// commanded far past its stop (a roll demand the aircraft cannot meet) has the rudder cancel the
// yaw of an aileron it does not have: the nose slews into the sideslip whose dihedral effect the
// aileron is already short of, and the aircraft departs laterally (seen on the B747 clean at
// 250 kt in moderate turbulence, where the gusts' sideslip asks for the aileron's whole travel).
struct LateralAtStops {
  Eigen::Vector2d command;  // (aileron, rudder) of the law, with the clipped surface's share removed
  Eigen::Vector2d clipped;  // what the stops still clip from command + extra, with its shares: the
                            // back-calculation's input (0 while both surfaces are within their stops)
};
// command: the law's (aileron, rudder); extra: the open-loop inputs added to it before the
// actuators; lo, hi: the stops. While command + extra is within the stops, command is returned
// unchanged and clipped is 0.
LateralAtStops lateral_at_stops(const Eigen::Matrix2d& lateral, const Eigen::Vector2d& command,
                                const Eigen::Vector2d& extra, const Eigen::Vector2d& lo,
                                const Eigen::Vector2d& hi);

}  // namespace fdi
