# Bad input to bikesim, as a careless or hostile user gives it: every case must exit non-zero,
# print a message that names the option or field and what was expected (matched below), and
# leave the earlier results in the output folder untouched. Writes a report, one line a case.
# Run as: cmake -DBIKESIM=... -DWORK=... -DREPORT=... -P bad_input.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/out ${WORK}/a_directory)

# Input files, each wrong in one way.
file(WRITE ${WORK}/wheel_bad_inertia.txt "m = 2\nIyy = 0.5\n")
file(WRITE ${WORK}/wheel_hex.txt "m = 0x1p1\n")
file(WRITE ${WORK}/wheel_unknown.txt "mass = 2\n")
file(WRITE ${WORK}/wheel_text.txt "m = heavy\n")
file(WRITE ${WORK}/wheel_twice.txt "m = 2\nm = 3\n")
file(WRITE ${WORK}/mf52.tir "[MODEL]\nFITTYP = 6\nLONGVL = 16.7\n")
file(WRITE ${WORK}/mf61_short.tir "[MODEL]\nFITTYP = 61\nLONGVL = 16.7\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n")
file(WRITE ${WORK}/wheel_nan.txt "m = nan\n")
file(WRITE ${WORK}/empty.txt "")
file(WRITE ${WORK}/bicycle_missing.txt "w = 1.02\nc = 0.08\n")
file(WRITE ${WORK}/tyres_bad.txt "kzR = -5\n")
file(WRITE ${WORK}/tyres_unknown.txt "stiffness = 5\n")
file(WRITE ${WORK}/tyres_zero_cornering.txt "Ca_per_load = 0\n")
file(WRITE ${WORK}/tyres_soft.txt "kz = 100\n")
file(WRITE ${WORK}/machine_unknown.txt "rho_R = 0.05\n")
file(WRITE ${WORK}/machine_crown.txt "rhoR = 0.05\nrhoF = 0.4\n")
file(WRITE ${WORK}/machine_trail.txt "tpR = 0.2\n")
file(READ ${CMAKE_CURRENT_LIST_DIR}/../data/bicycleparameters/BenchmarkBenchmark.txt benchmark_text)
string(REGEX REPLACE "\nzH = [^\n]*" "\nzH = 0+/-0.0" front_below "${benchmark_text}")
file(WRITE ${WORK}/bicycle_front_below.txt "${front_below}")

# Earlier results that no failing command may touch.
set(earlier euler_disc_vcx.csv bicycle_saddle-4.0.csv eig_bicycle.csv whipple.csv identify_bicycle.csv)
foreach(f ${earlier})
  file(WRITE ${WORK}/out/${f} "an earlier result\n")
endforeach()

set(report "")
set(count 0)
function(bad_input id pattern)
  execute_process(COMMAND ${BIKESIM} ${ARGN} -o ${WORK}/out RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 60)
  string(REPLACE "\n" " " shown "${err}")
  if(COLLECT AND (rc EQUAL 0 OR NOT rc MATCHES "^[0-9]+$"))
    message(WARNING "case ${id}: exit ${rc} ${out}")
  elseif(rc EQUAL 0 OR NOT rc MATCHES "^[0-9]+$")
    message(FATAL_ERROR "case ${id}: bikesim ${ARGN} exited with '${rc}'; expected an error matching '${pattern}'\n${out}${err}")
  endif()
  if(NOT err MATCHES "${pattern}")
    if(COLLECT)
      message(WARNING "case ${id}: error '${err}' does not match '${pattern}'")
    else()
      message(FATAL_ERROR "case ${id}: bikesim ${ARGN}: error '${err}' does not match '${pattern}'")
    endif()
  endif()
  math(EXPR n "${count} + 1")
  set(count ${n} PARENT_SCOPE)
  set(report "${report}${id} | refused (exit ${rc}) | ${shown}\n" PARENT_SCOPE)
endfunction()

