#pragma once
// The problem file as plain data: what `sixdof run PROBLEM.toml` reads, after `--set`
// overrides and before validation of physics. Every field has its default in-class; the
// TOML key of each field is its name in the section named in the comment, and
// problem.resolved.toml writes every field back under that key. SI everywhere; a key that
// is not SI names its unit.
//
// LoadProblem (problem/load_problem.h) reads it through the registry (problem_schema.h); the
// TOML parser itself is behind input/document.h.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sixdof {

/// A tabulated function of the problem ([aero.<coefficient>], [atmosphere.density_deviation]):
/// inline arrays, a long-format CSV file, a MEMTAB card file, or a constant. Files are read
/// when the problem is loaded (paths relative to the problem file's folder) and kept here
/// inline, so that problem.resolved.toml is self-contained.
struct TableSpec {
  std::string source;  ///< "inline" or the file it was read from (for messages)
  int line = 0;        ///< line of the [section] header in the problem file
  std::vector<std::string> axis_names;   ///< e.g. {"mach", "total_aoa_deg"}
  std::vector<std::vector<double>> axes;  ///< breakpoints per axis
  std::vector<double> values;             ///< row-major, the last axis fastest
  std::optional<double> constant;         ///< instead of axes/values
  std::string interpolation = "linear";   ///< "linear" (FROMRA) or "monotone_cubic" (C1)
  double scale = 1.0;                     ///< multiplies the table (a fit parameter)
};

/// [problem]
struct ProblemInfo {
  std::string name;         ///< name; defaults to the file stem
  std::string description;  ///< free text
};

/// [earth]
struct EarthSpec {
  std::string model = "wgs84";      ///< "wgs84" (ellipsoid, geodetic latitude) or "sphere"
  std::string gravity = "j2";       ///< "j2", "inverse_square" or "none"
  bool rotation = true;             ///< false: omega_E = 0 (report: Y(204) = 0)
  double rotation_rate_radps = 7.292115e-5;
  double gm_m3ps2 = 3.986004418e14;  ///< gravitational parameter
  double semi_major_axis_m = 6378137.0;       ///< wgs84
  double flattening = 1.0 / 298.257223563;    ///< wgs84
  double j2 = 1.082629821313e-3;              ///< wgs84 with gravity = "j2"
  double radius_m = 6371007.1809;             ///< sphere (report R_E)
  /// sphere: if set, GM = surface_gravity_mps2 * radius_m^2 (the report's g_0 R_E^2, eq 1)
  std::optional<double> surface_gravity_mps2;
};

/// [atmosphere.sounding]: the levels of a measured sounding (environment/sounding.h), SI, read
/// from `file` (CSV or University of Wyoming TEXT:LIST, problem/weather_files.h) into the
/// arrays or given inline; problem.resolved.toml holds them inline. Heights are geopotential.
struct SoundingSpec {
  std::string file;    ///< input only
  std::string format;  ///< input only: "csv", "wyoming"; "" = from the file's content
  std::string source;  ///< the file read ("" inline): a comment of the resolved copy
  double blend_depth_m = 5000.0;  ///< blending layer into US 1976 above the top (m')
  std::vector<double> geopotential_height_m;  ///< strictly increasing
  std::vector<double> pressure_pa;            ///< > 0, strictly decreasing
  std::vector<double> temperature_k;          ///< > 0
  std::vector<double> vapour_pressure_pa;     ///< empty (dry) or one per level, in [0, p)
  /// The levels that have a wind (a subset of the levels, or inline any heights).
  std::vector<double> wind_geopotential_height_m;
  std::vector<double> wind_speed_mps;
  std::vector<double> wind_direction_deg;  ///< from which it blows, clockwise from north
};

/// [atmosphere]
struct AtmosphereSpec {
  std::string model = "us1976";  ///< "us1976", "ardc1959", "constant" or "sounding"
  // model = "constant":
  double density_kgpm3 = 1.225;
  double speed_of_sound_mps = 340.294;
  double pressure_pa = 101325.0;
  double temperature_k = 288.15;
  /// D(h): rho = rho_A (1 + D), eq 21; one axis "altitude_m". Absent: D = 0.
  std::optional<TableSpec> density_deviation;
  /// model = "sounding": [atmosphere.sounding]. Absent for the other models.
  std::optional<SoundingSpec> sounding;
};

