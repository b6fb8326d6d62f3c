# Thrown balls: the `ball_launcher` actuator plugin and its `throw` verb.
stuntman_add_plugin(stuntman_ball SOURCES ball_launcher.cpp LIBS stuntman_body_reference)
