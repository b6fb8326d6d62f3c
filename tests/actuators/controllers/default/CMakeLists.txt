stuntman_add_test(NAME default_controller_test SOURCES default_controller_test.cpp LIBS stuntman_core LABELS controllers)
target_include_directories(default_controller_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
foreach(plugin stuntman_controller_default stuntman_supervisor stuntman_contact stuntman_geometry
        stuntman_featherstone_simulator stuntman_articulated)
  add_dependencies(default_controller_test ${plugin})
endforeach()
