# Benchmark programs (speed is measured here, never by tests with time limits).
find_package(benchmark REQUIRED)

add_executable(bench_bicycle bench_bicycle.cpp)
target_link_libraries(bench_bicycle PRIVATE bikedyn_runtime bikedyn_model_bicycle_relax benchmark::benchmark)
bikedyn_warnings(bench_bicycle)

# Steady turns (issue 12, point 4): one turn and a 100-point lean sweep of both bicycles, against
# the upright steady state in the same run.
add_executable(bench_steady_turn bench_steady_turn.cpp)
target_link_libraries(bench_steady_turn PRIVATE bikedyn_runtime bikedyn_model_bicycle_relax bikedyn_model_whipple
                      benchmark::benchmark)
bikedyn_warnings(bench_steady_turn)

# The no-slip Whipple bicycle: derive, linearise and emit with bikegen, against SymPy's
# test_kane3.test_bicycle in the same run (issue 4). Plain timing, no Google Benchmark: one
# SymPy run takes over a minute.
add_executable(bench_whipple_vs_sympy bench_whipple_vs_sympy.cpp)
target_link_libraries(bench_whipple_vs_sympy PRIVATE bikegen_lib)
target_compile_definitions(bench_whipple_vs_sympy PRIVATE BIKEGEN_TEMPLATES="${CMAKE_SOURCE_DIR}/templates")
bikedyn_warnings(bench_whipple_vs_sympy)

# The single-wheel kernels and the Euler disc (issue 2).
include(${CMAKE_CURRENT_SOURCE_DIR}/wheel_benchmarks.cmake)

# Stiffness of the Euler disc under the three slip normalisations (issue 2's measurement).
add_executable(euler_disc_stiffness euler_disc_stiffness.cpp)
target_link_libraries(euler_disc_stiffness PRIVATE bikedyn_runtime bikedyn_model_wheel_vcx bikedyn_model_wheel_vax
                      bikedyn_model_wheel_relax)
bikedyn_warnings(euler_disc_stiffness)

# Worst-case time per step of the real-time integrator.
add_executable(bench_realtime_jitter bench_realtime_jitter.cpp)
target_link_libraries(bench_realtime_jitter PRIVATE bikedyn_runtime bikedyn_model_bicycle_relax)
bikedyn_warnings(bench_realtime_jitter)

# The C++ and the generated C stepper of the tyred bicycle in one run: wall time per step,
# and (under callgrind, callgrind_steps.sh) instructions per step (issue 10).
add_executable(bench_realtime_steppers bench_realtime_steppers.cpp)
target_link_libraries(bench_realtime_steppers PRIVATE bikedyn_runtime bikedyn_model_bicycle_relax)
bikedyn_warnings(bench_realtime_steppers)

# The motorcycle's C stepper with and without the rider-head cueing signals, interleaved: wall
# time per step, and (callgrind_steps.sh) instructions per step (issue 12, point 6).
add_executable(bench_motorcycle_cues bench_motorcycle_cues.cpp)
target_link_libraries(bench_motorcycle_cues PRIVATE bikedyn_runtime bikedyn_model_motorcycle)
bikedyn_warnings(bench_motorcycle_cues)
# The same C stepper with the rider's upper body leaning (motorcycle_rider) against the motorcycle,
# interleaved: wall times, and instructions through callgrind_steps.sh.
add_executable(bench_motorcycle_rider_steps bench_motorcycle_rider_steps.cpp)
target_link_libraries(bench_motorcycle_rider_steps PRIVATE bikedyn_runtime bikedyn_model_motorcycle
                      bikedyn_model_motorcycle_rider)
bikedyn_warnings(bench_motorcycle_rider_steps)

# A 1 ms Co-Simulation step through the FMUs' FMI 2.0 and 3.0 interfaces against the native C
# stepper in one run, and the FMU archive sizes (issue 10).
add_executable(bench_fmu bench_fmu.cpp)
target_link_libraries(bench_fmu PRIVATE bikedyn_runtime bikedyn_model_bicycle_relax ${CMAKE_DL_LIBS})
target_include_directories(bench_fmu PRIVATE ${PROJECT_SOURCE_DIR}/runtime/fmi
                           ${PROJECT_SOURCE_DIR}/generated/bicycle_relax/fmu)
target_compile_definitions(bench_fmu PRIVATE BIKEDYN_FMU_DIR="${BIKEDYN_FMU_DIR}"
                           BIKEDYN_FMI2_PLATFORM="${BIKEDYN_FMI2_PLATFORM}" BIKEDYN_FMI3_PLATFORM="${BIKEDYN_FMI3_PLATFORM}")
add_dependencies(bench_fmu fmus)
bikedyn_warnings(bench_fmu)

# The tyred bicycle's fused Jacobian kernel per call, non-zeros only and dense (issue 9).
add_executable(bench_step_jacobians bench_step_jacobians.cpp)
target_link_libraries(bench_step_jacobians PRIVATE bikedyn_runtime bikedyn_model_bicycle_relax benchmark::benchmark)
bikedyn_warnings(bench_step_jacobians)

# The motorcycle's straight running (issue 12, point 3): a 1,001-speed eigenvalue sweep with
# weave, wobble and capsize followed in speed, against one right-hand side in the same run.
add_executable(bench_motorcycle_eig bench_motorcycle_eig.cpp)
target_link_libraries(bench_motorcycle_eig PRIVATE bikedyn_runtime bikedyn_model_motorcycle benchmark::benchmark)
bikedyn_warnings(bench_motorcycle_eig)
