# The supine-to-kneel controller (§4.2.4 of The Virtual Stuntman, 2D model): a pose controller whose
# poses, transitions, P, E and O are in assets/controllers/robot/supine_to_kneel.yaml, with feedback
# in code (torso law, ankle strategy, sensor values for the transitions).
stuntman_add_plugin(stuntman_controller_supine_to_kneel SOURCES supine_to_kneel_controller.cpp LIBS stuntman_biped)
