# A program that uses an installed refsplat:
#   cmake -S examples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build consumer-build && consumer-build/consumer out.png
cmake_minimum_required(VERSION 3.22)
project(refsplat_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(refsplat 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE refsplat::refsplat)
add_executable(consumer_static main.cpp)
target_link_libraries(consumer_static PRIVATE refsplat::refsplat_static)