# ---- numbers: decimal, finite, in range, with units ------------------------------------------
bad_input(num-inf-t-end "--t-end: 'inf' is not a finite decimal number" simulate euler-disc --t-end inf)
bad_input(num-huge-t-end "--t-end: 1e12 is out of range: expected 0 < value <= 3600 s" simulate euler-disc --t-end 1e12)
bad_input(num-tiny-dt "--dt: 1e-12 is out of range: expected 1e-06 <= value <= 10 s" simulate euler-disc --dt 1e-12)
bad_input(num-zero-dt "--dt: 0 is out of range" simulate euler-disc --dt 0)
bad_input(num-samples "output samples .* exceed" simulate euler-disc --t-end 3600 --dt 1e-6)
bad_input(num-hex-speed "--speed: '0x1p-2' is not a finite decimal number" simulate euler-disc --speed 0x1p-2)
bad_input(num-nan-speed "--speed: 'nan' is not a finite decimal number" simulate euler-disc --speed nan)
bad_input(num-negative-speed "--speed: -1 is out of range: expected 0 <= value <= 50 m/s" simulate euler-disc --speed -1)
bad_input(num-text-speed "--speed: 'fast' is not a finite decimal number" simulate euler-disc --speed fast)
bad_input(num-trailing-text "--speed: '1.5m' is not a finite decimal number" simulate euler-disc --speed 1.5m)
bad_input(num-lean-90 "--lean: 90 is out of range: expected -90 < value < 90 deg" simulate euler-disc --lean 90)
bad_input(num-heading "--heading: 1e9 is out of range" simulate euler-disc --heading 1e9)
bad_input(num-negative-rtol "--rtol: -1e-8 is out of range: expected 1e-14 <= value <= 0.01" simulate euler-disc --rtol -1e-8)
bad_input(num-zero-atol "--atol: 0 is out of range" simulate euler-disc --atol 0)
bad_input(num-flat "--flat: 1.5 is out of range" simulate euler-disc --flat 1.5)
bad_input(opt-twice "--speed: At Most 1 required but received 2" simulate euler-disc --speed 1 --speed 2)
bad_input(opt-unknown-slip "--slip: .*not in" simulate euler-disc --slip foo)
bad_input(opt-unknown-option "not expected:.*--sped" simulate euler-disc --sped 2)

# ---- wheel parameters: named, with their origin and what was expected -------------------------
bad_input(wheel-radius-tiny "parameter 'r' = 1e-09 \\(from --param r=1e-9\\) is out of range: expected 0.01 <= value <= 5 m"
          simulate euler-disc -p r=1e-9)
bad_input(wheel-kz-soft "parameter kz = 0.001 N/m \\(from --param kz=1e-3\\) is too soft" simulate euler-disc -p kz=1e-3)
bad_input(wheel-kz-stiff "parameter 'kz' = 1e\\+300 \\(from --param kz=1e300\\) is out of range" simulate euler-disc -p kz=1e300)
bad_input(wheel-negative-mass "parameter 'm' = -2 \\(from --param m=-2\\) must be positive" simulate euler-disc -p m=-2)
bad_input(wheel-tir-knife-edge "--tir gives a Magic Formula tyre: it needs --tyre torus-mf" simulate euler-disc --tir ${WORK}/mf52.tir)
bad_input(wheel-tir-mf52 "mf52.tir: \\[MODEL\\] FITTYP is '6' \\(line 2\\): the Magic Formula force law reads MF 6.1 and 6.2" simulate euler-disc --tyre torus-mf --tir ${WORK}/mf52.tir)
bad_input(wheel-tir-missing "mf61_short.tir: missing 111 required coefficients: FNOMIN in \\[VERTICAL\\], PCX1 in \\[LONGITUDINAL_COEFFICIENTS\\]" simulate euler-disc --tyre torus-mf --tir ${WORK}/mf61_short.tir)
bad_input(wheel-torus-slip "--tyre torus-mf relaxes its slips: --slip vcx does not apply" simulate euler-disc --tyre torus-mf --slip vcx)
bad_input(wheel-torus-rho "parameter rho = 0.5 m \\(from --param rho=0.5\\) is not a crown radius of a tyre of radius r = 0.3" simulate euler-disc --tyre torus-mf -p rho=0.5)
bad_input(wheel-torus-fnomin "parameter 'FNOMIN' = -1 \\(from --param FNOMIN=-1\\) must be positive" simulate euler-disc --tyre torus-mf -p FNOMIN=-1)
bad_input(wheel-torus-unknown-tyre "--tyre: torus not in \\{knife-edge,torus-mf\\}" simulate euler-disc --tyre torus)
bad_input(wheel-unknown-param "no parameter named 'mass'; expected one of: m, " simulate euler-disc -p mass=2)
bad_input(wheel-hex-param "--param m: '0x10' is not a finite decimal number" simulate euler-disc -p m=0x10)
bad_input(wheel-param-no-value "--param expects name=value, got 'm'" simulate euler-disc -p m)
bad_input(wheel-param-twice "--param m is given twice" simulate euler-disc -p m=1 -p m=2)
bad_input(wheel-triangle "wheel_bad_inertia.txt:2\\) and Ixx .* triangle inequality" simulate euler-disc
          --params ${WORK}/wheel_bad_inertia.txt)
