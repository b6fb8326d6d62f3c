# The sit-to-crouch controller (§4.2.3 of The Virtual Stuntman): a one-pose controller whose pose,
# P, E and O are in assets/controllers/robot/sit_to_crouch.yaml.
stuntman_add_plugin(stuntman_controller_sit_to_crouch SOURCES sit_to_crouch_controller.cpp LIBS stuntman_biped)
