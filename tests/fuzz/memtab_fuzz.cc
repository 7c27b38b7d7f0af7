// libFuzzer target: MEMTAB card tables (every table of the text, until one fails).
#include "fuzz_support.h"
#include "sixdof/problem/table_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixdof::fuzz::ExpectInputErrorAtMost([&] {
    int line = 1;
    const std::string_view text = sixdof::fuzz::Text(data, size);
    for (int k = 0; k < 4; ++k) (void)sixdof::ParseMemtabTable(text, "tables.dat", &line, "t");
  });
  return 0;
}
