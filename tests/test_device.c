/* test_device.c - gait_spec's device kinds (src/device.c; issue 31;
 * docs/spec.md, "Devices"):
 *   - the shapes at known points: the phase profile's piecewise cubic
 *     Hermite (0 at onset and offset, the peak at its time, zero slopes at
 *     the three nodes, C1), its torque from the time since the heel strike
 *     over the stride; the myoelectric torque below and at its cap; the
 *     clutch-spring's torque engaged, slack and disengaged;
 *   - every device field absent or its kind off (the timing fields changed)
 *     gives the golden objective to the bit;
 *   - bad values are refused by name: negative stiffness, peak time at 0 or
 *     100, a rise that puts the onset before the heel strike, a fall that
 *     puts the offset after the stride, NaN, a cap of 0, a delay beyond the
 *     history;
 *   - in a run: the phase profile is timed by the previous stride (each
 *     heel strike records the stride just ended, the first the nominal one)
 *     and its torque is the shape at that phase; the myoelectric torque is
 *     the gain times the leg's SOL activation exo_emg_delay ago (the dense
 *     output's), and never above the cap; the clutch engages at foot flat,
 *     releases after toe-off at zero force, and its work over each engaged-
 *     released cycle is 0 (integrated inside the steps from the dense
 *     output) while it takes in and gives back much more;
 *   - the device failing mid-walk (gait_env.device_off_t): unset, or set past
 *     the end of the run, the bits are unchanged (the golden objective); set,
 *     the run is the same bits as without it up to h_max before it, and from it on every device's torque and power is exactly 0
 *     (the built-in kinds and a caller's callback), while before it the
 *     devices worked; a negative or NaN time is refused by name. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "../gait.h"
#include "../src/gait_internal.h"
#include "harness.h"
#include "golden.h"

#define Y_ACT (2 * GAIT_NQ)

static int named(const gait_spec *sp, const char *field)
{
    const char *range = NULL, *f = gait_spec_invalid(sp, &range);
    int ok = f && !strcmp(f, field) && range && range[0] && gait_spec_check(sp) == GAIT_EINVAL;
    if (!ok) printf("FAIL   expected field %s, got %s\n", field, f ? f : "NULL");
    return ok;
}

/* ------------------------------------------------------------- shapes */

