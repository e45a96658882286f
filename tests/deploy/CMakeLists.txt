# Multi-host deployment and faults (issue 5, items 1-3): the avionics configs and the network
# namespace hosts (deploy/avionics/), fault detection and safe states, the recorder's bad ends.
# Each test is bounded (TIMEOUT), has its own DDS domain (70-79) and its own namespace prefix;
# the namespace tests need root (CI runs as root) and the packages of scripts/packages/deploy.txt.
set(DEP_BIN ${CMAKE_BINARY_DIR}/bin)
set(DEP_WORK ${CMAKE_CURRENT_BINARY_DIR})
set(DEP ${CMAKE_CURRENT_SOURCE_DIR})
set(SRC ${CMAKE_SOURCE_DIR})
# [ms] the command and sensor topics' liveliness lease (dds/dock_qos.h), [periods] the plant's
# command age bound (--max-command-age, default)
set(DEP_LEASE_MS 100)
set(DEP_BOUND 5)

# A sanitized build runs several times slower than the 100 ms lease assumes: its real-time tests
# keep every check of safety and outcome, with the timing windows of the normal build widened
# (DOCK_SANITIZED). A run that cannot show what it tests (an approach that a lease lapse of the
# loaded machine aborted before any kill) is a skip, in any build.
set(DEP_ENV "CYCLONEDDS_URI=")
if(DOCK_SANITIZE)
  set(DEP_ENV "CYCLONEDDS_URI=;DOCK_SANITIZED=1")
endif()
function(deploy_add_test name timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "dds;deploy" ENVIRONMENT "${DEP_ENV}"
                       SKIP_RETURN_CODE 77)
  # every deploy test kills, cuts or times something in real time (the kill tests assert the
  # safe state's 2-12 ms from outside): each runs alone, a neighbour's load would move its figures
  set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
endfunction()

deploy_add_test(deploy_four_namespace_hosts_unicast_case_F_matches_sim_no_multicast 90
                sh ${DEP}/four_hosts.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/four_hosts 70)
deploy_add_test(deploy_restarted_latch_monitor_resumes_run_matches_sim 60
                sh ${DEP}/restart_monitor.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/restart_monitor 71)
# a kill test's premise (commands flowing at the kill, no lease lapse before it) depends on timing
# on 2 shared cores: tests/retry_premise.sh runs it again when it failed, 3 tries at most
deploy_add_test(deploy_killed_controller_safe_state_within_lease_fault_abort 180
                sh ${SRC}/tests/retry_premise.sh 3 sh ${DEP}/kill_controller.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/kill_controller 72 ${DEP_LEASE_MS} before)
# the lease is the deployment's (--lease-ms, issue 10): a 300 ms lease detects after 300 ms
deploy_add_test(deploy_killed_controller_lease_300ms_fault_after_one_lease 180
                sh ${SRC}/tests/retry_premise.sh 3 sh ${DEP}/kill_controller.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/kill_controller_300 77 300 before)
deploy_add_test(deploy_killed_controller_after_contact_safe_state_no_abort 180
                sh ${SRC}/tests/retry_premise.sh 3 sh ${DEP}/kill_controller.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/kill_controller_after 69 ${DEP_LEASE_MS} after)
deploy_add_test(deploy_recorder_keeps_rows_when_plant_is_killed 60
                sh ${DEP}/recorder_bad_end.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/recorder_plant_kill 73 plant-kill)
deploy_add_test(deploy_recorder_sigterm_writes_whole_files 60
                sh ${DEP}/recorder_bad_end.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/recorder_sigterm 74 sigterm)
deploy_add_test(deploy_realtime_5pct_loss_on_command_link_safe_no_stale_command 90
                sh ${DEP}/loss_realtime.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/loss 75 5 ${DEP_BOUND})
# the deployment exactly as the installed units start it (issue 10): the documented fault response
deploy_add_test(deploy_as_installed_units_killed_controller_fault_within_lease 300
                sh ${SRC}/tests/retry_premise.sh 3 sh ${DEP}/as_units.sh ${SRC} ${PROJECT_BINARY_DIR} ${DEP_WORK}/as_units 79)
# a stalled plant under the shipped units, run as systemd runs them (tests/deploy/unit_runner.py:
# their own WatchdogSec=, Restart= and start limits): a stall the peers ride through completes; a
# longer one ends the run once, cleanly, and the restarted nodes wait for the next run
deploy_add_test(deploy_units_plant_stalled_1500ms_run_completes 240
                sh ${DEP}/units_stall.sh ${SRC} ${PROJECT_BINARY_DIR} ${DEP_WORK}/units_stall 190 1.5)
deploy_add_test(deploy_units_plant_stalled_4s_run_ends_once 240
                sh ${DEP}/units_stall.sh ${SRC} ${PROJECT_BINARY_DIR} ${DEP_WORK}/units_stall_4s 191 4)
# a restarted plant is a new run: never spliced into the old one, which ends interrupted
deploy_add_test(deploy_restarted_plant_realtime_new_run_old_one_interrupted 120
                sh ${DEP}/restart_plant.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/restart_plant_rt 227 realtime)
