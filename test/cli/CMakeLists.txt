# End-to-end checks of the `trimps` program (label cli): exit codes, case-file error messages,
# the files a run writes. cli_tests.py holds the checks; each one is a CTest test of its own
# (cli_<name>), run in a fresh temporary directory. The list is read from `cli_tests.py --list`
# at configure time; editing the script re-runs CMake.
#   ctest --test-dir <build> -L cli --output-on-failure
#   /usr/bin/python3 test/cli/cli_tests.py --trimps <build>/src/trimps \
#       --example examples/hydrostatic/hydrostatic.yaml [NAME...]      (all one-rank checks)
if(NOT TRIMPS_PYTHON3)
  message(STATUS "TriMPS: no python3 found, the cli tests are skipped")
  return()
endif()

set(cli_script ${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${cli_script})
execute_process(COMMAND ${TRIMPS_PYTHON3} ${cli_script} --list
                OUTPUT_VARIABLE cli_checks RESULT_VARIABLE cli_list_result
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT cli_list_result EQUAL 0)
  message(FATAL_ERROR "test/cli: '${cli_script} --list' failed (${cli_list_result})")
endif()
string(REPLACE "\n" ";" cli_checks "${cli_checks}")

string(REPLACE ";" " " cli_mpiexec_flags "${TRIMPS_MPIEXEC_FLAGS}")
set(cli_command ${TRIMPS_PYTHON3} ${cli_script}
    --trimps $<TARGET_FILE:trimps>
    --example ${PROJECT_SOURCE_DIR}/examples/hydrostatic/hydrostatic.yaml
    --cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)

foreach(entry IN LISTS cli_checks)
  # "name" or "name|label,label"
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 check)
  set(labels cli)
  set(ranks 1)
  list(LENGTH parts n)
  if(n GREATER 1)
    list(GET parts 1 extra)
    string(REPLACE "," ";" extra "${extra}")
    list(APPEND labels ${extra})
  endif()
  if("mpi" IN_LIST labels)
    if(NOT TRIMPS_MPIEXEC)
      continue()
    endif()
    set(ranks 2)
    add_test(NAME cli_${check}
             COMMAND ${cli_command} --mpiexec ${TRIMPS_MPIEXEC} --numproc-flag=${MPIEXEC_NUMPROC_FLAG}
                     "--mpiexec-flags=${cli_mpiexec_flags}" ${check})
  else()
    add_test(NAME cli_${check} COMMAND ${cli_command} ${check})
  endif()
  set_tests_properties(cli_${check} PROPERTIES LABELS "${labels}" TIMEOUT 60 PROCESSORS ${ranks})
endforeach()

# The fuzz test (fuzz_cases.py): 400 mutants of the repository's case files, each run with --preview,
# two at a time, under a 10 s and a 4 GiB limit; every outcome must be exit 0 or exit 2 naming a key
# or a line with nothing written. Valid previews take 0.2-0.7 s (measured on 2 cores), so 10 s is a
# hang. The mutants that build a huge lattice (a spacing far below the case's, a coordinate or a layer
# count of thousands) must be refused as bad input by the particle-count limit, which under the
# 4 GiB cap allows about a million particles.
# Needs PyYAML (Debian's python3-yaml) to read the cases.
execute_process(COMMAND ${TRIMPS_PYTHON3} -c "import yaml" RESULT_VARIABLE cli_no_yaml OUTPUT_QUIET ERROR_QUIET)
if(cli_no_yaml EQUAL 0)
  add_test(NAME cli_fuzz_cases
           COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_cases.py --trimps $<TARGET_FILE:trimps>
                   --root ${PROJECT_SOURCE_DIR} --count 400 --jobs 2 --timeout 10 --memory-mb 4096)
  set_tests_properties(cli_fuzz_cases PROPERTIES LABELS cli TIMEOUT 900 PROCESSORS 2)
else()
  message(STATUS "TriMPS: no PyYAML for ${TRIMPS_PYTHON3}, cli_fuzz_cases is skipped")
endif()