static void test_shapes(void)
{
    gait_spec sp;
    double h = 1e-6, worst = 0.0;
    int i;
    gait_spec_default(&sp);
    sp.exo_phase_peak = 0.385;
    sp.exo_phase_peak_time = 52.3, sp.exo_phase_rise = 23.7, sp.exo_phase_fall = 9.1;
    /* the nodes: 0, 1, 0, and 0 outside */
    CHECK(gaitX_phase_shape(&sp, 52.3 - 23.7) == 0.0);
    CHECK(gaitX_phase_shape(&sp, 52.3) == 1.0);
    CHECK(gaitX_phase_shape(&sp, 52.3 + 9.1) == 0.0);
    CHECK(gaitX_phase_shape(&sp, 12.0) == 0.0 && gaitX_phase_shape(&sp, 77.0) == 0.0);
    CHECK(gaitX_phase_shape(&sp, -5.0) == 0.0 && gaitX_phase_shape(&sp, 130.0) == 0.0);
    /* halfway up and down: s^2 (3 - 2 s) at s = 1/2 is 1/2; at a quarter 5/32 */
    CHECK_NEAR(gaitX_phase_shape(&sp, 52.3 - 23.7 / 2), 0.5, 1e-15);
    CHECK_NEAR(gaitX_phase_shape(&sp, 52.3 + 9.1 / 2), 0.5, 1e-15);
    CHECK_NEAR(gaitX_phase_shape(&sp, 52.3 - 0.75 * 23.7), 5.0 / 32.0, 1e-15);
    CHECK_NEAR(gaitX_phase_shape(&sp, 52.3 + 0.75 * 9.1), 5.0 / 32.0, 1e-15);
    /* zero slopes at the nodes (one-sided differences ~ h / segment) */
    CHECK(fabs(gaitX_phase_shape(&sp, 52.3 - 23.7 + h)) / h < 1e-5);
    CHECK(fabs(gaitX_phase_shape(&sp, 52.3 - h) - 1.0) / h < 1e-5);
    CHECK(fabs(gaitX_phase_shape(&sp, 52.3 + h) - 1.0) / h < 1e-5);
    CHECK(fabs(gaitX_phase_shape(&sp, 52.3 + 9.1 - h)) / h < 1e-5);
    /* rises, then falls, within [0, 1] */
    for (i = 1; i < 400; i++) {
        double p = 28.0 + 34.0 * i / 400.0, a = gaitX_phase_shape(&sp, p),
               b = gaitX_phase_shape(&sp, p + 34.0 / 400.0);
        CHECK(a >= 0.0 && a <= 1.0);
        if (p + 34.0 / 400.0 <= 52.3) CHECK(b >= a);
        if (p >= 52.3) CHECK(b <= a);
        if (fabs(b - a) > worst) worst = fabs(b - a);
    }
    CHECK(worst < 0.02); /* no jump (C0; the slope is at most 1.5 / rise) */
    /* the torque: N m/kg x the mass x the shape at 100 x since / stride */
    CHECK(gaitX_phase_torque(&sp, 80.0, 0.523 * 0.947, 0.947) == 0.385 * 80.0);
    CHECK_NEAR(gaitX_phase_torque(&sp, 80.0, 0.947 * (52.3 + 4.55) / 100.0, 0.947), 0.385 * 80.0 * 0.5, 1e-12);
    CHECK(gaitX_phase_torque(&sp, 80.0, 0.4, 0.0) == 0.0); /* no heel strike yet */
    CHECK(gaitX_phase_torque(&sp, 80.0, 0.947 * 0.7, 0.947) == 0.0);
    /* the same time since the heel strike is a later phase after a shorter stride */
    CHECK(gaitX_phase_torque(&sp, 80.0, 0.50, 0.947) != gaitX_phase_torque(&sp, 80.0, 0.50, 0.9));

    /* myoelectric: gain x activation, then the cap */
    sp.exo_emg_gain = 2.385, sp.exo_emg_max = 0.731;
    CHECK_NEAR(gaitX_emg_torque(&sp, 80.0, 0.2), 2.385 * 0.2 * 80.0, 1e-12);
    CHECK(gaitX_emg_torque(&sp, 80.0, 0.2) < 0.731 * 80.0);
    CHECK(gaitX_emg_torque(&sp, 80.0, 0.5) == 0.731 * 80.0);
    CHECK(gaitX_emg_torque(&sp, 80.0, 1.0) == 0.731 * 80.0);
    CHECK(gaitX_emg_torque(&sp, 80.0, 0.0) == 0.0);
    CHECK(gaitX_emg_torque(&sp, 91.5, 0.1) > gaitX_emg_torque(&sp, 80.0, 0.1)); /* per kg */

    /* clutch-spring: engaged and stretched only */
    sp.clutch_k = 187.3;
    CHECK_NEAR(gaitX_clutch_torque(&sp, GAIT_CLUTCH_ENGAGED, -0.123, 0.077), 187.3 * 0.2, 1e-12);
    CHECK(gaitX_clutch_torque(&sp, GAIT_CLUTCH_ENGAGED, -0.123, -0.2) == 0.0); /* slack */
    CHECK(gaitX_clutch_torque(&sp, GAIT_CLUTCH_ARMED, -0.123, 0.077) == 0.0);
    CHECK(gaitX_clutch_torque(&sp, GAIT_CLUTCH_FREE, -0.123, 0.077) == 0.0);
    {   /* a cycle: engaged at q0, stretched, back past q0 (the release):
         * the work sum tau dq is 0, the work taken in is not */
        double q0 = -0.1412, w = 0.0, win = 0.0, qa = q0;
        int k, n = 20000;
        for (k = 1; k <= n; k++) {
            double t = (double)k / n, qb = q0 + 0.2713 * sin(GAIT_PI * t) - 0.05 * t,
                   ta = gaitX_clutch_torque(&sp, GAIT_CLUTCH_ENGAGED, q0, qa),
                   tb = gaitX_clutch_torque(&sp, GAIT_CLUTCH_ENGAGED, q0, qb),
                   dw = -0.5 * (ta + tb) * (qb - qa); /* plantarflexion torque: -q work */
            w += dw;
            if (dw < 0.0) win -= dw;
            qa = qb;
        }
        CHECK(win > 5.0 && fabs(w) < 1e-6 * win);
    }
}

