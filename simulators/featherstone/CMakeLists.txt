# stuntman_featherstone: articulated-body dynamics (Featherstone, RBDA 2008) on Eigen.
# Depends on the core's headers only (model_description.hpp, error.hpp), not on its library, so
# that it builds and tests on its own.
add_library(stuntman_featherstone STATIC
  src/aba.cpp
  src/build_model.cpp
  src/configuration.cpp
  src/crba.cpp
  src/integrators.cpp
  src/kinematics.cpp
  src/model.cpp
  src/planar_aba.cpp
  src/planar_dynamics.cpp
  src/rnea.cpp
  src/spatial_dynamics.cpp
  src/state.cpp
  src/test_trees.cpp
  src/whole_body.cpp)
add_library(Stuntman::featherstone ALIAS stuntman_featherstone)
target_include_directories(stuntman_featherstone PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>)
target_link_libraries(stuntman_featherstone PUBLIC Eigen3::Eigen)
# The step code is the hot path: optimise it fully even in RelWithDebInfo, and keep it
# allocation-free and exception-free (checked by the tests).
target_compile_options(stuntman_featherstone PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
# Opt-in: AVX2 + FMA for our translation units only (~30% fewer instructions in ABA). Eigen is
# told to keep 16-byte alignment and plain malloc, what SSE2 consumers of our headers assume, so
# that object layouts and heap blocks agree across the boundary. Off by default: it needs an AVX2
# CPU, mixes instruction sets in Eigen's inline code, and Eigen 3.4's AVX cross product reads 8
# bytes past a Vector3 (-Warray-bounds). Never with the sanitizers (ASan changes Eigen's malloc).
option(STUNTMAN_FEATHERSTONE_AVX2 "Build stuntman_featherstone with -mavx2 -mfma" OFF)
if(STUNTMAN_FEATHERSTONE_AVX2 AND NOT STUNTMAN_SANITIZE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(stuntman_featherstone PRIVATE -mavx2 -mfma -Wno-array-bounds)
  target_compile_definitions(stuntman_featherstone PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
stuntman_target_warnings(stuntman_featherstone)

if(STUNTMAN_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/featherstone/CMakeLists.txt
   AND NOT TARGET bench_dynamics)
  add_subdirectory(${PROJECT_SOURCE_DIR}/benchmarks/featherstone ${CMAKE_BINARY_DIR}/benchmarks/featherstone)
endif()
set_source_files_properties(src/planar_dynamics.cpp PROPERTIES COMPILE_OPTIONS "-fno-tree-slp-vectorize")
