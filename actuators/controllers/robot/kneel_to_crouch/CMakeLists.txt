# The kneel-to-crouch controller (§4.2.7 of The Virtual Stuntman, 2D model): phases hold, step,
# shift, gather, settle in code (legIk of sagittal_biped.hpp); P, E, O and params in
# assets/controllers/robot/kneel_to_crouch.yaml.
stuntman_add_plugin(stuntman_controller_kneel_to_crouch SOURCES kneel_to_crouch_controller.cpp LIBS stuntman_biped)
