// MAIN's echo (FORMATs 1002-1004), OUT (Table 6: FORMATs 1-14, the page logic of labels
// 100-320) and TERM's orthogonality print (FORMAT 100), from a run's samples.

#include "sixdof/legacy/legacy_listing.h"

#include <array>
#include <numeric>
#include <vector>

#include "sixdof/core/units.h"
#include "sixdof/dynamics/dynamics.h"
#include "sixdof/simulation/output_row.h"
#include "legacy/fortran_format.h"

namespace sixdof {
namespace {

using deck::Centre;
using deck::FormatE;
using deck::FormatI;

constexpr double kFt = units::kFootToMeter;
constexpr double kLb = units::kPoundForceToNewton;
constexpr int kLinesPerPage = 45;  // OUT: IF(KZ-45) 320,15,320

/// One output format of Table 12: its columns and field widths.
struct Format {
  std::vector<const char*> names;  ///< the listing's FORMAT 10-14 headings
  std::vector<const char*> units;  ///< Table 12
  int width = 17;                  ///< of the fields after TIME (1PE13.4)
  int decimals = 7;
};

const std::array<Format, 5>& Formats() {
  static const std::array<Format, 5> formats = {{
      {{"TIME", "H", "VE", "VA", "M", "QBAR", "GAMMA E"},
       {"(SEC)", "(FT)", "(FT/SEC)", "(FT/SEC)", "", "(LB/FT2)", "(DEG)"}, 17, 7},
      {{"TIME", "ALPHA-", "PHI", "PHI PRI", "ALPHA", "BETA", "Q", "R"},
       {"(SEC)", "(DEG)", "(DEG)", "(DEG)", "(DEG)", "(DEG)", "(RAD/SEC)", "(RAD/SEC)"}, 15, 5},
      {{"TIME", "DELT", "P", "RTAU", "RPSI", "PHIDOT"},
       {"(SEC)", "(SEC)", "(RAD/SEC)", "(FT)", "(FT)", "(RAD/SEC)"}, 21, 7},
      {{"TIME", "FX", "FY", "FZ", "MX", "MY", "MZ"},
       {"(SEC)", "(LB)", "(LB)", "(LB)", "(FT-LB)", "(FT-LB)", "(FT-LB)"}, 17, 7},
      {{"TIME", "DDXR", "DDYR", "DDZR", "DXR", "DYR", "DZR"},
       {"(SEC)", "(FT/SEC2)", "(FT/SEC2)", "(FT/SEC2)", "(FT/SEC)", "(FT/SEC)", "(FT/SEC)"}, 17,
       7},
  }};
  return formats;
}

/// The five lines of one stored output point (OUT labels 311, in English units).
using Line = std::array<std::vector<double>, 5>;

Line MakeLine(const Model<double>& model, const TrajectorySample<double>& sample) {
  const OutputRow<double> r = CalcOutputRow(model, sample);
  const StateVector<double> d =
      CalcTimeDerivatives<double>(model.Stage(sample.stage), sample.time_s, sample.state);
  const double t = sample.time_s;
  const double deg = 1.0;  // angles are already in degrees in the output row
  Line line;
  line[0] = {t, r[kColAltitude] / kFt, r[kColSpeedEarth] / kFt, r[kColAirspeed] / kFt, r[kColMach],
             r[kColDynamicPressure] / (kLb / (kFt * kFt)), r[kColFlightPathAngle] * deg};
  line[1] = {t, r[kColTotalAoa], r[kColAeroRoll], r[kColRollNonrolling], r[kColAoa],
             r[kColSideslip], r[kColQ], r[kColR]};
  line[2] = {t, sample.step_s, r[kColP], r[kColRangeLongitudinal] / kFt,
             r[kColRangeLatitudinal] / kFt, r[kColAeroRollRate]};
  line[3] = {t,
             r[kColForceBodyX] / kLb,
             r[kColForceBodyY] / kLb,
             r[kColForceBodyZ] / kLb,
             r[kColMomentBodyX] / (kLb * kFt),
             r[kColMomentBodyY] / (kLb * kFt),
             r[kColMomentBodyZ] / (kLb * kFt)};
  // The report's inertial axes (X_R, Y_R, Z_R) are our (z, x, y).
  const int v = state_index::kVelocity;
  line[4] = {t,
             d(v + 2) / kFt,
             d(v + 0) / kFt,
             d(v + 1) / kFt,
             sample.state(v + 2) / kFt,
             sample.state(v + 0) / kFt,
             sample.state(v + 1) / kFt};
  return line;
}

/// FORMAT(1PE13.4, 1PnEw.d): the record of one line in format `f`.
std::string DataRecord(const Format& f, const std::vector<double>& values) {
  std::string record = FormatE(values[0], 13, 4);
  for (std::size_t i = 1; i < values.size(); ++i) record += FormatE(values[i], f.width, f.decimals);
  return record;
}

/// Column names and units centred over the data fields (the record's first column is the
/// carriage control, as in FORMAT 10: 1H0, ...).
std::string HeadingRecord(const Format& f, const std::vector<const char*>& labels, char control) {
  std::string record(1, control);
  record += Centre(labels[0], 12);
  for (std::size_t i = 1; i < labels.size(); ++i) record += Centre(labels[i], f.width);
  return record;
}

class ListingWriter {
 public:
  ListingWriter(const LegacyDeck& deck, const DeckRun& run) : deck_(deck), run_(run) {}

