# The generator: GiNaC derivation, CSE and C emission. Never linked by the runtime.
add_library(bikegen_lib STATIC
  core/symbols.cpp
  core/nonsmooth.cpp
  core/model.cpp
  mechanics/vector.cpp
  mechanics/kane.cpp
  mechanics/constraints.cpp
  codegen/expr_graph.cpp
  codegen/c_printer.cpp
  codegen/kernel.cpp
  codegen/emitter.cpp
  tyre/contact_geometry.cpp
  tyre/knife_edge.cpp
  tyre/slip.cpp
  tyre/linear_force_law.cpp
  tyre/tyre.cpp
  tyre/tyre_parameters.cpp
  models/models.cpp
  models/benchmark_parameters.cpp
  models/wheel.cpp
  models/whipple.cpp
  models/bicycle.cpp
)
target_include_directories(bikegen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${KAINJOW_MUSTACHE_INCLUDE_DIR})
target_link_libraries(bikegen_lib PUBLIC PkgConfig::GINAC fmt::fmt)
bikedyn_warnings(bikegen_lib)

add_executable(bikegen main.cpp)
target_link_libraries(bikegen PRIVATE bikegen_lib CLI11::CLI11)
target_compile_definitions(bikegen PRIVATE BIKEGEN_DEFAULT_TEMPLATES="${CMAKE_SOURCE_DIR}/templates")
bikedyn_warnings(bikegen)

# Regenerates the committed kernels in the source tree.
add_custom_target(regenerate
  COMMAND bikegen --templates ${CMAKE_SOURCE_DIR}/templates --out ${CMAKE_SOURCE_DIR}/generated
  DEPENDS bikegen
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Regenerating generated/ from generator/models"
  VERBATIM)
