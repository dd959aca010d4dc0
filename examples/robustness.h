/*
 * robustness.h - how much a gait takes off the plane before it falls
 * (`gait robustness`, docs/terrain.md "Robustness"; issue 32): by bracketing
 * and bisection on the perturbation's size,
 *   - the largest step down and up it walks `past` s beyond, met at two
 *     phases of the stride: the edge just before where the level run's next
 *     heel lands (three quarters of the way from the stance foot's ball to
 *     it), for the first step after `settle` s and for the step after it,
 *     so that one leg and then the other lands first on the new level
 *     (0 % and 50 % of that stride);
 *   - the largest rough-ground amplitude A (heights uniform in [-A, A] every
 *     `cell` m, from the first heel strike after `settle`) it walks
 *     `rough_walk` s on, for `seeds` seeds (1, 2, ...): the smallest and the
 *     median;
 *   - the largest change of muscle strength, every F_max scaled by one
 *     factor, down and up, it walks settle + past s with;
 *   - the largest forward and backward 0.1 s pushes at mid-stance
 *     (gait_stability_push), for comparison.
 * "Walks" is a run that reaches its duration (gait_eval's GAIT_END_TIME).
 * The bracket doubles the size from `first` until a run fails (or `max` is
 * walked), then bisects between the largest walked and the smallest failed
 * to `tol`. Walking is not monotone in the size of a perturbation (a
 * larger step may be walked where a smaller one is not): the result is one
 * boundary, bracketed, with both ends reported. Header only (static
 * functions); the library does every run (gait_eval_spec), one at a time.
 */
#ifndef GAIT_ROBUSTNESS_H
#define GAIT_ROBUSTNESS_H

#include <stdlib.h>
#include <string.h>
#include "gait.h"

#define RB_MAXSEED 16

typedef struct rb_options {
    double settle;     /* s, level walking before any perturbation (default 5) */
    double past;       /* s, walked after a step or a strength change (30) */
    double rough_walk; /* s, walked on rough ground (60) */
    double cell;       /* m, rough ground's vertex spacing (0.25) */
    int seeds;         /* rough ground's seeds, 1..RB_MAXSEED (5) */
    double tol_step;   /* m, step bisection (0.005) */
    double tol_rough;  /* m, amplitude bisection (0.0005) */
    double tol_fmax;   /* fraction, F_max scale bisection (0.0025) */
    double tol_push;   /* N, push bisection (2) */
    int pushes;        /* 0: leave the pushes out */
} rb_options;

static void rb_options_default(rb_options *o)
{
    o->settle = 5.0;
    o->past = 30.0;
    o->rough_walk = 60.0;
    o->cell = 0.25;
    o->seeds = 5;
    o->tol_step = 0.005;
    o->tol_rough = 0.0005;
    o->tol_fmax = 0.0025;
    o->tol_push = 2.0;
    o->pushes = 1;
}

/* One bracketed boundary: the largest size walked, the smallest that failed
 * (-1 if none up to max), the runs spent. */
typedef struct rb_bound {
    double walked, failed;
    int runs;
} rb_bound;

typedef struct rb_result {
    int ok;                        /* 0: the level run fell before settle + past */
    double level_walked;           /* s, the level run */
    double edge[2];                /* m along the ground: the step's two places */
    int edge_leg[2];               /* the leg that lands first past each (0 right, 1 left) */
    double t_edge;                 /* s, the level run's heel strike after settle */
    rb_bound down[2], up[2];       /* m, at edge[0] and edge[1] */
    double rough_start;            /* m */
    rb_bound rough[RB_MAXSEED];    /* m, amplitude, per seed */
    double rough_min, rough_median;/* m, of the seeds' largest walked */
    rb_bound weaker, stronger;     /* fraction of F_max lost / gained */
    gait_push push;                /* gait_stability_push; forward < 0: not measured */
    int runs;                      /* every run */
} rb_result;

