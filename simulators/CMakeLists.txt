add_subdirectory(featherstone)
# The Simulator plugin around the library.
add_subdirectory(featherstone/plugin ${CMAKE_CURRENT_BINARY_DIR}/featherstone_plugin)
