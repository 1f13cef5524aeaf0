# Finds the dependencies TriMPS builds against and wraps them in interface targets, one per group
# of layers that may use them (packages/CMakeLists.txt names which layer links which):
#   trimps_tpl_kokkos   Kokkos and Teuchos (every layer)
#   trimps_tpl_tpetra   Tpetra and Zoltan2 (distribution, operator)
#   trimps_tpl_solvers  Belos, MueLu and what they stand on (solver)
#   trimps_tpl_hdf5     HDF5 (io; io also links libpng and nlohmann_json itself)
# trimps_dependencies is their union, for the tests and the benchmark.
# Trilinos 13.2 has no namespaced targets: its per-package variables are used directly. Every
# Trilinos header lives in one directory, so the include path cannot keep a layer from including
# Belos; packages/CMakeLists.txt checks each layer's includes at build time instead
# (cmake/CheckLayerIncludes.cmake). HDF5's headers are on io's include path only.

find_package(MPI REQUIRED COMPONENTS CXX C)

set(TRIMPS_TRILINOS_COMPONENTS Teuchos Kokkos KokkosKernels Tpetra Belos MueLu Ifpack2 Amesos2 Zoltan2 Xpetra)
find_package(Trilinos 13 REQUIRED COMPONENTS ${TRIMPS_TRILINOS_COMPONENTS})

# Trilinos links the OpenMPI build of HDF5: prefer the parallel library so that only one HDF5
# is ever loaded into the process.
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(WARNING "TriMPS: found a serial HDF5 (${HDF5_C_LIBRARIES}); Trilinos links the parallel "
                  "(OpenMPI) build, and two HDF5 libraries in one process clash.")
endif()

# The io layer's file formats: libpng for preview pictures, nlohmann_json for summary.json (its
# header is part of io's public API). Linked by trimps_io alone.
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The case layer reads YAML case files with yaml-cpp (Teuchos' reader rejects UTF-8 and block sequences).
find_package(yaml-cpp REQUIRED)

if(NOT TARGET trimps_dependencies)
  add_library(trimps_tpl_kokkos INTERFACE)
  target_include_directories(trimps_tpl_kokkos SYSTEM INTERFACE ${Trilinos_INCLUDE_DIRS})
  target_link_libraries(trimps_tpl_kokkos INTERFACE
    ${Teuchos_LIBRARIES} ${Kokkos_LIBRARIES} ${Teuchos_TPL_LIBRARIES} MPI::MPI_CXX)

  # Zoltan2's headers need Scotch's; its TPL include list also names HDF5's directory, which is
  # left to io (the include check below holds either way).
  set(trimps_zoltan2_includes ${Zoltan2_TPL_INCLUDE_DIRS})
  list(REMOVE_ITEM trimps_zoltan2_includes ${HDF5_C_INCLUDE_DIRS} /usr/include)
  list(REMOVE_DUPLICATES trimps_zoltan2_includes)
  add_library(trimps_tpl_tpetra INTERFACE)
  target_include_directories(trimps_tpl_tpetra SYSTEM INTERFACE ${trimps_zoltan2_includes})
  target_link_libraries(trimps_tpl_tpetra INTERFACE
    trimps_tpl_kokkos ${Tpetra_LIBRARIES} ${Zoltan2_LIBRARIES} ${Tpetra_TPL_LIBRARIES} ${Zoltan2_TPL_LIBRARIES})

  add_library(trimps_tpl_solvers INTERFACE)
  target_link_libraries(trimps_tpl_solvers INTERFACE
    trimps_tpl_tpetra ${Belos_LIBRARIES} ${MueLu_LIBRARIES} ${Ifpack2_LIBRARIES} ${Amesos2_LIBRARIES}
    ${Xpetra_LIBRARIES} ${MueLu_TPL_LIBRARIES})

  add_library(trimps_tpl_hdf5 INTERFACE)
  target_include_directories(trimps_tpl_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS})
  target_link_libraries(trimps_tpl_hdf5 INTERFACE ${HDF5_C_LIBRARIES} MPI::MPI_C)
  target_compile_definitions(trimps_tpl_hdf5 INTERFACE ${HDF5_C_DEFINITIONS})

  add_library(trimps_tpl_yaml INTERFACE)
  target_link_libraries(trimps_tpl_yaml INTERFACE yaml-cpp)

  add_library(trimps_dependencies INTERFACE)
  target_link_libraries(trimps_dependencies INTERFACE trimps_tpl_solvers trimps_tpl_hdf5)
endif()
