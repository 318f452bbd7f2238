cmake_minimum_required(VERSION 3.22)
# The version numbers, in one place: the library's here, the DrawList file
# format's below; src/util/version.h.in carries both into the code, and the
# installed CMake and pkg-config packages carry the first.
project(refsplat VERSION 0.2.0 LANGUAGES CXX)
set(REFSPLAT_DRAWLIST_VERSION 1)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REFSPLAT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(REFSPLAT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(REFSPLAT_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
# Sanitizer builds (scripts/sanitize.sh): "address" is ASan + UBSan, "thread"
# is TSan; any report stops the program (no recovery), so a test fails.
set(REFSPLAT_SANITIZE "" CACHE STRING "Sanitizers: address (ASan + UBSan), thread (TSan) or empty")
option(REFSPLAT_FUZZ "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)

# Determinism: no FMA contraction, no fast-math, on every target (DESIGN.md).
set(REFSPLAT_FP_FLAGS -ffp-contract=off -fno-fast-math)
add_compile_options(-Wall -Wextra -Wpedantic ${REFSPLAT_FP_FLAGS})
if(REFSPLAT_NATIVE)
  add_compile_options(-march=native)
endif()
if(REFSPLAT_FUZZ)
  # The fuzzers share the ASan + UBSan tree: coverage instrumentation on top.
  if(NOT REFSPLAT_SANITIZE STREQUAL "address")
    message(FATAL_ERROR "REFSPLAT_FUZZ needs REFSPLAT_SANITIZE=address (scripts/fuzz.sh configures both)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(REFSPLAT_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
elseif(REFSPLAT_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT REFSPLAT_SANITIZE STREQUAL "" AND NOT REFSPLAT_SANITIZE STREQUAL "OFF")
  message(FATAL_ERROR "REFSPLAT_SANITIZE is '${REFSPLAT_SANITIZE}': say address, thread or nothing")
endif()

find_package(TBB REQUIRED)
find_package(glm REQUIRED)
# Debian 12's OpenImageIO CMake package names /usr/include/opencv4 among its
# include directories, which exists only with OpenCV installed; its pkg-config
# file is correct, so use that.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)

find_package(ZLIB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)

# One library target per module; the links say which module may use which
# (DESIGN.md, docs/architecture.md), and tests/check_layering.sh fails the
# suite on an #include against them:
#   util <- raster, volume <- scene <- splat;  io <- raster, volume, scene;
#   demo <- raster, splat;  tools <- everything.
configure_file(src/util/version.h.in ${CMAKE_BINARY_DIR}/generated/util/version.h @ONLY)
add_library(refsplat_util STATIC src/util/bulk_allocator.cpp src/util/memory_limit.cpp)
target_include_directories(refsplat_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)

add_library(refsplat_raster STATIC
  src/raster/state.cpp
  src/raster/texture.cpp
  src/raster/framebuffer.cpp
  src/raster/drawlist.cpp
  src/raster/setup.cpp
  src/raster/setup_avx2.cpp
  src/raster/setup_triangles_avx512.cpp
  src/raster/setup_lines_avx512.cpp
  src/raster/line_coverage.cpp
  src/raster/triangle_raster.cpp
  src/raster/texture_taps.cpp
  src/raster/noop_fragments.cpp
  src/raster/fast_paths.cpp
  src/raster/fast_triangle.cpp
  src/raster/fast_triangle_avx2.cpp
  src/raster/fast_triangle_avx512.cpp
  src/raster/smooth_line_avx2.cpp
  src/raster/smooth_line_avx512.cpp
  src/raster/aliased_line_avx512.cpp
  src/raster/line_raster.cpp
  src/raster/renderer.cpp
  src/raster/schedule_tiles.cpp
  src/raster/schedule_cells.cpp
)
target_link_libraries(refsplat_raster PUBLIC refsplat_util PRIVATE TBB::tbb)

# Under ASan the two triangle-kernel files compile at -O1: instrumented, each
# took clang 145 s at -O2 and 100 s at -O1, and the kernel-heavy tests ran
# no slower. The rest stays at -O2: the whole tree at -O1 made the ASan job
# no shorter in CI (docs/reliability.md).
if(REFSPLAT_SANITIZE STREQUAL "address")
  set_source_files_properties(src/raster/fast_triangle_avx2.cpp src/raster/fast_triangle_avx512.cpp
                              PROPERTIES COMPILE_OPTIONS -O1)
endif()

add_library(refsplat_volume STATIC
  src/volume/grid.cpp
  src/volume/vertical.cpp
  src/volume/field.cpp
  src/volume/derived.cpp
  src/volume/procedural.cpp
  src/volume/octree.cpp
  src/volume/selection.cpp
  src/volume/camera.cpp
  src/volume/traversal.cpp
  src/volume/colormap.cpp
  src/volume/isosurface.cpp
  src/volume/sample.cpp
)
target_link_libraries(refsplat_volume PUBLIC refsplat_util glm::glm PRIVATE TBB::tbb)

# The scene description: plain data that io reads and the frame driver draws.
add_library(refsplat_scene STATIC
  src/scene/names.cpp
  src/scene/examples.cpp
  src/scene/hair_params.cpp
  src/scene/scene.cpp
  src/scene/scene_volume_steps.cpp
)
target_link_libraries(refsplat_scene PUBLIC refsplat_raster refsplat_volume)

add_library(refsplat_splat STATIC
  src/splat/kernels.cpp
  src/splat/footprint_texture.cpp
  src/splat/splat_common.cpp
  src/splat/scalar_splats.cpp
  src/splat/line_bundles.cpp
  src/splat/vector_icons.cpp
  src/splat/textured_splats.cpp
  src/splat/hair_splats.cpp
  src/splat/noise_patterns.cpp
  src/splat/noise_table.cpp
  src/splat/noise_splats.cpp
  src/splat/techniques.cpp
  src/splat/opaque.cpp
  src/splat/frame.cpp
)
target_link_libraries(refsplat_splat PUBLIC refsplat_scene refsplat_raster refsplat_volume PRIVATE TBB::tbb)

add_library(refsplat_io STATIC
  src/io/scene_file.cpp
  src/io/scene_file_hairs.cpp
  src/io/scene_file_noise.cpp
  src/io/scene_volume.cpp
  src/io/atomic_file.cpp
  src/io/mapped_file.cpp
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
  src/io/netcdf_host.cpp
  src/io/exr_header_check.cpp
  src/io/png_decode.cpp
  src/io/png_encode.cpp
  src/io/cf_time.cpp
  src/io/plugins/plugin_loader.cpp
)
target_link_libraries(refsplat_io PUBLIC refsplat_scene refsplat_raster refsplat_volume
                      PRIVATE PkgConfig::PNG ZLIB::ZLIB fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# io's plugins (src/io/plugins/plugin_api_p.h): OpenImageIO and libnetcdf,
# with the ~250 libraries they load, only when a command needs them. They
# are built beside the programs (the loader looks there and up to two
# directories above) and keep their copies of refsplat's code to themselves.
# The module libraries the plugins link are built position-independent,
# without semantic interposition so that GCC still inlines their functions;
# the raster is not (PIC measured 8-15 % slower frames).
set_target_properties(refsplat_util refsplat_volume PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(refsplat_util PRIVATE -fno-semantic-interposition)
target_compile_options(refsplat_volume PRIVATE -fno-semantic-interposition)
foreach(plugin images netcdf)
  add_library(refsplat_${plugin}_plugin MODULE)
  set_target_properties(refsplat_${plugin}_plugin PROPERTIES OUTPUT_NAME refsplat_${plugin}
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} CXX_VISIBILITY_PRESET hidden
                        VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(refsplat_${plugin}_plugin PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic)
  add_dependencies(refsplat_io refsplat_${plugin}_plugin)
endforeach()
target_sources(refsplat_images_plugin PRIVATE src/io/plugins/image_plugin.cpp)
target_link_libraries(refsplat_images_plugin PRIVATE refsplat_util glm::glm PkgConfig::OIIO)
target_sources(refsplat_netcdf_plugin PRIVATE src/io/netcdf.cpp src/io/plugins/netcdf_plugin.cpp)
target_link_libraries(refsplat_netcdf_plugin PRIVATE refsplat_volume PkgConfig::NETCDF fmt::fmt)

# The built-in demo DrawList (the raster core with no data), shared by the
# command line, the tests and the benchmarks.
add_library(refsplat_demo STATIC src/demo/demo_drawlist.cpp)
target_link_libraries(refsplat_demo PUBLIC refsplat_raster PRIVATE refsplat_splat)

# The conformance kit (docs/conformance.md): the suite's cases, its
# manifest, checking images against it and the reports.
add_library(refsplat_conformance STATIC
  src/conformance/suite_gl_cases.cpp
  src/conformance/suite_technique_cases.cpp
  src/conformance/gl_state_used.cpp
  src/conformance/tolerance.cpp
  src/conformance/manifest.cpp
  src/conformance/suite_export.cpp
  src/conformance/suite_check.cpp
  src/conformance/primitives_covering.cpp
  src/conformance/report.cpp
)
target_link_libraries(refsplat_conformance PUBLIC refsplat_io refsplat_splat refsplat_raster
                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

# Cluster jobs (docs/clusters.md): frame shards and their manifests, the
# job's ranks, bricked rendering. MPI is optional: without it a job runs as
# one rank, or as shards a scheduler starts (--shard K/N).
set(MPI_CXX_SKIP_MPICXX TRUE)  # the C API only, from C++
find_package(MPI COMPONENTS CXX)
# AUTO builds them when MPI is found, so that installing MPI later and
# configuring again picks it up; ON requires MPI.
set(REFSPLAT_MPI AUTO CACHE STRING "Build the MPI parts (mpirun jobs): AUTO, ON or OFF")
set(REFSPLAT_WITH_MPI OFF)
if(REFSPLAT_MPI STREQUAL "AUTO")
  set(REFSPLAT_WITH_MPI ${MPI_CXX_FOUND})
elseif(REFSPLAT_MPI)
  set(REFSPLAT_WITH_MPI ON)
endif()
add_library(refsplat_cluster STATIC src/cluster/shard.cpp src/cluster/frame_manifest.cpp src/cluster/comm.cpp
            src/cluster/bricks.cpp src/cluster/bricked_frame.cpp
            src/cluster/brick_windows.cpp src/cluster/composite.cpp)
target_link_libraries(refsplat_cluster PUBLIC refsplat_io refsplat_splat refsplat_raster
                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
if(REFSPLAT_WITH_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "REFSPLAT_MPI is on but CMake found no MPI (Debian: libopenmpi-dev)")
  endif()
  target_sources(refsplat_cluster PRIVATE src/cluster/comm_mpi.cpp)
  target_link_libraries(refsplat_cluster PRIVATE MPI::MPI_CXX)
  target_compile_definitions(refsplat_cluster PRIVATE REFSPLAT_HAVE_MPI)
  message(STATUS "refsplat: MPI found (${MPI_CXX_LIBRARIES}): mpirun jobs are built")
else()
  message(STATUS "refsplat: no MPI (Debian: libopenmpi-dev): mpirun jobs are not built; --shard K/N works without")
endif()

# Everything, for programs that use the whole library.
add_library(refsplat INTERFACE)
target_link_libraries(refsplat INTERFACE refsplat_io refsplat_splat refsplat_scene refsplat_raster refsplat_volume
                      refsplat_util TBB::tbb)

# The command line: its parser and galleries (a library the fuzzer links
# too) and the program.
add_library(refsplat_tools STATIC tools/command_line.cpp tools/gallery.cpp tools/gallery_hairs.cpp
            tools/gallery_noise.cpp tools/progress.cpp tools/suite_command.cpp
            tools/animate_command.cpp tools/bricks_command.cpp tools/scene_commands.cpp)
target_link_libraries(refsplat_tools PUBLIC refsplat refsplat_demo refsplat_conformance refsplat_cluster CLI11::CLI11 fmt::fmt)
target_include_directories(refsplat_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
add_executable(refsplat_cli tools/refsplat.cpp)
set_target_properties(refsplat_cli PROPERTIES OUTPUT_NAME refsplat)
target_link_libraries(refsplat_cli PRIVATE refsplat_tools)

# The GL replayer (GPU validation): on where EGL and desktop GL exist; OSMesa,
# the fallback context, is loaded at run time.
find_package(OpenGL COMPONENTS OpenGL EGL)
option(REFSPLAT_GL "Build refsplat-gl, the OpenGL replayer of DrawLists" ${OpenGL_EGL_FOUND})
if(REFSPLAT_GL)
  add_library(refsplat_glreplay STATIC src/glreplay/gl_context.cpp src/glreplay/gl_replay.cpp)
  target_link_libraries(refsplat_glreplay PUBLIC refsplat_raster OpenGL::GL OpenGL::EGL ${CMAKE_DL_LIBS})
  add_executable(refsplat_gl tools/gl/refsplat_gl.cpp)
  set_target_properties(refsplat_gl PROPERTIES OUTPUT_NAME refsplat-gl)
  target_link_libraries(refsplat_gl PRIVATE refsplat_glreplay refsplat_io CLI11::CLI11 fmt::fmt)
endif()

# The installed library (static and shared), headers, tools, CMake and
# pkg-config packages; and the Python module.
include(cmake/library.cmake)
add_subdirectory(python)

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
