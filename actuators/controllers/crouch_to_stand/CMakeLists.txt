# The `crouch_to_stand` controller of the robot (The Virtual Stuntman); interface file assets/controllers/robot/crouch_to_stand.yaml.
stuntman_add_plugin(stuntman_controller_crouch_to_stand SOURCES crouch_to_stand_controller.cpp LIBS stuntman_biped)
