# Scenario tests of the controllers, one folder per controller: each runs a demo scene of
# assets/scenes/ from inside the controller's pre-conditions and checks that it reaches its
# post-conditions in time (controller_scenario.hpp). A folder joins once it has a CMakeLists.txt.
# stuntman_add_controller_scenario(NAME <controller> [PLUGINS more plugin targets])
# One test executable per controller, which needs the plugins its scenes load.
function(stuntman_add_controller_scenario)
  cmake_parse_arguments(S "" "NAME" "PLUGINS" ${ARGN})
  stuntman_add_test(NAME controller_${S_NAME}_test SOURCES ${S_NAME}_test.cpp LIBS stuntman_core LABELS controllers)
  target_include_directories(controller_${S_NAME}_test PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  foreach(plugin stuntman_controller_${S_NAME} stuntman_supervisor stuntman_controller_balance stuntman_controller_default
          stuntman_contact stuntman_geometry stuntman_featherstone_simulator stuntman_articulated ${S_PLUGINS})
    if(TARGET ${plugin})
      add_dependencies(controller_${S_NAME}_test ${plugin})
    endif()
  endforeach()
endfunction()

stuntman_add_subdirectories()