/* --------------------------------------------------- absent = today's bits */

static void test_absent(void)
{
    gait_spec sp;
    gait_result r;
    double p[GAIT_NPARAM];
    gait_params_default(p);
    gait_spec_default(&sp);
    CHECK(sp.exo_phase_peak == 0.0 && sp.exo_emg_gain == 0.0 && sp.clutch_k == 0.0);
    CHECK(sp.exo_phase_stride0 == 0.9 && sp.exo_phase_peak_time == 50.0);
    /* each kind off, its other fields away from their defaults */
    sp.exo_phase_peak_time = 41.7, sp.exo_phase_rise = 30.3, sp.exo_phase_fall = 17.9;
    sp.exo_phase_stride0 = 1.37;
    sp.exo_emg_max = 2.2, sp.exo_emg_delay = 0.0213;
    CHECK(gait_spec_check(&sp) == GAIT_OK);
    CHECK(gait_eval_spec(p, NULL, &sp, &r) == GAIT_OK && r.objective == GOLDEN_DEFAULT_OBJECTIVE &&
          r.device_power == 0.0 && r.device_power_pos == 0.0);
    /* and as text: a model file naming them at 0 */
    gait_spec_default(&sp);
    {
        const char *text = "exo_phase_peak 0\nexo_emg_gain 0\nclutch_k 0\n";
        CHECK(gait_spec_parse(text, strlen(text), &sp, NULL, NULL) == GAIT_OK);
    }
    CHECK(gait_eval_spec(p, NULL, &sp, &r) == GAIT_OK && r.objective == GOLDEN_DEFAULT_OBJECTIVE);
}

/* ---------------------------------------------------------- validation */

static void test_invalid(void)
{
    gait_spec d, e;
    gait_result r;
    double p[GAIT_NPARAM];
    int line = 0;
    const char *why = NULL;
    gait_spec_default(&d);
    gait_params_default(p);
    e = d; e.clutch_k = -1.0; CHECK(named(&e, "clutch_k"));
    e = d; e.clutch_k = NAN; CHECK(named(&e, "clutch_k"));
    e = d; e.exo_phase_peak = -0.1; CHECK(named(&e, "exo_phase_peak"));
    e = d; e.exo_phase_peak = 3.5; CHECK(named(&e, "exo_phase_peak"));
    e = d; e.exo_phase_peak_time = 0.0; CHECK(named(&e, "exo_phase_peak_time"));
    e = d; e.exo_phase_peak_time = 100.0; CHECK(named(&e, "exo_phase_peak_time"));
    e = d; e.exo_phase_peak_time = NAN; CHECK(named(&e, "exo_phase_peak_time"));
    e = d; e.exo_phase_rise = 0.0; CHECK(named(&e, "exo_phase_rise"));
    e = d; e.exo_phase_fall = -2.0; CHECK(named(&e, "exo_phase_fall"));
    /* the onset before the heel strike, the offset after the stride */
    e = d; e.exo_phase_peak_time = 30.0, e.exo_phase_rise = 30.5; CHECK(named(&e, "exo_phase_rise"));
    e = d; e.exo_phase_peak_time = 30.0, e.exo_phase_rise = 30.0; CHECK(gait_spec_check(&e) == GAIT_OK);
    e = d; e.exo_phase_peak_time = 85.0, e.exo_phase_fall = 15.5; CHECK(named(&e, "exo_phase_fall"));
    e = d; e.exo_phase_peak_time = 85.0, e.exo_phase_fall = 15.0; CHECK(gait_spec_check(&e) == GAIT_OK);
    e = d; e.exo_phase_stride0 = 0.0; CHECK(named(&e, "exo_phase_stride0"));
    e = d; e.exo_emg_gain = -1.0; CHECK(named(&e, "exo_emg_gain"));
    e = d; e.exo_emg_max = 0.0; CHECK(named(&e, "exo_emg_max"));
    e = d; e.exo_emg_delay = 0.05; CHECK(named(&e, "exo_emg_delay")); /* beyond the history */
    /* refused by the runs, and as text */
    e = d; e.exo_phase_peak = 0.2, e.exo_phase_peak_time = 95.0;
    CHECK(named(&e, "exo_phase_fall"));
    CHECK(gait_eval_spec(p, NULL, &e, &r) == GAIT_EINVAL && r.objective == GAIT_OBJECTIVE_INVALID);
    e = d;
    CHECK(gait_spec_parse("exo_phase_peak_time nan\n", 24, &e, &line, &why) == GAIT_EPARSE && line == 1);
    CHECK(gait_spec_parse("clutch_k -150\n", 14, &e, &line, &why) == GAIT_OK && named(&e, "clutch_k"));
}

