# `cmake --install build --prefix P`: the command line in P/bin, the engine, the built-in
# blocks and the test harness in P/lib, their headers in P/include/flotilla, and the CMake
# package (P/lib/cmake/Flotilla) for find_package(Flotilla 0.2 REQUIRED): the targets
# Flotilla::engine, Flotilla::blocks and Flotilla::testing. docs/extending.md.
include(CMakePackageConfigHelpers)

install(TARGETS flotilla flotilla_engine flotilla_blocks flotilla_testing
        EXPORT FlotillaTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The headers, under the paths the sources include them by ("framework/engine/block.hpp").
set(flotilla_header_root ${CMAKE_INSTALL_INCLUDEDIR}/flotilla)
foreach(header_folder framework/engine framework/testing blocks models)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${header_folder}/
          DESTINATION ${flotilla_header_root}/${header_folder} FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/framework/engine/version.hpp
        DESTINATION ${flotilla_header_root}/framework/engine)
install(FILES ${PROJECT_SOURCE_DIR}/schema/diagram.schema.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/flotilla)

set(flotilla_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/Flotilla)
install(EXPORT FlotillaTargets NAMESPACE Flotilla:: DESTINATION ${flotilla_package_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/FlotillaConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/FlotillaConfig.cmake
                              INSTALL_DESTINATION ${flotilla_package_dir}
                              PATH_VARS CMAKE_INSTALL_BINDIR)
# 0.x: a minor version may change the block API, so 0.2 accepts 0.2.* only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FlotillaConfigVersion.cmake
                                  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/FlotillaConfig.cmake
              ${PROJECT_BINARY_DIR}/FlotillaConfigVersion.cmake
        DESTINATION ${flotilla_package_dir})
