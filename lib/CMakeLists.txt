# libstride: every algorithm of the toolkit, one folder per stage. Each folder's CMakeLists.txt
# adds its sources with target_sources(stride PRIVATE ...) and its private dependencies; heavy
# libraries (PCL, Bullet, OpenCV, NLopt) are linked PRIVATE so they never reach public headers.
add_library(stride SHARED ${STRIDE_SCHEMA_SOURCES})
add_library(stride::stride ALIAS stride)
add_dependencies(stride stride_schema)
set_target_properties(stride PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                        EXPORT_NAME stride)
target_include_directories(stride PUBLIC
  $<BUILD_INTERFACE:${STRIDE_INCLUDE_DIR}>
  $<BUILD_INTERFACE:${STRIDE_GENERATED_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride PUBLIC Eigen3::Eigen flatbuffers::flatbuffers_shared)
target_compile_definitions(stride PUBLIC STRIDE_VERSION="${PROJECT_VERSION}")
# Eigen is parsed by nearly every source of libstride (~1.3 s each): parse it once (see the
# build-time note in the top-level CMakeLists.txt). Sources of other targets are not affected.
if(STRIDE_USE_PCH)
  target_precompile_headers(stride PRIVATE <Eigen/Dense> <vector> <string> <memory> <algorithm>
                                           <cmath>)
endif()

foreach(module IN LISTS STRIDE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module})
    install(DIRECTORY ${module}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/stride/${module}
            FILES_MATCHING PATTERN "*.hpp" PATTERN "detail" EXCLUDE)
  endif()
endforeach()

install(TARGETS stride EXPORT strideTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
