/*
 * gaitcycle.h - the mean gait cycle of one simulation: the stride analysis of
 * examples/walk.c, examples/results.c, the optimiser's tracking objective and
 * the browser page (examples/web/web.c; docs/validation.md, "What it
 * computes").
 *
 * A frame after every accepted integrator step; a stride is right heel strike
 * (the right leg's mode entering stance) to the next; the first
 * GC_SKIP_STRIDES strides are transients (model.md sec. 12); every further
 * stride is resampled to GC_NPT points by linear interpolation in time, and
 * the mean and SD across strides are kept (Welford). Right leg; angles in
 * degrees, moments per kg of the body of the model in use (its bodies'
 * masses: 80 kg for model.md's), GRF in body weights of that body (the load
 * not included; its mass times the model's gravity), rotated from the ground
 * frame to world vertical / anterior on an incline. Besides the cycle it keeps the
 * spatio-temporal parameters, the heel-strike transient (peaks in the first
 * GC_TRANSIENT_FRAC of stance, from the recorded frames, not the resampled
 * cycle), the step times and a count of heel strikes that do not alternate
 * (the same leg twice in a row).
 *
 * A right heel strike with no left heel strike since the stride began is a
 * rebound (the heel lands, lifts and lands again within the same stance): it
 * ends no stride, so that every analysed stride holds a left heel strike and a
 * rebound cannot make a "stride" of a few milliseconds (docs/results.md's
 * cadence of decline5 once read 1229 steps/min from three of them). The
 * stride keeps its first heel strike; its toe-off is looked for after the
 * last rebound. Alternating gaits have no rebounds, so their analysis is the
 * same as without this rule.
 *
 * Storage: the frames of the open stride are kept in a buffer. With
 * gc_init_buffer the caller owns it (static, stack or its own heap, as
 * stb_rect_pack's nodes are the caller's): a stride of more frames than its
 * capacity is not analysed, as one longer than GC_MAX_STRIDE_S is not, and
 * nothing is allocated; the browser page (examples/web/web.c) runs so, with a
 * static buffer. gc_init is the tools' convenience: the buffer grows with
 * realloc up to GC_MAX_STRIDE_SAMPLES frames (free(r->buf) after), and
 * gc_simulate allocates the gait_sim. Define GC_NO_MALLOC before including
 * this header to leave both out (no <stdlib.h>).
 *
 * Header-only, static functions; include it from one file of a program.
 */
#ifndef GAIT_EXAMPLES_GAITCYCLE_H
#define GAIT_EXAMPLES_GAITCYCLE_H

#include <math.h>
#ifndef GC_NO_MALLOC
#include <stdlib.h>
#endif

#include "gait.h"

#define GC_PI 3.14159265358979323846
#define GC_RAD2DEG (180.0 / GC_PI)
#define GC_NPT 101                    /* points per resampled stride, 0..100 % */
#define GC_SKIP_STRIDES 2             /* transient strides left out (model.md sec. 12) */
#define GC_MAX_STRIDE_S 5.0           /* s, a longer "stride" is standing, not walking */
#define GC_MAX_STRIDE_SAMPLES 400000L /* frames buffered per stride, at most (gc_init) */
#define GC_BODY_MASS 80.0             /* kg, model.md's body (no load); gc_simulate divides
                                         by the body mass of the model in use (gc_body_mass) */
#define GC_GRAVITY 9.81               /* m/s^2, model.md's (gc_simulate: the model's) */
#define GC_TRANSIENT_FRAC 0.15        /* heel-strike transient: the first 15 % of stance */

/* Per-frame variables resampled over each stride: the 8 of the Bovi 2011
 * comparison (order of enum bovi_var), then the right leg's 8 MTU forces (N),
 * excitations and activations, and the 3 joint-limit torques (N m/kg). */
enum {
    GC_HIP = 0, GC_KNEE, GC_ANKLE, GC_MHIP, GC_MKNEE, GC_MANKLE, GC_GRFV, GC_GRFAP,
    GC_FORCE = 8, GC_EXC = GC_FORCE + 8, GC_ACT = GC_EXC + 8, GC_LIM = GC_ACT + 8,
    GC_NVAR = GC_LIM + 3
};

typedef struct gc_sample {
    double t;   /* s */
    double xf;  /* m, COM position along the ground */
    double met; /* W, muscle metabolic power */
    double v[GC_NVAR];
    int touch;  /* right foot touches */
} gc_sample;

/* Running mean and sum of squared deviations (Welford). */
typedef struct gc_stat {
    long n;
    double mean, m2;
} gc_stat;

