/* test_stability.c - the stability machinery of issue 21 (docs/stability.md):
 *   - a push of 0 N, or one that starts after the run, leaves the golden
 *     objective to the bit; a push changes the run from its start on and
 *     not before (the same heel strikes up to it);
 *   - gait_sim_extend: refused for a running, fallen or bad-duration sim
 *     (sim untouched); a 10 s run extended to 12 s ends at 12 s and scores
 *     over 12 s like a 12 s run (the objective's terms within 1 %);
 *   - locate_events: default 0 is today's run (the golden); 1 walks the
 *     default gait with the same heel strikes, and brings RKC at 1e-4
 *     closer to DOPRI5 at 1e-9, in R and in the heel strike times, than
 *     events at step ends do;
 *   - gait_stability_push: the recovered and the failing push it reports
 *     are confirmed by fresh runs that carry the push in their environment
 *     (a branch of a sim is the run itself up to the push); an f_tol that
 *     is not finite, not positive or finer than doubles resolve near f_max
 *     (1e-300 once bisected forever: its midpoint stops moving) is refused
 *     at once, and the finest one allowed ends with a bracket within it;
 *   - gait_stability_multiplier: argument checks, and an estimate that is
 *     finite and positive with the distances it is fitted to. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "harness.h"
#include "golden.h"
#include "../gait.h"

static gait_sim work[2];

/* Processor seconds (for the info lines). */
static double cpu_s(void)
{
    return (double)clock() / CLOCKS_PER_SEC;
}

/* Times of leg 0's heel strikes (up to cap) of a run. */
static int heel_strike_times(const double *p, const gait_env *env, double *t, int cap)
{
    static gait_sim s;
    int n = 0, hs = 0;
    if (gait_sim_init(&s, p, env) != GAIT_OK) return -1;
    while (gait_sim_step(&s) == GAIT_OK || !gait_sim_done(&s)) {
        if (s.heel_strikes[0] != hs) {
            hs = s.heel_strikes[0];
            if (n < cap) t[n++] = s.last_hs[0];
        }
        if (gait_sim_done(&s)) break;
    }
    return n;
}

