# Driver-level tests: end-to-end validation through the library API.
trimps_add_gtest(test_hydrostatic_validation
  SOURCES HydrostaticValidationTest.cpp
  LIBS trimps_driver
  LABELS validation
  TIMEOUT 900)

trimps_add_gtest(test_wavemaker
  SOURCES WavemakerTest.cpp
  LIBS trimps_driver
  LABELS unit)

trimps_add_gtest(test_wavemaker_flume
  SOURCES WavemakerFlumeTest.cpp
  LIBS trimps_driver
  LABELS validation
  TIMEOUT 600)

trimps_add_gtest(test_sensors
  SOURCES SensorsTest.cpp
  LIBS trimps_driver
  LABELS validation
  TIMEOUT 600)

# 1 rank against 2 and 3 ranks (oversubscribed), and run-to-run determinism, on a small hydrostatic
# tank (50 steps) and a small dam break whose front crosses rank boundaries and hits the right wall,
# where its sensors sit (200 steps). Arguments after the rank count: pressure tolerance (relative to
# the largest pressure; also for sensor pressures and forces, relative to the column's largest
# value), position tolerance [m] (also for surface gauges and the front), least number of
# migrations. Basis: CG stops at a relative residual of 1e-8, so the pressures of two rank counts
# differ by about that per step (measured on the tank: 1.3e-9 of the largest pressure, 1.6e-12 m,
# after 50 steps); in the dam break the differences grow with the flow and the impact (measured on
# 3 ranks after 200 steps: 3.2e-7 and 1.4e-8 m). The tolerances, 1e-6 / 1e-9 m and 1e-5 / 1e-6 m,
# leave a factor of about 30 or more above those and sit far below any physical effect (l0 = 8 mm).
foreach(ranks 2 3)
  add_test(NAME compare_ranks_tank_np${ranks}
    COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_ranks.py $<TARGET_FILE:trimps>
            ${CMAKE_CURRENT_SOURCE_DIR}/small_tank.yaml ${CMAKE_CURRENT_BINARY_DIR}/compare_ranks_tank_np${ranks}
            ${ranks} 1e-6 1e-9 0 ${TRIMPS_MPIEXEC} ${TRIMPS_MPIEXEC_FLAGS})
  add_test(NAME compare_ranks_dam_break_np${ranks}
    COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_ranks.py $<TARGET_FILE:trimps>
            ${CMAKE_CURRENT_SOURCE_DIR}/small_dam_break.yaml ${CMAKE_CURRENT_BINARY_DIR}/compare_ranks_dam_break_np${ranks}
            ${ranks} 1e-5 1e-6 50 ${TRIMPS_MPIEXEC} ${TRIMPS_MPIEXEC_FLAGS})
  set_tests_properties(compare_ranks_tank_np${ranks} compare_ranks_dam_break_np${ranks} PROPERTIES
                       LABELS "mpi;validation" PROCESSORS ${ranks} TIMEOUT 600)
endforeach()

# The README's case-file reference is generated from the schema: keep them equal.
add_test(NAME readme_case_reference
  COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_reference.py $<TARGET_FILE:trimps>
          ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(readme_case_reference PROPERTIES LABELS "cli")
