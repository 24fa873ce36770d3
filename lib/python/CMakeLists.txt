# The Python reader (lib/python/stride, README.md here): its sources, the classes `flatc
# --python` generates from formats/frame.fbs (stride.fb) and the schema table (stride/_schema.py)
# are put together in build/python, so `PYTHONPATH=build/python /usr/bin/python3` imports it from
# the build tree, and installed for Debian's python3.
set(STRIDE_PYTHON /usr/bin/python3 CACHE FILEPATH
    "The Python the reader is built and tested for (Debian's, with python3-flatbuffers and python3-numpy)")
if(NOT EXISTS ${STRIDE_PYTHON})
  message(STATUS "stride: ${STRIDE_PYTHON} not found, the Python reader is not built")
  return()
endif()
execute_process(COMMAND ${STRIDE_PYTHON} -c "import sys; print('%d.%d' % sys.version_info[:2])"
                OUTPUT_VARIABLE python_version OUTPUT_STRIP_TRAILING_WHITESPACE)
# Where Debian's python3 looks: /usr -> lib/python3/dist-packages, /usr/local ->
# lib/python3.X/dist-packages; any other prefix (~/.local, a venv) -> lib/python3.X/site-packages.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
elseif(CMAKE_INSTALL_PREFIX STREQUAL "/usr/local")
  set(default_dir lib/python${python_version}/dist-packages)
else()
  set(default_dir lib/python${python_version}/site-packages)
endif()
set(STRIDE_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING
    "Install folder of the Python package, relative to the prefix")

set(STRIDE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(out ${CMAKE_BINARY_DIR}/python/stride)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stride/*.py)
set(schema ${CMAKE_SOURCE_DIR}/formats/frame.fbs)
add_custom_command(
  OUTPUT ${out}/fb/Frame.py ${out}/_schema.py ${out}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${out}/fb
  # flatc writes stride/__init__.py too (empty); the package's own sources are copied after it.
  COMMAND ${FLATC} --python -o ${CMAKE_BINARY_DIR}/python ${schema}
  COMMAND ${CMAKE_COMMAND} -E copy ${sources} ${out}/
  COMMAND ${STRIDE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/gen_schema.py ${CMAKE_SOURCE_DIR}/formats
          ${out}/_schema.py
  DEPENDS ${schema} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/gen_schema.py
          ${CMAKE_SOURCE_DIR}/formats/field_tables.py
  COMMENT "flatc --python: the Python reader in build/python"
  VERBATIM)
add_custom_target(stride_python ALL DEPENDS ${out}/fb/Frame.py ${out}/_schema.py)
install(DIRECTORY ${out} DESTINATION ${STRIDE_PYTHON_INSTALL_DIR}
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
