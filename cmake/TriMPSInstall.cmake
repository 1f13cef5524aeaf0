# Installs TriMPS as a CMake package: find_package(TriMPS) gives the targets TriMPS::particles, TriMPS::distribution,
# TriMPS::neighbors, TriMPS::operator, TriMPS::solver, TriMPS::io, TriMPS::geometry, TriMPS::case,
# TriMPS::measurement and TriMPS::driver.
include(CMakePackageConfigHelpers)

install(TARGETS trimps_tpl_kokkos trimps_tpl_tpetra trimps_tpl_solvers trimps_tpl_hdf5 trimps_tpl_yaml
  trimps_dependencies
  EXPORT TriMPSTargets)
install(EXPORT TriMPSTargets
  NAMESPACE TriMPS::
  FILE TriMPSTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/TriMPS)

configure_package_config_file(
  ${CMAKE_CURRENT_SOURCE_DIR}/cmake/TriMPSConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/TriMPSConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/TriMPS)
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/TriMPSConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/TriMPSConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/TriMPSConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/TriMPS)
