# libFuzzer targets (-DCLRASTER_FUZZ=ON, clang only). fuzz_scene compiles the
# scene-loading sources itself (host/scene/*.cpp), instrumented, and links no
# OpenCL. Build just that target: ninja fuzz_scene.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CLRASTER_FUZZ needs clang++: configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(this is ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER})")
endif()
file(GLOB scene_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/host/scene/*.cpp")
# message_text.cpp: the loader's messages (file kinds, shortened values) are
# shared with the image writers; it needs nothing beyond the standard library.
# image_plugin.cpp: texture files are read through the image plugin, which is
# not built here; a texture then fails as a missing plugin, one line like any other.
add_executable(fuzz_scene fuzz_scene.cpp ${scene_sources} "${PROJECT_SOURCE_DIR}/host/image/message_text.cpp"
                          "${PROJECT_SOURCE_DIR}/host/image/image_plugin.cpp")
target_include_directories(fuzz_scene PRIVATE "${PROJECT_SOURCE_DIR}/include" "${PROJECT_SOURCE_DIR}/host"
                                              "${CMAKE_CURRENT_SOURCE_DIR}")
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(fuzz_scene PRIVATE ${fuzz_flags} -g)
target_link_options(fuzz_scene PRIVATE ${fuzz_flags})
target_link_libraries(fuzz_scene PRIVATE glm::glm nlohmann_json::nlohmann_json assimp::assimp ${CMAKE_DL_LIBS})
