#include "sixdof/simulation/simulate.h"

#include "sixdof/core/scalar.h"
#include "simulation/brent_termination.h"
#include "simulation/driver.h"
#include "simulation/fnol3_listing_stepper.h"
#include "simulation/one_step_stepper.h"
#include "simulation/secant_termination.h"

namespace sixdof {

/// The stepper and the termination policy of each IntegratorMethod, behind the one driver.
template <typename T>
SimulationResult<T> Simulate(const Scenario<T>& scenario) {
  switch (scenario.integrator.method) {
    case IntegratorMethod::kDopri5:
      return RunDriver<T, Dopri5Stepper<T>, BrentTermination<T>>(scenario);
    case IntegratorMethod::kDop853:
      return RunDriver<T, Dop853Stepper<T>, BrentTermination<T>>(scenario);
    case IntegratorMethod::kRk4:
      return RunDriver<T, Rk4Stepper<T>, BrentTermination<T>>(scenario);
    case IntegratorMethod::kFnol3:
      return RunDriver<T, Fnol3ListingStepper<T>, SecantTermination<T>>(scenario);
  }
  return RunDriver<T, Rk4Stepper<T>, BrentTermination<T>>(scenario);
}

template SimulationResult<double> Simulate<double>(const Scenario<double>&);
template SimulationResult<Jet> Simulate<Jet>(const Scenario<Jet>&);

}  // namespace sixdof
