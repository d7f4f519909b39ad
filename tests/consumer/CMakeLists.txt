# A project that uses an installed deck, as a user's would.
cmake_minimum_required(VERSION 3.18)
project(deck_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(deck 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE deck::detector deck::io)
