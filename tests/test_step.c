/* test_step.c - the step API in the host's time and the ends of a run
 * (src/sim.c; issue 11, defects 4, 5 and 9):
 *   - gait_sim_advance in 1 ms increments to 10 s gives gait_eval's result
 *     bit for bit (the default gait, golden.h), with a frame at every 1 ms
 *     at exactly that time, and frames at 60 Hz likewise;
 *   - the frames between step ends come from the dense output: exact at the
 *     step ends, and accurate between them;
 *   - bad input to advance and frame_at (time backwards, NaN, Inf, outside
 *     the last step, after the end) gives its documented status and leaves
 *     the sim untouched;
 *   - a zero-filled (never initialised) sim is refused by every function;
 *   - budgets: 0 scales with the duration (the default), a budget stop is
 *     GAIT_END_BUDGET with the budget's status returned, charged as a fall;
 *   - a start whose derived positions overflow (q0_clearance = DBL_MAX) ends
 *     with GAIT_ENONFINITE at once instead of giving infinite frames. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../gait.h"
#include "../src/gait_internal.h"
#include "golden.h"
#include "harness.h"

static int frame_finite(const gait_frame *f)
{
    const double *d = (const double *)f;
    size_t i, n = offsetof(gait_frame, mode) / sizeof(double);
    for (i = 0; i < n; i++)
        if (!gaitF_isfinite(d[i])) return 0;
    return 1;
}

/* 1 ms increments to the end, a frame at each: gait_eval's bits. */
static void test_advance_1khz(void)
{
    static gait_sim sim;
    static gait_frame f, g;
    double p[GAIT_NPARAM];
    gait_result ref, r;
    long k, bad_status = 0, bad_time = 0, bad_cover = 0, bad_frame = 0, steps_max = 0;
    long last_steps = 0;
    gait_params_default(p);
    CHECK(gait_eval(p, NULL, &ref) == GAIT_OK);
    CHECK(ref.objective == GOLDEN_DEFAULT_OBJECTIVE);
    CHECK(gait_sim_init(&sim, p, NULL) == GAIT_OK);
    for (k = 1; k <= 10000; k++) {
        double t = (double)k / 1000.0; /* computed, not summed: exact times */
        int st = gait_sim_advance(&sim, t);
        if (st != (k < 10000 ? GAIT_OK : GAIT_EDONE)) bad_status++;
        if (gait_sim_time(&sim) < t) bad_cover++;
        if (sim.ode.steps - last_steps > steps_max) steps_max = sim.ode.steps - last_steps;
        last_steps = sim.ode.steps;
        if (gait_sim_frame_at(&sim, t, &f) != GAIT_OK) bad_status++;
        if (f.t != t) bad_time++;
        if (!frame_finite(&f)) bad_frame++;
    }
    CHECK(bad_status == 0 && bad_time == 0 && bad_cover == 0 && bad_frame == 0);
    CHECK(gait_sim_done(&sim) && gait_sim_time(&sim) == 10.0);
    gait_sim_result(&sim, &r);
    CHECK(memcmp(&r, &ref, sizeof r) == 0);
    CHECK(r.objective == GOLDEN_DEFAULT_OBJECTIVE);
    /* the step sequence is the integrator's own: several steps per 1 ms */
    CHECK(steps_max >= 5 && r.steps == ref.steps && r.evals == ref.evals);
    /* the last frame is the end state, as gait_sim_frame gives it */
    gait_sim_frame(&sim, &g);
    CHECK(gait_sim_frame_at(&sim, 10.0, &f) == GAIT_OK && memcmp(&f, &g, sizeof f) == 0);
    printf("info: advance 1 kHz: 10000 calls, %ld steps (up to %ld per call), objective %.17g "
           "(gait_eval %.17g)\n", r.steps, steps_max, r.objective, ref.objective);
}

