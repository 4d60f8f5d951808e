#!/bin/sh
# Instructions a call of the kernels in kernel_instructions.c (callgrind, inclusive of the
# libm calls), compiled from a generated/ folder with one compiler and one set of flags
# (default g++ -O2; CXX and CXXFLAGS override), SymPy's C code of the same M and f included
# when python3 has SymPy (sympy_whipple_mf.py writes it; --no-sympy skips it).
#   tests/benchmarks/callgrind_kernels.sh GENERATED_DIR [--no-sympy] [CALLS]
# GENERATED_DIR may be generated/ of another tree (e.g. `git archive <commit> generated`), so
# that a before and an after are measured the same way in one run; kernels without the
# `terms` argument (before the parameter terms) are called without it.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
gen=$(cd "$1" && pwd)
shift
sympy=1
calls=1000
for a in "$@"; do
  case $a in
    --no-sympy) sympy=0 ;;
    *) calls=$a ;;
  esac
done
CXX=${CXX:-g++}
CXXFLAGS=${CXXFLAGS:--O2}
work=$(mktemp -d /tmp/callgrind_kernels.XXXXXX)
trap 'rm -rf "$work"' EXIT

defs=""
if grep -q "define WHIPPLE_NTERMS " "$gen/whipple/whipple.h"; then defs="-DKERNELS_TAKE_TERMS"; fi
objs=""
incs="-I$gen/whipple -I$gen/bicycle_relax -I$gen/motorcycle"
srcs=$(ls "$gen"/whipple/whipple_*.cpp "$gen"/bicycle_relax/bicycle_relax_*.cpp "$gen"/bicycle_relax/bicycle_relax_stepper.c \
  "$gen"/motorcycle/motorcycle_*.cpp "$gen"/motorcycle/motorcycle_stepper.c)
# two compilers at a time
printf '%s\n' $srcs | xargs -P 2 -I{} sh -c "$CXX $CXXFLAGS $incs -x c++ -c {} -o $work/\$(basename {}).o"
objs=""
for f in $srcs; do objs="$objs $work/$(basename "$f").o"; done
if [ "$sympy" = 1 ]; then
  python3 "$here/sympy_whipple_mf.py" "$work/sympy_whipple_mf.c" >"$work/sympy.log"
  $CXX $CXXFLAGS -x c++ -c "$work/sympy_whipple_mf.c" -o "$work/sympy_whipple_mf.o"
  objs="$objs $work/sympy_whipple_mf.o"
  defs="$defs -DSYMPY_MF"
fi
$CXX $CXXFLAGS $defs $incs -x c++ -c "$here/kernel_instructions.c" \
  -o "$work/kernel_instructions.o"
$CXX $CXXFLAGS -o "$work/kernel_instructions" "$work/kernel_instructions.o" $objs -lm
valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$work/kernel_instructions" "$calls" >/dev/null 2>&1
valgrind --tool=callgrind --callgrind-out-file="$work/cg_stepper.out" "$work/kernel_instructions" "$calls" stepper \
  >/dev/null 2>&1
echo "instructions a call ($CXX $CXXFLAGS, callgrind, inclusive, $calls calls; $gen)"
# callgrind_annotate --inclusive=yes: "<Ir> (<pct>)  <file>:<function>" per function.
{ callgrind_annotate --inclusive=yes "$work/cg.out"; callgrind_annotate --inclusive=yes "$work/cg_stepper.out"; } \
  2>/dev/null | awk -v n="$calls" '
  {
    ir = $1; gsub(",", "", ir)
    for (k = 2; k <= NF; ++k) if ($k ~ /:/) { fn = $k; break }
    sub(/^.*:/, "", fn); sub(/\(.*$/, "", fn)
    if (fn ~ /^(whipple_dynamics|whipple_parameter_terms|(bicycle_relax|motorcycle)_(step_jacobians|step_terms|dynamics|parameter_terms|stepper_step)|sympy_whipple_mf)$/ && !(fn in seen)) {
      # (the counts of a kernel in the first process: the steppers, in the second, call them too)
      seen[fn] = 1
      printf "  %-32s %9.0f\n", fn, ir / n
    }
  }' | sort
if [ "$sympy" = 1 ]; then sed 's/^/  /' "$work/sympy.log" | head -1; fi