static void gc_stat_add(gc_stat *s, double x)
{
    double d = x - s->mean;
    s->n++;
    s->mean += d / (double)s->n;
    s->m2 += d * (x - s->mean);
}

static double gc_stat_sd(const gc_stat *s)
{
    return s->n > 1 ? sqrt(s->m2 / (double)(s->n - 1)) : 0.0;
}

typedef struct gc_recorder {
    double incline;        /* rad */
    double mass, weight;   /* kg, N: the body without the load (gc_init: 80 kg and
                              its weight; gc_begin, gc_simulate: the model's) */
    gc_sample *buf;        /* frames of the open stride (from its heel strike) */
    long n, cap;
    long max_samples;      /* frames a stride may have (gc_init: GC_MAX_STRIDE_SAMPLES,
                              growing buf; gc_init_buffer: the caller's capacity) */
    int grows;             /* 1: buf is the recorder's, grown by realloc (gc_init) */
    int open;              /* a right heel strike started buf */
    int prev_mode[2];
    int last_hs_leg;       /* leg of the previous heel strike, -1 none */
    int nonalternating;    /* heel strikes of the same leg as the one before */
    int rebounds;          /* right heel strikes that ended no stride (no left one between) */
    double t_left_hs;      /* s, first left heel strike in the open stride, <0 none */
    double t_lift;         /* s, right foot's last lift-off, <0 none */
    double t_toe_off;      /* s, toe-off (lift-off confirmed) in the open stride */
    int strides;           /* completed strides (all) */
    int discarded;         /* completed strides too long to analyse */
    int out_of_memory;
    double met_div;        /* met is W / met_div (gc_init: 1, W) */
    /* the analysed strides */
    gc_stat cyc[GC_NVAR][GC_NPT];
    gc_stat stride_time, stride_len, speed, cadence, stance, toe_off, step_rl, step_lr, met;
    /* heel-strike transient, per stride: peaks in the first GC_TRANSIENT_FRAC
     * of stance and where they occur (% of the stride) */
    gc_stat hs_grfv, hs_grfv_at, hs_brake, hs_brake_at;
} gc_recorder;

static void gc_sample_from_frame(const gc_recorder *r, const gait_frame *f, gc_sample *s)
{
    double ca = cos(r->incline), sa = sin(r->incline);
    double fn = f->grf[0][1], ft = f->grf[0][0];
    int k;
    s->t = f->t;
    s->xf = f->com[0] * ca + f->com[1] * sa;
    s->met = f->metabolic;
    s->touch = f->touch[0];
    s->v[GC_HIP] = f->q[GAIT_Q_HIP_R] * GC_RAD2DEG;
    s->v[GC_KNEE] = f->q[GAIT_Q_KNEE_R] * GC_RAD2DEG;
    s->v[GC_ANKLE] = f->q[GAIT_Q_ANKLE_R] * GC_RAD2DEG;
    s->v[GC_MHIP] = f->moment[0] / r->mass;
    s->v[GC_MKNEE] = f->moment[1] / r->mass;
    s->v[GC_MANKLE] = f->moment[2] / r->mass;
    /* ground frame (forward, normal) to world (horizontal, vertical) */
    s->v[GC_GRFV] = (fn * ca + ft * sa) / r->weight;
    s->v[GC_GRFAP] = (ft * ca - fn * sa) / r->weight;
    for (k = 0; k < 8; k++) {
        s->v[GC_FORCE + k] = f->muscle_force[k];
        s->v[GC_EXC + k] = f->muscle_exc[k];
        s->v[GC_ACT + k] = f->muscle_act[k];
    }
    for (k = 0; k < 3; k++) s->v[GC_LIM + k] = f->limit_torque[k] / r->mass;
}

/* Appends s to the open stride: 0, or -1 if it does not fit (a caller's
 * buffer that is full, or realloc failed: r->out_of_memory). */
static int gc_push(gc_recorder *r, const gc_sample *s)
{
    if (r->n == r->cap) {
#ifndef GC_NO_MALLOC
        long cap = r->cap ? 2 * r->cap : 8192;
        gc_sample *nb = r->grows ? realloc(r->buf, (size_t)cap * sizeof *nb) : NULL;
        if (!nb) {
            if (r->grows) r->out_of_memory = 1;
            return -1;
        }
        r->buf = nb;
        r->cap = cap;
#else
        return -1;
#endif
    }
    r->buf[r->n++] = *s;
    return 0;
}

/* Resamples the closed stride buf[0..n-1] to GC_NPT points and adds it to the
 * statistics. */
