/**
 * @file dock_rt.h
 * @brief Real time like hardware: a SCHED_FIFO priority, CPU affinity and locked, prefaulted
 *        memory for the calling thread (--rt-priority N, --cpu LIST on every node and on
 *        dock-launch). Applied before the participant exists, so Cyclone's own threads, which
 *        inherit the creating thread's policy and affinity, run the same way.
 */
#ifndef DOCK_RT_H
#define DOCK_RT_H

#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Parse "1", "0,1", "0-1": @return 0 and fill @p mask (bit per CPU, may be NULL) or -1. CPUs 0-63. */
int dock_rt_parse_cpus(const char *list, unsigned long long *mask);

/**
 * Apply @p priority (0: leave the scheduler alone; 1-99: SCHED_FIFO, mlockall and a prefaulted
 * stack) and @p cpu_list (NULL: any CPU) to the calling thread.
 * @return 0, or -1 with one line in @p why (e.g. not permitted).
 */
int dock_rt_apply(int priority, const char *cpu_list, char *why, unsigned long why_len);

#ifdef __cplusplus
}
#endif
#endif
