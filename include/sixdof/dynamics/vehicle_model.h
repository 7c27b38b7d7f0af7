#pragma once
// Everything the equations of motion need, immutable during a simulation: environment
// (double data) and vehicle (T where a parameter may carry derivatives).

#include <vector>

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
  /// Staging (issue #13 item 4): upper_stages[j] is the vehicle after separation j + 1 at
  /// separation_times_s[j] (increasing), each a whole model with this one's environment (and
  /// no launcher). Empty: a single stage. The flight phase's stage index selects the model.
  std::vector<Model<T>> upper_stages;
  std::vector<T> separation_times_s;

  bool powered() const { return !propulsion.empty(); }
  bool staged() const { return !upper_stages.empty(); }
  /// The model of stage index s: 0 this one (the launch vehicle), s > 0 upper_stages[s - 1].
  const Model<T>& Stage(int s) const {
    return s == 0 ? *this : upper_stages[static_cast<std::size_t>(s - 1)];
  }
  double k() const { return body_axes == BodyAxes::kRolling ? 1.0 : 0.0; }
};

/// The mass properties at time t: the constant ones, or the powered vehicle's.
template <typename T>
MassProperties<T> MassPropertiesAt(const Model<T>& model, const T& t);

/// The body station of the CG at time t: the dry vehicle's, or the powered vehicle's.
template <typename T>
T CgStationAt(const Model<T>& model, const T& t);

}  // namespace sixdof
