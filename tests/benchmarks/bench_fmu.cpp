// The tyred bicycle's FMUs against the native C stepper in one run: a Co-Simulation step of
// 1 ms through the FMI interface (set the three inputs, DoStep) of the FMI 2.0 and the FMI 3.0
// FMU, loaded with dlopen() from build/fmus/stage/ (the binaries the archives carry), and the
// native bicycle_relax_stepper_step, interleaved step by step from the upright steady state at
// 4.5 m/s with a steer torque switching every 0.1 s. Also the cost of reading the outputs a
// motion platform needs (roll, steer and the head's specific force and angular velocity, which
// take one right-hand side), and the size of every FMU archive.
//
//   bench_fmu [steps]                          wall times (default 100000 steps)
//   valgrind --tool=callgrind --combine-dumps=yes bench_fmu --callgrind [steps]
//                                              instructions per step (dumps "native", "fmi2",
//                                              "fmi3", "outputs"); callgrind_steps.sh prints
//                                              their median and worst
#include "bikedyn_fmi2.h"
#include "bikedyn_fmi3.h"
#include "fmu_model.h"

#include "bikedyn/vehicles/bicycle/bicycle.hpp"
#include "bicycle_relax.hpp"

#include "step_timing.hpp"

#include <dlfcn.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

using namespace bikedyn;
using Bike = models::BicycleRelax;

namespace {

using bench::Percentiles;
using bench::percentiles;

template <class F>
F* resolve(void* lib, const char* name) {
  void* s = dlsym(lib, name);
  if (!s) {
    std::fprintf(stderr, "missing %s\n", name);
    std::exit(1);
  }
  return reinterpret_cast<F*>(s);
}

void logger2(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String message, ...) {
  std::fprintf(stderr, "fmi2: %s\n", message);
}
void logger3(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String message) {
  std::fprintf(stderr, "fmi3: %s\n", message);
}

long file_size(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 ? static_cast<long>(st.st_size) : -1;
}

}  // namespace

