/*
 * web.c - the WebAssembly face of gait for the browser page (examples/web/).
 *
 * A thin shim over the step API: set a run up (preset or pasted parameter
 * file, incline, load, target speed, duration, integrator, the terrain
 * (web_terrain: a --terrain form or "x h" lines, docs/terrain.md), and the
 * model's sliders: a gait_spec built from gait_spec_default with a few edits, run by
 * gait_sim_init_spec), advance it by a
 * chunk of simulated time, and read one flat array of doubles (the "frame")
 * with what the page draws and prints. While it advances it feeds a frame
 * after every accepted step to examples/gaitcycle.h's recorder, the stride
 * analysis of walk and results (right heel strike to the next with a left
 * heel strike between, a rebound ending no stride, the first GC_SKIP_STRIDES
 * strides skipped, GC_NPT points, mean and SD across strides), with a static
 * buffer for the open stride (gc_init_buffer; GC_NO_MALLOC: nothing
 * allocated). web_cycle() gives the right leg's joint angles and moments.
 *
 * Unlike the library this file keeps its state in static storage: one page,
 * one run. It uses no libc beyond what the library does (whose snprintf
 * links wasi-libc's stdio: the module imports fd_close, fd_seek and fd_write
 * but never calls them; the page stubs any import).
 * It also compiles natively (tests/web/native.c drives it the page's way), so
 * the numbers of both builds can be compared.
 *
 * Exported functions are named web_*; JavaScript reads the arrays through
 * the pointers web_frame() and web_cycle() and writes pasted text
 * into web_text(). Offsets are the enums below (mirrored in gait.js); the
 * analysis's constants it reads from web_cycle_points(), web_cycle_skip(),
 * web_body_mass() and web_gravity().
 */
#include <math.h>
#include <string.h>

#include "../../gait.h"
#include "../data/bovi2011_medium.h"
#define GC_NO_MALLOC
#include "../gaitcycle.h"

#if defined(__wasm__)
#define WEB_EXPORT(name) __attribute__((export_name(#name)))
#else
#define WEB_EXPORT(name)
#endif

#define NPT GC_NPT              /* points per resampled stride */
#define MAX_SAMPLES 65536       /* frames buffered per stride (~11 s of steps) */
#define TEXT_CAP 65536          /* bytes of a pasted parameter file */

/* Backpack position in the trunk frame (src/model.c, model.md sec. 3); used
 * only to draw the load. */
static const double load_local[2] = {-0.10, 0.35};

/* ------------------------------------------------------------ the frame */

/* Drawn points, in this order, x then y (world, m). */
enum {
    PT_HEAD = 0, PT_HIP, PT_KNEE_R, PT_ANKLE_R, PT_HEEL_R, PT_BALL_R,
    PT_KNEE_L, PT_ANKLE_L, PT_HEEL_L, PT_BALL_L, PT_LOAD, NPT_DRAW
};

/* Offsets into web_frame(). Objective terms and counts are the run's so far
 * (gait_sim_result), final once done. */
enum {
    F_T = 0, F_DONE, F_END_REASON, F_END_STATUS,
    F_OBJ, F_JFAIL, F_JVEL, F_JHEAD, F_JEFFORT,
    F_SPEED, F_DIST, F_HS_R, F_HS_L, F_MET_MEAN, F_MET_NOW,
    F_TFALL, F_STEPS, F_REJECTED, F_EVALS,
    F_INCLINE, F_LOAD, F_TARGET, F_DURATION, F_COM_X, F_COM_Y, F_COM_VX,
    F_TOUCH_R, F_TOUCH_L, F_MODE_R, F_MODE_L, F_INTEGRATOR,
    F_GRF = 32,                 /* per foot: forward, normal (N), point x, y */
    F_PTS = F_GRF + 8,          /* NPT_DRAW points, x and y */
    F_Q = F_PTS + 2 * NPT_DRAW, /* GAIT_NQ coordinates */
    F_MOMENT = F_Q + GAIT_NQ,   /* 6 joint moments, N m */
    F_SIZE = F_MOMENT + 6
};

