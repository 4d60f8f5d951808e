# The runtime's model-generic pieces: the real-time integrator, the readers and writers of
# parameter, tyre and bicycle files, the result files.
set(support ${PROJECT_SOURCE_DIR}/tests/support)

# The fixed-step real-time integrator.
bikedyn_test(test_realtime SOURCES test_realtime.cpp ${support}/allocation_counter.cpp
             LIBS bikedyn_runtime bikedyn_model_bicycle_relax bikedyn_model_wheel_vcx)
# The generated plain-C stepper of every unconstrained model against the C++ one (issue 10).
bikedyn_test(test_c_stepper SOURCES test_c_stepper.cpp LIBS bikedyn_runtime bikedyn_models)

# The parameter terms (issue 9, point 3) never stale: every path that changes parameters
# (OdeSystem and ConstrainedSystem set_parameters, the C stepper's s->p) against fresh systems.
bikedyn_test(test_parameter_terms SOURCES test_parameter_terms.cpp
             LIBS bikedyn_runtime bikedyn_model_bicycle_relax bikedyn_model_whipple)

# Parameter and tyre files.
bikedyn_test(test_parameters SOURCES test_parameters.cpp LIBS bikedyn_runtime)
target_compile_definitions(test_parameters PRIVATE BIKEDYN_DATA_DIR="${PROJECT_SOURCE_DIR}/runtime/data"
  BIKEDYN_TYRE_DEFAULT_FILE="${PROJECT_SOURCE_DIR}/generated/parameter_tables/bicycle_tyre_default.txt")

# Every file of the BicycleParameters data set (issue 13), copied into tests/data with its source.
bikedyn_test(test_bicycle_files SOURCES test_bicycle_files.cpp LIBS bikedyn_runtime bikedyn_model_whipple bikedyn_model_bicycle_relax)
target_compile_definitions(test_bicycle_files PRIVATE BIKEDYN_BICYCLEPARAMETERS_DIR="${PROJECT_SOURCE_DIR}/tests/data/bicycleparameters")

# Result files never destroyed, output names confined, no shell (issue 8, points 3 and 4).
bikedyn_test(test_output_files SOURCES test_output_files.cpp LIBS bikedyn_runtime)
# The .tir tyre property file reader (issue 11, point 4).
bikedyn_test(test_tir SOURCES test_tir.cpp LIBS bikedyn_runtime)
target_compile_definitions(test_tir PRIVATE BIKEDYN_TYRES_DIR="${PROJECT_SOURCE_DIR}/tests/data/tyres")
