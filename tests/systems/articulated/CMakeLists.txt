# The articulated System with the real plugins: placement, and both characters standing under PD.
stuntman_add_test(NAME articulated_system_test SOURCES articulated_system_test.cpp LIBS stuntman_core
  LABELS systems)
foreach(plugin stuntman_articulated stuntman_featherstone_simulator stuntman_contact stuntman_geometry stuntman_pd_hold
    stuntman_push)
  add_dependencies(articulated_system_test ${plugin})
endforeach()