bad_input(file-directory "--params: '.*a_directory' is not a regular file" simulate euler-disc --params ${WORK}/a_directory)
bad_input(file-missing "--params: file '.*no_such_file.txt' does not exist" simulate euler-disc --params ${WORK}/no_such_file.txt)
bad_input(file-empty "--params: file '.*empty.txt' is empty" simulate euler-disc --params ${WORK}/empty.txt)
bad_input(file-device "--params: '/dev/zero' is not a regular file" simulate euler-disc --params /dev/zero)
bad_input(file-unknown-field "wheel_unknown.txt:1: unknown field 'mass'; expected one of: m, " simulate euler-disc --params ${WORK}/wheel_unknown.txt)
bad_input(file-text-value "wheel_text.txt:1.*'heavy'" simulate euler-disc --params ${WORK}/wheel_text.txt)
bad_input(file-nan-value "wheel_nan.txt:1 \\(m\\): 'nan' is not a decimal number" simulate euler-disc --params ${WORK}/wheel_nan.txt)
bad_input(file-field-twice "wheel_twice.txt:2.*'m'.*(twice|again|duplicate)" simulate euler-disc --params ${WORK}/wheel_twice.txt)

# ---- stop conditions --------------------------------------------------------------------------
bad_input(stop-unknown-output "no output or state named 'vcx'|no output named 'vcx'" simulate euler-disc --stop vcx>5)
bad_input(stop-bad-number "--stop v_cx>abc: 'abc' is not a finite decimal number" simulate euler-disc --stop v_cx>abc)
bad_input(stop-no-comparison "--stop expects output<value or output>value, got 'v_cx'" simulate euler-disc --stop v_cx)
bad_input(stop-true-at-start "user limit sin_theta<2 holds already at the start" simulate euler-disc --stop sin_theta<2)

# ---- the tyred bicycle ------------------------------------------------------------------------
bad_input(bike-speed-zero "--speed: 0 is out of range: expected 0 < value <= 100 m/s" simulate bicycle --preset saddle-4.0 --speed 0)
bad_input(bike-speed-negative "--speed: -3 is out of range" simulate bicycle --speed -3)
bad_input(bike-speed-nan "--speed: 'nan' is not a finite decimal number" simulate bicycle --speed nan)
bad_input(bike-t-end-zero "--t-end: 0 is out of range" simulate bicycle --t-end 0)
bad_input(bike-t-end-negative "--t-end: -1 is out of range" simulate bicycle --t-end -1)
bad_input(bike-preset "--preset: .*not in" simulate bicycle --preset nope)
bad_input(bike-pulse-parts "--pulse expects input:amplitude:start:duration, got 'F_saddle:50:0.5'" simulate bicycle
          --pulse F_saddle:50:0.5)
bad_input(bike-pulse-input "has no input named 'F_sad'" simulate bicycle --pulse F_sad:50:0.5:0.1)
bad_input(bike-pulse-number "--pulse F_saddle:abc:0.5:0.1: amplitude: 'abc' is not a finite decimal number" simulate bicycle
          --pulse F_saddle:abc:0.5:0.1)
bad_input(bike-pulse-duration "--pulse F_saddle:50:0.5:0: duration = 0 is out of range" simulate bicycle --pulse F_saddle:50:0.5:0)
bad_input(bike-pulse-late "--pulse F_saddle: starts at 20 s, at or after the end time 10 s" simulate bicycle
          --pulse F_saddle:50:20:0.1)
