# End-to-end tests: deckbench on real and synthesized data, and the installed package.
include(${CMAKE_CURRENT_SOURCE_DIR}/regression_thresholds.cmake)
if(TARGET deckbench)
  add_test(NAME deckbench_eval_real_regression
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/eval_regression.sh $<TARGET_FILE:deckbench>
                   ${DECK_MIN_F1_REAL} ${CMAKE_CURRENT_BINARY_DIR}/e2e)
  set_tests_properties(deckbench_eval_real_regression PROPERTIES
    ENVIRONMENT "DECK_DEFAULT_DATASET_DIR=${DECK_DATASET_DIR}" SKIP_RETURN_CODE 77 LABELS "e2e;data")
  add_test(NAME deckbench_cli
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/deckbench_cli.sh $<TARGET_FILE:deckbench>
                   ${CMAKE_CURRENT_BINARY_DIR}/e2e/cli)
  set_tests_properties(deckbench_cli PROPERTIES LABELS "e2e")
  # What a new user trips over (issue #12): n/a instead of 1.000, no lost outputs, bad input
  # named, --track/--jobs/help.
  add_test(NAME deckbench_new_user
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/deckbench_new_user.sh $<TARGET_FILE:deckbench>
                   ${CMAKE_CURRENT_BINARY_DIR}/e2e/new_user)
  set_tests_properties(deckbench_new_user PROPERTIES LABELS "e2e")
endif()
add_test(NAME install_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/install_consumer.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/e2e/consumer)
set_tests_properties(install_consumer PROPERTIES LABELS "e2e;install" RUN_SERIAL TRUE)
