# Validation against experiment: the Martin & Moyce (1952) dam break (examples/dam_break/) with
# CMPS-HS at l0 = a/20, surge front within a band of the measured front for T <= 3, particles kept
# and finite, front non-decreasing. The band and its basis are in check_dam_break.py. About 5 s.
add_test(NAME dam_break_martin_moyce
  COMMAND ${TRIMPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_dam_break.py $<TARGET_FILE:trimps>
          ${PROJECT_SOURCE_DIR}/examples/dam_break/martin_moyce.yaml ${CMAKE_CURRENT_BINARY_DIR}/martin_moyce)
set_tests_properties(dam_break_martin_moyce PROPERTIES LABELS "validation" TIMEOUT 300)
