#pragma once
// The equations of motion of the report (eqs 1-3, 11): forces integrated in the inertial
// frame, moments in the (rolling or non-rolling) body frame.
//
//   d p_I / dt = v_I
//   d v_I / dt = R_IB F_B / m + g(p_I)                                        (1)
//   I dw/dt    = -[Omega] I w + M_B,   [Omega] = skew(k p, q, r)                (2)
//   d R_IB/dt  = R_IB [Omega]                                                   (3)
//   d phi'/dt  = (1 - k) p                                                      (11)
// A powered vehicle (issue #13) adds thrust, variable mass and jet damping
// (dynamics/powered_dynamics.h); on its launcher the motion is constrained
// (dynamics/launcher.h).

#include "sixdof/dynamics/flight_condition.h"

namespace sixdof {

/// Whether the aerodynamic loads act (the report's option c: none above A_H).
enum class AeroSwitch {
  kByAltitude,  ///< on at or below the force-free altitude (outputs; the report's DERIV test)
  kOn,          ///< the driver's mode, held fixed within a step so that the crossing of A_H
  kOff,         ///< is located as an event and results do not depend on the step
};

/// Whether the vehicle is on its launcher (dynamics/launcher.h) or flies free.
enum class Constraint {
  kFree,
  kOnLauncher,      ///< moving along it (a vehicle that comes back to rest stays at rest)
  kHeldOnLauncher,  ///< at rest on it until the forces along it become positive (lift-off)
};

/// Time derivative of the state; optionally returns the flight condition and the
/// aerodynamic loads used (for outputs).
template <typename T>
StateVector<T> CalcTimeDerivatives(const Model<T>& model, const T& t, const StateVector<T>& y,
                                   FlightCondition<T>* condition = nullptr,
                                   AeroLoads<T>* loads = nullptr,
                                   AeroSwitch aero = AeroSwitch::kByAltitude,
                                   Constraint constraint = Constraint::kFree);

}  // namespace sixdof
