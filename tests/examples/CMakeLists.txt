# Example programs built by the normal build. bicycle_realtime: the tyred bicycle at 1 kHz
# through the generated plain-C stepper alone (README, "Real-time use").
add_executable(bicycle_realtime bicycle_realtime.c)
set_target_properties(bicycle_realtime PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(bicycle_realtime PRIVATE -pedantic)
target_link_libraries(bicycle_realtime PRIVATE bikedyn_model_bicycle_relax)
bikedyn_warnings(bicycle_realtime)
# It runs, starts from a steady state (it checks the rates), and the weave it starts dies away.
add_test(NAME example_bicycle_realtime COMMAND bicycle_realtime)
set_tests_properties(example_bicycle_realtime PROPERTIES PASS_REGULAR_EXPRESSION "the weave dies away")
add_test(NAME example_bicycle_realtime_rejects_a_bad_duration COMMAND bicycle_realtime -1)
set_tests_properties(example_bicycle_realtime_rejects_a_bad_duration PROPERTIES WILL_FAIL ON)

# motorcycle_cueing: the motorcycle at 1 kHz through its C stepper with the rider-head cueing
# signals after every step (README, "Rider-head cueing signals").
add_executable(motorcycle_cueing motorcycle_cueing.c)
set_target_properties(motorcycle_cueing PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(motorcycle_cueing PRIVATE -pedantic)
target_link_libraries(motorcycle_cueing PRIVATE bikedyn_model_motorcycle)
bikedyn_warnings(motorcycle_cueing)
# It runs from a steady state where the head feels gravity only, and the pulse is felt.
add_test(NAME example_motorcycle_cueing COMMAND motorcycle_cueing)
set_tests_properties(example_motorcycle_cueing PROPERTIES PASS_REGULAR_EXPRESSION "largest lateral specific force at the head [0-9.]+ m/s")
add_test(NAME example_motorcycle_cueing_rejects_a_bad_duration COMMAND motorcycle_cueing -1)
set_tests_properties(example_motorcycle_cueing_rejects_a_bad_duration PROPERTIES WILL_FAIL ON)
