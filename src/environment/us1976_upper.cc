// The U.S. Standard Atmosphere 1976 above 86 km: closed-form temperature, and pressure and
// density from the species' diffusion equations integrated once onto a grid (see us1976.cc
// for the method and its accuracy).

#include "environment/us1976_upper.h"

#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <vector>

#include "sixdof/core/scalar.h"
#include "environment/us1976_constants.h"

namespace sixdof::us1976 {
namespace {

// ---------------------------------------------------------------------------------------
// Above 86 km: temperature (closed form).
// ---------------------------------------------------------------------------------------
template <typename T>
T UpperTemperature(const T& z) {
  using std::exp;
  using std::sqrt;
  const double zv = Value(z);
  if (zv <= kZ8) return T(kT7);
  if (zv <= kZ9) {
    const T s = (z - kZ8) / kEllipseB;
    return kTc + kEllipseA * sqrt(1.0 - s * s);
  }
  if (zv <= kZ10) return kT9 + kLapse9 * (z - kZ9);
  const T xi = (z - kZ10) * ((kR0 + kZ10) / (kR0 + z));
  return kTInf - (kTInf - kT10) * exp(-kLambda * xi);
}

// Same with dT/dZ, double only (table construction). At Z = 110 km the standard's rounded
// ellipse constants give 239.99973 K against 240 K for the linear segment: `upper_side` picks
// the segment above a break.
void UpperTemperatureAndSlope(double z, bool upper_side, double* t, double* dt) {
  if (z < kZ8 || (z == kZ8 && !upper_side)) {
    *t = kT7;
    *dt = 0.0;
  } else if (z < kZ9 || (z == kZ9 && !upper_side)) {
    const double s = (z - kZ8) / kEllipseB;
    const double root = std::sqrt(1.0 - s * s);
    *t = kTc + kEllipseA * root;
    *dt = -kEllipseA * s / (kEllipseB * root);
  } else if (z <= kZ10) {
    *t = kT9 + kLapse9 * (z - kZ9);
    *dt = kLapse9;
  } else {
    const double ratio = (kR0 + kZ10) / (kR0 + z);
    const double decay = (kTInf - kT10) * std::exp(-kLambda * (z - kZ10) * ratio);
    *t = kTInf - decay;
    *dt = kLambda * ratio * ratio * decay;
  }
}

// ---------------------------------------------------------------------------------------
// Above 86 km: the diffusion equations.
//
// The standard writes the solution as n_i(Z) = n_i(86 km) (T7/T) exp(-int f_i dZ) for N2, O,
// O2, Ar and He, and n_H(Z) = [...] (T11/T)^(1+alpha_H) exp(-tau) for hydrogen. We integrate
// y_i = ln(n_i T^c_i), c_i = 1 (c_H = 1 + alpha_H), whose slope is -f_i (minus the flux
// terms), and recover n_i = exp(y_i) / T^c_i with the local T, as the standard does.
// ---------------------------------------------------------------------------------------

// Which side of a break altitude the equations are evaluated on (a node at exactly 100, 110,
// 150 or 500 km belongs to two grid segments, with different one-sided values or slopes).
struct Regime {
  bool above_mixing;   // Z >= 100 km side: background-gas mean weight in N2/eddy terms
  bool with_hydrogen;  // Z >= 150 km side
  bool h_flux;         // Z <= 500 km side: hydrogen flux term active
};

constexpr std::array<double, kSpeciesCount> kTemperaturePower = {1.0, 1.0, 1.0,
                                                                 1.0, 1.0, 1.0 + kAlpha[kH]};

double EddyCoefficient(double z) {
  if (z < kZEddyPeak) return kEddyK7;
  if (z >= kZEddyTop) return 0.0;
  const double d = (z - kZEddyPeak) * 1e-3;  // km
  return kEddyK7 * std::exp(1.0 - 400.0 / (400.0 - d * d));
}

double FlowTerm(int s, double z) {  // 1/m
  if (z > kZFlowTop) return 0.0;
  const double zk = z * 1e-3;
  const double u = zk - kFlowU[s];
  double v = kFlowQ[s] * u * u * std::exp(-kFlowW[s] * u * u * u);
  if (s == kO && zk < kFlowUO) {
    const double w = kFlowUO - zk;
    v += kFlowQO * w * w * std::exp(-kFlowWO * w * w * w);
  }
  return v * 1e-3;  // per km -> per m
}

// y: ln(n_i T^c_i) (y[kH] used only with regime.with_hydrogen). Outputs dy_i/dZ, and
// optionally the number densities n_i, the temperature and dT/dZ.
void DiffusionSlopes(double z, const Regime& regime, bool upper_side, const double* y,
                     double* dy, double* n_out = nullptr, double* t_out = nullptr,
                     double* dt_out = nullptr) {
  double t = 0.0;
  double dt = 0.0;
  UpperTemperatureAndSlope(z, upper_side, &t, &dt);
  const double ratio = kR0 / (kR0 + z);
  const double g = kG0 * ratio * ratio;
  const double g_rt = g / (kRStar * t);

  // The number densities enter the slopes only through the background gas of the eddy and
  // molecular diffusion terms (below 115 km) and of the hydrogen flux term.
  double n[kSpeciesCount] = {};
  const bool h_flux = regime.with_hydrogen && regime.h_flux;
  if (z < kZEddyTop || h_flux || n_out != nullptr) {
    const double ln_t = std::log(t);
    for (int s = 0; s < kSpeciesCount; ++s) n[s] = std::exp(y[s] - kTemperaturePower[s] * ln_t);
    if (!regime.with_hydrogen) n[kH] = 0.0;
  }

  // N2: mixed (M0) below 100 km, own weight above.
  dy[kN2] = -(regime.above_mixing ? kSpeciesM[kN2] : kM0) * g_rt;

  const double eddy = EddyCoefficient(z);
  for (int s = kO; s <= kHe; ++s) {
    double f;
    if (z < kZEddyTop) {
      // Background gas: N2 for O and O2; N2 + O + O2 for Ar and He.
      double n_bg = n[kN2];
      double nm_bg = n[kN2] * kSpeciesM[kN2];
      if (s == kAr || s == kHe) {
        n_bg += n[kO] + n[kO2];
        nm_bg += n[kO] * kSpeciesM[kO] + n[kO2] * kSpeciesM[kO2];
      }
      // M in the eddy term: M0 below 100 km, the background gas' mean weight above (the
      // reading that reproduces Table I; M_N2 throughout misses its p by 1.6% at 100 km).
      const double m_mix = regime.above_mixing ? nm_bg / n_bg : kM0;
      const double d = kDiffA[s] * std::pow(t / 273.15, kDiffB[s]) / n_bg;
      f = g_rt * (d / (d + eddy)) *
          (kSpeciesM[s] + m_mix * eddy / d + kAlpha[s] * kRStar * dt / g);
    } else {
      f = g_rt * (kSpeciesM[s] + kAlpha[s] * kRStar * dt / g);
    }
    dy[s] = -f - FlowTerm(s, z);
  }

  dy[kH] = 0.0;
  if (regime.with_hydrogen) {
    dy[kH] = -kSpeciesM[kH] * g_rt;
    if (h_flux) {
      const double n_bg = n[kN2] + n[kO] + n[kO2] + n[kAr] + n[kHe];
      const double d = kDiffA[kH] * std::pow(t / 273.15, kDiffB[kH]) / n_bg;
      dy[kH] -= kHydrogenFlux / (d * n[kH]);
    }
  }
  if (n_out != nullptr) {
    for (int s = 0; s < kSpeciesCount; ++s) n_out[s] = n[s];
    *t_out = t;
    *dt_out = dt;
  }
}

// One classical RK4 step of dy/dZ.
void Rk4Step(double z, double dz, const Regime& regime, double* y) {
  double k1[kSpeciesCount], k2[kSpeciesCount], k3[kSpeciesCount], k4[kSpeciesCount];
  double w[kSpeciesCount];
  // A step's ends may sit on a break of T(Z) (91, 110 km): evaluate there on the step's side.
  DiffusionSlopes(z, regime, dz > 0.0, y, k1);
  for (int s = 0; s < kSpeciesCount; ++s) w[s] = y[s] + 0.5 * dz * k1[s];
  DiffusionSlopes(z + 0.5 * dz, regime, false, w, k2);
  for (int s = 0; s < kSpeciesCount; ++s) w[s] = y[s] + 0.5 * dz * k2[s];
  DiffusionSlopes(z + 0.5 * dz, regime, false, w, k3);
  for (int s = 0; s < kSpeciesCount; ++s) w[s] = y[s] + dz * k3[s];
  DiffusionSlopes(z + dz, regime, dz < 0.0, w, k4);
  for (int s = 0; s < kSpeciesCount; ++s)
    y[s] += dz / 6.0 * (k1[s] + 2.0 * k2[s] + 2.0 * k3[s] + k4[s]);
}

// ---------------------------------------------------------------------------------------
// The interpolation grid above 86 km.
// ---------------------------------------------------------------------------------------
struct SegmentSpec {
  double z0;
  double z1;
  double dz;  // node spacing, m
  Regime regime;
};

constexpr std::array<SegmentSpec, 5> kSegments = {{
    {kZ7, kZMixing, 50.0, {false, false, true}},
    {kZMixing, kZ9, 50.0, {true, false, true}},
    {kZ9, kZHydrogenBase, 50.0, {true, false, true}},
    {kZHydrogenBase, kZ11, 250.0, {true, true, true}},
    {kZ11, 1000000.0, 500.0, {true, true, false}},
}};

constexpr std::size_t NodeCount(const SegmentSpec& s) {
  return static_cast<std::size_t>((s.z1 - s.z0) / s.dz + 0.5) + 1;
}
constexpr std::size_t TotalNodes() {
  std::size_t n = 0;
  for (const SegmentSpec& s : kSegments) n += NodeCount(s);
  return n;
}
constexpr std::size_t kTotalNodes = TotalNodes();

struct Node {
  double ln_p;
  double dln_p;    // per m
  double ln_rho;
  double dln_rho;  // per m
};

struct UpperTable {
  std::array<std::size_t, kSegments.size()> first{};  // index of each segment's first node
  std::array<Node, kTotalNodes> nodes{};
};

Node MakeNode(double z, const Regime& regime, bool upper_side, const double* y) {
  double dy[kSpeciesCount];
  double n[kSpeciesCount];
  double t = 0.0;
  double dt = 0.0;
  DiffusionSlopes(z, regime, upper_side, y, dy, n, &t, &dt);
  double n_sum = 0.0;
  double n_slope = 0.0;
  double m_sum = 0.0;
  double m_slope = 0.0;
  for (int s = 0; s < kSpeciesCount; ++s) {
    const double dln_n = dy[s] - kTemperaturePower[s] * dt / t;
    n_sum += n[s];
    n_slope += n[s] * dln_n;
    m_sum += n[s] * kSpeciesM[s];
    m_slope += n[s] * kSpeciesM[s] * dln_n;
  }
  Node node;
  node.ln_p = std::log(n_sum * kBoltzmann * t);
  node.dln_p = n_slope / n_sum + dt / t;
  node.ln_rho = std::log(m_sum / kAvogadro);
  node.dln_rho = m_slope / m_sum;
  return node;
}

// Integrates from node `z_from` to the next node `z_to` (either direction): one RK4 step.
void Integrate(double z_from, double z_to, const Regime& regime, double* y) {
  Rk4Step(z_from, z_to - z_from, regime, y);
}

std::atomic<bool> g_built{false};

UpperTable* BuildUpperTable() {
  static UpperTable table;  // static storage
  g_built.store(true);
  std::size_t index = 0;
  for (std::size_t s = 0; s < kSegments.size(); ++s) {
    table.first[s] = index;
    index += NodeCount(kSegments[s]);
  }
  const std::size_t h_flux_segment = kSegments.size() - 2;  // 150-500 km
  const std::size_t h_top_segment = kSegments.size() - 1;   // 500-1000 km

  // Pass 1, upward 86 -> 1000 km: N2, O, O2, Ar, He (hydrogen does not enter their
  // equations). Keep the state at every node; hydrogen is filled in by passes 2 and 3.
  std::vector<std::array<double, kSpeciesCount>> state(kTotalNodes);  // build time only
  double y[kSpeciesCount];
  for (int s = 0; s < kSpeciesCount - 1; ++s) y[s] = std::log(kDensity86[s] * kT7);
  y[kH] = 0.0;
  for (std::size_t s = 0; s < kSegments.size(); ++s) {
    const SegmentSpec& seg = kSegments[s];
    Regime regime = seg.regime;
    regime.with_hydrogen = false;
    for (std::size_t i = 0; i < NodeCount(seg); ++i) {
      if (i > 0) Integrate(seg.z0 + (i - 1) * seg.dz, seg.z0 + i * seg.dz, regime, y);
      for (int k = 0; k < kSpeciesCount; ++k) state[table.first[s] + i][k] = y[k];
    }
  }

  double t500 = 0.0;
  double dt500 = 0.0;
  UpperTemperatureAndSlope(kZ11, false, &t500, &dt500);
  const double y_h500 = std::log(kHydrogen500) + kTemperaturePower[kH] * std::log(t500);

  // Pass 2, downward 500 -> 150 km: hydrogen with its flux term, from n_H(500 km). The other
  // species are integrated along (above 115 km their equations do not depend on the state)
  // only to supply the background density at the RK4 stages; their pass-1 values are kept.
  {
    const SegmentSpec& seg = kSegments[h_flux_segment];
    const std::size_t first = table.first[h_flux_segment];
    const std::size_t count = NodeCount(seg);
    for (int k = 0; k < kSpeciesCount - 1; ++k) y[k] = state[first + count - 1][k];
    y[kH] = y_h500;
    state[first + count - 1][kH] = y[kH];
    for (std::size_t i = count - 1; i > 0; --i) {
      Integrate(seg.z0 + i * seg.dz, seg.z0 + (i - 1) * seg.dz, seg.regime, y);
      state[first + i - 1][kH] = y[kH];
    }
  }
  // Pass 3, upward 500 -> 1000 km: hydrogen in diffusive equilibrium.
  {
    const SegmentSpec& seg = kSegments[h_top_segment];
    const std::size_t first = table.first[h_top_segment];
    for (int k = 0; k < kSpeciesCount; ++k) y[k] = state[first][k];
    y[kH] = y_h500;
    state[first][kH] = y[kH];
    for (std::size_t i = 1; i < NodeCount(seg); ++i) {
      Integrate(seg.z0 + (i - 1) * seg.dz, seg.z0 + i * seg.dz, seg.regime, y);
      state[first + i][kH] = y[kH];
    }
  }

  for (std::size_t s = 0; s < kSegments.size(); ++s) {
    const SegmentSpec& seg = kSegments[s];
    for (std::size_t i = 0; i < NodeCount(seg); ++i) {
      const std::size_t j = table.first[s] + i;
      // A segment's first node sits on a break: evaluate T on the segment's own side.
      table.nodes[j] = MakeNode(seg.z0 + i * seg.dz, seg.regime, i == 0, state[j].data());
    }
  }
  return &table;
}

const UpperTable& Upper() {
  static const UpperTable* const table = BuildUpperTable();
  return *table;
}

}  // namespace

bool UpperTablesBuilt() { return g_built.load(); }

template <typename T>
AirProperties<T> CalcUpper(const T& z) {
  using std::exp;
  using std::sqrt;
  const UpperTable& table = Upper();
  const double zv = Value(z);
  std::size_t s = kSegments.size() - 1;
  while (s > 0 && zv <= kSegments[s].z0) --s;
  const SegmentSpec& seg = kSegments[s];
  const std::size_t count = NodeCount(seg);
  const double cell = (zv - seg.z0) / seg.dz;
  // Clamped before the conversion: a trial stage far outside the model (or NaN) must not make
  // it undefined (UBSan); the range event of the driver ends such a run.
  const double last = static_cast<double>(count - 2);
  const std::size_t k = !(cell > 0.0) ? 0 : cell >= last ? count - 2 : static_cast<std::size_t>(cell);
  const Node& a = table.nodes[table.first[s] + k];
  const Node& b = table.nodes[table.first[s] + k + 1];

  // Cubic Hermite on [z_k, z_k + dz], in u = (z - z_k)/dz.
  const T u = (z - (seg.z0 + static_cast<double>(k) * seg.dz)) / seg.dz;
  const T u2 = u * u;
  const T u3 = u2 * u;
  const T h00 = 2.0 * u3 - 3.0 * u2 + 1.0;
  const T h10 = u3 - 2.0 * u2 + u;
  const T h01 = 3.0 * u2 - 2.0 * u3;
  const T h11 = u3 - u2;
  const double dz = seg.dz;
  const T ln_p = h00 * a.ln_p + h10 * (dz * a.dln_p) + h01 * b.ln_p + h11 * (dz * b.dln_p);
  const T ln_rho =
      h00 * a.ln_rho + h10 * (dz * a.dln_rho) + h01 * b.ln_rho + h11 * (dz * b.dln_rho);

  AirProperties<T> out;
  out.temperature_k = UpperTemperature(z);
  out.pressure_pa = exp(ln_p);
  out.density_kgpm3 = exp(ln_rho);
  out.speed_of_sound_mps = sqrt(kGamma * out.pressure_pa / out.density_kgpm3);
  return out;
}


template AirProperties<double> CalcUpper<double>(const double&);
template AirProperties<Jet> CalcUpper<Jet>(const Jet&);

}  // namespace sixdof::us1976
