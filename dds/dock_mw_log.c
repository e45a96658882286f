/* The middleware's log, rate-limited (dock_mw_log.h). Cyclone calls the sink from its own
 * threads; the limiter's state is the process's, as the sink is, behind one mutex. */
#include "dock_mw_log.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include <dds/dds.h>
#include <dds/ddsrt/log.h>

#include "dock_log.h"

typedef struct mw_limiter {
  pthread_mutex_t lock;
  const char *name;
  int64_t window_start_ns; /* [ns] start of the current one-second window */
  int passed;              /* [-] lines passed in it */
  long held;               /* [-] lines held back since the last one passed */
} mw_limiter;

static mw_limiter limiter = {PTHREAD_MUTEX_INITIALIZER, NULL, 0, 0, 0};

static dock_log_level level_of(uint32_t priority)
{
  if (priority & (DDS_LC_FATAL | DDS_LC_ERROR)) return DOCK_LOG_ERR;
  if (priority & DDS_LC_WARNING) return DOCK_LOG_WARNING;
  return DOCK_LOG_INFO;
}

static void say_held(mw_limiter *m)
{
  if (m->held == 0) return;
  char text[96];
  snprintf(text, sizeof text, "cyclone: %ld more line%s held back (at most %d a second)", m->held, m->held == 1 ? "" : "s",
           DOCK_MW_LOG_PER_S);
  dock_log_write(m->name, DOCK_LOG_WARNING, text);
  m->held = 0;
}

static void sink(void *arg, const dds_log_data_t *d)
{
  mw_limiter *m = arg;
  /* the message follows Cyclone's header (time, domain, thread: hdrsize bytes before it) and
   * ends with a newline */
  size_t len = d->size;
  while (len > 0 && (d->message[len - 1] == '\n' || d->message[len - 1] == '\r')) len--;
  pthread_mutex_lock(&m->lock);
  int64_t now = dock_now_ns();
  if (now - m->window_start_ns >= 1000000000) {
    m->window_start_ns = now;
    m->passed = 0;
  }
  if (m->passed < DOCK_MW_LOG_PER_S) {
    m->passed++;
    say_held(m);
    char text[1100];
    snprintf(text, sizeof text, "cyclone: %.*s", (int)(len < 1024 ? len : 1024), d->message);
    dock_log_write(m->name, level_of(d->priority), text);
  } else {
    m->held++;
  }
  pthread_mutex_unlock(&m->lock);
}

void dock_mw_log_install(const char *name)
{
  pthread_mutex_lock(&limiter.lock);
  bool first = limiter.name == NULL;
  if (first) limiter.name = name;
  pthread_mutex_unlock(&limiter.lock);
  if (first) dds_set_log_sink(sink, &limiter);
}

void dock_mw_log_flush(void)
{
  pthread_mutex_lock(&limiter.lock);
  if (limiter.name != NULL) say_held(&limiter);
  pthread_mutex_unlock(&limiter.lock);
}
