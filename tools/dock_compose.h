/**
 * @file dock_compose.h
 * @brief dock-launch --composed: the same five components as threads of this one process, each
 *        with its own participant, over the same topics and QoS, run by the same executor.
 */
#ifndef DOCK_COMPOSE_H
#define DOCK_COMPOSE_H

/**
 * Run the components with the flags @p args (as the processes would get them, without
 * --dds-config: the caller has set CYCLONEDDS_URI once, before any thread exists) and the
 * recorder writing into @p out_dir, started @p delay_recorder [s] after the others.
 * @return 0 when every component ended cleanly, else the launcher's exit status (dock_exit.h).
 */
int dock_compose_run(const char *const *args, int n_args, const char *out_dir, double delay_recorder, double timeout_s);

#endif