/* 60 Hz for 2 s, against a sim stepped one step at a time: same bits. */
static void test_advance_60hz(void)
{
    static gait_sim a, b;
    static gait_frame f;
    double p[GAIT_NPARAM];
    gait_env env;
    gait_result ra, rb;
    int k, bad = 0;
    gait_params_guess(p);
    gait_env_default(&env);
    env.duration = 2.0;
    CHECK(gait_sim_init(&a, p, &env) == GAIT_OK);
    CHECK(gait_sim_init(&b, p, &env) == GAIT_OK);
    for (k = 0; k <= 120; k++) {
        double t = (double)k / 60.0;
        int st = gait_sim_advance(&a, t), fs = gait_sim_frame_at(&a, t, &f);
        bad += st != (k < 120 ? GAIT_OK : GAIT_EDONE) || fs != GAIT_OK || f.t != t;
        /* the stepped twin: the same state at the same step */
        while (gait_sim_time(&b) < t && gait_sim_step(&b) == GAIT_OK) {}
        bad += memcmp(&a.ode, &b.ode, sizeof a.ode) != 0;
    }
    CHECK(bad == 0);
    gait_sim_run(&b);
    gait_sim_result(&a, &ra);
    gait_sim_result(&b, &rb);
    CHECK(memcmp(&ra, &rb, sizeof ra) == 0);
}

/* The right-hand side of a sim, for an integrator of the test's own. */
static int sim_rhs(double t, const double *y, double *dydt, void *user)
{
    gaitE_eval_out o;
    gaitE_rhs_eval((const gait_sim *)user, t, y, &o);
    memcpy(dydt, o.dy, sizeof o.dy);
    return 0;
}

/* Frames inside a step: the dense output, exact at the step ends, and
 * accurate between them: against a step of the integrator itself from the
 * same start, clipped to land on the frame's time (5th order, the discrete
 * state as it was during the step). */
static void test_frames_inside(void)
{
    static gait_sim sim, before;
    static gait_frame f;
    static gait_ode ode;
    double p[GAIT_NPARAM], q_end[GAIT_NQ], yd[GAIT_NSTATE], t_end = 0.0, err = 0.0, hold = 0.0;
    gait_env env;
    gaitE_eval_out o;
    int i, n = 0, exact = 1, have = 0, ok = 1, u_same = 0, events = 0;
    gait_params_guess(p);
    gait_env_default(&env);
    env.duration = 1.2; /* past the first mode changes and heel strikes */
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    for (;;) {
        double t;
        before = sim;
        if (gait_sim_step(&sim) != GAIT_OK) break;
        /* a step's start in the dense output is the previous end, bit for bit */
        if (have) {
            ok &= gait_sim_frame_at(&sim, t_end, &f) == GAIT_OK;
            exact &= memcmp(f.q, q_end, sizeof q_end) == 0 && f.t == t_end;
        }
        gait_sim_frame(&sim, &f);
        memcpy(q_end, f.q, sizeof q_end);
        t_end = f.t;
        have = 1;
        /* inside: 0.37 of the way */
        t = sim.ode.t_prev + 0.37 * (sim.ode.t - sim.ode.t_prev);
        ode = before.ode;
        ok &= gait_ode_step(&ode, sim_rhs, &before, t) == GAIT_OK && ode.t == t;
        ok &= gait_sim_frame_at(&sim, t, &f) == GAIT_OK && f.t == t;
        for (i = 0; i < GAIT_NQ; i++) {
            err = fmax(err, fabs(f.q[i] - ode.y[i]));
            hold = fmax(hold, fabs(q_end[i] - ode.y[i]));
        }
        /* the excitations are those the integrator's right-hand side had
         * there: with the gait state of the step, not the one its end set */
        gait_ode_dense(&sim.ode, t, yd);
        gaitE_rhs_eval(&before, t, yd, &o);
        u_same += memcmp(o.u, f.muscle_exc, sizeof o.u) == 0 && f.mode[0] == before.mode[0] &&
                  f.mode[1] == before.mode[1];
        events += sim.mode[0] != before.mode[0] || sim.mode[1] != before.mode[1];
        n++;
    }
    CHECK(ok && exact && n > 3000);
    printf("info: frames inside %d steps: max |q - q_ref| %.3g (holding the step end: %.3g); "
           "excitations as integrated in %d of %d (%d steps with a mode change)\n", n, err, hold,
           u_same, n, events);
    CHECK(err < 1e-6 && hold > 100.0 * err);
    CHECK(u_same == n && events >= 4);
}

