# The `fall` controller of the robot (The Virtual Stuntman); interface file assets/controllers/robot/fall.yaml.
stuntman_add_plugin(stuntman_controller_fall SOURCES fall_controller.cpp LIBS stuntman_biped)
