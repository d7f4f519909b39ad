# The loop a flight stack runs at camera rate: deck::servo + deck::mission on synthetic inputs.
# Its ctest entries (flight_loop_*) are in tests/CMakeLists.txt, section "servo / mission".
add_executable(deck_flight_loop main.cpp)
target_link_libraries(deck_flight_loop PRIVATE deck::servo deck::mission Eigen3::Eigen)
deck_set_warnings(deck_flight_loop)
