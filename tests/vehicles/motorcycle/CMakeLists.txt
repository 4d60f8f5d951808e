# The motorcycle (generator/models/bicycle.cpp, make_motorcycle): the tyred bicycle term for
# term with its defaults, and the work of each term it adds (issue 12, point 1).
bikedyn_test(test_motorcycle SOURCES test_motorcycle.cpp
  LIBS bikedyn_runtime bikedyn_model_motorcycle bikedyn_model_bicycle_relax)
# Straight running (issue 12, point 3): weave, wobble and capsize followed in speed, their
# stability crossings, and the rho = 0 motorcycle against the tyred bicycle.
bikedyn_test(test_motorcycle_modes SOURCES test_motorcycle_modes.cpp
  LIBS bikedyn_runtime bikedyn_model_motorcycle bikedyn_model_bicycle_relax)