  /// MAIN: FORMATs 1002 (1H0,10I10), 1003 (1H0,1P5E17.6), 1004 (1H1).
  void Echo() {
    if (deck_.itab == 0) IntRecords(21, deck_.jo);  // label 98 (once, before MEMTAB)
    IntRecords(1, 2);
    IntRecords(3, deck_.itab == 0 ? 20 : deck_.jo);
    std::string record;
    for (int i = 200; i <= run_.int_value; ++i) {
      if (record.empty()) record = "0";
      record += FormatE(run_.y[static_cast<std::size_t>(i)], 17, 6);
      if ((i - 199) % 5 == 0 || i == run_.int_value) {
        printer_.Record(record);
        record.clear();
      }
    }
    printer_.Record("1");
  }

  /// TERM: CALL MATVEC(C(10), C(10), Y(327), 4); PRINT 100 (1X, 1P9E13.5).
  void Orthogonality(const StateVector<double>& y) {
    // [l_B] of the report: rows X_R, Y_R, Z_R = our z, x, y; stored column-wise, C(10)-C(18).
    const Mat3<double> r = AttitudeR_IB(y);
    Mat3<double> l;
    l.row(0) = r.row(2);
    l.row(1) = r.row(0);
    l.row(2) = r.row(1);
    const Mat3<double> llt = l * l.transpose();
    std::string record = " ";
    for (int column = 0; column < 3; ++column) {
      for (int row = 0; row < 3; ++row) record += FormatE(llt(row, column), 13, 5);
    }
    printer_.Record(record);
  }

  /// OUT labels 115, 200-315: store a line; print the page when 45 are stored.
  void Store(const Line& line) {
    lines_.push_back(line);
    if (static_cast<int>(lines_.size()) == kLinesPerPage) PrintPage();
  }

  /// OUT label 15: the stored lines in each of the five formats, each on a page of its own.
  void PrintPage() {
    if (lines_.empty()) return;
    ++page_;
    for (std::size_t l = 0; l < Formats().size(); ++l) {
      const Format& f = Formats()[l];
      // FORMAT 1 (3X, 4HRUN , I3, 95X, 7HFORMAT , I1) and 2 (3X, I6, 98X, 5HPAGE , I3).
      printer_.Record("   RUN " + FormatI(run_.ky[2], 3) + std::string(95, ' ') + "FORMAT " +
                      FormatI(static_cast<long>(l) + 1, 1));
      printer_.Record("   " + FormatI(run_.ky[1], 6) + std::string(98, ' ') + "PAGE " +
                      FormatI(page_, 3));
      printer_.Record(HeadingRecord(f, f.names, '0'));
      printer_.Record(HeadingRecord(f, f.units, ' '));
      printer_.Record("");
      for (const Line& line : lines_) printer_.Record(DataRecord(f, line[l]));
      printer_.Record("1");  // FORMAT 6
    }
    lines_.clear();
  }

  void Note(const std::string& text) { printer_.Record("0" + text); }
  const std::string& text() const { return printer_.text(); }

 private:
  void IntRecords(int first, int last) {
    std::string record;
    for (int i = first; i <= last; ++i) {
      if (record.empty()) record = "0";
      record += FormatI(run_.ky[static_cast<std::size_t>(i)], 10);
      if ((i - first + 1) % 10 == 0 || i == last) {
        printer_.Record(record);
        record.clear();
      }
    }
  }

  const LegacyDeck& deck_;
  const DeckRun& run_;
  deck::Printer printer_;
  std::vector<Line> lines_;
  int page_ = 0;
};

bool OrthogonalityPrinted(const DeckRun& run) { return run.ky[8] == 1 && run.ky[10] > 0; }

}  // namespace

int DeckSampleStride(const DeckRun& run) {
  const long every = std::max(1L, run.ky[9]);
  if (!OrthogonalityPrinted(run)) return static_cast<int>(every);
  return static_cast<int>(std::gcd(every, run.ky[10]));
}

SimulationResult<double> DeckPrintedSamples(const DeckRun& run,
                                            const SimulationResult<double>& result, int stride) {
  SimulationResult<double> printed = result;
  printed.samples.clear();
  const long every = std::max(1L, run.ky[9]);
  const std::size_t n = result.samples.size();
  for (std::size_t j = 0; j < n; ++j) {
    const long step = static_cast<long>(j) * stride;
    if (j == 0 || j + 1 == n || step % every == 0) printed.samples.push_back(result.samples[j]);
  }
  return printed;
}

std::string FormatDeckListing(const LegacyDeck& deck, const DeckRun& run,
                              const Model<double>& model, const SimulationResult<double>& result) {
  ListingWriter writer(deck, run);
  writer.Echo();
  const int stride = DeckSampleStride(run);
  const long every = std::max(1L, run.ky[9]);
  const std::size_t n = result.samples.size();
  for (std::size_t j = 0; j < n; ++j) {
    const long step = static_cast<long>(j) * stride;
    const bool last = j + 1 == n;
    // The last sample is a regular one only if the run ended on a step of the stride.
    const bool regular = !last || result.stats.steps == step;
    if (j > 0 && regular && OrthogonalityPrinted(run) && step % run.ky[10] == 0) {
      writer.Orthogonality(result.samples[j].state);
    }
    if (j == 0 || last || step % every == 0) writer.Store(MakeLine(model, result.samples[j]));
  }
  writer.PrintPage();  // OUT: Y(121) > 0 at termination prints the partial page
  if (!result.ok()) {
    writer.Note("SIXDOF: RUN STOPPED, " + std::string(ToString(result.status)) + ": " +
                result.message);
  }
  return writer.text();
}

}  // namespace sixdof
