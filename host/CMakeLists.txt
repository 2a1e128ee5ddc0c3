# clraster_core: the renderer library (scene loading, OpenCL plumbing, passes).
# clraster: the command-line front end over it.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS
     scene/*.cpp cl/*.cpp render/*.cpp passes/*.cpp image/*.cpp reference/*.cpp compare/*.cpp)
set(excluded_kernels "")
if(NOT CLRASTER_WITH_SHADOWS)
  list(FILTER core_sources EXCLUDE REGEX "passes/shadow_(planar|volume)_pass\\.cpp$|render/volume_adjacency\\.cpp$")
  list(APPEND excluded_kernels "shadow_planar.cl" "shadow_volume.cl" "lib/shadow_lookup.clh")
endif()
if(NOT CLRASTER_WITH_TRANSPARENCY)
  list(FILTER core_sources EXCLUDE REGEX "passes/oit_pass\\.cpp$")
  list(APPEND excluded_kernels "oit_insert.cl" "oit_sorted.cl" "oit_weighted.cl" "resolve.cl")
endif()
set(embedded_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_kernels.cpp")
clraster_embed_kernels("${embedded_cpp}" "${excluded_kernels}")

add_library(clraster_core STATIC ${core_sources} "${embedded_cpp}")
target_include_directories(clraster_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/kernels"
                                                "${PROJECT_SOURCE_DIR}/include")
target_compile_definitions(clraster_core PUBLIC CL_HPP_TARGET_OPENCL_VERSION=300
                           CL_HPP_MINIMUM_OPENCL_VERSION=200 CL_HPP_ENABLE_EXCEPTIONS
                           CLR_WITH_SHADOWS=$<BOOL:${CLRASTER_WITH_SHADOWS}>
                           CLR_WITH_TRANSPARENCY=$<BOOL:${CLRASTER_WITH_TRANSPARENCY}>
                           CLR_TILE_H_LOG2=${CLRASTER_TILE_H_LOG2})
target_link_libraries(clraster_core PUBLIC OpenCL::OpenCL glm::glm clraster_oiio
                      nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader Threads::Threads
                      PRIVATE clraster_warnings embree)

add_executable(clraster cli/main.cpp)
target_link_libraries(clraster PRIVATE clraster_core clraster_warnings)
target_compile_definitions(clraster PRIVATE CLRASTER_VERSION="${PROJECT_VERSION}")
