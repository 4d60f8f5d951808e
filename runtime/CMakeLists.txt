# The runtime: integrates and linearises generated models. Never includes GiNaC.
add_library(bikedyn_runtime STATIC
  bikedyn/io/csv.cpp
  bikedyn/io/plot.cpp
  bikedyn/io/parameters.cpp
  bikedyn/io/bicycle_parameters.cpp
  bikedyn/io/tyre_data.cpp
  bikedyn/io/eigen_plot.cpp
  bikedyn/vehicles/whipple/benchmark_linear.cpp
)
# Public headers are included as "bikedyn/<module>/<file>.hpp".
target_include_directories(bikedyn_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The readers take the parameters' names, units, descriptions and defaults from the generated
# tables (declared once, in the generator).
target_link_libraries(bikedyn_runtime PUBLIC
  bikedyn_parameter_tables Eigen3::Eigen fmt::fmt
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
