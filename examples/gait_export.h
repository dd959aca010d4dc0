/*
 * gait_export.h - fixed-rate trajectories of a simulation and their writers:
 * CSV with a units row, OpenSim .mot (coordinates) and .sto (muscle states and
 * forces), and an animated SVG of the walk. Used by examples/gait.c (the
 * `gait simulate` verb) and tests/test_export.c; header-only, every function
 * static, so it needs no build rule of its own.
 *
 * This is tool-side code: it allocates (the recorded samples) and writes to
 * FILE streams, which the library itself never does. The file formats are
 * described in docs/cli.md.
 *
 * Sampling. The integrator takes steps of variable length; a sample at a
 * fixed time t_k inside the accepted step (t0, t1] is taken exactly, the way
 * the library takes its own 100 Hz objective samples (src/sim.c): the state
 * at t_k from the integrator's dense output, evaluated with the gait modes
 * that held during the step. To do so through the public structs, the sampler
 * copies the simulation, puts the dense state and t_k into the copy's
 * integrator fields (ode.t, ode.y) and the pre-step gait state machine (mode,
 * last_hs, th_to, off_since) back, and asks gait_sim_frame() of the copy.
 */
#ifndef GAIT_EXPORT_H
#define GAIT_EXPORT_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gait.h"

#define GX_PI 3.14159265358979323846
#define GX_DEG (180.0 / GX_PI)
/* The contractile-element lengths in the state vector (gait.h, GAIT_NSTATE:
 * q, qdot, a, l_CE). */
#define GX_Y_LCE (2 * GAIT_NQ + GAIT_NMUSCLE)

/* ================================================================ samples */

/* One fixed-rate sample: the frame plus what the writers draw and export. */
typedef struct gx_sample {
    gait_frame f;                 /* frame at time f.t */
    double pt[GAIT_NPOINT][2];    /* m, world position of every named point */
    double lce[GAIT_NMUSCLE];     /* m, contractile-element (fibre) length */
    double grf_world[2][2];       /* N, world x, y GRF per foot (right, left) */
    double cop[2][2];             /* m, world centre of pressure per foot; the
                                     ball sphere centre when not touching */
    double grf_torque[2];         /* N m, ccw: the foot's sphere forces' moment
                                     about its centre of pressure (the free
                                     moment that, with grf_world applied at
                                     cop, makes the foot's load exact) */
} gx_sample;

/* What a recording is of (for file headers and the animation). */
typedef struct gx_meta {
    const char *source;    /* e.g. "preset level" or a parameter file name */
    double incline, load;  /* rad, kg */
    double rate;           /* Hz, sample rate */
    const gait_terrain *terrain; /* the ground's profile (NULL: the plane) */
} gx_meta;

/* A growing array of samples. */
typedef struct gx_track {
    gx_sample *s;
    long n, cap;
} gx_track;

static void gx_track_free(gx_track *tr)
{
    free(tr->s);
    tr->s = NULL;
    tr->n = tr->cap = 0;
}

/* Appends an empty sample; NULL when out of memory. */
static gx_sample *gx_track_push(gx_track *tr)
{
    if (tr->n == tr->cap) {
        long cap = tr->cap ? 2 * tr->cap : 1024;
        gx_sample *ns = realloc(tr->s, (size_t)cap * sizeof *ns);
        if (!ns) return NULL;
        tr->s = ns;
        tr->cap = cap;
    }
    memset(&tr->s[tr->n], 0, sizeof tr->s[0]);
    return &tr->s[tr->n++];
}

/* The discrete gait state of a simulation (what the controller reads). */
typedef struct gx_discrete {
    int mode[2];
    double last_hs[2], th_to[2], off_since[2];
} gx_discrete;

static void gx_discrete_get(const gait_sim *s, gx_discrete *d)
{
    memcpy(d->mode, s->mode, sizeof d->mode);
    memcpy(d->last_hs, s->last_hs, sizeof d->last_hs);
    memcpy(d->th_to, s->th_to, sizeof d->th_to);
    memcpy(d->off_since, s->off_since, sizeof d->off_since);
}

static void gx_discrete_put(gait_sim *s, const gx_discrete *d)
{
    memcpy(s->mode, d->mode, sizeof d->mode);
    memcpy(s->last_hs, d->last_hs, sizeof d->last_hs);
    memcpy(s->th_to, d->th_to, sizeof d->th_to);
    memcpy(s->off_since, d->off_since, sizeof d->off_since);
}

