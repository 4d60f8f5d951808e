# The generator: its pieces (CSE, printing, non-smooth functions, op counts) and its output.

# Generator pieces.
bikedyn_test(test_codegen SOURCES test_codegen.cpp LIBS bikegen_lib)
# Derivatives on the expression graph against GiNaC's diff (issue 9).
bikedyn_test(test_graph_derivatives SOURCES test_graph_derivatives.cpp LIBS bikegen_lib)
bikedyn_test(test_parameter_terms_hoisting SOURCES test_parameter_terms.cpp LIBS bikegen_lib)
# The toroidal contact geometry of the motorcycle tyre (issue 11, point 1).
bikedyn_test(test_toroidal_contact SOURCES test_toroidal_contact.cpp LIBS bikegen_lib)
bikedyn_test(test_magic_formula SOURCES test_magic_formula.cpp LIBS bikegen_lib)

# Golden generated code: a fresh bikegen run equals the committed generated/ byte for
# byte; two runs in separate processes equal each other.
add_test(NAME generated_code_matches_a_fresh_generator_run
  COMMAND ${CMAKE_COMMAND} -DMODE=golden -DBIKEGEN=$<TARGET_FILE:bikegen>
    -DTEMPLATES=${PROJECT_SOURCE_DIR}/templates -DEXPECTED=${PROJECT_SOURCE_DIR}/generated
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/golden -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_generated.cmake)
add_test(NAME generator_output_is_identical_in_two_processes
  COMMAND ${CMAKE_COMMAND} -DMODE=twice -DBIKEGEN=$<TARGET_FILE:bikegen>
    -DTEMPLATES=${PROJECT_SOURCE_DIR}/templates
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/twice -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_generated.cmake)
set_tests_properties(generated_code_matches_a_fresh_generator_run generator_output_is_identical_in_two_processes
  PROPERTIES TIMEOUT 600)

# Every generated model compiles as C99 (header and sources).
foreach(m ${BIKEDYN_MODELS})
  add_test(NAME generated_${m}_compiles_as_c99
    COMMAND ${CMAKE_COMMAND} -DCC=${CMAKE_C_COMPILER} -DDIR=${PROJECT_SOURCE_DIR}/generated/${m}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/c99/${m} -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_as_c.cmake)
  set_tests_properties(generated_${m}_compiles_as_c99 PROPERTIES TIMEOUT 600)
endforeach()

# bikegen --bake with a parameter file.
add_test(NAME bikegen_bakes_a_parameter_file
         COMMAND ${CMAKE_COMMAND} -DBIKEGEN=$<TARGET_FILE:bikegen> -DTEMPLATES=${PROJECT_SOURCE_DIR}/templates
                 -DBICYCLE=${PROJECT_SOURCE_DIR}/runtime/data/bicycles/CrescendoBenchmark.txt
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bake_test -P ${CMAKE_CURRENT_SOURCE_DIR}/bake_parameter_set.cmake)

# Every generated model cross-compiles for a Cortex-M7 with a double-precision FPU, needing
# nothing but <math.h> (cortex_m7.cmake). scripts/install-deps.sh installs the compiler;
# -DBIKEDYN_REQUIRE_CROSS=ON makes its absence a configure error.
find_program(BIKEDYN_ARM_CC arm-none-eabi-gcc)
if(BIKEDYN_ARM_CC)
  foreach(m ${BIKEDYN_MODELS})
    add_test(NAME generated_${m}_cross_compiles_for_cortex_m7
      COMMAND ${CMAKE_COMMAND} -DARM_CC=${BIKEDYN_ARM_CC} -DDIR=${PROJECT_SOURCE_DIR}/generated/${m}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cortex_m7/${m} -P ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m7.cmake)
    set_tests_properties(generated_${m}_cross_compiles_for_cortex_m7 PROPERTIES TIMEOUT 600)
  endforeach()
elseif(BIKEDYN_REQUIRE_CROSS)
  message(FATAL_ERROR "arm-none-eabi-gcc not found (BIKEDYN_REQUIRE_CROSS is on): scripts/install-deps.sh installs it")
else()
  message(STATUS "arm-none-eabi-gcc not found: the Cortex-M7 cross-compile tests are not registered")
endif()
