#pragma once
// `sixdof export kml RESULT_DIR [--out FILE.kml]`: a result folder as Google Earth KML 2.2
// (cli/kml_writer.h).
//   - a `sixdof run` folder (trajectory.csv; columns latitude_deg, longitude_deg, altitude_m found
//     by name): the trajectory as a 3-D line (at most 5000 points, first and last kept) with
//     its launch and impact (last) points, named after summary.json's "problem" (else the
//     folder's name); default out RESULT_DIR/trajectory.kml;
//   - a `sixdof montecarlo` folder (samples.csv, montecarlo.resolved.toml; ellipses.csv and
//     point.csv when present): the ok samples' impact points (impact_north_m, impact_east_m)
//     placed about the launch point of [base.initial], the 1/2/3-sigma ellipses and the mean
//     points, on the ground; default out RESULT_DIR/impacts.kml.
// The file is written alone (OutputSet::Ownership::kFiles: nothing else in its folder is
// touched). Bad input (no such folder, missing or malformed files) is an InputError naming
// the file and what was expected: exit 2, nothing written.

#include <string>

#include <CLI/CLI.hpp>

namespace sixdof::cli {

struct ExportOptions {
  std::string format;      ///< the format subcommand given: "kml"
  std::string result_dir;
  std::string out_file;    ///< default RESULT_DIR/trajectory.kml or RESULT_DIR/impacts.kml
  bool quiet = false;
};

void SetUpExportCommand(CLI::App& app, ExportOptions& options);
int RunExportCommand(const ExportOptions& options);

}  // namespace sixdof::cli
