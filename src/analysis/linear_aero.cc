#include "sixdof/analysis/linear_aero.h"

#include <cmath>

#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"

namespace sixdof {
namespace {

template <typename T>
T Coefficient(const NolCoefficientData<T>& c, const T& mach, const T& aoa_deg) {
  if (c.table == nullptr) return c.constant * c.scale;
  const T roll(0.0);
  switch (c.table->dimension()) {
    case 1: return c.table->Evaluate(mach) * c.scale;
    case 2: return c.table->Evaluate(mach, aoa_deg) * c.scale;
    default: return c.table->Evaluate(mach, aoa_deg, roll) * c.scale;
  }
}

/// d C / d alpha_bar (per rad) over the first 1e-3 rad.
template <typename T>
T Slope(const NolCoefficientData<T>& c, const T& mach) {
  constexpr double kStepRad = 1e-3;
  const T step_deg(kStepRad * units::kRadToDeg);
  return (Coefficient(c, mach, step_deg) - Coefficient(c, mach, T(0.0))) / T(kStepRad);
}

}  // namespace

template <typename T>
LinearAeroCoefficients<T> CalcLinearAeroCoefficients(const AeroModel<T>& model, const T& mach) {
  using std::abs;
  using std::sqrt;
  LinearAeroCoefficients<T> out;
  if (model.kind == AeroKind::kConstant) {
    const ConstantAero<T>& c = model.constant;
    out.reference_area_m2 = c.reference_area_m2;
    out.reference_length_m = c.reference_length_m(1);
    out.axial_force = c.axial_force_coefficient - c.drag_coefficient;
    out.normal_force_slope = c.normal_force_slope_per_rad + c.drag_coefficient;  // C_N = C_Na + C_D at small angles
    out.pitching_moment_slope = c.pitching_moment_slope_per_rad;
    out.pitch_damping = c.damping_per_rad(1);
    out.magnus_slope = T(0.0);
    out.roll_damping = c.damping_per_rad(0);
    out.roll_driving = c.roll_moment_coefficient;
    out.asymmetry_moment = abs(c.pitching_moment_coefficient);
  } else {
    const NolAero<T>& m = model.nol;
    const auto& c = m.coefficients;
    out.reference_area_m2 = m.reference_area_m2;
    out.reference_length_m = m.reference_length_m;
    out.axial_force = Coefficient(c[kNolCx], mach, T(0.0));
    out.normal_force_slope = -Slope(c[kNolCz], mach);
    out.pitching_moment_slope = Slope(c[kNolCm], mach);
    out.pitch_damping = Coefficient(c[kNolCmq], mach, T(0.0));
    out.magnus_slope = Slope(c[kNolCnp], mach);
    out.roll_damping = Coefficient(c[kNolClp], mach, T(0.0));
    out.roll_driving = Coefficient(c[kNolCldelta], mach, T(0.0)) * m.fin_cant_rad +
                       Coefficient(c[kNolCl], mach, T(0.0));
    const T delta = SafeHypot(m.asymmetry_a_rad, m.asymmetry_b_rad);
    out.asymmetry_moment = abs(Coefficient(c[kNolCmdeltaA], mach, T(0.0)) * delta);
  }
  out.trim_angle_rad = Value(out.pitching_moment_slope) == 0.0
                           ? T(0.0)
                           : abs(out.asymmetry_moment / out.pitching_moment_slope);
  return out;
}

template <typename T>
LinearAeroCoefficients<T> CalcLinearAeroAtCg(const Model<T>& model, const T& mach, const T& t) {
  using std::abs;
  LinearAeroCoefficients<T> out = CalcLinearAeroCoefficients(model.aero, mach);
  const Propulsion<T>& p = model.propulsion;
  if (!p.moment_reference_station_m) return out;
  out.pitching_moment_slope += out.normal_force_slope *
                               (*p.moment_reference_station_m - CgStationAt(model, t)) /
                               out.reference_length_m;
  out.trim_angle_rad = Value(out.pitching_moment_slope) == 0.0
                           ? T(0.0)
                           : abs(out.asymmetry_moment / out.pitching_moment_slope);
  return out;
}

template LinearAeroCoefficients<double> CalcLinearAeroAtCg<double>(const Model<double>&,
                                                                   const double&, const double&);
template LinearAeroCoefficients<Jet> CalcLinearAeroAtCg<Jet>(const Model<Jet>&, const Jet&,
                                                             const Jet&);
template LinearAeroCoefficients<double> CalcLinearAeroCoefficients<double>(const AeroModel<double>&,
                                                                           const double&);
template LinearAeroCoefficients<Jet> CalcLinearAeroCoefficients<Jet>(const AeroModel<Jet>&, const Jet&);

}  // namespace sixdof
