# ctest suite. Each test file is one executable; gtest cases are registered one by one.
find_package(GTest REQUIRED)
include(GoogleTest)

# bikedyn_test(<name> SOURCES ... LIBS ...)
function(bikedyn_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  bikedyn_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# ---- Generated kernels and physics (section 5 of issue 2) ----------------------------
set(BIKEDYN_WHEEL_MODEL_LIBS
  bikedyn_model_wheel_vcx bikedyn_model_wheel_vax bikedyn_model_wheel_relax bikedyn_model_wheel_vcx_baked)

bikedyn_test(test_jacobians SOURCES test_jacobians.cpp LIBS bikedyn_runtime ${BIKEDYN_WHEEL_MODEL_LIBS})
bikedyn_test(test_ginac_agreement SOURCES test_ginac_agreement.cpp
  LIBS bikegen_lib bikedyn_runtime ${BIKEDYN_WHEEL_MODEL_LIBS})
bikedyn_test(test_eq17 SOURCES test_eq17.cpp LIBS bikedyn_runtime ${BIKEDYN_WHEEL_MODEL_LIBS})
