# Joint limits: the exponential-spring law as a library (reused by the supervisor) and the
# `joint_limits` actuator plugin.
add_library(stuntman_exponential_spring STATIC exponential_spring.cpp)
target_include_directories(stuntman_exponential_spring PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stuntman_exponential_spring PUBLIC stuntman_core)
stuntman_target_warnings(stuntman_exponential_spring)

stuntman_add_plugin(stuntman_joint_limits SOURCES joint_limits.cpp LIBS stuntman_exponential_spring)
