# The headless renderer's frame time beside the simulation's cost per frame (not a test: run it).
add_executable(stuntman_render_benchmark render_benchmark.cpp)
target_link_libraries(stuntman_render_benchmark PRIVATE stuntman_render)
target_compile_definitions(stuntman_render_benchmark PRIVATE STUNTMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
stuntman_target_warnings(stuntman_render_benchmark)
