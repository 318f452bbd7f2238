find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(refsplat_tests
  test_util.cpp
  random_drawlist.cpp
  texture_env_test.cpp
  texture_sample_test.cpp
  fragment_ops_test.cpp
  triangle_test.cpp
  line_coverage_test.cpp
  line_test.cpp
  determinism_test.cpp
  raster_paths_test.cpp
  noop_triangles_test.cpp
  polygon16_test.cpp
  row_spans16_test.cpp
  setup_copies_test.cpp
  cell_owners_test.cpp
  drawlist_file_test.cpp
  image_io_test.cpp
  golden_test.cpp
  grid_field_test.cpp
  procedural_test.cpp
  traversal_test.cpp
  camera_colormap_test.cpp
  kernels_test.cpp
  splat_test.cpp
  scene_file_test.cpp
  line_bundles_test.cpp
  textured_splats_test.cpp
  hair_splats_test.cpp
  noise_splats_test.cpp
  gl_rules_test.cpp
  volume_file_test.cpp
  memory_limit_test.cpp
  conformance_test.cpp
  bricks_test.cpp
  streamed_frame_test.cpp
)
target_link_libraries(refsplat_tests PRIVATE refsplat refsplat_demo refsplat_conformance refsplat_cluster PkgConfig::NETCDF GTest::gtest GTest::gtest_main)
target_include_directories(refsplat_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
gtest_discover_tests(refsplat_tests DISCOVERY_TIMEOUT 60)

# refsplat against a real OpenGL (skipped where no context can be made).
if(REFSPLAT_GL)
  add_executable(refsplat_gl_tests gl_conformance_test.cpp test_util.cpp random_drawlist.cpp)
  target_link_libraries(refsplat_gl_tests PRIVATE refsplat_glreplay refsplat GTest::gtest GTest::gtest_main)
  target_include_directories(refsplat_gl_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
  gtest_discover_tests(refsplat_gl_tests DISCOVERY_TIMEOUT 60)
  add_test(NAME gl_osmesa_fallback COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gl_fallback_test.sh
                                           $<TARGET_FILE:refsplat_cli> $<TARGET_FILE:refsplat_gl>)
  set_tests_properties(gl_osmesa_fallback PROPERTIES SKIP_RETURN_CODE 77)
  # The conformance kit end to end: Mesa through EGL and OSMesa, a wrong
  # blend, the report in headless Chromium, damaged suites.
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME conformance_kit COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/conformance_kit_test.py
                                        $<TARGET_FILE:refsplat_cli>)
  set_tests_properties(conformance_kit PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# The sanitizer jobs (scripts/sanitize.sh): ASan + UBSan over the whole suite
# and the fuzzers' fixed-seed pass, TSan over the GoogleTest suite; each
# builds its own tree with clang. Off inside those trees themselves.
option(REFSPLAT_SANITIZER_JOBS "Run the sanitizer builds as part of the test suite" ON)
find_program(CLANGXX clang++)
if(CLANGXX AND REFSPLAT_SANITIZER_JOBS)
  foreach(kind address thread)
    add_test(NAME sanitize_${kind} COMMAND ${CMAKE_SOURCE_DIR}/scripts/sanitize.sh ${kind} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    # The longest tests start first (a clean clone has no timing history).
    set_tests_properties(sanitize_${kind} PROPERTIES TIMEOUT 3000 COST 10000)
  endforeach()
endif()

# Source rules the compiler does not check: the module layering and the
# determinism contract's pinned transcendental functions.
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh)
add_test(NAME pinned_math COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_pinned_math.sh)
add_test(NAME cli_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_output_test.sh $<TARGET_FILE:refsplat_cli>)
# The bad-input catalogue and clean interruption (docs/reliability.md).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME bad_inputs COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_test.py $<TARGET_FILE:refsplat_cli>)
add_test(NAME interrupt COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.py $<TARGET_FILE:refsplat_cli>)
set_tests_properties(bad_inputs interrupt PROPERTIES TIMEOUT 600)
# Frame jobs in shards and under mpirun, killed and resumed (docs/clusters.md).
if(REFSPLAT_WITH_MPI)
  set(with_mpi 1)
else()
  set(with_mpi 0)
endif()
add_test(NAME frame_jobs COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/frame_jobs_test.py
         $<TARGET_FILE:refsplat_cli> ${with_mpi})
set_tests_properties(frame_jobs PROPERTIES TIMEOUT 900)
if(REFSPLAT_WITH_MPI)
  add_test(NAME bricks_mpi COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bricks_mpi_test.py
           $<TARGET_FILE:refsplat_cli>)
  set_tests_properties(bricks_mpi PROPERTIES TIMEOUT 900)
endif()

# The installed package, and the Python module's pytest suite.
add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                              "${REFSPLAT_PYTHON_EXECUTABLE}")
set_tests_properties(install PROPERTIES TIMEOUT 600)
if(TARGET refsplat_python)
  add_test(NAME python COMMAND ${REFSPLAT_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests)
  set_tests_properties(python PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()

# The same bytes on aarch64 (tests/arch_test.sh): cross-built and run under
# qemu-user; skipped where the cross tools are absent.
# A GCC build for the baseline x86-64 is this tree itself: its driver links
# the modules already built, and the check then builds only the other
# variants (a whole tree less to compile in CI). Any other main build
# (clang, -march=native or any -march in CMAKE_CXX_FLAGS) leaves the check
# to build its own baseline.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT REFSPLAT_NATIVE AND NOT REFSPLAT_SANITIZE
   AND CMAKE_SYSTEM_PROCESSOR STREQUAL "x86_64" AND NOT CMAKE_CROSSCOMPILING
   AND NOT CMAKE_CXX_FLAGS MATCHES "-march=")
  add_executable(arch_hashes arch/arch_hashes.cpp random_drawlist.cpp)
  target_link_libraries(arch_hashes PRIVATE refsplat refsplat_demo refsplat_conformance)
  target_include_directories(arch_hashes PRIVATE ${CMAKE_SOURCE_DIR}/src)
  set(arch_baseline $<TARGET_FILE:arch_hashes>)
else()
  set(arch_baseline "")
endif()
add_test(NAME arch COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/arch_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/arch
                           ${arch_baseline})
set_tests_properties(arch PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1800 COST 5000)
