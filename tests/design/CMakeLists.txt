# The planner's design quantities (CUnit) and the dock-design program (CTest, via the binary).
dock_add_cunit_test(test_design test_design.c)
target_link_libraries(test_design PRIVATE dock_gnc)

set(DESIGN_PROG $<TARGET_FILE:dock-design>)
set(EXPECT_EXIT sh ${CMAKE_SOURCE_DIR}/tests/expect_exit.sh)
set(CHECK_JSON ${CMAKE_CURRENT_SOURCE_DIR}/check_design_json.cmake)

# --json: one object with every key of the contract, of the right type.
add_test(NAME design_cli_json_has_every_key_case_F
         COMMAND ${CMAKE_COMMAND} -DPROG=${DESIGN_PROG} -DEXPECT_FEASIBLE=true -P ${CHECK_JSON})
add_test(NAME design_cli_json_case_A_is_not_feasible
         COMMAND ${CMAKE_COMMAND} -DPROG=${DESIGN_PROG} -DEXPECT_FEASIBLE=false
                 "-DARGS=--set m1=40 --set m2=1500 --set m3=2000 --set m4=20" -P ${CHECK_JSON})
add_test(NAME design_cli_json_m2_for_e_I_is_a_number_when_reachable
         COMMAND ${EXPECT_EXIT} --stdout-regex [=["m2_for_e_I":[[:space:]]+3[0-9]\.]=] 0 ""
                 ${DESIGN_PROG} --json --set e_I_wanted=0.015)
add_test(NAME design_cli_json_m2_for_e_I_is_null_for_case_F
         COMMAND ${EXPECT_EXIT} --stdout-regex [=["m2_for_e_I":[[:space:]]+null]=] 0 "" ${DESIGN_PROG} --json)

# The table: case F numbers, one per line, with the verdicts.
add_test(NAME design_cli_table_case_F_gains
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[k_p +499\.968 +N/m +7 ]=] 0 "" ${DESIGN_PROG})
add_test(NAME design_cli_table_case_F_U_min
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[U_min_anchored +0\.503115 +m/s]=] 0 "" ${DESIGN_PROG})
add_test(NAME design_cli_table_verdict_feasible
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[^Verdict: feasible$]=] 0 "" ${DESIGN_PROG})

# A failing requirement is reported (exit 0), or fails the run with --strict (exit 1).
add_test(NAME design_cli_report_exits_0_when_U_below_U_min
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[2nd .*FAILS +U_planned = 0\.303]=] 0 ""
                 ${DESIGN_PROG} --set U=0.303)
add_test(NAME design_cli_strict_exits_1_when_U_below_U_min
         COMMAND ${EXPECT_EXIT} 1 "" ${DESIGN_PROG} --strict --set U=0.303)
add_test(NAME design_cli_strict_exits_1_for_case_A
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[1st .*FAILS +e_I = 0\.9809]=] 1 ""
                 ${DESIGN_PROG} --strict --set m1=40 --set m2=1500 --set m3=2000 --set m4=20)
add_test(NAME design_cli_strict_exits_0_for_case_F
         COMMAND ${EXPECT_EXIT} 0 "" ${DESIGN_PROG} --strict)

# Bad input: exit 2 and one line on stderr naming what was wrong.
add_test(NAME design_cli_rejects_negative_m1
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 [=[^dock-design: .*m1]=] ${DESIGN_PROG} --set m1=-5)
add_test(NAME design_cli_rejects_unknown_parameter
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 [=[^dock-design: .*nosuch]=] ${DESIGN_PROG} --set nosuch=1)
add_test(NAME design_cli_rejects_missing_scenario_file
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 [=[^dock-design: .*/nonexistent\.ini]=]
                 ${DESIGN_PROG} --scenario /nonexistent.ini)
add_test(NAME design_cli_rejects_unknown_option
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 [=[^dock-design: .*--bogus]=] ${DESIGN_PROG} --bogus)
add_test(NAME design_cli_rejects_set_without_value
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 [=[^dock-design: --set: missing]=] ${DESIGN_PROG} --json --set)

# Help.
add_test(NAME design_cli_help_documents_strict
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[--strict]=] 0 "" ${DESIGN_PROG} --help)
add_test(NAME design_cli_help_params_lists_the_table
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[^\| `m1` \| chaser \| kg]=] 0 "" ${DESIGN_PROG} --help-params)
