# Google Benchmark cases per stage and the whole-frame runner.
find_package(benchmark QUIET)
file(GLOB bench_sources CONFIGURE_DEPENDS *.cpp)
list(REMOVE_ITEM bench_sources "${CMAKE_CURRENT_SOURCE_DIR}/limits.cpp")
if(benchmark_FOUND AND bench_sources)
  add_executable(clraster_bench ${bench_sources})
  target_link_libraries(clraster_bench PRIVATE clraster_renderer clraster_internal benchmark::benchmark clraster_warnings)
  target_compile_definitions(clraster_bench PRIVATE CLRASTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             CLRASTER_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()

# clraster_limits: this machine's limits (bandwidth, Phong, atomics, raster
# tests) from the micro-kernels of kernels/probe/limits.cl, for bench/roofline.py.
add_executable(clraster_limits limits.cpp)
target_link_libraries(clraster_limits PRIVATE clraster_renderer clraster_internal clraster_warnings)
