# Tests of the io layer: round trips through the writers' own formats (test_io), the collective
# snapshot writer on 3 ranks (test_io_mpi_np3), the preview picture on 1 and 3 ranks
# (test_io_preview, test_io_preview_np3), and checks that independent readers (ParaView,
# Python's json) accept the files a sample program writes.

# The PNG tests read the pictures back with libpng (PngFileReader.hpp).
trimps_add_gtest(test_io
  SOURCES SnapshotWriterTest.cpp ProbeWriterTest.cpp SummaryWriterTest.cpp PngWriterTest.cpp
  LIBS trimps_io PNG::PNG
  LABELS io)
# Warnings on this folder's sources only: the shared TestMain.cpp includes OpenMPI's C++ bindings,
# which warn under -Wextra.
set_source_files_properties(SnapshotWriterTest.cpp ProbeWriterTest.cpp SummaryWriterTest.cpp PngWriterTest.cpp
                            SnapshotWriterMpiTest.cpp PreviewImageTest.cpp
                            PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra")

# The preview picture of particles dealt out over the ranks; the pictures stay under the build tree.
trimps_add_gtest(test_io_preview
  SOURCES PreviewImageTest.cpp
  LIBS trimps_io PNG::PNG
  RANKS 1 3
  LABELS io
  TIMEOUT 120)
target_compile_definitions(test_io_preview PRIVATE
  TRIMPS_IO_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/preview_output")

# Collective writes of blocks split across 3 ranks against one rank's write of everything, and the
# errors every rank must throw alike. A bug there shows as a hang, hence the short timeout. The
# files go under the build tree (removed by each test first), where they can be inspected.
trimps_add_gtest(test_io_mpi
  SOURCES SnapshotWriterMpiTest.cpp
  LIBS trimps_io
  RANKS 3
  LABELS io
  TIMEOUT 120)
target_compile_definitions(test_io_mpi PRIVATE
  TRIMPS_IO_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/snapshot_mpi_output")

add_executable(write_io_samples WriteIoSamples.cpp)
target_link_libraries(write_io_samples PRIVATE trimps_io)
target_compile_options(write_io_samples PRIVATE -Wall -Wextra)
# Building test_io builds what the sample-reading tests below run.
add_dependencies(test_io write_io_samples)

set(io_sample_run_directory ${CMAKE_CURRENT_BINARY_DIR}/paraview_sample)
set(io_sample_json ${CMAKE_CURRENT_BINARY_DIR}/json_sample.json)
set(io_sample_3d_run_directory ${CMAKE_CURRENT_BINARY_DIR}/paraview_sample_3d)

add_test(NAME io_write_samples
         COMMAND write_io_samples ${io_sample_run_directory} ${io_sample_json} ${io_sample_3d_run_directory})
set_tests_properties(io_write_samples PROPERTIES LABELS io FIXTURES_SETUP io_samples TIMEOUT 60)

if(TRIMPS_PYTHON3)
  add_test(NAME io_json_python
           COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_json_python.py ${io_sample_json})
  set_tests_properties(io_json_python PROPERTIES LABELS io FIXTURES_REQUIRED io_samples TIMEOUT 60)
endif()

if(TRIMPS_PVPYTHON)
  # An absolute path, and a working directory that is not the run directory, so the check also
  # proves that the XDMF's relative HDF5 paths resolve against the XDMF file, not the current directory.
  add_test(NAME io_xdmf_paraview
           COMMAND ${TRIMPS_PVPYTHON} --force-offscreen-rendering
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf_paraview.py
                   ${io_sample_run_directory}/particles.xdmf ${io_sample_run_directory}/expected.json
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(io_xdmf_paraview PROPERTIES LABELS io FIXTURES_REQUIRED io_samples TIMEOUT 300)
  # The same for a 3D particle set: geometry XYZ, three-component vectors.
  add_test(NAME io_xdmf_paraview_3d
           COMMAND ${TRIMPS_PVPYTHON} --force-offscreen-rendering
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf_paraview.py
                   ${io_sample_3d_run_directory}/particles.xdmf ${io_sample_3d_run_directory}/expected.json
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(io_xdmf_paraview_3d PROPERTIES LABELS io FIXTURES_REQUIRED io_samples TIMEOUT 300)
endif()
