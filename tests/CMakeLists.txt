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
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600
                       WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endfunction()

foreach(folder host kernels e2e reference stability)
  clraster_test_folder(${folder})
endforeach()
