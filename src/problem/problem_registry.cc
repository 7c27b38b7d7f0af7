// The registry of problem-file keys: one entry per key (the data table of problems/FORMAT.md).
// Sections in ProblemSpec order, keys in member order: problem.resolved.toml is written in this
// order. The table sections ([aero.cx], ...) are in table_section_schema.cc.

#include <utility>

#include "problem/problem_registry.h"
#include "problem/table_section_schema.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {
namespace {

/// One key for ProblemSpec::*kSection.*kMember.
template <auto kSection, auto kMember>
SchemaKey ProblemKey(std::string path, std::string_view unit, std::string_view doc,
                     std::vector<std::string_view> allowed = {}, Requirement required = {},
                     std::string_view default_doc = "") {
  return Key<kSection, kMember>(std::move(path), unit, doc)
      .Allow(std::move(allowed))
      .Require(required)
      .DefaultDoc(default_doc);
}

/// aero.reference_length_m is needed when a non-zero damping moment has no length of its own.
template <class Owner>
bool ReferenceLengthUsed(const Owner& spec) {
  const AeroSpec& a = spec.aero;
  return ((a.roll_damping_per_rad != 0.0 || a.roll_moment_coefficient != 0.0) &&
          !a.roll_reference_length_m) ||
         ((a.pitching_moment_slope_per_rad != 0.0 || a.pitching_moment_coefficient.value_or(0.0) != 0.0) &&
          (!a.pitch_reference_length_m || !a.yaw_reference_length_m)) ||
         (a.pitch_damping_per_rad != 0.0 && !a.pitch_reference_length_m) ||
         (a.yaw_damping_per_rad != 0.0 && !a.yaw_reference_length_m);
}

template <class Owner>
constexpr Requirement kRequiredForMoments{
    &RequirementOf<Owner, &ReferenceLengthUsed<Owner>>,
    "when a moment coefficient is non-zero and its axis has no reference length of its own"};

// The TOML key of a member is "section.member" by construction.
#define SIXDOF_OWNER_KEY(Owner, section, member, ...)                                    \
  ProblemKey<&Owner::section, &decltype(Owner::section)::member>(#section "." #member, \
                                                                 __VA_ARGS__)
#define SIXDOF_KEY(section, member, ...) SIXDOF_OWNER_KEY(ProblemSpec, section, member, __VA_ARGS__)

}  // namespace

template <class Owner>
std::vector<SchemaKey> VehicleKeys() {
  return {
      SIXDOF_OWNER_KEY(Owner, vehicle, mass_kg, "kg", "mass", {}, kRequired),
      SIXDOF_OWNER_KEY(Owner, vehicle, inertia_x_kgm2, "kg m^2", "axial principal moment of inertia I_x", {},
                 kRequired),
      SIXDOF_OWNER_KEY(Owner, vehicle, inertia_y_kgm2, "kg m^2", "transverse principal moment of inertia I_y",
                 {}, kRequired),
      SIXDOF_OWNER_KEY(Owner, vehicle, inertia_z_kgm2, "kg m^2", "transverse principal moment of inertia I_z",
                 {}, kRequired),
      SIXDOF_OWNER_KEY(Owner, vehicle, cg_station_m, "m",
                 "body station of the centre of mass (x_B forward from a datum of your choice; "
                 "with [[motor]] tables the vehicle is the one without propellant)",
                 {}, {}, "0"),
      SIXDOF_OWNER_KEY(Owner, vehicle, aft_station_m, "m",
                 "body station of the aft end (with nose_station_m: motors must lie between)"),
      SIXDOF_OWNER_KEY(Owner, vehicle, nose_station_m, "m", "body station of the nose tip"),
  };
}

