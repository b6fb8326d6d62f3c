# stuntman-geometry: the static shapes of the environment (plane, box, stairs, slope), each with an
# exact signed distance for the contact actuators and a triangle mesh for drawing.
add_library(stuntman_signed_distance STATIC signed_distance.cpp)
target_include_directories(stuntman_signed_distance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stuntman_signed_distance PUBLIC Stuntman::core)
stuntman_target_warnings(stuntman_signed_distance)

stuntman_add_plugin(stuntman_geometry SOURCES geometry_plugin.cpp plane.cpp box.cpp stairs.cpp slope.cpp
  LIBS stuntman_signed_distance)
# The signed distances are sampled for every contact source at every integrator stage: optimised
# like the step code.
target_compile_options(stuntman_signed_distance PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
target_compile_options(stuntman_geometry PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
