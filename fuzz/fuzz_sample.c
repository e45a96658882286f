/*
 * libFuzzer target for one sample handler (compiled once per topic, -DFUZZ_TOPIC=DOCK_T_...).
 *
 * The input is what arrives from the network: a CDR payload (XCDR1, the encoding of the @final
 * docking types; the first byte picks the byte order). It goes the way Cyclone DDS takes a
 * received sample (dds_stream_normalize_data validates it, dds_stream_read builds the sample),
 * then the way a node takes it: the sample check of dds/dock_check.h, and for a sample the
 * check accepts, the conversion and the library call the node makes. Properties checked (abort
 * on violation, which libFuzzer reports as a crash):
 *   - no crash, no sanitizer report, no leak, in any of this;
 *   - an ActuatorCommand or ThrustCommand the check accepts is also accepted by dock_plant_step;
 *   - a ProbeSensor / RelNavSensor the check accepts gives a finite command.
 *
 * `TARGET --write-seed FILE` writes a valid sample of the topic (the corpus' seed) and exits.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>

#include "dock_exit.h"
#include "dock_gnc_msg.h"
#include "dock_latch_msg.h"
#include "dock_plant_msg.h"
#include "dock_guidance.h"
#include "dock_impedance.h"
#include "dock_latch_monitor.h"
#include "dock_plant.h"
#include "dock_qos.h"
#include "dock_run.h"
#include "dock_scenario_text.h"

#ifndef FUZZ_TOPIC
#error "compile with -DFUZZ_TOPIC=DOCK_T_..."
#endif

#define XCDR1 1

static dock_params prm; /* case F with F_c_max = 100 N, guided (thrust and guidance in force) */
static dock_sample_limits lim;
static dock_plant pl0; /* the plant at its initial state: every step starts from a copy */
static dock_impedance ctl0;
static dock_guidance gd0;

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void die(const char *what, const char *msg)
{
  fprintf(stderr, "fuzz_sample: %s: %s\n", what, msg);
  abort();
}

static void write_seed(const char *path, const void *sample, const dds_topic_descriptor_t *desc)
{
  dds_ostream_t os;
  dds_ostream_init(&os, 0, XCDR1);
  dds_stream_write(&os, sample, desc->m_ops);
  FILE *f = fopen(path, "wb");
  /* the first byte is the byte-order selector: 0, native (little-endian) */
  if (f == NULL || fputc(0, f) == EOF || fwrite(os.m_buffer, 1, os.m_index, f) != os.m_index) die("seed", path);
  fclose(f);
  dds_ostream_fini(&os);
}

/* A valid sample of the topic, for the seed. */
static void seed_fault(Docking_FaultReport *f)
{
  *f = (Docking_FaultReport){.docking_id = 1,
                             .kind = Docking_COMMAND_LOST,
                             .step = 5,
                             .t = 5e-3,
                             .component = Docking_IMPEDANCE,
                             .reporter = Docking_PLANT,
                             .active = true,
                             .detect_ms = 6.0};
}

