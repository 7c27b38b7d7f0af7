// libFuzzer target: the problem loader, validation and the scenario build.
#include "fuzz_support.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/validate_problem.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixdof::fuzz::ExpectInputErrorAtMost([&] {
    const sixdof::ProblemSpec spec = sixdof::ParseProblem(sixdof::fuzz::Text(data, size), "fuzz.toml");
    sixdof::ValidateProblem(spec);
    (void)sixdof::BuildScenario<double>(spec);
  });
  return 0;
}
