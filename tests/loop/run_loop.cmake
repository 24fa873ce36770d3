# Runs one closed loop (simulate with a controller pipeline) and checks its frames report:
#   cmake -DSIMULATE=... -DFRAMES=... -DSCENARIO=... -DCONTROLLER=... -DRECORD=...
#         -DMIN_DISTANCE=m -DMAX_VEL_RMS=m/s [-DDURATION=s] [-DREPEAT=ON] [-DREQUIRE_SUCCESS=ON]
#         -P run_loop.cmake
# With REPEAT, the same run is made a second time and the two records must be the same bytes
# (issue 9: same scenario and seed, byte-identical records). With REQUIRE_SUCCESS the report's
# success (the scenario's goal reached, no fall) must be true.
# The assertions are on the record (no fall, hip-to-foot limits, distance, velocity tracking),
# never on wall-clock time.
foreach(v SIMULATE FRAMES SCENARIO CONTROLLER RECORD MIN_DISTANCE MAX_VEL_RMS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_loop.cmake: -D${v}=... missing")
  endif()
endforeach()
# simulate exits 1 when the robot falls or misses the goal; the report says which.
set(duration_args)
if(DEFINED DURATION)
  set(duration_args --duration ${DURATION})
endif()
set(records ${RECORD})
if(REPEAT)
  list(APPEND records ${RECORD}.again)
endif()
foreach(record IN LISTS records)
  execute_process(
    COMMAND ${SIMULATE} --scenario ${SCENARIO} ${duration_args} --controller ${CONTROLLER}
            --record ${record}
    OUTPUT_FILE /dev/null ERROR_VARIABLE sim_err RESULT_VARIABLE sim_rc)
  if(NOT sim_rc EQUAL 0 AND NOT sim_rc EQUAL 1)
    message(FATAL_ERROR "simulate exited ${sim_rc}: ${sim_err}")
  endif()
endforeach()
if(REPEAT)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${RECORD} ${RECORD}.again
    RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "the same scenario and seed gave two different records: ${RECORD}, "
                        "${RECORD}.again")
  endif()
endif()
execute_process(COMMAND ${FRAMES} report --json ${RECORD}
  OUTPUT_VARIABLE report ERROR_VARIABLE report_err RESULT_VARIABLE report_rc)
if(NOT report_rc EQUAL 0)
  message(FATAL_ERROR "frames report exited ${report_rc}: ${report_err}")
endif()
message(STATUS "report: ${report}")
string(JSON fell GET "${report}" fell)
string(JSON violations GET "${report}" hip_foot_violations)
string(JSON distance GET "${report}" distance)
string(JSON vel_rms GET "${report}" vel_rms)
string(JSON success GET "${report}" success)
set(failures "")
if(REQUIRE_SUCCESS AND NOT success)
  list(APPEND failures "no success (the scenario's goal was not reached)")
endif()
if(fell)
  string(JSON why GET "${report}" fell_reason)
  list(APPEND failures "the robot fell (${why})")
endif()
if(NOT violations EQUAL 0)
  list(APPEND failures "${violations} hip-to-foot limit violations")
endif()
if(distance LESS MIN_DISTANCE)
  list(APPEND failures "distance ${distance} m < ${MIN_DISTANCE} m")
endif()
if(vel_rms GREATER MAX_VEL_RMS)
  list(APPEND failures "vel_rms ${vel_rms} m/s > ${MAX_VEL_RMS} m/s")
endif()
if(failures)
  string(REPLACE ";" "; " failures "${failures}")
  message(FATAL_ERROR "closed loop ${SCENARIO}: ${failures}")
endif()
