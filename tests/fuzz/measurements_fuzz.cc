// libFuzzer target: measurement files of `sixdof fit`.
#include "fuzz_support.h"
#include "sixdof/identification/measurements.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixdof::fuzz::ExpectInputErrorAtMost(
      [&] { (void)sixdof::ParseMeasurements(sixdof::fuzz::Text(data, size), "measurements.csv"); });
  return 0;
}