int main(int argc, char** argv) {
  const bench::StepArgs args = bench::step_args(argc, argv);
  if (!args.ok) return 1;
  const bool callgrind = args.callgrind;
  const int steps = args.steps;
  const std::string fmus = BIKEDYN_FMU_DIR;
  void* lib2 = dlopen((fmus + "/stage/fmi2/bicycle_relax/binaries/" BIKEDYN_FMI2_PLATFORM "/bicycle_relax.so").c_str(),
                      RTLD_NOW | RTLD_LOCAL);
  void* lib3 = dlopen((fmus + "/stage/fmi3/bicycle_relax/binaries/" BIKEDYN_FMI3_PLATFORM "/bicycle_relax.so").c_str(),
                      RTLD_NOW | RTLD_LOCAL);
  if (!lib2 || !lib3) {
    std::printf("cannot load the FMUs from %s/stage (build the target fmus): %s\n", fmus.c_str(), dlerror());
    return 1;
  }
  auto instantiate2 = resolve<fmi2InstantiateTYPE>(lib2, "fmi2Instantiate");
  auto set2 = resolve<fmi2SetRealTYPE>(lib2, "fmi2SetReal");
  auto get2 = resolve<fmi2GetRealTYPE>(lib2, "fmi2GetReal");
  auto enter2 = resolve<fmi2EnterInitializationModeTYPE>(lib2, "fmi2EnterInitializationMode");
  auto exit2 = resolve<fmi2ExitInitializationModeTYPE>(lib2, "fmi2ExitInitializationMode");
  auto step2 = resolve<fmi2DoStepTYPE>(lib2, "fmi2DoStep");
  auto free2 = resolve<fmi2FreeInstanceTYPE>(lib2, "fmi2FreeInstance");
  auto instantiate3 = resolve<fmi3InstantiateCoSimulationTYPE>(lib3, "fmi3InstantiateCoSimulation");
  auto set3 = resolve<fmi3SetFloat64TYPE>(lib3, "fmi3SetFloat64");
  auto get3 = resolve<fmi3GetFloat64TYPE>(lib3, "fmi3GetFloat64");
  auto enter3 = resolve<fmi3EnterInitializationModeTYPE>(lib3, "fmi3EnterInitializationMode");
  auto exit3 = resolve<fmi3ExitInitializationModeTYPE>(lib3, "fmi3ExitInitializationMode");
  auto step3 = resolve<fmi3DoStepTYPE>(lib3, "fmi3DoStep");
  auto free3 = resolve<fmi3FreeInstanceTYPE>(lib3, "fmi3FreeInstance");

  const auto p = bicycle_model_parameters<Bike>(BicycleParameters::benchmark(), default_tyres());
  OdeSystem<Bike> setup(p);
  const SteadyState s = upright_steady_state(setup, 4.5);
  auto native = std::make_unique<bicycle_relax_stepper>();
  if (bicycle_relax_stepper_init(native.get(), p.data()) || bicycle_relax_stepper_reset(native.get(), 0.0, s.x.data())) {
    std::printf("native stepper set-up failed\n");
    return 1;
  }
  unsigned vr_p[FMU_NP], vr_x[FMU_NX], vr_in[FMU_NINPUTS];
  for (unsigned i = 0; i < FMU_NP; ++i) vr_p[i] = FMU_VR_P + i;
  for (unsigned i = 0; i < FMU_NX; ++i) vr_x[i] = FMU_VR_STATE + i;
  for (unsigned i = 0; i < FMU_NINPUTS; ++i) vr_in[i] = FMU_VR_INPUT + i;
  // What a motion platform reads every step: roll, steer, head specific force and angular velocity.
  const unsigned vr_out[8] = {FMU_VR_OUTPUT + BICYCLE_RELAX_OUTPUT_ROLL, FMU_VR_OUTPUT + BICYCLE_RELAX_OUTPUT_STEER,
                              FMU_VR_HEAD + 3, FMU_VR_HEAD + 4, FMU_VR_HEAD + 5,
                              FMU_VR_HEAD + 6, FMU_VR_HEAD + 7, FMU_VR_HEAD + 8};
  const fmi2CallbackFunctions cb = {logger2, calloc, free, nullptr, nullptr};
  fmi2Component c2 = instantiate2("bench", fmi2CoSimulation, FMU_GUID, nullptr, &cb, fmi2False, fmi2False);
  fmi3Instance c3 = instantiate3("bench", FMU_INSTANTIATION_TOKEN, nullptr, false, false, false, false, nullptr, 0,
                                 nullptr, logger3, nullptr);
  if (!c2 || !c3 || set2(c2, vr_p, FMU_NP, p.data()) || set2(c2, vr_x, FMU_NX, s.x.data()) || enter2(c2) ||
      exit2(c2) || set3(c3, vr_p, FMU_NP, p.data(), FMU_NP) || set3(c3, vr_x, FMU_NX, s.x.data(), FMU_NX) ||
      enter3(c3, false, 0, 0.0, false, 0) || exit3(c3)) {
    std::printf("FMU set-up failed\n");
    return 1;
  }
  std::vector<double> us_native(steps), us_2(steps), us_3(steps), us_out(steps);
  double in[FMU_NINPUTS] = {0, 0, 0}, y[8];
  using Clock = std::chrono::steady_clock;
  double t = 0;
  int failed = 0;
  for (int n = 0; n < steps && !failed; ++n) {
    in[BICYCLE_RELAX_INPUT_T_STEER] = (n / 100) % 2 ? 0.2 : -0.2;
    fmi3Boolean event, terminate, early;
    fmi3Float64 last;
    if (callgrind) {
      CALLGRIND_ZERO_STATS;
      failed |= bicycle_relax_stepper_step(native.get(), 1e-3, in);
      CALLGRIND_DUMP_STATS_AT("native");
      CALLGRIND_ZERO_STATS;
      failed |= set2(c2, vr_in, FMU_NINPUTS, in) | step2(c2, t, 1e-3, fmi2True);
      CALLGRIND_DUMP_STATS_AT("fmi2");
      CALLGRIND_ZERO_STATS;
      failed |= set3(c3, vr_in, FMU_NINPUTS, in, FMU_NINPUTS) |
                step3(c3, t, 1e-3, true, &event, &terminate, &early, &last);
      CALLGRIND_DUMP_STATS_AT("fmi3");
      CALLGRIND_ZERO_STATS;
      failed |= get2(c2, vr_out, 8, y);
      CALLGRIND_DUMP_STATS_AT("outputs");
    } else {
      const auto t0 = Clock::now();
      failed |= bicycle_relax_stepper_step(native.get(), 1e-3, in);
      const auto t1 = Clock::now();
      failed |= set2(c2, vr_in, FMU_NINPUTS, in) | step2(c2, t, 1e-3, fmi2True);
      const auto t2 = Clock::now();
      failed |= set3(c3, vr_in, FMU_NINPUTS, in, FMU_NINPUTS) |
                step3(c3, t, 1e-3, true, &event, &terminate, &early, &last);
      const auto t3 = Clock::now();
      failed |= get2(c2, vr_out, 8, y);
      const auto t4 = Clock::now();
      us_native[n] = std::chrono::duration<double, std::micro>(t1 - t0).count();
      us_2[n] = std::chrono::duration<double, std::micro>(t2 - t1).count();
      us_3[n] = std::chrono::duration<double, std::micro>(t3 - t2).count();
      us_out[n] = std::chrono::duration<double, std::micro>(t4 - t3).count();
    }
    t = (n + 1) * 1e-3;
  }
  if (failed) {
    std::printf("a step failed\n");
    return 1;
  }
  // The three ran the same steps: the FMUs' states equal the native stepper's.
  double x2[FMU_NX], x3[FMU_NX], diff = 0;
  get2(c2, vr_x, FMU_NX, x2);
  get3(c3, vr_x, FMU_NX, x3, FMU_NX);
  for (int i = 0; i < FMU_NX; ++i)
    diff = std::max({diff, std::fabs(x2[i] - native->x[i]), std::fabs(x3[i] - native->x[i])});
  free2(c2);
  free3(c3);
  if (callgrind) {
    std::printf("%d steps dumped to callgrind; largest state difference FMU - native %.1e\n", steps, diff);
    return 0;
  }
  const Percentiles a = percentiles(us_native), b = percentiles(us_2), c = percentiles(us_3), o = percentiles(us_out);
  std::printf("tyred bicycle, 1 ms steps, %d steps interleaved; largest state difference FMU - native %.1e\n", steps,
              diff);
  std::printf("%-44s %10s %10s %10s %8s\n", "per step", "median", "99.9%", "max", "/native");
  std::printf("%-44s %7.2f us %7.2f us %7.1f us %8.3f\n", "native bicycle_relax_stepper_step", a.median, a.p999,
              a.max, 1.0);
  std::printf("%-44s %7.2f us %7.2f us %7.1f us %8.3f\n", "FMI 2.0: fmi2SetReal (3 inputs) + fmi2DoStep", b.median,
              b.p999, b.max, b.median / a.median);
  std::printf("%-44s %7.2f us %7.2f us %7.1f us %8.3f\n", "FMI 3.0: fmi3SetFloat64 + fmi3DoStep", c.median, c.p999,
              c.max, c.median / a.median);
  std::printf("%-44s %7.2f us %7.2f us %7.1f us %8.3f\n", "fmi2GetReal: roll, steer, head f and w", o.median, o.p999,
              o.max, o.median / a.median);
  std::printf("\nFMU archives (%s):\n", fmus.c_str());
  for (const char* m : {"bicycle_relax", "wheel_relax", "wheel_vax", "wheel_vcx", "wheel_vcx_baked"})
    std::printf("  %-16s FMI 2.0 %8ld bytes   FMI 3.0 %8ld bytes\n", m,
                file_size(fmus + "/fmi2/" + m + ".fmu"), file_size(fmus + "/fmi3/" + m + ".fmu"));
  return 0;
}
