# The push verb in real scenes (featherstone, articulated props).
stuntman_add_test(NAME push_test SOURCES push_test.cpp LIBS stuntman_core LABELS push)
foreach(plugin stuntman_push stuntman_featherstone_simulator stuntman_articulated)
  if(TARGET ${plugin})
    add_dependencies(push_test ${plugin})
  endif()
endforeach()