static void seed_sample(void *s)
{
  static Docking_LatchEdge edges[2];
  static Docking_PlantEvent events[1];
  switch ((dock_topic_id)FUZZ_TOPIC) { /* every topic has its case: a new one fails -Wswitch */
    case DOCK_T_SCENARIO_PARAMS: {
      Docking_ScenarioParams *p = s;
      p->docking_id = 1;
      dock_error err;
      if (dock_scenario_to_text(&prm, p->ini, sizeof p->ini, &err) != DOCK_OK) die("seed", err.msg);
      p->hash = dock_scenario_hash(p->ini);
      break;
    }
    case DOCK_T_APPROACH_PLAN: {
      Docking_ApproachPlan *p = s;
      p->docking_id = 1;
      /* the plan's figures side by side, as a table */
      // clang-format off
      p->mu_i = p->mu_c = p->mu_t = p->m_i_ef = 10;
      p->e_I = 0.1; p->U_post_ratio = 0.9; p->t_imp = 0.1; p->K_i = 1e4;
      p->U_min = p->U_min_anchored = 0.5; p->U_cmd = p->U_planned = 0.55;
      p->k_p = 500; p->k_d = 279; p->omega_cl = 3.5; p->t_settle = 1.6; p->m2_for_e_I = NAN;
      // clang-format on
      break;
    }
    case DOCK_T_THRUST_COMMAND: *(Docking_ThrustCommand *)s = (Docking_ThrustCommand){1, 5, 5e-3, 120}; break;
    case DOCK_T_ACTUATOR_COMMAND: *(Docking_ActuatorCommand *)s = (Docking_ActuatorCommand){1, 5, 5e-3, -40, -40}; break;
    case DOCK_T_PROBE_SENSOR: *(Docking_ProbeSensor *)s = (Docking_ProbeSensor){1, 5, 5e-3, 0.5, 0.01, 0}; break;
    case DOCK_T_LATCH_SENSOR: {
      Docking_LatchSensor *p = s;
      *p = (Docking_LatchSensor){.docking_id = 1, .step = 100, .t = 0.1, .y3 = -0.3, .p = 0.001};
      edges[0] = (Docking_LatchEdge){Docking_CONTACT_BEGIN, 0.0995, 0, -0.3, 0.5};
      edges[1] = (Docking_LatchEdge){Docking_SAMPLE, 0.1, 0.001, -0.3, 0.5};
      p->edges._buffer = edges;
      p->edges._length = p->edges._maximum = 2;
      break;
    }
    case DOCK_T_RELNAV_SENSOR: *(Docking_RelNavSensor *)s = (Docking_RelNavSensor){1, 5, 5e-3, 1.2, 0.1, 0.1}; break;
    case DOCK_T_PLANT_TRUTH: {
      Docking_PlantTruth *p = s;
      p->docking_id = 1;
      p->step = 100;
      p->t = 0.1;
      events[0].kind = DOCK_PLANT_EV_CONTACT_BEGIN;
      events[0].t = 0.1005;
      p->events._buffer = events;
      p->events._length = p->events._maximum = 1;
      break;
    }
    case DOCK_T_LATCH_STATUS: {
      Docking_LatchStatus *p = s;
      dock_latch_summary sum;
      memset(&sum, 0, sizeof sum);
      sum.verdict = DOCK_LATCH_VERDICT_REBOUND;
      sum.contacts = 1;
      dock_conv_status_from_summary(&sum, p);
      p->docking_id = 1;
      p->step = 2000;
      p->t = 2.0;
      break;
    }
    case DOCK_T_COMPONENT_HEALTH: {
      Docking_ComponentHealth *p = s;
      p->docking_id = 1;
      p->component = Docking_IMPEDANCE;
      p->state = Docking_RUNNING;
      snprintf(p->detail, sizeof p->detail, "answering ProbeSensor with ActuatorCommand");
      break;
    }
    case DOCK_T_FAULT_REPORT: seed_fault(s); break;
    case DOCK_T_COUNT: break;
  }
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
  dock_error err = {{0}};
  dock_params_defaults(&prm);
  const char *sets[] = {"F_c_max=100", "approach=guided"};
  for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++)
    if (dock_params_set_assignment(&prm, sets[i], &err) != DOCK_OK) die("scenario", err.msg);
  if (dock_params_finalize(&prm, &err) != DOCK_OK) die("scenario", err.msg);
  dock_sample_limits_from_params(&prm, 1, &lim);
  double x0[DOCK_PLANT_NX];
  dock_plant_initial_state_guided(&prm, x0);
  if (dock_plant_init(&pl0, &prm, &err) != DOCK_OK || dock_plant_reset(&pl0, x0, &err) != DOCK_OK) die("plant", err.msg);
  dock_impedance_config icfg;
  if (dock_impedance_config_from_params(&prm, &icfg, &err) != DOCK_OK || dock_impedance_init(&ctl0, &icfg, &err) != DOCK_OK)
    die("impedance", err.msg);
  dock_guidance_config gcfg;
  if (dock_guidance_config_from_params(&prm, 0.55, &gcfg, &err) != DOCK_OK || dock_guidance_init(&gd0, &gcfg, &err) != DOCK_OK)
    die("guidance", err.msg);
  dock_guidance_reset(&gd0);
  for (int i = 1; i + 1 < *argc; i++) {
    if (strcmp((*argv)[i], "--write-seed") == 0) {
      const dds_topic_descriptor_t *desc = dock_topic_info_of(FUZZ_TOPIC)->desc;
      void *s = calloc(1, desc->m_size);
      seed_sample(s);
      write_seed((*argv)[i + 1], s, desc);
      free(s);
      exit(DOCK_EXIT_OK);
    }
  }
  return 0;
}

/* The plant's step with an accepted ThrustCommand or ActuatorCommand. */
static void handle_command(const void *sample)
{
  static dock_plant pl;
  dock_error err = {{0}};
  dock_plant_input in = {0.0, 0.0};
  if (FUZZ_TOPIC == DOCK_T_ACTUATOR_COMMAND)
    in.F_c = ((const Docking_ActuatorCommand *)sample)->F_c_applied;
  else
    in.F_thr = ((const Docking_ThrustCommand *)sample)->F_thr;
  pl = pl0;
  dock_plant_step_report rep;
  if (dock_plant_step(&pl, &in, &rep, &err) != DOCK_OK) die("dock_plant_step refused an accepted command", err.msg);
}

/* The latch monitor with an accepted LatchSensor's edges. */
static void handle_latch_sensor(const void *sample)
{
  const Docking_LatchSensor *s = sample;
  dock_error err = {{0}};
  dock_latch_monitor m;
  if (dock_latch_monitor_init(&m, prm.settle_time, &err) != DOCK_OK) die("dock_latch_monitor_init", err.msg);
  for (uint32_t i = 0; i < s->edges._length; i++) {
    dock_latch_obs o;
    dock_conv_obs_from_edge(&s->edges._buffer[i], &o);
    if (dock_latch_monitor_observe(&m, &o) != DOCK_OK) break; /* the node stops at a refused edge */
  }
  (void)dock_latch_monitor_run_complete(&m, s->step, prm.dt_control);
  dock_latch_monitor_finish(&m, s->t);
  (void)dock_latch_verdict_name(dock_latch_monitor_summary(&m)->verdict);
}

