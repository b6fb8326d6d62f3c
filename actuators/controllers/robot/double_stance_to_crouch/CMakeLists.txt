# The `double_stance_to_crouch` controller of the robot (The Virtual Stuntman); interface file assets/controllers/robot/double_stance_to_crouch.yaml.
stuntman_add_plugin(stuntman_controller_double_stance_to_crouch SOURCES double_stance_to_crouch_controller.cpp LIBS stuntman_biped)
