# The throw verb in real scenes: aim under gravity, momentum handed over across two simulators.
stuntman_add_test(NAME ball_test SOURCES ball_launcher_test.cpp LIBS stuntman_core LABELS ball)
foreach(plugin stuntman_ball stuntman_collision stuntman_contact stuntman_geometry stuntman_featherstone_simulator
        stuntman_articulated)
  if(TARGET ${plugin})
    add_dependencies(ball_test ${plugin})
  endif()
endforeach()
