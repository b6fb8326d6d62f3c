# The command-line app: run, check, plugins, model, dynamics (and view, with the viewer).
add_executable(stuntman main.cpp run_command.cpp plugins_command.cpp model_command.cpp dynamics_command.cpp)
target_link_libraries(stuntman PRIVATE stuntman_core stuntman_featherstone)
stuntman_target_warnings(stuntman)
install(TARGETS stuntman RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
