# The articulated character System: a model file (YAML or URDF) and its starting state.
stuntman_add_plugin(stuntman_articulated SOURCES articulated_system.cpp)
