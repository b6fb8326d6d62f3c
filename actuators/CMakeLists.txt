# Actuators: PD servos first (others link them), then contact, limits, pushes, props, the
# supervisor and its controllers.
foreach(dir pd_servo contact joint_limits push collision ball supervisor controllers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
