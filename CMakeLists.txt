cmake_minimum_required(VERSION 3.20)
project(clraster VERSION 0.6.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}") # build/clraster, build/test_*
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(CLRASTER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CLRASTER_INSTALL "Install rules for the library, headers, CLI, CMake package and pkg-config file" ON)
option(CLRASTER_BUILD_BENCH "Build the Google Benchmark suite" ON)
# Sequence renders over the ranks of an MPI job (OpenMPI: Debian libopenmpi-dev,
# openmpi-bin); without it clraster builds and runs alone, and says so under mpirun.
option(CLRASTER_MPI "Spread render --frames over the ranks of an MPI job (mpirun)" ON)
option(CLRASTER_SANITIZE "Build host code with AddressSanitizer and UBSan" OFF)
option(CLRASTER_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# Compile whole features out (host passes and their kernels), to show that a
# scene without them costs the same as a renderer that cannot do them.
option(CLRASTER_WITH_SHADOWS "Build shadow maps, planar shadows and shadow volumes" ON)
option(CLRASTER_WITH_TRANSPARENCY "Build the transparency methods" ON)

find_package(OpenCL REQUIRED)
find_package(glm REQUIRED)
# Debian's OpenImageIOConfig.cmake names /usr/include/opencv4 (from an optional
# OpenCV plugin) as an include path, which breaks configuration without
# libopencv-dev; find the library directly instead.
find_path(OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
add_library(clraster_oiio INTERFACE)
target_include_directories(clraster_oiio INTERFACE ${OIIO_INCLUDE_DIR})
target_link_libraries(clraster_oiio INTERFACE ${OIIO_LIBRARY} ${OIIO_UTIL_LIBRARY})
# xxHash (Debian libxxhash-dev): the digests of a sequence's manifest (the same
# XXH64 that OpenImageIO carries, so older manifests still match).
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
find_library(XXHASH_LIBRARY xxhash REQUIRED)
add_library(clraster_xxhash INTERFACE)
target_include_directories(clraster_xxhash INTERFACE ${XXHASH_INCLUDE_DIR})
target_link_libraries(clraster_xxhash INTERFACE ${XXHASH_LIBRARY})
find_package(nlohmann_json REQUIRED)
find_package(tinyobjloader REQUIRED)
# assimp (Debian libassimp-dev): glTF 2.0 and PLY meshes and scenes (docs/formats.md
# says why this library); a private dependency of the renderer library.
find_package(assimp REQUIRED)
find_package(CLI11 QUIET)
find_package(Threads REQUIRED)
# Intel Embree 3 (Debian libembree-dev): the reference renderer's ray queries.
find_package(embree 3 REQUIRED)
if(CLRASTER_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# Warnings for our own code only.
add_library(clraster_warnings INTERFACE)
target_compile_options(clraster_warnings INTERFACE -Wall -Wextra -Wno-ignored-attributes -Wno-deprecated-declarations)
if(CLRASTER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(cmake/EmbedKernels.cmake)
add_subdirectory(host)
if(CLRASTER_INSTALL)
  include(cmake/Install.cmake)
endif()
if(CLRASTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CLRASTER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CLRASTER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
