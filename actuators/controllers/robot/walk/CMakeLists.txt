# The `walk` controller of the robot (The Virtual Stuntman); interface file assets/controllers/robot/walk.yaml.
stuntman_add_plugin(stuntman_controller_walk SOURCES walk_controller.cpp LIBS stuntman_biped)
