# dock-explore (issue 4): the search library (CUnit), the studies' determinism across threads and
# MPI ranks, SIGINT, bad input, and dock-design --refine / --robust.
set(EXPLORE $<TARGET_FILE:dock-explore>)
set(SIM $<TARGET_FILE:dock-sim>)
set(DESIGN $<TARGET_FILE:dock-design>)
set(EXPECT_EXIT sh ${CMAKE_SOURCE_DIR}/tests/expect_exit.sh)
set(IDENT sh ${CMAKE_CURRENT_SOURCE_DIR}/check_identical.sh)
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${WORK})

dock_add_cunit_test(test_explore test_explore.c)
target_link_libraries(test_explore PRIVATE dock_explore PkgConfig::CJSON)
target_compile_definitions(test_explore PRIVATE EXPLORE_PROG="${EXPLORE}" SIM_PROG="${SIM}" WORK_DIR="${WORK}")
add_dependencies(test_explore dock-explore dock-sim)

# Small but real versions of each study (fig4: 2 k_t x 1 mass pair x 4 k_f).
set(MC_ARGS montecarlo --set U=0.663 --runs 200 --seed 7 --disperse k_t=10% --disperse k_ty=10%
            --disperse m1=5% --disperse m2=5% --disperse m3=normal:5% --disperse m4=5%)
set(MAP_ARGS map --x U=0.55:0.75:21 --y k_f=100:1500:15)
set(FIG4_ARGS fig4 --kt 300:700:2 --m2 40:40:1 --m3 20:20:1 --kf-ratio 0.5:2:4 --golden 2)
set(MC_FILES "montecarlo.csv montecarlo.json montecarlo.png")
set(MAP_FILES "map.csv map.json map_eq28.csv map.png")
set(FIG4_FILES "fig4.csv fig4_curves.csv fig4.json fig4.png")

# The studies against independent computations: a probability known from the threshold, fig4's
# search against a brute-force scan, --robust against Monte Carlo at its answer (about 15 s)
add_test(NAME explore_studies_match_independent_computations
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_study_correctness.py ${CMAKE_BINARY_DIR}/bin ${WORK}/correctness)
set_tests_properties(explore_studies_match_independent_computations PROPERTIES TIMEOUT 300)
# --rerun I and --keep-runs: a run again, bit for bit, inside the study and through dock-sim --design;
# montecarlo.json's numbers read back to the CSV's doubles, with its provenance
add_test(NAME explore_montecarlo_rerun_reproduces_the_row_bit_for_bit
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_rerun.py ${CMAKE_BINARY_DIR}/bin ${WORK}/rerun)
set_tests_properties(explore_montecarlo_rerun_reproduces_the_row_bit_for_bit PROPERTIES TIMEOUT 120)
# Monte Carlo rows (verdict, loads, strokes) equal dock-sim runs of their draws
add_test(NAME explore_montecarlo_rows_equal_dock_sim_runs
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mc_rows.py ${CMAKE_BINARY_DIR}/bin ${WORK}/mc_rows)
set_tests_properties(explore_montecarlo_rows_equal_dock_sim_runs PROPERTIES TIMEOUT 120)
# docs/paper-figures.md: its table, threshold and figure-4 optimum re-run (about 10 s)
add_test(NAME docs_paper_readings_table_is_current
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_paper_readings.py ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin
                 ${WORK}/paper_readings)
set_tests_properties(docs_paper_readings_table_is_current PROPERTIES TIMEOUT 300)
# The README's Monte Carlo table and --robust sentence, re-run (about 30 s on 2 cores)
add_test(NAME explore_readme_montecarlo_figures_hold
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_montecarlo.py ${CMAKE_SOURCE_DIR}/README.md ${EXPLORE}
                 $<TARGET_FILE:dock-design> ${WORK}/readme_mc)
