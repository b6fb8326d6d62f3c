# The plunge controller (§4.3.2 of The Virtual Stuntman): a pose controller with code values for
# the user's dive angle; poses, P, E and O in assets/controllers/robot/plunge.yaml.
stuntman_add_plugin(stuntman_controller_plunge SOURCES plunge_controller.cpp)