/* Fills a sample from a simulation whose current state is the sample's. */
static void gx_fill(const gait_sim *s, gx_sample *out)
{
    const gait_model *m = &s->model;
    const double *q = s->ode.y;
    double force[GAIT_NSPHERE][2], point[GAIT_NSPHERE][2], nrm[GAIT_NSPHERE][2], fn[2] = {0, 0};
    int i, L;

    gait_sim_frame(s, &out->f);
    for (i = 0; i < GAIT_NPOINT; i++) gait_point(m, q, NULL, i, out->pt[i], NULL);
    for (i = 0; i < GAIT_NMUSCLE; i++) out->lce[i] = s->ode.y[GX_Y_LCE + i];
    /* GRF per foot in world axes and its centre of pressure (spheres heel_r,
     * ball_r, heel_l, ball_l; force = along the local ground's tangent, along
     * its normal nrm; on the plane and on flat pieces the incline's t, n) */
    gait_contact_terrain(m, &s->env.terrain, q, s->ode.y + GAIT_NQ, force, point, nrm);
    memset(out->grf_world, 0, sizeof out->grf_world);
    memset(out->cop, 0, sizeof out->cop);
    for (i = 0; i < GAIT_NSPHERE; i++) {
        L = i / 2;
        if (force[i][1] <= 0.0) continue;
        /* the tangent is the normal turned clockwise: (n_y, -n_x) */
        out->grf_world[L][0] += force[i][0] * nrm[i][1] + force[i][1] * nrm[i][0];
        out->grf_world[L][1] += force[i][0] * -nrm[i][0] + force[i][1] * nrm[i][1];
        out->cop[L][0] += force[i][1] * point[i][0];
        out->cop[L][1] += force[i][1] * point[i][1];
        fn[L] += force[i][1];
    }
    for (L = 0; L < 2; L++) {
        if (fn[L] > 0.0) {
            out->cop[L][0] /= fn[L];
            out->cop[L][1] /= fn[L];
        } else {
            const double *b = out->pt[L ? GAIT_PT_BALL_L : GAIT_PT_BALL_R];
            out->cop[L][0] = b[0];
            out->cop[L][1] = b[1];
        }
    }
    /* the moment left over about the centre of pressure: the contact points
     * lie at slightly different depths (and heights along the normal), so
     * the friction forces have a small moment about it */
    out->grf_torque[0] = out->grf_torque[1] = 0.0;
    for (i = 0; i < GAIT_NSPHERE; i++) {
        double fx, fy;
        L = i / 2;
        if (force[i][1] <= 0.0) continue;
        fx = force[i][0] * nrm[i][1] + force[i][1] * nrm[i][0];
        fy = force[i][0] * -nrm[i][0] + force[i][1] * nrm[i][1];
        out->grf_torque[L] += (point[i][0] - out->cop[L][0]) * fy - (point[i][1] - out->cop[L][1]) * fx;
    }
}

/* Samples at t inside the last accepted step of s, whose discrete state before
 * the step was pre; tmp is scratch (a whole gait_sim, kept off the stack). */
static void gx_sample_at(const gait_sim *s, const gx_discrete *pre, double t, gait_sim *tmp,
                         gx_sample *out)
{
    *tmp = *s;
    gx_discrete_put(tmp, pre);
    if (t < s->ode.t) gait_ode_dense(&s->ode, t, tmp->ode.y);
    tmp->ode.t = t;
    gx_fill(tmp, out);
}

/* The strides that start a run from rest: gait eval, gait report (walk.c)
 * and the results analyse strides from the right heel strike after them. */
#define GX_SKIP_STRIDES 2

/* Called after every accepted step with the time reached and the duration. */
typedef void (*gx_progress_fn)(void *ctx, double t, double duration);

/* Runs params in env with the model spec (NULL: gait_spec_default) and
 * records a sample every 1/rate s from t_from to t_to (s; both clipped to
 * the run), appending to tr. Returns GAIT_OK, GAIT_EINVAL (as
 * gait_sim_init_spec; or rate not > 0) or GAIT_ENONFINITE for out of memory;
 * *res gets the result of the whole run. If t_steady is not NULL it gets the
 * end of the start transient: the time of the right heel strike that ends
 * the first GX_SKIP_STRIDES strides (at the end of its step, as gait eval
 * counts strides), or -1 if the run ended before it. progress (if not NULL)
 * is called after every step. */
static int gx_record_ex(const double *params, const gait_env *env, const gait_spec *spec,
                        double rate, double t_from, double t_to, gx_track *tr, gait_result *res,
                        double *t_steady, gx_progress_fn progress, void *ctx)
{
    gait_sim *sim = malloc(2 * sizeof *sim), *tmp = sim + 1;
    gx_discrete pre;
    gx_sample *out;
    long k;
    int st, oom = 0;

    if (t_steady) *t_steady = -1.0;
    if (!sim) return GAIT_ENONFINITE;
    if (!(rate > 0.0) || !(rate <= 1e6) || !(t_from <= t_to)) {
        free(sim);
        return GAIT_EINVAL;
    }
    st = gait_sim_init_spec(sim, params, env, spec);
    if (st != GAIT_OK) {
        gait_sim_result(sim, res);
        free(sim);
        return st;
    }
    k = t_from > 0.0 ? (long)ceil(t_from * rate - 1e-9) : 0;
    if (k == 0) {
        out = gx_track_push(tr);
        if (out) gx_fill(sim, out);
        else oom = 1;
        k = 1;
    }
    while (!oom && !gait_sim_done(sim)) {
        gx_discrete_get(sim, &pre);
        gait_sim_step(sim);
        if (t_steady && *t_steady < 0.0 && sim->heel_strikes[0] > GX_SKIP_STRIDES)
            *t_steady = sim->ode.t;
        if (progress) progress(ctx, sim->ode.t, env->duration);
        for (;;) {
            double t = (double)k / rate;
            if (t > sim->ode.t || t > t_to + 1e-12) break;
            out = gx_track_push(tr);
            if (!out) {
                oom = 1;
                break;
            }
            gx_sample_at(sim, &pre, t, tmp, out);
            k++;
        }
        if ((double)k / rate > t_to + 1e-12) break;
    }
    /* the result of the whole run, even when the window ended earlier */
    while (!oom && gait_sim_step(sim) == GAIT_OK) {
        if (t_steady && *t_steady < 0.0 && sim->heel_strikes[0] > GX_SKIP_STRIDES)
            *t_steady = sim->ode.t;
        if (progress) progress(ctx, sim->ode.t, env->duration);
    }
    gait_sim_result(sim, res);
    free(sim);
    return oom ? GAIT_ENONFINITE : GAIT_OK;
}