/* What one trial varies. */
enum { RB_STEP_DOWN, RB_STEP_UP, RB_ROUGH, RB_WEAKER, RB_STRONGER };

typedef struct rb_ctx {
    const double *params;
    const gait_env *env;           /* the gait's environment (terrain: flat) */
    const gait_spec *spec;
    int what;
    double edge;                   /* steps: the edge, m */
    double duration;               /* s, of every run of this search */
    double rough_start;
    unsigned long seed;
    double cell;
    int *runs;
} rb_ctx;

/* 1 if the gait walks the perturbation of size v (2: it was refused). */
static int rb_walks(const rb_ctx *c, double v)
{
    gait_env e = *c->env;
    gait_spec sp = *c->spec;
    gait_result r;
    int k, st;
    e.duration = c->duration;
    switch (c->what) {
    case RB_STEP_DOWN: st = gait_terrain_step(&e.terrain, -v, c->edge); break;
    case RB_STEP_UP: st = gait_terrain_step(&e.terrain, v, c->edge); break;
    case RB_ROUGH: st = gait_terrain_rough(&e.terrain, v, c->cell, c->seed, c->rough_start); break;
    default:
        for (k = 0; k < 8; k++) sp.mtu[k].fmax *= c->what == RB_WEAKER ? 1.0 - v : 1.0 + v;
        st = GAIT_OK;
    }
    if (st != GAIT_OK) return 2;
    (*c->runs)++;
    st = gait_eval_spec(c->params, &e, &sp, &r);
    return st == GAIT_OK && r.end_reason == GAIT_END_TIME;
}

/* The boundary of c's perturbation: doubling from first up to max, then
 * bisection to tol. */
static rb_bound rb_search(const rb_ctx *c, double first, double max, double tol)
{
    rb_bound b;
    double v = first;
    int runs0 = *c->runs, w;
    b.walked = 0.0;
    b.failed = -1.0;
    for (;;) {
        w = rb_walks(c, v);
        if (w != 1) break;
        b.walked = v;
        if (v >= max) break;
        v = 2.0 * v < max ? 2.0 * v : max;
    }
    if (w != 1) b.failed = v;
    while (b.failed > 0.0 && b.failed - b.walked > tol) {
        double mid = 0.5 * (b.walked + b.failed);
        if (rb_walks(c, mid) == 1) b.walked = mid;
        else b.failed = mid;
    }
    b.runs = *c->runs - runs0;
    return b;
}

static int rb_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The level run's heel strikes after settle: three in turn (legs
 * alternating; a leg striking again is a rebound and skipped), their times
 * t[k], legs leg[k], heels' u heel[k], and at strikes 1 and 2 the ball's u
 * of the foot that struck before (ball[k - 1]). 0, or -1 if the run falls
 * first. */
static int rb_steps_after(gait_sim *s, const double *params, const gait_env *env,
                          const gait_spec *spec, double settle, double t[3], int leg[3],
                          double heel[3], double ball[2])
{
    gait_env e = *env;
    gait_result r;
    int seen[2], n = 0, L;
    e.duration = settle + 10.0;
    if (gait_sim_init_spec(s, params, &e, spec) != GAIT_OK) return -1;
    gait_sim_result(s, &r);
    seen[0] = r.heel_strikes_leg[0], seen[1] = r.heel_strikes_leg[1];
    while (gait_sim_step(s) == GAIT_OK) {
        gait_sim_result(s, &r);
        for (L = 0; L < 2; L++) {
            const gait_model *m = &s->model;
            double c[2];
            if (r.heel_strikes_leg[L] == seen[L]) continue;
            seen[L] = r.heel_strikes_leg[L];
            if (gait_sim_time(s) < settle || (n > 0 && L == leg[n - 1])) continue;
            gait_point(m, s->ode.y, NULL, L ? GAIT_PT_HEEL_L : GAIT_PT_HEEL_R, c, NULL);
            t[n] = gait_sim_time(s);
            leg[n] = L;
            heel[n] = c[0] * m->ground_t[0] + c[1] * m->ground_t[1];
            if (n > 0) {
                gait_point(m, s->ode.y, NULL, leg[n - 1] ? GAIT_PT_BALL_L : GAIT_PT_BALL_R, c, NULL);
                ball[n - 1] = c[0] * m->ground_t[0] + c[1] * m->ground_t[1];
            }
            if (++n == 3) return 0;
        }
    }
    return -1;
}

