# libFuzzer targets: one per volume reader, and the scene parser, the .rsdl
# reader, the image reader and the command line. Built in the ASan + UBSan
# tree with -DREFSPLAT_FUZZ=ON (scripts/fuzz.sh, scripts/sanitize.sh).
set(fuzz_targets vtk nrrd raw_json netcdf scene drawlist image command_line)
foreach(target ${fuzz_targets})
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE refsplat)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_command_line PRIVATE refsplat_tools)
list(TRANSFORM fuzz_targets PREPEND fuzz_)
add_custom_target(fuzzers DEPENDS ${fuzz_targets})
