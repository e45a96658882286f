/**
 * @file dock_rt_stats.h
 * @brief Real-time loop statistics of the plant: deadline misses and command age percentiles.
 */
#ifndef DOCK_RT_STATS_H
#define DOCK_RT_STATS_H

#include <stdint.h>

typedef struct dock_rt_stats {
  int64_t *age_ns;     /**< [ns] age of the command applied at each step */
  int64_t n, cap;
  int64_t deadline_misses; /**< [-] periods whose work ended after the next period began */
  int64_t stale_commands;  /**< [-] periods run with a command older than their sample, within the age bound */
  int64_t stale_refused;   /**< [-] periods whose newest command was older than the bound: refused, zero force */
  int64_t max_late_ns;     /**< [ns] worst lateness past a deadline */
} dock_rt_stats;

int dock_rt_stats_init(dock_rt_stats *s, int64_t cap);
void dock_rt_stats_add_age(dock_rt_stats *s, int64_t age_ns);
/** [ns] the q-quantile (0..1) of the recorded ages, nearest rank; 0 if none. */
int64_t dock_rt_stats_age_quantile(const dock_rt_stats *s, double q);
void dock_rt_stats_fini(dock_rt_stats *s);

#endif
