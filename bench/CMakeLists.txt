find_package(benchmark REQUIRED)
add_executable(bench_raster bench_raster.cpp workloads.cpp)
target_link_libraries(bench_raster PRIVATE refsplat refsplat_demo benchmark::benchmark)
