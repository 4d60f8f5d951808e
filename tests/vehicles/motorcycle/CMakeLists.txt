# The motorcycle (generator/models/bicycle.cpp, make_motorcycle): the tyred bicycle term for
# term with its defaults, and the work of each term it adds (issue 12, point 1).
bikedyn_test(test_motorcycle SOURCES test_motorcycle.cpp
  LIBS bikedyn_runtime bikedyn_model_motorcycle bikedyn_model_bicycle_relax)
# Its time responses (issue 12, point 5): the LQ design, a steer pulse against the linearised
# model, the lane-change rider, braking in a turn, a fall stopping the run.
bikedyn_test(test_manoeuvres SOURCES test_manoeuvres.cpp
  LIBS bikedyn_runtime bikedyn_model_motorcycle)
# Straight running (issue 12, point 3): weave, wobble and capsize followed in speed, their
# stability crossings, and the rho = 0 motorcycle against the tyred bicycle.
bikedyn_test(test_motorcycle_modes SOURCES test_motorcycle_modes.cpp
  LIBS bikedyn_runtime bikedyn_model_motorcycle bikedyn_model_bicycle_relax)
# The rider-head cueing signals (head_cues kernel, core/head_cues.hpp, the C stepper's
# motorcycle_stepper_head_cues; issue 12, point 6): finite differences of a CVODE run, rest,
# steady turns, the C stepper against the C++ one.
bikedyn_test(test_head_cues SOURCES test_head_cues.cpp
  LIBS bikedyn_runtime bikedyn_model_motorcycle)
# ... and in the loop, without allocating (interposes the allocation functions: left out of the
# sanitizer build, scripts/sanitize.sh).
bikedyn_test(test_head_cues_allocations SOURCES test_head_cues_allocations.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  LIBS bikedyn_runtime bikedyn_model_motorcycle)
# The motorcycle with a leaning rider (make_motorcycle_rider): the split of the rear frame
# exact at zero lean, the stiff-rider limit, the lean torque's work, energy while coasting.
bikedyn_test(test_motorcycle_rider SOURCES test_motorcycle_rider.cpp
  LIBS bikedyn_runtime bikedyn_model_motorcycle bikedyn_model_motorcycle_rider)
