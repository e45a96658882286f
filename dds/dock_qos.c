/* The QoS table of the docking topics. */
#include "dock_qos.h"

#include "docking.h"
#include "dock_fault_topic.h"

#define DL DOCK_QOS_DEADLINE_MS
#define LEASE DOCK_QOS_LEASE_MS

#define SENSOR_WHY "lockstep has one sample outstanding per period; real time wants only the newest"
/* TRANSIENT_LOCAL, newest sample kept: a restarted reader gets the sample the plant waits on */
#define RESTART_WHY "; a restarted reader gets the newest sample (the one lockstep waits on)"
#define COMMAND_WHY \
  "the plant judges every command (duplicates, hostile steps, a second writer): a burst must not push the real one out"
/* [-] history of the command topics: a burst of this many commands cannot overwrite the real one */
#define COMMAND_DEPTH 8

/* Reliable everywhere: lockstep deadlocks on a lost sample, and a command or a latch edge
 * lost on an avionics network is a wrong docking, not a glitch. */
static const dock_topic_info table[DOCK_T_COUNT] = {
    [DOCK_T_SCENARIO_PARAMS] = {"ScenarioParams", &Docking_ScenarioParams_desc, "Docking::ScenarioParams", true, true, 1, 0, 0,
                                "dock-gnc", "all", "a late joiner must get the scenario", false},
    [DOCK_T_APPROACH_PLAN] = {"ApproachPlan", &Docking_ApproachPlan_desc, "Docking::ApproachPlan", true, true, 1, 0, 0,
                              "dock-gnc", "dock-plant, dock-impedance, dock-recorder", "a late joiner must get the plan", false},
    [DOCK_T_THRUST_COMMAND] = {"ThrustCommand", &Docking_ThrustCommand_desc, "Docking::ThrustCommand", true, false, COMMAND_DEPTH,
                               DL, LEASE, "dock-gnc", "dock-plant, dock-recorder", COMMAND_WHY, true},
    [DOCK_T_ACTUATOR_COMMAND] = {"ActuatorCommand", &Docking_ActuatorCommand_desc, "Docking::ActuatorCommand", true, false,
                                 COMMAND_DEPTH, DL, LEASE, "dock-impedance",
                                 "dock-plant, dock-recorder, dock-latch-monitor (liveliness only, BEST_EFFORT)", COMMAND_WHY,
                                 true},
    [DOCK_T_PROBE_SENSOR] = {"ProbeSensor", &Docking_ProbeSensor_desc, "Docking::ProbeSensor", true, true, 1, DL, LEASE,
                             "dock-plant", "dock-impedance, dock-recorder", SENSOR_WHY RESTART_WHY, true},
    [DOCK_T_LATCH_SENSOR] = {"LatchSensor", &Docking_LatchSensor_desc, "Docking::LatchSensor", true, true, 0, DL, LEASE,
                             "dock-plant", "dock-latch-monitor, dock-recorder",
                             "the monitor must see every time-tagged edge; a restarted monitor replays them all", true},
    [DOCK_T_RELNAV_SENSOR] = {"RelNavSensor", &Docking_RelNavSensor_desc, "Docking::RelNavSensor", true, true, 1, DL, LEASE,
                              "dock-plant", "dock-gnc, dock-recorder", SENSOR_WHY RESTART_WHY, true},
    [DOCK_T_PLANT_TRUTH] =
        {"PlantTruth", &Docking_PlantTruth_desc, "Docking::PlantTruth", true, true, 0, 0, 0, "dock-plant", "dock-recorder",
         "every row recorded; the plant waits for a slow recorder; a restarted recorder gets every row since step 0", false},
    [DOCK_T_LATCH_STATUS] =
        {"LatchStatus", &Docking_LatchStatus_desc, "Docking::LatchStatus", true, true, 64, DL, LEASE, "dock-latch-monitor",
         "dock-plant, dock-gnc, dock-recorder",
         "64 deep: the verdicts of 64 steps wait for a reader that has not acknowledged them; one stalled longer loses the oldest (the recorder reports the gap). KEEP_ALL costs a quarter of lockstep's speed",
         true},
    [DOCK_T_COMPONENT_HEALTH] =
        {"ComponentHealth", &Docking_ComponentHealth_desc, "Docking::ComponentHealth", true, true, 8, 0, 2000, "every process",
         "dock-plant, dock-gnc, dock-launch, dock-recorder",
         "the latest states of each component, also for a late joiner; the executor's reader keeps all and each writer's newest apart (dock_health_ledger.h), so no sample from anyone can push a real state out",
         false},
    [DOCK_T_FAULT_REPORT] = {"FaultReport", &Docking_FaultReport_desc, "Docking::FaultReport", true, true, 1, 0, 0,
                             "dock-latch-monitor, dock-plant", "dock-gnc, dock-recorder",
                             "the latest state of each kind of fault, also for a late joiner", false},
};

const dock_topic_info *dock_topic_info_of(dock_topic_id id) { return (id >= 0 && id < DOCK_T_COUNT) ? &table[id] : NULL; }


