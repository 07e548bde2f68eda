# A project outside ndrender that uses its installed library the way another project would:
# find_package(ndrender CONFIG REQUIRED), then one layer's target (tests/install/install_test.sh).
cmake_minimum_required(VERSION 3.20)
project(ndrender_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ndrender 0.1 CONFIG REQUIRED)
add_executable(half_turn_power half_turn_power.cpp)
target_link_libraries(half_turn_power PRIVATE ndrender::math)
