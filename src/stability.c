/*
 * stability.c - how stable a gait is (issue 21): the stride-to-stride decay
 * of a small push (an estimate of the largest Floquet multiplier) and the
 * largest push after which the walker still walks.
 *
 * Both work on two caller-owned sims: a reference run and a branch of it (a
 * copy of the sim by assignment, docs/step.md) that gets a push through
 * gait_env's push fields from its current time on. The branch is therefore
 * the reference run, bit for bit, up to the push.
 *
 * The Poincare section of the multiplier is mid-swing of the right leg: the
 * right ankle passing the left one forward along the ground, s(q) =
 * (x_ankle_r - x_ankle_l) . t_ground crossing 0 upwards. It lies away from
 * every contact event and mode switch of the right leg (the right foot is
 * in the air), s is smooth in q, and the crossing is located inside the
 * integrator step with its dense output (bisection to 1e-12 s), so the
 * section's state has the dense output's accuracy and not a step's timing.
 *
 * No allocation, no globals.
 */
#include <math.h>
#include <string.h>
#include "gait_internal.h"

#define PUSH_DURATION 0.1 /* s, the push of both measures */
/* gait_stability_push: the smallest f_tol relative to f_max, 2^-52 (doubles
 * in [0, f_max] lie at most f_max x 2^-52 apart, so a bracket can always
 * shrink to it), and a bound on the bisection's halvings, above the 53 or
 * so that this tolerance needs from a bracket of f_max */
#define PUSH_TOL_MIN_REL 2.220446049250313e-16
#define PUSH_MAX_BISECT 64

/* s(q) of the section: right ankle minus left ankle along the ground. */
static double section_fn(const gait_model *m, const double *q)
{
    double r[2], l[2];
    gait_point(m, q, NULL, GAIT_PT_ANKLE_R, r, NULL);
    gait_point(m, q, NULL, GAIT_PT_ANKLE_L, l, NULL);
    return (r[0] - l[0]) * m->ground_t[0] + (r[1] - l[1]) * m->ground_t[1];
}

/* The state y (GAIT_NSTATE) at time t inside the last step of sim. */
static void dense_state(const gait_sim *s, double t, double *y)
{
    if (t >= s->ode.t || gait_ode_dense(&s->ode, t, y) != GAIT_OK)
        memcpy(y, s->ode.y, sizeof(double) * GAIT_NSTATE);
}

/* Steps sim until the right ankle passes the left one forward (s crosses 0
 * from below inside a step) at a time after t_after; writes the crossing's
 * time and state. Returns GAIT_OK, or GAIT_EDONE if the run ended first. */
static int next_section(gait_sim *s, double t_after, double *t_cross, double *y)
{
    double s0, s1;
    s1 = section_fn(&s->model, s->ode.y);
    for (;;) {
        double ta, tb;
        int k;
        s0 = s1;
        if (gait_sim_step(s) != GAIT_OK) return GAIT_EDONE;
        s1 = section_fn(&s->model, s->ode.y);
        if (!(s0 < 0.0 && s1 >= 0.0) || s->ode.t <= t_after) continue;
        ta = s->ode.t_prev;
        tb = s->ode.t;
        for (k = 0; k < 60 && tb - ta > 1e-12; k++) {
            double tm = 0.5 * (ta + tb);
            dense_state(s, tm, y);
            if (section_fn(&s->model, y) < 0.0) ta = tm;
            else tb = tm;
        }
        *t_cross = tb;
        dense_state(s, tb, y);
        return GAIT_OK;
    }
}

/* Distance of two section states: the coordinates but the forward position
 * (m, rad; x is neutral, the walk goes on from anywhere) and the rates
 * times 0.1 s. */
static double state_distance(const double *a, const double *b)
{
    double d = 0.0;
    int i;
    for (i = 1; i < GAIT_NQ; i++) d += (a[i] - b[i]) * (a[i] - b[i]);
    for (i = 0; i < GAIT_NQ; i++) {
        double e = 0.1 * (a[GAIT_NQ + i] - b[GAIT_NQ + i]);
        d += e * e;
    }
    return sqrt(d);
}

int gait_stability_multiplier(const double *params, const gait_env *env,
                              const gait_spec *spec, double settle, double push, int strides,
                              gait_sim work[2], gait_multiplier *out)
{
    gait_sim *a, *b;
    double ya[GAIT_NSTATE], yb[GAIT_NSTATE], ta, tb, t0, span;
    int k, st;
    if (!out) return GAIT_EINVAL;
    memset(out, 0, sizeof *out);
    if (!params || !env || !work || !gaitF_isfinite(settle) || !(settle >= 0.0) ||
        !gaitF_isfinite(push) || push == 0.0 || !(fabs(push) <= 1e5) || strides < 3 ||
        strides > GAIT_MULT_MAXSTRIDE)
        return GAIT_EINVAL;
    a = &work[0];
    b = &work[1];
    st = gait_sim_init_spec(a, params, env, spec);
    if (st != GAIT_OK) return st;
    /* long enough for the strides at a stride of up to 3 s */
    span = settle + 3.0 * (strides + 2);
    if (span > 3600.0) return GAIT_EINVAL;
    gaitE_set_duration(a, span);
    if (next_section(a, settle, &t0, ya) != GAIT_OK) return GAIT_EDONE;
    *b = *a;
    b->env.push_fx = push;
    b->env.push_fy = 0.0;
    b->env.push_start = b->ode.t;
    b->env.push_duration = PUSH_DURATION;
    out->t_push = b->ode.t;
    out->push = push;
    ta = tb = b->ode.t + PUSH_DURATION;
    for (k = 0; k <= strides; k++) {
        if (next_section(a, ta, &ta, ya) != GAIT_OK || next_section(b, tb, &tb, yb) != GAIT_OK) {
            out->strides = k;
            return GAIT_EDONE;
        }
        out->dist[k] = state_distance(ya, yb);
        out->t_section[k] = ta;
        if (k > 0) out->ratio[k - 1] = out->dist[k - 1] > 0.0 ? out->dist[k] / out->dist[k - 1] : 0.0;
    }
    out->strides = strides;
    /* exp of the least-squares slope of log dist[k] over k = 1..strides (the
     * first section, k = 0, is left out: the push's own direction is not
     * yet the dominant one there); less sensitive to one noisy section than
     * the ratio of the end points */
    {
        double sk = 0.0, sl = 0.0, skk = 0.0, skl = 0.0, nk = (double)strides, den;
        for (k = 1; k <= strides; k++) {
            double l;
            if (!(out->dist[k] > 0.0)) return GAIT_OK; /* identical runs: no estimate (0) */
            l = gaitF_log(out->dist[k]);
            sk += k;
            sl += l;
            skk += (double)k * k;
            skl += k * l;
        }
        den = nk * skk - sk * sk;
        out->multiplier = gaitF_exp((nk * skl - sk * sl) / den);
    }
    return GAIT_OK;
}

