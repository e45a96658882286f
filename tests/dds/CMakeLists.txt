# The distributed stack over real Cyclone DDS on loopback (no mocked middleware).
# Each test has its own DDS domain id, so parallel ctest runs never cross-talk, and a TIMEOUT.

idlc_generate(TARGET dock_bad_types_gen FILES bad_types.idl)
add_executable(dock-bad-commander dock_bad_commander.c ${CMAKE_CURRENT_BINARY_DIR}/bad_types.c)
add_dependencies(dock-bad-commander dock_bad_types_gen)
target_include_directories(dock-bad-commander PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(dock-bad-commander PRIVATE dock_node)
add_executable(dock-health-spoofer dock_health_spoofer.c)
target_link_libraries(dock-health-spoofer PRIVATE dock_node)
add_executable(dock-foreign-flood dock_foreign_flood.c)
target_link_libraries(dock-foreign-flood PRIVATE dock_node)
add_executable(dock-forged-status dock_forged_status.c)
target_link_libraries(dock-forged-status PRIVATE dock_node)
add_executable(dock-live-probe dock_live_probe.c)
target_link_libraries(dock-live-probe PRIVATE dock_node)
# dock-plant with the sample check's force bound out of the way: the command guard's limit judged alone
add_executable(dock-plant-guard-only dock_plant_guard_only.c)
target_link_libraries(dock-plant-guard-only PRIVATE dock_plant_node)
target_link_options(dock-plant-guard-only PRIVATE -Wl,--wrap=dock_exec_input_add)
set_target_properties(dock-bad-commander dock-health-spoofer dock-foreign-flood dock-forged-status dock-live-probe
                      dock-plant-guard-only PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(DDS_BIN ${CMAKE_BINARY_DIR}/bin)
set(DDS_TBIN ${CMAKE_BINARY_DIR}/tests)
set(DDS_WORK ${CMAKE_CURRENT_BINARY_DIR})
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(EXPECT_EXIT sh ${CMAKE_SOURCE_DIR}/tests/expect_exit.sh)
set(CASE_A --set m1=40 --set m2=1500 --set m3=2000 --set m4=20 --set U=0.05)

# dds_add_test(NAME DOMAIN TIMEOUT COMMAND...): the domain id is the test's own. (ARGN drops empty
# arguments: give expect_exit.sh a real stderr regex.)
# DOCK_SANITIZED tells a timing check that every process is several times slower.
set(DDS_SANITIZED "")
if(DOCK_SANITIZE)
  set(DDS_SANITIZED ";DOCK_SANITIZED=1")
endif()
function(dds_add_test name domain timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  # CYCLONEDDS_URI unset: every process gets the loopback config from its flag or its built-in one
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS dds
                       ENVIRONMENT "CYCLONEDDS_URI=;DOCK_TEST_DOMAIN=${domain}${DDS_SANITIZED}")
  # A test that judges wall-clock timing (real time, the watchdog's beat) runs alone, so that a
  # neighbour's load on 2 cores cannot make its 100 ms lease lapse or its 1 ms periods slip
  if(name MATCHES "realtime|notify_systemd")
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()

add_test(NAME dds_topics_doc_matches_qos_table
         COMMAND sh ${HERE}/check_qos_doc.sh $<TARGET_FILE:dock-qos-table> ${CMAKE_SOURCE_DIR}/docs/dds-topics.md)
set_tests_properties(dds_topics_doc_matches_qos_table PROPERTIES TIMEOUT 10)

dds_add_test(dds_lockstep_case_A_matches_sim 50 120
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/case_A 50 -- ${CASE_A})
dds_add_test(dds_lockstep_case_F_U0303_matches_sim 51 120
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/case_F_0303 51 -- --set U=0.303)
dds_add_test(dds_lockstep_case_F_U07_matches_sim 52 120
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/case_F_07 52 -- --set U=0.7)
dds_add_test(dds_lockstep_guided_approach_matches_sim 53 120
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/guided 53 -- --set approach=guided)
dds_add_test(dds_lockstep_guided_case_A_backs_away_matches_sim 54 120
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/guided_A 54 --
             ${CASE_A} --set approach=guided --set T=8)
dds_add_test(dds_realtime_case_F_same_verdict_report_within_bounds 55 120
             sh ${HERE}/launch_vs_sim.sh verdict ${DDS_BIN} ${DDS_WORK}/realtime_F 55 --time realtime --)
dds_add_test(dds_realtime_writers_stay_alive_through_the_start_gate 107 120
             sh ${HERE}/start_liveliness.sh ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/start_liveliness 107)
dds_add_test(dds_realtime_recorder_waits_for_the_last_steps_late_command 118 120
             sh ${HERE}/last_answer.sh ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/last_answer 118)
dds_add_test(dds_late_recorder_gets_params_and_plan 56 120
             sh ${HERE}/late_recorder.sh ${DDS_BIN} ${DDS_WORK}/late_recorder 56)
dds_add_test(dds_killed_component_fails_launcher_and_is_named 57 90
             sh ${HERE}/kill_component.sh ${DDS_BIN} ${DDS_WORK}/kill 57 dock-impedance)
dds_add_test(dds_plant_rejects_nan_and_over_limit_commands 58 120
             sh ${HERE}/bad_commands.sh ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/bad_commands 58)
dds_add_test(dds_node_without_config_uses_builtin_loopback 59 30
             ${EXPECT_EXIT} 1 "dock-impedance: STARTING .*built-in loopback-only config"
             ${DDS_BIN}/dock-impedance --domain 59 --startup-timeout 1)
dds_add_test(dds_node_names_the_component_that_never_appears 63 30
             ${EXPECT_EXIT} 1 "no ScenarioParams within 1 s: dock-gnc never appeared on domain 63"
             ${DDS_BIN}/dock-impedance --domain 63 --startup-timeout 1)
dds_add_test(dds_node_sigterm_leaves_cleanly 60 30 sh ${HERE}/sigterm_node.sh ${DDS_BIN}/dock-plant 60)
# (its fixed folder removed first: dock-launch never overwrites a run's folder)
dds_add_test(dds_launch_with_avionics_config_on_loopback 61 120
             sh -c "rm -rf \"$1\" && shift && exec \"$@\"" sh ${DDS_WORK}/avionics
             env DOCK_IFADDR=127.0.0.1 DOCK_PEER_GNC=127.0.0.1 DOCK_PEER_CHASER=127.0.0.1
                 DOCK_PEER_TARGET=127.0.0.1 DOCK_PEER_SIM=127.0.0.1
             ${EXPECT_EXIT} --stdout-regex "verdict LATCHED_FIRST_IMPACT" 0 "dock-launch: starting the processes with .*cyclonedds-avionics.xml"
             ${DDS_BIN}/dock-launch --domain 61 --no-plot --dds-config ${CMAKE_SOURCE_DIR}/deploy/cyclonedds-avionics.xml
             --set U=0.7 --out ${DDS_WORK}/avionics)
# the four figures, as PNG files with their curves, from what the recorder received
dds_add_test(dds_launch_renders_plots 62 120
             ${CMAKE_COMMAND} -DCMD=${DDS_BIN}/dock-launch|--domain|62|--out|${DDS_WORK}/plots -DWORK=${DDS_WORK}/plots
             -P ${CMAKE_SOURCE_DIR}/tests/core/check_plot.cmake)
add_test(NAME dds_bad_domain_flag_is_refused
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 "--domain '999'" ${DDS_BIN}/dock-plant --domain 999)
add_test(NAME dds_launch_bad_scenario_is_refused_once
         COMMAND ${EXPECT_EXIT} --stderr-lines 1 2 "m1" ${DDS_BIN}/dock-launch --out ${DDS_WORK}/bad --set m1=-5)
set_tests_properties(dds_bad_domain_flag_is_refused dds_launch_bad_scenario_is_refused_once PROPERTIES TIMEOUT 10)

# plan = refine: dock-gnc plans the simulation-verified velocity, and the stack flies exactly it.
dds_add_test(dds_lockstep_refined_plan_matches_sim 49 180
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/refined 49 -- --set plan=refine)

# dock-launch --composed: the same components as threads of one process (issue 9, item 4).
dds_add_test(dds_composed_case_A_matches_sim 45 120
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/composed_A 45 --composed -- ${CASE_A})
dds_add_test(dds_composed_case_F_U0303_matches_sim 46 120
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/composed_F_0303 46 --composed -- --set U=0.303)
dds_add_test(dds_composed_case_F_U07_matches_sim 47 120
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/composed_F_07 47 --composed -- --set U=0.7)
dds_add_test(dds_composed_guided_approach_matches_sim 48 120
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/composed_guided 48 --composed -- --set approach=guided)

# A long settle after capture: the captured link's load cell reads a pull (F_ix < 0), which the
# ProbeSensor check once refused, making the DDS run diverge from dock-sim (issue 16, item 8).
dds_add_test(dds_lockstep_long_settle_matches_sim 41 180
             sh ${HERE}/launch_vs_sim.sh identical ${DDS_BIN} ${DDS_WORK}/long_settle 41 -- --set U=0.7 --set settle_time=8)

# Hostile peers (issue 16): step numbers from the wire, duplicates, a second writer.
dds_add_test(dds_hostile_step_numbers_lockstep_refused 42 120
             sh ${HERE}/hostile_commands.sh steps-lockstep ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/hostile_lockstep 42)
dds_add_test(dds_hostile_step_numbers_realtime_plant_survives 43 120
             sh ${HERE}/hostile_commands.sh steps-realtime ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/hostile_realtime 43)
dds_add_test(dds_second_actuator_writer_refused_and_reported 44 120
             sh ${HERE}/hostile_commands.sh second-writer ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/second_writer 44)
# the real controller's lease lapses (SIGSTOP 0.4 s) with the second writer matched: no take-over
dds_add_test(dds_second_actuator_writer_no_takeover_after_lease_lapse 224 120
             sh ${HERE}/hostile_commands.sh second-writer-lapse ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/second_writer_lapse 224)
# A writer present before the run, one joining during the controller's lapse, twelve beside it
# at a lapse: the commands are bound to the participant proven as dock-impedance (domains 175-177)
dds_add_test(dds_prestart_writer_never_commands_the_actuator 175 180
             sh ${HERE}/hostile_commands.sh prestart-writer ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/prestart_writer 175)
dds_add_test(dds_postlapse_writer_never_commands_the_actuator 176 180
             sh ${HERE}/hostile_commands.sh postlapse-writer ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/postlapse_writer 176)
dds_add_test(dds_twelve_writers_at_a_lapse_never_command_the_actuator 177 240
             sh ${HERE}/hostile_commands.sh twelve-writers-lapse ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/twelve_writers 177)
dds_add_test(dds_second_actuator_writer_refused_in_realtime 37 120
             sh ${HERE}/hostile_commands.sh second-writer-realtime ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/second_writer_rt 37)
# The plant's second barriers reached with the first out of the way (second_barriers.sh): the
# command guard's actuator limit judging the real controller's commands (the sample check's force
# bound moved aside in dock-plant-guard-only), and its duplicate rule judging the obeyed writer's
# second command for a step (domains 173, 174)
dds_add_test(dds_guard_force_limit_refuses_real_commands_with_check_out_of_the_way 173 180
             sh ${HERE}/second_barriers.sh force-limit ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/barrier_force_limit 173)
dds_add_test(dds_guard_refuses_obeyed_writers_duplicate_run_unchanged 174 120
             sh ${HERE}/second_barriers.sh duplicate ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/barrier_duplicate 174)
# issue 28, items 3 and 5: 17 copies a step from a refused command writer; a forged LatchStatus
# writer's run_complete (domains 171, 172)
dds_add_test(dds_refused_writer_copies_never_push_the_real_command_out 171 150
             sh ${HERE}/hostile_commands.sh second-writer-copies ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/second_writer_copies 171)
dds_add_test(dds_forged_latch_status_never_ends_the_run 172 150
             sh ${HERE}/hostile_commands.sh forged-status ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/forged_status 172)
dds_add_test(dds_forged_latch_status_never_steers_the_gnc 178 150
             sh ${HERE}/hostile_commands.sh forged-status-guided ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/forged_status_guided 178)
dds_add_test(dds_spoofed_health_ignored_and_reported 39 120
             sh ${HERE}/spoofed_health.sh during ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/spoofed_health 39)
# a user's CYCLONEDDS_URI naming lo is used alone, not with the launcher's loopback file added
# (five processes and --composed, each byte-identical to dock-sim; domain 186)
dds_add_test(dds_users_cyclonedds_uri_used_alone_matches_sim 186 240
             sh ${HERE}/user_config_alone.sh ${DDS_BIN} ${CMAKE_SOURCE_DIR} ${DDS_WORK}/user_config_alone 186)
# a node whose interface is not there yet keeps trying under --startup-timeout 0 (the units)
dds_add_test(dds_node_waits_for_its_interface_then_joins 226 60
             sh ${HERE}/wait_for_interface.sh ${DDS_BIN} ${DDS_WORK}/wait_for_interface 226)
# the domain locks are every user's: root first under umask 022, then nobody (issue 24, item 7; domain 189)
dds_add_test(dds_launch_locks_shared_by_users 189 120
             sh ${HERE}/lock_shared_by_users.sh ${DDS_BIN} ${DDS_WORK}/lock_shared_by_users 189)
# claims naming dock-impedance, 16 a millisecond from before the start: the real RUNNING is never
# pushed out of the start gate's view (each writer's newest kept, dock_health_ledger.h; domain 185)
dds_add_test(dds_health_claims_before_start_never_deny_it 185 120
             sh ${HERE}/spoofed_health.sh before ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/spoofed_health_before_start 185)
# a commands' writer whose participant publishes no health: the recorder cannot know it hears it
dds_add_test(dds_recorder_waits_to_hear_the_commands_writer 121 120
             sh ${HERE}/split_commander.sh ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/split_commander 121)
dds_add_test(dds_flood_detected_and_reported 38 120
             sh ${HERE}/hostile_commands.sh flood ${DDS_BIN} ${DDS_TBIN} ${DDS_WORK}/flood 38)
# Concurrent default runs (issue 10): no --domain, so they claim domains 0-31 of this host.
# Faults apart from noise in the log, with sd-daemon priorities (issue 10, issue 11 item 3).
dds_add_test(dds_log_fault_free_realtime_run_nothing_above_notice 197 120
             sh ${HERE}/log_levels.sh quiet ${DDS_BIN} ${DDS_WORK}/log_quiet 197)
dds_add_test(dds_log_killed_controller_safe_state_warning_fault_err 198 120
             sh ${HERE}/log_levels.sh fault ${DDS_BIN} ${DDS_WORK}/log_fault 198)
# every failure line at error priority, a lockstep run nothing at warning or above (issue 24, item 5; domain 187)
dds_add_test(dds_failure_lines_at_error_priority 187 120
             sh ${HERE}/log_levels.sh failures ${DDS_BIN} ${DDS_WORK}/log_failures 187)
# Two dockings on one domain (issue 10): each docking's endpoints in their own partition.
dds_add_test(dds_two_dockings_one_domain_lockstep_match_sim 195 180
             sh ${HERE}/two_dockings.sh lockstep ${DDS_BIN} ${DDS_WORK}/two_dockings_lockstep 195)
dds_add_test(dds_two_dockings_one_domain_realtime_loss_is_per_docking 196 120
             sh ${HERE}/two_dockings.sh realtime ${DDS_BIN} ${DDS_WORK}/two_dockings_realtime 196)
add_test(NAME dds_two_concurrent_default_runs_complete_and_match_sim
         COMMAND sh ${HERE}/concurrent_runs.sh ${DDS_BIN} ${DDS_WORK}/concurrent)
set_tests_properties(dds_two_concurrent_default_runs_complete_and_match_sim PROPERTIES TIMEOUT 120 LABELS dds
                     ENVIRONMENT "CYCLONEDDS_URI=" RUN_SERIAL TRUE)

# Signals mid-run (issue 10): SIGINT/SIGTERM to dock-launch itself (exit 3, no process left, the
# files whole and marked stopped_by_signal) and SIGTERM to the plant mid-step (exit 3, named by
# dock-launch, which stops the others and exits 1), in lockstep and in real time.
dds_add_test(dds_sigint_to_launch_lockstep_no_process_left_files_marked 200 120
             sh ${HERE}/signals.sh launch INT lockstep ${DDS_BIN} ${DDS_WORK}/sig_launch_int_lockstep 200)
dds_add_test(dds_sigterm_to_launch_realtime_no_process_left_files_marked 201 120
             sh ${HERE}/signals.sh launch TERM realtime ${DDS_BIN} ${DDS_WORK}/sig_launch_term_realtime 201)
dds_add_test(dds_sigterm_to_plant_mid_step_lockstep_exit_3_others_stopped 202 120
             sh ${HERE}/signals.sh plant TERM lockstep ${DDS_BIN} ${DDS_WORK}/sig_plant_lockstep 202)
dds_add_test(dds_sigterm_to_plant_mid_step_realtime_exit_3_others_stopped 203 120
             sh ${HERE}/signals.sh plant TERM realtime ${DDS_BIN} ${DDS_WORK}/sig_plant_realtime 203)

# Recorder gaps (issue 10): the main job (./scripts/demo.sh's dock-launch run of case F) reports no
# gap; a recorder stopped (SIGSTOP) mid-run until its loss is certain (recorder_gaps.sh) reports it.
dds_add_test(dds_main_job_case_F_recorder_reports_no_gap 204 120
             sh ${HERE}/recorder_gaps.sh none ${DDS_BIN} ${DDS_WORK}/gaps_main_job 204)
dds_add_test(dds_stopped_recorder_latch_status_gap_reported 205 120
             sh ${HERE}/recorder_gaps.sh gap ${DDS_BIN} ${DDS_WORK}/gaps_stopped_recorder 205)

# recording.h5 (issue 12, docs/recording.md): the default lockstep run (case F) records every topic;
# h5py reads it back: rows per step, PlantTruth = trajectory.csv double for double (domain 231). The
# Python example of docs/recording.md runs on the same recording (a fixture).
find_program(DOCK_GNUPLOT gnuplot REQUIRED)
dds_add_test(dds_recording_h5_every_topic_matches_trajectory 231 120
             sh -c "rm -rf '${DDS_WORK}/recording_h5' && '${DDS_BIN}/dock-launch' --domain 231 --no-plot --out '${DDS_WORK}/recording_h5' >/dev/null && /usr/bin/python3 '${HERE}/check_recording_h5.py' '${DDS_BIN}' '${DDS_WORK}/recording_h5'")
set_tests_properties(dds_recording_h5_every_topic_matches_trajectory PROPERTIES FIXTURES_SETUP recording_h5)
add_test(NAME recording_python_example_plots
         COMMAND sh -c "rm -f '${DDS_WORK}/recording_h5/gap_force.png' && /usr/bin/python3 '${CMAKE_SOURCE_DIR}/tools/plot_recording.py' '${DDS_WORK}/recording_h5' && test $(stat -c %s '${DDS_WORK}/recording_h5/gap_force.png') -gt 5000")
set_tests_properties(recording_python_example_plots PROPERTIES FIXTURES_REQUIRED recording_h5 TIMEOUT 60)

# dock-echo (issue 12, item 3): a lockstep run's samples as JSON lines, as the recorder recorded them
dds_add_test(dds_echo_prints_the_recorded_samples_json_lines 223 120
             sh ${HERE}/echo.sh ${DDS_BIN} ${CMAKE_SOURCE_DIR} ${DDS_WORK}/echo 223)

# The systemd notifications of a Type=notify unit with WatchdogSec= (issue 11 item 3,
# dds/dock_sd.c): each node of a lockstep case F given its own NOTIFY_SOCKET and WATCHDOG_USEC;
# READY=1 after RUNNING, WATCHDOG=1 at least every WATCHDOG_USEC/2, STOPPING=1 last, judged at the
# sockets. Domain 219 (the nodes accept at most 232: the port mapping).
dds_add_test(dds_nodes_notify_systemd_ready_watchdog_stopping 219 180
             python3 ${HERE}/sd_notify.py ${DDS_BIN} ${DDS_WORK}/sd_notify 219)

# --dds-config adds to CYCLONEDDS_URI (issue 11 item 4): a fragment in the environment and the
# loopback file, both applied by Cyclone. Domain 220.
dds_add_test(dds_config_flag_adds_to_cyclonedds_uri 220 30
             sh ${HERE}/dds_config_adds.sh ${DDS_BIN}/dock-impedance ${CMAKE_SOURCE_DIR}/deploy/cyclonedds-loopback.xml 220)

# Per-run folders, never overwritten (issue 12, item 2; docs/recording.md, "Where runs go"): two
# default dock-launch runs give two folders in runs/, the first unchanged by the second; an --out
# of a finished run is refused (exit 2, one line, files unchanged) by dock-launch, dock-recorder and
# dock-sim; an unfinished one by dock-launch and by the recorders of other runs. Domains 209, 222.
dds_add_test(dds_launch_run_folders_never_overwritten 209 240
             sh ${HERE}/run_folders.sh ${DDS_BIN} ${DDS_WORK}/run_folders 209 222)
