# Small helpers shared by every CMakeLists of the project.

# Warnings for the project's own targets.
function(deck_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(DECK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(DECK_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# deck_add_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Defines target deck_<name>, exported and aliased as deck::<name>.
function(deck_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(deck_${name} ${ARG_SOURCES})
  add_library(deck::${name} ALIAS deck_${name})
  set_target_properties(deck_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME deck_${name})
  target_include_directories(deck_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/libdeck/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(deck_${name} PRIVATE ${PROJECT_SOURCE_DIR}/libdeck/src)
  target_link_libraries(deck_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  deck_set_warnings(deck_${name})
  if(DECK_INSTALL)
    install(TARGETS deck_${name} EXPORT deckTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
endfunction()

# deck_test(<name> [LIBS ...] [LABELS ...]): builds tests/unit/<name>_test.cpp as a GoogleTest
# executable and registers its tests with ctest.
function(deck_test name)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS;SOURCES" ${ARGN})
  add_executable(${name}_test ${CMAKE_CURRENT_SOURCE_DIR}/unit/${name}_test.cpp ${ARG_SOURCES})
  target_link_libraries(${name}_test PRIVATE ${ARG_LIBS} GTest::gtest_main deck_test_support)
  deck_set_warnings(${name}_test)
  gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "unit;${ARG_LABELS}"
                       ENVIRONMENT "DECK_DATASET_DIR=${DECK_DATASET_DIR}")
endfunction()
