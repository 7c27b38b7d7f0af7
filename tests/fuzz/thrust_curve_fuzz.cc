// libFuzzer target: thrust curve files (issue #13), the same bytes read as a RASP .eng file
// and as a CSV time_s,thrust_n file (written to temporary files: the reader takes a path);
// a curve that reads is also evaluated by the motor model at a few times.
#include <unistd.h>

#include <fstream>

#include "fuzz_support.h"
#include "sixdof/problem/motor_curve.h"
#include "sixdof/vehicle/motor.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string stem = "/tmp/sixdof_thrust_fuzz_" + std::to_string(getpid());
  for (const char* extension : {".eng", ".csv"}) {
    const std::string path = stem + extension;
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    sixdof::fuzz::ExpectInputErrorAtMost([&] {
      sixdof::Motor<double> motor;
      motor.curve = sixdof::ReadThrustCurveFile(path, "curve");
      motor.propellant_mass_kg = 1.0;
      sixdof::PrepareMotor(&motor);
      const double end = sixdof::BurnoutTime(motor);
      for (double f : {0.0, 0.25, 0.5, 1.0, 1.5}) (void)sixdof::EvaluateMotor(motor, f * end, 0.0);
    });
  }
  return 0;
}