set_tests_properties(explore_readme_montecarlo_figures_hold PROPERTIES TIMEOUT 300)
add_test(NAME explore_montecarlo_same_seed_identical
         COMMAND ${IDENT} ${WORK}/mc_seed ${MC_FILES} -- ${EXPLORE} ${MC_ARGS} --threads 2 -- ${EXPLORE} ${MC_ARGS} --threads 2)
add_test(NAME explore_montecarlo_other_seed_differs
         COMMAND ${IDENT} --differ ${WORK}/mc_other montecarlo.csv -- ${EXPLORE} ${MC_ARGS} -- ${EXPLORE} ${MC_ARGS} --seed 8)
foreach(s MC MAP FIG4)
  string(TOLOWER ${s} l)
  add_test(NAME explore_${l}_1_vs_2_threads_identical
           COMMAND ${IDENT} ${WORK}/${l}_threads ${${s}_FILES} -- ${EXPLORE} ${${s}_ARGS} --threads 1
                   -- ${EXPLORE} ${${s}_ARGS} --threads 2)
endforeach()
add_test(NAME explore_fig6_writes_every_file
         COMMAND ${IDENT} ${WORK}/fig6 "fig6.csv fig6.json fig6.png" -- ${EXPLORE} fig6 -- ${EXPLORE} fig6 --threads 1)

# MPI: 1 vs 2 ranks, loopback and shared memory only.
find_program(MPIRUN mpirun)
# Open MPI keeps allocations of its own (op tables, dlopen'ed components) to the end of the
# process; LeakSanitizer would fail every MPI run of the sanitizer build on them. Leak checks
# stay on for every other test, and AddressSanitizer's other checks stay on here.
set(MPI_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
if(DOCK_SANITIZE)
  list(APPEND MPI_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:detect_stack_use_after_return=1")
endif()
if(TARGET dock-explore-mpi AND MPIRUN)
  set(MPI_RUN ${MPIRUN} --oversubscribe --mca btl self,vader --mca oob_tcp_if_include lo --mca btl_tcp_if_include lo)
  foreach(s MC MAP FIG4)
    string(TOLOWER ${s} l)
    add_test(NAME explore_${l}_mpi_1_vs_2_ranks_identical
             COMMAND ${IDENT} ${WORK}/${l}_mpi ${${s}_FILES}
                     -- ${MPI_RUN} -np 1 $<TARGET_FILE:dock-explore-mpi> ${${s}_ARGS}
                     -- ${MPI_RUN} -np 2 $<TARGET_FILE:dock-explore-mpi> ${${s}_ARGS})
    set_tests_properties(explore_${l}_mpi_1_vs_2_ranks_identical PROPERTIES ENVIRONMENT "${MPI_TEST_ENV}")
  endforeach()
  # The MPI build and the threaded build give the same bytes.
  add_test(NAME explore_mc_mpi_equals_threads
           COMMAND ${IDENT} ${WORK}/mc_mpi_thr ${MC_FILES} -- ${EXPLORE} ${MC_ARGS}
                   -- ${MPI_RUN} -np 2 $<TARGET_FILE:dock-explore-mpi> ${MC_ARGS})
  set_tests_properties(explore_mc_mpi_equals_threads PROPERTIES ENVIRONMENT "${MPI_TEST_ENV}")
  # The studies added for issue 15 item 5: 2 ranks give the threads' bytes (their slots hold only
  # numbers, so the exchange of bytes between ranks is sound)
  set(NEW_sensitivity sensitivity --tol 1e-4)
  set(NEW_delay delay --max-delay 2 --tol 1e-4)
  set(NEW_prob-u prob-u --U 0.6:0.7:3 --runs 20 --disperse k_t=10%)
  set(NEW_compare compare --case ${CMAKE_SOURCE_DIR}/scenarios/case_F.ini --case ${CMAKE_SOURCE_DIR}/scenarios/case_B.ini)
  set(NEW_prob-map prob-map --U 0.6:0.7:2 --y k_f=300:500:2 --runs 10 --disperse m3=5%)
  set(NEW_robust-kf robust-kf --kf 300:500:2 --runs 10 --disperse k_t=10%)
  foreach(s sensitivity delay prob-u compare prob-map robust-kf)
    add_test(NAME explore_${s}_mpi_equals_threads
             COMMAND ${IDENT} ${WORK}/${s}_mpi "${s}.csv ${s}.json" -- ${EXPLORE} ${NEW_${s}} --threads 2
                     -- ${MPI_RUN} -np 2 $<TARGET_FILE:dock-explore-mpi> ${NEW_${s}})
    set_tests_properties(explore_${s}_mpi_equals_threads PROPERTIES ENVIRONMENT "${MPI_TEST_ENV}")
  endforeach()
else()
  # without MPI the claim "byte-identical for any rank count" is untested: that fails, it is no skip
  add_test(NAME explore_mpi_1_vs_2_ranks_identical
           COMMAND sh -c "echo 'FAIL: MPI is not installed (libopenmpi-dev openmpi-bin, scripts/packages/explore.txt)'; exit 1")
endif()

# SIGINT keeps the finished rows.
add_test(NAME explore_sigint_keeps_finished_rows
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_sigint.sh ${EXPLORE} ${WORK}/sigint)

# dock-design --refine / --robust.
add_test(NAME design_refine_plans_from_the_first_impact_latch
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[U_first_latch +0\.663]=] 0 "" ${DESIGN} --refine)
add_test(NAME design_refine_json
         COMMAND ${EXPECT_EXIT} --stdout-regex [=["U_first_latch":[[:space:]]+0\.663]=] 0 "" ${DESIGN} --refine --json)
add_test(NAME design_robust_plans_above_refine
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_robust_above_refine.py ${DESIGN} 0.9 --runs 50
                 --disperse k_t=10% --disperse m3=5% --threads 2)
set_tests_properties(design_robust_plans_above_refine PROPERTIES TIMEOUT 120)

# The planner's verdict follows its own simulation (issue 15, item 5): after --refine it flies the
# search's U_cmd, and a given U the search rejects is NOT feasible; the user's limits OK or FAILS
add_test(NAME design_refine_plans_the_refined_velocity
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[2nd .*OK +U_planned = 0\.729452]=] 0 "" ${DESIGN} --refine)
add_test(NAME design_refine_rejects_a_velocity_its_search_rejects
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[^Verdict: NOT feasible$]=] 1 "" ${DESIGN} --refine --strict --set U=0.6)
add_test(NAME design_robust_not_found_is_not_feasible
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[^Verdict: NOT feasible$]=] 1 "" ${DESIGN} --robust 1 --runs 20
                 --disperse U=90% --strict --threads 2)
