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
// and R_E psi_E, with R_E the sphere's radius or the ellipsoid's semi-major axis: angles
// scaled to lengths, not distances from the launch point.
//
// Launch-relative columns (simulation/launch_frame.h; the launch point is the first sample,
// the initial state), all in m, Earth-fixed:
//   north_m, east_m, up_m      the displacement from the launch point in its local tangent
//                              plane (north/east/up axes of the launch point's local vertical:
//                              geodetic on WGS-84, geocentric on the sphere); up_m of a point
//                              on the surface s away is ~ -s^2 / (2 R)
//   downrange_m, crossrange_m  (north_m, east_m) along / to the right of the launch azimuth
//                              (the first sample's azimuth_deg; north when its horizontal
//                              speed is below 1e-6 m/s, a drop or a vertical launch)
//   ground_range_m             great-circle distance from the launch latitude/longitude on the
//                              sphere of radius a (semi-major axis), as study metrics' range_m
// They come after step_s, so that the earlier columns keep their numbers.
//
// Powered-flight columns (issue #13), written by default only for a problem with motors:
// thrust_n (the motors' thrust magnitudes summed), mass_kg, cg_station_m (body station of
// the centre of mass), inertia_x/y/z_kgm2 (about the CG); without motors the constant mass
// properties and cg_station_m = 0. force_body_* and moment_body_* stay the aerodynamic loads.
// stage (a staged problem only): the flying stage, 1 the launch vehicle; each row's
// quantities are those of that stage (its mass properties, aerodynamics and CG).

#include <array>
#include <string_view>
#include <vector>

#include "sixdof/dynamics/vehicle_model.h"
#include "sixdof/simulation/launch_frame.h"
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
  kColLaunchNorth, kColLaunchEast, kColLaunchUp, kColDownrange, kColCrossrange, kColGroundRange,
  kColThrust, kColMass, kColCgStation, kColInertiaX, kColInertiaY, kColInertiaZ, kColStage,
  kNumOutputColumns
};

/// The columns a problem without motors writes by default (those before kColThrust).
inline constexpr int kNumUnpoweredOutputColumns = kColThrust;
/// ... a problem with motors and no staging (those before kColStage).
inline constexpr int kNumSingleStageOutputColumns = kColStage;

/// Column names in OutputColumn order (snake_case with unit suffix).
const std::array<std::string_view, kNumOutputColumns>& OutputColumnNames();

/// Index of a column by name, or -1.
int FindOutputColumn(std::string_view name);

template <typename T>
using OutputRow = std::array<T, kNumOutputColumns>;

/// All output quantities of one sample of a flight launched at `launch` (CalcLaunchPoint of
/// its first sample).
template <typename T>
OutputRow<T> CalcOutputRow(const Model<T>& model, const TrajectorySample<T>& sample,
                           const LaunchPoint<T>& launch);

/// The same without a launch point: the launch-relative columns (kColLaunchNorth ...
/// kColGroundRange) are NaN; every other column is as above.
template <typename T>
OutputRow<T> CalcOutputRow(const Model<T>& model, const TrajectorySample<T>& sample);

/// The rows of every sample of a simulated flight (launch point: its first sample).
template <typename T>
std::vector<OutputRow<T>> CalcOutputRows(const Model<T>& model, const SimulationResult<T>& result);

}  // namespace sixdof
