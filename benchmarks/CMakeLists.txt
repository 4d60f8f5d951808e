# Benchmark programs (speed is measured here, never by tests with time limits).

# The no-slip Whipple bicycle: derive, linearise and emit with bikegen, against SymPy's
# test_kane3.test_bicycle in the same run (issue 4). Plain timing, no Google Benchmark: one
# SymPy run takes over a minute.
add_executable(bench_whipple_vs_sympy bench_whipple_vs_sympy.cpp)
target_link_libraries(bench_whipple_vs_sympy PRIVATE bikegen_lib)
target_compile_definitions(bench_whipple_vs_sympy PRIVATE BIKEGEN_TEMPLATES="${CMAKE_SOURCE_DIR}/templates")
bikedyn_warnings(bench_whipple_vs_sympy)

# The single-wheel kernels and the Euler disc (issue 2).
include(${CMAKE_CURRENT_SOURCE_DIR}/wheel_benchmarks.cmake)
