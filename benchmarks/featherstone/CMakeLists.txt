# bench_dynamics: our dynamics against DART and Bullet in the same run (see README.md).
# Built from simulators/featherstone/CMakeLists.txt while the top level has no benchmarks/ entry.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "bench_dynamics: Google Benchmark not found, skipped")
  return()
endif()

add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE stuntman_featherstone benchmark::benchmark)
target_compile_options(bench_dynamics PRIVATE -O3)
stuntman_target_warnings(bench_dynamics)

# Peers are optional: each is found or skipped with a message.
find_package(DART CONFIG QUIET)
if(DART_FOUND AND TARGET dart)
  message(STATUS "bench_dynamics: DART ${DART_VERSION} found, timed as a peer")
  target_sources(bench_dynamics PRIVATE peer_dart.cpp)
  target_link_libraries(bench_dynamics PRIVATE dart)
  target_compile_definitions(bench_dynamics PRIVATE STUNTMAN_BENCH_DART)
else()
  message(STATUS "bench_dynamics: DART not found, peer skipped")
endif()

# Bullet in double precision (Debian ships both; BulletConfig-float64.cmake names the libraries).
find_package(Bullet CONFIG QUIET)
if(Bullet_FOUND AND EXISTS ${Bullet_DIR}/BulletConfig-float64.cmake)
  include(${Bullet_DIR}/BulletConfig-float64.cmake)
  message(STATUS "bench_dynamics: Bullet ${BULLET_VERSION_STRING} (double) found, timed as a peer")
  target_sources(bench_dynamics PRIVATE peer_bullet.cpp)
  target_include_directories(bench_dynamics SYSTEM PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
  foreach(lib BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
    find_library(STUNTMAN_BENCH_${lib} NAMES ${lib} HINTS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS})
    target_link_libraries(bench_dynamics PRIVATE ${STUNTMAN_BENCH_${lib}})
  endforeach()
  target_compile_definitions(bench_dynamics PRIVATE STUNTMAN_BENCH_BULLET BT_USE_DOUBLE_PRECISION)
else()
  message(STATUS "bench_dynamics: Bullet not found, peer skipped")
endif()
