# The `stuntman` command line, run as a user would: each test checks the output and exit code.
set(cli $<TARGET_FILE:stuntman>)
set(d ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME cli_check_typo COMMAND bash ${d}/cli_test.sh check_typo ${cli} ${d})
add_test(NAME cli_check_ok COMMAND bash ${d}/cli_test.sh check_ok ${cli} ${d})
add_test(NAME cli_plugins COMMAND bash ${d}/cli_test.sh plugins ${cli} ${d})
add_test(NAME cli_run_error COMMAND bash ${d}/cli_test.sh run_error ${cli} ${d})
add_test(NAME cli_model COMMAND bash ${d}/cli_test.sh model ${cli} ${d})
add_test(NAME cli_dynamics COMMAND bash ${d}/cli_test.sh dynamics ${cli} ${d})
add_test(NAME cli_sweep COMMAND bash ${d}/cli_test.sh sweep ${cli} ${d})
set_tests_properties(cli_check_typo cli_check_ok cli_plugins cli_run_error cli_model cli_dynamics cli_sweep PROPERTIES
  LABELS cli ENVIRONMENT "STUNTMAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
