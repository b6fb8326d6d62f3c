# The core: plugin ABI and loader, base classes, world and stepping, scenes, commands, models.
# No OpenGL here. A shared library, so that the core and every plugin share one registry.
file(GLOB STUNTMAN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stuntman_core SHARED ${STUNTMAN_CORE_SOURCES})
add_library(Stuntman::core ALIAS stuntman_core)
target_include_directories(stuntman_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stuntman_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(stuntman_core PRIVATE
  STUNTMAN_PLUGIN_BUILD_DIR="${STUNTMAN_PLUGIN_BUILD_DIR}"
  STUNTMAN_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${STUNTMAN_PLUGIN_INSTALL_DIR}")
set_target_properties(stuntman_core PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
  EXPORT_NAME core)
stuntman_target_warnings(stuntman_core)

# --- model io (urdf) ---
# URDF import/export in core/src/model_io.cpp uses tinyxml2 (Debian libtinyxml2-dev).
find_package(tinyxml2 CONFIG REQUIRED)
target_link_libraries(stuntman_core PRIVATE tinyxml2::tinyxml2)

# The SDK: headers, the core library and its CMake package (find_package(Stuntman)).
install(TARGETS stuntman_core EXPORT StuntmanTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/stuntman DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
