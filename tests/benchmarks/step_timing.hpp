// What the per-step benchmarks share (bench_realtime_steppers, bench_motorcycle_cues, bench_fmu):
// valgrind's client requests (no-ops outside valgrind; without the header the programs still
// build and time), the percentiles of a set of step times, and the command line
// `[--callgrind] [steps]` (default 100,000 steps, 10,000 under callgrind).
#pragma once

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define BIKEDYN_HAVE_CALLGRIND 1
#else
#define BIKEDYN_HAVE_CALLGRIND 0
#define CALLGRIND_ZERO_STATS
#define CALLGRIND_DUMP_STATS_AT(name)
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace bikedyn::bench {

struct Percentiles {
  double median, p999, max;
};
inline Percentiles percentiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[v.size() * 999 / 1000], v.back()};
}

struct StepArgs {
  bool callgrind = false;
  int steps = 0;
  bool ok = true;  // false: --callgrind asked of a build without valgrind's header (said so)
};
inline StepArgs step_args(int argc, char** argv) {
  StepArgs a;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--callgrind") == 0)
      a.callgrind = true;
    else
      a.steps = std::atoi(argv[i]);
  }
  if (a.steps <= 0) a.steps = a.callgrind ? 10000 : 100000;
  if (a.callgrind && !BIKEDYN_HAVE_CALLGRIND) {
    std::printf("built without <valgrind/callgrind.h>: --callgrind is not available\n");
    a.ok = false;
  }
  return a;
}

}  // namespace bikedyn::bench