/// [wind]: horizontal wind relative to the Earth, a function of altitude only (report eq 16).
struct WindSpec {
  /// "none", "constant", "table" or "sounding" (the winds of [atmosphere.sounding], as north
  /// and east components linear between its levels, held constant above the last)
  std::string model = "none";
  // model = "constant": either speed and "from" azimuth (report A_W: the direction, clockwise
  // from north, from which the wind blows) or north/east components (toward which it blows).
  std::optional<double> speed_mps;
  std::optional<double> from_azimuth_deg;
  std::optional<double> north_mps;
  std::optional<double> east_mps;
  // model = "table": altitude breakpoints (strictly increasing) and, per breakpoint, either
  // speed_mps_table + from_azimuth_deg_table or north_mps_table + east_mps_table. Linear
  // interpolation inside, linear extrapolation outside (the report's FROMRA). Or read from
  // `file` (input only: CSV with altitude_m and speed_mps + from_azimuth_deg or north_mps +
  // east_mps columns) into these arrays.
  std::string file;
  std::vector<double> altitude_m;
  std::vector<double> speed_mps_table;
  std::vector<double> from_azimuth_deg_table;
  std::vector<double> north_mps_table;
  std::vector<double> east_mps_table;
};

/// [vehicle]: rigid body, principal axes along the body axes (the report's assumption).
/// With [[motor]] tables: the vehicle without its motors' propellant (and cases, when given).
struct VehicleSpec {
  double mass_kg = 0.0;
  double inertia_x_kgm2 = 0.0;  ///< axial, I_x
  double inertia_y_kgm2 = 0.0;  ///< transverse, I_y
  double inertia_z_kgm2 = 0.0;  ///< transverse, I_z
  /// Body station of its centre of mass: stations are along the body x axis, positive toward
  /// the nose, from a datum of the user's choice (motor positions use the same axis).
  std::optional<double> cg_station_m;  ///< default 0 (optional: not written back unless set)
  /// Body stations of the aft end and the nose: when given, every motor must lie between.
  std::optional<double> aft_station_m;
  std::optional<double> nose_station_m;
};

/// [[motor]]: a solid motor (vehicle/motor.h). The thrust curve is inline (time_s, thrust_n)
/// or read from thrust_file (RASP .eng or CSV time_s,thrust_n; path relative to the problem
/// file) into them.
struct MotorSpec {
  std::string name;
  std::string thrust_file;  ///< input only: its points are written back inline
  std::vector<double> time_s;    ///< from ignition, strictly increasing
  std::vector<double> thrust_n;  ///< >= 0
  double ignition_time_s = 0.0;  ///< stage 1; an upper stage's motor: ignition_delay_s
  /// The stage the motor belongs to: 1 (default) the launch vehicle's first stage, dropped at
  /// the first separation; k > 1 the stage of upper_stage[k-1], carried until separation k.
  std::optional<int> stage;
  /// An upper stage's motor: ignition this long after the separation that starts its stage.
  std::optional<double> ignition_delay_s;
  double thrust_scale = 1.0;
  /// The curve flown in this time at the same impulse (thrust x curve end / burn_time_s);
  /// default: the curve's own end.
  std::optional<double> burn_time_s;
  std::optional<double> propellant_mass_kg;  ///< default: the grains' mass
  std::optional<double> exhaust_velocity_mps;  ///< default: total impulse / propellant mass
  double nozzle_exit_area_m2 = 0.0;
  bool vacuum_thrust = false;
  double nozzle_station_m = 0.0;
  std::optional<double> propellant_station_m;  ///< default: the nozzle station
  double misalignment_y_deg = 0.0;
  double misalignment_z_deg = 0.0;
  double offset_y_m = 0.0;
  double offset_z_m = 0.0;
  double case_mass_kg = 0.0;
  std::optional<double> case_station_m;  ///< default: the propellant station
  double case_inertia_axial_kgm2 = 0.0;
  double case_inertia_transverse_kgm2 = 0.0;
  int grain_count = 0;  ///< 0: the propellant is a point mass
  double grain_density_kgpm3 = 0.0;
  double grain_outer_radius_m = 0.0;
  double grain_inner_radius_m = 0.0;
  double grain_height_m = 0.0;
  double grain_separation_m = 0.0;
  bool grain_radial_only = false;
  int line = 0;  ///< of its [[motor]] header (messages); not written back
};

/// [launcher]: a rail or tube (dynamics/launcher.h); no length_m: none. Every key is optional,
/// so that a problem without a launcher writes no [launcher] section back.
struct LauncherSpec {
  std::optional<double> length_m;       ///< the vehicle's travel until its aft guide leaves it
  std::optional<double> elevation_deg;  ///< of the launcher's axis above the local horizontal
  std::optional<double> azimuth_deg;    ///< clockwise from north; default 0
  std::optional<double> friction_coefficient;  ///< default 0
  std::optional<bool> allow_roll;              ///< default false

