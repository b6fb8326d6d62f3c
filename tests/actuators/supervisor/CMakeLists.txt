# The supervisor: bids, failures, the immediate-failure guard, the default controller, goals, the
# timeline JSON (with the small controllers of test_controllers.cpp on a point mass), and the
# balance demo scene (the robot on the ground for 10 s).
stuntman_add_plugin(stuntman_test_controllers SOURCES test_controllers.cpp
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/test_controllers NO_INSTALL)
stuntman_add_test(NAME supervisor_test SOURCES supervisor_test.cpp balance_demo_test.cpp
  LIBS stuntman_core LABELS supervisor)
add_dependencies(supervisor_test stuntman_test_controllers stuntman_testing stuntman_supervisor
  stuntman_controller_default stuntman_controller_balance stuntman_controller_pose)
foreach(dep stuntman_articulated stuntman_featherstone_simulator stuntman_contact stuntman_push stuntman_geometry)
  if(TARGET ${dep})
    add_dependencies(supervisor_test ${dep})
  endif()
endforeach()
target_compile_definitions(supervisor_test PRIVATE
  STUNTMAN_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins"
  STUNTMAN_TEST_CONTROLLER_DIR="${CMAKE_BINARY_DIR}/test_controllers")

# The done-criterion scene, headless through the command-line runner: its log must show the bids
# and the transitions to the balance controller.
if(TARGET stuntman)
  add_test(NAME balance_demo_run COMMAND stuntman run ${PROJECT_SOURCE_DIR}/assets/scenes/balance_demo.yaml)
  set_tests_properties(balance_demo_run PROPERTIES LABELS "supervisor;scene"
    PASS_REGULAR_EXPRESSION "transition +supervisor +default -> balance" FAIL_REGULAR_EXPRESSION "[0-9] +error +|diverged")
endif()
