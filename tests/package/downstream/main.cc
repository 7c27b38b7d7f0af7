// Flies a problem file through sixdof's public API and prints how the flight ended.
#include <exception>
#include <iostream>

#include <sixdof/problem/load_problem.h>
#include <sixdof/problem/validate_problem.h>
#include <sixdof/simulation/output_row.h>
#include <sixdof/study/run_problem.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: finner_coast PROBLEM.toml\n";
    return 2;
  }
  try {
    const sixdof::ProblemSpec spec = sixdof::LoadProblem(argv[1]);
    sixdof::ValidateProblem(spec);  // throws sixdof::InputError listing every issue
    const sixdof::RunResult run = sixdof::RunProblem(spec);
    const auto& last = run.result.final_sample();
    const auto row = sixdof::CalcOutputRow(run.scenario.model, last);
    std::cout << "sixdof " << SIXDOF_VERSION << "\n"
              << "status: " << sixdof::ToString(run.result.status) << " ("
              << sixdof::ToString(run.result.reason) << ")\n"
              << "final time: " << last.time_s << " s\n"
              << "final altitude: " << row[sixdof::kColAltitude] << " m\n";
    return run.result.ok() ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
