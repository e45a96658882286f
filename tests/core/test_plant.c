/* The plant library: event location, integration accuracy, energy, limits and error paths. */
#include <math.h>
#include <string.h>

#include "dock_plant.h"
#include "dock_sensors.h"
#include "test_util.h"

static dock_plant pl; /* large: keep off the stack */

static int find_event(const dock_plant_step_report *r, dock_plant_event_kind k)
{
  for (int i = 0; i < r->n_events; i++)
    if (r->events[i].kind == k) return i;
  return -1;
}

/* Run open loop with a constant command, collecting the times of one event kind. */
static int run_open_loop(const dock_params *prm, double U, double F_c, double t_end, dock_plant_event_kind kind, double *times,
                         int max_times)
{
  dock_error err;
  CU_ASSERT_FATAL(dock_plant_init(&pl, prm, &err) == DOCK_OK);
  double x0[DOCK_PLANT_NX];
  dock_plant_initial_state_coast(prm, U, x0);
  CU_ASSERT_FATAL(dock_plant_reset(&pl, x0, &err) == DOCK_OK);
  dock_plant_input in = {F_c, 0.0};
  dock_plant_step_report rep;
  int n = 0;
  while (dock_plant_time(&pl) < t_end && !pl.ended) {
    CU_ASSERT_FATAL(dock_plant_step(&pl, &in, &rep, &err) == DOCK_OK);
    for (int i = 0; i < rep.n_events; i++)
      if (rep.events[i].kind == kind && n < max_times) times[n++] = rep.events[i].t;
  }
  return n;
}

/* The load cell reads the true contact force plus its bias (a truth the controller does not know),
 * in contact as well as out of it. */
static void test_load_cell_reads_contact_force_plus_bias(void)
{
  dock_params p = scenario_with("load_cell=ideal", "load_cell_bias=2.5", NULL);
  dock_error err;
  CU_ASSERT_FATAL(dock_plant_init(&pl, &p, &err) == DOCK_OK);
  double x0[DOCK_PLANT_NX];
  dock_plant_initial_state_coast(&p, 0.6, x0);
  CU_ASSERT_FATAL(dock_plant_reset(&pl, x0, &err) == DOCK_OK);
  dock_plant_input in = {0.0, 0.0};
  dock_plant_step_report rep;
  int in_contact = 0;
  for (int k = 0; k < 1500 && !pl.ended; k++) {
    double ext, rate, F_read, F_true, F_y;
    dock_sensor_probe(&pl, &ext, &rate, &F_read);
    dock_plant_contact_force(&pl, &F_true, &F_y);
    CU_ASSERT_DOUBLE_EQUAL(F_read, F_true + 2.5, 1e-12);
    if (F_true != 0.0) in_contact++;
    CU_ASSERT_FATAL(dock_plant_step(&pl, &in, &rep, &err) == DOCK_OK);
  }
  CU_ASSERT(in_contact > 10); /* the bias was read in contact too */
}

static void test_free_flight_onset_time_is_exact(void)
{
  dock_params p = scenario_with("U=0.7", NULL);
  double t[4];
  int n = run_open_loop(&p, 0.7, 0.0, 1.0, DOCK_PLANT_EV_CONTACT_BEGIN, t, 4);
  CU_ASSERT_EQUAL_FATAL(n, 1);
  /* no force acts before contact: the gap 0.6 m closes at exactly 0.6 / U */
  CU_ASSERT_DOUBLE_EQUAL(t[0], 0.6 / 0.7, 1e-12);
}

static void test_event_times_do_not_depend_on_the_period(void)
{
  /* Open loop with zero command: the continuous trajectory is the same whatever the period,
   * so the located instants must agree to the integration error, whatever dt is. */
  const char *dts[] = {"dt_control=1e-3", "dt_control=1e-4", "dt_control=7.3e-4"};
  double ref[8] = {0};
  int nref = 0;
  for (int d = 0; d < 3; d++) {
    dock_params p = scenario_with(dts[d], "e_star=0.6", NULL);
    double tb[8], te[8];
    int nb = run_open_loop(&p, 0.7, 0.0, 2.0, DOCK_PLANT_EV_CONTACT_BEGIN, tb, 8);
    int ne = run_open_loop(&p, 0.7, 0.0, 2.0, DOCK_PLANT_EV_CONTACT_END, te, 8);
    CU_ASSERT_FATAL(nb >= 1 && ne >= 1);
    if (d == 0) {
      ref[0] = tb[0];
      ref[1] = te[0];
      nref = 2;
    } else {
      printf("\n    %s: onset differs by %.3g s, end by %.3g s", dts[d], tb[0] - ref[0], te[0] - ref[1]);
      CU_ASSERT_DOUBLE_EQUAL(tb[0], ref[0], 1e-11);
      CU_ASSERT_DOUBLE_EQUAL(te[0], ref[1], 1e-11);
    }
  }
  CU_ASSERT_EQUAL(nref, 2);
}

