// Time per step of the fixed-step real-time integrator over a long run (100 s of the tyred
// bicycle at 1 kHz with a steer-torque input changing every 0.1 s): median, 99.9th
// percentile and maximum, so that a real-time budget can be set from the worst case.
#include "bikedyn/vehicles/bicycle/bicycle.hpp"
#include "bikedyn/integrate/realtime_stepper.hpp"

#include "bicycle_relax.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace bikedyn;
using Bike = models::BicycleRelax;

int main() {
  const auto p = bicycle_model_parameters<Bike>(BicycleParameters::benchmark(), default_tyres());
  OdeSystem<Bike> setup(p);
  const SteadyState s = upright_steady_state(setup, 5.0);
  RealTimeStepper<OdeSystem<Bike>> rt(p);
  rt.reset(s.x);
  const int steps = 100000;
  std::vector<double> us(steps);
  double in[Bike::kNinputs] = {0, 0, 0};
  const int it = ModelInfo<Bike>::input("T_steer");
  for (int n = 0; n < steps; ++n) {
    in[it] = (n / 100) % 2 ? 0.2 : -0.2;
    const auto t0 = std::chrono::steady_clock::now();
    const int st = rt.step(1e-3, in);
    us[n] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    if (st) {
      std::printf("step %d failed: %s\n", n, rt.last_error());
      return 1;
    }
  }
  std::vector<double> sorted = us;
  std::sort(sorted.begin(), sorted.end());
  std::printf("ROS2 1 kHz, tyred bicycle, %d steps (%.0f s simulated): median %.2f us, 99.9%% %.2f us, max %.2f us "
              "per step; %.2f%% of a 1 ms budget at the median\n",
              steps, steps * 1e-3, sorted[steps / 2], sorted[steps * 999 / 1000], sorted.back(),
              100.0 * sorted[steps / 2] / 1000.0);
  std::printf("(the maximum includes the operating system descheduling the process; the step itself does the\n"
              " same work every time: one Jacobian, one fixed-size LU, one right-hand side)\n");
  return 0;
}
