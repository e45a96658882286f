/**
 * @file dock_rt_stats.h
 * @brief Durations and their percentiles (the real-time plant's latencies and period-start jitter).
 */
#ifndef DOCK_RT_STATS_H
#define DOCK_RT_STATS_H

#include <stdint.h>

typedef struct dock_rt_stats {
  int64_t *age_ns; /**< [ns] the durations recorded */
  int64_t n, cap;
} dock_rt_stats;

int dock_rt_stats_init(dock_rt_stats *s, int64_t cap);
void dock_rt_stats_add_age(dock_rt_stats *s, int64_t age_ns);
/** [ns] the q-quantile (0..1) of the recorded ages, nearest rank; 0 if none. */
int64_t dock_rt_stats_age_quantile(const dock_rt_stats *s, double q);
void dock_rt_stats_fini(dock_rt_stats *s);

#endif