add_test(NAME design_limit_U_max_fails
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[U_max +FAILS: approach velocity U = 0\.556187 m/s > 0\.5 m/s]=] 1 ""
                 ${DESIGN} --strict --set U_max=0.5)
add_test(NAME design_limit_stroke_max_fails
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[stroke_max +FAILS: arm travel]=] 1 "" ${DESIGN} --strict --set stroke_max=0.3)
add_test(NAME design_limit_F_c_max_saturates
         COMMAND ${EXPECT_EXIT} --stdout-regex [=["limits_ok":[[:space:]]+false]=] 0 "" ${DESIGN} --json --set F_c_max=100)
add_test(NAME design_limits_ok_when_inside
         COMMAND ${EXPECT_EXIT} --stdout-regex [=[^Verdict: feasible$]=] 0 "" ${DESIGN} --strict --set U_max=0.6
                 --set stroke_max=0.45)
# The study fixes (issue 15, item 5): --robust with a U dispersion, nothing dispersed, absolute
# dispersions, the robust search's own draws, draws independent of the options' order, null for
# inf and NaN in every JSON, the Monte Carlo limits
add_test(NAME explore_study_fixes
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_study_fixes.py ${CMAKE_BINARY_DIR}/bin ${WORK}/fixes)
set_tests_properties(explore_study_fixes PROPERTIES TIMEOUT 300)
# montecarlo's nominal U is the one dock-sim flies (plan = refine: the refined U, not eq. 28's)
add_test(NAME explore_montecarlo_flies_dock_sims_velocity
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mc_flown_u.py ${CMAKE_BINARY_DIR}/bin ${WORK}/mc_flown_u)
set_tests_properties(explore_montecarlo_flies_dock_sims_velocity PROPERTIES TIMEOUT 120)
# The figures, from the scripts a fake gnuplot keeps: no enhanced text, units on every axis, the
# user's Monte Carlo axes, fig4 against k_f with eq. 28 and the paper's point on case F only
add_test(NAME explore_plots_label_units_and_names
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_plots.py ${EXPLORE} ${WORK}/plots)
set_tests_properties(explore_plots_label_units_and_names PROPERTIES TIMEOUT 120)

