// libFuzzer target: the Monte Carlo file (with an inline [base] problem or a problem file),
// then the sample design it builds and the inputs of a few samples (no flight: the problem
// target covers what a flight reads).
#include "fuzz_support.h"
#include "sixdof/montecarlo/load_montecarlo.h"
#include "sixdof/montecarlo/sample_design.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixdof::fuzz::ExpectInputErrorAtMost([&] {
    const sixdof::MonteCarloSpec spec =
        sixdof::ParseMonteCarlo(std::string(sixdof::fuzz::Text(data, size)), "montecarlo.toml");
    const sixdof::SampleDesign design(spec);
    for (std::uint64_t i = 0; i < 3; ++i) (void)design.ProblemValues(design.Draw(spec.seed, i));
    (void)design.Covariance();
  });
  return 0;
}