  bool present() const { return length_m.has_value(); }
};

/// [aero] model = "constant": constant coefficients, enough for the NESC cases;
/// model = "nol": the report's table model (eq 6, vehicle/nol_aero.h) with coefficient tables
/// in sub-tables [aero.cx], [aero.cy], ... (axes mach, total_aoa_deg, aero_roll_deg).
struct AeroSpec {
  std::string model = "constant";
  // model = "nol"
  double fin_cant_deg = 0.0;       ///< delta (C_ldelta per rad)
  double cxdelta2_per_rad2 = 0.0;  ///< C_X += C_X_delta2 delta^2: the canted fins' drag (extension)
  double asymmetry_a_deg = 0.0;    ///< delta_A, configurational asymmetry, pitch plane
  double asymmetry_b_deg = 0.0;    ///< delta_B, yaw plane (C_mdeltaA per rad)
  int roll_symmetry_deg = 360;     ///< 90, 180 or 360: period of the roll-dependent data (KY(11))
  /// Coefficient tables by name: cx, cxp, cy, cz, cl, cldelta, clp, cm, cn, cmq, cnp, cmdeltaa.
  std::map<std::string, TableSpec> tables;
  // both models
  std::optional<double> force_free_above_m;  ///< A_H: no aerodynamic loads above (option c)
  double reference_area_m2 = 0.0;
  double reference_length_m = 0.0;  ///< d of the report; default for the three axes below
  std::optional<double> roll_reference_length_m;   ///< arm and normalization of roll moment
  std::optional<double> pitch_reference_length_m;  ///< ... pitch (NESC brick: chord c)
  std::optional<double> yaw_reference_length_m;    ///< ... yaw (NESC brick: span b)
  double drag_coefficient = 0.0;          ///< C_D: force q S C_D opposite V_A
  double axial_force_coefficient = 0.0;   ///< C_X of the report: force q S C_X along +x_B
  /// Normal-force slope C_N_alpha: crossflow force -q S C_N_alpha (v, w)/V_A in body y, z.
  double normal_force_slope_per_rad = 0.0;
  /// Pitching-moment slope C_m_alpha: M_y = q S l_y C_m_alpha w/V_A, M_z = -q S l_z
  /// C_m_alpha v/V_A (negative: statically stable).
  double pitching_moment_slope_per_rad = 0.0;
  double roll_moment_coefficient = 0.0;   ///< C_l0: constant rolling moment (e.g. C_l_delta delta)
  std::optional<double> pitching_moment_coefficient;  ///< C_m0: body-fixed (asymmetry); unset 0
  double roll_damping_per_rad = 0.0;      ///< C_lp, per unit p l_x / (2 V_A)
  double pitch_damping_per_rad = 0.0;     ///< C_mq, per unit q l_y / (2 V_A)
  double yaw_damping_per_rad = 0.0;       ///< C_nr, per unit r l_z / (2 V_A)
  /// Which angular rate the damping terms see: "inertial" (the report's p, q, r) or
  /// "air_relative" (body rate minus the rate of the co-rotating air mass).
  std::string damping_rates = "inertial";
  /// Below this airspeed the damping normalization uses this value (NESC DAVE-ML: 0.5 ft/s).
  double minimum_airspeed_mps = 0.1524;
  /// Body station of the moment reference point of the coefficients; absent: the CG (as the
  /// report). With motors the CG moves and the moment is transferred to it.
  std::optional<double> moment_reference_station_m;
};

/// [[upper_stage]]: the vehicle that flies on after a stage separation (issue #13 item 4), in
/// order: upper_stage[1] is stage 2, the vehicle after the first separation. At separation k
/// the stage below is dropped (its structure and its motors, those with stage = k) and the
/// vehicle continues as described here: its dry structure (without the motors of stages
/// above k), its aerodynamics (tables switch), its motors (stage = k + 1), which ignite
/// ignition_delay_s after the separation. The separation happens at separation_time_s, or
/// separation_delay_s after the burnout of the last motor of the dropped stage.
struct UpperStageSpec {
  std::optional<double> separation_time_s;
  std::optional<double> separation_delay_s;
  VehicleSpec vehicle;
  AeroSpec aero;
  int line = 0;  ///< of its [[upper_stage]] header (messages); not written back
};

