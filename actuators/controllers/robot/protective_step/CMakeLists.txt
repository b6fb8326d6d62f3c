# The `protective_step` controller of the robot (The Virtual Stuntman); interface file assets/controllers/robot/protective_step.yaml.
stuntman_add_plugin(stuntman_controller_protective_step SOURCES protective_step_controller.cpp LIBS stuntman_biped)