/* ------------------------------------------------------- the gait cycle */

/* The variables of web_cycle(): gaitcycle.h's first six, the right hip,
 * knee and ankle angle (deg) and moment (N m/kg). */
#define NVAR 6

/* web_cycle() layout: a header, then per variable NPT means, NPT SDs, NPT
 * experimental means (ankle +20 deg), NPT experimental SDs. */
enum {
    C_STRIDES = 0, C_ALL_STRIDES, C_DISCARDED, C_TOE_OFF, C_STRIDE_T, C_STRIDE_L,
    C_EXP_TOE_OFF,              /* % of the cycle, Bovi 2011 */
    C_REBOUNDS,                 /* right heel strikes that ended no stride */
    C_PCT = 8,                  /* NVAR: % of points within experiment +/- 1 SD */
    C_DATA = 16,
    C_SIZE = C_DATA + NVAR * 4 * NPT
};

static gait_sim sim;
static gc_recorder rec;
static gc_sample rec_buf[MAX_SAMPLES]; /* the open stride (gc_init_buffer) */
static double frame_out[F_SIZE];
static double cycle_out[C_SIZE];
static double params[GAIT_NPARAM];
static char text_in[TEXT_CAP];
static int parse_line;
static const char *parse_why;   /* gait_params_parse_why's reason (static text) */
static const char *env_field;   /* gait_env_invalid's field and range of a refused run */
static const char *env_range;
static const char *model_field; /* gait_spec_invalid's field and range of a refused model */
static const char *model_range;

/* The model's sliders (web_set_model), applied to gait_spec_default by
 * web_setup. At their defaults the edits change no bit: a scale of exactly 1
 * and 90 - 20 = 70 deg, model.md's ankle bound. */
enum { MS_PLANTAR = 0, MS_DORSI, MS_DORSI_LIMIT, MS_COUNT };
static const double model_lo[MS_COUNT] = {0.2, 0.2, 10.0};
static const double model_hi[MS_COUNT] = {1.0, 1.0, 40.0};
static double model_set[MS_COUNT] = {1.0, 1.0, 20.0};
static gait_spec spec;
static int have_spec;           /* spec is the model of a web_setup */

static double exp_mean(int v, int i)
{
    double m = bovi2011_medium[i][2 * v];
    return v == BOVI_ANKLE_DORSI_DEG ? m + BOVI_ANKLE_OFFSET_DEG : m;
}

/* ------------------------------------------------------------ the frame */

static void put_point(int k, const double p[2])
{
    frame_out[F_PTS + 2 * k] = p[0];
    frame_out[F_PTS + 2 * k + 1] = p[1];
}

