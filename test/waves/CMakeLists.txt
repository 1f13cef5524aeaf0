# Waves against linear theory (examples/waves/): the piston's regular waves in a flat flume and a
# closed tank's standing wave. The scripts' docstrings give each tolerance's basis.

# Flat flume (issue 5): period, wavenumber and height of the paddle's waves against first-order
# wavemaker theory, with MPS (l0 = h/20, dt = 0.5 ms, 5 s simulated; about 7.5 min on 2 ranks).
add_test(NAME flat_flume_first_order_np2
  COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_flat_flume.py $<TARGET_FILE:trimps>
          ${PROJECT_SOURCE_DIR}/examples/waves/flat_flume.yaml ${CMAKE_CURRENT_BINARY_DIR}/flat_flume MPS
          ${TRIMPS_MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} 2 ${TRIMPS_MPIEXEC_FLAGS})
set_tests_properties(flat_flume_first_order_np2 PROPERTIES LABELS "mpi;validation" PROCESSORS 2 TIMEOUT 900)

# Standing wave, MPS: the period within 6 % of linear theory at l0 = h/20. Basis: measured -4.6 % at
# h/20 and -3.1 % at h/40, an error that shrinks with l0. (CMPS and CMPS-HS miss by 8-10 % at both
# resolutions: README, "Known limitation".)
add_test(NAME standing_wave_period_mps
  COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_standing_wave.py $<TARGET_FILE:trimps>
          ${PROJECT_SOURCE_DIR}/examples/waves/standing_wave.yaml ${CMAKE_CURRENT_BINARY_DIR}/standing_wave MPS 0.06)
set_tests_properties(standing_wave_period_mps PROPERTIES LABELS "validation" TIMEOUT 600)
