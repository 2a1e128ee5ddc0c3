# The targets by role (README "Build targets"):
#   clraster_renderer  the renderer library: scene loading, OpenCL plumbing,
#                      feature plan, passes, embedded kernels, image output.
#                      Its interface is include/clraster/ (standard library and
#                      GLM only); everything else links PRIVATE.
#   clraster_reference the exact ray-cast reference renderer (Embree)
#   clraster_compare   image comparison: RMSE, PSNR, SSIM, FLIP
#   clraster           the command-line front end over the three
#   clraster_image_oiio the image-file plugin (OpenImageIO), dlopen'ed by the
#                      renderer on its first image read or write
#                      (image/image_plugin.hpp says why)
#   clraster_internal  the host/ and kernels/ headers with what they need, for
#                      in-tree code that reaches inside (the CLI, tests, bench)
add_library(clraster_internal INTERFACE)
target_include_directories(clraster_internal INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/kernels")
target_compile_definitions(clraster_internal INTERFACE CL_HPP_TARGET_OPENCL_VERSION=300
                           CL_HPP_MINIMUM_OPENCL_VERSION=200 CL_HPP_ENABLE_EXCEPTIONS
                           CLR_WITH_SHADOWS=$<BOOL:${CLRASTER_WITH_SHADOWS}>
                           CLR_WITH_TRANSPARENCY=$<BOOL:${CLRASTER_WITH_TRANSPARENCY}>)
target_link_libraries(clraster_internal INTERFACE OpenCL::OpenCL glm::glm nlohmann_json::nlohmann_json
                      tinyobjloader::tinyobjloader Threads::Threads)

file(GLOB_RECURSE renderer_sources CONFIGURE_DEPENDS scene/*.cpp cl/*.cpp render/*.cpp passes/*.cpp image/*.cpp)
set(excluded_kernels "")
if(NOT CLRASTER_WITH_SHADOWS)
  list(FILTER renderer_sources EXCLUDE REGEX "passes/shadow_(planar|volume|geometry)_pass\\.cpp$|render/volume_adjacency\\.cpp$")
  list(APPEND excluded_kernels "shadow_planar.cl" "shadow_volume.cl" "lib/shadow_lookup.clh")
endif()
if(NOT CLRASTER_WITH_TRANSPARENCY)
  list(FILTER renderer_sources EXCLUDE REGEX "passes/oit_pass\\.cpp$")
  list(APPEND excluded_kernels "oit_insert.cl" "oit_sorted.cl" "oit_weighted.cl" "resolve.cl"
       "lib/transparent_tile.clh")
endif()
set(embedded_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_kernels.cpp")
clraster_embed_kernels("${embedded_cpp}" "${excluded_kernels}")

# Shared, versioned: libclraster.so.MAJOR.MINOR.PATCH with SONAME libclraster.so.MAJOR,
# exported as clraster::clraster (cmake/Install.cmake).
add_library(clraster_renderer SHARED ${renderer_sources} "${embedded_cpp}")
add_library(clraster::clraster ALIAS clraster_renderer)
set_target_properties(clraster_renderer PROPERTIES OUTPUT_NAME clraster EXPORT_NAME clraster
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(clraster_renderer PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
                                                    "$<INSTALL_INTERFACE:include>")
target_link_libraries(clraster_renderer PUBLIC glm::glm PRIVATE clraster_internal clraster_warnings assimp::assimp)

# Beside the renderer library in every tree (build/host/, PREFIX/lib/, the
# Python package), where image_plugin.cpp looks for it; not versioned: it is
# loaded by the library of its own build only.
add_library(clraster_image_oiio MODULE plugins/image_oiio.cpp)
add_library(clraster::image_oiio ALIAS clraster_image_oiio)
set_target_properties(clraster_image_oiio PROPERTIES EXPORT_NAME image_oiio LIBRARY_OUTPUT_DIRECTORY
                      "$<TARGET_FILE_DIR:clraster_renderer>" CXX_VISIBILITY_PRESET hidden)
target_include_directories(clraster_image_oiio PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(clraster_image_oiio PRIVATE clraster_oiio clraster_warnings)
target_link_libraries(clraster_renderer PRIVATE ${CMAKE_DL_LIBS})
# Whatever links the renderer can read and write images as soon as it is built.
add_dependencies(clraster_renderer clraster_image_oiio)

file(GLOB_RECURSE reference_sources CONFIGURE_DEPENDS reference/*.cpp)
add_library(clraster_reference STATIC ${reference_sources})
target_link_libraries(clraster_reference PUBLIC clraster_renderer PRIVATE clraster_internal clraster_warnings embree)

file(GLOB_RECURSE compare_sources CONFIGURE_DEPENDS compare/*.cpp)
# Shared like the renderer: the CLI and the Python module (clraster.compare) link it.
add_library(clraster_compare SHARED ${compare_sources})
add_library(clraster::compare ALIAS clraster_compare)
set_target_properties(clraster_compare PROPERTIES EXPORT_NAME compare VERSION ${PROJECT_VERSION}
                                                  SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(clraster_compare PUBLIC clraster_renderer PRIVATE clraster_internal clraster_warnings)

add_executable(clraster cli/main.cpp cli/bench_command.cpp cli/sequence.cpp cli/sequence_mpi.cpp cli/video.cpp cli/warm_command.cpp)
# Installed beside the library: bin/clraster finds lib/libclraster.so.* relative to itself.
set_target_properties(clraster PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(clraster PRIVATE clraster_renderer clraster_reference clraster_compare clraster_internal
                      clraster_warnings)
target_link_libraries(clraster PRIVATE clraster_xxhash)
target_compile_definitions(clraster PRIVATE CLRASTER_VERSION="${PROJECT_VERSION}")
if(CLRASTER_MPI)
  target_link_libraries(clraster PRIVATE MPI::MPI_CXX)
  target_compile_definitions(clraster PRIVATE CLRASTER_HAVE_MPI)
endif()
