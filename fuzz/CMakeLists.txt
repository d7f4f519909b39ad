# libFuzzer targets for deck's input boundaries. A project of its own that includes deck, so
# that the library is compiled with clang and coverage instrumentation:
#   CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz
#   build-fuzz/fuzz_detector fuzz/corpus/detector -max_total_time=60
# scripts/fuzz.sh does both and runs every target for a fixed time on the committed corpus.
cmake_minimum_required(VERSION 3.18)
project(deck_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with CXX=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g -DNDEBUG")

# Everything built here (deck's libraries included) carries coverage, ASan and UBSan; only the
# fuzz executables link libFuzzer's main.
set(_deck_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                     -fno-sanitize-recover=undefined)
add_compile_options(${_deck_fuzz_flags})
add_link_options(-fsanitize=address,undefined)

set(DECK_BUILD_TOOLS OFF CACHE BOOL "" FORCE)
set(DECK_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(DECK_BUILD_BENCH OFF CACHE BOOL "" FORCE)
set(DECK_INSTALL OFF CACHE BOOL "" FORCE)
set(DECK_WITH_MAVLINK ON CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. deck EXCLUDE_FROM_ALL)

function(deck_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_${name} PRIVATE -Wall -Wextra)
endfunction()

deck_fuzzer(detector LIBS deck::detector)
deck_fuzzer(annotations LIBS deck::io)
deck_fuzzer(image LIBS deck::io)
deck_fuzzer(video LIBS deck::io)
deck_fuzzer(mavlink LIBS deck::flight deck::autopilot_emulator)

# Writes the binary seeds of fuzz/corpus (run by hand; the seeds are committed).
add_executable(make_seeds ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE deck::synth opencv_imgcodecs opencv_imgproc opencv_videoio)