/* ------------------------------------------------------------- in a run */

/* The phase profile's stride: recorded at each heel strike as the stride
 * just ended (the nominal one at the leg's first), and the torque at a step
 * end the shape at (t - last heel strike) / that stride. */
static void test_phase_run(void)
{
    static gait_sim sim;
    gait_spec sp;
    gait_env env;
    double p[GAIT_NPARAM], hs_prev[2] = {-1.0, -1.0};
    int hs[2] = {0, 0}, checked = 0, torque_checked = 0, torque_on = 0, L, bad = 0, bad_t = 0;
    gait_params_default(p);
    gait_env_default(&env);
    env.duration = 3.0;
    gait_spec_default(&sp);
    sp.exo_phase_peak = 0.0231, sp.exo_phase_peak_time = 51.3, sp.exo_phase_rise = 24.1;
    sp.exo_phase_fall = 8.7, sp.exo_phase_stride0 = 0.873;
    CHECK(gait_sim_init_spec(&sim, p, &env, &sp) == GAIT_OK);
    CHECK(sim.dev.stride[0] == 0.0 && sim.dev.stride[1] == 0.0);
    while (gait_sim_step(&sim) == GAIT_OK) {
        gaitE_eval_out o;
        for (L = 0; L < 2; L++)
            if (sim.heel_strikes[L] != hs[L]) {
                double want = hs[L] == 0 ? 0.873 : sim.last_hs[L] - hs_prev[L];
                if (sim.dev.stride[L] != want) bad++;
                hs[L] = sim.heel_strikes[L];
                hs_prev[L] = sim.last_hs[L];
                checked++;
            }
        /* the torque with the state after the step's events */
        gaitE_rhs_eval(&sim, sim.ode.t, sim.ode.y, &o);
        for (L = 0; L < 2; L++) {
            double want = -gaitX_phase_torque(&sp, 80.0, sim.ode.t - sim.last_hs[L], sim.dev.stride[L]);
            if (hs[L] == 1 && sim.dev.stride[L] != 0.873) bad++; /* the first stride: nominal */
            if (o.dev[GAIT_Q_ANKLE_R + 3 * L] != want) bad_t++;
            if (want != 0.0) torque_on++;
            torque_checked++;
        }
    }
    CHECK(bad == 0 && bad_t == 0);
    CHECK(checked >= 4 && hs[0] >= 2 && hs[1] >= 2); /* measured strides on both legs */
    CHECK(torque_on > 100 && torque_checked > 1000);
    /* strides are not the nominal one: the phase is the measured stride's */
    CHECK(sim.dev.stride[0] != 0.873 && sim.dev.stride[1] != 0.873 && sim.dev.stride[0] > 0.5 &&
          sim.dev.stride[0] < 1.5);
    printf("info: phase profile 0.0231 N m/kg: %d heel strikes timed, the last strides %.4f and %.4f s\n",
           checked, sim.dev.stride[0], sim.dev.stride[1]);
}

/* The myoelectric torque: the gain times the leg's SOL activation
 * exo_emg_delay ago (the dense output's, read from the history), capped. */
