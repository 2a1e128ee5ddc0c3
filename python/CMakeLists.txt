# The Python extension clraster._clraster (pybind11), built by scikit-build-core
# (pyproject.toml). It links the renderer and compare libraries of the main
# CMake build in CLRASTER_BUILD_DIR (build/ by default: its exported targets,
# build/clrasterTargets.cmake), so the wheel compiles one source file; without
# such a build it builds the libraries itself. The libraries are copied into
# the package beside the extension, which finds them through RPATH $ORIGIN.
cmake_minimum_required(VERSION 3.20)
project(clraster_python LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(clraster_source "${CMAKE_CURRENT_SOURCE_DIR}/..")
set(CLRASTER_BUILD_DIR "${clraster_source}/build" CACHE PATH "the main CMake build whose libraries the module links")
if(EXISTS "${CLRASTER_BUILD_DIR}/clrasterTargets.cmake")
  message(STATUS "clraster: linking the libraries of ${CLRASTER_BUILD_DIR}")
  find_package(glm REQUIRED)
  include("${CLRASTER_BUILD_DIR}/clrasterTargets.cmake")
else()
  message(STATUS "clraster: no build in ${CLRASTER_BUILD_DIR}; building the libraries")
  set(CLRASTER_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(CLRASTER_BUILD_BENCH OFF CACHE BOOL "" FORCE)
  set(CLRASTER_INSTALL OFF CACHE BOOL "" FORCE)
  add_subdirectory("${clraster_source}" clraster EXCLUDE_FROM_ALL)
endif()

pybind11_add_module(_clraster MODULE src/module.cpp src/numpy_scene.cpp)
# The image metrics (host/compare) and vertex normals (host/scene) are the
# library's internal interfaces: plain headers over the standard library and GLM.
target_include_directories(_clraster PRIVATE "${clraster_source}/host")
target_link_libraries(_clraster PRIVATE clraster::clraster clraster::compare)
set_target_properties(_clraster PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS _clraster LIBRARY DESTINATION clraster)
install(FILES "$<TARGET_FILE:clraster::clraster>" DESTINATION clraster RENAME libclraster.so.0)
install(FILES "$<TARGET_FILE:clraster::compare>" DESTINATION clraster RENAME libclraster_compare.so.0)
# Image files: the library loads this plugin from its own directory.
install(FILES "$<TARGET_FILE:clraster::image_oiio>" DESTINATION clraster)