/* Every measure of the header comment. work: two caller-owned sims (the
 * level run and gait_stability_push's). */
static void rb_measure(const double *params, const gait_env *env, const gait_spec *spec,
                       const rb_options *o, gait_sim work[2], rb_result *out)
{
    rb_ctx c;
    gait_env flat = *env;
    double t[3], heel[3], ball[2], r, best[RB_MAXSEED];
    int k, leg[3];
    memset(out, 0, sizeof *out);
    memset(&flat.terrain, 0, sizeof flat.terrain);
    out->push.forward = -1.0;
    c.params = params, c.env = &flat, c.spec = spec, c.runs = &out->runs, c.cell = o->cell;
    c.edge = 0.0, c.seed = 0, c.rough_start = 0.0;
    /* the level run walks what every trial walks */
    c.what = RB_WEAKER;
    c.duration = o->settle + (o->past > o->rough_walk ? o->past : o->rough_walk);
    out->ok = rb_walks(&c, 0.0) == 1;
    out->level_walked = out->ok ? c.duration : 0.0;
    if (!out->ok || rb_steps_after(&work[0], params, &flat, spec, o->settle, t, leg, heel, ball) != 0) {
        out->ok = 0;
        return;
    }
    r = work[0].model.sphere_radius;
    out->t_edge = t[0];
    for (k = 0; k < 2; k++) {
        double lo = ball[k] + r, hi = heel[k + 1] - r;
        if (!(hi > lo)) lo = heel[k], hi = heel[k + 1]; /* a short step: between the heels */
        out->edge[k] = lo + 0.75 * (hi - lo);
        out->edge_leg[k] = leg[k + 1];
    }
    /* steps: walked `past` s after the first heel strike after settle */
    c.duration = t[0] + o->past;
    for (k = 0; k < 2; k++) {
        c.edge = out->edge[k];
        c.what = RB_STEP_DOWN;
        out->down[k] = rb_search(&c, 0.005, 0.64, o->tol_step);
        c.what = RB_STEP_UP;
        out->up[k] = rb_search(&c, 0.005, 0.64, o->tol_step);
    }
    /* rough ground from the heel strike, walked rough_walk s */
    c.what = RB_ROUGH;
    c.rough_start = out->rough_start = heel[0];
    c.duration = t[0] + o->rough_walk;
    for (k = 0; k < o->seeds && k < RB_MAXSEED; k++) {
        c.seed = (unsigned long)(k + 1);
        out->rough[k] = rb_search(&c, 0.001, 0.2, o->tol_rough);
        best[k] = out->rough[k].walked;
    }
    if (k > 0) {
        qsort(best, (size_t)k, sizeof best[0], rb_cmp);
        out->rough_min = best[0];
        out->rough_median = k % 2 ? best[k / 2] : 0.5 * (best[k / 2 - 1] + best[k / 2]);
    }
    /* every F_max scaled by one factor, from t = 0 */
    c.duration = o->settle + o->past;
    c.what = RB_WEAKER;
    out->weaker = rb_search(&c, 0.005, 0.64, o->tol_fmax);
    c.what = RB_STRONGER;
    out->stronger = rb_search(&c, 0.005, 1.0, o->tol_fmax);
    /* pushes, as gait stability measures them */
    if (o->pushes) {
        if (gait_stability_push(params, &flat, spec, o->settle, 20.0, 2000.0, o->tol_push, work,
                                &out->push) != GAIT_OK)
            out->push.forward = -1.0;
    }
}

#endif /* GAIT_ROBUSTNESS_H */
