// libFuzzer target: long-format CSV tables (written to a temporary file: the reader takes a
// path), with one to three axes taken from the first columns.
#include <unistd.h>

#include <fstream>

#include "fuzz_support.h"
#include "sixdof/problem/table_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/sixdof_table_fuzz_" + std::to_string(getpid()) + ".csv";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  for (const auto& axes : {std::vector<std::string>{"mach"}, std::vector<std::string>{"mach", "total_aoa_deg"},
                           std::vector<std::string>{"mach", "total_aoa_deg", "aero_roll_deg"}}) {
    sixdof::fuzz::ExpectInputErrorAtMost([&] { (void)sixdof::ReadTableCsv(path, "t", axes, "value"); });
  }
  return 0;
}
