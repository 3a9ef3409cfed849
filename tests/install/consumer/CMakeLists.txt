# A program that links an installed toyrun, as an embedding project would: find_package(toyrun)
# and toyrun::core. tests/install/run.cmake installs the build into a folder and builds this
# against it.
cmake_minimum_required(VERSION 3.22)
project(toyrun_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(toyrun 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE toyrun::core)
