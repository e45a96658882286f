/* SCHED_FIFO, affinity and locked memory for the calling thread (dock_rt.h). */
#define _GNU_SOURCE
#include "dock_rt.h"

#include <errno.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/prctl.h>

int dock_rt_parse_cpus(const char *list, unsigned long long *mask)
{
  unsigned long long m = 0;
  const char *p = list;
  if (p == NULL || *p == '\0') return -1;
  while (*p) {
    char *end = NULL;
    long lo = strtol(p, &end, 10), hi;
    if (end == p || lo < 0 || lo > 63) return -1;
    hi = lo;
    if (*end == '-') {
      const char *q = end + 1;
      hi = strtol(q, &end, 10);
      if (end == q || hi < lo || hi > 63) return -1;
    }
    for (long c = lo; c <= hi; c++) m |= 1ull << c;
    if (*end == ',')
      end++;
    else if (*end != '\0')
      return -1;
    p = end;
  }
  if (mask) *mask = m;
  return 0;
}

/* Touch the stack a real-time thread may use, so no page fault lands in a control period. */
static void prefault_stack(void)
{
  volatile unsigned char buf[256 * 1024];
  for (size_t i = 0; i < sizeof buf; i += 4096) buf[i] = 0;
}

int dock_rt_apply(int priority, const char *cpu_list, char *why, unsigned long why_len)
{
  if (cpu_list != NULL) {
    unsigned long long m = 0;
    cpu_set_t set;
    CPU_ZERO(&set);
    if (dock_rt_parse_cpus(cpu_list, &m) != 0) {
      snprintf(why, why_len, "--cpu '%s': not a CPU list", cpu_list);
      return -1;
    }
    for (int c = 0; c < 64; c++)
      if (m & (1ull << c)) CPU_SET(c, &set);
    if (sched_setaffinity(0, sizeof set, &set) != 0) {
      snprintf(why, why_len, "--cpu %s: sched_setaffinity: %s", cpu_list, strerror(errno));
      return -1;
    }
  }
  if (priority <= 0) return 0;
  (void)prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL); /* wake-ups on time, not up to 50 us late */
  struct sched_param sp = {.sched_priority = priority};
  if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
    snprintf(why, why_len, "--rt-priority %d: sched_setscheduler(SCHED_FIFO): %s (needs root or CAP_SYS_NICE)", priority,
             strerror(errno));
    return -1;
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    snprintf(why, why_len, "--rt-priority %d: mlockall: %s (needs CAP_IPC_LOCK or LimitMEMLOCK)", priority, strerror(errno));
    return -1;
  }
  prefault_stack();
  return 0;
}
