#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer
# in its own build folder and runs ctest there (issue 8, point 5). Any report fails.
#
#   scripts/sanitize.sh [build folder, default build-asan]
#
# The compiler is gcc, as in the Release build (SANITIZE_CC/SANITIZE_CXX choose another), and
# floating-point contraction is off: the golden-code test and the GiNaC agreement test compare
# results to the last bit or to rounding-level tolerances. (Built with clang, whose default
# -ffp-contract=on fuses a*b-c into one rounding once UBSan's checks stop constant folding,
# bikegen's tyre-stiffness defaults changed in the last digit: 7023.105952941179 for
# 7023.105952941178.) libFuzzer needs clang: scripts/fuzz.sh.
#
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-asan}

sanitize="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -ffp-contract=off"
# -O1 keeps the sanitized build and its tests fast; -g1 (line tables) gives file:line in reports.
# RelWithDebInfo without -DNDEBUG: assertions (Eigen's index checks among them) stay on.
opt="-O1 -g1"

export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=report_objects=1:suppressions=$PWD/scripts/sanitizers/lsan.supp

cmake -S . -B "$build" \
  -DCMAKE_C_COMPILER="${SANITIZE_CC:-gcc}" -DCMAKE_CXX_COMPILER="${SANITIZE_CXX:-g++}" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$opt" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$opt" \
  -DCMAKE_C_FLAGS="$sanitize" -DCMAKE_CXX_FLAGS="$sanitize" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DBIKEDYN_BUILD_BENCHMARKS=OFF

# Every target but the allocation-counting executables (see above) and GiNaC's agreement suite,
# whose tests are left to the Release run (below): building it would be work for nothing.
excluded_targets="test_allocations test_realtime test_whipple_simulation test_head_cues_allocations test_ginac_agreement"
targets=$(cmake --build "$build" --target help | sed -n 's/^\.\.\. \([A-Za-z0-9_]*\).*/\1/p' |
  grep -v -x -E "all|clean|depend|edit_cache|rebuild_cache|install|list_install_components|test|regenerate|${excluded_targets// /|}")
echo "sanitize.sh: building $(echo "$targets" | wc -w) targets (not: $excluded_targets)"
start=$SECONDS
# shellcheck disable=SC2086
cmake --build "$build" -j2 --target $targets
echo "sanitize.sh: build took $((SECONDS - start)) s"

# Their tests, by the suites they hold (gtest_discover_tests names tests Suite.Case, and adds
# <target>_NOT_BUILT for an executable that was not built).
# Also left to the Release run: GiNaC's own evaluation of every kernel (GinacAgreementTest: the
# kernels run under the sanitizers in every other suite, and GiNaC's evaluation, uninstrumented
# but slowed by the instrumented test around it, would take most of the CI budget), for the same
# reason the graph-against-GiNaC check of the Magic Formula wheel (over 15 minutes here; the graph
# code runs under the sanitizers in the other ModelExpressions cases, the Magic Formula's kernels
# in every suite), and the package tests (label package: an install and three outside builds,
# not this build's code).
excluded_tests='^(AllocationCounter|AllocationTest|SimulatorAllocationTest|RealTimeStepper|WhippleSimulation|GinacAgreementTest)[./]'
excluded_tests+='|^ModelExpressions\.WheelTorusMf'
excluded_tests+="|^(${excluded_targets// /|})_NOT_BUILT\$"
start=$SECONDS
ctest --test-dir "$build" --output-on-failure -j2 -E "$excluded_tests" -LE package
echo "sanitize.sh: ctest took $((SECONDS - start)) s"