static void gc_analyse_stride(gc_recorder *r)
{
    const gc_sample *b = r->buf;
    double t0 = b[0].t, t1 = b[r->n - 1].t, T = t1 - t0, touch_time = 0.0, energy = 0.0;
    long j = 0, k;
    int i, v;
    if (r->n < 2 || !(T > 0.0)) return;
    for (i = 0; i < GC_NPT; i++) {
        double t = i == GC_NPT - 1 ? t1 : t0 + T * (double)i / (GC_NPT - 1), w;
        while (j + 2 < r->n && b[j + 1].t <= t) j++;
        w = b[j + 1].t > b[j].t ? (t - b[j].t) / (b[j + 1].t - b[j].t) : 1.0;
        w = w < 0.0 ? 0.0 : w > 1.0 ? 1.0 : w;
        for (v = 0; v < GC_NVAR; v++)
            gc_stat_add(&r->cyc[v][i], b[j].v[v] + w * (b[j + 1].v[v] - b[j].v[v]));
    }
    /* touch time: a step counts if the foot touches at its end; energy: trapezoid */
    for (k = 1; k < r->n; k++) {
        double dt = b[k].t - b[k - 1].t;
        if (b[k].touch) touch_time += dt;
        energy += 0.5 * (b[k].met + b[k - 1].met) * dt;
    }
    gc_stat_add(&r->stride_time, T);
    gc_stat_add(&r->stride_len, b[r->n - 1].xf - b[0].xf);
    gc_stat_add(&r->speed, (b[r->n - 1].xf - b[0].xf) / T);
    gc_stat_add(&r->cadence, 120.0 / T);
    gc_stat_add(&r->stance, 100.0 * touch_time / T);
    gc_stat_add(&r->met, energy / T / r->met_div);
    if (r->t_toe_off >= 0.0) {
        /* the transient window: the first GC_TRANSIENT_FRAC of this stance */
        double t_end = t0 + GC_TRANSIENT_FRAC * (r->t_toe_off - t0), vmax = -HUGE_VAL, amin = HUGE_VAL;
        double t_vmax = t0, t_amin = t0;
        gc_stat_add(&r->toe_off, 100.0 * (r->t_toe_off - t0) / T);
        for (k = 0; k < r->n && b[k].t <= t_end; k++) {
            if (b[k].v[GC_GRFV] > vmax) { vmax = b[k].v[GC_GRFV]; t_vmax = b[k].t; }
            if (b[k].v[GC_GRFAP] < amin) { amin = b[k].v[GC_GRFAP]; t_amin = b[k].t; }
        }
        if (vmax > -HUGE_VAL) {
            gc_stat_add(&r->hs_grfv, vmax);
            gc_stat_add(&r->hs_grfv_at, 100.0 * (t_vmax - t0) / T);
            gc_stat_add(&r->hs_brake, amin);
            gc_stat_add(&r->hs_brake_at, 100.0 * (t_amin - t0) / T);
        }
    }
    if (r->t_left_hs >= 0.0) {
        gc_stat_add(&r->step_rl, r->t_left_hs - t0);
        gc_stat_add(&r->step_lr, t1 - r->t_left_hs);
    }
}

static void gc_start_stride(gc_recorder *r, const gc_sample *s)
{
    r->n = 0;
    r->open = gc_push(r, s) == 0;
    r->t_left_hs = -1.0;
    r->t_lift = -1.0;
    r->t_toe_off = -1.0;
}

static void gc_count_heel_strike(gc_recorder *r, int leg)
{
    if (r->last_hs_leg == leg) r->nonalternating++;
    r->last_hs_leg = leg;
}

/* Feeds one frame (taken after an accepted step) to the recorder. */
static void gc_add(gc_recorder *r, const gait_frame *f)
{
    gc_sample s;
    int hs_r = r->prev_mode[0] != GAIT_MODE_STANCE && f->mode[0] == GAIT_MODE_STANCE;
    int hs_l = r->prev_mode[1] != GAIT_MODE_STANCE && f->mode[1] == GAIT_MODE_STANCE;
    int to_r = r->prev_mode[0] == GAIT_MODE_STANCE && f->mode[0] != GAIT_MODE_STANCE;
    r->prev_mode[0] = f->mode[0];
    r->prev_mode[1] = f->mode[1];
    if (hs_l) gc_count_heel_strike(r, 1);
    if (hs_r) gc_count_heel_strike(r, 0);
    gc_sample_from_frame(r, f, &s);

    /* the lift-off that the toe-off debounce confirms */
    if (r->open && r->n > 0 && r->buf[r->n - 1].touch && !s.touch) r->t_lift = s.t;
    if (to_r && r->open && r->t_toe_off < 0.0) r->t_toe_off = r->t_lift;
    if (hs_l && r->open && r->t_left_hs < 0.0) r->t_left_hs = s.t;

    if (r->open && gc_push(r, &s) != 0) r->open = 0;
    if (r->open && !hs_r &&
        (s.t - r->buf[0].t > GC_MAX_STRIDE_S || r->n >= r->max_samples)) {
        /* standing or shuffling: this is not a stride; wait for the next one */
        r->strides++;
        r->discarded++;
        r->open = 0;
    }
    if (!hs_r) return;
    if (r->open && r->t_left_hs < 0.0) {
        /* a rebound: the open stride goes on; its stance restarts here */
        r->rebounds++;
        r->t_lift = -1.0;
        r->t_toe_off = -1.0;
        return;
    }
    if (r->open) {
        r->strides++;
        if (r->strides > GC_SKIP_STRIDES) gc_analyse_stride(r);
    }
    gc_start_stride(r, &s);
}

