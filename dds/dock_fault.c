/* Fault detection: liveliness watches and fault reports. */
#include "dock_fault.h"

#include <stdio.h>
#include <string.h>

void dock_watch_init(dock_watch *w, dock_node *n, dds_entity_t rd, const char *topic, Docking_ComponentId writer)
{
  memset(w, 0, sizeof *w);
  w->rd = rd;
  w->topic = topic;
  w->writer = writer;
  /* the reader's own status condition wakes the waitset when liveliness or the match changes */
  (void)dds_set_status_mask(rd, DDS_LIVELINESS_CHANGED_STATUS | DDS_SUBSCRIPTION_MATCHED_STATUS);
  (void)dds_waitset_attach(n->waitset, rd, rd);
}

bool dock_writer_gone(dds_entity_t rd, int64_t *since_ns)
{
  dds_liveliness_changed_status_t l;
  dds_subscription_matched_status_t m;
  (void)since_ns;
  (void)l;
  return dds_get_subscription_matched_status(rd, &m) == DDS_RETCODE_OK && m.current_count == 0 && m.total_count > 0;
}

int64_t dock_watch_grace_ns(const dock_node *n)
{
  return n->opt.time_mode == DOCK_TIME_LOCKSTEP ? (int64_t)DOCK_LOCKSTEP_GRACE_MS * 1000000 : 0;
}

int dock_watch_poll(dock_watch *w, int64_t grace_ns)
{
  dds_liveliness_changed_status_t l;
  dds_subscription_matched_status_t m;
  if (dds_get_liveliness_changed_status(w->rd, &l) != DDS_RETCODE_OK) return 0;
  if (dds_get_subscription_matched_status(w->rd, &m) != DDS_RETCODE_OK) return 0;
  if (l.alive_count_change != 0 || l.not_alive_count_change != 0) {
    w->last_changed = l.last_publication_handle;
    /* to not alive, or unmatched while alive (its proxy removed): either way it stopped speaking */
    w->last_changed_died = l.not_alive_count_change > 0 || l.alive_count_change < 0;
  }
  bool alive = !w->held_lost && m.current_count > 0 && (grace_ns > 0 || l.alive_count > 0);
  if (alive) {
    w->seen_alive = true;
    w->notalive_ns = 0;
    if (w->lost) {
      w->lost = false;
      return -1;
    }
    return 0;
  }
  int64_t now = dock_now_ns();
  if (w->notalive_ns == 0) w->notalive_ns = now;
  if (w->seen_alive && !w->lost && now - w->notalive_ns >= grace_ns) {
    w->lost = true;
    w->lost_ns = dock_now_ns();
    w->losses++;
    return 1;
  }
  return 0;
}

double dock_watch_silence_ms(const dock_watch *w)
{
  int64_t end = w->lost ? w->lost_ns : dock_now_ns();
  if (w->last_sample_ns == 0) return 0.0;
  return (double)(end - w->last_sample_ns) * 1e-6;
}

int64_t dock_live_tick_ns(const dock_node *n) { return (int64_t)n->opt.lease_ms * 100000; }

void dock_live_assert(dock_node *n)
{
  int64_t now = dock_now_ns();
  if (now - n->live_asserted_ns < dock_live_tick_ns(n)) return;
  n->live_asserted_ns = now;
  /* a writer that wrote since the last tick asserted itself: each assertion is a heartbeat
   * datagram to each of its readers (at 1 kHz every writer writes each period, so none is sent) */
  for (int i = 0; i < n->n_manual_writers; i++)
    if (now - n->manual_written_ns[i] >= dock_live_tick_ns(n)) (void)dds_assert_liveliness(n->manual_writers[i]);
}

void dock_live_written(dock_node *n, dds_entity_t wr, int64_t now_ns)
{
  for (int i = 0; i < n->n_manual_writers; i++)
    if (n->manual_writers[i] == wr) n->manual_written_ns[i] = now_ns;
}

const char *dock_fault_kind_name(Docking_FaultKind k)
{
  switch (k) {
    case Docking_COMMAND_LOST: return "COMMAND_LOST";
    case Docking_THRUST_LOST: return "THRUST_LOST";
    case Docking_SENSOR_LOST: return "SENSOR_LOST";
    case Docking_STATUS_LOST: return "STATUS_LOST";
    case Docking_INPUT_FLOOD: return "INPUT_FLOOD";
  }
  return "?";
}

int dock_fault_publish(dock_node *n, dds_entity_t wr, Docking_FaultKind kind, Docking_ComponentId component, int64_t step,
                       double t, bool active, bool contact_begun, double detect_ms, const char *detail)
{
  Docking_FaultReport f;
  memset(&f, 0, sizeof f);
  f.docking_id = n->opt.docking_id;
  f.kind = kind;
  f.step = step;
  f.t = t;
  f.component = (int32_t)component;
  f.reporter = (int32_t)n->component;
  f.active = active;
  f.contact_begun = contact_begun;
  f.detect_ms = detect_ms;
  snprintf(f.detail, sizeof f.detail, "%s", detail ? detail : "");
  dock_node_log_at(n, active ? DOCK_LOG_ERR : DOCK_LOG_WARNING,
                   "FAULT %s %s: %s (step %lld, %.1f ms after its last sample%s): %s", dock_fault_kind_name(kind),
                   active ? "raised" : "cleared", dock_component_name(component), (long long)step, detect_ms,
                   contact_begun ? ", contact had begun" : ", before contact", f.detail);
  int rc = wr > 0 ? dds_write(wr, &f) : DDS_RETCODE_OK;
  if (rc != DDS_RETCODE_OK) {
    dock_node_log(n, "publishing FaultReport failed: %s", dds_strretcode(rc));
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}
