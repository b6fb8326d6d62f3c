stuntman_add_plugin(stuntman_featherstone_simulator SOURCES featherstone_simulator.cpp LIBS stuntman_featherstone)
target_compile_options(stuntman_featherstone_simulator PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