# The studies a design review had scripted by hand (issue 15, item 5), each against an independent
# computation: sensitivity's entries are dock-design --refine --set NAME=VALUE's thresholds
add_test(NAME explore_sensitivity_entries_are_refine_thresholds
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sensitivity.py ${CMAKE_BINARY_DIR}/bin ${WORK}/sensitivity)
set_tests_properties(explore_sensitivity_entries_are_refine_thresholds PROPERTIES TIMEOUT 120)
# delay: its thresholds are dock-design --refine's, impact 1 starts with 1/2 (m1 + m2) U^2, the energy
# balance closes (undamped) or dissipates (damped), and delay 0's energy change is dock-sim's rows'
add_test(NAME explore_delay_thresholds_and_energy_balance
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_delay.py ${CMAKE_BINARY_DIR}/bin ${WORK}/delay)
set_tests_properties(explore_delay_thresholds_and_energy_balance PROPERTIES TIMEOUT 120)
# prob-u: P(U) known from the threshold with U dispersed, run by run montecarlo's verdicts on the same
# draws, Wilson's intervals; with nothing dispersed P is the threshold's step and says so (about 10 s)
add_test(NAME explore_prob_u_matches_the_threshold_and_montecarlo
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_prob_u.py ${CMAKE_BINARY_DIR}/bin ${WORK}/prob_u)
set_tests_properties(explore_prob_u_matches_the_threshold_and_montecarlo PROPERTIES TIMEOUT 300)
# compare: a file beside itself gives identical rows; each of scenarios/ gives dock-design's and
# dock-sim's numbers alone, with a --set applied to every case and with plan = refine
add_test(NAME explore_compare_rows_equal_the_programs_alone
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.py ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR}/scenarios
                 ${WORK}/compare)
set_tests_properties(explore_compare_rows_equal_the_programs_alone PROPERTIES TIMEOUT 120)
# prob-map: each row is prob-u with its parameter set, each cell's P the one its threshold implies
add_test(NAME explore_prob_map_rows_are_prob_u
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_prob_map.py ${CMAKE_BINARY_DIR}/bin ${WORK}/prob_map)
set_tests_properties(explore_prob_map_rows_are_prob_u PROPERTIES TIMEOUT 300)
# robust-kf: each row is dock-design --robust P --set k_f=K; nothing dispersed gives the threshold
add_test(NAME explore_robust_kf_rows_are_design_robust
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_robust_kf.py ${CMAKE_BINARY_DIR}/bin ${WORK}/robust_kf)
set_tests_properties(explore_robust_kf_rows_are_design_robust PROPERTIES TIMEOUT 300)
# the new studies' figures (no enhanced text, a unit on every axis, each curve on its CSV column) and
# STUDY.json (null for what is not a finite number, provenance)
add_test(NAME explore_new_studies_figures_and_json
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_study_plots.py ${EXPLORE} ${CMAKE_SOURCE_DIR}/scenarios ${WORK}/study_plots)
set_tests_properties(explore_new_studies_figures_and_json PROPERTIES TIMEOUT 120)

