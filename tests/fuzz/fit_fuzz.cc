// libFuzzer target: the fit file (flights' problems and measurements are files beside it).
#include "fuzz_support.h"
#include "sixdof/identification/fit_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixdof::fuzz::ExpectInputErrorAtMost(
      [&] { (void)sixdof::ParseFitFile(sixdof::fuzz::Text(data, size), "fit.toml", "."); });
  return 0;
}
