cmake_minimum_required(VERSION 3.18)
project(deck VERSION 0.1.0 DESCRIPTION "Find, track and land on the deck of a moving vehicle"
        LANGUAGES CXX)

set(DECK_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(DECK_TOP_LEVEL ON)
endif()

option(DECK_BUILD_TOOLS "Build deckbench and the other tools" ${DECK_TOP_LEVEL})
option(DECK_BUILD_TESTS "Build the test suite" ${DECK_TOP_LEVEL})
option(DECK_BUILD_BENCH "Build the Google Benchmark suite" ${DECK_TOP_LEVEL})
option(DECK_INSTALL "Generate the install rules" ${DECK_TOP_LEVEL})
option(DECK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DECK_WERROR "Treat warnings as errors" OFF)
# deck::flight (the MAVLink companion core) and the autopilot emulator: their MAVLink headers are
# generated at build time by pymavlink's mavgen (cmake/DeckMavlink.cmake, scripts/setup.sh).
option(DECK_WITH_MAVLINK "Build the MAVLink companion and autopilot emulator" ${DECK_TOP_LEVEL})

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(DeckHelpers)
if(DECK_WITH_MAVLINK)
  include(DeckMavlink)
endif()

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio video)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Found here, once, so that their imported targets are visible to every folder.
find_package(Ceres REQUIRED)
find_package(VISP REQUIRED)

add_subdirectory(libdeck)
add_subdirectory(examples)  # guarded inside by DECK_BUILD_EXAMPLES (control module)
# Python bindings (deck._deck), only when built by scikit-build-core (`pip install .`).
if(SKBUILD)
  add_subdirectory(python)
endif()
if(DECK_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(DECK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DECK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(DECK_INSTALL)
  include(CMakePackageConfigHelpers)
  # Modules with extra dependencies append `find_dependency(...)` lines to this property.
  get_property(_deps GLOBAL PROPERTY DECK_EXTRA_FIND_DEPENDENCIES)
  string(REPLACE ";" "\n" DECK_EXTRA_FIND_DEPENDENCIES "${_deps}")
  install(EXPORT deckTargets NAMESPACE deck:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/deck)
  configure_package_config_file(cmake/deckConfig.cmake.in
                                ${CMAKE_CURRENT_BINARY_DIR}/deckConfig.cmake
                                INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/deck)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/deckConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/deckConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/deckConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/deck)
  install(DIRECTORY libdeck/include/deck DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
