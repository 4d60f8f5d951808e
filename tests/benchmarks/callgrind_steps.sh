#!/bin/sh
# Instructions per step of the C++ and the C stepper of the tyred bicycle (callgrind, every
# step counted on its own): median and worst over N steps (default 10000). Any benchmark that
# takes --callgrind N and names its dumps works the same way (bench_fmu, bench_motorcycle_cues).
#   tests/benchmarks/callgrind_steps.sh build/tests/benchmarks/bench_realtime_steppers [N]
set -eu
bench=$1
steps=${2:-10000}
out=$(mktemp /tmp/callgrind_steps.XXXXXX)
trap 'rm -f "$out"' EXIT
valgrind --tool=callgrind --combine-dumps=yes --dump-instr=no --compress-strings=no \
  --callgrind-out-file="$out" "$bench" --callgrind "$steps" >/dev/null 2>&1
# Every dump has a "desc: Trigger: Client Request: <name>" line, then its "summary: <Ir>".
awk '
  /^desc: Trigger: Client Request: / { name = $NF }
  /^summary: / { if (name != "") { v[name, ++n[name]] = $2; name = "" } }
  END {
    for (k in n) {
      m = n[k]
      # insertion sort of the counts of k
      for (i = 1; i <= m; ++i) a[i] = v[k, i] + 0
      for (i = 2; i <= m; ++i) { x = a[i]; j = i - 1; while (j > 0 && a[j] > x) { a[j + 1] = a[j]; --j } a[j + 1] = x }
      printf "%-4s %d steps: median %d, worst %d, best %d instructions per step\n", k, m, a[int((m + 1) / 2)], a[m], a[1]
    }
  }' "$out" | sort