static void test_brief_double_crossing_inside_one_period_is_found(void)
{
  /* The tip starts 20 nm short of the latch, closing at 1 mm/s, and the actuator pulls it back
   * at 10 m/s^2: it crosses A at about 20 us and would turn back 30 nm past it, long before the
   * period ends, and both period ends are short of A. The step must still see the impact. */
  dock_params p = scenario_with("dt_control=1e-3", NULL);
  dock_error err;
  CU_ASSERT_FATAL(dock_plant_init(&pl, &p, &err) == DOCK_OK);
  double x0[DOCK_PLANT_NX];
  dock_plant_initial_state_coast(&p, 0.0, x0);
  x0[DOCK_PX2] = x0[DOCK_PX3] - 2e-8;
  x0[DOCK_PX1] = x0[DOCK_PX2] - p.L0;
  x0[DOCK_PV2] = 1e-3;
  CU_ASSERT_FATAL(dock_plant_reset(&pl, x0, &err) == DOCK_OK);
  dock_plant_input in = {-10.0 * p.m2, 0.0};
  dock_plant_step_report rep;
  CU_ASSERT_FATAL(dock_plant_step(&pl, &in, &rep, &err) == DOCK_OK);
  int b = find_event(&rep, DOCK_PLANT_EV_CONTACT_BEGIN);
  CU_ASSERT_FATAL(b >= 0);
  /* p(t) = -2e-8 + 1e-3 t - 5 t^2 = 0 at t = 2.0e-5 s (the earlier root) */
  double t_exact = (1e-3 - sqrt(1e-6 - 4 * 5 * 2e-8)) / (2 * 5);
  CU_ASSERT_DOUBLE_EQUAL(rep.events[b].t, t_exact, 1e-12);
  CU_ASSERT(find_event(&rep, DOCK_PLANT_EV_CONTACT_END) > b);
  CU_ASSERT(pl.x[DOCK_PX2] - pl.x[DOCK_PX3] < 0.0);
}

static void test_elastic_impact_conserves_x_energy(void)
{
  /* x-axis energy plus the work of the held actuator force is constant; the pawl is driven by
   * F_iy without a reaction on the x-axis (docs/model.md, section 3), so it is left out. */
  dock_params p = scenario_with("U=0.7", NULL);
  dock_error err;
  CU_ASSERT_FATAL(dock_plant_init(&pl, &p, &err) == DOCK_OK);
  double x0[DOCK_PLANT_NX];
  dock_plant_initial_state_coast(&p, 0.7, x0);
  CU_ASSERT_FATAL(dock_plant_reset(&pl, x0, &err) == DOCK_OK);
  double e0 = dock_plant_energy_x(&pl, pl.phase, pl.x), work = 0.0, worst = 0.0;
  int impacts = 0;
  dock_plant_step_report rep;
  while (dock_plant_time(&pl) < 1.2) {
    /* a crude proportional command: it does work during the impact */
    dock_plant_input in = {-500.0 * (pl.x[DOCK_PX2] - pl.x[DOCK_PX1] - p.L0), 0.0};
    double ext0 = pl.x[DOCK_PX2] - pl.x[DOCK_PX1];
    CU_ASSERT_FATAL(dock_plant_step(&pl, &in, &rep, &err) == DOCK_OK);
    impacts += find_event(&rep, DOCK_PLANT_EV_CONTACT_BEGIN) >= 0;
    work += in.F_c * ((pl.x[DOCK_PX2] - pl.x[DOCK_PX1]) - ext0);
    double e = dock_plant_energy_x(&pl, pl.phase, pl.x);
    worst = fmax(worst, fabs(e - e0 - work));
  }
  CU_ASSERT_EQUAL(impacts, 1);
  printf("\n    worst |E - E0 - W| = %.3g J of E0 = %.6g J (relative %.3g)", worst, e0, worst / e0);
  CU_ASSERT(worst < 1e-9 * e0);
}