static void test_emg_run(void)
{
    static gait_sim sim;
    gait_spec sp;
    gait_env env;
    double p[GAIT_NPARAM], tab_t[4096], tab_a[4096][2], worst = 0.0, top = 0.0;
    int ntab = 0, L, bad = 0, ncap = 0, nread = 0;
    gait_params_default(p);
    gait_env_default(&env);
    env.duration = 0.8;
    gait_spec_default(&sp);
    sp.exo_emg_gain = 0.0917, sp.exo_emg_max = 0.0251, sp.exo_emg_delay = 0.0137;
    CHECK(gait_sim_init_spec(&sim, p, &env, &sp) == GAIT_OK);
    while (gait_sim_step(&sim) == GAIT_OK) {
        gaitE_eval_out o;
        gait_frame f;
        double t = sim.ode.t, tm = 0.5 * (sim.ode.t_prev + sim.ode.t);
        int k;
        /* the activation at the step's middle, from the dense output */
        if (ntab < 4096 && gait_sim_frame_at(&sim, tm, &f) == GAIT_OK) {
            tab_t[ntab] = tm;
            for (L = 0; L < 2; L++) tab_a[ntab][L] = f.muscle_act[GAIT_M_SOL + GAIT_MUSCLE_LEFT * L];
            ntab++;
        }
        /* the history's head is the state's activation */
        for (L = 0; L < 2; L++)
            if (sim.head_sig[GAIT_SIG_ACT_SOL + L] != sim.ode.y[Y_ACT + GAIT_M_SOL + GAIT_MUSCLE_LEFT * L]) bad++;
        /* the delayed read against the recorded activation, where recorded */
        for (k = ntab - 1; k >= 0 && tab_t[k] > t - sp.exo_emg_delay - 0.002; k--) {}
        if (k >= 0 && tab_t[k] > t - 0.03 && tab_t[k] > 0.0)
            for (L = 0; L < 2; L++) {
                double e = fabs(gaitD_read(&sim, GAIT_SIG_ACT_SOL + L, tab_t[k]) - tab_a[k][L]);
                if (e > worst) worst = e;
                nread++;
            }
        gaitE_rhs_eval(&sim, t, sim.ode.y, &o);
        for (L = 0; L < 2; L++) {
            double a = gaitD_read(&sim, GAIT_SIG_ACT_SOL + L, t - sp.exo_emg_delay), tq = 0.0917 * a;
            double want = -(tq > 0.0251 ? 0.0251 : tq) * 80.0;
            if (o.dev[GAIT_Q_ANKLE_R + 3 * L] != want) bad++;
            if (-o.dev[GAIT_Q_ANKLE_R + 3 * L] > 0.0251 * 80.0) bad++;
            if (tq >= 0.0251) ncap++;
            if (a > top) top = a;
        }
    }
    CHECK(bad == 0);
    CHECK(nread > 100 && worst < 1e-3); /* linear interpolation on the 0.5 ms grid */
    CHECK(ncap > 10);                   /* the cap was reached */
    printf("info: myoelectric: delayed SOL activation read to %.2g of the dense output's (%d reads), "
           "largest %.3f, capped at %d step ends\n", worst, nread, top, ncap);
}

/* The clutch-spring over its cycles: engaged at foot flat, released after
 * toe-off when slack; the work of each engaged-released cycle, integrated
 * inside each step from the dense output (3-point Gauss-Legendre), is 0
 * against the work it takes in. */
