# bench_dynamics: our dynamics against DART, Bullet and (opt-in) Pinocchio and MuJoCo in the same
# run (see README.md).
# Built from simulators/featherstone/CMakeLists.txt while the top level has no benchmarks/ entry.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "bench_dynamics: Google Benchmark not found, skipped")
  return()
endif()

# Our contact law and ModelDescription's helpers are compiled in from their sources (they need
# only the core's headers), so that the benchmark does not pull in the core library.
add_executable(bench_dynamics bench_dynamics.cpp ${PROJECT_SOURCE_DIR}/actuators/contact/penalty_contact.cpp
  ${PROJECT_SOURCE_DIR}/core/src/model_description.cpp)
target_include_directories(bench_dynamics PRIVATE ${PROJECT_SOURCE_DIR}/actuators/contact)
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

# Pinocchio (opt-in, benchmarks only): point STUNTMAN_PINOCCHIO_PREFIX at the `pin` wheel's
# cmeel.prefix (include/ holds Pinocchio and Boost). Used header-only in one translation unit,
# compiled alone at -O3 -march=native (see peer_pinocchio.cpp); Eigen is the system's.
set(STUNTMAN_PINOCCHIO_PREFIX "" CACHE PATH "Pinocchio prefix (site-packages/cmeel.prefix) to time as a peer")
if(STUNTMAN_PINOCCHIO_PREFIX AND EXISTS ${STUNTMAN_PINOCCHIO_PREFIX}/include/pinocchio/algorithm/aba.hpp)
  file(STRINGS ${STUNTMAN_PINOCCHIO_PREFIX}/include/pinocchio/config.hpp _pin REGEX "define PINOCCHIO_VERSION \"")
  string(REGEX MATCH "[0-9.]+" _pin "${_pin}")
  message(STATUS "bench_dynamics: Pinocchio ${_pin} found in ${STUNTMAN_PINOCCHIO_PREFIX}, timed as a peer")
  add_library(bench_peer_pinocchio OBJECT peer_pinocchio.cpp)
  target_link_libraries(bench_peer_pinocchio PRIVATE benchmark::benchmark Eigen3::Eigen)
  target_include_directories(bench_peer_pinocchio PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
  target_include_directories(bench_peer_pinocchio SYSTEM PRIVATE ${STUNTMAN_PINOCCHIO_PREFIX}/include)
  target_compile_options(bench_peer_pinocchio PRIVATE -O3 -march=native)
  target_compile_definitions(bench_peer_pinocchio PRIVATE NDEBUG EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1
    BOOST_MPL_LIMIT_LIST_SIZE=30 BOOST_MPL_LIMIT_VECTOR_SIZE=30 BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS
    BOOST_FUSION_INVOKE_MAX_ARITY=12)
  target_sources(bench_dynamics PRIVATE $<TARGET_OBJECTS:bench_peer_pinocchio>)
  target_compile_definitions(bench_dynamics PRIVATE STUNTMAN_BENCH_PINOCCHIO)
elseif(STUNTMAN_PINOCCHIO_PREFIX)
  message(STATUS "bench_dynamics: no Pinocchio under STUNTMAN_PINOCCHIO_PREFIX=${STUNTMAN_PINOCCHIO_PREFIX}, peer skipped")
else()
  message(STATUS "bench_dynamics: Pinocchio not asked for (-DSTUNTMAN_PINOCCHIO_PREFIX=...), peer skipped")
endif()

# MuJoCo (opt-in, benchmarks only): point STUNTMAN_MUJOCO_DIR at the `mujoco` wheel's package
# directory (site-packages/mujoco: include/ and libmujoco.so.*).
set(STUNTMAN_MUJOCO_DIR "" CACHE PATH "MuJoCo directory (site-packages/mujoco) to time as a peer")
if(STUNTMAN_MUJOCO_DIR)
  file(GLOB _mj_lib ${STUNTMAN_MUJOCO_DIR}/libmujoco.so*)
endif()
if(STUNTMAN_MUJOCO_DIR AND _mj_lib AND EXISTS ${STUNTMAN_MUJOCO_DIR}/include/mujoco/mujoco.h)
  list(GET _mj_lib 0 _mj_lib)
  message(STATUS "bench_dynamics: MuJoCo ${_mj_lib} found, timed as a peer")
  target_sources(bench_dynamics PRIVATE peer_mujoco.cpp)
  target_include_directories(bench_dynamics SYSTEM PRIVATE ${STUNTMAN_MUJOCO_DIR}/include)
  target_link_libraries(bench_dynamics PRIVATE ${_mj_lib})
  set_property(TARGET bench_dynamics APPEND PROPERTY BUILD_RPATH ${STUNTMAN_MUJOCO_DIR})
  target_compile_definitions(bench_dynamics PRIVATE STUNTMAN_BENCH_MUJOCO)
elseif(STUNTMAN_MUJOCO_DIR)
  message(STATUS "bench_dynamics: no MuJoCo under STUNTMAN_MUJOCO_DIR=${STUNTMAN_MUJOCO_DIR}, peer skipped")
else()
  message(STATUS "bench_dynamics: MuJoCo not asked for (-DSTUNTMAN_MUJOCO_DIR=...), peer skipped")
endif()