static void test_damped_contact_locates_force_zero_and_loses_energy(void)
{
  dock_params p = scenario_with("U=0.7", "e_star=0.5", NULL);
  double t0[4], te[4];
  int n0 = run_open_loop(&p, 0.7, 0.0, 1.2, DOCK_PLANT_EV_FORCE_ZERO, t0, 4);
  int ne = run_open_loop(&p, 0.7, 0.0, 1.2, DOCK_PLANT_EV_CONTACT_END, te, 4);
  CU_ASSERT_FATAL(n0 >= 1 && ne >= 1);
  CU_ASSERT(t0[0] < te[0]); /* Kelvin-Voigt: the force lets go before the surfaces part */
  double fx, fy;
  dock_plant_contact_force(&pl, &fx, &fy);
  CU_ASSERT(fx == 0.0);

  /* The energy: open loop (no actuator work) and b_t = 0, so the x-axis energy changes only in
   * the contact. Between the onset and the end of impact 1 (p = 0 at both: no contact potential)
   * it must drop by what the damper takes of the pair's relative kinetic energy. With an impulsive
   * contact (t_imp = 1 ms, against 1.5 s for the drogue spring) the pair (m2, m3) is an isolated
   * damped oscillator, solved here in closed form: the force K p + B dp reaches zero at
   * wd t = pi - atan(2 z sqrt(1 - z^2) / (1 - 2 z^2)), and the pair parts with the relative speed
   * it has then, e_c v0 (above e* v0: the clamp drops the tensile part). It must lose
   * (1 - e_c^2) of 1/2 mu_i v0^2, to 0.1 % (the slow springs). */
  p = scenario_with("U=0.7", "e_star=0.5", "t_imp=1e-3", NULL);
  dock_error err;
  CU_ASSERT_FATAL(dock_plant_init(&pl, &p, &err) == DOCK_OK);
  double x0[DOCK_PLANT_NX];
  dock_plant_initial_state_coast(&p, 0.7, x0);
  CU_ASSERT_FATAL(dock_plant_reset(&pl, x0, &err) == DOCK_OK);
  dock_plant_input in = {0.0, 0.0};
  dock_plant_step_report rep;
  double e_in = NAN, e_out = NAN, dp_in = NAN, dp_out = NAN;
  while (dock_plant_time(&pl) < 1.2 && isnan(e_out) && !pl.ended) {
    CU_ASSERT_FATAL(dock_plant_step(&pl, &in, &rep, &err) == DOCK_OK);
    for (int i = 0; i < rep.n_events; i++) {
      const double *x = rep.events[i].x;
      if (rep.events[i].kind == DOCK_PLANT_EV_CONTACT_BEGIN && isnan(e_in)) {
        e_in = dock_plant_energy_x(&pl, DOCK_PLANT_PHASE_APART, x);
        dp_in = x[DOCK_PV2] - x[DOCK_PV3];
      }
      if (rep.events[i].kind == DOCK_PLANT_EV_CONTACT_END && !isnan(e_in) && isnan(e_out)) {
        e_out = dock_plant_energy_x(&pl, DOCK_PLANT_PHASE_APART, x);
        dp_out = x[DOCK_PV2] - x[DOCK_PV3];
      }
    }
  }
  CU_ASSERT_FATAL(!isnan(e_in) && !isnan(e_out));
  double mu_i = p.m2 * p.m3 / (p.m2 + p.m3), ke_rel = 0.5 * mu_i * dp_in * dp_in;
  double w = sqrt(p.K_i / mu_i), z = dock_contact_damping(&p) / (2.0 * sqrt(p.K_i * mu_i)), r = sqrt(1.0 - z * z);
  double t_f = (M_PI - atan(2.0 * z * r / (1.0 - 2.0 * z * z))) / (w * r);
  double e_c = exp(-z * w * t_f) * fabs(cos(w * r * t_f) - z / r * sin(w * r * t_f));
  double lost = e_in - e_out, want = (1.0 - e_c * e_c) * ke_rel;
  printf("\n    impact 1 loses %.6g J, the isolated pair %.6g J (e_c = %.4f, e* = %.2f), dp %.4g -> %.4g m/s", lost, want, e_c,
         p.e_star, dp_in, dp_out);
  CU_ASSERT(lost > 0.0);
  CU_ASSERT_DOUBLE_EQUAL(lost, want, 0.001 * ke_rel);
  /* and the energy agrees with the velocities: what the pair lost is what the local motion lost */
  CU_ASSERT_DOUBLE_EQUAL(lost, 0.5 * mu_i * (dp_in * dp_in - dp_out * dp_out), 0.01 * ke_rel);
}

