# The command-line app: run, check, plugins, model, dynamics, sweep (and view, with the viewer).
add_executable(stuntman main.cpp run_command.cpp plugins_command.cpp model_command.cpp dynamics_command.cpp sweep_command.cpp)
target_link_libraries(stuntman PRIVATE stuntman_core stuntman_featherstone)
stuntman_target_warnings(stuntman)
# `stuntman view` and `stuntman run --render/--video/--gltf/--bvh/--csv` (the renderer is OpenGL;
# the core stays GL-free). apps/stuntman is added before those targets, hence the option, not TARGET.
if(STUNTMAN_BUILD_VIEWER)
  target_link_libraries(stuntman PRIVATE stuntman_viewer stuntman_capture)
  target_compile_definitions(stuntman PRIVATE STUNTMAN_WITH_VIEWER)
endif()
install(TARGETS stuntman RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
