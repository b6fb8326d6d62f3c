# Penalty contact: the force laws (shared with actuators/collision), the contact sources of a
# model, and the `ground_contact` actuator plugin.
add_library(stuntman_penalty_contact STATIC penalty_contact.cpp contact_sources.cpp)
target_include_directories(stuntman_penalty_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stuntman_penalty_contact PUBLIC Stuntman::core)
target_compile_options(stuntman_penalty_contact PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
stuntman_target_warnings(stuntman_penalty_contact)

stuntman_add_plugin(stuntman_contact SOURCES ground_contact.cpp LIBS stuntman_penalty_contact)
# Evaluated for every contact source at every integrator stage: optimised like the step code.
target_compile_options(stuntman_contact PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
