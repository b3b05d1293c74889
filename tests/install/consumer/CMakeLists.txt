# A separate small project that uses an installed wheelset through find_package.
cmake_minimum_required(VERSION 3.25)
project(wheelset_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(wheelset 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE wheelset::core)