static void fill_frame(const gait_frame *f)
{
    static const int lib_pt[PT_LOAD] = {
        GAIT_PT_HEAD, GAIT_PT_HIP, GAIT_PT_KNEE_R, GAIT_PT_ANKLE_R, GAIT_PT_HEEL_R,
        GAIT_PT_BALL_R, GAIT_PT_KNEE_L, GAIT_PT_ANKLE_L, GAIT_PT_HEEL_L, GAIT_PT_BALL_L};
    const gait_model *m = &sim.model;
    gait_result r;
    double force[GAIT_NSPHERE][2], point[GAIT_NSPHERE][2], p[2];
    int k, L;

    gait_sim_result(&sim, &r);
    frame_out[F_T] = f->t;
    frame_out[F_DONE] = gait_sim_done(&sim);
    frame_out[F_END_REASON] = r.end_reason;
    frame_out[F_END_STATUS] = r.end_status;
    frame_out[F_OBJ] = r.objective;
    frame_out[F_JFAIL] = r.j_fail;
    frame_out[F_JVEL] = r.j_vel;
    frame_out[F_JHEAD] = r.j_head;
    frame_out[F_JEFFORT] = r.j_effort;
    frame_out[F_SPEED] = r.speed;
    frame_out[F_DIST] = r.distance;
    frame_out[F_HS_R] = r.heel_strikes_leg[0];
    frame_out[F_HS_L] = r.heel_strikes_leg[1];
    frame_out[F_MET_MEAN] = r.metabolic;
    frame_out[F_MET_NOW] = f->metabolic;
    frame_out[F_TFALL] = r.t_fall;
    frame_out[F_STEPS] = (double)r.steps;
    frame_out[F_REJECTED] = (double)r.rejected;
    frame_out[F_EVALS] = (double)r.evals;
    frame_out[F_INCLINE] = sim.env.incline;
    frame_out[F_LOAD] = sim.env.load;
    frame_out[F_TARGET] = sim.env.target_speed;
    frame_out[F_DURATION] = sim.env.duration;
    frame_out[F_INTEGRATOR] = (double)sim.env.integrator;
    frame_out[F_COM_X] = f->com[0];
    frame_out[F_COM_Y] = f->com[1];
    frame_out[F_COM_VX] = f->com_vel[0];
    for (L = 0; L < 2; L++) {
        frame_out[F_TOUCH_R + L] = f->touch[L];
        frame_out[F_MODE_R + L] = f->mode[L];
    }

    /* GRF per foot, drawn from the force-weighted mean of its contact points
     * (on the run's terrain) */
    gait_contact_terrain(m, &sim.env.terrain, f->q, f->qd, force, point, NULL);
    for (L = 0; L < 2; L++) {
        double w0 = force[2 * L][1], w1 = force[2 * L + 1][1], w = w0 + w1;
        double *g = frame_out + F_GRF + 4 * L;
        g[0] = f->grf[L][0];
        g[1] = f->grf[L][1];
        g[2] = w > 0.0 ? (w0 * point[2 * L][0] + w1 * point[2 * L + 1][0]) / w : 0.0;
        g[3] = w > 0.0 ? (w0 * point[2 * L][1] + w1 * point[2 * L + 1][1]) / w : 0.0;
    }
    for (k = 0; k < PT_LOAD; k++) {
        gait_point(m, f->q, NULL, lib_pt[k], p, NULL);
        put_point(k, p);
    }
    gait_body_point(m, f->q, NULL, GAIT_BODY_TRUNK, load_local, p, NULL);
    put_point(PT_LOAD, p);
    memcpy(frame_out + F_Q, f->q, sizeof f->q);
    memcpy(frame_out + F_MOMENT, f->moment, sizeof f->moment);
}

/* ------------------------------------------------------------- terrain */

static gait_terrain terrain_next; /* the terrain of the next web_setup */
static const char *terrain_why;
static int terrain_line;

/* 1 if [s, s + n) starts with the word w. */
static int starts(const char *s, int n, const char *w)
{
    int k = (int)strlen(w);
    return n >= k && !memcmp(s, w, (size_t)k);
}

/* The terrain of the next web_setup from text_len bytes of web_text(): a
 * --terrain form (flat, step:H@X, rough:A:L:SEED[:X0]) or "x h" lines (what
 * a file holds); empty = flat. Returns GAIT_OK, or GAIT_EPARSE with the
 * reason in web_terrain_why() and, for lines, the line in
 * web_terrain_line(); on error the next terrain is left as it was. */