static void test_clutch_run(void)
{
    static gait_sim sim;
    gait_spec sp;
    gait_env env;
    double p[GAIT_NPARAM], w[2] = {0, 0}, win[2] = {0, 0}, worst = 0.0, took = 0.0;
    int L, prev[2], cycles = 0, bad = 0, engaged_flat = 0;
    static const double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834},
                        gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    gait_params_default(p);
    gait_env_default(&env);
    env.duration = 6.0;
    gait_spec_default(&sp);
    sp.clutch_k = 1.913;
    CHECK(gait_sim_init_spec(&sim, p, &env, &sp) == GAIT_OK);
    prev[0] = sim.dev.clutch[0], prev[1] = sim.dev.clutch[1];
    CHECK(prev[0] == GAIT_CLUTCH_FREE && prev[1] == GAIT_CLUTCH_FREE);
    while (gait_sim_step(&sim) == GAIT_OK) {
        double t0 = sim.ode.t_prev, t1 = sim.ode.t;
        int k;
        for (L = 0; L < 2; L++) {
            const gait_devstate *ds = &sim.step_dev; /* the state the step was integrated with */
            if (ds->clutch[L] != GAIT_CLUTCH_ENGAGED) continue;
            for (k = 0; k < 3; k++) {
                gait_frame f;
                double t = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * gx[k], tq, pw;
                if (gait_sim_frame_at(&sim, t, &f) != GAIT_OK) bad++;
                tq = gaitX_clutch_torque(&sp, GAIT_CLUTCH_ENGAGED, ds->clutch_q0[L], f.q[GAIT_Q_ANKLE_R + 3 * L]);
                pw = -tq * f.qd[GAIT_Q_ANKLE_R + 3 * L];
                w[L] += 0.5 * (t1 - t0) * gw[k] * pw;
                if (pw < 0.0) win[L] -= 0.5 * (t1 - t0) * gw[k] * pw;
            }
        }
        for (L = 0; L < 2; L++) {
            int now = sim.dev.clutch[L];
            if (now == GAIT_CLUTCH_ENGAGED && prev[L] != GAIT_CLUTCH_ENGAGED) {
                /* at foot flat: in stance, heel and ball on the ground */
                double force[GAIT_NSPHERE][2];
                gait_contact(&sim.model, sim.ode.y, sim.ode.y + GAIT_NQ, force, NULL);
                if (sim.mode[L] == GAIT_MODE_STANCE && force[2 * L][1] > 0.0 && force[2 * L + 1][1] > 0.0 &&
                    sim.dev.clutch_q0[L] == sim.ode.y[GAIT_Q_ANKLE_R + 3 * L])
                    engaged_flat++;
                w[L] = win[L] = 0.0;
            }
            if (prev[L] == GAIT_CLUTCH_ENGAGED && now != GAIT_CLUTCH_ENGAGED) {
                /* released after toe-off, slack (a heel strike re-arms: not a release) */
                if (now == GAIT_CLUTCH_FREE) {
                    if (sim.mode[L] == GAIT_MODE_STANCE ||
                        sim.ode.y[GAIT_Q_ANKLE_R + 3 * L] > sim.dev.clutch_q0[L])
                        bad++;
                    if (fabs(w[L]) / win[L] > worst) worst = fabs(w[L]) / win[L];
                    if (win[L] > took) took = win[L];
                    cycles++;
                }
            }
            prev[L] = now;
        }
    }
    CHECK(bad == 0);
    CHECK(cycles >= 6 && engaged_flat >= cycles);
    CHECK(took > 0.05 && worst < 1e-3);
    printf("info: clutch-spring 1.913 N m/rad: %d engaged-released cycles, each taking in up to %.3f J, "
           "net work within %.2g of that\n", cycles, took, worst);
}

/* ------------------------------------------------ the device switched off */

/* A caller's device for the failure test: 0.5 N m of plantarflexion on each
 * ankle in stance. */
static void off_callback(const gait_device_state *st, void *user, double *tau)
{
    int L;
    (void)user;
    for (L = 0; L < 2; L++)
        if (st->mode[L] == GAIT_MODE_STANCE) tau[GAIT_Q_ANKLE_R + 3 * L] -= 0.5;
}