deploy_add_test(deploy_restarted_plant_lockstep_new_run_old_one_interrupted 120
                sh ${DEP}/restart_plant.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/restart_plant_ls 228 lockstep)
# Not in the sanitized build: what they judge is the units' policy (start-up wait, restarts, start
# limits), whose code the sanitized build runs in dds_node_waits_for_its_interface_then_joins and
# the stall tests above; three more minutes of sanitized runs would add no coverage.
if(NOT DOCK_SANITIZE)
  # boot order under the shipped units: a SIM host up 35 s before the others (the default wait is 30 s)
  deploy_add_test(deploy_units_sim_host_35s_early_run_completes 240
                  sh ${DEP}/units_boot_order.sh ${SRC} ${PROJECT_BINARY_DIR} ${DEP_WORK}/units_boot_order 194 35)
  # long cuts of the controller's link under the shipped units: the controller comes back
  deploy_add_test(deploy_units_controller_link_cut_5s_controller_comes_back 240
                  sh ${DEP}/units_cut.sh ${SRC} ${PROJECT_BINARY_DIR} ${DEP_WORK}/units_cut_5s 192 5)
  deploy_add_test(deploy_units_controller_link_cut_8s_controller_comes_back 240
                  sh ${DEP}/units_cut.sh ${SRC} ${PROJECT_BINARY_DIR} ${DEP_WORK}/units_cut_8s 193 8)
endif()
# a cut link longer than the participant lease (1 s in the role configs): ridden through (issue 10)
deploy_add_test(deploy_realtime_chaser_link_cut_1500ms_ridden_through 120
                sh ${DEP}/outage.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/outage 78 1.5 realtime)
deploy_add_test(deploy_lockstep_chaser_link_cut_1500ms_plant_waits_matches_sim 120
                sh ${DEP}/outage.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/outage_lockstep 80 1.5 lockstep)
deploy_add_test(deploy_netns_hosts_torn_down_on_failure_and_sigterm 90
                sh ${DEP}/netns_teardown.sh ${SRC} ${DEP_BIN} ${DEP_WORK}/teardown 76)
add_test(NAME deploy_netns_hosts_reap_a_killed_runs_namespaces COMMAND sh ${DEP}/netns_reap.sh ${SRC})
# alone, as every deploy_* test (docs/testing.md): it makes and deletes namespaces beside the runs
set_tests_properties(deploy_netns_hosts_reap_a_killed_runs_namespaces PROPERTIES TIMEOUT 30 LABELS deploy
                     SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# Restart and resume of every component (issue 10): kill one mid-run (SIGKILL; the recorder also
# SIGTERM), start a new one with the same arguments; judged from the recorder's files, dock-sim's
# and the other processes' exit statuses (tests/deploy/restart_component.sh). Domains 210-219.
set(RESTART sh ${DEP}/restart_component.sh ${SRC} ${DEP_BIN})
set(RST_CASE_A --set m1=40 --set m2=1500 --set m3=2000 --set m4=20 --set U=0.05)
deploy_add_test(deploy_restarted_impedance_lockstep_plant_waits_matches_sim 60
                ${RESTART} ${DEP_WORK}/restart_imp_ls 210 impedance lockstep KILL ${RST_CASE_A})
deploy_add_test(deploy_restarted_impedance_realtime_safe_then_fresh_commands 60
                ${RESTART} ${DEP_WORK}/restart_imp_rt 211 impedance realtime KILL --set approach=guided --set T=8)
deploy_add_test(deploy_restarted_gnc_lockstep_guided_matches_sim 60
                ${RESTART} ${DEP_WORK}/restart_gnc_ls 212 gnc lockstep KILL --set approach=guided --set T=8)
deploy_add_test(deploy_restarted_gnc_realtime_guided_same_hash_thrust_obeyed 60
                ${RESTART} ${DEP_WORK}/restart_gnc_rt 213 gnc realtime KILL --set approach=guided --set T=8)
deploy_add_test(deploy_restarted_recorder_sigkill_lockstep_appends_matches_sim 60
                ${RESTART} ${DEP_WORK}/restart_rec_kill_ls 214 recorder lockstep KILL ${RST_CASE_A})
deploy_add_test(deploy_restarted_recorder_sigterm_lockstep_appends_matches_sim 60
                ${RESTART} ${DEP_WORK}/restart_rec_term_ls 215 recorder lockstep TERM ${RST_CASE_A})
deploy_add_test(deploy_restarted_recorder_sigkill_realtime_appends_complete 60
                ${RESTART} ${DEP_WORK}/restart_rec_kill_rt 216 recorder realtime KILL --set approach=guided --set T=8)
# per-run folders (issue 12, item 2): the recorder in --runs mode makes the run's folder, named by
# PlantTruth step 0's source timestamp; killed and restarted with the same --runs, it finds that
# folder again and appends: one folder, byte-identical to dock-sim
deploy_add_test(deploy_restarted_recorder_sigkill_runs_folder_found_again_matches_sim 60
                ${RESTART} ${DEP_WORK}/restart_rec_runs 217 recorder-runs lockstep KILL ${RST_CASE_A})
