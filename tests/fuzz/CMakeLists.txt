# libFuzzer targets, one per volume reader. Configure a separate build with
# clang and -DREFSPLAT_FUZZ=ON (scripts/fuzz.sh does it).
foreach(reader vtk nrrd raw_json netcdf)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE refsplat)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
