# Embeds every file under kernels/ (*.cl, *.clh, *.h) into a generated C++
# source as string literals, so the clraster binary finds its kernels wherever
# it runs. The table is regenerated whenever a kernel file changes.
#   clraster_embed_kernels(OUT_CPP EXCLUDED)   EXCLUDED: kernel files (relative) left out
function(clraster_embed_kernels out_cpp excluded)
  string(REPLACE ";" "," excluded_arg "${excluded}") # a list would split the command line
  file(GLOB_RECURSE kernel_files CONFIGURE_DEPENDS
       "${PROJECT_SOURCE_DIR}/kernels/*.cl" "${PROJECT_SOURCE_DIR}/kernels/*.clh"
       "${PROJECT_SOURCE_DIR}/kernels/*.h")
  add_custom_command(
    OUTPUT "${out_cpp}"
    COMMAND ${CMAKE_COMMAND} -DKERNEL_DIR=${PROJECT_SOURCE_DIR}/kernels -DOUT=${out_cpp}
            "-DEXCLUDED=${excluded_arg}"
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedKernelsRun.cmake
    DEPENDS ${kernel_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedKernelsRun.cmake
    COMMENT "Embedding OpenCL kernel sources"
    VERBATIM)
endfunction()
