# External pushes: body names on the command line (shared with the ball launcher) and the `push`
# actuator plugin with its console verb.
add_library(stuntman_body_reference STATIC body_reference.cpp)
target_include_directories(stuntman_body_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stuntman_body_reference PUBLIC Stuntman::core)
stuntman_target_warnings(stuntman_body_reference)

stuntman_add_plugin(stuntman_push SOURCES push.cpp LIBS stuntman_body_reference)