/* gx_record_ex with the model of model.md, no transient time, no progress. */
static inline int gx_record(const double *params, const gait_env *env, double rate, double t_from,
                            double t_to, gx_track *tr, gait_result *res)
{
    return gx_record_ex(params, env, NULL, rate, t_from, t_to, tr, res, NULL, NULL, NULL);
}

/* ================================================================ columns */

/* Muscle names: the library's, and OpenSim's (gait10dof18musc / SCONE H0918). */
static const char *const gx_muscle[8] = {"ILPSO", "GMAX", "HAMS", "RF", "VAS", "GAS", "SOL", "TA"};
static const char *const gx_osim_muscle[8] = {"iliopsoas", "glut_max", "hamstrings", "rect_fem",
                                              "vasti", "gastroc", "soleus", "tib_ant"};
static const char *const gx_coord[GAIT_NQ] = {"x", "y", "lean", "hip_r", "knee_r", "ankle_r",
                                               "hip_l", "knee_l", "ankle_l"};
static const char *const gx_joint[6] = {"hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l"};
static const char *const gx_side[2] = {"r", "l"};

/* ==================================================================== CSV */

/* Number of CSV columns (time included). */
#define GX_CSV_NCOL (1 + 2 * GAIT_NQ + 5 * GAIT_NMUSCLE + 2 * 8 + 6 + 4 + 1 + 2 + 6)

static void gx_csv_col(FILE *f, int *first, const char *a, const char *b, const char *c)
{
    fprintf(f, "%s%s%s%s", *first ? "" : ",", a, b, c);
    *first = 0;
}

/* The two header rows: column names, then units ("-" for a pure number). */
static void gx_csv_header(FILE *f, int degrees)
{
    const char *ang = degrees ? "deg" : "rad", *angv = degrees ? "deg/s" : "rad/s";
    int row, i, L, first;
    for (row = 0; row < 2; row++) {
        first = 1;
        gx_csv_col(f, &first, row ? "s" : "time", "", "");
        for (i = 0; i < GAIT_NQ; i++)
            gx_csv_col(f, &first, row ? (i < 2 ? "m" : ang) : "q_", row ? "" : gx_coord[i], "");
        for (i = 0; i < GAIT_NQ; i++)
            gx_csv_col(f, &first, row ? (i < 2 ? "m/s" : angv) : "qd_", row ? "" : gx_coord[i], "");
        {
            static const char *const pre[5] = {"exc_", "act_", "force_", "lce_", "vce_"};
            static const char *const unit[5] = {"-", "-", "N", "m", "m/s"};
            int kind;
            for (kind = 0; kind < 5; kind++)
                for (i = 0; i < GAIT_NMUSCLE; i++) {
                    char nm[32];
                    sprintf(nm, "%s%s_%s", pre[kind], gx_muscle[i % 8], gx_side[i / 8]);
                    gx_csv_col(f, &first, row ? unit[kind] : nm, "", "");
                }
        }
        for (L = 0; L < 2; L++) {
            static const char *const g[8] = {"grf_fwd_", "grf_normal_", "grf_x_", "grf_y_",
                                             "cop_x_", "cop_y_", "touch_", "mode_"};
            static const char *const gu[8] = {"N", "N", "N", "N", "m", "m", "-", "-"};
            for (i = 0; i < 8; i++)
                gx_csv_col(f, &first, row ? gu[i] : g[i], row ? "" : gx_side[L], "");
        }
        for (i = 0; i < 6; i++) gx_csv_col(f, &first, row ? "N m" : "moment_", row ? "" : gx_joint[i], "");
        gx_csv_col(f, &first, row ? "m" : "com_x", "", "");
        gx_csv_col(f, &first, row ? "m" : "com_y", "", "");
        gx_csv_col(f, &first, row ? "m/s" : "com_vx", "", "");
        gx_csv_col(f, &first, row ? "m/s" : "com_vy", "", "");
        gx_csv_col(f, &first, row ? "W" : "metabolic", "", "");
        gx_csv_col(f, &first, row ? "m/s" : "head_vx", "", "");
        gx_csv_col(f, &first, row ? "m/s" : "head_vy", "", "");
        for (i = 0; i < 6; i++) gx_csv_col(f, &first, row ? "W" : "power_", row ? "" : gx_joint[i], "");
        fputc('\n', f);
    }
}

static void gx_csv_num(FILE *f, double v) { fprintf(f, ",%.10g", v); }

