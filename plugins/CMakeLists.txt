# Geometry plugins, the plugins tests load, the deliberately broken ones, and (built out of tree
# by a test, not here) the example a third party would write.
add_subdirectory(testing)
add_subdirectory(broken)
add_subdirectory(geometry)