bad_input(bike-missing-field "bicycle_missing.txt: missing field 'lam'" eig --bicycle ${WORK}/bicycle_missing.txt --no-plot)
bad_input(bike-bicycle-device "--bicycle: '/dev/zero' is not a regular file" eig --bicycle /dev/zero)
bad_input(tyre-negative "tyres_bad.txt:1: field 'kzR' = -5 must be positive" eig --tyres ${WORK}/tyres_bad.txt --no-plot)
bad_input(tyre-unknown-field "tyres_unknown.txt:1.*stiffness" eig --tyres ${WORK}/tyres_unknown.txt --no-plot)
bad_input(tyre-zero-cornering "tyres_zero_cornering.txt:1: field 'Ca_per_load' = 0 must be positive" eig
          --tyres ${WORK}/tyres_zero_cornering.txt --no-plot)
bad_input(tyre-soft-file "kzR = 100 N/m \\(from .*tyres_soft.txt\\) is too soft" eig --tyres ${WORK}/tyres_soft.txt --no-plot)
bad_input(tyre-stiffness-zero "--stiffness: 0 is out of range" eig --stiffness 0 --no-plot)
bad_input(tyre-stiffness-huge "--stiffness: 1e300 is out of range" eig --stiffness 1e300 --no-plot)
bad_input(tyre-kz-huge "parameter 'kzR' = 1e\\+300 \\(from --param kzR=1e300\\) is out of range" eig -p kzR=1e300 --no-plot)
bad_input(tyre-kz-soft "parameter kzF = 100 N/m \\(from --param kzF=100\\) is too soft" eig -p kzF=100 --no-plot)
bad_input(tyre-kz-zero "parameter 'kzF' = 0 \\(from --param kzF=0\\) is out of range" eig -p kzF=0 --no-plot)
bad_input(tyre-no-cornering "CaR and CanR \\(from --param CaR=0\\) are both zero" eig -p CaR=0 --no-plot)
bad_input(tyre-relaxation-zero "parameter 'saR' = 0 \\(from --param saR=0\\) is out of range: expected 0.0001 <= value <= 10 m"
          eig -p saR=0 --no-plot)
bad_input(bike-negative-mass "field 'mR' = -1 must be positive" eig -p mR=-1 --no-plot)
bad_input(bike-steer-axis "field 'lam' = 1.6 must be strictly between -pi/2 and pi/2 rad" eig -p lambda=1.6 --no-plot)

