# The CTest suite. test/ mirrors packages/: one folder per layer, plus the end-to-end checks of the
# program and the examples, and the header self-containment check (test/headers). Labels: unit,
# validation, cli, io, mpi, install, docs, build.
find_package(GTest REQUIRED)

# A GoogleTest executable whose main initialises MPI and Kokkos (test/common/TestMain.cpp).
# trimps_add_gtest(<name> SOURCES <files...> LIBS <targets...> [RANKS <n...>] [LABELS <labels...>])
# With RANKS the test is run once per rank count through mpirun (label mpi added).
function(trimps_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;RANKS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/test/common/TestMain.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test/common)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(NOT ARG_RANKS)
    set(ARG_RANKS 1)
  endif()
  foreach(n IN LISTS ARG_RANKS)
    set(labels ${ARG_LABELS})
    if(n EQUAL 1)
      set(test_name ${name})
      set(cmd $<TARGET_FILE:${name}>)
    else()
      set(test_name ${name}_np${n})
      set(cmd ${TRIMPS_MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} ${n} ${TRIMPS_MPIEXEC_FLAGS} $<TARGET_FILE:${name}>)
      list(APPEND labels mpi)
    endif()
    add_test(NAME ${test_name} COMMAND ${cmd})
    set_tests_properties(${test_name} PROPERTIES LABELS "${labels}" TIMEOUT ${ARG_TIMEOUT}
                         PROCESSORS ${n})
  endforeach()
endfunction()

# mpirun as root on these machines needs --allow-run-as-root; --oversubscribe lets a test use more
# ranks than cores.
set(TRIMPS_MPIEXEC ${MPIEXEC_EXECUTABLE})
set(TRIMPS_MPIEXEC_FLAGS --oversubscribe)
execute_process(COMMAND id -u OUTPUT_VARIABLE TRIMPS_UID OUTPUT_STRIP_TRAILING_WHITESPACE)
if(TRIMPS_UID STREQUAL "0")
  list(APPEND TRIMPS_MPIEXEC_FLAGS --allow-run-as-root)
endif()

find_program(TRIMPS_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(TRIMPS_PVPYTHON pvpython)

foreach(dir particles distribution neighbors operator solver io case driver dam_break geometry waves flip_through
            cli install headers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The documentation's relative links and images (README.md, docs/*.md, examples/*/README.md) point to
# files and headings that exist. A second; needs no build.
if(TRIMPS_PYTHON3)
  add_test(NAME docs_links
    COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs_links.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_links PROPERTIES LABELS "docs" TIMEOUT 60)
endif()

if(TRIMPS_ENABLE_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/CMakeLists.txt)
  add_subdirectory(benchmark)
endif()
