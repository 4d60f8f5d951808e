# Tests of the generated single-wheel kernels, the generator's pieces, the runtime's
# numerics and its parameter files (issue 2, section 5). Included from CMakeLists.txt.
set(BIKEDYN_WHEEL_MODEL_LIBS
  bikedyn_model_wheel_vcx bikedyn_model_wheel_vax bikedyn_model_wheel_relax bikedyn_model_wheel_vcx_baked)

bikedyn_test(test_jacobians SOURCES test_jacobians.cpp LIBS bikedyn_runtime ${BIKEDYN_WHEEL_MODEL_LIBS})
bikedyn_test(test_ginac_agreement SOURCES test_ginac_agreement.cpp
  LIBS bikegen_lib bikedyn_runtime ${BIKEDYN_WHEEL_MODEL_LIBS})
bikedyn_test(test_eq17 SOURCES test_eq17.cpp LIBS bikedyn_runtime ${BIKEDYN_WHEEL_MODEL_LIBS})
bikedyn_test(test_physics SOURCES test_physics.cpp LIBS bikedyn_runtime ${BIKEDYN_WHEEL_MODEL_LIBS})
bikedyn_test(test_allocations SOURCES test_allocations.cpp support/allocation_counter.cpp
  LIBS bikedyn_runtime ${BIKEDYN_WHEEL_MODEL_LIBS})
# Function names in the allocation call stacks of a failure.
target_link_options(test_allocations PRIVATE -rdynamic)