# ---- eigenvalue sweeps, identification, steady state -----------------------------------------
bad_input(eig-v-max-inf "--v-max: 'inf' is not a finite decimal number" eig --v-max inf)
bad_input(eig-v-max-huge "--v-max: 1e12 is out of range: expected 0 < value <= 100 m/s" eig --v-max 1e12)
bad_input(eig-dv-zero "--dv: 0 is out of range" eig --dv 0)
bad_input(eig-dv-tiny "--dv: 1e-5 is out of range: expected 0.0001 <= value <= 10 m/s" eig --dv 1e-5)
bad_input(eig-dv-larger-than-range "--dv 5 m/s is larger than the range" eig --v-min 0 --v-max 1 --dv 5)
bad_input(eig-inverted-range "--v-max 4 m/s must exceed --v-min 5 m/s" eig --v-min 5 --v-max 4)
bad_input(eig-model "--model: .*not in" eig --model foo)
bad_input(eig-machine-bicycle "--machine applies to --model motorcycle only" eig --machine ${WORK}/machine_trail.txt --no-plot)
bad_input(eig-machine-unknown "machine_unknown.txt.*rho_R" eig --model motorcycle --machine ${WORK}/machine_unknown.txt --no-plot)
bad_input(eig-machine-crown "parameter rhoF = 0.4 m \\(from .*machine_crown.txt:2\\) must lie in \\[0, rF\\)" eig --model motorcycle --machine ${WORK}/machine_crown.txt --no-plot)
bad_input(eig-machine-trail "parameter 'tpR' = 0.2 \\(from .*machine_trail.txt:1\\) is out of range" eig --model motorcycle --machine ${WORK}/machine_trail.txt --no-plot)
bad_input(eig-motorcycle-drag "parameter 'CdA' = -1 \\(from --param CdA=-1\\) is out of range" eig --model motorcycle -p CdA=-1 --no-plot)
bad_input(moto-sim-lane-on-pulse "--lane-width, --lane-time and --preview apply to the lane-change presets only" simulate motorcycle --preset steer-20 --lane-width 2 --no-plot)
bad_input(moto-sim-pulse-on-lane "--pulse applies to the steer-\\* presets only" simulate motorcycle --preset lane-change-20 --pulse T_steer:1:0.5:0.1 --no-plot)
bad_input(moto-sim-lane-end "the lane change ends at 5.5 s, at or after the end time 3 s" simulate motorcycle --preset lane-change-20 --t-end 3 --no-plot)
bad_input(moto-sim-lean "--lean: 80 is out of range" simulate motorcycle --preset brake-in-turn --lean 80 --no-plot)
bad_input(moto-sim-pulse-input "T_rear" simulate motorcycle --preset steer-20 --pulse T_rear:1:0.5:0.1 --no-plot)
bad_input(moto-sim-crown "parameter rhoF = 0.4 m \\(from .*machine_crown.txt:2\\) must lie in \\[0, rF\\)" simulate motorcycle --machine ${WORK}/machine_crown.txt --no-plot)
# The motorcycle's own range (5 to 70 m/s unless given), and a speed where drag has lifted the front wheel.
bad_input(eig-motorcycle-all-modes "--all-modes applies to --model tyre and both" eig --model motorcycle --all-modes --no-plot)
bad_input(eig-motorcycle-range "--v-max 4 m/s must exceed --v-min 5 m/s" eig --model motorcycle --v-max 4 --no-plot)
bad_input(eig-motorcycle-wheel-lifts "no upright steady state at v = 37.55 m/s .*front 0.7 N: a wheel is leaving the road" eig --model motorcycle -p CdA=0.4 --no-plot)
# The motorcycle with a leaning rider: the upper body must be a part of the rear frame with rider, and
# both it and what remains of the rear frame rigid bodies; no negative lean stiffness or damping.
bad_input(rider-mU-zero "parameter mU = 0 kg \\(from --param mU=0\\) must lie in \\(0, mB\\) = \\(0, 85 kg\\)" eig --model motorcycle_rider -p mU=0 --no-plot)
bad_input(rider-mU-whole "parameter mU = 85 kg \\(from --param mU=85\\) must lie in \\(0, mB\\)" eig --model motorcycle_rider -p mU=85 --no-plot)
bad_input(rider-rest-not-definite "rear frame without the rider's upper body \\(mB - mU = 5 kg.*not positive definite" eig --model motorcycle_rider -p mU=80 --no-plot)
bad_input(rider-rest-triangle "rear frame without the rider's upper body .*principal moments 0.358634, 4.99111, 4.23248 kg m\\^2: it violates the triangle inequality" eig --model motorcycle_rider -p IUzz=1.8 --no-plot)
bad_input(rider-upper-triangle "the rider's upper body \\(IUxx, IUyy, IUzz, IUxz from the model's defaults, --param IUyy=3\\).*violates the triangle inequality" eig --model motorcycle_rider -p IUyy=3 --no-plot)
bad_input(rider-k-lean "parameter 'k_lean' = -1 \\(from --param k_lean=-1\\) is out of range" eig --model motorcycle_rider -p k_lean=-1 --no-plot)
bad_input(rider-c-lean "parameter 'c_lean' = -1 \\(from --param c_lean=-1\\) is out of range" eig --model motorcycle_rider -p c_lean=-1 --no-plot)
bad_input(eig-param-no-slip "--param applies to the tyred model only" eig --model no-slip -p c=-0.05 --no-plot)
bad_input(eig-param-both "--param applies to the tyred model only" eig --model both -p mB=90 --no-plot)
bad_input(eig-tyres-no-slip "--tyres has no effect on --model no-slip" eig --model no-slip --tyres ${WORK}/tyres_soft.txt --no-plot)
bad_input(eig-stiffness-no-slip "--stiffness has no effect on --model no-slip" eig --model no-slip --stiffness 2 --no-plot)
bad_input(identify-at-rest "--v-min: 0 is out of range: expected 0 < value <= 100 m/s" identify --v-min 0)
bad_input(identify-zero-pulse "--pulse: 0 is out of range: expected 0.001 <= value <= 1000 N" identify --pulse 0)
bad_input(identify-short "--t-end 1.5 s leaves no window to fit" identify --t-end 1.5)
bad_input(steady-at-rest "--speed: 0 is out of range: expected 0 < value <= 100 m/s" steady --speed 0)
bad_input(steady-inf "--speed: 'inf' is not a finite decimal number" steady --speed inf)

