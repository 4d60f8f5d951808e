# The runtime: integrates and linearises generated models. Never includes GiNaC.
add_library(bikedyn_runtime STATIC
  csv.cpp
  plot.cpp
  parameters.cpp
  bicycle_parameters.cpp
  tyre_data.cpp
  benchmark_linear.cpp
  eigen_plot.cpp
)
target_include_directories(bikedyn_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bikedyn_runtime PUBLIC
  Eigen3::Eigen fmt::fmt
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
  SUNDIALS::sunnonlinsolfixedpoint)
bikedyn_warnings(bikedyn_runtime)

# Every generated model, for the command-line program.
add_library(bikedyn_models INTERFACE)
foreach(m ${BIKEDYN_MODELS})
  target_link_libraries(bikedyn_models INTERFACE bikedyn_model_${m})
endforeach()

add_executable(bikesim cli/bikesim.cpp cli/wheel_commands.cpp cli/bicycle_commands.cpp cli/whipple_commands.cpp)
target_link_libraries(bikesim PRIVATE bikedyn_runtime bikedyn_models CLI11::CLI11)
bikedyn_warnings(bikesim)
target_compile_definitions(bikesim PRIVATE BIKEDYN_DATA_DIR="${CMAKE_SOURCE_DIR}/runtime/data")
