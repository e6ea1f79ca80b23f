# Installs the CMake package: find_package(bedload) gives bedload::framework
# and bedload_add_plugin() for building closures out of tree.
include(CMakePackageConfigHelpers)
set(BEDLOAD_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/bedload)
install(EXPORT bedloadTargets NAMESPACE bedload:: DESTINATION ${BEDLOAD_CMAKE_INSTALL_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/bedloadConfig.cmake.in
  ${CMAKE_BINARY_DIR}/bedloadConfig.cmake
  INSTALL_DESTINATION ${BEDLOAD_CMAKE_INSTALL_DIR}
  PATH_VARS BEDLOAD_PLUGIN_INSTALL_DIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/bedloadConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/bedloadConfig.cmake ${CMAKE_BINARY_DIR}/bedloadConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/BedloadPlugin.cmake ${CMAKE_CURRENT_LIST_DIR}/BedloadWarnings.cmake
        DESTINATION ${BEDLOAD_CMAKE_INSTALL_DIR})
