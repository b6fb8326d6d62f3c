# PD servos on joint torques: the muscles of every controller.
add_library(stuntman_pd_servo STATIC pd_servo.cpp)
target_include_directories(stuntman_pd_servo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stuntman_pd_servo PUBLIC stuntman_core)
stuntman_target_warnings(stuntman_pd_servo)
stuntman_add_plugin(stuntman_pd_hold SOURCES pd_hold.cpp LIBS stuntman_pd_servo)
