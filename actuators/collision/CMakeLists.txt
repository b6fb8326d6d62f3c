# The `collision` actuator: penalty collisions between systems' shapes, detected with FCL
# (shapes and glTF meshes), answered with the penalty laws of actuators/contact.
find_package(fcl REQUIRED)
stuntman_add_plugin(stuntman_collision SOURCES collision.cpp mesh_loading.cpp
  LIBS stuntman_penalty_contact fcl)
# Runs every step and every integrator stage: optimised like the step code.
target_compile_options(stuntman_collision PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
