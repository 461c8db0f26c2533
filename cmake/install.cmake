# `cmake --install build --prefix P`: the four libraries, their public headers and a CMake
# package, so another project writes find_package(trackcover) and links trackcover::sim,
# trackcover::planners, trackcover::eval and trackcover::render (examples/custom_planner).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

foreach(lib sim planners eval render)
  set_target_properties(trackcover_${lib} PROPERTIES EXPORT_NAME ${lib})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${lib}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(TARGETS trackcover_sim trackcover_planners trackcover_eval trackcover_render
        EXPORT trackcoverTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS trackcover RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(TRACKCOVER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/trackcover)
install(EXPORT trackcoverTargets NAMESPACE trackcover:: DESTINATION ${TRACKCOVER_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/trackcoverConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/trackcoverConfig.cmake
                              INSTALL_DESTINATION ${TRACKCOVER_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/trackcoverConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/trackcoverConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/trackcoverConfigVersion.cmake
        DESTINATION ${TRACKCOVER_CMAKE_DIR})