static void test_hunt_crossley_contact_is_elastic_with_e_star_1(void)
{
  dock_params p = scenario_with("contact=hc", "K_i=1e8", "U=0.05", "m1=150", "m2=40", "m3=30", "m4=2500", NULL);
  dock_error err;
  CU_ASSERT_FATAL(dock_plant_init(&pl, &p, &err) == DOCK_OK);
  double x0[DOCK_PLANT_NX];
  dock_plant_initial_state_coast(&p, 0.05, x0);
  CU_ASSERT_FATAL(dock_plant_reset(&pl, x0, &err) == DOCK_OK);
  dock_plant_step_report rep;
  dock_plant_input in = {0.0, 0.0};
  double dp_in = NAN, dp_out = NAN;
  while (dock_plant_time(&pl) < 14.0 && isnan(dp_out)) {
    CU_ASSERT_FATAL(dock_plant_step(&pl, &in, &rep, &err) == DOCK_OK);
    for (int i = 0; i < rep.n_events; i++) {
      const double *x = rep.events[i].x;
      if (rep.events[i].kind == DOCK_PLANT_EV_CONTACT_BEGIN) dp_in = x[DOCK_PV2] - x[DOCK_PV3];
      if (rep.events[i].kind == DOCK_PLANT_EV_CONTACT_END) dp_out = x[DOCK_PV2] - x[DOCK_PV3];
    }
  }
  CU_ASSERT_FATAL(!isnan(dp_in) && !isnan(dp_out));
  /* elastic: the local relative speed reverses; the slow springs change it a little */
  CU_ASSERT_DOUBLE_EQUAL(dp_out, -dp_in, 0.01 * dp_in);
}

static void test_model_limit_ends_the_run_at_r3x(void)
{
  /* heavy case A at 1 m/s drives the tip through the validity region */
  dock_params p = scenario_with("m1=40", "m2=1500", "m3=2000", "m4=20", "U=1", NULL);
  double t[2];
  int n = run_open_loop(&p, 1.0, 0.0, 3.0, DOCK_PLANT_EV_MODEL_LIMIT, t, 2);
  CU_ASSERT_EQUAL_FATAL(n, 1);
  CU_ASSERT(pl.ended);
  CU_ASSERT_DOUBLE_EQUAL(pl.x[DOCK_PX2] - pl.x[DOCK_PX3], p.r3x, 1e-12);
  dock_error err;
  dock_plant_step_report rep;
  dock_plant_input in = {0, 0};
  CU_ASSERT_EQUAL(dock_plant_step(&pl, &in, &rep, &err), DOCK_ERR_STATE);
}

static void test_rejects_nan_and_over_limit_commands(void)
{
  dock_params p = scenario_with("F_c_max=100", NULL);
  dock_error err;
  CU_ASSERT_FATAL(dock_plant_init(&pl, &p, &err) == DOCK_OK);
  double x0[DOCK_PLANT_NX];
  dock_plant_initial_state_coast(&p, 0.5, x0);
  CU_ASSERT_FATAL(dock_plant_reset(&pl, x0, &err) == DOCK_OK);
  dock_plant_step_report rep;
  dock_plant_input bad[] = {{NAN, 0}, {150.0, 0}, {-100.5, 0}, {0, INFINITY}};
  for (int i = 0; i < 4; i++) CU_ASSERT_EQUAL(dock_plant_step(&pl, &bad[i], &rep, &err), DOCK_ERR_BAD_INPUT);
  CU_ASSERT_EQUAL(pl.rejected_inputs, 4);
  CU_ASSERT_EQUAL(pl.step, 0);
  CU_ASSERT(memcmp(pl.x, x0, sizeof x0) == 0);
  dock_plant_input ok = {100.0, 0};
  CU_ASSERT_EQUAL(dock_plant_step(&pl, &ok, &rep, &err), DOCK_OK);
  CU_ASSERT_EQUAL(pl.step, 1);
}

