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

# The thesis' trot over the 14 cm step (Fig. 6.1, 6.3), up and back down, the whole scenario
# (16 s) with the whole perceptive pipeline: the goal beyond the step is reached without a
# fall and every stance leg stays within the hip-to-foot limits.
if(TARGET simulate AND TARGET map-fuse AND TARGET map-score AND TARGET wbc-step
   AND TARGET com-plan AND TARGET footholds AND TARGET frames)
  set(tools $<TARGET_FILE_DIR:simulate>)
  add_test(NAME stride_loop_step_14cm
    COMMAND ${CMAKE_COMMAND}
      -DSIMULATE=$<TARGET_FILE:simulate> -DFRAMES=$<TARGET_FILE:frames>
      -DSCENARIO=${CMAKE_SOURCE_DIR}/examples/scenarios/step-14cm.yaml
      "-DCONTROLLER=${tools}/map-fuse | ${tools}/map-score | ${tools}/footholds | ${tools}/com-plan | ${tools}/wbc-step"
      -DRECORD=${CMAKE_CURRENT_BINARY_DIR}/step-14cm.strd
      -DMIN_DISTANCE=3.0 -DMAX_VEL_RMS=0.15 -DREQUIRE_SUCCESS=ON
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_loop.cmake)
  set_tests_properties(stride_loop_step_14cm PROPERTIES LABELS "loop" TIMEOUT 600)
endif()

# The thesis' static walk over a slanted step (Fig. 6.2), the whole scenario (24 s), the whole
# perceptive pipeline: goal reached, no fall, hip-to-foot limits kept.
if(TARGET simulate AND TARGET map-fuse AND TARGET map-score AND TARGET wbc-step
   AND TARGET com-plan AND TARGET footholds AND TARGET frames)
  set(tools $<TARGET_FILE_DIR:simulate>)
  add_test(NAME stride_loop_slanted_step
    COMMAND ${CMAKE_COMMAND}
      -DSIMULATE=$<TARGET_FILE:simulate> -DFRAMES=$<TARGET_FILE:frames>
      -DSCENARIO=${CMAKE_SOURCE_DIR}/examples/scenarios/slanted-step.yaml
      "-DCONTROLLER=${tools}/map-fuse | ${tools}/map-score | ${tools}/footholds | ${tools}/com-plan | ${tools}/wbc-step"
      -DRECORD=${CMAKE_CURRENT_BINARY_DIR}/slanted-step.strd
      -DMIN_DISTANCE=1.8 -DMAX_VEL_RMS=0.1 -DREQUIRE_SUCCESS=ON
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_loop.cmake)
  set_tests_properties(stride_loop_slanted_step PROPERTIES LABELS "loop" TIMEOUT 600)
endif()
