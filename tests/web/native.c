/*
 * native.c - the browser page's run of the default gait, natively.
 *
 * Drives examples/web/web.c exactly as the page's JavaScript does (preset
 * "level" as set up by the page, advanced in chunks of simulated time), then
 * evaluates the same gait with gait_eval. Prints "key value" lines that
 * tests/web/check_web.py compares with the page in Chromium:
 *   objective_hex   the objective's IEEE-754 bits, chunked step run
 *   eval_hex        the same from gait_eval (must be equal: exit 1 if not)
 *   objective, end_reason, heel_strikes, strides, pct_*,
 *   eval_ms, eval_cpu_ms  wall and CPU time of the gait_eval
 *   model_objective_hex, model_heel_strikes  the same run with the page's
 *                   model sliders moved (web_set_model 0.6, 0.8, 30: weaker
 *                   plantar- and dorsiflexors, the ankle's limit at 30 deg of
 *                   dorsiflexion); gait_eval_spec of that spec must give the
 *                   same bits (exit 1 if not) and they must differ from the
 *                   default's
 *   terrain_objective_hex, terrain_end_reason  the default gait on a 10 cm
 *                   step down at 5 m (web_terrain "step:-0.1@5"): gait_eval
 *                   on that terrain must give the same bits (exit 1 if not),
 *                   and it falls; a bad terrain form and an unsorted "x h"
 *                   text are refused with their reason (and line)
 *   cycle_points, cycle_skip, body_mass, gravity  the stride analysis's
 *                   constants as the page reads them from the shim
 *                   (web_cycle_points, ...): gaitcycle.h's GC_NPT,
 *                   GC_SKIP_STRIDES and model.md's body mass and gravity
 *                   (exit 1 if the shim's differ)
 *   rebound_*       a gait whose right heel lands again before the left one
 *                   lands (docs/runs/decline5.txt, a gait of model version 1,
 *                   at -10 deg under model.md's model, the level preset's:
 *                   it walks the 10 s and its right heel lands twice once;
 *                   read from the working directory, the project root under
 *                   make): the
 *                   page's strides, rebounds, stride time and length, toe-off
 *                   and mean cycles, from gaitcycle.h with the page's static
 *                   buffer (gc_init_buffer), must be those of gaitcycle.h's
 *                   growing buffer (gc_init, gc_simulate), which walk and
 *                   results use (exit 1 if not); a rebound must not split a
 *                   stride
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../../gait.h"
#include "../../examples/gaitcycle.h"

/* The shim's exports (examples/web/web.c; offsets as there). */
double *web_frame(void);
char *web_text(void);
int web_text_cap(void);
int web_setup(int preset, int text_len, double incline, double load, double target_speed,
              double duration, int integrator);
int web_advance(double dt);
const double *web_cycle(void);
double web_eval_default(void);
int web_preset_env(int i);
int web_set_model(double plantar, double dorsi, double dorsi_limit);
double web_model_default(int k);
int web_terrain(int text_len);
const char *web_terrain_why(void);
int web_terrain_line(void);
int web_cycle_points(void);
int web_cycle_skip(void);
double web_body_mass(void);
double web_gravity(void);

enum { F_END_REASON = 2, F_OBJ = 4, F_HS_R = 11, F_HS_L = 12, F_INCLINE = 19, F_LOAD,
       F_TARGET, F_DURATION, F_INTEGRATOR = 30 };
enum { C_STRIDES = 0, C_ALL_STRIDES, C_DISCARDED, C_TOE_OFF, C_STRIDE_T, C_STRIDE_L,
       C_REBOUNDS = 7, C_PCT = 8, C_DATA = 16 };

