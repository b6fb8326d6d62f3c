# Tests mirror the source tree; each folder registers its own executables.
foreach(dir core simulators/featherstone systems actuators plugins apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