static void gx_csv_row(FILE *f, const gx_sample *s, int degrees)
{
    const gait_frame *fr = &s->f;
    double a = degrees ? GX_DEG : 1.0;
    int i, L;
    fprintf(f, "%.10g", fr->t);
    for (i = 0; i < GAIT_NQ; i++) gx_csv_num(f, fr->q[i] * (i < 2 ? 1.0 : a));
    for (i = 0; i < GAIT_NQ; i++) gx_csv_num(f, fr->qd[i] * (i < 2 ? 1.0 : a));
    for (i = 0; i < GAIT_NMUSCLE; i++) gx_csv_num(f, fr->muscle_exc[i]);
    for (i = 0; i < GAIT_NMUSCLE; i++) gx_csv_num(f, fr->muscle_act[i]);
    for (i = 0; i < GAIT_NMUSCLE; i++) gx_csv_num(f, fr->muscle_force[i]);
    for (i = 0; i < GAIT_NMUSCLE; i++) gx_csv_num(f, s->lce[i]);
    for (i = 0; i < GAIT_NMUSCLE; i++) gx_csv_num(f, fr->muscle_vel[i]);
    for (L = 0; L < 2; L++) {
        gx_csv_num(f, fr->grf[L][0]);
        gx_csv_num(f, fr->grf[L][1]);
        gx_csv_num(f, s->grf_world[L][0]);
        gx_csv_num(f, s->grf_world[L][1]);
        gx_csv_num(f, s->cop[L][0]);
        gx_csv_num(f, s->cop[L][1]);
        fprintf(f, ",%d,%d", fr->touch[L], fr->mode[L]);
    }
    for (i = 0; i < 6; i++) gx_csv_num(f, fr->moment[i]);
    gx_csv_num(f, fr->com[0]);
    gx_csv_num(f, fr->com[1]);
    gx_csv_num(f, fr->com_vel[0]);
    gx_csv_num(f, fr->com_vel[1]);
    gx_csv_num(f, fr->metabolic);
    gx_csv_num(f, fr->head_vel[0]);
    gx_csv_num(f, fr->head_vel[1]);
    /* joint power: the moment times the joint's rate in its sense (extension,
     * plantarflexion +: -qd), + when the joint does work (examples/measures.h) */
    for (i = 0; i < 6; i++) gx_csv_num(f, fr->moment[i] * -fr->qd[GAIT_Q_HIP_R + i]);
    fputc('\n', f);
}

/* The whole CSV file. Returns 0, or -1 on a write error. */
static int gx_write_csv(FILE *f, const gx_track *tr, int degrees)
{
    long k;
    gx_csv_header(f, degrees);
    for (k = 0; k < tr->n; k++) gx_csv_row(f, &tr->s[k], degrees);
    return ferror(f) ? -1 : 0;
}

/* ================================================================ OpenSim */

/* OpenSim's names of the nine sagittal coordinates (gait10dof18musc, SCONE's
 * H0918) and each one's value from the library's q: pelvis_tilt is posterior
 * tilt + (= -lean), knee_angle is extension + (= -knee flexion), the others
 * keep the library's sign; pelvis_tx / pelvis_ty are the hip joint centre. */
static const char *const gx_osim_coord[GAIT_NQ] = {
    "pelvis_tilt", "pelvis_tx", "pelvis_ty", "hip_flexion_r", "knee_angle_r",
    "ankle_angle_r", "hip_flexion_l", "knee_angle_l", "ankle_angle_l"};

/* Value of OpenSim coordinate c (gx_osim_coord order) in OpenSim's units
 * (m; degrees if degrees, else rad). */
static double gx_osim_value(const gait_frame *f, int c, int degrees)
{
    double a = degrees ? GX_DEG : 1.0;
    switch (c) {
    case 0: return -f->q[GAIT_Q_LEAN] * a;
    case 1: return f->q[GAIT_Q_X];
    case 2: return f->q[GAIT_Q_Y];
    case 3: return f->q[GAIT_Q_HIP_R] * a;
    case 4: return -f->q[GAIT_Q_KNEE_R] * a;
    case 5: return f->q[GAIT_Q_ANKLE_R] * a;
    case 6: return f->q[GAIT_Q_HIP_L] * a;
    case 7: return -f->q[GAIT_Q_KNEE_L] * a;
    default: return f->q[GAIT_Q_ANKLE_L] * a;
    }
}

/* The header of an OpenSim storage file (version 1): name line, key=value
 * lines, endheader; then the tab-separated column labels follow. */
static void gx_osim_header(FILE *f, const char *name, long nrows, int ncols, int in_degrees)
{
    fprintf(f, "%s\nversion=1\nnRows=%ld\nnColumns=%d\ninDegrees=%s\nendheader\n", name, nrows,
            ncols, in_degrees ? "yes" : "no");
}

/* .mot: time and the nine coordinates, angles in degrees (inDegrees=yes). */
static int gx_write_mot(FILE *f, const gx_track *tr, const char *name)
{
    long k;
    int c;
    gx_osim_header(f, name, tr->n, 1 + GAIT_NQ, 1);
    fprintf(f, "time");
    for (c = 0; c < GAIT_NQ; c++) fprintf(f, "\t%s", gx_osim_coord[c]);
    fputc('\n', f);
    for (k = 0; k < tr->n; k++) {
        fprintf(f, "%.8f", tr->s[k].f.t);
        for (c = 0; c < GAIT_NQ; c++) fprintf(f, "\t%.10g", gx_osim_value(&tr->s[k].f, c, 1));
        fputc('\n', f);
    }
    return ferror(f) ? -1 : 0;
}

/* Number of .sto columns per muscle and their labels' tails: the two states
 * under OpenSim 4's state paths, then outputs under its output paths. */
#define GX_STO_PER_MUSCLE 5
static const char *const gx_sto_tail[GX_STO_PER_MUSCLE] = {
    "/activation", "/fiber_length", "|excitation", "|tendon_force", "|fiber_velocity"};

static double gx_sto_value(const gx_sample *s, int i, int kind)
{
    switch (kind) {
    case 0: return s->f.muscle_act[i];
    case 1: return s->lce[i];
    case 2: return s->f.muscle_exc[i];
    case 3: return s->f.muscle_force[i];
    default: return s->f.muscle_vel[i];
    }
}

