# The stand-to-sit controller (§4.2.3 of The Virtual Stuntman): a pose controller whose states,
# P, E and O are in assets/controllers/robot/stand_to_sit.yaml.
stuntman_add_plugin(stuntman_controller_stand_to_sit SOURCES stand_to_sit_controller.cpp)
