# The out-of-tree example: install Stuntman to a temporary prefix, build the example against it,
# and load its .so into a scene.
add_test(NAME out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND} -E env bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_test.sh
    ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_plugins)
set_tests_properties(out_of_tree_plugin PROPERTIES LABELS "core;sdk" TIMEOUT 600)
add_subdirectory(geometry)
