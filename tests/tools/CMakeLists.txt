# Tool tests: the real binaries run on small fixture streams, and the shared tool skeleton run
# in-process. Labelled sanitize so the sanitize preset runs them under ASan + UBSan. Each block
# needs its tools: a subset build (STRIDE_MODULES) may lack them.
if(TARGET frames)
  stride_add_gtest(NAME stride_test_tools_frames
    SOURCES
      frames_test.cpp
      tool_skeleton_test.cpp
      ${CMAKE_SOURCE_DIR}/tests/io/sample_frames.cpp
    LIBS stride_tool
    LABELS sanitize)
  target_compile_definitions(stride_test_tools_frames PRIVATE
    FRAMES_BINARY="$<TARGET_FILE:frames>")
  add_dependencies(stride_test_tools_frames frames)
  set_property(GLOBAL APPEND PROPERTY STRIDE_SANITIZE_TARGETS frames)
endif()

# map-fuse and map-score run as child processes on streams the tests make (tests/tools/map_*).
# They need lib/map; not labelled sanitize (that preset builds the stream layer only).
if("map" IN_LIST STRIDE_MODULES AND TARGET map-fuse AND TARGET map-score)
  stride_add_gtest(NAME stride_test_tools_map
    SOURCES map_fuse_test.cpp map_score_test.cpp map_streams.cpp
    LIBS opencv_core opencv_imgcodecs)
  target_compile_definitions(stride_test_tools_map PRIVATE
    MAP_FUSE_BINARY="$<TARGET_FILE:map-fuse>" MAP_SCORE_BINARY="$<TARGET_FILE:map-score>")
  add_dependencies(stride_test_tools_map map-fuse map-score)
endif()

# --robot with malformed and missing robot files, for every tool built in this tree that takes it.
if(TARGET frames)
  stride_add_gtest(NAME stride_test_tools_robot_flag SOURCES robot_flag_test.cpp)
  target_compile_definitions(stride_test_tools_robot_flag PRIVATE
    FRAMES_BINARY="$<TARGET_FILE:frames>")
  add_dependencies(stride_test_tools_robot_flag frames)
  foreach(tool simulate map-fuse footholds com-plan wbc-step)
    if(TARGET ${tool})
      string(TOUPPER ${tool} macro)
      string(REPLACE "-" "_" macro ${macro})
      target_compile_definitions(stride_test_tools_robot_flag PRIVATE
        ${macro}_BINARY="$<TARGET_FILE:${tool}>")
      add_dependencies(stride_test_tools_robot_flag ${tool})
    endif()
  endforeach()
endif()

# footholds runs as a child process on streams the test builds (tests/tools/footholds_test.cpp)
# and, when simulate is built, on a simulate --hold recording.
if(TARGET footholds)
  set(footholds_tests footholds_test.cpp)
  if(TARGET simulate)
    list(APPEND footholds_tests footholds_pipeline_test.cpp)
  endif()
  stride_add_gtest(NAME stride_test_tools_footholds SOURCES ${footholds_tests})
  target_compile_definitions(stride_test_tools_footholds PRIVATE
    FOOTHOLDS_BINARY="$<TARGET_FILE:footholds>")
  add_dependencies(stride_test_tools_footholds footholds)
  if(TARGET simulate)
    target_compile_definitions(stride_test_tools_footholds PRIVATE
      SIMULATE_BINARY="$<TARGET_FILE:simulate>")
    add_dependencies(stride_test_tools_footholds simulate)
  endif()
endif()

# com-plan runs as a child process on streams the test makes (the example robot, lib/gait's
# schedules and support polygons).
if(TARGET com-plan)
  stride_add_gtest(NAME stride_test_tools_com_plan SOURCES com_plan_test.cpp LIBS stride_tool)
  target_compile_definitions(stride_test_tools_com_plan PRIVATE
    COM_PLAN_BINARY="$<TARGET_FILE:com-plan>")
  add_dependencies(stride_test_tools_com_plan com-plan)
endif()

# frames report on simulate --hold records, the plot script and the sweep scripts
# (examples/plots, examples/pipelines), run as child processes.
if(TARGET frames AND TARGET simulate)
  stride_add_gtest(NAME stride_test_tools_report SOURCES report_test.cpp)
  target_compile_definitions(stride_test_tools_report PRIVATE
    FRAMES_BINARY="$<TARGET_FILE:frames>" SIMULATE_BINARY="$<TARGET_FILE:simulate>")
  add_dependencies(stride_test_tools_report frames simulate)
endif()

# wbc-step runs as a child process on streams the test makes, and under simulate in the closed
# loop (standing 10 s with a push: tests/tools/data/stand-push.yaml) when simulate is built.
if(TARGET wbc-step)
  stride_add_gtest(NAME stride_test_tools_wbc_step SOURCES wbc_step_test.cpp LIBS stride_tool)
  target_compile_definitions(stride_test_tools_wbc_step PRIVATE
    WBC_STEP_BINARY="$<TARGET_FILE:wbc-step>")
  add_dependencies(stride_test_tools_wbc_step wbc-step)
  if(TARGET simulate)
    target_compile_definitions(stride_test_tools_wbc_step PRIVATE
      SIMULATE_BINARY="$<TARGET_FILE:simulate>")
    add_dependencies(stride_test_tools_wbc_step simulate)
  endif()
endif()

# Every tool on hostile input and hostile outputs (tests/malformed-inputs.md, EPIPE, /dev/full,
# a closed stdout): needs every tool.
set(hostile_tools frames map-fuse map-score footholds com-plan wbc-step simulate)
set(hostile_ok ON)
foreach(tool IN LISTS hostile_tools)
  if(NOT TARGET ${tool})
    set(hostile_ok OFF)
  endif()
endforeach()
if(hostile_ok)
  stride_add_gtest(NAME stride_test_tools_hostile SOURCES hostile_test.cpp)
  foreach(tool IN LISTS hostile_tools)
    string(TOUPPER ${tool} macro)
    string(REPLACE "-" "_" macro ${macro})
    target_compile_definitions(stride_test_tools_hostile PRIVATE
      ${macro}_BINARY="$<TARGET_FILE:${tool}>")
    add_dependencies(stride_test_tools_hostile ${tool})
  endforeach()
endif()

# The example robots by their URDF alone and the per-robot example scenarios (parse and start).
if(TARGET frames AND TARGET simulate)
  stride_add_gtest(NAME stride_test_tools_example_robots SOURCES example_robots_test.cpp)
  target_compile_definitions(stride_test_tools_example_robots PRIVATE
    FRAMES_BINARY="$<TARGET_FILE:frames>" SIMULATE_BINARY="$<TARGET_FILE:simulate>")
  add_dependencies(stride_test_tools_example_robots frames simulate)
endif()

# Scale-out: examples/pipelines/sweep.sh --sshloginfile over two logins to a private sshd on a
# spare port (its own host key, config and authorized key in a temporary directory, stopped at
# the end); the CSV has the rows of the local sweep. Skipped, with the reason, when no sshd can
# be started here (exit 77).
if(TARGET frames AND TARGET simulate)
  add_test(NAME stride_tools_sweep_ssh
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_ssh.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/sweep-ssh)
  set_tests_properties(stride_tools_sweep_ssh PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                       LABELS "tools")
endif()
