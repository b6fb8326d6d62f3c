# The prone-to-kneel controller (§4.2.6 of The Virtual Stuntman, 2D model): a pose controller with
# its feedback (blends, the arms' push, the knees' one-sided PD, the torso law) in code; P, E, O,
# poses and parameters in assets/controllers/robot/prone_to_kneel.yaml.
stuntman_add_plugin(stuntman_controller_prone_to_kneel SOURCES prone_to_kneel_controller.cpp LIBS stuntman_biped)