template <class Owner>
std::vector<SchemaKey> AeroKeys() {
  return {
      SIXDOF_OWNER_KEY(Owner, aero, model, "",
                 "aerodynamic model: constant coefficients, or the report's tables (eq 6) in "
                 "[aero.<coefficient>] sub-tables",
                 {"constant", "nol"}),
      SIXDOF_OWNER_KEY(Owner, aero, fin_cant_deg, "deg", "nol: average fin cant delta (with C_ldelta per rad)"),
      SIXDOF_OWNER_KEY(Owner, aero, cxdelta2_per_rad2, "1/rad^2",
                 "nol: C_X += cxdelta2 delta^2, the canted fins' induced drag (<= 0; an extension of "
                 "the report's C_X, 0 there)"),
      SIXDOF_OWNER_KEY(Owner, aero, asymmetry_a_deg, "deg",
                 "nol: configurational asymmetry delta_A, pitch plane of the rolling body"),
      SIXDOF_OWNER_KEY(Owner, aero, asymmetry_b_deg, "deg", "nol: configurational asymmetry delta_B, yaw plane"),
      SIXDOF_OWNER_KEY(Owner, aero, roll_symmetry_deg, "deg",
                 "nol: period of the roll-dependent coefficients, 90, 180 or 360 (KY(11))"),
      SIXDOF_OWNER_KEY(Owner, aero, force_free_above_m, "m",
                 "A_H: no aerodynamic force or moment above this altitude (report option c)"),
      SIXDOF_OWNER_KEY(Owner, aero, moment_reference_station_m, "m",
                 "body station the moment coefficients refer to; unset: the centre of mass"),
      SIXDOF_OWNER_KEY(Owner, aero, reference_area_m2, "m^2", "reference area S", {}, kRequired),
      SIXDOF_OWNER_KEY(Owner, aero, reference_length_m, "m",
                 "reference length d; default of the three lengths below", {}, kRequiredForMoments<Owner>,
                 "required when used"),
      SIXDOF_OWNER_KEY(Owner, aero, roll_reference_length_m, "m",
                 "arm and normalization length of the roll moment"),
      SIXDOF_OWNER_KEY(Owner, aero, pitch_reference_length_m, "m",
                 "... of the pitch moment (NESC brick: chord c)"),
      SIXDOF_OWNER_KEY(Owner, aero, yaw_reference_length_m, "m", "... of the yaw moment (NESC brick: span b)"),
      SIXDOF_OWNER_KEY(Owner, aero, drag_coefficient, "", "C_D: force q S C_D opposite the air velocity"),
      SIXDOF_OWNER_KEY(Owner, aero, axial_force_coefficient, "", "C_X: force q S C_X along +x_B"),
      SIXDOF_OWNER_KEY(Owner, aero, normal_force_slope_per_rad, "1/rad",
                 "C_N_alpha: crossflow force -q S C_N_alpha (v, w)/V_A"),
      SIXDOF_OWNER_KEY(Owner, aero, pitching_moment_slope_per_rad, "1/rad",
                 "C_m_alpha: M_y = q S l_y C_m_alpha w/V_A, M_z = -q S l_z C_m_alpha v/V_A"),
      SIXDOF_OWNER_KEY(Owner, aero, roll_moment_coefficient, "", "C_l0: constant rolling moment coefficient"),
      SIXDOF_OWNER_KEY(Owner, aero, pitching_moment_coefficient, "",
                 "constant: C_m0, a pitching moment fixed in the body's x-z plane (a "
                 "configurational asymmetry)", {}, {}, "0"),
      SIXDOF_OWNER_KEY(Owner, aero, roll_damping_per_rad, "1/rad", "C_lp, per unit p l_x / (2 V_A)"),
      SIXDOF_OWNER_KEY(Owner, aero, pitch_damping_per_rad, "1/rad", "C_mq, per unit q l_y / (2 V_A)"),
      SIXDOF_OWNER_KEY(Owner, aero, yaw_damping_per_rad, "1/rad", "C_nr, per unit r l_z / (2 V_A)"),
      SIXDOF_OWNER_KEY(Owner, aero, damping_rates, "",
                 "rates the damping sees: inertial p, q, r or relative to the air mass",
                 {"inertial", "air_relative"}),
      SIXDOF_OWNER_KEY(Owner, aero, minimum_airspeed_mps, "m/s",
                 "airspeed floor of the damping normalization (NESC: 0.5 ft/s)"),
  };
}