WEB_EXPORT(web_terrain) int web_terrain(int text_len)
{
    char form[256];
    int n = text_len;
    terrain_why = NULL;
    terrain_line = 0;
    if (n < 0 || n > TEXT_CAP) return GAIT_EINVAL;
    while (n > 0 && (text_in[n - 1] == '\n' || text_in[n - 1] == ' ' || text_in[n - 1] == '\r')) n--;
    if (n == 0) {
        memset(&terrain_next, 0, sizeof terrain_next);
        return GAIT_OK;
    }
    if (starts(text_in, n, "flat") || starts(text_in, n, "step:") || starts(text_in, n, "rough:")) {
        if (n >= (int)sizeof form) {
            terrain_why = "a terrain form is one short line";
            return GAIT_EPARSE;
        }
        memcpy(form, text_in, (size_t)n);
        form[n] = '\0';
        return gait_terrain_set(&terrain_next, form, &terrain_why);
    }
    return gait_terrain_parse(text_in, (size_t)n, &terrain_next, &terrain_line, &terrain_why);
}
WEB_EXPORT(web_terrain_why) const char *web_terrain_why(void) { return terrain_why ? terrain_why : ""; }
WEB_EXPORT(web_terrain_line) int web_terrain_line(void) { return terrain_line; }
/* The ground's height (m) at u m along the incline under the run set up. */
WEB_EXPORT(web_ground) double web_ground(double u) { return gait_terrain_height(&sim.env.terrain, u, NULL); }
/* 1 if the run set up is on a terrain (not the plane). */
WEB_EXPORT(web_has_terrain) int web_has_terrain(void) { return sim.env.terrain.kind != GAIT_TERRAIN_FLAT; }

/* ------------------------------------------------------------- exports */

WEB_EXPORT(web_frame) double *web_frame(void) { return frame_out; }
WEB_EXPORT(web_frame_size) int web_frame_size(void) { return F_SIZE; }
WEB_EXPORT(web_text) char *web_text(void) { return text_in; }
WEB_EXPORT(web_text_cap) int web_text_cap(void) { return TEXT_CAP; }
WEB_EXPORT(web_parse_line) int web_parse_line(void) { return parse_line; }
/* Why web_setup refused the parameter text (gait_params_parse_why), "" if it
 * did not. */
WEB_EXPORT(web_parse_why) const char *web_parse_why(void) { return parse_why ? parse_why : ""; }
/* The first invalid field of a refused environment and its range
 * (gait_env_invalid), "" if none. */
WEB_EXPORT(web_env_field) const char *web_env_field(void) { return env_field ? env_field : ""; }
WEB_EXPORT(web_env_range) const char *web_env_range(void) { return env_range ? env_range : ""; }
/* The first invalid field of a refused model and its range
 * (gait_spec_invalid), "" if none. */
WEB_EXPORT(web_model_field) const char *web_model_field(void)
{
    return model_field ? model_field : "";
}
WEB_EXPORT(web_model_range) const char *web_model_range(void)
{
    return model_range ? model_range : "";
}
WEB_EXPORT(web_version) const char *web_version(void) { return gait_version(); }
/* The stride analysis's constants (gaitcycle.h), for the page's labels:
 * points per cycle, strides skipped at the start. */
WEB_EXPORT(web_cycle_points) int web_cycle_points(void) { return GC_NPT; }
WEB_EXPORT(web_cycle_skip) int web_cycle_skip(void) { return GC_SKIP_STRIDES; }
/* The body mass (kg, without the load) and gravity (m/s^2) of the model of
 * the last web_setup (model.md's before any), by which web_cycle()'s moments
 * are per kg. */
WEB_EXPORT(web_body_mass) double web_body_mass(void) { return gc_body_mass(have_spec ? &spec : NULL); }
WEB_EXPORT(web_gravity) double web_gravity(void)
{
    gait_spec d;
    if (have_spec) return spec.gravity;
    gait_spec_default(&d);
    return d.gravity;
}
WEB_EXPORT(web_status_string) const char *web_status_string(int st)
{
    return gait_status_string(st);
}
WEB_EXPORT(web_preset_count) int web_preset_count(void) { return gait_preset_count(); }
WEB_EXPORT(web_preset_name) const char *web_preset_name(int i) { return gait_preset_name(i); }
WEB_EXPORT(web_preset_description) const char *web_preset_description(int i)
{
    return gait_preset_description(i);
}

/* Puts preset i's environment into web_frame(), for the page's inputs:
 * incline (rad), load, target speed, duration, integrator; GAIT_EINVAL for i
 * out of range. */