static void test_device_off(void)
{
    static gait_sim a, b;
    gait_spec sp, none;
    gait_env env, off;
    gait_result r, r2;
    double p[GAIT_NPARAM], t_off = 1.5, sum = 0.0, pos = 0.0;
    long n_prev = 0;
    int same_before = 0, diff_before = 0, zero_after = 0, bad_after = 0, on_before = 0, rhs_bad = 0, i;
    const char *range = NULL;
    gait_params_default(p);
    gait_spec_default(&none);
    gait_env_default(&env);
    CHECK(env.device_off_t == 0.0);
    /* refused by name */
    off = env; off.device_off_t = -1.0;
    CHECK(gait_env_check(&off) == GAIT_EINVAL && gait_env_invalid(&off, &range) &&
          !strcmp(gait_env_invalid(&off, NULL), "device_off_t") && range && range[0]);
    off = env; off.device_off_t = NAN;
    CHECK(gait_env_check(&off) == GAIT_EINVAL && !strcmp(gait_env_invalid(&off, NULL), "device_off_t"));
    CHECK(gait_env_set(&off, "device_off_t", "5") == GAIT_OK && off.device_off_t == 5.0);
    /* unset, or past the run's end: the golden bits, with no device and with one */
    off = env; off.device_off_t = 11.0;
    CHECK(gait_eval_spec(p, &off, &none, &r) == GAIT_OK && r.objective == GOLDEN_DEFAULT_OBJECTIVE);
    gait_spec_default(&sp);
    sp.exo_phase_peak = 0.01, sp.exo_phase_peak_time = 53.0, sp.exo_emg_gain = 0.002;
    sp.clutch_k = 1.0;
    env.duration = 3.0;
    off = env; off.device_off_t = 3.5;
    CHECK(gait_eval_spec(p, &env, &sp, &r) == GAIT_OK && gait_eval_spec(p, &off, &sp, &r2) == GAIT_OK);
    CHECK(r.objective == r2.objective && r.device_power == r2.device_power && r.device_power_pos != 0.0 &&
          r.device_power_pos == r2.device_power_pos);
    /* set: the devices work before t_off, and from it on put in nothing */
    off = env; off.device_off_t = t_off;
    CHECK(gait_sim_init_spec(&a, p, &off, &sp) == GAIT_OK);
    CHECK(gait_sim_set_device(&a, off_callback, NULL) == GAIT_OK);
    while (gait_sim_step(&a) == GAIT_OK) {
        gaitE_eval_out o;
        /* the samples of this step: all at or after t_off add exactly 0 */
        if (a.nsample > n_prev) {
            if ((double)n_prev / 100.0 >= t_off) {
                if (a.dev_sum == sum && a.dev_pos_sum == pos) zero_after++;
                else bad_after++;
            }
            n_prev = a.nsample;
        }
        sum = a.dev_sum, pos = a.dev_pos_sum; /* the sums as they were */
        gaitE_rhs_eval(&a, a.ode.t, a.ode.y, &o);
        if (a.ode.t >= t_off)
            for (i = 0; i < GAIT_NQ; i++) rhs_bad += o.dev[i] != 0.0;
        if (a.ode.t < t_off && a.dev_pos_sum > 0.0) on_before = 1;
    }
    CHECK(bad_after == 0 && zero_after > 50 && rhs_bad == 0 && on_before);
    /* (this gait falls at 2.42 s, 0.9 s after its small devices fail) */
    CHECK(a.ode.t > t_off + 0.5);
    /* the same bits as the run without it up to h_max before t_off */
    CHECK(gait_sim_init_spec(&a, p, &off, &sp) == GAIT_OK && gait_sim_init_spec(&b, p, &env, &sp) == GAIT_OK);
    /* (a step, a rejected trial too, is at most h_max = 5 ms long: one that
     * starts 10 ms before t_off never reaches it) */
    while (b.ode.t < t_off - 0.01 && gait_sim_step(&a) == GAIT_OK && gait_sim_step(&b) == GAIT_OK) {
        if (a.ode.t == b.ode.t && !memcmp(a.ode.y, b.ode.y, sizeof a.ode.y)) same_before++;
        else diff_before++;
    }
    CHECK(diff_before == 0 && same_before > 100);
    gait_sim_result(&a, &r);
    printf("info: devices off from %.1f s: %d steps the same bits before, %d samples at 0 W after\n", t_off,
           same_before, zero_after);
}

void test_device(void)
{
    test_shapes();
    test_absent();
    test_invalid();
    test_phase_run();
    test_emg_run();
    test_clutch_run();
    test_device_off();
}
