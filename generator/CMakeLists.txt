# The generator: GiNaC derivation, CSE and C emission. Never linked by the runtime.
#
#   bikegen_generator  the library (installed as bikedyn::generator): mechanics, tyres,
#                      codegen, the model catalogue and bikegen's command line (bikegen_main)
#   bikegen_entry      main() over bikegen_main (bikedyn::generator_main), for generators
#                      built from an outside project's model file (bikedyn_add_model)
#   bikegen_models     this repository's model files, an OBJECT library: each registers
#                      itself with a global object that nothing references, which the
#                      linker would drop from a static archive
#   bikegen_lib        generator library plus the repository's models (tests, benchmarks)
#   bikegen            the program
add_library(bikegen_generator STATIC
  bikegen_main.cpp
  core/symbols.cpp
  core/nonsmooth.cpp
  core/function_chain_rule.cpp
  core/model.cpp
  mechanics/vector.cpp
  mechanics/kane.cpp
  mechanics/constraints.cpp
  codegen/expr_graph.cpp
  codegen/jacobian_elimination.cpp
  codegen/c_printer.cpp
  codegen/kernel.cpp
  codegen/parameter_terms.cpp
  codegen/emitter.cpp
  tyre/contact_geometry.cpp
  tyre/knife_edge.cpp
  tyre/toroidal.cpp
  tyre/slip.cpp
  tyre/linear_force_law.cpp
  tyre/magic_formula.cpp
  tyre/tyre.cpp
  tyre/tyre_parameters.cpp
  models/models.cpp
  models/benchmark_parameters.cpp
)
# Headers are included as "core/model.hpp", "mechanics/kane.hpp", ... in the source tree and
# in the installed include/bikedyn/generator/.
target_include_directories(bikegen_generator PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${BIKEDYN_INSTALL_GENERATOR_INCLUDEDIR}>)
# Mustache and CLI11 are header-only and used only inside the library's sources.
target_include_directories(bikegen_generator PRIVATE ${KAINJOW_MUSTACHE_INCLUDE_DIR})
target_link_libraries(bikegen_generator PUBLIC PkgConfig::GINAC fmt::fmt PRIVATE $<BUILD_INTERFACE:CLI11::CLI11>)
target_compile_features(bikegen_generator PUBLIC cxx_std_17)
# Where an installed bikegen finds its templates, relative to the program.
file(RELATIVE_PATH templates_from_bin ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${BIKEDYN_INSTALL_DATADIR}/templates)
set_property(SOURCE bikegen_main.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             BIKEGEN_TEMPLATES_RELATIVE_TO_PROGRAM="${templates_from_bin}")
set_target_properties(bikegen_generator PROPERTIES EXPORT_NAME generator OUTPUT_NAME bikedyn_generator)
bikedyn_warnings(bikegen_generator)

add_library(bikegen_entry STATIC main.cpp)
target_link_libraries(bikegen_entry PUBLIC bikegen_generator)
set_target_properties(bikegen_entry PROPERTIES EXPORT_NAME generator_main OUTPUT_NAME bikedyn_generator_main)
bikedyn_warnings(bikegen_entry)

# Every model file in models/ except the catalogue and the shared parameter facts: a new
# model file is picked up by the next configure, without a list to edit.
file(GLOB model_sources LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp)
list(REMOVE_ITEM model_sources ${CMAKE_CURRENT_SOURCE_DIR}/models/models.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/models/benchmark_parameters.cpp)
add_library(bikegen_models OBJECT ${model_sources})
target_link_libraries(bikegen_models PUBLIC bikegen_generator)
bikedyn_warnings(bikegen_models)

add_library(bikegen_lib INTERFACE)
target_link_libraries(bikegen_lib INTERFACE bikegen_generator)
target_sources(bikegen_lib INTERFACE $<TARGET_OBJECTS:bikegen_models>)

add_executable(bikegen main.cpp)
target_link_libraries(bikegen PRIVATE bikegen_lib)
target_compile_definitions(bikegen PRIVATE BIKEGEN_DEFAULT_TEMPLATES="${CMAKE_SOURCE_DIR}/templates")
bikedyn_warnings(bikegen)

add_library(bikedyn::generator ALIAS bikegen_generator)
add_library(bikedyn::generator_main ALIAS bikegen_entry)
add_executable(bikedyn::bikegen ALIAS bikegen)

# Regenerates the committed kernels in the source tree.
add_custom_target(regenerate
  COMMAND bikegen --templates ${CMAKE_SOURCE_DIR}/templates --out ${CMAKE_SOURCE_DIR}/generated
  DEPENDS bikegen
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Regenerating generated/ from generator/models"
  VERBATIM)

# Installed: the library and its entry point, bikegen, the headers (keeping their layout),
# the templates.
install(TARGETS bikegen_generator bikegen_entry EXPORT bikedyn_generator
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS bikegen EXPORT bikedyn_generator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${BIKEDYN_INSTALL_GENERATOR_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/templates/ DESTINATION ${BIKEDYN_INSTALL_DATADIR}/templates)
