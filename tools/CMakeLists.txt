# One folder per binary with a thin main.cpp. tools/common holds the shared skeleton every tool
# uses: the option table (CLI11), exit codes, one-line diagnostics and the tick-protocol loop.
# It is flag parsing and I/O, so it lives here and not in lib/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/common/CMakeLists.txt)
  add_subdirectory(common)
endif()

# The lib/ modules each tool needs besides common and io: a subset build (STRIDE_MODULES) skips
# the tools whose modules it lacks instead of failing to link them.
set(tool_modules_frames robot report viz)
set(tool_modules_simulate robot sim report)
set(tool_modules_map-fuse robot map)
set(tool_modules_map-score map)
set(tool_modules_footholds robot qp gait foothold)
set(tool_modules_com-plan robot qp gait motion)
set(tool_modules_wbc-step robot qp wbc)

file(GLOB tool_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS tool_dirs)
  get_filename_component(tool ${dir} NAME)
  if(tool STREQUAL "common" OR NOT EXISTS ${dir}/main.cpp)
    continue()
  endif()
  set(missing_module FALSE)
  foreach(module IN LISTS tool_modules_${tool})
    if(NOT module IN_LIST STRIDE_MODULES)
      set(missing_module TRUE)
    endif()
  endforeach()
  if(missing_module)
    message(STATUS "tools/${tool}: skipped (needs modules ${tool_modules_${tool}})")
    continue()
  endif()
  # Everything but main.cpp goes into ${tool}_objects, which the fuzz targets (tests/fuzz) link
  # too: they run a tool's code in-process without compiling it a second time.
  file(GLOB tool_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(REMOVE_ITEM tool_sources ${dir}/main.cpp)
  add_library(${tool}_objects OBJECT ${tool_sources})
  if(STRIDE_UNITY)  # see the build-time note in the top-level CMakeLists.txt
    set_target_properties(${tool}_objects PROPERTIES UNITY_BUILD ON
      UNITY_BUILD_BATCH_SIZE ${STRIDE_UNITY_BATCH_SIZE})
  endif()
  target_link_libraries(${tool}_objects PUBLIC stride stride_tool)
  if(STRIDE_USE_PCH)
    target_precompile_headers(${tool}_objects REUSE_FROM stride_tool)
  endif()
  add_executable(${tool} ${dir}/main.cpp)
  target_link_libraries(${tool} PRIVATE ${tool}_objects)
  # A tool's own extra link lines (map-fuse: PCD files through stride_pcd) sit in its folder and
  # apply to ${tool}_objects.
  if(EXISTS ${dir}/CMakeLists.txt)
    include(${dir}/CMakeLists.txt)
  endif()
  install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
