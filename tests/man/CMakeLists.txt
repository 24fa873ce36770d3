# Every man page renders with man -l and without groff warnings.
file(GLOB pages ${CMAKE_SOURCE_DIR}/man/man1/*.1 ${CMAKE_SOURCE_DIR}/man/man5/*.5)
foreach(page IN LISTS pages)
  get_filename_component(name ${page} NAME)
  add_test(NAME man.renders.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_man.sh ${page})
  set_tests_properties(man.renders.${name} PROPERTIES LABELS "docs")
endforeach()

# Every option a tool's --help prints is documented in its page (style.md: PDAL's hand-copied
# page lost three options). Subcommands per tool are listed here.
set(frames_subcommands cat select stats csv report mcap view make "make VelocityCommand" "make Event"
    "make RobotModel")
foreach(tool IN ITEMS frames simulate map-fuse map-score footholds com-plan wbc-step)
  if(TARGET ${tool} AND EXISTS ${CMAKE_SOURCE_DIR}/man/man1/${tool}.1)
    set(subs)
    if(tool STREQUAL "frames")
      set(subs ${frames_subcommands})
    endif()
    add_test(NAME man.options.${tool}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_options.sh $<TARGET_FILE:${tool}>
                     ${CMAKE_SOURCE_DIR}/man/man1/${tool}.1 ${subs})
    set_tests_properties(man.options.${tool} PROPERTIES LABELS "docs")
  endif()
endforeach()
