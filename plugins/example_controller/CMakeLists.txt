# An example third-party plugin, built out of tree against an installed Stuntman SDK:
#   cmake -S plugins/example_controller -B build-example -DCMAKE_PREFIX_PATH=<stuntman prefix>
#   cmake --build build-example
#   STUNTMAN_PLUGIN_PATH=build-example stuntman run my_scene.yaml
cmake_minimum_required(VERSION 3.25)
project(StuntmanExampleController LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Stuntman REQUIRED)
stuntman_add_plugin(example_pose_hold SOURCES pose_hold.cpp)