void test_stability(void)
{
    double p[GAIT_NPARAM];
    gait_env env, e;
    gait_result r, r2;
    static gait_sim s, s2;

    gait_params_default(p);
    gait_env_default(&env);

    /* ---- pushes */
    e = env;
    e.push_fx = 0.0; e.push_start = 2.0; e.push_duration = 0.1;
    CHECK(gait_eval(p, &e, &r) == GAIT_OK && r.objective == GOLDEN_DEFAULT_OBJECTIVE);
    e = env;
    e.push_fx = 200.0; e.push_start = 20.0; e.push_duration = 0.1; /* after the end */
    CHECK(gait_eval(p, &e, &r) == GAIT_OK && r.objective == GOLDEN_DEFAULT_OBJECTIVE);
    e = env;
    e.push_fx = 30.0; e.push_start = 5.0; e.push_duration = 0.1;
    CHECK(gait_eval(p, &e, &r) == GAIT_OK && r.objective != GOLDEN_DEFAULT_OBJECTIVE);
    {
        double ta[64], tb[64];
        int na, nb, k, same = 1, later = 0;
        gait_env e2 = env;
        na = heel_strike_times(p, &env, ta, 64);
        nb = heel_strike_times(p, &e, tb, 64);
        CHECK(na > 5 && nb > 5);
        for (k = 0; k < na && k < nb; k++) {
            if (ta[k] < 5.0 && ta[k] != tb[k]) same = 0;
            if (ta[k] > 5.5 && ta[k] != tb[k]) later = 1;
        }
        CHECK(same);  /* bit for bit up to the push */
        CHECK(later); /* and not after it */
        e2.push_fx = 1e5 + 1.0;
        CHECK(gait_env_check(&e2) == GAIT_EINVAL && !strcmp(gait_env_invalid(&e2, NULL), "push_fx"));
        e2 = env;
        e2.push_duration = -1.0;
        CHECK(!strcmp(gait_env_invalid(&e2, NULL), "push_duration"));
        e2 = env;
        CHECK(gait_env_set(&e2, "push_start", "1.5") == GAIT_OK && e2.push_start == 1.5);
        CHECK(gait_env_set(&e2, "locate_events", "1") == GAIT_OK && e2.locate_events == 1);
        e2.locate_events = 2;
        CHECK(!strcmp(gait_env_invalid(&e2, NULL), "locate_events"));
    }

    /* ---- gait_sim_extend */
    e = env;
    e.duration = 2.0;
    CHECK(gait_sim_init(&s, p, &e) == GAIT_OK);
    CHECK(gait_sim_extend(&s, 3.0) == GAIT_EDONE); /* still running */
    CHECK(gait_sim_extend(NULL, 3.0) == GAIT_EINVAL);
    gait_sim_run(&s);
    CHECK(gait_sim_extend(&s, 2.0) == GAIT_EINVAL);
    CHECK(gait_sim_extend(&s, 1.0) == GAIT_EINVAL);
    CHECK(gait_sim_extend(&s, NAN) == GAIT_EINVAL);
    CHECK(gait_sim_extend(&s, 4000.0) == GAIT_EINVAL);
    CHECK(gait_sim_time(&s) == 2.0 && gait_sim_done(&s));
    e.duration = 10.0;
    CHECK(gait_eval_sim(&s, p, &e, &r) == GAIT_OK && r.objective == GOLDEN_DEFAULT_OBJECTIVE);
    CHECK(gait_sim_extend(&s, 12.0) == GAIT_OK && !gait_sim_done(&s));
    CHECK(gait_sim_run(&s) == GAIT_OK);
    gait_sim_result(&s, &r);
    CHECK(r.end_reason == GAIT_END_TIME && r.t_end == 12.0 && r.j_fail == 0.0);
    e.duration = 12.0;
    CHECK(gait_eval(p, &e, &r2) == GAIT_OK && r2.end_reason == GAIT_END_TIME);
    CHECK(fabs(r.j_effort - r2.j_effort) < 0.01 * r2.j_effort);
    CHECK(fabs(r.speed - r2.speed) < 0.01 * r2.speed);
    CHECK(abs(r.heel_strikes - r2.heel_strikes) <= 1);
    {   /* a fallen run is not extended */
        e = env;
        e.push_fx = 3000.0; e.push_start = 1.0; e.push_duration = 0.1;
        gait_eval_sim(&s2, p, &e, &r);
        CHECK(r.end_reason != GAIT_END_TIME);
        CHECK(gait_sim_extend(&s2, 20.0) == GAIT_EDONE && gait_sim_done(&s2));
    }

    /* ---- located events: the default gait for 4 s. With events located
     * inside the step, RKC at 1e-4 and DOPRI5 at 1e-8 agree with DOPRI5 at
     * 1e-9 more closely, in R and in the right heel strike times, than with
     * events at step ends (measured on model version 1's default: RKC
     * 6.9e-4 against 4.6e-3 in R; the info line prints today's), and 1e-8
     * and 1e-9 within 1e-3 */
    {
        double t9[2][32], tk[2][32], R9[2], Rk[2], R8 = 0.0, dk[2] = {0.0, 0.0};
        int n9[2], nk[2], loc, k;
        for (loc = 0; loc < 2; loc++) {
            e = env;
            e.duration = 4.0;
            e.locate_events = loc;
            e.rtol = 1e-9;
            n9[loc] = heel_strike_times(p, &e, t9[loc], 32);
            CHECK(gait_eval(p, &e, &r) == GAIT_OK);
            R9[loc] = r.objective;
            if (loc) {
                e.rtol = 1e-8;
                CHECK(gait_eval(p, &e, &r) == GAIT_OK);
                R8 = r.objective;
            }
            e.rtol = 1e-4;
            e.integrator = GAIT_ODE_RKC;
            nk[loc] = heel_strike_times(p, &e, tk[loc], 32);
            CHECK(gait_eval(p, &e, &r) == GAIT_OK);
            Rk[loc] = r.objective;
            CHECK(n9[loc] == nk[loc] && n9[loc] >= 3);
            for (k = 0; k < n9[loc] && k < nk[loc] && k < 32; k++)
                if (fabs(tk[loc][k] - t9[loc][k]) > dk[loc]) dk[loc] = fabs(tk[loc][k] - t9[loc][k]);
        }
        printf("info: default gait 4 s, RKC 1e-4 against DOPRI5 1e-9: R %+.2e at step ends, %+.2e "
               "located; right heel strikes within %.3g s and %.3g s; located 1e-8 against 1e-9 %+.2e\n",
               Rk[0] / R9[0] - 1.0, Rk[1] / R9[1] - 1.0, dk[0], dk[1], R8 / R9[1] - 1.0);
        CHECK(fabs(Rk[1] / R9[1] - 1.0) < fabs(Rk[0] / R9[0] - 1.0));
        CHECK(dk[1] < dk[0]);
        CHECK(fabs(R8 / R9[1] - 1.0) < 1e-3);
        CHECK(n9[0] == n9[1]); /* the same strikes */
        e = env;
        e.locate_events = 1;
        CHECK(gait_eval(p, &e, &r) == GAIT_OK && r.end_reason == GAIT_END_TIME);
        CHECK(r.objective != GOLDEN_DEFAULT_OBJECTIVE && fabs(r.objective / GOLDEN_DEFAULT_OBJECTIVE - 1) < 0.05);
    }

    /* ---- push recovery, confirmed by fresh runs. load16 is run with its
     * preset's spec (gait_preset_spec; model.md's since it was found under
     * version 2, a preset's own model for the deficits): every run of its
     * vector, the measure's and the confirming ones, takes that spec */
    {
        gait_push pr;
        int preset = gait_preset_index("load16");
        double q[GAIT_NPARAM];
        gait_env pe;
        gait_spec ps;
        CHECK(gait_stability_push(p, &env, NULL, 2.0, 20.0, 2000.0, 5.0, NULL, &pr) == GAIT_EINVAL);
        CHECK(gait_stability_push(p, &env, NULL, -1.0, 20.0, 2000.0, 5.0, work, &pr) == GAIT_EINVAL);
        CHECK(gait_stability_push(p, &env, NULL, 2.0, 20.0, 0.0, 5.0, work, &pr) == GAIT_EINVAL);
        {   /* f_tol: refused unless finite and >= f_max x 2^-52; the finest
             * allowed bisects to adjacent doubles' scale and returns (a
             * short recovery, so a few seconds in all) */
            const double f_max = 2000.0, f_min = f_max * 2.220446049250313e-16;
            double tm = cpu_s();
            CHECK(gait_stability_push(p, &env, NULL, 2.0, 0.3, f_max, 1e-300, work, &pr) == GAIT_EINVAL);
            CHECK(gait_stability_push(p, &env, NULL, 2.0, 0.3, f_max, 0.0, work, &pr) == GAIT_EINVAL);
            CHECK(gait_stability_push(p, &env, NULL, 2.0, 0.3, f_max, -1.0, work, &pr) == GAIT_EINVAL);
            CHECK(gait_stability_push(p, &env, NULL, 2.0, 0.3, f_max, NAN, work, &pr) == GAIT_EINVAL);
            CHECK(gait_stability_push(p, &env, NULL, 2.0, 0.3, f_max, INFINITY, work, &pr) == GAIT_EINVAL);
            CHECK(gait_stability_push(p, &env, NULL, 2.0, 0.3, f_max, f_min * 0.5, work, &pr) == GAIT_EINVAL);
            CHECK(gait_stability_push(p, &env, NULL, 2.0, 0.3, 1e5, 1e-12, work, &pr) == GAIT_EINVAL);
            CHECK(gait_stability_push(p, &env, NULL, 2.0, 0.3, f_max, f_min, work, &pr) == GAIT_OK);
            printf("info: default gait, f_tol %.3g N (the finest for f_max %g N), 0.3 s to recover: "
                   "forward %.17g N (fails %.17g), backward %.17g N (fails %.17g), %.2f s\n", f_min,
                   f_max, pr.forward, pr.forward_fail, pr.backward, pr.backward_fail, cpu_s() - tm);
            CHECK(pr.forward_fail < 0 || (pr.forward_fail > pr.forward && pr.forward_fail - pr.forward <= f_min));
            CHECK(pr.backward_fail < 0 || (pr.backward_fail > pr.backward && pr.backward_fail - pr.backward <= f_min));
            CHECK(pr.forward_fail > 0 || pr.backward_fail > 0); /* one bisection ran */
        }
        CHECK(preset >= 0 && gait_preset(preset, q, &pe) == GAIT_OK);
        CHECK(gait_preset_spec(preset, &ps) == GAIT_OK);
        CHECK(gait_stability_push(q, &pe, &ps, 3.0, 5.0, 2000.0, 10.0, work, &pr) == GAIT_OK);
        printf("info: load16, push at %.3f s (stride %.3f s), 5 s to recover: forward %.0f N "
             "(fails %.0f), backward %.0f N (fails %.0f)\n", pr.t_push, pr.stride, pr.forward,
             pr.forward_fail, pr.backward, pr.backward_fail);
        CHECK(pr.t_push > 3.0 && pr.stride > 0.5 && pr.stride < 2.0);
        CHECK(pr.forward_fail < 0 || pr.forward_fail - pr.forward <= 10.0);
        e = pe;
        e.duration = pr.t_push + 0.1 + 5.0;
        e.push_start = pr.t_push;
        e.push_duration = 0.1;
        if (pr.forward > 0) {
            e.push_fx = pr.forward;
            CHECK(gait_eval_spec(q, &e, &ps, &r) == GAIT_OK && r.end_reason == GAIT_END_TIME);
        }
        if (pr.forward_fail > 0) {
            e.push_fx = pr.forward_fail;
            CHECK(gait_eval_spec(q, &e, &ps, &r) == GAIT_OK && r.end_reason != GAIT_END_TIME);
        }
        if (pr.backward_fail > 0) {
            e.push_fx = -pr.backward_fail;
            CHECK(gait_eval_spec(q, &e, &ps, &r) == GAIT_OK && r.end_reason != GAIT_END_TIME);
        }
    }

    /* ---- the multiplier */
    {
        gait_multiplier m;
        int k, ok = 1;
        CHECK(gait_stability_multiplier(p, &env, NULL, 2.0, 0.0, 5, work, &m) == GAIT_EINVAL);
        CHECK(gait_stability_multiplier(p, &env, NULL, 2.0, 10.0, 2, work, &m) == GAIT_EINVAL);
        CHECK(gait_stability_multiplier(p, &env, NULL, 2.0, 10.0, GAIT_MULT_MAXSTRIDE + 1, work, &m) ==
              GAIT_EINVAL);
        CHECK(gait_stability_multiplier(p, &env, NULL, 2.0, 10.0, 4, work, &m) == GAIT_OK);
        CHECK(m.strides == 4 && m.t_push > 2.0 && m.multiplier > 0.0 && isfinite(m.multiplier));
        for (k = 0; k <= m.strides; k++)
            if (!(m.dist[k] > 0.0) || (k > 0 && !(m.t_section[k] > m.t_section[k - 1] + 0.5)))
                ok = 0;
        CHECK(ok);
        printf("info: default gait, push 10 N at %.3f s: multiplier estimate %.3f over 4 strides\n",
             m.t_push, m.multiplier);
    }
}