# ---- the no-slip bicycle ----------------------------------------------------------------------
bad_input(whipple-speed-nan "--speed: 'nan' is not a finite decimal number" simulate whipple --speed nan)
bad_input(whipple-roll "--roll: 2 is out of range: expected -1.5708 < value < 1.5708 rad" simulate whipple --roll 2)
bad_input(whipple-dt "--dt: 1e-9 is out of range" simulate whipple --dt 1e-9)
bad_input(whipple-max-steer "--max-steer: 95 is out of range: expected 0 < value <= 89 deg" simulate whipple --max-steer 95)
bad_input(whipple-missing-field "bicycle_missing.txt: missing field 'lam'" simulate whipple --bicycle ${WORK}/bicycle_missing.txt)

# ---- output names: confined to the output folder ----------------------------------------------
bad_input(out-name-parent "--name: output name '../x' holds a '/'" eig --name ../x --no-plot)
bad_input(out-name-absolute "--name: output name '/tmp/x' holds a '/'" eig --name /tmp/x --no-plot)
bad_input(out-name-newline "--name: output name 'a.nb' holds the control character .x0a" eig --name "a\nb" --no-plot)
bad_input(out-name-dots "--name: output name '..' holds '..'" eig --name .. --no-plot)

# ---- bicycle geometry -------------------------------------------------------------------------
bad_input(bike-centre-below-road "field 'zB' = 0.1 m puts the rear frame's mass centre at or below the road" eig
          -p zB=0.1 --no-plot)
bad_input(bike-front-centre-below-road "field 'zH' = 0 m puts the front frame's mass centre at or below the road"
          simulate whipple --bicycle ${WORK}/bicycle_front_below.txt)

