# One GoogleTest binary per folder under tests/ (host, kernels, e2e, ...),
# each test case registered with ctest through gtest_discover_tests.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE support_sources CONFIGURE_DEPENDS support/*.cpp)
add_library(clraster_test_support STATIC ${support_sources})
target_include_directories(clraster_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(clraster_test_support PUBLIC clraster_renderer clraster_reference clraster_compare clraster_internal GTest::gtest GTest::gmock PRIVATE clraster_warnings)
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

# Each folder's tests carry its name as a ctest label (ctest -L stability);
# tests/faults has a target of its own below.
foreach(folder host kernels e2e reference stability)
  clraster_test_folder(${folder})
endforeach()

# The fault-injection suite (tests/faults/, docs/reliability.md), labelled so
# it runs alone: ctest -L faults. Its LD_PRELOAD shim fails chosen system
# calls of the clraster binary it runs.
add_library(clraster_fault_preload MODULE faults/write_fault_preload.c)
target_link_libraries(clraster_fault_preload PRIVATE ${CMAKE_DL_LIBS})
file(GLOB fault_sources CONFIGURE_DEPENDS faults/*.cpp)
add_executable(test_faults ${fault_sources})
target_link_libraries(test_faults PRIVATE clraster_test_support GTest::gtest_main clraster_warnings)
target_compile_definitions(test_faults PRIVATE CLRASTER_FAULT_PRELOAD="$<TARGET_FILE:clraster_fault_preload>")
add_dependencies(test_faults clraster clraster_fault_preload)
gtest_discover_tests(test_faults DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 300 LABELS faults
                     WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")

# Sequence renders under mpirun -np 2 on this machine (tests/mpi/), a target
# of its own for its own limits: four tests of a few seconds each; they skip
# in a build with CLRASTER_MPI=OFF.
add_executable(test_mpi mpi/test_sequence_mpi.cpp)
target_link_libraries(test_mpi PRIVATE clraster_test_support GTest::gtest_main clraster_warnings)
if(CLRASTER_MPI)
  target_compile_definitions(test_mpi PRIVATE CLRASTER_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(test_mpi clraster)
gtest_discover_tests(test_mpi DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 120 COST 20 LABELS mpi
                     WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")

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
  # Tile-size and lane-width independence: 16 x 8 tiles at 8 lanes
  # (--tile-height 8 --lanes 8) must render every covering scene
  # bit-identically to 16 x 16 at 16 lanes (tests/ci/tile_size.sh).
  add_test(NAME ci.tile_size_lanes
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/tile_size.sh" "${PROJECT_SOURCE_DIR}"
                   "${PROJECT_SOURCE_DIR}/../shared" "$<TARGET_FILE:clraster>" "${CMAKE_BINARY_DIR}/ci-tile-size")
  set_tests_properties(ci.tile_size_lanes PROPERTIES TIMEOUT 1200 COST 900)
endif()
# The installed C++ package used from a project outside this tree (tests/consumer).
if(CLRASTER_INSTALL)
  add_test(NAME package.consumer COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/consumer.sh" "${PROJECT_SOURCE_DIR}"
                                         "${CMAKE_BINARY_DIR}" "${CMAKE_BINARY_DIR}/package-consumer")
  set_tests_properties(package.consumer PROPERTIES TIMEOUT 600)
endif()
# The Python module (python/, tests/python/): reinstalled into the set-up's
# virtual environment from this build, then its pytest suite and examples.
set(CLRASTER_VENV "${PROJECT_SOURCE_DIR}/.venv" CACHE PATH "virtual environment of the Python module (scripts/setup.sh)")
add_test(NAME python.install COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/python_module.sh" "${PROJECT_SOURCE_DIR}"
                                      "${CLRASTER_VENV}")
set_tests_properties(python.install PROPERTIES FIXTURES_SETUP python TIMEOUT 900)
add_test(NAME python.pytest COMMAND "${CLRASTER_VENV}/bin/python" -m pytest -q -p no:cacheprovider
                                    "${CMAKE_CURRENT_SOURCE_DIR}/python" WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(python.pytest PROPERTIES FIXTURES_REQUIRED python TIMEOUT 900
                                              ENVIRONMENT "CLRASTER_BINARY=$<TARGET_FILE:clraster>")
# One style: every tracked C++/OpenCL source passes clang-format --dry-run -Werror.
# The public interface (include/clraster/) includes nothing internal and compiles alone.
add_test(NAME ci.public_headers COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/public_headers.sh" "${PROJECT_SOURCE_DIR}"
                                        "${CMAKE_CXX_COMPILER}")
add_test(NAME ci.clang_format COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/format_check.sh" "${PROJECT_SOURCE_DIR}")
