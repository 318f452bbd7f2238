# The architecture check's driver, a project of its own so that it builds
# with only the core's dependencies (TBB, glm, pcg): natively, and for
# aarch64 with cmake/aarch64-linux-gnu.cmake (tests/arch_test.sh).
cmake_minimum_required(VERSION 3.22)
project(refsplat_arch LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
get_filename_component(root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
# The project's own flags (DESIGN.md: no contraction, no fast math).
add_compile_options(-ffp-contract=off -fno-fast-math)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
set(REFSPLAT_DRAWLIST_VERSION 1)
set(PROJECT_VERSION 0.0.0)
set(PROJECT_VERSION_MAJOR 0)
set(PROJECT_VERSION_MINOR 0)
set(PROJECT_VERSION_PATCH 0)
configure_file(${root}/src/util/version.h.in ${CMAKE_BINARY_DIR}/generated/util/version.h @ONLY)
file(GLOB core CONFIGURE_DEPENDS ${root}/src/util/*.cpp ${root}/src/raster/*.cpp ${root}/src/volume/*.cpp
     ${root}/src/scene/*.cpp ${root}/src/splat/*.cpp)
add_executable(arch_hashes arch_hashes.cpp ${core} ${root}/src/demo/demo_drawlist.cpp ${root}/src/io/image_hash.cpp
               ${root}/tests/random_drawlist.cpp ${root}/src/conformance/suite_gl_cases.cpp)
target_include_directories(arch_hashes PRIVATE ${root}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(arch_hashes PRIVATE TBB::tbb glm::glm)
