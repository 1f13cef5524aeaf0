# The coarse flip-through impact (examples/flip_through/, l0 = 8 mm) with MPS, CMPS-HS and enhanced on 2 ranks:
# both complete, the wall sensor sees an impact, CMPS-HS has fewer zero-pressure dropouts after
# t~ = 500 than MPS, enhanced has a dynamic impact and no dropout (check_flip_through.py says why each
# check). About ten minutes on 2 cores.
add_test(NAME flip_through_coarse_np2
  COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_flip_through.py $<TARGET_FILE:trimps>
          ${PROJECT_SOURCE_DIR}/examples/flip_through/flip_through.yaml
          ${PROJECT_SOURCE_DIR}/examples/flip_through/sizes.sh ${CMAKE_CURRENT_BINARY_DIR}/coarse
          ${TRIMPS_MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} 2 ${TRIMPS_MPIEXEC_FLAGS})
set_tests_properties(flip_through_coarse_np2 PROPERTIES LABELS "mpi;validation" PROCESSORS 2 TIMEOUT 1200)

# Regression: with MueLu's preconditioner reuse, this case (MPS) hung on 2 ranks at step 101, right after
# the first particle changed owner (docs/parallel.md, "The pressure solver"). 120 steps of the full-size flume
# take about 15 s; a hang runs into the timeout.
add_test(NAME flip_through_first_migration_np2
  COMMAND ${TRIMPS_MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} 2 ${TRIMPS_MPIEXEC_FLAGS} $<TARGET_FILE:trimps>
          ${PROJECT_SOURCE_DIR}/examples/flip_through/flip_through.yaml --quiet
          --output ${CMAKE_CURRENT_BINARY_DIR}/first_migration --overwrite --set method=MPS --set time/end=0.12
          --set "time/fine window/enabled=false")
set_tests_properties(flip_through_first_migration_np2 PROPERTIES LABELS "mpi" PROCESSORS 2 TIMEOUT 180)

# The stroke calibration's wave cutting (calibrate_stroke.wall_levels) on synthetic wall records
# with known crests and troughs: a second.
add_test(NAME flip_through_calibration_wall_levels
  COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_wall_levels.py)
set_tests_properties(flip_through_calibration_wall_levels PROPERTIES LABELS "validation" TIMEOUT 60)
