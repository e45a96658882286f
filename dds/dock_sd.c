/* systemd notifications of the executor (dock_sd.h). */
#include "dock_sd.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>

#include <systemd/sd-daemon.h>

/* [ns] between two WATCHDOG=1, a quarter of WATCHDOG_USEC: one late round of the loop (a loaded
 * host) still leaves three to reach systemd in time; 0: no watchdog. Per process: the composed
 * launcher's executors share it, as they share the process systemd watches. */
static int64_t watchdog_every_ns;
static _Atomic int64_t watchdog_last_ns;
static pthread_once_t watchdog_once = PTHREAD_ONCE_INIT;

static void watchdog_init(void)
{
  uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_every_ns = (int64_t)usec * 1000 / 4;
}

void dock_sd_ready(const char *status) { (void)sd_notifyf(0, "READY=1\nSTATUS=%s", status ? status : "running"); }

void dock_sd_status(const char *status) { (void)sd_notifyf(0, "STATUS=%s", status ? status : "running"); }

void dock_sd_watchdog(int64_t now_ns)
{
  pthread_once(&watchdog_once, watchdog_init);
  if (watchdog_every_ns <= 0) return;
  int64_t last = atomic_load(&watchdog_last_ns);
  if (now_ns - last < watchdog_every_ns) return;
  if (!atomic_compare_exchange_strong(&watchdog_last_ns, &last, now_ns)) return; /* another executor sent it */
  (void)sd_notify(0, "WATCHDOG=1");
}

void dock_sd_stopping(const char *status) { (void)sd_notifyf(0, "STOPPING=1\nSTATUS=%s", status ? status : "stopping"); }