/* Bad input to the new calls, and the end of a run. */
static void test_advance_bad_input(void)
{
    static gait_sim sim, before, zero;
    static gait_frame f, before_f;
    double p[GAIT_NPARAM], t;
    gait_env env;
    gait_result r;
    gait_params_guess(p);
    gait_env_default(&env);
    env.duration = 0.05;
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    CHECK(gait_sim_advance(&sim, 0.0) == GAIT_OK && gait_sim_time(&sim) == 0.0);
    CHECK(gait_sim_frame_at(&sim, 0.0, &f) == GAIT_OK && f.t == 0.0);
    CHECK(gait_sim_advance(&sim, 0.0123) == GAIT_OK);
    t = gait_sim_time(&sim);
    CHECK(t >= 0.0123 && t < 0.0123 + env.h_max);
    before = sim;
    memset(&f, 0x77, sizeof f);
    before_f = f;
    /* backwards, NaN, Inf: refused, nothing changes */
    CHECK(gait_sim_advance(&sim, 0.0122) == GAIT_ETIME);
    CHECK(gait_sim_advance(&sim, -1.0) == GAIT_ETIME);
    CHECK(gait_sim_advance(&sim, NAN) == GAIT_EINVAL);
    CHECK(gait_sim_advance(&sim, INFINITY) == GAIT_EINVAL);
    CHECK(gait_sim_advance(&sim, -INFINITY) == GAIT_EINVAL);
    CHECK(memcmp(&sim, &before, sizeof sim) == 0);
    /* the same time again, or one inside the step already taken: no step */
    CHECK(gait_sim_advance(&sim, 0.0123) == GAIT_OK);
    CHECK(gait_sim_advance(&sim, t) == GAIT_OK);
    CHECK(memcmp(&sim.ode, &before.ode, sizeof sim.ode) == 0);
    /* frames: NaN, outside the last step (before it, not reached yet) */
    CHECK(gait_sim_frame_at(&sim, NAN, &f) == GAIT_EINVAL);
    CHECK(gait_sim_frame_at(&sim, INFINITY, &f) == GAIT_EINVAL);
    CHECK(gait_sim_frame_at(&sim, sim.ode.t_prev - 1e-9, &f) == GAIT_ETIME);
    CHECK(gait_sim_frame_at(&sim, t + 1e-9, &f) == GAIT_ETIME);
    CHECK(gait_sim_frame_at(&sim, 0.0, &f) == GAIT_ETIME);
    CHECK(gait_sim_frame_at(&sim, t, NULL) == GAIT_EINVAL);
    CHECK(gait_sim_frame_at(NULL, t, &f) == GAIT_EINVAL);
    CHECK(memcmp(&f, &before_f, sizeof f) == 0);
    CHECK(gait_sim_frame_at(&sim, sim.ode.t_prev, &f) == GAIT_OK && f.t == sim.ode.t_prev);
    CHECK(gait_sim_advance(NULL, 1.0) == GAIT_EINVAL);
    /* past the end: EDONE, the final frame at the end time */
    CHECK(gait_sim_advance(&sim, 1.0) == GAIT_EDONE && gait_sim_done(&sim));
    CHECK(gait_sim_time(&sim) == 0.05);
    CHECK(gait_sim_frame_at(&sim, 1.0, &f) == GAIT_EDONE && f.t == 0.05);
    CHECK(gait_sim_frame_at(&sim, 0.05, &f) == GAIT_OK);
    CHECK(gait_sim_advance(&sim, 2.0) == GAIT_EDONE);
    CHECK(gait_sim_advance(&sim, 1.5) == GAIT_ETIME);
    CHECK(gait_sim_run(&sim) == GAIT_OK);
    gait_sim_result(&sim, &r);
    CHECK(r.end_reason == GAIT_END_TIME && r.t_end == 0.05);

    /* a zero-filled sim is refused everywhere (issue 11: it said "not done"
     * and objective 0, the best score) */
    memset(&zero, 0, sizeof zero);
    CHECK(gait_sim_done(&zero) && gait_sim_time(&zero) == 0.0);
    CHECK(gait_sim_step(&zero) == GAIT_EINVAL);
    CHECK(gait_sim_run(&zero) == GAIT_EINVAL);
    CHECK(gait_sim_advance(&zero, 0.5) == GAIT_EINVAL);
    CHECK(gait_sim_frame_at(&zero, 0.0, &f) == GAIT_EINVAL);
    memset(&f, 0x77, sizeof f);
    gait_sim_frame(&zero, &f);
    CHECK(f.t == 0.0 && frame_finite(&f));
    gait_sim_result(&zero, &r);
    CHECK(r.objective == GAIT_OBJECTIVE_INVALID && r.end_reason == GAIT_END_INTEGRATOR &&
          r.end_status == GAIT_EINVAL);
    /* the same with garbage, not zeros, where the magic is */
    memset(&zero, 0xcd, sizeof zero);
    CHECK(gait_sim_step(&zero) == GAIT_EINVAL && gait_sim_done(&zero));
    /* a copy by assignment is a sim */
    zero = before;
    CHECK(gait_sim_advance(&zero, 0.02) == GAIT_OK);
}

