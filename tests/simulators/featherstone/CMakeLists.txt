# Tests of stuntman_featherstone, one file per source file, tag [featherstone].
find_package(Threads REQUIRED)
stuntman_add_test(NAME featherstone_test
  SOURCES
    aba_test.cpp
    allocation_test.cpp
    build_model_test.cpp
    configuration_test.cpp
    crba_test.cpp
    integrators_test.cpp
    kinematics_test.cpp
    planar_aba_test.cpp
    planar_dynamics_test.cpp
    rnea_test.cpp
    sincos_test.cpp
    spatial_dynamics_test.cpp
    spatial_test.cpp
    state_test.cpp
    whole_body_test.cpp
  LIBS stuntman_featherstone Threads::Threads
  LABELS featherstone)
