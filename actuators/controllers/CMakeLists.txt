# Controllers: one plugin library per motor skill (stuntman::Controller, controller.hpp), created by
# the supervisor by type name. Their interface files (P, E, O, bids, poses) are in
# assets/controllers/.
stuntman_add_plugin(stuntman_controller_default SOURCES default/default_controller.cpp)
stuntman_add_plugin(stuntman_controller_balance SOURCES balance/balance_controller.cpp)
stuntman_add_plugin(stuntman_controller_pose SOURCES pose/pose_controller_plugin.cpp)
# One folder per skill; a folder joins once it has a CMakeLists.txt.
file(GLOB _skill_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS _skill_dirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
