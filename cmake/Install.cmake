# The installed C++ package: `cmake --install build --prefix P` puts
#   P/lib/libclraster.so.0.x (SONAME libclraster.so.0)  the renderer, kernels embedded
#   P/lib/libclraster_compare.so.0.x                    image metrics (the CLI's compare)
#   P/lib/libclraster_image_oiio.so                     image files (OpenImageIO), loaded on first use
#   P/include/clraster/*.hpp                            the public interface
#   P/bin/clraster                                      the command line
#   P/lib/cmake/clraster/                               find_package(clraster CONFIG) -> clraster::clraster
#   P/lib/pkgconfig/clraster.pc                         pkg-config --cflags --libs clraster
# The build tree exports the same target (build/clrasterTargets.cmake), so the
# Python module's build can link the library this build made instead of
# compiling it again.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(clraster_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/clraster")
install(TARGETS clraster_renderer clraster_compare clraster_image_oiio EXPORT clrasterTargets
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT runtime NAMELINK_COMPONENT development)
install(TARGETS clraster RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/clraster" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        COMPONENT development)
install(EXPORT clrasterTargets NAMESPACE clraster:: DESTINATION "${clraster_cmake_dir}" COMPONENT development)
export(EXPORT clrasterTargets NAMESPACE clraster:: FILE "${PROJECT_BINARY_DIR}/clrasterTargets.cmake")

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/clrasterConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/clrasterConfig.cmake" INSTALL_DESTINATION "${clraster_cmake_dir}")
# 0.x: a new minor version may change the interface.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/clrasterConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/clrasterConfig.cmake" "${PROJECT_BINARY_DIR}/clrasterConfigVersion.cmake"
        DESTINATION "${clraster_cmake_dir}" COMPONENT development)

configure_file("${PROJECT_SOURCE_DIR}/cmake/clraster.pc.in" "${PROJECT_BINARY_DIR}/clraster.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/clraster.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig"
        COMPONENT development)
