cmake_minimum_required(VERSION 3.22)
project(refsplat VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REFSPLAT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(REFSPLAT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(REFSPLAT_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
option(REFSPLAT_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(REFSPLAT_FUZZ "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)

# Determinism: no FMA contraction, no fast-math, on every target (DESIGN.md).
set(REFSPLAT_FP_FLAGS -ffp-contract=off -fno-fast-math)
add_compile_options(-Wall -Wextra -Wpedantic ${REFSPLAT_FP_FLAGS})
if(REFSPLAT_NATIVE)
  add_compile_options(-march=native)
endif()
if(REFSPLAT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(REFSPLAT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(TBB REQUIRED)
find_package(glm REQUIRED)
# Debian 12's OpenImageIO CMake package names /usr/include/opencv4 among its
# include directories, which exists only with OpenCV installed; its pkg-config
# file is correct, so use that.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
find_package(ZLIB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)

add_library(refsplat
  src/raster/state.cpp
  src/raster/texture.cpp
  src/raster/framebuffer.cpp
  src/raster/drawlist.cpp
  src/raster/setup.cpp
  src/raster/line_coverage.cpp
  src/raster/triangle_raster.cpp
  src/raster/texture_taps.cpp
  src/raster/fast_triangle.cpp
  src/raster/fast_triangle_avx2.cpp
  src/raster/smooth_line_avx2.cpp
  src/raster/line_raster.cpp
  src/raster/renderer.cpp
  src/volume/grid.cpp
  src/volume/vertical.cpp
  src/util/bulk_allocator.cpp
  src/volume/field.cpp
  src/volume/derived.cpp
  src/volume/procedural.cpp
  src/volume/octree.cpp
  src/volume/selection.cpp
  src/volume/camera.cpp
  src/volume/traversal.cpp
  src/volume/colormap.cpp
  src/splat/kernels.cpp
  src/splat/footprint_texture.cpp
  src/splat/scene.cpp
  src/splat/scalar_splats.cpp
  src/splat/line_bundles.cpp
  src/splat/vector_icons.cpp
  src/splat/textured_splats.cpp
  src/splat/opaque.cpp
  src/splat/frame.cpp
  src/io/scene_file.cpp
  src/io/atomic_file.cpp
  src/io/drawlist_file.cpp
  src/io/image_io.cpp
  src/io/image_hash.cpp
  src/io/contact_sheet.cpp
  src/io/animation.cpp
  src/io/image_compare.cpp
  src/io/volume_file.cpp
  src/io/vtk_legacy.cpp
  src/io/nrrd.cpp
  src/io/raw_json.cpp
  src/io/netcdf.cpp
)
target_include_directories(refsplat PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(refsplat PUBLIC TBB::tbb glm::glm PRIVATE PkgConfig::OIIO PkgConfig::NETCDF ZLIB::ZLIB fmt::fmt nlohmann_json::nlohmann_json)

# The built-in demo scene is shared by the command line and the tests.
add_library(refsplat_demo STATIC tools/demo_scene.cpp)
target_link_libraries(refsplat_demo PUBLIC refsplat)
target_include_directories(refsplat_demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)

add_executable(refsplat_cli tools/refsplat.cpp tools/gallery.cpp)
set_target_properties(refsplat_cli PROPERTIES OUTPUT_NAME refsplat)
target_link_libraries(refsplat_cli PRIVATE refsplat refsplat_demo CLI11::CLI11 fmt::fmt)

# The GL replayer (GPU validation): on where EGL and desktop GL exist; OSMesa,
# the fallback context, is loaded at run time.
find_package(OpenGL COMPONENTS OpenGL EGL)
option(REFSPLAT_GL "Build refsplat-gl, the OpenGL replayer of DrawLists" ${OpenGL_EGL_FOUND})
if(REFSPLAT_GL)
  add_library(refsplat_glreplay STATIC tools/gl/gl_context.cpp tools/gl/gl_replay.cpp)
  target_include_directories(refsplat_glreplay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools/gl)
  target_link_libraries(refsplat_glreplay PUBLIC refsplat OpenGL::GL OpenGL::EGL ${CMAKE_DL_LIBS})
  add_executable(refsplat_gl tools/gl/refsplat_gl.cpp)
  set_target_properties(refsplat_gl PROPERTIES OUTPUT_NAME refsplat-gl)
  target_link_libraries(refsplat_gl PRIVATE refsplat_glreplay CLI11::CLI11 fmt::fmt)
endif()

if(REFSPLAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(REFSPLAT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(REFSPLAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
