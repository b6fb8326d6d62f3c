cmake_minimum_required(VERSION 3.25)
project(Stuntman VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(STUNTMAN_WERROR "Treat warnings as errors" OFF)
option(STUNTMAN_SANITIZE "Build with ASan + UBSan" OFF)
option(STUNTMAN_BUILD_TESTS "Build the tests" ON)
option(STUNTMAN_BUILD_BENCHMARKS "Build the benchmark apps" ON)
option(STUNTMAN_BUILD_VIEWER "Build the renderer and the viewer (OpenGL)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
# Installed executables and plugins find the core library in the prefix.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(StuntmanWarnings)
include(StuntmanSanitizers)
include(StuntmanPlugin)
include(StuntmanSubdirectories)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# Where built plugins land, so the loader finds them in the build tree.
set(STUNTMAN_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/plugins)
set(STUNTMAN_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/stuntman/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

if(STUNTMAN_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  include(StuntmanTesting)
endif()

add_subdirectory(core)
add_subdirectory(simulators)
add_subdirectory(systems)
add_subdirectory(actuators)
add_subdirectory(plugins)
add_subdirectory(apps)
if(STUNTMAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Install the SDK's CMake package.
include(CMakePackageConfigHelpers)
file(STRINGS core/include/stuntman/plugin_abi.h _abi REGEX "define STUNTMAN_PLUGIN_API_VERSION")
string(REGEX MATCH "[0-9]+" STUNTMAN_PLUGIN_API_VERSION "${_abi}")
set(_cfgdir ${CMAKE_INSTALL_LIBDIR}/cmake/Stuntman)
install(EXPORT StuntmanTargets NAMESPACE Stuntman:: DESTINATION ${_cfgdir})
configure_package_config_file(cmake/StuntmanConfig.cmake.in ${CMAKE_BINARY_DIR}/StuntmanConfig.cmake
  INSTALL_DESTINATION ${_cfgdir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/StuntmanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/StuntmanConfig.cmake ${CMAKE_BINARY_DIR}/StuntmanConfigVersion.cmake
  cmake/StuntmanPlugin.cmake DESTINATION ${_cfgdir})