/// [initial]
struct InitialSpec {
  /// "geodetic": latitude/longitude/altitude, NED velocity relative to the Earth, 3-2-1
  /// Euler angles of the body relative to local NED, body rates;
  /// "report": the report's set (eq 28): altitude, V_E, A_E, gamma_E, latitude, longitude,
  /// theta (orientation of the total-angle-of-attack plane), alpha_bar, phi, p, q, r.
  std::string type = "geodetic";
  double time_s = 0.0;
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
  // type = "geodetic"
  double velocity_north_mps = 0.0;
  double velocity_east_mps = 0.0;
  double velocity_down_mps = 0.0;
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
  // type = "report"
  double speed_earth_mps = 0.0;         ///< V_E, Y(216)
  double azimuth_deg = 0.0;             ///< A_E, Y(217), clockwise from north
  double flight_path_angle_deg = 0.0;   ///< gamma_E, Y(218), positive up
  double aoa_plane_deg = 0.0;           ///< theta, Y(219)
  double total_aoa_deg = 0.0;           ///< alpha_bar, Y(222)
  double aero_roll_deg = 0.0;           ///< phi, Y(223)
  // both
  double p_radps = 0.0;
  double q_radps = 0.0;
  double r_radps = 0.0;
  /// "inertial" (p, q, r relative to inertial space) or "earth" (relative to the Earth;
  /// the Earth's rate is added). type = "report" uses the report's inertial rates.
  std::string rates_relative_to = "inertial";
};

/// [dynamics]
struct DynamicsSpec {
  std::string body_axes = "rolling";     ///< "rolling" (k = 1) or "nonrolling" (k = 0)
  bool orthogonality_correction = true;  ///< TERM's [l_B] correction after every step
  int orthogonality_iterations = 3;      ///< the report's 3
};

/// [integrator]
struct IntegratorSpec {
  std::string method = "dopri5";  ///< "dopri5" (adaptive, dense output), "rk4" (fixed step), "fnol3"
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-10;
  double initial_step_s = 0.0;  ///< 0: chosen automatically (dopri5); rk4 uses step_s
  double max_step_s = 0.0;      ///< 0: no limit
  double min_step_s = 1e-12;    ///< below this the run stops with status step_underflow
  double step_s = 0.01;         ///< rk4 step; fnol3: the initial step G (Y(207))
  long max_steps = 10000000;    ///< step-count guard: status max_steps
  // method = "fnol3": the report's integrator (Table 7, simulation/fnol3.h)
  int fnol3_mode = 2;                   ///< J = KY(3): 1, 2 or 3
  double fnol3_ene = 0.0;               ///< ENE = Y(206): 0 or >= 1
  std::string fnol3_error = "absolute"; ///< ERROR = Y(205): "absolute", "relative", "mixed"
  double fnol3_mixed_below = 0.0;       ///< "mixed": absolute where |y_i| <= this (EC > 0)
  double fnol3_length_unit_m = 1.0;     ///< unit of absolute position/velocity errors
};

/// [output]
struct OutputSpec {
  double every_s = 0.1;   ///< sample spacing from the dense output; 0: use every_steps
  int every_steps = 0;    ///< >0: one sample every N accepted steps instead
};

/// [termination]: the report's h = h_t, t = t_t, alpha_bar = alpha_bar_t (TERM).
struct TerminationSpec {
  double time_s = 0.0;                     ///< required: final time t_t
  std::optional<double> altitude_m;        ///< h_t, reached while descending
  std::optional<double> total_aoa_deg;     ///< alpha_bar_t, reached while increasing
};

/// [analysis]: analyses of the simulated trajectory written beside trajectory.csv.
struct AnalysisSpec {
  bool resonance = false;  ///< resonance.csv and summary.json "resonance" (also: run --resonance)
};

struct ProblemSpec {
  std::string source_file;  ///< the file it was read from (for messages); not written back
  /// Where each value came from, for messages (filled by LoadProblem; not written back):
  /// dotted key path ("vehicle.mass_kg") or section name ("vehicle") -> 1-based line in
  /// source_file; 0 for a value set on the command line with --set. Absent: default.
  std::map<std::string, int> source_lines;
  ProblemInfo problem;
  EarthSpec earth;
  AtmosphereSpec atmosphere;
  WindSpec wind;
  VehicleSpec vehicle;
  std::vector<MotorSpec> motors;  ///< [[motor]]
  LauncherSpec launcher;
  AeroSpec aero;
  std::vector<UpperStageSpec> upper_stages;  ///< [[upper_stage]]
  InitialSpec initial;
  DynamicsSpec dynamics;
  IntegratorSpec integrator;
  OutputSpec output;
  TerminationSpec termination;
  AnalysisSpec analysis;
};

}  // namespace sixdof
