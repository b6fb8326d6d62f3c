# Core tests: parameters, commands, the plugin loader (with real .so files), scenes, world order.
stuntman_add_test(NAME core_test
  SOURCES params_test.cpp command_test.cpp plugin_loader_test.cpp scene_test.cpp world_test.cpp
  LIBS stuntman_core LABELS core)
# The tests load real plugins: build them first.
add_dependencies(core_test stuntman_testing broken_api_version broken_no_entry_symbol broken_create_throws
  broken_create_null broken_struct_size broken_duplicate_type broken_unresolved_dependency broken_not_a_library)
target_compile_definitions(core_test PRIVATE STUNTMAN_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")

# --- model io tests ---
# Model files: YAML parsing and validation errors, the two characters, URDF round trip.
stuntman_add_test(NAME model_io_test SOURCES model_io_test.cpp model_description_test.cpp
  LIBS stuntman_core LABELS model)

# Our URDF export read by ROS's urdfdom (Debian liburdfdom-dev, installed by scripts/deps.sh), an
# independent parser. Only this test uses urdfdom; it is required, so the check cannot vanish.
find_package(urdfdom REQUIRED)
stuntman_add_test(NAME model_io_urdfdom_test SOURCES model_io_urdfdom_test.cpp
  LIBS stuntman_core urdfdom::urdfdom_model LABELS model)

# --- sensors tests ---
# Support polygon geometry; sensors of both characters in standing, lying, seated poses.
stuntman_add_test(NAME sensors_test SOURCES sensors_test.cpp support_polygon_test.cpp LIBS stuntman_core LABELS core)

# --- controller tests ---
# The controller SDK: conditions as data (P, E, O), the controller interface file and output
# channels, pose state machines, Perlin gaze noise.
stuntman_add_test(NAME controller_test SOURCES controller_test.cpp conditions_test.cpp pose_controller_test.cpp param_table_test.cpp trace_test.cpp
  LIBS stuntman_core LABELS controller)
