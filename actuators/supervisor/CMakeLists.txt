# The supervisor actuator: bids, transitions, PD servos and joint limits for one character's
# controllers (The Virtual Stuntman, §2). Controllers live in actuators/controllers/.
stuntman_add_plugin(stuntman_supervisor SOURCES supervisor.cpp LIBS stuntman_pd_servo stuntman_exponential_spring)