/* Budgets: scaled with the duration; a stop is a budget end, not a fall. */
static void test_budgets(void)
{
    static gait_sim sim;
    double p[GAIT_NPARAM];
    gait_env env;
    gait_result r;
    gait_params_default(p);
    gait_env_default(&env);
    /* the default budgets: 1e5 steps and 4e5 calls per simulated second, so
     * 200 s gets 2e7 and 8e7 (the fixed 4e6 calls stopped the default gait at
     * 109.8 s and scored it as a fall, R = 411029) */
    env.duration = 200.0;
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    CHECK(sim.ode.opt.max_steps == 20000000L && sim.ode.opt.max_evals == 80000000L);
    env.duration = 10.0;
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    CHECK(sim.ode.opt.max_steps == 1000000L && sim.ode.opt.max_evals == 4000000L);
    env.duration = 3600.0;
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    CHECK(sim.ode.opt.max_evals == 1440000000L);
    env.duration = 1e-6; /* at least the budgets of 0.01 s */
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    CHECK(sim.ode.opt.max_steps == 1000L && sim.ode.opt.max_evals == 4000L);
    /* a small h_max needs duration / h_max steps at least: twice that */
    env.duration = 2.0;
    env.h_max = env.h_init = 1e-6;
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    CHECK(sim.ode.opt.max_steps == 4000000L && sim.ode.opt.max_evals == 24000000L);
    env.h_max = 0.005, env.h_init = 1e-4;
    env.duration = 0.0123;
    env.max_steps = 23851;
    env.max_evals = 7;
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    CHECK(sim.ode.opt.max_steps == 23851L && sim.ode.opt.max_evals == 7L);

    /* a budget stop: GAIT_END_BUDGET, the status returned, charged as a fall
     * at the time reached; the same through the step API */
    gait_env_default(&env);
    env.duration = 1.0;
    env.max_evals = 20000;
    CHECK(gait_eval(p, &env, &r) == GAIT_EMAXEVALS);
    CHECK(r.end_reason == GAIT_END_BUDGET && r.end_status == GAIT_EMAXEVALS);
    CHECK(r.t_end > 0.2 && r.t_end < 1.0 && r.t_fall == r.t_end);
    CHECK_REL(r.j_fail, (1.0 - r.t_end) / r.t_end, 1e-15, 0);
    CHECK(r.objective > 500000.0 * r.j_fail && r.objective < GAIT_OBJECTIVE_INVALID);
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    CHECK(gait_sim_advance(&sim, 0.9) == GAIT_EDONE);
    CHECK(gait_sim_run(&sim) == GAIT_EMAXEVALS);
    gait_env_default(&env);
    env.duration = 1.0;
    env.max_steps = 1000;
    CHECK(gait_eval(p, &env, &r) == GAIT_EMAXSTEPS && r.end_reason == GAIT_END_BUDGET);
    /* the step-size floor: a fixed 5 ms step that no tolerance allows */
    gait_env_default(&env);
    env.duration = 0.5;
    env.rtol = 1e-12;
    env.atol = 1e-15;
    env.h_min = env.h_max = env.h_init = 0.005;
    CHECK(gait_eval(p, &env, &r) == GAIT_EHMIN);
    CHECK(r.end_reason == GAIT_END_BUDGET && r.end_status == GAIT_EHMIN && r.t_fall == r.t_end);
    /* with the default budgets the default gait walks its 10 s */
    CHECK(gait_eval(p, NULL, &r) == GAIT_OK && r.end_reason == GAIT_END_TIME);
}

/* A finite start whose derived positions overflow (issue 11: frames with an
 * infinite COM while the result looked like a normal 0.1 s walk). */
