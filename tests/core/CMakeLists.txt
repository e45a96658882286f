# Core libraries (CUnit) and the dock-sim program (CTest, via the binary).
dock_add_cunit_test(test_plant test_plant.c)
target_link_libraries(test_plant PRIVATE dock_plant dock_plant_sensors)
dock_add_cunit_test(test_components test_components.c)
target_link_libraries(test_components PRIVATE dock_impedance dock_latch_monitor dock_gnc dock_common)
dock_add_cunit_test(test_paper test_paper.c)
target_link_libraries(test_paper PRIVATE dock_sim)
# The one gnuplot runner (dock-sim's and dock-explore's figures), against a fake gnuplot
dock_add_cunit_test(test_gnuplot test_gnuplot.c)
target_link_libraries(test_gnuplot PRIVATE dock_sim)
target_compile_definitions(test_gnuplot PRIVATE WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")

# dock-sim, as a user runs it.
set(SIM $<TARGET_FILE:dock-sim>)
set(EXPECT_EXIT sh ${CMAKE_SOURCE_DIR}/tests/expect_exit.sh)
set(SCEN ${CMAKE_SOURCE_DIR}/scenarios)

add_test(NAME sim_default_is_case_F_with_planner_velocity
         COMMAND ${EXPECT_EXIT} --stdout-regex "U +0\\.556187 m/s \\(planner's U_cmd\\)" 0 "" ${SIM})
add_test(NAME sim_case_A_file_rebounds
         COMMAND ${EXPECT_EXIT} --stdout-regex "verdict +REBOUND" 0 "" ${SIM} --scenario ${SCEN}/case_A.ini)
add_test(NAME sim_case_F_file_at_0_7_latches_first_impact
         COMMAND ${EXPECT_EXIT} --stdout-regex "verdict +LATCHED_FIRST_IMPACT" 0 ""
                 ${SIM} --scenario ${SCEN}/case_F.ini --set U=0.7)
# Cases B-E: the verdict (README's table) and U+ against eq. 21 (dock-design) and Table 2 (1e-5 m/s).
foreach(cv B:NO_CAPTURE C:REBOUND D:NO_CAPTURE E:NO_CAPTURE)
  string(REPLACE ":" ";" cv ${cv})
  list(GET cv 0 c)
  list(GET cv 1 v)
  add_test(NAME sim_case_${c}_file_matches_table_2
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_table2_case.sh ${SIM} $<TARGET_FILE:dock-design>
                   ${SCEN}/case_${c}.ini ${v} 1e-5)
  set_tests_properties(sim_case_${c}_file_matches_table_2 PROPERTIES TIMEOUT 30)
endforeach()
# Warnings about the run itself (issue 15): case F's defaults, unit slips, the model's validity left
add_test(NAME sim_warns_case_F_defaults
         COMMAND ${EXPECT_EXIT} 0 "12 physical parameters at case F's values.*e_star = 1.*optimistic" ${SIM})
add_test(NAME sim_warns_drogue_through_base
         COMMAND ${EXPECT_EXIT} 0 "compressed by 0.619 m.*drogue passes through its base" ${SIM})
add_test(NAME sim_warns_theta_in_radians
         COMMAND ${EXPECT_EXIT} 0 "theta_deg = 0.78: a cone angle below 5 degrees" ${SIM} --set theta_deg=0.78 --set U=0.8)
add_test(NAME sim_warns_U_in_mm_per_s
         COMMAND ${EXPECT_EXIT} 0 "U = 12 m/s: above 5 m/s" ${SIM} --set U=12)
add_test(NAME sim_warns_base_through_probe
         COMMAND ${EXPECT_EXIT} 0 "stroke x2 - x1 reached -0.0154.*base passes through the probe" ${SIM} --set k_t=391.35 --set U=0.663)
add_test(NAME sim_given_mission_parameters_not_called_defaults
         COMMAND ${EXPECT_EXIT} --stdout-regex "LATCHED" 0 "at case F's values \\(r2y, theta_deg\\)" ${SIM} --set m1=900 --set m2=30
                 --set m3=18 --set m4=1200 --set k_t=400 --set b_t=1 --set k_ty=120 --set b_ty=0.5 --set K_i=2e4 --set e_star=0.9 --set U=0.8)
# summary.json's peak loads, strokes and contact durations against the rows and events (issue 15)
add_test(NAME sim_summary_loads_match_the_rows
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_loads.py ${SIM} ${CMAKE_CURRENT_BINARY_DIR}/loads --set U=0.303)
# The user's limits U_max, stroke_max and F_c_max: OK and FAILS as the rows say (issue 15, item 5)
add_test(NAME sim_limits_judged_from_the_rows
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_limits.py ${SIM} ${CMAKE_CURRENT_BINARY_DIR}/limits)
add_test(NAME sim_writes_identical_trajectories_twice
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/determinism
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_determinism.cmake)
add_test(NAME sim_plot_renders_every_figure
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plot
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plot.cmake)

# Bad input: exit 2 and one line naming the problem.
set(bad_inputs
    "unknown_name|unknown parameter 'm7'|--set^m7=1"
    "not_a_number|m1 = 'heavy': not a number|--set^m1=heavy"
    "nan|m2 = 'nan': must be a finite number|--set^m2=nan"
    "negative_mass|m3 = -20: out of range|--set^m3=-20"
    "zero_mass|m4 = 0: out of range|--set^m4=0"
    "zero_stiffness|k_t = 0: out of range|--set^k_t=0"
    "negative_stiffness|k_ty = -1: out of range|--set^k_ty=-1"
    "theta_0|theta_deg = 0: out of range \\(0, 90\\)|--set^theta_deg=0"
    "theta_90|theta_deg = 90: out of range|--set^theta_deg=90"
    "e_star_0|e_star = 0: out of range \\(0, 1|--set^e_star=0"
    "e_star_above_1|e_star = 1.01: out of range|--set^e_star=1.01"
    "missing_file|/nonexistent.ini: cannot open|--scenario^/nonexistent.ini"
    "malformed_line|bad_malformed.ini:3: malformed line|--scenario^${CMAKE_CURRENT_SOURCE_DIR}/bad_malformed.ini"
    "wrong_section|bad_section.ini:4: 'k_t' belongs in .target|--scenario^${CMAKE_CURRENT_SOURCE_DIR}/bad_section.ini"
    "file_nan|bad_nan.ini:3: m1 = 'NaN': must be a finite number|--scenario^${CMAKE_CURRENT_SOURCE_DIR}/bad_nan.ini"
    "both_K_i_and_t_imp|K_i and t_imp both given|--set^K_i=1e4^--set^t_imp=0.1"
    "set_without_value|--set: missing its value|--set"
    "unknown_option|unknown option '--frobnicate'|--frobnicate"
    "plot_without_out|--plot needs --out|--plot")
foreach(entry ${bad_inputs})
  string(REPLACE "^" ";" entry "${entry}")  # "^" separates arguments, "|" fields
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  list(SUBLIST parts 2 -1 args)
  add_test(NAME sim_rejects_${name} COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 "${regex}" ${SIM} ${args})
endforeach()

# docs/parameters.md is generated from the parameter table: it must not drift.
add_test(NAME docs_parameters_table_is_current
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DDOC=${CMAKE_SOURCE_DIR}/docs/parameters.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_parameters_doc.cmake)

# plan = refine: the simulated lowest first-impact latch velocity times U_margin, and it latches at impact 1.
add_test(NAME sim_refined_plan_latches_at_first_impact
         COMMAND ${EXPECT_EXIT} --stdout-regex "U +0\\.729452 m/s \\(planner's U_cmd\\)" 0 "" ${SIM} --set plan=refine)
add_test(NAME sim_refined_plan_verdict
         COMMAND ${EXPECT_EXIT} --stdout-regex "verdict +LATCHED_FIRST_IMPACT" 0 "" ${SIM} --set plan=refine)

# The actuator and thrust limits are always finite (issue 16, item 3): an unlimited one is bad input.
add_test(NAME sim_unlimited_actuator_force_is_refused
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 "F_c_max = 'inf': must be a finite number" ${SIM} --set F_c_max=inf)
add_test(NAME sim_unlimited_thrust_is_refused
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 "thrust_max = 1e12: out of range" ${SIM} --set thrust_max=1e12)