template std::vector<SchemaKey> VehicleKeys<ProblemSpec>();
template std::vector<SchemaKey> VehicleKeys<UpperStageSpec>();
template std::vector<SchemaKey> AeroKeys<ProblemSpec>();
template std::vector<SchemaKey> AeroKeys<UpperStageSpec>();

std::vector<SchemaKey> ProblemRegistryKeys() {
  std::vector<SchemaKey> keys = {
      // [problem]
      SIXDOF_KEY(problem, name, "", "run name; defaults to the problem file's stem", {}, {},
                 "the file stem"),
      SIXDOF_KEY(problem, description, "", "free text"),
      // [earth]
      SIXDOF_KEY(earth, model, "", "figure: wgs84 ellipsoid (geodetic latitude) or sphere",
                 {"wgs84", "sphere"}),
      SIXDOF_KEY(earth, gravity, "", "gravity model", {"j2", "inverse_square", "none"}),
      SIXDOF_KEY(earth, rotation, "", "Earth rotation; false: omega_E = 0 (report Y(204) = 0)"),
      SIXDOF_KEY(earth, rotation_rate_radps, "rad/s", "rotation rate omega_E"),
      SIXDOF_KEY(earth, gm_m3ps2, "m^3/s^2", "gravitational parameter GM"),
      SIXDOF_KEY(earth, semi_major_axis_m, "m", "wgs84: semi-major axis a"),
      SIXDOF_KEY(earth, flattening, "", "wgs84: flattening f"),
      SIXDOF_KEY(earth, j2, "", "wgs84 with gravity = \"j2\": zonal harmonic J2"),
      SIXDOF_KEY(earth, radius_m, "m", "sphere: radius R_E"),
      SIXDOF_KEY(earth, surface_gravity_mps2, "m/s^2",
                 "sphere: if set, GM = surface_gravity_mps2 * radius_m^2 (report g_0 R_E^2)"),
      // [atmosphere]
      // (A key's doc is in every resolved copy, so the docs of atmosphere.model and
      // wind.model stay as they were: their "sounding" is documented by the allowed value and
      // the [atmosphere.sounding] table.)
      SIXDOF_KEY(atmosphere, model, "",
                 "U.S. Standard Atmosphere 1976 (-5 to 1000 km), ARDC 1959 (the report's; -5 km "
                 "to 105 km' geopotential) or constant properties",
                 {"us1976", "ardc1959", "constant", "sounding"}),
      SIXDOF_KEY(atmosphere, density_kgpm3, "kg/m^3", "constant: air density"),
      SIXDOF_KEY(atmosphere, speed_of_sound_mps, "m/s", "constant: speed of sound"),
      SIXDOF_KEY(atmosphere, pressure_pa, "Pa", "constant: static pressure"),
      SIXDOF_KEY(atmosphere, temperature_k, "K", "constant: temperature"),
      // [wind]
      SIXDOF_KEY(wind, model, "", "horizontal wind relative to the Earth, by altitude",
                 {"none", "constant", "table", "sounding"}),
      SIXDOF_KEY(wind, speed_mps, "m/s", "constant: wind speed (with from_azimuth_deg)"),
      SIXDOF_KEY(wind, from_azimuth_deg, "deg",
                 "constant: direction it blows from, clockwise from north (report A_W)"),
      SIXDOF_KEY(wind, north_mps, "m/s",
                 "constant: north component, toward which it blows (with east_mps)"),
      SIXDOF_KEY(wind, east_mps, "m/s", "constant: east component (with north_mps)"),
      SIXDOF_KEY(wind, file, "",
                 "table: a CSV file (altitude_m and speed_mps, from_azimuth_deg or north_mps, "
                 "east_mps columns) relative to the problem file, read into the arrays below",
                 {}, {}, "none")
          .InputOnly(),
      SIXDOF_KEY(wind, altitude_m, "m", "table: altitude breakpoints, strictly increasing"),
      SIXDOF_KEY(wind, speed_mps_table, "m/s",
                 "table: speed per breakpoint (with from_azimuth_deg_table)"),
      SIXDOF_KEY(wind, from_azimuth_deg_table, "deg", "table: from-azimuth per breakpoint"),
      SIXDOF_KEY(wind, north_mps_table, "m/s",
                 "table: north component per breakpoint (with east_mps_table)"),
      SIXDOF_KEY(wind, east_mps_table, "m/s", "table: east component per breakpoint"),
  };
  for (SchemaKey& key : VehicleKeys<ProblemSpec>()) keys.push_back(std::move(key));
  std::vector<SchemaKey> launcher = {
      // [launcher]
      SIXDOF_KEY(launcher, length_m, "m",
                 "travel along the rail or tube until the vehicle leaves it; unset: no launcher",
                 {}, {}, "no launcher"),
      SIXDOF_KEY(launcher, elevation_deg, "deg",
                 "launcher axis above the local horizontal (sets the initial attitude; required "
                 "with length_m)"),
      SIXDOF_KEY(launcher, azimuth_deg, "deg", "launcher axis, clockwise from north", {}, {},
                 "0"),
      SIXDOF_KEY(launcher, friction_coefficient, "",
                 "Coulomb friction coefficient against the launcher's reaction", {}, {}, "0"),
      SIXDOF_KEY(launcher, allow_roll, "", "the vehicle may roll about its axis on the launcher",
                 {}, {}, "false"),
  };
  for (SchemaKey& key : launcher) keys.push_back(std::move(key));
  for (SchemaKey& key : AeroKeys<ProblemSpec>()) keys.push_back(std::move(key));
  std::vector<SchemaKey> rest = {
      // [initial]
      SIXDOF_KEY(initial, type, "", "initial-state set: geodetic or the report's (eq 28)",
                 {"geodetic", "report"}),
      SIXDOF_KEY(initial, time_s, "s", "initial time"),
      SIXDOF_KEY(initial, latitude_deg, "deg", "latitude (geodetic on wgs84)"),
      SIXDOF_KEY(initial, longitude_deg, "deg", "longitude"),
      SIXDOF_KEY(initial, altitude_m, "m", "altitude above the ellipsoid or sphere"),
      SIXDOF_KEY(initial, velocity_north_mps, "m/s", "geodetic: north velocity rel. Earth"),
      SIXDOF_KEY(initial, velocity_east_mps, "m/s", "geodetic: east velocity rel. Earth"),
      SIXDOF_KEY(initial, velocity_down_mps, "m/s", "geodetic: down velocity rel. Earth"),
      SIXDOF_KEY(initial, yaw_deg, "deg", "geodetic: 3-2-1 yaw of the body rel. local NED"),
      SIXDOF_KEY(initial, pitch_deg, "deg", "geodetic: 3-2-1 pitch"),
      SIXDOF_KEY(initial, roll_deg, "deg", "geodetic: 3-2-1 roll"),
      SIXDOF_KEY(initial, speed_earth_mps, "m/s", "report: speed rel. Earth V_E, Y(216)"),
      SIXDOF_KEY(initial, azimuth_deg, "deg",
                 "report: velocity azimuth A_E, clockwise from north, Y(217)"),
      SIXDOF_KEY(initial, flight_path_angle_deg, "deg",
                 "report: flight-path angle gamma_E, positive up, Y(218)"),
      SIXDOF_KEY(initial, aoa_plane_deg, "deg",
                 "report: orientation theta of the total-angle-of-attack plane, Y(219)"),
      SIXDOF_KEY(initial, total_aoa_deg, "deg", "report: total angle of attack alpha_bar, Y(222)"),
      SIXDOF_KEY(initial, aero_roll_deg, "deg", "report: aerodynamic roll angle phi, Y(223)"),
      SIXDOF_KEY(initial, p_radps, "rad/s", "body roll rate p"),
      SIXDOF_KEY(initial, q_radps, "rad/s", "body pitch rate q"),
      SIXDOF_KEY(initial, r_radps, "rad/s", "body yaw rate r"),
      SIXDOF_KEY(initial, rates_relative_to, "",
                 "p, q, r relative to inertial space or to the Earth (Earth rate added)",
                 {"inertial", "earth"}),
      // [dynamics]
      SIXDOF_KEY(dynamics, body_axes, "",
                 "body frame: rolling (k = 1) or nonrolling (k = 0, needs I_y = I_z)",
                 {"rolling", "nonrolling"}),
      SIXDOF_KEY(dynamics, orthogonality_correction, "",
                 "TERM's orthogonality correction of [l_B] after every step"),
      SIXDOF_KEY(dynamics, orthogonality_iterations, "", "iterations of that correction"),
      // [integrator]
      SIXDOF_KEY(integrator, method, "",
                 "dopri5 (adaptive 5(4), dense output), dop853 (adaptive 8(5,3), dense output "
                 "of order 7), rk4 (fixed step) or fnol3 (the report's Runge-Kutta / "
                 "Adams-Moulton, Table 7)",
                 {"dopri5", "dop853", "rk4", "fnol3"}),
      SIXDOF_KEY(integrator, relative_tolerance, "", "dopri5, dop853: relative error tolerance"),
      SIXDOF_KEY(integrator, absolute_tolerance, "", "dopri5, dop853: absolute error tolerance"),
      SIXDOF_KEY(integrator, initial_step_s, "s", "dopri5, dop853: first step; 0 = automatic"),
      SIXDOF_KEY(integrator, max_step_s, "s", "dopri5, dop853: largest step; 0 = no limit"),
      SIXDOF_KEY(integrator, min_step_s, "s",
                 "dopri5, dop853: smaller steps stop the run (step_underflow)"),
      SIXDOF_KEY(integrator, step_s, "s",
                 "rk4: fixed step; fnol3: initial step G, Y(207) (every step when fnol3_ene = 0)"),
      SIXDOF_KEY(integrator, max_steps, "",
                 "step-count guard: more steps stop the run (max_steps)"),
      SIXDOF_KEY(integrator, fnol3_mode, "",
                 "fnol3: mode J = KY(3): 1 Runge-Kutta, 2 Runge-Kutta start then Adams-Moulton, "
                 "3 Runge-Kutta with error estimates at constant step"),
      SIXDOF_KEY(integrator, fnol3_ene, "",
                 "fnol3: ENE = Y(206): 0 constant step; >= 1 holds the error estimate in "
                 "[10^(-ENE-3), 10^(-ENE)]"),
      SIXDOF_KEY(integrator, fnol3_error, "",
                 "fnol3: ERROR = Y(205): absolute (-1), relative (0) or mixed (> 0: absolute "
                 "where |y| <= fnol3_mixed_below)",
                 {"absolute", "relative", "mixed"}),
      SIXDOF_KEY(integrator, fnol3_mixed_below, "",
                 "fnol3 mixed: components at most this large (in the error's units) are "
                 "controlled absolutely, larger ones relatively"),
      SIXDOF_KEY(integrator, fnol3_length_unit_m, "m",
                 "fnol3: length unit of absolute position and velocity errors (0.3048: the "
                 "report's ft)"),
      // [output]
      SIXDOF_KEY(output, every_s, "s", "sample spacing from the dense output; 0 = use every_steps"),
      SIXDOF_KEY(output, every_steps, "", "> 0: one sample every N accepted steps instead"),
      // [termination]
      SIXDOF_KEY(termination, time_s, "s", "final time t_t", {}, kRequired),
      SIXDOF_KEY(termination, altitude_m, "m", "stop at altitude h_t, reached while descending"),
      SIXDOF_KEY(termination, total_aoa_deg, "deg",
                 "stop at total angle of attack alpha_bar_t, reached while increasing"),
      // [analysis]
      SIXDOF_KEY(analysis, resonance, "",
                 "write resonance.csv and the summary's resonance crossings (as run --resonance)"),
  };
  for (SchemaKey& key : rest) keys.push_back(std::move(key));
  return keys;
}

#undef SIXDOF_KEY
#undef SIXDOF_OWNER_KEY

}  // namespace sixdof