/* The body mass (kg, no load) of the model spec (NULL: model.md's, 80 kg):
 * the sum of its bodies' masses, in the order the library sums them
 * (gait_model.body_mass_noload). */
static double gc_body_mass(const gait_spec *spec)
{
    gait_spec d;
    double m = 0.0;
    int b;
    if (!spec) {
        gait_spec_default(&d);
        spec = &d;
    }
    for (b = 0; b < GAIT_NBODY; b++) m += spec->body_mass[b];
    return m;
}

/* Sets up a zeroed recorder for a run on the ground slope incline (rad),
 * keeping the open stride in the caller's buf of cap >= 1 frames (a stride
 * of cap frames or more is not analysed: r->discarded). Allocates nothing. */
static void gc_init_buffer(gc_recorder *r, double incline, gc_sample *buf, long cap)
{
    r->incline = incline;
    r->mass = GC_BODY_MASS;
    r->weight = GC_BODY_MASS * GC_GRAVITY;
    r->met_div = 1.0;
    r->last_hs_leg = -1;
    r->buf = buf;
    r->cap = cap;
    r->max_samples = cap;
    r->grows = 0;
}

/* Before the first gc_add of a run: moments and GRF per the body mass and
 * weight of sim's model (the model's gravity, or GC_GRAVITY for a weightless
 * model), and the legs' modes at its start (a frame of sim, not yet
 * stepped). */
static void gc_begin(gc_recorder *r, const gait_sim *sim, const gait_frame *start)
{
    r->mass = sim->model.body_mass_noload;
    r->weight = r->mass * (sim->model.gravity > 0.0 ? sim->model.gravity : GC_GRAVITY);
    r->prev_mode[0] = start->mode[0];
    r->prev_mode[1] = start->mode[1];
}

#ifndef GC_NO_MALLOC
/* gc_init_buffer with a buffer of the recorder's own, grown by realloc up to
 * GC_MAX_STRIDE_SAMPLES frames (free(r->buf) when done). */
static void gc_init(gc_recorder *r, double incline)
{
    gc_init_buffer(r, incline, NULL, 0);
    r->max_samples = GC_MAX_STRIDE_SAMPLES;
    r->grows = 1;
}

/* Simulates params in env with the model spec (NULL: model.md's), feeding a
 * frame after every accepted step to r (from gc_init), with moments and GRF
 * divided by that model's body mass and weight (r->mass, r->weight; the
 * model's gravity, or GC_GRAVITY for a weightless model). Returns 0, or -1
 * (out of memory, or gait_sim_init failed: *status says which status, 0 for
 * memory). */
static int gc_simulate(const double *params, const gait_env *env, const gait_spec *spec,
                       gc_recorder *r, gait_result *res, int *status)
{
    gait_sim *sim = malloc(sizeof *sim);
    gait_frame frame;
    double t_last;
    int st;
    *status = 0;
    if (!sim) return -1;
    st = spec ? gait_sim_init_spec(sim, params, env, spec) : gait_sim_init(sim, params, env);
    if (st != GAIT_OK) {
        *status = st;
        free(sim);
        return -1;
    }
    gait_sim_frame(sim, &frame);
    gc_begin(r, sim, &frame);
    t_last = frame.t;
    for (;;) {
        st = gait_sim_step(sim);
        if (gait_sim_time(sim) > t_last) {
            gait_sim_frame(sim, &frame);
            gc_add(r, &frame);
            t_last = frame.t;
        }
        if (st != GAIT_OK) break;
    }
    gait_sim_result(sim, res);
    free(sim);
    return 0;
}
#endif /* GC_NO_MALLOC */

#endif /* GAIT_EXAMPLES_GAITCYCLE_H */