static unsigned long long bits(double x)
{
    unsigned long long u;
    memcpy(&u, &x, sizeof u);
    return u;
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

/* The page's stride analysis against gaitcycle.h's on a gait with rebounds:
 * the same strides, rebounds, toe-off, stride time and length, and mean
 * cycles (the same frames, so equal but for rounding). */
static int rebound_check(void)
{
    static const char path[] = "docs/runs/decline5.txt";
    const double incline = -10.0 * 3.14159265358979323846 / 180.0;
    const double *c;
    double p[GAIT_NPARAM], worst = 0.0;
    gait_env env;
    gait_result res;
    gc_recorder *rec;
    FILE *fp = fopen(path, "rb");
    char *text = web_text();
    size_t n;
    int st, ok, v, i, cap = web_text_cap();
    /* decline5 was found under model version 1 at -5 deg; under model.md's
       model (version 2, the level preset's, which no gait search changes)
       it falls at -5 deg and walks at -10 deg with a rebound */
    int base = gait_preset_index("level");
    gait_spec spec;
    if (base < 0 || gait_preset_spec(base, &spec) != GAIT_OK) {
        fprintf(stderr, "native: no preset level\n");
        return 1;
    }
    if (!fp) {
        fprintf(stderr, "native: cannot open %s (run from the project root)\n", path);
        return 1;
    }
    n = fread(text, 1, (size_t)cap, fp);
    st = ferror(fp) || n == (size_t)cap;
    fclose(fp);
    if (st) {
        fprintf(stderr, "native: cannot read %s whole into web_text()\n", path);
        return 1;
    }
    if (web_setup(base, (int)n, incline, 0.0, 1.5, 10.0, GAIT_ODE_DOPRI5) != GAIT_OK) {
        fprintf(stderr, "native: web_setup of %s\n", path);
        return 1;
    }
    while (!web_advance(0.5)) {}
    c = web_cycle();
    /* the same run as web_setup's: the base preset's environment and vector
       with these replaced, its model */
    gait_preset(base, p, &env);
    if (gait_params_parse(text, n, p, NULL) != GAIT_OK) {
        fprintf(stderr, "native: %s does not parse\n", path);
        return 1;
    }
    env.incline = incline;
    env.load = 0.0;
    env.target_speed = 1.5;
    env.duration = 10.0;
    env.integrator = GAIT_ODE_DOPRI5;
    rec = calloc(1, sizeof *rec);
    if (!rec) {
        fprintf(stderr, "native: out of memory\n");
        return 1;
    }
    gc_init(rec, incline);
    if (gc_simulate(p, &env, &spec, rec, &res, &st) != 0 || rec->out_of_memory) {
        fprintf(stderr, "native: gaitcycle.h's run of %s failed\n", path);
        free(rec->buf);
        free(rec);
        return 1;
    }
    for (v = 0; v < 6; v++) /* web.c's variables are gaitcycle.h's first six */
        for (i = 0; i < GC_NPT; i++) {
            double d = fabs(c[C_DATA + v * 4 * GC_NPT + i] - rec->cyc[v][i].mean);
            if (!(d <= worst)) worst = d;
        }
    printf("rebound_strides %d %d\nrebound_all_strides %d %d\nrebounds %d %d\n"
           "rebound_stride_t %.6f %.6f (SD %.6f)\nrebound_stride_l %.6f %.6f\n"
           "rebound_toe_off %.6f %.6f\nrebound_cycle_max_diff %.3g\n",
           (int)c[C_STRIDES], (int)rec->stride_time.n, (int)c[C_ALL_STRIDES], rec->strides,
           (int)c[C_REBOUNDS], rec->rebounds, c[C_STRIDE_T], rec->stride_time.mean,
           gc_stat_sd(&rec->stride_time), c[C_STRIDE_L], rec->stride_len.mean, c[C_TOE_OFF],
           rec->toe_off.n > 0 ? rec->toe_off.mean : -1.0, worst);
    ok = rec->rebounds > 0 && (int)c[C_REBOUNDS] == rec->rebounds &&
         (long)c[C_STRIDES] == rec->stride_time.n && (int)c[C_ALL_STRIDES] == rec->strides &&
         (int)c[C_DISCARDED] == rec->discarded && rec->toe_off.n > 0 &&
         fabs(c[C_STRIDE_T] - rec->stride_time.mean) < 1e-9 &&
         fabs(c[C_STRIDE_L] - rec->stride_len.mean) < 1e-9 &&
         fabs(c[C_TOE_OFF] - rec->toe_off.mean) < 1e-9 && worst < 1e-9;
    free(rec->buf);
    free(rec);
    if (!ok) fprintf(stderr, "native: the page's stride analysis differs from gaitcycle.h's\n");
    return ok ? 0 : 1;
}

int main(void)
{
    static const char *const var[6] = {"hip", "knee", "ankle", "mhip", "mknee", "mankle"};
    double *f = web_frame(), obj, eval_obj, t0, eval_ms, eval_cpu_ms;
    clock_t c0;
    const double *c;
    int st, v;

    web_preset_env(0);
    st = web_setup(0, 0, f[F_INCLINE], f[F_LOAD], f[F_TARGET], f[F_DURATION],
                   (int)f[F_INTEGRATOR]);
    if (st != GAIT_OK) {
        fprintf(stderr, "native: web_setup: %s\n", gait_status_string(st));
        return 1;
    }
    while (!web_advance(0.05)) {}
    obj = f[F_OBJ];
    c = web_cycle();
    printf("objective %.17g\nobjective_hex %016llx\n", obj, bits(obj));
    printf("end_reason %d\nheel_strikes %d %d\nstrides %d\n", (int)f[F_END_REASON],
           (int)f[F_HS_R], (int)f[F_HS_L], (int)c[C_STRIDES]);
    for (v = 0; v < 6; v++) printf("pct_%s %.0f\n", var[v], c[C_PCT + v]);

    t0 = now_ms();
    c0 = clock();
    eval_obj = web_eval_default();
    eval_cpu_ms = 1e3 * (double)(clock() - c0) / CLOCKS_PER_SEC;
    eval_ms = now_ms() - t0;
    printf("eval_hex %016llx\neval_ms %.0f\neval_cpu_ms %.0f\n", bits(eval_obj), eval_ms,
           eval_cpu_ms);
    if (bits(eval_obj) != bits(obj)) {
        fprintf(stderr, "native: the chunked run and gait_eval differ\n");
        return 1;
    }

    /* the constants the page reads from the shim: gaitcycle.h's, and the
       model's (model.md's body mass and gravity, the run set up above) */
    {
        gait_spec d;
        gait_spec_default(&d);
        printf("cycle_points %d\ncycle_skip %d\nbody_mass %.17g\ngravity %.17g\n", web_cycle_points(),
               web_cycle_skip(), web_body_mass(), web_gravity());
        if (web_cycle_points() != GC_NPT || web_cycle_skip() != GC_SKIP_STRIDES ||
            web_body_mass() != gc_body_mass(NULL) || web_gravity() != d.gravity) {
            fprintf(stderr, "native: the shim's stride analysis constants are not gaitcycle.h's\n");
            return 1;
        }
    }

    /* the model sliders: out of range refused, at their defaults the same
       bits (above), moved the run of gait_eval_spec with those edits */
    if (web_set_model(0.1, 1.0, 20.0) != GAIT_EINVAL || web_set_model(1.0, 1.0, 41.0) != GAIT_EINVAL ||
        web_model_default(0) != 1.0 || web_model_default(1) != 1.0 || web_model_default(2) != 20.0) {
        fprintf(stderr, "native: web_set_model's ranges or web_model_default\n");
        return 1;
    }
    web_preset_env(0);
    {
        double incline = f[F_INCLINE], load = f[F_LOAD], target = f[F_TARGET], duration = f[F_DURATION];
        int integrator = (int)f[F_INTEGRATOR];
        double p[GAIT_NPARAM], mobj;
        gait_env env;
        gait_spec spec;
        gait_result r;
        if (web_set_model(0.6, 0.8, 30.0) != GAIT_OK ||
            web_setup(0, 0, incline, load, target, duration, integrator) != GAIT_OK) {
            fprintf(stderr, "native: web_setup with a model\n");
            return 1;
        }
        while (!web_advance(0.05)) {}
        mobj = f[F_OBJ];
        printf("model_objective_hex %016llx\nmodel_heel_strikes %d %d\n", bits(mobj),
               (int)f[F_HS_R], (int)f[F_HS_L]);
        gait_preset(0, p, &env);
        gait_spec_default(&spec);
        spec.mtu[GAIT_M_SOL].fmax *= 0.6;
        spec.mtu[GAIT_M_GAS].fmax *= 0.6;
        spec.mtu[GAIT_M_TA].fmax *= 0.8;
        spec.limit_lo[2] = 90.0 - 30.0;
        gait_eval_spec(p, &env, &spec, &r);
        web_set_model(1.0, 1.0, 20.0);
        if (bits(r.objective) != bits(mobj) || bits(mobj) == bits(obj)) {
            fprintf(stderr, "native: the model run %016llx, gait_eval_spec %016llx, default %016llx\n",
                    bits(mobj), bits(r.objective), bits(obj));
            return 1;
        }
    }
    /* the terrain: a form, the run on it against gait_eval, errors */
    {
        static const char step[] = "step:-0.1@5", bad[] = "step:1", unsorted[] = "0 0\n1 0.01\n0.5 0\n";
        double p[GAIT_NPARAM], tobj;
        gait_env env;
        gait_result r;
        int ok;
        web_preset_env(0);
        memcpy(web_text(), step, sizeof step - 1);
        ok = web_terrain((int)sizeof step - 1) == GAIT_OK &&
             web_setup(0, 0, f[F_INCLINE], f[F_LOAD], f[F_TARGET], f[F_DURATION], (int)f[F_INTEGRATOR]) == GAIT_OK;
        while (ok && !web_advance(0.05)) {}
        tobj = f[F_OBJ];
        printf("terrain_objective_hex %016llx\nterrain_end_reason %d\n", bits(tobj), (int)f[F_END_REASON]);
        gait_preset(0, p, &env);
        gait_terrain_step(&env.terrain, -0.1, 5.0);
        gait_eval(p, &env, &r);
        memcpy(web_text(), bad, sizeof bad - 1);
        ok = ok && web_terrain((int)sizeof bad - 1) == GAIT_EPARSE && !strncmp(web_terrain_why(), "a step is", 9);
        memcpy(web_text(), unsorted, sizeof unsorted - 1);
        ok = ok && web_terrain((int)sizeof unsorted - 1) == GAIT_EPARSE && web_terrain_line() == 3;
        ok = ok && web_terrain(0) == GAIT_OK; /* back to flat */
        if (!ok || bits(r.objective) != bits(tobj) || r.end_reason != GAIT_END_FALL) {
            fprintf(stderr, "native: the terrain run %016llx, gait_eval %016llx (end %d), or its errors\n",
                    bits(tobj), bits(r.objective), r.end_reason);
            return 1;
        }
    }
    return rebound_check();
}