WEB_EXPORT(web_preset_env) int web_preset_env(int i)
{
    gait_env env;
    if (gait_preset(i, NULL, &env) != GAIT_OK) return GAIT_EINVAL;
    frame_out[F_INCLINE] = env.incline;
    frame_out[F_LOAD] = env.load;
    frame_out[F_TARGET] = env.target_speed;
    frame_out[F_DURATION] = env.duration;
    frame_out[F_INTEGRATOR] = (double)env.integrator;
    return GAIT_OK;
}

/* Slider k's value in model.md's model (k = 0 plantarflexor strength, 1
 * dorsiflexor strength, as fractions of F_max; 2 the ankle's dorsiflexion
 * limit, deg: 90 - gait_spec_default's limit_lo.ankle), and its allowed
 * range (lo, hi); NaN for k out of range. */
WEB_EXPORT(web_model_default) double web_model_default(int k)
{
    gait_spec d;
    if (k < 0 || k >= MS_COUNT) return NAN;
    if (k != MS_DORSI_LIMIT) return 1.0;
    gait_spec_default(&d);
    return 90.0 - d.limit_lo[2];
}
WEB_EXPORT(web_model_lo) double web_model_lo(int k)
{
    return k >= 0 && k < MS_COUNT ? model_lo[k] : NAN;
}
WEB_EXPORT(web_model_hi) double web_model_hi(int k)
{
    return k >= 0 && k < MS_COUNT ? model_hi[k] : NAN;
}

/* The model of the next web_setup: gait_spec_default with
 *   plantar       the F_max of SOL and GAS scaled by it (0.2 to 1),
 *   dorsi         the F_max of TA scaled by it (0.2 to 1),
 *   dorsi_limit   the ankle's soft dorsiflexion limit in deg (10 to 40):
 *                 limit_lo.ankle, an interior angle, = 90 - dorsi_limit.
 * Returns GAIT_OK, or GAIT_EINVAL (nothing changed) for a value outside its
 * range or not a number. */
WEB_EXPORT(web_set_model) int web_set_model(double plantar, double dorsi, double dorsi_limit)
{
    const double v[MS_COUNT] = {plantar, dorsi, dorsi_limit};
    int k;
    for (k = 0; k < MS_COUNT; k++)
        if (!(v[k] >= model_lo[k] && v[k] <= model_hi[k])) return GAIT_EINVAL;
    for (k = 0; k < MS_COUNT; k++) model_set[k] = v[k];
    return GAIT_OK;
}

/* Sets a run up: preset i's design vector, then text_len bytes of web_text()
 * parsed over it (0 = none), in preset i's environment with incline (rad),
 * load (kg), target speed (m/s), duration (s) and integrator (GAIT_ODE_DOPRI5
 * or GAIT_ODE_RKC) replaced, on the terrain of the last web_terrain. Returns GAIT_OK, GAIT_EPARSE (line in
 * web_parse_line(), the reason in web_parse_why()) or GAIT_EINVAL (an invalid
 * environment names its field in web_env_field(), with web_env_range(); an
 * invalid model in web_model_field(), with web_model_range()), with the model
 * of web_set_model (gait_sim_init_spec); on error no run is set up (web_advance
 * then reports done). */
