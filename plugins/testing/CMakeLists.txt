# Small real plugins that the core's tests load: a 1-DOF point mass, an RK4 simulator for it,
# a spring, and an actuator that records the order of the world's hooks.
stuntman_add_plugin(stuntman_testing SOURCES testing_plugin.cpp
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/test_plugins NO_INSTALL)