static void test_overflowing_start(void)
{
    static gait_sim sim;
    static gait_frame f;
    double p[GAIT_NPARAM];
    gait_env env;
    gait_result r;
    int st;
    gait_params_guess(p);
    p[gait_param_index("q0_clearance")] = DBL_MAX;
    gait_env_default(&env);
    env.duration = 0.1;
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    CHECK(gait_sim_done(&sim) && gait_sim_step(&sim) == GAIT_EDONE);
    st = gait_sim_frame_at(&sim, 0.0, &f);
    CHECK(st == GAIT_ENONFINITE && !frame_finite(&f));
    CHECK(gait_eval(p, &env, &r) == GAIT_OK);
    CHECK(r.end_reason == GAIT_END_INTEGRATOR && r.end_status == GAIT_ENONFINITE);
    CHECK(r.t_end == 0.0 && gaitF_isfinite(r.objective) && r.objective >= 500000.0 * 100.0);
    /* a large but representable start still runs, and its frames are finite */
    p[gait_param_index("q0_clearance")] = 1e6;
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    CHECK(gait_sim_advance(&sim, 0.05) == GAIT_OK);
    CHECK(gait_sim_frame_at(&sim, 0.05, &f) == GAIT_OK && frame_finite(&f));
}

/* gait_sim_bound (early rejection, docs/optimize.md): at every step end a
 * lower bound of the final objective, non-decreasing, the final objective
 * itself once the run has ended; for a run that walks, for one that falls
 * (the guess on a 10 deg slope falls within 10 s) and after gait_sim_extend.
 * A bound from the current sample count (the objective "so far") would not
 * be one: it is checked to exceed the final value somewhere, so this test
 * fails for that wrong bound. */
static void check_bound(const double *p, const gait_env *env, int expect_fall)
{
    static gait_sim sim;
    gait_result r, now;
    double prev = -1.0, b;
    long above = 0, decrease = 0, steps = 0, naive_above = 0;
    CHECK(gait_sim_init(&sim, p, env) == GAIT_OK);
    CHECK(gait_sim_bound(&sim) >= 0.0);
    while (gait_sim_step(&sim) == GAIT_OK) {
        b = gait_sim_bound(&sim);
        if (b < prev) decrease++;
        prev = b;
        steps++;
        gait_sim_result(&sim, &now);
        if (now.j_head * 25.0 + now.j_effort > b * 1.001) naive_above++; /* the so-far R is larger */
    }
    gait_sim_result(&sim, &r);
    CHECK(gait_sim_bound(&sim) == r.objective);
    CHECK(steps > 1000 && decrease == 0 && prev <= r.objective);
    CHECK((r.j_fail > 0) == expect_fall);
    /* replay: every step's bound below the final objective */
    CHECK(gait_sim_init(&sim, p, env) == GAIT_OK);
    while (gait_sim_step(&sim) == GAIT_OK)
        if (gait_sim_bound(&sim) > r.objective) above++;
    CHECK(above == 0);
    CHECK(naive_above > 0);
    printf("info: gait_sim_bound over %ld steps: last %.6g before the end, final R %.6g%s\n", steps, prev,
           r.objective, expect_fall ? " (a fall)" : "");
}

static void test_bound(void)
{
    static gait_sim sim;
    double p[GAIT_NPARAM];
    gait_env e;
    gait_result r, h;
    double b;
    gait_params_default(p);
    gait_env_default(&e);
    e.duration = 3.0;
    check_bound(p, &e, 0);
    gait_params_guess(p);
    e.incline = 10.0 * GAIT_PI / 180.0;
    e.duration = 10.0;
    check_bound(p, &e, 1);
    /* extended: the bound is the longer duration's */
    gait_params_default(p);
    gait_env_default(&e);
    e.duration = 2.0;
    CHECK(gait_sim_init(&sim, p, &e) == GAIT_OK && gait_sim_run(&sim) == GAIT_OK);
    gait_sim_result(&sim, &r);
    CHECK(gait_sim_extend(&sim, 4.0) == GAIT_OK);
    b = gait_sim_bound(&sim);
    CHECK(b < r.objective && b > 0.4 * r.objective); /* about half of the 2 s R: half the samples of 4 s */
    gait_sim_run(&sim);
    gait_sim_result(&sim, &h);
    CHECK(b <= h.objective && gait_sim_bound(&sim) == h.objective);
    /* refused input */
    CHECK(gait_sim_bound(NULL) == GAIT_OBJECTIVE_INVALID);
    memset(&sim, 0, sizeof sim);
    CHECK(gait_sim_bound(&sim) == GAIT_OBJECTIVE_INVALID);
}

void test_step(void)
{
    test_bound();
    test_advance_bad_input();
    test_budgets();
    test_overflowing_start();
    test_frames_inside();
    test_advance_60hz();
    test_advance_1khz();
}
