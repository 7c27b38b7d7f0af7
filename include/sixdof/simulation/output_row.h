#pragma once
// The columns of trajectory.csv, computed from a trajectory sample on the scalar T (so the
// optimizer and the fit read the same quantities with derivatives). Units in every name.
//
// Latitude is geodetic on WGS-84 and geocentric on the report's sphere; velocities and
// Euler angles refer to local NED at that latitude. p, q, r and the aerodynamic angles are
// in the integration frame (rolling or non-rolling, as the report prints them); the Euler
// angles are those of the rolling (physical) body. roll_nonrolling_deg is phi' in [0, 360);
// aero_roll_rate_radps is the report's eq 34 (aerodynamic forces only, as printed there), NaN
// where the total angle of attack is below 1e-8 rad (the rate of an undefined plane);
// range_longitudinal_m and range_latitudinal_m are eqs 29-30, R_E tau_E (tau_E in [0, 360))
// and R_E psi_E, with R_E the sphere's radius or the ellipsoid's semi-major axis.

#include <array>
#include <string_view>

#include "sixdof/dynamics/vehicle_model.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

enum OutputColumn : int {
  kColTime, kColAltitude, kColLatitude, kColLongitude,
  kColVelocityNorth, kColVelocityEast, kColVelocityDown, kColSpeedEarth, kColAirspeed,
  kColMach, kColDynamicPressure, kColFlightPathAngle, kColAzimuth,
  kColTotalAoa, kColAoa, kColSideslip, kColAeroRoll,
  kColRoll, kColPitch, kColYaw, kColP, kColQ, kColR,
  kColPositionEciX, kColPositionEciY, kColPositionEciZ,
  kColVelocityEciX, kColVelocityEciY, kColVelocityEciZ,
  kColForceBodyX, kColForceBodyY, kColForceBodyZ,
  kColMomentBodyX, kColMomentBodyY, kColMomentBodyZ,
  kColRollNonrolling, kColDensity, kColPressure, kColTemperature, kColSpeedOfSound,
  kColGravity, kColAeroRollRate, kColRangeLongitudinal, kColRangeLatitudinal, kColStep,
  kNumOutputColumns
};

/// Column names in OutputColumn order (snake_case with unit suffix).
const std::array<std::string_view, kNumOutputColumns>& OutputColumnNames();

/// Index of a column by name, or -1.
int FindOutputColumn(std::string_view name);

template <typename T>
using OutputRow = std::array<T, kNumOutputColumns>;

/// All output quantities of one sample.
template <typename T>
OutputRow<T> CalcOutputRow(const Model<T>& model, const TrajectorySample<T>& sample);

}  // namespace sixdof