# Bad input: one line, exit 2.
set(bad_inputs
    "unknown_study|unknown study 'fig5'|fig5"
    "unknown_param_x|unknown parameter 'k_z'|map^--x^k_z=1:2:3"
    "empty_range|is empty: HI < LO|map^--x^U=0.9:0.5:3"
    "zero_n|N = 0 must be a whole number|map^--y^k_f=100:200:0"
    "zero_runs|--runs '0'|montecarlo^--runs^0"
    "negative_dispersion|negative amount|montecarlo^--disperse^k_t=-10%"
    "unknown_dispersed|unknown parameter 'q'|montecarlo^--disperse^q=10%"
    "dispersion_out_of_range|outside the valid range of m3|montecarlo^--disperse^m3=150%"
    "same_axis_twice|vary the same parameter|map^--x^U=0.5:0.7:3^--y^U=0.5:0.7:3"
    "bad_scenario_set|unknown parameter 'zz'|fig6^--set^zz=1"
    "zero_threads|--threads '0'|map^--threads^0"
    "empty_kt|range '400:300:3' is empty|fig4^--kt^400:300:3"
    "value_out_of_range|m1 = -5: out of range|map^--x^m1=-5:10:3"
    "unknown_option|unknown option '--bogus'|map^--bogus^1"
    "another_studys_option|--runs is an option of montecarlo, not of fig4|fig4^--runs^5"
    "sens_unknown_vary|--vary: unknown parameter 'q'|sensitivity^--vary^q"
    "sens_vary_U|--vary U: U is what the threshold is|sensitivity^--vary^U"
    "sens_vary_choice|--vary contact: a choice, not a number|sensitivity^--vary^contact"
    "sens_vary_twice|--vary K_i: given twice|sensitivity^--vary^K_i^--vary^K_i"
    "sens_step_not_percent|--step '10': expected a percentage|sensitivity^--step^10"
    "sens_integer_step|it is an integer|sensitivity^--vary^control_delay_steps=1.5"
    "sens_bad_tol|--tol '0': expected a positive velocity|sensitivity^--tol^0"
    "sens_K_i_with_t_imp|--vary K_i: K_i and t_imp both given|sensitivity^--set^t_imp=0.1^--vary^K_i"
    "prob_u_zero_U|--U: values must be positive|prob-u^--U^0:1:3"
    "prob_u_empty_U|is empty: HI < LO|prob-u^--U^0.8:0.6:3"
    "prob_u_zero_runs|--runs '0'|prob-u^--runs^0"
    "prob_u_limit_dispersed|a user limit is a requirement|prob-u^--disperse^U_max=10%"
    "prob_u_U_out_of_range|U = 150: out of range|prob-u^--U^50:150:3"
    "prob_u_dispersion_out_of_range|outside the valid range of U|prob-u^--U^0.1:0.5:3^--disperse^U=0.2"
    "compare_no_case|compare needs at least one --case FILE|compare"
    "compare_csv_name|cannot be a CSV cell|compare^--case^a,b.ini"
    "prob_map_y_is_U|--y U: U is the map's other axis|prob-map^--y^U=0.5:0.7:3"
    "prob_map_y_integer|'control_delay_steps' is not a real number|prob-map^--y^control_delay_steps=0:4:5"
    "prob_map_y_out_of_range|k_f = -5: out of range|prob-map^--y^k_f=-5:100:3")
foreach(entry ${bad_inputs})
  string(REPLACE "^" ";" entry "${entry}")
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  list(SUBLIST parts 2 -1 args)
  add_test(NAME explore_rejects_${name}
           COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 "^dock-explore: .*${regex}" ${EXPLORE} ${args} --out ${WORK}/bad)
endforeach()
add_test(NAME design_rejects_bad_robust_P
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 "--robust '1.5'" ${DESIGN} --robust 1.5)
add_test(NAME design_rejects_disperse_without_robust
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 "--disperse needs --robust" ${DESIGN} --disperse k_t=10%)
