// libFuzzer target: the optimization file (with an inline [base] problem or a problem file).
#include "fuzz_support.h"
#include "sixdof/optimization/load_optimization.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixdof::fuzz::ExpectInputErrorAtMost([&] {
    (void)sixdof::ParseOptimization(std::string(sixdof::fuzz::Text(data, size)), "optimize.toml", {}, "");
  });
  return 0;
}
