#include "sixdof/analysis/resonance_crossings.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sixdof/analysis/resonance_passage.h"

namespace sixdof {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Sigma(const ResonanceRow& row) { return row[kResSpinRatio]; }

bool InBand(double sigma, const ResonanceBand& band) {
  return sigma >= band.low && sigma <= band.high;  // false for NaN
}

double Lerp(double a, double b, double f) { return a + (b - a) * f; }

/// Fraction in [0, 1] at which the straight line from (a) to (b) reaches `level`.
double Fraction(double a, double b, double level) {
  return b == a ? 0.0 : std::clamp((level - a) / (b - a), 0.0, 1.0);
}

/// Frequency (rad/s) and damping rate (1/s) of the mode co-rotating with the spin.
double CoRotatingFrequency(const ResonanceRow& r) {
  return r[kResSpin] >= 0.0 ? r[kResFastFrequency] : -r[kResSlowFrequency];
}
double CoRotatingDamping(const ResonanceRow& r) {
  return r[kResSpin] >= 0.0 ? r[kResFastDamping] : r[kResSlowDamping];
}

/// d value / dt at time t0 from the least-squares quadratic in (t - t0) through rows
/// [first, last] (a straight line through two rows, or when the quadratic is degenerate). A
/// quadratic keeps the slope right where sigma turns near 1 (two crossings in one visit).
template <typename F>
double SlopeAt(const std::vector<ResonanceRow>& rows, std::size_t first, std::size_t last,
               double t0, F value) {
  // Normal equations of y = a + b x + c x^2, x = t - t0, scaled by the window's half-width.
  const double scale =
      std::max(std::abs(rows[first][kResTime] - t0), std::abs(rows[last][kResTime] - t0));
  if (!(scale > 0.0)) return kNaN;
  double s[5] = {0, 0, 0, 0, 0}, r[3] = {0, 0, 0};
  for (std::size_t k = first; k <= last; ++k) {
    const double x = (rows[k][kResTime] - t0) / scale, y = value(rows[k]);
    double power = 1.0;
    for (int j = 0; j < 5; ++j, power *= x) {
      s[j] += power;
      if (j < 3) r[j] += power * y;
    }
  }
  const auto det3 = [](double a, double b, double c, double d, double e, double f, double g,
                       double h, double i) {
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  };
  const double det = det3(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
  if (last - first >= 2 && std::abs(det) > 1e-12 * s[0] * s[0] * s[0]) {
    const double det_b = det3(s[0], r[0], s[2], s[1], r[1], s[3], s[2], r[2], s[4]);
    return det_b / det / scale;
  }
  const double line = s[0] * s[2] - s[1] * s[1];  // straight line: b = (n Sxy - Sx Sy) / (n Sxx - Sx^2)
  return line > 0.0 ? (s[0] * r[1] - s[1] * r[0]) / line / scale : kNaN;
}

/// Band entry time before sample `k` (the event lies at or after k): walks back over
/// in-band samples and interpolates at the band edge that was crossed.
double BandEntry(const std::vector<ResonanceRow>& rows, std::size_t k, const ResonanceBand& band,
                 bool* truncated) {
  std::size_t j = k;
  while (InBand(Sigma(rows[j]), band)) {
    if (j == 0) {
      *truncated = true;
      return rows[0][kResTime];
    }
    --j;
  }
  // rows[j] is outside, rows[j + 1] (or the event itself, when j == k) inside.
  if (j + 1 >= rows.size()) return rows[j][kResTime];
  const double a = Sigma(rows[j]), b = Sigma(rows[j + 1]);
  if (std::isnan(a) || std::isnan(b)) return rows[j + 1][kResTime];
  const double edge = a < band.low ? band.low : band.high;
  return Lerp(rows[j][kResTime], rows[j + 1][kResTime], Fraction(a, b, edge));
}

/// Band exit time after sample `k` (the event lies at or before k); mirror of BandEntry.
double BandExit(const std::vector<ResonanceRow>& rows, std::size_t k, const ResonanceBand& band,
                bool* truncated) {
  std::size_t j = k;
  while (InBand(Sigma(rows[j]), band)) {
    if (j + 1 == rows.size()) {
      *truncated = true;
      return rows[j][kResTime];
    }
    ++j;
  }
  if (j == 0) return rows[0][kResTime];
  const double a = Sigma(rows[j - 1]), b = Sigma(rows[j]);
  if (std::isnan(a) || std::isnan(b)) return rows[j - 1][kResTime];
  const double edge = b < band.low ? band.low : band.high;
  return Lerp(rows[j - 1][kResTime], rows[j][kResTime], Fraction(a, b, edge));
}

/// Rates of an event at its time over the rate window rows [first, last], and its kappa.
void FillRates(const std::vector<ResonanceRow>& rows, std::size_t first, std::size_t last,
               double co_rotating_damping_ps, ResonanceEvent* e) {
  e->spin_ratio_rate_ps = SlopeAt(rows, first, last, e->time_s, Sigma);
  e->detuning_rate_radps2 = SlopeAt(rows, first, last, e->time_s, [](const ResonanceRow& r) {
    return std::abs(r[kResSpin]) - CoRotatingFrequency(r);
  });
  e->kappa = std::abs(co_rotating_damping_ps) / std::sqrt(std::abs(e->detuning_rate_radps2));
}

/// Band entry, exit and dwell of an event between samples `before` and `after`.
void FillBand(const std::vector<ResonanceRow>& rows, std::size_t before, std::size_t after,
              const ResonanceBand& band, ResonanceEvent* e) {
  bool truncated = false;
  e->band_entry_time_s = BandEntry(rows, before, band, &truncated);
  e->band_exit_time_s = BandExit(rows, after, band, &truncated);
  e->dwell_time_s = e->band_exit_time_s - e->band_entry_time_s;
  e->dwell_truncated = truncated;
}

/// The values of an event taken from a row (or an interpolated row).
void FillCondition(const ResonanceRow& r, ResonanceEvent* e) {
  e->time_s = r[kResTime];
  e->altitude_m = r[kResAltitude];
  e->mach = r[kResMach];
  e->airspeed_mps = r[kResAirspeed];
  e->spin_ratio = Sigma(r);
  e->spin_radps = r[kResSpin];
  e->resonant_spin_radps = r[kResResonantSpin];
  e->pitch_frequency_radps = r[kResPitchFrequency];
  e->steady_spin_radps = r[kResSteadySpin];
  e->effective_damping_ratio = r[kResEffectiveDampingRatio];
  e->trim_angle_deg = r[kResTrimAngle];
  e->steady_amplification = 1.0 / (2.0 * e->effective_damping_ratio);
}

void FillPeak(const std::vector<ResonanceRow>& rows, double start, double end, ResonanceEvent* e) {
  e->peak_window_end_s = end;
  e->peak_total_aoa_deg = kNaN;
  e->peak_time_s = kNaN;
  bool found = false;
  for (const ResonanceRow& r : rows) {
    if (r[kResTime] < start || r[kResTime] > end) continue;
    if (!found || r[kResTotalAoa] > e->peak_total_aoa_deg) {
      e->peak_total_aoa_deg = r[kResTotalAoa];
      e->peak_time_s = r[kResTime];
      found = true;
    }
  }
  e->simulated_amplification =
      e->trim_angle_deg > 0.0 ? e->peak_total_aoa_deg / e->trim_angle_deg : kNaN;
}

}  // namespace

const char* ToString(ResonanceEventKind kind) {
  return kind == ResonanceEventKind::kCrossing ? "crossing" : "near_approach";
}

namespace {

/// Crossings of sigma = 1 between samples k and k + 1.
void AddCrossings(const std::vector<ResonanceRow>& rows, const ResonanceBand& band,
                  std::vector<ResonanceEvent>* events) {
  const std::size_t n = rows.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double a = Sigma(rows[k]) - 1.0, b = Sigma(rows[k + 1]) - 1.0;
    if (std::isnan(a) || std::isnan(b)) continue;
    if (!((a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0))) continue;
    const double f = Fraction(a, b, 0.0);
    ResonanceRow at;
    for (std::size_t c = 0; c < at.size(); ++c) at[c] = Lerp(rows[k][c], rows[k + 1][c], f);
    at[kResSpinRatio] = 1.0;
    ResonanceEvent e;
    e.kind = ResonanceEventKind::kCrossing;
    e.direction = b > a ? 1 : -1;
    FillCondition(at, &e);
    // Rate window: the contiguous samples within rate_halfwidth of sigma = 1 over which sigma
    // keeps moving the crossing's way (so it never spans a turning point).
    const double way = e.direction;
    const auto near = [&](std::size_t j) { return std::abs(Sigma(rows[j]) - 1.0) <= band.rate_halfwidth; };
    std::size_t first = k, last = k + 1;
    while (first > 0 && near(first - 1) && way * (Sigma(rows[first]) - Sigma(rows[first - 1])) >= 0.0)
      --first;
    while (last + 1 < n && near(last + 1) && way * (Sigma(rows[last + 1]) - Sigma(rows[last])) >= 0.0)
      ++last;
    FillRates(rows, first, last, CoRotatingDamping(at), &e);
    e.passage_ratio = PassageAmplificationRatio(e.kappa);
    e.passage_amplification = e.passage_ratio * e.steady_amplification;
    FillBand(rows, k, k + 1, band, &e);
    events->push_back(e);
  }
}

/// Band visits (runs of in-band samples) with no crossing next to them.
void AddNearApproaches(const std::vector<ResonanceRow>& rows, const ResonanceBand& band,
                       std::vector<ResonanceEvent>* events) {
  const std::size_t n = rows.size();
  const std::size_t crossings = events->size();
  for (std::size_t k = 0; k < n;) {
    if (!InBand(Sigma(rows[k]), band)) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end + 1 < n && InBand(Sigma(rows[end + 1]), band)) ++end;
    const double from = rows[k == 0 ? 0 : k - 1][kResTime];
    const double to = rows[std::min(end + 1, n - 1)][kResTime];
    bool crossed = false;
    for (std::size_t i = 0; i < crossings; ++i)
      crossed = crossed || ((*events)[i].time_s >= from && (*events)[i].time_s <= to);
    if (!crossed) {
      std::size_t best = k;
      for (std::size_t j = k; j <= end; ++j)
        if (std::abs(Sigma(rows[j]) - 1.0) < std::abs(Sigma(rows[best]) - 1.0)) best = j;
      ResonanceEvent e;
      e.kind = ResonanceEventKind::kNearApproach;
      FillCondition(rows[best], &e);
      FillRates(rows, best == 0 ? 0 : best - 1, std::min(best + 1, n - 1),
                CoRotatingDamping(rows[best]), &e);
      // The detuning does not pass zero, so the passage formula does not apply: kappa and
      // R are left undefined and the prediction is the steady |K3/delta| at the closest sigma.
      e.kappa = kNaN;
      e.passage_ratio = kNaN;
      e.passage_amplification = rows[best][kResTrimAmplification];
      FillBand(rows, k, end, band, &e);
      events->push_back(e);
    }
    k = end + 1;
  }
}

