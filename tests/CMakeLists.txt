# ctest suite, in folders by what is tested:
#   generator/           bikegen's pieces and its output (golden files, C99, baking)
#   kernels/             typed suites over every generated model (the list below)
#   runtime/             integrators, linearisation, readers and writers
#   vehicles/<vehicle>/  one folder a vehicle, each found by the glob below: a new vehicle's
#                        tests need no line in any other CMake file
#   cli/, package/       bikesim on the command line; the installed package
#   fmu/                 the FMUs (runtime/fmi/) loaded by a C host as a simulator would
# Each test file is one executable; gtest cases are registered one by one.
find_package(GTest REQUIRED)
include(GoogleTest)

set(BIKEDYN_TEST_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)

# bikedyn_test(<name> SOURCES ... LIBS ...): sources relative to the calling folder; includes
# "support/...", "vehicles/<vehicle>/..." and the generated lists (model_list.hpp,
# test_models.hpp), which include every model's view: every test links every model's kernels
# (static libraries: only what a test calls is linked in).
function(bikedyn_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} ${BIKEDYN_MODEL_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR}
                             ${BIKEDYN_TEST_GENERATED_DIR})
  bikedyn_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# ---- The generated list of every model -------------------------------------------------
# From BIKEDYN_MODELS (generated/CMakeLists.txt: every generated/*/model.cmake) and each
# model's C++ view: its type (the view's one `struct`) and its kernels (the view's `static int`
# functions). Rewritten at every configure, and a configure follows any change of a view.
set(BIKEDYN_MODEL_LIBS "")
set(BIKEDYN_TEST_MODEL_INCLUDES "")
set(BIKEDYN_TEST_MODEL_NAMES "")
set(BIKEDYN_TEST_MODEL_KERNELS "")
set(types "")
foreach(m ${BIKEDYN_MODELS})
  set(view ${PROJECT_SOURCE_DIR}/generated/${m}/${m}.hpp)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${view})
  file(STRINGS ${view} struct_lines REGEX "^struct [A-Za-z0-9_]+ {")
  list(LENGTH struct_lines n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "${view}: expected one `struct <Type> {` line (the model's view), found ${n}")
  endif()
  string(REGEX REPLACE "^struct ([A-Za-z0-9_]+) {.*" "models::\\1" type "${struct_lines}")
  file(STRINGS ${view} kernel_lines REGEX "^  static int [a-z0-9_]+\\(")
  if(NOT kernel_lines)
    message(FATAL_ERROR "${view}: no kernel (`  static int <kernel>(`) in the model's view")
  endif()
  set(entries "")
  foreach(line ${kernel_lines})
    string(REGEX REPLACE "^  static int ([a-z0-9_]+)\\(.*" "\\1" k "${line}")
    # K_nonzeros is K storing only its structural non-zeros (the view's K zeroes the rest
    # first): the suites test K, and through the systems, which call K_nonzeros, both.
    if(k MATCHES "_nonzeros$")
      continue()
    endif()
    # parameter_terms(p, terms) is not a kernel of the state: the suites call it to fill the
    # terms every other kernel reads (support/finite_differences.hpp, KernelPoint::terms).
    if(k STREQUAL "parameter_terms")
      continue()
    endif()
    string(APPEND entries "        generated_kernel<M>(\"${k}\", &M::${k}),\n")
  endforeach()
  list(APPEND BIKEDYN_MODEL_LIBS bikedyn_model_${m})
  list(APPEND types ${type})
  string(APPEND BIKEDYN_TEST_MODEL_INCLUDES "#include \"${m}.hpp\"\n")
  string(APPEND BIKEDYN_TEST_MODEL_NAMES "\"${m}\", ")
  string(APPEND BIKEDYN_TEST_MODEL_KERNELS
         "template <>\nstruct GeneratedKernels<${type}> {\n  static std::vector<GeneratedKernel> list() {\n"
         "    using M = ${type};\n    return {\n${entries}    };\n  }\n};\n\n")
endforeach()
list(LENGTH BIKEDYN_MODELS BIKEDYN_TEST_MODEL_COUNT)
if(BIKEDYN_TEST_MODEL_COUNT EQUAL 0)
  message(FATAL_ERROR "BIKEDYN_MODELS is empty: the typed suites would test nothing")
endif()
list(JOIN types ", " BIKEDYN_TEST_MODEL_TYPES)
configure_file(support/model_list.hpp.in ${BIKEDYN_TEST_GENERATED_DIR}/model_list.hpp @ONLY)

# What each vehicle's tests say about its models (support/test_model.hpp), and the vehicles'
# own tests: every folder under vehicles/.
file(GLOB vehicle_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vehicles/*)
set(BIKEDYN_TEST_VEHICLE_INCLUDES "")
set(BIKEDYN_TEST_VEHICLES "")
foreach(dir ${vehicle_dirs})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(vehicle ${dir} NAME)
  if(EXISTS ${dir}/test_model.hpp)
    string(APPEND BIKEDYN_TEST_VEHICLE_INCLUDES "#include \"vehicles/${vehicle}/test_model.hpp\"\n")
  endif()
  list(APPEND BIKEDYN_TEST_VEHICLES ${vehicle})
endforeach()
configure_file(support/test_models.hpp.in ${BIKEDYN_TEST_GENERATED_DIR}/test_models.hpp @ONLY)

# ---- The folders -----------------------------------------------------------------------
add_subdirectory(generator)
add_subdirectory(kernels)
add_subdirectory(runtime)
foreach(vehicle ${BIKEDYN_TEST_VEHICLES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vehicles/${vehicle}/CMakeLists.txt)
    add_subdirectory(vehicles/${vehicle})
  endif()
endforeach()
add_subdirectory(cli)
add_subdirectory(package)
add_subdirectory(fmu)
add_subdirectory(examples)

# Benchmark programs (speed is measured by these, never by tests with time limits).
if(BIKEDYN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