/* .sto: per muscle (right leg, then left) activation, fibre length (m),
 * excitation, tendon force (N) and fibre velocity (m/s). */
static int gx_write_sto(FILE *f, const gx_track *tr, const char *name)
{
    long k;
    int i, kind;
    gx_osim_header(f, name, tr->n, 1 + GX_STO_PER_MUSCLE * GAIT_NMUSCLE, 0);
    fprintf(f, "time");
    for (i = 0; i < GAIT_NMUSCLE; i++)
        for (kind = 0; kind < GX_STO_PER_MUSCLE; kind++)
            fprintf(f, "\t/forceset/%s_%s%s", gx_osim_muscle[i % 8], gx_side[i / 8], gx_sto_tail[kind]);
    fputc('\n', f);
    for (k = 0; k < tr->n; k++) {
        fprintf(f, "%.8f", tr->s[k].f.t);
        for (i = 0; i < GAIT_NMUSCLE; i++)
            for (kind = 0; kind < GX_STO_PER_MUSCLE; kind++)
                fprintf(f, "\t%.10g", gx_sto_value(&tr->s[k], i, kind));
        fputc('\n', f);
    }
    return ferror(f) ? -1 : 0;
}

/* ============================================================ animation */

/* Options of the animated SVG. */
typedef struct gx_svg_opts {
    double fps;         /* frames per second of the animation (25) */
    int width, height;  /* px (640 x 360) */
    double scale;       /* px per m (125) */
    int static_frame;   /* >= 0: draw only this frame, without animation
                           (for renderers without SMIL, e.g. rsvg-convert) */
} gx_svg_opts;

static void gx_svg_opts_default(gx_svg_opts *o)
{
    o->fps = 25.0;
    o->width = 640;
    o->height = 360;
    o->scale = 125.0;
    o->static_frame = -1;
}

#define GX_BW (80.0 * 9.81)   /* N, body weight of the unloaded model */
#define GX_ARROW_PER_BW 0.5   /* m of arrow per body weight of GRF */
#define GX_MAXPT 8            /* points per drawn shape, at most */

/* One drawn shape per frame: up to GX_MAXPT world points. */
typedef struct gx_shape {
    double p[GX_MAXPT][2];
    int n;
} gx_shape;

enum { GX_LEG_L = 0, GX_LEG_R, GX_TRUNK, GX_PACK, GX_GRF_R, GX_GRF_L, GX_NSHAPE };

static void gx_push(gx_shape *sh, const double *p)
{
    sh->p[sh->n][0] = p[0];
    sh->p[sh->n][1] = p[1];
    sh->n++;
}

static void gx_leg(const gx_sample *s, int L, gx_shape *sh)
{
    sh->n = 0;
    gx_push(sh, s->pt[GAIT_PT_HIP]);
    gx_push(sh, s->pt[L ? GAIT_PT_KNEE_L : GAIT_PT_KNEE_R]);
    gx_push(sh, s->pt[L ? GAIT_PT_ANKLE_L : GAIT_PT_ANKLE_R]);
    gx_push(sh, s->pt[L ? GAIT_PT_HEEL_L : GAIT_PT_HEEL_R]);
    gx_push(sh, s->pt[L ? GAIT_PT_BALL_L : GAIT_PT_BALL_R]);
    gx_push(sh, s->pt[L ? GAIT_PT_ANKLE_L : GAIT_PT_ANKLE_R]);
}

/* The backpack: a box behind the trunk, from 35 to 70 % of its length. */
static void gx_pack(const gx_sample *s, gx_shape *sh)
{
    const double *h = s->pt[GAIT_PT_HIP], *t = s->pt[GAIT_PT_HEAD];
    double u[2] = {t[0] - h[0], t[1] - h[1]}, len = hypot(u[0], u[1]), b[2], q[2];
    static const double corner[4][2] = {{0.35, 0.03}, {0.70, 0.03}, {0.70, 0.20}, {0.35, 0.20}};
    int i;
    u[0] /= len;
    u[1] /= len;
    b[0] = -u[1]; /* backwards: the trunk's forward normal is (u1, -u0) */
    b[1] = u[0];
    sh->n = 0;
    for (i = 0; i < 4; i++) {
        q[0] = h[0] + corner[i][0] * len * u[0] + corner[i][1] * b[0];
        q[1] = h[1] + corner[i][0] * len * u[1] + corner[i][1] * b[1];
        gx_push(sh, q);
    }
}

/* A GRF arrow from the centre of pressure (7 points; all at the centre of
 * pressure, so invisible, when the foot does not touch). */
static void gx_arrow(const gx_sample *s, int L, gx_shape *sh)
{
    const double *c = s->cop[L], *F = s->grf_world[L];
    double len = hypot(F[0], F[1]) / GX_BW * GX_ARROW_PER_BW, u[2], v[2], head, w = 0.012, hw = 0.035;
    double shape[7][2];
    int i;
    sh->n = 0;
    if (!(len > 1e-4)) {
        for (i = 0; i < 7; i++) gx_push(sh, c);
        return;
    }
    u[0] = F[0] / hypot(F[0], F[1]);
    u[1] = F[1] / hypot(F[0], F[1]);
    v[0] = -u[1];
    v[1] = u[0];
    head = len < 0.08 ? len : 0.08;
    /* (along, across) in arrow coordinates */
    shape[0][0] = 0;            shape[0][1] = -w;
    shape[1][0] = len - head;   shape[1][1] = -w;
    shape[2][0] = len - head;   shape[2][1] = -hw;
    shape[3][0] = len;          shape[3][1] = 0;
    shape[4][0] = len - head;   shape[4][1] = hw;
    shape[5][0] = len - head;   shape[5][1] = w;
    shape[6][0] = 0;            shape[6][1] = w;
    for (i = 0; i < 7; i++) {
        double q[2] = {c[0] + shape[i][0] * u[0] + shape[i][1] * v[0],
                       c[1] + shape[i][0] * u[1] + shape[i][1] * v[1]};
        gx_push(sh, q);
    }
}

