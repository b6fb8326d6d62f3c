# The geometry plugin: exact signed distances against hand-computed values, meshes, parameters.
stuntman_add_test(NAME geometry_test SOURCES signed_distance_test.cpp
  LIBS stuntman_core stuntman_signed_distance LABELS geometry)
add_dependencies(geometry_test stuntman_geometry)
