// libFuzzer target: weather files (issue #14 item 5), the same bytes read as a sounding (CSV,
// University of Wyoming TEXT:LIST, and with the format inferred) and as a wind table CSV; a
// sounding that reads is built into the atmosphere model (whose invariants its checks must
// guarantee: the constructor aborts otherwise) and evaluated through its levels and the blend.
#include <unistd.h>

#include <fstream>

#include "fuzz_support.h"
#include "sixdof/environment/sounding.h"
#include "sixdof/problem/weather_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = sixdof::fuzz::Text(data, size);
  for (const char* format : {"", "csv", "wyoming"}) {
    sixdof::fuzz::ExpectInputErrorAtMost([&] {
      const sixdof::SoundingSpec s = sixdof::ParseSounding(text, "sounding", format);
      const sixdof::SoundingAtmosphere atmosphere(
          {s.geopotential_height_m, s.pressure_pa, s.temperature_k, s.vapour_pressure_pa}, 5000.0);
      const double low = atmosphere.MinAltitudeM();
      const double top = atmosphere.TopAltitudeM();
      for (double f : {0.0, 0.3, 1.0, 1.01, 2.0}) (void)atmosphere.Calc(low + f * (top - low));
    });
  }
  const std::string path = "/tmp/sixdof_wind_fuzz_" + std::to_string(getpid()) + ".csv";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  sixdof::fuzz::ExpectInputErrorAtMost([&] { (void)sixdof::ReadWindTableFile(path, "wind"); });
  return 0;
}