dds_qos_t *dock_qos_create(dock_topic_id id, uint32_t docking_id)
{
  const dock_topic_info *t = &table[id];
  dds_qos_t *q = dds_create_qos();
  char partition[32];
  dock_qos_partition(docking_id, partition, sizeof partition);
  dds_qset_partition1(q, partition);
  if (t->reliable)
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(DOCK_QOS_MAX_BLOCKING_MS));
  else
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(q, t->transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  if (t->history_depth > 0)
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, t->history_depth);
  else
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  /* What a TRANSIENT_LOCAL writer keeps for a late joiner: the same history as the topic's
   * (Cyclone's default is KEEP_LAST 1, which would replay only the newest LatchSensor). */
  if (t->transient_local)
    dds_qset_durability_service(q, 0, t->history_depth > 0 ? DDS_HISTORY_KEEP_LAST : DDS_HISTORY_KEEP_ALL,
                                t->history_depth > 0 ? t->history_depth : DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  /* No resource limit: Cyclone 0.10.2 enforces a reader's limit on a reliable sample by retrying the
   * store in its receive thread for as long as the writer lives, which stops every reader of the
   * process (issue 28, item 1; docs/security.md). A reader's memory is bounded instead by the
   * docking filter (dock_node.c: another docking's samples never make an instance) and by the keys
   * of one docking, which are enums (ComponentHealth's component, FaultReport's kind). */
  dds_qset_resource_limits(q, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  if (t->deadline_ms == 0) dds_qset_deadline(q, DDS_INFINITY);
  /* The short leases are MANUAL_BY_TOPIC: each write asserts its writer, and the node's loop
   * asserts the idle ones (dock_live_assert), so a hung loop is a lost writer too. Cyclone renews
   * an idle AUTOMATIC writer only at the participant's lease, so an AUTOMATIC 50 ms lease lapses
   * whenever the writer has nothing to send. Not MANUAL_BY_PARTICIPANT: Cyclone 0.10.2 sends those
   * assertions on the participant-message writer that DDS Security leaves in the clear, about 300
   * datagrams per second per node; a writer's assertion is a heartbeat of that writer, encrypted
   * with its messages (issue 16, item 6). */
  if (!t->lease_manual) dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, t->lease_ms > 0 ? DDS_MSECS(t->lease_ms) : DDS_INFINITY);
  /* the table's own short lease and deadline, set where a deployment's replace them */
  dock_qos_set_timing(q, id, t->lease_ms, t->deadline_ms);
  return q;
}

void dock_qos_partition(uint32_t docking_id, char *buf, size_t len)
{
  snprintf(buf, len, DOCK_QOS_PARTITION_FORMAT, (unsigned)docking_id);
}

void dock_qos_set_timing(dds_qos_t *q, dock_topic_id id, int lease_ms, int deadline_ms)
{
  const dock_topic_info *t = &table[id];
  if (t->lease_manual) dds_qset_liveliness(q, DDS_LIVELINESS_MANUAL_BY_TOPIC, DDS_MSECS(lease_ms));
  if (t->deadline_ms > 0) dds_qset_deadline(q, DDS_MSECS(deadline_ms));
}

static void ms_text(int ms, char *buf, size_t len)
{
  if (ms == 0)
    snprintf(buf, len, "infinite");
  else
    snprintf(buf, len, "%d ms", ms);
}

void dock_qos_write_markdown(FILE *out)
{
  fprintf(out, "| topic | type | writer | readers | reliability | durability | history | deadline | liveliness | why |\n"
               "|---|---|---|---|---|---|---|---|---|---|\n");
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    const dock_topic_info *t = &table[i];
    char hist[32], dl[32], lease[32];
    if (t->history_depth > 0)
      snprintf(hist, sizeof hist, "KEEP_LAST %d", t->history_depth);
    else
      snprintf(hist, sizeof hist, "KEEP_ALL");
    ms_text(t->deadline_ms, dl, sizeof dl);
    ms_text(t->lease_ms, lease, sizeof lease);
    fprintf(out, "| `%s` | `%s` | %s | %s | %s | %s | %s | %s | %s, %s | %s |\n", t->name, t->type_name, t->writers, t->readers,
            t->reliable ? "RELIABLE" : "BEST_EFFORT", t->transient_local ? "TRANSIENT_LOCAL" : "VOLATILE", hist, dl,
            t->lease_manual ? "MANUAL_BY_TOPIC" : "AUTOMATIC", lease, t->why);
  }
  fprintf(out,
          "\nEvery type is `@final` and keyed by `docking_id` (ComponentHealth also by `component`, FaultReport "
          "by `kind`). A KEEP_ALL writer blocks at most %d ms on a slow reader, then its write fails. "
          "Deadline %d and lease %d control periods of the nominal %d ms (docs/fault-tolerance.md).\n",
          DOCK_QOS_MAX_BLOCKING_MS, DOCK_QOS_DEADLINE_PERIODS, DOCK_QOS_LEASE_PERIODS, DOCK_QOS_CONTROL_PERIOD_MS);
}
