# One GoogleTest binary per folder under tests/ (host, kernels, e2e, ...),
# each test case registered with ctest through gtest_discover_tests.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE support_sources CONFIGURE_DEPENDS support/*.cpp)
add_library(clraster_test_support STATIC ${support_sources})
target_include_directories(clraster_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(clraster_test_support PUBLIC clraster_core GTest::gtest GTest::gmock PRIVATE clraster_warnings)
target_compile_definitions(clraster_test_support PUBLIC
  CLRASTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CLRASTER_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  CLRASTER_BINARY="$<TARGET_FILE:clraster>"
  CLRASTER_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")

function(clraster_test_folder folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${folder}/*.cpp")
  if(NOT sources)
    return()
  endif()
  set(target "test_${folder}")
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE clraster_test_support GTest::gtest_main clraster_warnings)
  add_dependencies(${target} clraster)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600 LABELS ${folder}
                       WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endfunction()

# Each folder's tests carry its name as a ctest label (ctest -L faults runs the
# fault suite alone: odd input files, numeric extremes).
foreach(folder host kernels e2e reference stability faults)
  clraster_test_folder(${folder})
endforeach()

# Checks that need builds of their own (tests/ci/*.sh), each in a tree under
# this build directory that later runs reuse: the scene-loader libFuzzer
# target for 60 s (skipped without clang++/libFuzzer), and test_host plus
# test_kernels under AddressSanitizer + UBSan (-DCLRASTER_SANITIZE=ON, -O1).
# COST makes ctest -j start them first, so their builds overlap the other
# tests instead of trailing them; RUN_SERIAL is not needed. The timeouts are
# generous for a cold build on 2 busy cores (tests/ci/README.md has timings).
if(NOT CLRASTER_SANITIZE)
  add_test(NAME ci.fuzz_scene_60s
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/fuzz.sh" "${PROJECT_SOURCE_DIR}"
                   "${CMAKE_BINARY_DIR}/ci-fuzz" 60)
  set_tests_properties(ci.fuzz_scene_60s PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200 COST 1000)
  add_test(NAME ci.sanitize_host_kernels
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/sanitize.sh" "${PROJECT_SOURCE_DIR}"
                   "${CMAKE_BINARY_DIR}/ci-sanitize" test_host test_kernels)
  set_tests_properties(ci.sanitize_host_kernels PROPERTIES TIMEOUT 2400 COST 2000)
  # Out-of-bounds accesses inside the kernels: Valgrind memcheck on renders
  # of unoptimised kernels (tests/ci/kernel_memcheck.sh; skipped without valgrind).
  add_test(NAME ci.kernel_memcheck
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/kernel_memcheck.sh" "${PROJECT_SOURCE_DIR}"
                   "$<TARGET_FILE:clraster>" "${CMAKE_BINARY_DIR}/ci-memcheck")
  set_tests_properties(ci.kernel_memcheck PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1800 COST 1500)
  # Tile-size independence: a 16 x 8 tile build must render every scene
  # bit-identically to this one (tests/ci/tile_size.sh).
  add_test(NAME ci.tile_size_16x8
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/tile_size.sh" "${PROJECT_SOURCE_DIR}"
                   "${PROJECT_SOURCE_DIR}/../shared" "$<TARGET_FILE:clraster>" "${CMAKE_BINARY_DIR}/ci-tile-size")
  set_tests_properties(ci.tile_size_16x8 PROPERTIES TIMEOUT 1800 COST 900)
endif()
# One style: every tracked C++/OpenCL source passes clang-format --dry-run -Werror.
add_test(NAME ci.clang_format COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/format_check.sh" "${PROJECT_SOURCE_DIR}")
