# Tests of the actuators, one folder per actuator; a folder joins once it has a CMakeLists.txt.
stuntman_add_subdirectories()
