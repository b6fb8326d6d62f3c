# The collision actuator in real scenes (featherstone, articulated props, a test chain).
stuntman_add_test(NAME collision_test SOURCES collision_test.cpp
  LIBS stuntman_core stuntman_signed_distance LABELS collision)
foreach(plugin stuntman_collision stuntman_contact stuntman_push stuntman_geometry stuntman_featherstone_simulator
        stuntman_articulated)
  if(TARGET ${plugin})
    add_dependencies(collision_test ${plugin})
  endif()
endforeach()
