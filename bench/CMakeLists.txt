# Google Benchmark cases per stage and the whole-frame runner.
find_package(benchmark QUIET)
file(GLOB bench_sources CONFIGURE_DEPENDS *.cpp)
if(benchmark_FOUND AND bench_sources)
  add_executable(clraster_bench ${bench_sources})
  target_link_libraries(clraster_bench PRIVATE clraster_core benchmark::benchmark clraster_warnings)
  target_compile_definitions(clraster_bench PRIVATE CLRASTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             CLRASTER_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()
