cmake_minimum_required(VERSION 3.25)
project(flock2_consumer LANGUAGES CXX)
# No C++ standard set here on purpose: flock2::flock2 carries its C++20 requirement.
find_package(flock2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE flock2::flock2)