static void test_rejects_open_pawl_or_tip_past_latch_at_reset(void)
{
  dock_params p = scenario_with(NULL, NULL);
  dock_error err;
  CU_ASSERT_FATAL(dock_plant_init(&pl, &p, &err) == DOCK_OK);
  double x0[DOCK_PLANT_NX];
  dock_plant_initial_state_coast(&p, 0.5, x0);
  x0[DOCK_PY3] = 0.0;
  CU_ASSERT_EQUAL(dock_plant_reset(&pl, x0, &err), DOCK_ERR_BAD_INPUT);
  dock_plant_initial_state_coast(&p, 0.5, x0);
  x0[DOCK_PX2] = x0[DOCK_PX3] + 0.01;
  CU_ASSERT_EQUAL(dock_plant_reset(&pl, x0, &err), DOCK_ERR_BAD_INPUT);
  dock_params raw;
  dock_params_defaults(&raw);
  CU_ASSERT_EQUAL(dock_plant_init(&pl, &raw, &err), DOCK_ERR_BAD_PARAM); /* not finalized */
}

static void test_same_inputs_give_bit_identical_states(void)
{
  static dock_plant a, b;
  dock_params p = scenario_with("U=0.7", "e_star=0.8", NULL);
  dock_error err;
  double x0[DOCK_PLANT_NX];
  dock_plant_initial_state_coast(&p, 0.7, x0);
  CU_ASSERT_FATAL(dock_plant_init(&a, &p, &err) == DOCK_OK && dock_plant_reset(&a, x0, &err) == DOCK_OK);
  CU_ASSERT_FATAL(dock_plant_init(&b, &p, &err) == DOCK_OK && dock_plant_reset(&b, x0, &err) == DOCK_OK);
  dock_plant_step_report ra, rb;
  for (int k = 0; k < 1500; k++) {
    dock_plant_input in = {-300.0 * (a.x[DOCK_PX2] - a.x[DOCK_PX1] - p.L0), 0.0};
    CU_ASSERT_FATAL(dock_plant_step(&a, &in, &ra, &err) == DOCK_OK && dock_plant_step(&b, &in, &rb, &err) == DOCK_OK);
    CU_ASSERT_FATAL(memcmp(a.x, b.x, sizeof a.x) == 0);
    CU_ASSERT_FATAL(ra.n_events == rb.n_events);
  }
}

int main(void)
{
  static const test_entry tests[] = {
      {"test_free_flight_onset_time_is_exact", test_free_flight_onset_time_is_exact},
      {"test_load_cell_reads_contact_force_plus_bias", test_load_cell_reads_contact_force_plus_bias},
      {"test_event_times_do_not_depend_on_the_period", test_event_times_do_not_depend_on_the_period},
      {"test_brief_double_crossing_inside_one_period_is_found", test_brief_double_crossing_inside_one_period_is_found},
      {"test_elastic_impact_conserves_x_energy", test_elastic_impact_conserves_x_energy},
      {"test_damped_contact_locates_force_zero_and_loses_energy", test_damped_contact_locates_force_zero_and_loses_energy},
      {"test_hunt_crossley_contact_is_elastic_with_e_star_1", test_hunt_crossley_contact_is_elastic_with_e_star_1},
      {"test_model_limit_ends_the_run_at_r3x", test_model_limit_ends_the_run_at_r3x},
      {"test_rejects_nan_and_over_limit_commands", test_rejects_nan_and_over_limit_commands},
      {"test_rejects_open_pawl_or_tip_past_latch_at_reset", test_rejects_open_pawl_or_tip_past_latch_at_reset},
      {"test_same_inputs_give_bit_identical_states", test_same_inputs_give_bit_identical_states},
      {NULL, NULL}};
  return run_suite("plant", tests);
}
