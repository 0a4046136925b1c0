# `cmake --install build [--prefix DIR]`: olc_check, olc_sweep, olc_import and
# olc_search, the libraries (olc_mdp, olc_solvers, olc_properties, olc_reports,
# olc_importers; olc_kernel is all of the kernel) with their headers,
# and the CMake package: find_package(olc) gives olc::kernel (and
# olc::reports, olc::importers).
include(CMakePackageConfigHelpers)

set(OLC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/olc CACHE STRING
    "where olcConfig.cmake is installed, relative to the prefix")
# Headers keep their layout under include/olc (the kernel includes them as
# "mdp/scalar.hpp", ...), so include/olc is the include directory of olc::kernel.
set(OLC_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/olc)

install(TARGETS olc_check olc_sweep olc_import olc_search RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS olc_mdp olc_solvers olc_properties olc_kernel olc_reports olc_importers
        EXPORT olcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Every header of the kernel's folders is public (the bodies are compiled into
# the layer libraries).
install(DIRECTORY mdp solvers properties constructions
        DESTINATION ${OLC_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
# olc_reports' interface; reports/hypotheses.hpp and reports/sweep_util.hpp are
# private to its .cpp files.
install(FILES reports/sweep.hpp reports/plot.hpp reports/index.hpp DESTINATION ${OLC_INSTALL_INCLUDEDIR}/reports)
install(FILES ${OLC_GENERATED_INCLUDE_DIR}/olc/version.hpp DESTINATION ${OLC_INSTALL_INCLUDEDIR}/olc)

install(EXPORT olcTargets NAMESPACE olc:: FILE olcTargets.cmake DESTINATION ${OLC_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/olcConfig.cmake.in ${PROJECT_BINARY_DIR}/olcConfig.cmake
                              INSTALL_DESTINATION ${OLC_INSTALL_CMAKEDIR})
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/olcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/olcConfig.cmake ${PROJECT_BINARY_DIR}/olcConfigVersion.cmake
              cmake/olcMultiprecision.cmake
        DESTINATION ${OLC_INSTALL_CMAKEDIR})
install(FILES LICENSE README.md CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
