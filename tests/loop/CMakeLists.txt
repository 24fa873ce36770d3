# Closed-loop tests: simulate with the whole controller pipeline on short scenarios, checked on
# frames report --json (no fall, hip-to-foot limits, distance, velocity tracking; never time).
if(TARGET simulate AND TARGET wbc-step AND TARGET com-plan AND TARGET footholds AND TARGET frames)
  set(tools $<TARGET_FILE_DIR:simulate>)
  # flat trot at 0.3 m/s for 3.5 s (1.05 m commanded; the gait starts at the next cycle).
  add_test(NAME stride_loop_flat_trot
    COMMAND ${CMAKE_COMMAND}
      -DSIMULATE=$<TARGET_FILE:simulate> -DFRAMES=$<TARGET_FILE:frames>
      -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/flat-trot-short.yaml
      "-DCONTROLLER=${tools}/footholds --no-terrain | ${tools}/com-plan | ${tools}/wbc-step"
      -DRECORD=${CMAKE_CURRENT_BINARY_DIR}/flat-trot-short.strd
      -DMIN_DISTANCE=0.6 -DMAX_VEL_RMS=0.15
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_loop.cmake)
  set_tests_properties(stride_loop_flat_trot PROPERTIES LABELS "loop" TIMEOUT 300)
endif()

# The whole perceptive pipeline (camera, map-fuse, map-score, terrain-aware footholds) on the
# example flat trot for 2.5 s, twice: it stands, starts trotting without a fall, and the two
# records are the same bytes (sensor noise and everything else seeded by the scenario).
if(TARGET simulate AND TARGET map-fuse AND TARGET map-score AND TARGET wbc-step
   AND TARGET com-plan AND TARGET footholds AND TARGET frames)
  set(tools $<TARGET_FILE_DIR:simulate>)
  add_test(NAME stride_loop_full_pipeline_deterministic
    COMMAND ${CMAKE_COMMAND}
      -DSIMULATE=$<TARGET_FILE:simulate> -DFRAMES=$<TARGET_FILE:frames>
      -DSCENARIO=${CMAKE_SOURCE_DIR}/examples/scenarios/flat-trot.yaml -DDURATION=2.5
      "-DCONTROLLER=${tools}/map-fuse | ${tools}/map-score | ${tools}/footholds | ${tools}/com-plan | ${tools}/wbc-step"
      -DRECORD=${CMAKE_CURRENT_BINARY_DIR}/flat-trot-full.strd
      -DMIN_DISTANCE=0.1 -DMAX_VEL_RMS=0.3 -DREPEAT=ON
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_loop.cmake)
  set_tests_properties(stride_loop_full_pipeline_deterministic PROPERTIES LABELS "loop"
    TIMEOUT 300)
endif()