WEB_EXPORT(web_setup) int web_setup(int preset, int text_len, double incline, double load,
                                    double target_speed, double duration, int integrator)
{
    gait_env env;
    gait_frame f;
    int st;
    memset(&rec, 0, sizeof rec);
    gc_init_buffer(&rec, incline, rec_buf, MAX_SAMPLES);
    memset(cycle_out, 0, sizeof cycle_out);
    parse_line = 0;
    parse_why = env_field = env_range = model_field = model_range = NULL;
    gait_sim_init(&sim, NULL, NULL); /* a finished state until set up */
    if (gait_preset(preset, params, &env) != GAIT_OK) return GAIT_EINVAL;
    if (text_len < 0 || text_len > TEXT_CAP) return GAIT_EINVAL;
    if (text_len > 0) {
        st = gait_params_parse_why(text_in, (size_t)text_len, params, &parse_line, &parse_why);
        if (st != GAIT_OK) return st;
    }
    env.incline = incline;
    env.load = load;
    env.target_speed = target_speed;
    env.duration = duration;
    env.integrator = integrator;
    env.terrain = terrain_next;
    env_field = gait_env_invalid(&env, &env_range);
    gait_preset_spec(preset, &spec); /* model.md's, or the deficit preset's */
    have_spec = 1;
    spec.mtu[GAIT_M_SOL].fmax *= model_set[MS_PLANTAR];
    spec.mtu[GAIT_M_GAS].fmax *= model_set[MS_PLANTAR];
    spec.mtu[GAIT_M_TA].fmax *= model_set[MS_DORSI];
    spec.limit_lo[2] = 90.0 - model_set[MS_DORSI_LIMIT];
    if (!env_field) model_field = gait_spec_invalid(&spec, &model_range);
    st = gait_sim_init_spec(&sim, params, &env, &spec);
    if (st != GAIT_OK) return st;
    gait_sim_frame(&sim, &f);
    gc_begin(&rec, &sim, &f);
    fill_frame(&f);
    return GAIT_OK;
}

/* Advances the run by dt (s) of simulated time or to its end, recording the
 * gait cycle, and refreshes web_frame(). Returns 1 once the run has ended. */
WEB_EXPORT(web_advance) int web_advance(double dt)
{
    gait_frame f;
    double t_stop = gait_sim_time(&sim) + dt, t_last = gait_sim_time(&sim);
    int st = gait_sim_done(&sim) ? GAIT_EDONE : GAIT_OK;
    while (st == GAIT_OK && gait_sim_time(&sim) < t_stop) {
        st = gait_sim_step(&sim);
        if (gait_sim_time(&sim) > t_last) {
            gait_sim_frame(&sim, &f);
            gc_add(&rec, &f);
            t_last = f.t;
        }
    }
    gait_sim_frame(&sim, &f);
    fill_frame(&f);
    return gait_sim_done(&sim);
}

/* Fills web_cycle() from the strides analysed so far and returns it. */
WEB_EXPORT(web_cycle) const double *web_cycle(void)
{
    int v, i;
    cycle_out[C_STRIDES] = (double)rec.stride_time.n;
    cycle_out[C_ALL_STRIDES] = rec.strides;
    cycle_out[C_DISCARDED] = rec.discarded;
    cycle_out[C_TOE_OFF] = rec.toe_off.n > 0 ? rec.toe_off.mean : -1.0;
    cycle_out[C_STRIDE_T] = rec.stride_time.mean;
    cycle_out[C_STRIDE_L] = rec.stride_len.mean;
    cycle_out[C_EXP_TOE_OFF] = BOVI_FOOT_OFF_PCT_MEAN;
    cycle_out[C_REBOUNDS] = rec.rebounds;
    for (v = 0; v < NVAR; v++) {
        double *d = cycle_out + C_DATA + v * 4 * NPT;
        int in = 0;
        for (i = 0; i < NPT; i++) {
            d[i] = rec.cyc[v][i].mean;
            d[NPT + i] = gc_stat_sd(&rec.cyc[v][i]);
            d[2 * NPT + i] = exp_mean(v, i);
            d[3 * NPT + i] = bovi2011_medium[i][2 * v + 1];
            if (fabs(d[i] - d[2 * NPT + i]) <= d[3 * NPT + i]) in++;
        }
        cycle_out[C_PCT + v] = rec.stride_time.n > 0 ? 100.0 * in / NPT : -1.0;
    }
    return cycle_out;
}

/* One whole evaluation of the default gait (gait_eval), for timing and the
 * objective's bits; the run set up by web_setup is left alone. */
WEB_EXPORT(web_eval_default) double web_eval_default(void)
{
    double p[GAIT_NPARAM];
    gait_result r;
    gait_params_default(p);
    gait_eval(p, NULL, &r);
    return r.objective;
}
