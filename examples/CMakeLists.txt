# Example programs (owned by their modules). Built with the tools by default.
# examples/flight_loop (a private stand-in world with hand-parsed options) was retired in favour of
# tools/deck_companion, which is the loop a flight stack runs (docs/flight-stack.md).
option(DECK_BUILD_EXAMPLES "Build the example programs" ${DECK_TOP_LEVEL})
