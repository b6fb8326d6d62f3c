# subdirectories are added as they come
add_subdirectory(pd_servo)