/* 1 if sim b, a branch of the run with a push of f N from now on, still
 * walks `recover` s after the push ends. */
static int recovers(const gait_sim *a, gait_sim *b, double f, double recover)
{
    double end;
    *b = *a;
    end = a->ode.t + PUSH_DURATION + recover;
    b->env.push_fx = f;
    b->env.push_fy = 0.0;
    b->env.push_start = a->ode.t;
    b->env.push_duration = PUSH_DURATION;
    if (end > b->env.duration) gaitE_set_duration(b, end);
    while (b->end_reason == GAIT_END_NONE && b->ode.t < end) gait_sim_step(b);
    return b->end_reason == GAIT_END_NONE || b->end_reason == GAIT_END_TIME;
}

int gait_stability_push(const double *params, const gait_env *env, const gait_spec *spec,
                        double settle, double recover, double f_max, double f_tol,
                        gait_sim work[2], gait_push *out)
{
    gait_sim *a, *b;
    int dir, st, k;
    double stride, hs;
    if (!out) return GAIT_EINVAL;
    memset(out, 0, sizeof *out);
    /* f_tol at least what doubles resolve in [0, f_max] (PUSH_TOL_MIN_REL;
     * gait.h): a finer tolerance could never be reached */
    if (!params || !env || !work || !gaitF_isfinite(settle) || !(settle >= 0.0) ||
        !gaitF_isfinite(recover) || !(recover > 0.0) || !gaitF_isfinite(f_max) ||
        !(f_max > 0.0 && f_max <= 1e5) || !gaitF_isfinite(f_tol) ||
        !(f_tol > 0.0 && f_tol >= f_max * PUSH_TOL_MIN_REL) || settle + 3.0 + recover > 3600.0)
        return GAIT_EINVAL;
    a = &work[0];
    b = &work[1];
    st = gait_sim_init_spec(a, params, env, spec);
    if (st != GAIT_OK) return st;
    gaitE_set_duration(a, settle + 3.0 + PUSH_DURATION + recover);
    /* the first right heel strike after settle, and the stride before it */
    hs = -1.0;
    stride = 0.0;
    for (;;) {
        double before = a->last_hs[0];
        int heel_strikes = a->heel_strikes[0];
        if (gait_sim_step(a) != GAIT_OK) return GAIT_EDONE;
        if (a->heel_strikes[0] != heel_strikes && heel_strikes > 0 && a->ode.t > settle) {
            hs = a->last_hs[0];
            stride = hs - before;
            break;
        }
    }
    /* mid-stance of the right leg: 30 % of the stride after its heel strike */
    out->t_push = hs + 0.3 * stride;
    out->stride = stride;
    while (a->ode.t < out->t_push)
        if (gait_sim_step(a) != GAIT_OK) return GAIT_EDONE;
    out->t_push = a->ode.t; /* the push starts at a step boundary */
    for (dir = 0; dir < 2; dir++) {
        double sign = dir == 0 ? 1.0 : -1.0, lo = 0.0, hi = -1.0, f = 25.0;
        /* doubling from 25 N to the first failure, then bisection */
        while (f <= f_max) {
            if (!recovers(a, b, sign * f, recover)) {
                hi = f;
                break;
            }
            lo = f;
            f *= 2.0;
        }
        if (hi < 0.0) { /* recovers up to f_max */
            if (lo < f_max && recovers(a, b, sign * f_max, recover)) lo = f_max;
            else if (lo < f_max) hi = f_max;
        }
        /* bisection: each step halves hi - lo (at most f_max at the start;
         * up to rounding), so an allowed f_tol (>= f_max x 2^-52) is reached
         * in about 53 steps; the bound, and the test of mid against the
         * bracket's ends, stop it in any case once lo and hi are adjacent
         * doubles (the midpoint is then one of them and the bracket would
         * not shrink again: with f_tol 1e-300 it once pushed forever) */
        if (hi > 0.0)
            for (k = 0; k < PUSH_MAX_BISECT && hi - lo > f_tol; k++) {
                double mid = 0.5 * (lo + hi);
                if (!(mid > lo && mid < hi)) break;
                if (recovers(a, b, sign * mid, recover)) lo = mid;
                else hi = mid;
            }
        if (dir == 0) {
            out->forward = lo;
            out->forward_fail = hi;
        } else {
            out->backward = lo;
            out->backward_fail = hi;
        }
    }
    return GAIT_OK;
}
