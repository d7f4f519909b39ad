# Example programs (owned by their modules). Built with the tools by default.
option(DECK_BUILD_EXAMPLES "Build the example programs" ${DECK_TOP_LEVEL})
if(NOT DECK_BUILD_EXAMPLES)
  return()
endif()
add_subdirectory(flight_loop)