/* What the node does with a sample the check accepted. */
static void handle(const void *sample)
{
  dock_error err = {{0}};
  switch ((dock_topic_id)FUZZ_TOPIC) { /* every topic has its case: a new one fails -Wswitch */
    case DOCK_T_SCENARIO_PARAMS: {
      const Docking_ScenarioParams *s = sample;
      static dock_params p;
      if (dock_scenario_hash(s->ini) == s->hash) (void)dock_scenario_from_text(s->ini, "ScenarioParams", &p, &err);
      break;
    }
    case DOCK_T_APPROACH_PLAN: {
      const Docking_ApproachPlan *s = sample;
      static dock_plant pl;
      double x0[DOCK_PLANT_NX];
      dock_plant_initial_state_coast(&prm, s->U_planned, x0);
      pl = pl0;
      if (dock_plant_reset(&pl, x0, &err) != DOCK_OK) die("dock_plant_reset refused an accepted ApproachPlan", err.msg);
      break;
    }
    case DOCK_T_THRUST_COMMAND:
    case DOCK_T_ACTUATOR_COMMAND: handle_command(sample); break;
    case DOCK_T_PROBE_SENSOR: {
      const Docking_ProbeSensor *s = sample;
      dock_impedance c = ctl0;
      dock_impedance_input x = {s->extension, s->extension_rate, s->F_ix};
      double issued, applied;
      if (dock_impedance_step(&c, &x, &issued, &applied) != DOCK_OK)
        die("dock_impedance_step", "refused an accepted ProbeSensor");
      if (!isfinite(issued) || !isfinite(applied)) die("dock_impedance_step", "non-finite command from an accepted sample");
      break;
    }
    case DOCK_T_LATCH_SENSOR: handle_latch_sensor(sample); break;
    case DOCK_T_RELNAV_SENSOR: {
      const Docking_RelNavSensor *s = sample;
      dock_guidance g = gd0;
      dock_guidance_input in = {s->gap, s->u_rel, DOCK_GUIDANCE_LATCH_PENDING};
      double F = 0;
      if (dock_guidance_step(&g, &in, &F) == DOCK_OK && !(fabs(F) <= prm.thrust_max))
        die("dock_guidance_step", "thrust beyond thrust_max from an accepted sample");
      break;
    }
    case DOCK_T_PLANT_TRUTH: {
      const Docking_PlantTruth *s = sample;
      dock_row row;
      dock_conv_row_from_truth(s, &row);
      for (uint32_t i = 0; i < s->events._length; i++) {
        dock_plant_event ev;
        dock_conv_event_from_sample(&s->events._buffer[i], &ev);
        (void)dock_plant_event_name(ev.kind);
      }
      break;
    }
    case DOCK_T_LATCH_STATUS: {
      const Docking_LatchStatus *s = sample;
      dock_latch_summary sum;
      dock_conv_summary_from_status(s, &sum);
      (void)dock_guidance_latch_from_summary(sum.latched, sum.has_u_rel_post, sum.U_rel_post_first);
      (void)dock_latch_verdict_name(sum.verdict);
      break;
    }
    case DOCK_T_COMPONENT_HEALTH: /* read by the executor only: its check is the whole of it */
    case DOCK_T_FAULT_REPORT:     /* read by GNC's and the recorder's handlers: numbers passed on */
    case DOCK_T_COUNT: break;
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  if (size < 1 || size > 65536) return 0;
  const dds_topic_descriptor_t *desc = dock_topic_info_of(FUZZ_TOPIC)->desc;
  bool bswap = (data[0] & 1) != 0;
  uint32_t n = (uint32_t)(size - 1);
  char *buf = malloc(n ? n : 1);
  memcpy(buf, data + 1, n);
  uint32_t off = 0;
  /* Cyclone's own validation of received CDR; it byte-swaps in place when needed */
  if (dds_stream_normalize_data(buf, &off, n, bswap, XCDR1, desc->m_ops) != NULL) {
    void *sample = calloc(1, desc->m_size);
    dds_istream_t is;
    dds_istream_init(&is, off, buf, XCDR1);
    dds_stream_read(&is, sample, desc->m_ops);
    dds_istream_fini(&is);
    dock_error err = {{0}};
    int rc;
    /* the very check the executor runs at dispatch: the topic's row */
    /* the full check a reader of the topic runs: its owner's domain check where it has one */
    dock_sample_check_fn check = FUZZ_TOPIC == DOCK_T_PLANT_TRUTH    ? dock_plant_check_truth_any
                                 : FUZZ_TOPIC == DOCK_T_LATCH_STATUS ? dock_latch_check_status_any
                                                                     : dock_sample_checks[FUZZ_TOPIC];
    rc = check(sample, &lim, &err);
    if (rc == DOCK_OK)
      handle(sample);
    else if (err.msg[0] == '\0')
      die("check", "refused without a message");
    dds_stream_free_sample(sample, desc->m_ops);
    free(sample);
  }
  free(buf);
  return 0;
}