static void gx_shapes(const gx_sample *s, gx_shape sh[GX_NSHAPE])
{
    gx_leg(s, 1, &sh[GX_LEG_L]);
    gx_leg(s, 0, &sh[GX_LEG_R]);
    {
        /* the trunk ends at the head's centre, 0.1 m below the head point */
        const double *h = s->pt[GAIT_PT_HIP], *t = s->pt[GAIT_PT_HEAD];
        double len = hypot(t[0] - h[0], t[1] - h[1]), c[2];
        c[0] = t[0] - 0.1 * (t[0] - h[0]) / len;
        c[1] = t[1] - 0.1 * (t[1] - h[1]) / len;
        sh[GX_TRUNK].n = 0;
        gx_push(&sh[GX_TRUNK], h);
        gx_push(&sh[GX_TRUNK], c);
    }
    gx_pack(s, &sh[GX_PACK]);
    gx_arrow(s, 0, &sh[GX_GRF_R]);
    gx_arrow(s, 1, &sh[GX_GRF_L]);
}

/* Linear interpolation of two samples' shapes (a is the earlier sample). */
static void gx_shapes_at(const gx_track *tr, double t, gx_shape sh[GX_NSHAPE])
{
    long lo = 0, hi = tr->n - 1, k;
    gx_shape a[GX_NSHAPE], b[GX_NSHAPE];
    double w;
    int i, j;
    while (hi - lo > 1) { /* last sample at or before t */
        k = (lo + hi) / 2;
        if (tr->s[k].f.t <= t) lo = k;
        else hi = k;
    }
    if (tr->s[hi].f.t <= t) lo = hi;
    gx_shapes(&tr->s[lo], a);
    if (lo == tr->n - 1 || tr->s[lo + 1].f.t <= tr->s[lo].f.t) {
        memcpy(sh, a, sizeof a);
        return;
    }
    gx_shapes(&tr->s[lo + 1], b);
    w = (t - tr->s[lo].f.t) / (tr->s[lo + 1].f.t - tr->s[lo].f.t);
    w = w < 0.0 ? 0.0 : w > 1.0 ? 1.0 : w;
    for (i = 0; i < GX_NSHAPE; i++) {
        sh[i].n = a[i].n;
        for (j = 0; j < a[i].n; j++) {
            sh[i].p[j][0] = a[i].p[j][0] + w * (b[i].p[j][0] - a[i].p[j][0]);
            sh[i].p[j][1] = a[i].p[j][1] + w * (b[i].p[j][1] - a[i].p[j][1]);
        }
    }
}

static void gx_svg_points(FILE *f, const gx_shape *sh)
{
    int j;
    for (j = 0; j < sh->n; j++) fprintf(f, "%s%.3f,%.3f", j ? " " : "", sh->p[j][0], sh->p[j][1]);
}

/* The head: a circle of radius 0.1 m at the trunk's end. */
static void gx_head(const gx_shape sh[GX_NSHAPE], double c[2])
{
    c[0] = sh[GX_TRUNK].p[1][0];
    c[1] = sh[GX_TRUNK].p[1][1];
}

/* One shape (i < GX_NSHAPE) or the head's centre (GX_NSHAPE) at frame time t. */
static void gx_svg_value(FILE *f, const gx_track *tr, double t, int i, int coord)
{
    gx_shape sh[GX_NSHAPE];
    double c[2];
    gx_shapes_at(tr, t, sh);
    if (i < GX_NSHAPE) {
        gx_svg_points(f, &sh[i]);
        return;
    }
    gx_head(sh, c);
    fprintf(f, "%.3f", c[coord]);
}

/* An attribute's animation over the frames, or nothing for a static frame. */
static void gx_svg_animate(FILE *f, const gx_track *tr, const char *attr, int i, int coord,
                           double t0, double fps, long nf, double dur)
{
    long k;
    fprintf(f, "<animate attributeName='%s' dur='%.3fs' repeatCount='indefinite' values='", attr, dur);
    for (k = 0; k < nf; k++) {
        if (k) fputc(';', f);
        gx_svg_value(f, tr, t0 + (double)k / fps, i, coord);
    }
    fprintf(f, "'/>");
}

