# Penalty contact: the force laws and the contact sources, then ground_contact in real scenes
# (the featherstone simulator and the articulated system, loaded as plugins).
stuntman_add_test(NAME contact_test SOURCES penalty_contact_test.cpp ground_contact_test.cpp
  LIBS stuntman_core stuntman_penalty_contact LABELS contact)
add_dependencies(contact_test stuntman_contact stuntman_geometry)
foreach(plugin stuntman_featherstone_simulator stuntman_articulated)
  if(TARGET ${plugin})
    add_dependencies(contact_test ${plugin})
  endif()
endforeach()