/// Peak windows: a crossing from its time to the later of the band exit and u = 3 after it;
/// a near approach over its band visit; neither beyond the next event.
void FillPeaks(const std::vector<ResonanceRow>& rows, std::vector<ResonanceEvent>* events_in) {
  std::vector<ResonanceEvent>& events = *events_in;
  const double t_end = rows.back()[kResTime];
  for (std::size_t i = 0; i < events.size(); ++i) {
    ResonanceEvent& e = events[i];
    double start = e.band_entry_time_s, end = e.band_exit_time_s;
    if (e.kind == ResonanceEventKind::kCrossing) {
      const double rate = std::abs(e.detuning_rate_radps2);
      start = e.time_s;
      if (rate > 0.0 && std::isfinite(rate)) end = std::max(end, e.time_s + 3.0 / std::sqrt(rate));
    }
    if (i + 1 < events.size()) end = std::min(end, events[i + 1].time_s);
    FillPeak(rows, start, std::min(end, t_end), &e);
  }
}

}  // namespace

std::vector<ResonanceEvent> FindResonanceEvents(const std::vector<ResonanceRow>& rows,
                                                const ResonanceBand& band) {
  std::vector<ResonanceEvent> events;
  if (rows.size() < 2) return events;
  AddCrossings(rows, band, &events);
  AddNearApproaches(rows, band, &events);
  std::stable_sort(events.begin(), events.end(), [](const ResonanceEvent& a, const ResonanceEvent& b) {
    return a.time_s < b.time_s;
  });
  FillPeaks(rows, &events);
  return events;
}

}  // namespace sixdof