/* The clock: one text per tenth of a second, each visible in its turn. */
static void gx_svg_clock(FILE *f, const gx_svg_opts *o, double t0, double tf, double dur, int animate)
{
    long ntick = (long)floor(dur * 10.0 + 1e-9) + 1, j;
    for (j = 0; j < ntick; j++) {
        double ts = t0 + 0.1 * (double)j, a = 0.1 * (double)j / dur, b = 0.1 * (double)(j + 1) / dur;
        if (!animate && !(tf >= ts - 1e-9 && tf < ts + 0.1 - 1e-9)) continue;
        fprintf(f, "<text x='%d' y='22' font-size='14' text-anchor='end' fill='#222'%s>t = %.1f s",
                o->width - 12, animate && j ? " visibility='hidden'" : "", ts);
        if (animate && ntick > 1) {
            fprintf(f, "<animate attributeName='visibility' calcMode='discrete' dur='%.3fs' "
                       "repeatCount='indefinite' ", dur);
            if (j == 0) fprintf(f, "values='visible;hidden' keyTimes='0;%.5f'/>", b);
            else if (b < 1.0) fprintf(f, "values='hidden;visible;hidden' keyTimes='0;%.5f;%.5f'/>", a, b);
            else fprintf(f, "values='hidden;visible' keyTimes='0;%.5f'/>", a);
        }
        fprintf(f, "</text>\n");
    }
}

/* The ground's surface in world coordinates at u m along the incline
 * (sine sn, cosine cs): the point u t + h(u) n. */
static void gx_ground_point(const gait_terrain *tr, double sn, double cs, double u, double p[2])
{
    double h = tr ? gait_terrain_height(tr, u, NULL) : 0.0;
    p[0] = u * cs - h * sn;
    p[1] = u * sn + h * cs;
}

/* The ground's surface from u0 to u1 along the incline as SVG points "x,y
 * ...": both ends and every vertex of the terrain between (at most 20,000;
 * the plane is its two ends). */
static void gx_svg_ground(FILE *f, const gait_terrain *tr, double sn, double cs, double u0, double u1)
{
    double p[2];
    long k, k0 = 0, k1 = -1;
    gx_ground_point(tr, sn, cs, u0, p);
    fprintf(f, "%.4f,%.4f", p[0], p[1]);
    if (tr && tr->kind == GAIT_TERRAIN_POINTS) {
        for (k = 0; k < tr->count && k < GAIT_TERRAIN_MAXPOINT; k++)
            if (tr->x[k] > u0 && tr->x[k] < u1) {
                gx_ground_point(tr, sn, cs, tr->x[k], p);
                fprintf(f, " %.4f,%.4f", p[0], p[1]);
            }
    } else if (tr && tr->kind == GAIT_TERRAIN_ROUGH && tr->cell > 0.0) {
        double a = ceil((u0 - tr->start) / tr->cell), b = floor((u1 - tr->start) / tr->cell);
        if (a < 0.0) a = 0.0;
        if (b > a + 20000.0) b = a + 20000.0;
        if (b >= a) k0 = (long)a, k1 = (long)b;
        for (k = k0; k <= k1; k++) {
            gx_ground_point(tr, sn, cs, tr->start + (double)k * tr->cell, p);
            fprintf(f, " %.4f,%.4f", p[0], p[1]);
        }
    }
    gx_ground_point(tr, sn, cs, u1, p);
    fprintf(f, " %.4f,%.4f", p[0], p[1]);
}

/* Writes the animation of the samples in tr: frames at o->fps over the time
 * the samples span, played in real time and looped (SMIL animation, which
 * browsers play; o->static_frame draws one frame without it). The camera
 * moves at the walker's mean velocity (a straight-line fit of the hip path).
 * Returns 0, or -1 for fewer than two samples or a write error. */
