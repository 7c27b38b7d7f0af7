#pragma once
// Private to the library: the equations of motion of a vehicle with motors or on a launcher
// (issue #13), extending the report's eqs 1-3 to a body of variable mass.
//
// State: the instantaneous centre of mass of the vehicle and what it still holds, and the
// rigid body's rates. With F the aerodynamic force plus thrust and M their moments about the
// CG (the aerodynamic moment transferred from Propulsion::moment_reference_station_m):
//   m dv_I/dt = R_IB F_B + m g
//   d(I w)/dt = -[Omega] I w + M_B - D w
// so that I dw/dt = M_B - [Omega] I w - dI/dt w - D w, with D the jet damping of
// vehicle/propulsion.h (roll: mdot r_e^2 / 2; transverse: mdot l_e^2, l_e the nozzle exit's
// distance from the CG). The mass leaving carries away the angular momentum of the nozzle exit
// plane; with dI/dt ~ -mdot k^2 the two terms give the classical jet damping
// -mdot (l_e^2 - k^2) w of Davis, Follin and Blitzer, "Exterior Ballistics of Rockets" (1958)
// and Thomson, "Introduction to Space Dynamics" (1961). Assumptions (the "rigidized" body):
// the gas inside the motor has the body's velocity field (its Coriolis force is what D
// accounts for), and the CG's own motion within the body (mm/s) is left out of the
// translational equation; principal axes stay along the body axes (I_y = I_z for the
// non-rolling frame).

#include "sixdof/dynamics/dynamics.h"

namespace sixdof {

template <typename T>
StateVector<T> CalcPoweredDerivatives(const Model<T>& model, const T& t, const StateVector<T>& y,
                                      const FlightCondition<T>& fc, const AeroLoads<T>& loads,
                                      Constraint constraint);

/// The launcher's unconstrained drive: the acceleration along it that the forces (less
/// friction) would give (dynamics/launcher_dynamics.h LauncherAccelerations::drive). The
/// vehicle held at rest lifts off where it becomes positive.
template <typename T>
T CalcLauncherDrive(const Model<T>& model, const T& t, const StateVector<T>& y);

/// The state just after a stage separation at t (issue #13 item 4): the state refers to the
/// centre of mass of what flies on, so it moves from the CG of `below` to that of `above`,
/// r_B = (x_cg,above - x_cg,below) e_x, as a point of the rigid body: p_I += R_IB r_B,
/// v_I += R_IB (w_B x r_B); attitude and rates are unchanged (a separation without impulse:
/// no spring, no tip-off).
template <typename T>
StateVector<T> SeparationState(const Model<T>& below, const Model<T>& above, const T& t,
                               const StateVector<T>& y);

}  // namespace sixdof
