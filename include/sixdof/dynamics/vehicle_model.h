#pragma once
// Everything the equations of motion need, immutable during a simulation: environment
// (double data) and vehicle (T where a parameter may carry derivatives).

#include "sixdof/environment/atmosphere.h"
#include "sixdof/environment/earth.h"
#include "sixdof/environment/wind.h"
#include "sixdof/vehicle/aero_model.h"
#include "sixdof/dynamics/launcher.h"
#include "sixdof/vehicle/mass_properties.h"
#include "sixdof/vehicle/propulsion.h"

namespace sixdof {

enum class BodyAxes {
  kRolling,     ///< k = 1: the frame spins with the body
  kNonrolling,  ///< k = 0: frame angular velocity (0, q, r); requires I_y = I_z
};

template <typename T>
struct Model {
  EarthModel earth;
  AtmosphereModel atmosphere;
  WindModel wind;
  MassProperties<T> mass;  ///< constant mass properties; unused when propulsion has motors
  AeroModel<T> aero;
  Propulsion<T> propulsion;  ///< motors and the dry vehicle (issue #13); empty: unpowered
  Launcher<T> launcher;      ///< absent (length 0): free flight from the start
  BodyAxes body_axes = BodyAxes::kRolling;

  bool powered() const { return !propulsion.empty(); }
  double k() const { return body_axes == BodyAxes::kRolling ? 1.0 : 0.0; }
};

/// The mass properties at time t: the constant ones, or the powered vehicle's.
template <typename T>
MassProperties<T> MassPropertiesAt(const Model<T>& model, const T& t);

/// The body station of the CG at time t: the dry vehicle's, or the powered vehicle's.
template <typename T>
T CgStationAt(const Model<T>& model, const T& t);

}  // namespace sixdof
