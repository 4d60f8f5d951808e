# bikesim refuses bad input with a message that names the field, where it came from and
# what was expected, and exits non-zero before computing anything.
# Run as: cmake -DBIKESIM=... -DWORK=... -P cli_errors.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/wheel_bad_inertia.txt "m = 2\nIyy = 0.5\n")
file(WRITE ${WORK}/bicycle_missing.txt "w = 1.02\nc = 0.08\n")
file(WRITE ${WORK}/tyres_bad.txt "kzR = -5\n")

function(expect_error pattern)
  execute_process(COMMAND ${BIKESIM} ${ARGN} -o ${WORK}/out RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "bikesim ${ARGN} succeeded; expected an error matching '${pattern}'")
  endif()
  if(NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "bikesim ${ARGN}: error '${err}' does not match '${pattern}'")
  endif()
endfunction()

expect_error("parameter 'm' = -2 \\(from --param m=-2\\) must be positive" simulate euler-disc -p m=-2 --no-plot)
expect_error("wheel_bad_inertia.txt:2\\) and Ixx .* triangle inequality" simulate euler-disc
             --params ${WORK}/wheel_bad_inertia.txt --no-plot)
expect_error("no parameter named 'mass'; expected one of: m, " simulate euler-disc -p mass=2 --no-plot)
expect_error("no output named 'vcx'" simulate euler-disc --stop vcx>5 --no-plot)
expect_error("field 'mR' = -1 must be positive" eig -p mR=-1 --no-plot)
expect_error("parameter 'kzF' = 0 \\(from --param kzF=0\\) must be positive" eig -p kzF=0 --no-plot)
expect_error("bicycle_missing.txt: missing field 'lam'" eig --bicycle ${WORK}/bicycle_missing.txt --no-plot)
expect_error("tyres_bad.txt:1: field 'kzR' = -5 must be positive" eig --tyres ${WORK}/tyres_bad.txt --no-plot)
