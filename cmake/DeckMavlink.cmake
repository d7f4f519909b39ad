# MAVLink 2 C headers, generated at build time by mavgen from the message definitions (XML)
# shipped in the pymavlink wheel. Nothing is vendored: the headers live in the build folder.
#
#   deck_mavlink_generate(<target>)   adds the generation step and makes <target> (a library
#                                     or executable) depend on it and see the headers, privately
#                                     (the generated headers never appear in deck's public ones).
#
# The Python that runs mavgen: DECK_MAVGEN_PYTHON (cache) or, by default, the build venv that
# scripts/setup.sh creates (.venv-build at the repository root, scripts/requirements-build.txt),
# else the first python3 on PATH. It must `import pymavlink`; configuring fails with a message
# that says how to get it otherwise.
include_guard(GLOBAL)

set(_deck_default_mavgen_python "")
if(EXISTS "${PROJECT_SOURCE_DIR}/.venv-build/bin/python")
  set(_deck_default_mavgen_python "${PROJECT_SOURCE_DIR}/.venv-build/bin/python")
else()
  find_program(_deck_python3 NAMES python3 python)
  if(_deck_python3)
    set(_deck_default_mavgen_python "${_deck_python3}")
  endif()
endif()
set(DECK_MAVGEN_PYTHON "${_deck_default_mavgen_python}" CACHE FILEPATH
    "Python interpreter with pymavlink, used to generate the MAVLink C headers")
# A build folder configured before scripts/setup.sh made .venv-build caches a Python without
# pymavlink: move it to the build venv then, instead of failing on a stale cache entry.
if(DECK_MAVGEN_PYTHON AND NOT DECK_MAVGEN_PYTHON STREQUAL "${PROJECT_SOURCE_DIR}/.venv-build/bin/python"
   AND EXISTS "${PROJECT_SOURCE_DIR}/.venv-build/bin/python")
  execute_process(COMMAND "${DECK_MAVGEN_PYTHON}" -c "import pymavlink"
                  RESULT_VARIABLE _deck_rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT _deck_rc EQUAL 0)
    message(STATUS "deck: ${DECK_MAVGEN_PYTHON} has no pymavlink; using .venv-build instead")
    set(DECK_MAVGEN_PYTHON "${PROJECT_SOURCE_DIR}/.venv-build/bin/python" CACHE FILEPATH
        "Python interpreter with pymavlink, used to generate the MAVLink C headers" FORCE)
  endif()
endif()
# common.xml (with standard.xml and minimal.xml, which it includes): every message deck sends or
# reads is there, and both PX4 and ArduPilot accept them. Sources include <common/mavlink.h>.
set(DECK_MAVLINK_DIALECT "common")

if(NOT DECK_MAVGEN_PYTHON)
  message(FATAL_ERROR "deck: no Python found to run mavgen; run scripts/setup.sh (it creates "
                      ".venv-build with pymavlink) or pass -DDECK_MAVGEN_PYTHON=/path/to/python")
endif()
execute_process(
  COMMAND "${DECK_MAVGEN_PYTHON}" -c
          "import os, pymavlink; print(pymavlink.__version__ if hasattr(pymavlink, '__version__') else ''); print(os.path.dirname(pymavlink.__file__))"
  RESULT_VARIABLE _deck_rc OUTPUT_VARIABLE _deck_out ERROR_VARIABLE _deck_err
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _deck_rc EQUAL 0)
  message(FATAL_ERROR "deck: ${DECK_MAVGEN_PYTHON} cannot import pymavlink (needed to generate "
                      "the MAVLink headers). Run scripts/setup.sh, or "
                      "`${DECK_MAVGEN_PYTHON} -m pip install -r "
                      "${PROJECT_SOURCE_DIR}/scripts/requirements-build.txt`, or pass "
                      "-DDECK_MAVGEN_PYTHON=<python with pymavlink>.\n${_deck_err}")
endif()
string(REPLACE "\n" ";" _deck_out "${_deck_out}")
list(GET _deck_out -1 DECK_PYMAVLINK_DIR)
set(DECK_MAVLINK_XML "${DECK_PYMAVLINK_DIR}/dialects/v20/${DECK_MAVLINK_DIALECT}.xml")
if(NOT EXISTS "${DECK_MAVLINK_XML}")
  message(FATAL_ERROR "deck: ${DECK_MAVLINK_XML} not found in the pymavlink package")
endif()
file(GLOB DECK_MAVLINK_XML_ALL "${DECK_PYMAVLINK_DIR}/dialects/v20/*.xml")
message(STATUS "deck: MAVLink headers from ${DECK_MAVLINK_XML} (mavgen of ${DECK_MAVGEN_PYTHON})")

set(DECK_MAVLINK_INCLUDE_DIR "${CMAKE_BINARY_DIR}/generated/mavlink")
set(_deck_mavlink_stamp "${DECK_MAVLINK_INCLUDE_DIR}/${DECK_MAVLINK_DIALECT}/mavlink.h")
add_custom_command(
  OUTPUT "${_deck_mavlink_stamp}"
  COMMAND ${CMAKE_COMMAND} -E rm -rf "${DECK_MAVLINK_INCLUDE_DIR}"
  COMMAND "${DECK_MAVGEN_PYTHON}" -m pymavlink.tools.mavgen --lang=C --wire-protocol=2.0
          -o "${DECK_MAVLINK_INCLUDE_DIR}" "${DECK_MAVLINK_XML}"
  DEPENDS ${DECK_MAVLINK_XML_ALL}
  COMMENT "mavgen: MAVLink 2 C headers (${DECK_MAVLINK_DIALECT}.xml)"
  VERBATIM)
add_custom_target(deck_mavlink_headers DEPENDS "${_deck_mavlink_stamp}")

function(deck_mavlink_generate target)
  add_dependencies(${target} deck_mavlink_headers)
  # SYSTEM: the generated code takes addresses of packed members (-Waddress-of-packed-member).
  target_include_directories(${target} SYSTEM PRIVATE "${DECK_MAVLINK_INCLUDE_DIR}")
endfunction()
