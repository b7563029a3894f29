# End-to-end checks of the `flapsim` executable: exit codes and messages (see run_cli_test.sh).
set(CLI_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.sh)
set(CASES ${PROJECT_SOURCE_DIR}/cases/wing)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad)