static int gx_write_svg(FILE *f, const gx_track *tr, const gx_meta *meta, const gx_svg_opts *o)
{
    static const char *const tag[GX_NSHAPE] = {"polyline", "polyline", "polyline",
                                               "polygon", "polygon", "polygon"};
    static const char *const style[GX_NSHAPE] = {
        "fill='none' stroke='#8a9bb0' stroke-width='0.035' stroke-linejoin='round' stroke-linecap='round'",
        "fill='none' stroke='#1f4e8c' stroke-width='0.035' stroke-linejoin='round' stroke-linecap='round'",
        "fill='none' stroke='#1f4e8c' stroke-width='0.05' stroke-linecap='round'",
        "fill='#b5651d' stroke='#6b3a10' stroke-width='0.01'",
        "fill='#d62728' fill-opacity='0.85'",
        "fill='#ff9896' fill-opacity='0.85'"};
    double t0, t1, dur, tf, sx = 0, st = 0, stt = 0, sxt = 0, vx, x0, xa, sn, cs, ci, xmin, xmax, x;
    long nf, k, n = tr->n;
    int i, animate = o->static_frame < 0;

    if (n < 2 || !(o->fps > 0.0)) return -1;
    t0 = tr->s[0].f.t;
    t1 = tr->s[n - 1].f.t;
    nf = (long)floor((t1 - t0) * o->fps + 1e-9) + 1;
    if (nf < 2) nf = 2;
    dur = (double)(nf - 1) / o->fps;
    tf = animate ? t0 : t0 + (double)o->static_frame / o->fps;
    /* camera: least-squares line x = x0 + vx (t - t0) through the hip path */
    for (k = 0; k < n; k++) {
        double t = tr->s[k].f.t - t0, xh = tr->s[k].pt[GAIT_PT_HIP][0];
        st += t;
        sx += xh;
        stt += t * t;
        sxt += xh * t;
    }
    vx = ((double)n * sxt - st * sx) / ((double)n * stt - st * st);
    if (!isfinite(vx)) vx = 0.0;
    x0 = (sx - vx * st) / (double)n;
    xa = x0 + vx * (tf - t0);
    sn = sin(meta->incline);
    cs = cos(meta->incline);
    ci = sn / cs;

    fprintf(f, "<svg xmlns='http://www.w3.org/2000/svg' width='%d' height='%d' viewBox='0 0 %d %d' "
               "font-family='sans-serif'>\n", o->width, o->height, o->width, o->height);
    fprintf(f, "<title>gait %s: %s, incline %.1f deg, load %.1f kg</title>\n", gait_version(),
            meta->source, meta->incline * GX_DEG, meta->load);
    fprintf(f, "<rect width='100%%' height='100%%' fill='#f7f7f2'/>\n");
    /* world: y up, 1 unit = 1 m, the camera's point 50 px above the bottom */
    fprintf(f, "<g transform='translate(%d %d) scale(%g %g)'>\n<g transform='translate(%.3f %.3f)'>",
            o->width / 2, o->height - 50, o->scale, -o->scale, -xa, -xa * ci);
    if (animate) {
        double xb = x0 + vx * dur;
        fprintf(f, "<animateTransform attributeName='transform' type='translate' "
                   "values='%.3f,%.3f;%.3f,%.3f' dur='%.3fs' repeatCount='indefinite'/>",
                -xa, -xa * ci, -xb, -xb * ci, dur);
    }
    fputc('\n', f);
    /* ground: the slope through the origin (the model's ground), a tick every
     * 0.5 m along it, over the whole path shown; with a terrain, its profile
     * drawn on the slope (docs/terrain.md) */
    xmin = x0 - 3.0;
    xmax = x0 + vx * dur + 3.0;
    if (meta->terrain && meta->terrain->kind != GAIT_TERRAIN_FLAT) {
        double u0 = xmin / cs, u1 = xmax / cs, p[2];
        fprintf(f, "<polygon fill='#d9d4c7' points='");
        gx_svg_ground(f, meta->terrain, sn, cs, u0, u1);
        fprintf(f, " %.3f,%.3f %.3f,%.3f'/>\n", xmax, xmax * ci - 1.5, xmin, xmin * ci - 1.5);
        fprintf(f, "<polyline fill='none' stroke='#6d6552' stroke-width='0.012' points='");
        gx_svg_ground(f, meta->terrain, sn, cs, u0, u1);
        fprintf(f, "'/>\n<path stroke='#6d6552' stroke-width='0.008' d='");
        for (x = ceil(u0 / 0.5) * 0.5; x <= u1; x += 0.5) {
            gx_ground_point(meta->terrain, sn, cs, x, p);
            fprintf(f, "M%.3f,%.3fl%.3f,%.3f", p[0], p[1], 0.06 * sn, -0.06 * cs);
        }
        fprintf(f, "'/>\n");
    } else {
        fprintf(f, "<polygon fill='#d9d4c7' points='%.3f,%.3f %.3f,%.3f %.3f,%.3f %.3f,%.3f'/>\n", xmin,
                xmin * ci, xmax, xmax * ci, xmax, xmax * ci - 1.0, xmin, xmin * ci - 1.0);
        fprintf(f, "<line x1='%.3f' y1='%.3f' x2='%.3f' y2='%.3f' stroke='#6d6552' stroke-width='0.012'/>\n",
                xmin, xmin * ci, xmax, xmax * ci);
        fprintf(f, "<path stroke='#6d6552' stroke-width='0.008' d='");
        for (x = ceil(xmin / cs / 0.5) * 0.5; x * cs <= xmax; x += 0.5)
            fprintf(f, "M%.3f,%.3fl%.3f,%.3f", x * cs, x * sn, 0.06 * sn, -0.06 * cs);
        fprintf(f, "'/>\n");
    }

    /* the figure, far leg first; each shape's points animated frame by frame */
    for (i = 0; i < GX_NSHAPE; i++) {
        if (i == GX_PACK && !(meta->load > 0.0)) continue;
        fprintf(f, "<%s %s points='", tag[i], style[i]);
        gx_svg_value(f, tr, tf, i, 0);
        fprintf(f, "'>");
        if (animate) gx_svg_animate(f, tr, "points", i, 0, t0, o->fps, nf, dur);
        fprintf(f, "</%s>\n", tag[i]);
        if (i != GX_TRUNK) continue;
        fprintf(f, "<circle r='0.1' fill='#1f4e8c' cx='");
        gx_svg_value(f, tr, tf, GX_NSHAPE, 0);
        fprintf(f, "' cy='");
        gx_svg_value(f, tr, tf, GX_NSHAPE, 1);
        fprintf(f, "'>");
        if (animate) {
            gx_svg_animate(f, tr, "cx", GX_NSHAPE, 0, t0, o->fps, nf, dur);
            gx_svg_animate(f, tr, "cy", GX_NSHAPE, 1, t0, o->fps, nf, dur);
        }
        fprintf(f, "</circle>\n");
    }
    fprintf(f, "</g>\n</g>\n");

    /* captions and the clock */
    fprintf(f, "<text x='12' y='22' font-size='14' fill='#222'>%s, incline %.1f\302\260, load %.1f kg, "
               "%.2f m/s</text>\n", meta->source, meta->incline * GX_DEG, meta->load, vx / cs);
    fprintf(f, "<text x='12' y='40' font-size='11' fill='#555'>ground reaction forces: %.1f m per body "
               "weight (dark: right foot, light: left)</text>\n", GX_ARROW_PER_BW);
    gx_svg_clock(f, o, t0, tf, dur, animate);
    fprintf(f, "</svg>\n");
    return ferror(f) ? -1 : 0;
}

#endif /* GAIT_EXPORT_H */