# ---- bikegen --bake: the parameter set and the name ------------------------------------------
file(WRITE ${WORK}/bake_negative_mass.txt "mR = -2\n")
file(WRITE ${WORK}/bake_hex.txt "mR = 0x1p1\n")
file(WRITE ${WORK}/bake_lam.txt "lam = 1.7\n")
file(WRITE ${WORK}/bake_unknown.txt "mass = 2\n")
file(WRITE ${WORK}/bake_twice.txt "mR = 2\nmR = 3\n")
file(WRITE ${WORK}/bake_ok.txt "mR = 2.5\n")
file(WRITE ${WORK}/bake_wheel_mass.txt "m = -1\n")
file(MAKE_DIRECTORY ${WORK}/generated)
file(WRITE ${WORK}/generated/earlier.txt "an earlier result\n")
function(bad_bake id pattern)
  execute_process(COMMAND ${BIKEGEN} --templates ${TEMPLATES} -o ${WORK}/generated -q ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  string(REPLACE "\n" " " shown "${err}")
  if(rc EQUAL 0 OR NOT rc MATCHES "^[0-9]+$" OR NOT err MATCHES "${pattern}")
    if(COLLECT)
      message(WARNING "case ${id}: exit ${rc}, error '${err}' (expected '${pattern}')")
    else()
      message(FATAL_ERROR "case ${id}: bikegen ${ARGN} exited with '${rc}', error '${err}'; expected an error matching '${pattern}'")
    endif()
  endif()
  math(EXPR n "${count} + 1")
  set(count ${n} PARENT_SCOPE)
  set(report "${report}${id} | refused (exit ${rc}) | ${shown}\n" PARENT_SCOPE)
endfunction()
if(BIKEGEN)
  bad_bake(bake-negative-mass "bake_negative_mass.txt:1: field 'mR' = -2 is out of range: expected 0 <= value kg"
           -m whipple --bake ${WORK}/bake_negative_mass.txt)
  bad_bake(bake-wheel-mass "bake_wheel_mass.txt:1: field 'm' = -1 is out of range: expected 0 < value kg"
           -m wheel_vcx --bake ${WORK}/bake_wheel_mass.txt)
  bad_bake(bake-hex "bake_hex.txt:1: field 'mR': '0x1p1' is not a finite decimal number"
           -m whipple --bake ${WORK}/bake_hex.txt)
  bad_bake(bake-steer-axis "bake_lam.txt:1: field 'lambda' = 1.7 is out of range: expected -1.5708 < value < 1.5708 rad"
           -m whipple --bake ${WORK}/bake_lam.txt)
  bad_bake(bake-unknown "bake_unknown.txt:1: the model has no parameter 'mass'; expected one of: w, c, lambda"
           -m whipple --bake ${WORK}/bake_unknown.txt)
  bad_bake(bake-twice "bake_twice.txt:2: field 'mR' given twice" -m whipple --bake ${WORK}/bake_twice.txt)
  bad_bake(bake-name-digit "--bake-name '123' does not start with a lower-case letter: expected a C identifier"
           -m whipple --bake ${WORK}/bake_ok.txt --bake-name 123)
  bad_bake(bake-name-path "--bake-name '../x' does not start with a lower-case letter"
           -m whipple --bake ${WORK}/bake_ok.txt --bake-name ../x)
  bad_bake(bake-name-char "--bake-name 'my-bike' contains '-'" -m whipple --bake ${WORK}/bake_ok.txt --bake-name my-bike)
  bad_bake(bake-name-keyword "--bake-name 'double' is a C or C.. keyword" -m whipple --bake ${WORK}/bake_ok.txt
           --bake-name double)
  bad_bake(bake-name-catalogue "--bake-name 'whipple' is the name of the catalogue model 'whipple'"
           -m whipple --bake ${WORK}/bake_ok.txt --bake-name whipple)
  bad_bake(bake-two-models "--bake needs exactly one --model" -m whipple -m wheel_vcx --bake ${WORK}/bake_ok.txt)
  file(GLOB generated RELATIVE ${WORK}/generated ${WORK}/generated/*)
  if(NOT generated STREQUAL "earlier.txt")
    message(FATAL_ERROR "a refused bikegen --bake wrote into its output folder: ${generated}")
  endif()
endif()

# ---- accepted with a warning: computed as given, the oddity named ------------------------------
set(warned_count 0)
function(warned_input id pattern)
  execute_process(COMMAND ${BIKESIM} ${ARGN} -o ${WORK}/warned RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 120)
  string(REPLACE "\n" " " shown "${err}")
  if(NOT rc EQUAL 0 OR NOT err MATCHES "warning: [^\n]*${pattern}")
    if(COLLECT)
      message(WARNING "case ${id}: exit ${rc}, error '${err}' (expected a warning matching '${pattern}')")
    else()
      message(FATAL_ERROR "case ${id}: bikesim ${ARGN} exited with '${rc}', stderr '${err}'; expected success and a warning matching '${pattern}'")
    endif()
  endif()
  math(EXPR n "${warned_count} + 1")
  set(warned_count ${n} PARENT_SCOPE)
  set(report "${report}${id} | computed, warned | ${shown}\n" PARENT_SCOPE)
endfunction()
# ---- steady turns -----------------------------------------------------------------------------
bad_input(turn-speed-zero "--speed: 0 is out of range: expected 0 < value <= 100 m/s" turn bicycle --speed 0)
bad_input(turn-machine-bicycle "--machine applies to turn motorcycle only" turn bicycle --machine ${WORK}/machine_trail.txt --no-plot)
bad_input(turn-motorcycle-crown "parameter rhoF = 0.4 m \\(from .*machine_crown.txt:2\\) must lie in \\[0, rF\\)" turn motorcycle --machine ${WORK}/machine_crown.txt --no-plot)
bad_input(turn-lean-range "--lean: 85 is out of range: expected -80 < value < 80 deg" turn bicycle --lean 85)
bad_input(turn-lean-nan "--lean: 'nan' is not a finite decimal number" turn whipple --lean nan)
bad_input(turn-radius-and-hands-free "--radius and --hands-free exclude each other" turn bicycle --radius 10 --hands-free)
bad_input(turn-radius-small "--radius \\(its magnitude\\) = 0.1 is out of range: expected 0.5 <= value" turn bicycle
          --radius 0.1)
bad_input(turn-hands-free-upright "--hands-free --lean 0: upright running is hands-free at any speed" turn whipple
          --hands-free --lean 0)
bad_input(turn-sweep-unknown "--sweep: yaw not in" turn bicycle --sweep yaw)
bad_input(turn-lean-sweep-inverted "--lean-min 10 deg must be below --lean-max 5 deg" turn whipple --lean-min 10
          --lean-max 5)
bad_input(turn-lean-step-zero "--lean-step: 0 is out of range" turn bicycle --lean-step 0)
bad_input(turn-lean-sweep-huge "the lean sweep has 158001 points: expected at most 10001" turn bicycle --lean-step 0.001
          --lean-min -79 --lean-max 79)
bad_input(turn-speed-sweep-inverted "--v-max 2 m/s must exceed --v-min 5 m/s" turn whipple --sweep speed --v-min 5 --v-max 2)
bad_input(turn-no-convergence "continuation in lean from upright stopped at 13.2 deg.*did not converge.*residual" turn
          bicycle --lean 75 --speed 1 --sweep none)
bad_input(turn-whipple-no-convergence "whipple steady turn did not converge in 40 Newton iterations at lean" turn whipple
          --lean 75 --speed 1 --sweep none)

set(data ${CMAKE_CURRENT_LIST_DIR}/../data/bicycleparameters)
warned_input(warn-negative-trail "negative trail c = -0.05 m" eig -p c=-0.05 --v-max 2 --dv 0.5 --no-plot)
warned_input(warn-long-trail "trail c = 0.4 m is longer than the front wheel radius" eig -p c=0.4 --v-max 2 --dv 0.5 --no-plot)
warned_input(warn-steer-axis-horizontal "steer axis tilt lam = 1 rad .57.3 deg. is nearer horizontal" eig -p lambda=1
             --v-max 2 --dv 0.5 --no-plot)
warned_input(warn-steer-axis-vertical "steer axis tilt lam = 0.01 rad .0.57 deg. is within 3 deg of vertical" eig
             -p lambda=0.01 --v-max 2 --dv 0.5 --no-plot)
warned_input(warn-wheels-overlap "wheelbase w = 0.6 m is shorter than the sum of the wheel radii" eig -p w=0.6
             --v-max 2 --dv 0.5 --no-plot)
warned_input(warn-skate-rear-load "TmsBenchmark.txt: the static load on the rear wheel is negative" eig --model no-slip
             --bicycle ${data}/TmsBenchmark.txt --no-plot)
warned_input(warn-measured-inertia "BrowserBenchmark.txt: inertia of the rear frame B .* by 2.33 %" eig --model no-slip
             --bicycle ${data}/BrowserBenchmark.txt --no-plot)

# ---- nothing earlier was touched, nothing new was written -------------------------------------
foreach(f ${earlier})
  file(READ ${WORK}/out/${f} content)
  if(NOT content STREQUAL "an earlier result\n")
    message(FATAL_ERROR "a refused command changed the earlier result ${f}")
  endif()
endforeach()
file(GLOB written RELATIVE ${WORK}/out ${WORK}/out/*)
list(LENGTH written n_written)
list(LENGTH earlier n_earlier)
if(NOT n_written EQUAL n_earlier)
  message(FATAL_ERROR "refused commands wrote into the output folder: ${written}")
endif()

file(WRITE ${REPORT} "# bikesim and bikegen bad-input cases: ${count} refused, 0 accepted; ${warned_count} odd inputs computed with a warning; earlier results untouched\ncase | verdict | message\n${report}")
message(STATUS "${count} bad inputs refused by name, ${warned_count} odd ones warned of; earlier results untouched; report in ${REPORT}")
