/* test_hostile.c - the library under hostile input (docs/hardening.md): it
 * must never crash, hang, write outside its outputs, return NaN or break a
 * budget, whatever it is given.
 *   - status codes: every one the library can return is provoked, and each
 *     has its own description naming the cause;
 *   - NULL pointers wherever gait.h allows them, and out-of-range indices;
 *   - the model and the integrator on bad options, failing and non-finite
 *     callbacks, and their budgets;
 *   - a deterministic sweep of gait_eval over thousands of parameter vectors
 *     (inside, at the edges of and far outside the search ranges, all-zero,
 *     with NaN/Inf) and extreme or invalid environments, with canaries around
 *     every buffer and the inputs compared byte for byte afterwards;
 *   - the step-level API on hostile input, with canaries;
 *   - gait_params_parse / gait_params_format / gait_env_set on hostile text;
 *   - determinism: same bits twice, from 2 and 4 threads, after other runs;
 *   - a replay of the fuzz regression inputs and seed corpus (tests/fuzz/).
 * The checks shared with the fuzz targets live in tests/fuzz/check_*.h.
 * Figures are printed as "info:" lines. */
#define _POSIX_C_SOURCE 200112L
#include <dirent.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "../gait.h"
#include "harness.h"
#include "fuzz/check_eval.h"
#include "fuzz/check_parse.h"
#include "fuzz/check_spec.h"
#include "fuzz/check_terrain.h"

/* Size of the gait_eval sweep (random part) and of the step-level sweep. */
#define SWEEP_RUNS 12000
#define SIM_RUNS 600
#define CANARY 48
/* At most this many examples of one failure are printed. */
#define MAX_EXAMPLES 3

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* ------------------------------------------------------------ helpers */

/* splitmix64 (Steele, Lea & Flood 2014): small, fixed seed, no state but r. */
typedef struct rng {
    uint64_t s;
} rng;

static uint64_t rng_next(rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double rng_u(rng *r) { return (double)(rng_next(r) >> 11) * (1.0 / 9007199254740992.0); }
static int rng_int(rng *r, int n) { return (int)(rng_next(r) % (uint64_t)n); }
static double rng_logu(rng *r, double a, double b) { return a * pow(b / a, rng_u(r)); }

static int is_finite(double x) { return x - x == 0.0; }

static double bits_double(uint64_t b)
{
    double x;
    memcpy(&x, &b, sizeof x);
    return x;
}

static void canary_fill(unsigned char *c, int salt)
{
    int i;
    for (i = 0; i < CANARY; i++) c[i] = (unsigned char)(0xa5 ^ (i * 29 + salt));
}

static int canary_ok(const unsigned char *c, int salt)
{
    int i;
    for (i = 0; i < CANARY; i++)
        if (c[i] != (unsigned char)(0xa5 ^ (i * 29 + salt))) return 0;
    return 1;
}

/* Which status codes some test has seen (index -status). */
static int seen_status[9];

static void saw(int st)
{
    if (st <= 0 && st > -9) seen_status[-st] = 1;
}

/* Failures of one kind, counted, with the first few examples printed. */
typedef struct failure_log {
    const char *what[32];
    long count[32];
    int n;
} failure_log;

/* Returns 1 if this is among the first MAX_EXAMPLES of `what` (print it). */
static int failure_add(failure_log *f, const char *what)
{
    int i;
    for (i = 0; i < f->n; i++)
        if (f->what[i] == what || strcmp(f->what[i], what) == 0) break;
    if (i == f->n) {
        if (f->n == 32) return 0;
        f->what[f->n] = what;
        f->count[f->n++] = 0;
    }
    return ++f->count[i] <= MAX_EXAMPLES;
}

static long failure_total(const failure_log *f)
{
    long t = 0;
    int i;
    for (i = 0; i < f->n; i++) t += f->count[i];
    return t;
}

static void failure_report(const failure_log *f, const char *where)
{
    int i;
    for (i = 0; i < f->n; i++)
        printf("FAIL %s: %ld x %s\n", where, f->count[i], f->what[i]);
}

/* Prints a reproducer: the env and the parameters that differ from the guess. */
static void print_case(const char *tag, long run, const double *p, const gait_env *e)
{
    int i, n;
    printf("  %s run %ld: env incline %.17g load %.17g duration %.17g target_speed %.17g "
           "rtol %.17g atol %.17g h_init %.17g h_min %.17g h_max %.17g max_steps %ld "
           "max_evals %ld\n   params (guess except):",
           tag, run, e->incline, e->load, e->duration, e->target_speed, e->rtol, e->atol,
           e->h_init, e->h_min, e->h_max, e->max_steps, e->max_evals);
    for (i = 0, n = 0; i < GAIT_NPARAM; i++)
        if (memcmp(&p[i], &(double){gait_param_guess(i)}, sizeof(double)) != 0 && n++ < 12)
            printf(" %s=%.17g", gait_param_name(i), p[i]);
    printf(n > 12 ? " ... (%d differ)\n" : "\n", n);
}

/* ------------------------------------------------------- status codes */

static void test_status_strings(void)
{
    static const struct {
        int code;
        const char *cause; /* a word the description must contain */
    } codes[] = {
        {GAIT_OK, "ok"},
        {GAIT_EINVAL, "invalid"},
        {GAIT_EMAXSTEPS, "steps"},
        {GAIT_EMAXEVALS, "derivative calls"},
        {GAIT_EHMIN, "minimum"},
        {GAIT_ENONFINITE, "finite"},
        {GAIT_EDONE, "finished"},
        {GAIT_EPARSE, "parse"},
        {GAIT_ETIME, "time"},
    };
    const int n = (int)(sizeof codes / sizeof codes[0]);
    const char *unknown = gait_status_string(INT_MIN);
    int i, j;
    CHECK(unknown != NULL && strcmp(unknown, gait_status_string(INT_MAX)) == 0);
    CHECK(strcmp(unknown, gait_status_string(1)) == 0);
    CHECK(strcmp(unknown, gait_status_string(-9)) == 0);
    for (i = 0; i < n; i++) {
        const char *s = gait_status_string(codes[i].code);
        CHECK(s != NULL && strlen(s) > 1 && strcmp(s, unknown) != 0);
        if (!s) continue;
        if (!strstr(s, codes[i].cause))
            printf("FAIL status %d: \"%s\" does not mention \"%s\"\n", codes[i].code, s,
                   codes[i].cause);
        CHECK(strstr(s, codes[i].cause) != NULL);
        for (j = 0; j < i; j++) CHECK(strcmp(s, gait_status_string(codes[j].code)) != 0);
    }
}

/* ------------------------------------------------------ NULL pointers */

static void test_null_pointers(void)
{
    double p[GAIT_NPARAM], q[GAIT_NQ] = {0}, qd[GAIT_NQ] = {0}, qdd[GAIT_NQ], pos[2], vel[2];
    double force[GAIT_NSPHERE][2], ke, pe;
    gait_model m;
    gait_env env;
    gait_result r;
    gait_ode_options opt;
    gait_ode ode;
    char buf[8];
    int line = 7, i;

    /* everything gait.h documents as "NULL = ..." or "may be NULL" */
    CHECK(gait_model_init(NULL, 0.0, 0.0) == GAIT_EINVAL);
    CHECK(gait_model_init(&m, 0.0, 0.0) == GAIT_OK);
    q[GAIT_Q_Y] = 1.0;
    gait_forward_dynamics(&m, q, qd, NULL, NULL, 1, qdd);
    for (i = 0; i < GAIT_NQ; i++) CHECK(is_finite(qdd[i]));
    gait_point(&m, q, qd, GAIT_PT_HEAD, NULL, NULL);
    gait_point(&m, q, qd, GAIT_PT_HEAD, pos, NULL);
    gait_point(&m, q, qd, GAIT_PT_HEAD, NULL, vel);
    gait_point(&m, q, NULL, GAIT_PT_HEAD, pos, vel);
    CHECK(is_finite(pos[0]) && vel[0] == 0.0 && vel[1] == 0.0);
    gait_body_point(&m, q, NULL, GAIT_BODY_FOOT_L, m.point_local[GAIT_PT_BALL_L], pos, vel);
    CHECK(is_finite(pos[1]) && vel[0] == 0.0);
    gait_com(&m, q, qd, NULL, NULL);
    gait_com(&m, q, qd, pos, NULL);
    gait_com(&m, q, qd, NULL, vel);
    gait_com(&m, q, NULL, pos, vel);
    CHECK(is_finite(pos[0]) && vel[0] == 0.0);
    gait_energy(&m, q, qd, &ke, &pe);
    CHECK(is_finite(ke) && is_finite(pe));
    CHECK(gait_contact(&m, q, qd, force, NULL) >= 0);

    gait_ode_options_default(&opt);
    CHECK(gait_ode_init(NULL, &opt, 1, 0.0, q, NULL, NULL) == GAIT_EINVAL);
    CHECK(gait_ode_init(&ode, NULL, 1, 0.0, q, NULL, NULL) == GAIT_EINVAL);
    CHECK(gait_ode_step(NULL, NULL, NULL, 1.0) == GAIT_EINVAL);

    gait_params_guess(p);
    CHECK(gait_params_parse("G_SOL 1", 7, p, NULL) == GAIT_OK && p[16] == 1.0);
    CHECK(gait_params_format(p, NULL, 0) > 0);

    CHECK(gait_env_check(NULL) == GAIT_EINVAL);
    gait_env_default(&env);
    CHECK(gait_env_set(NULL, "load", "1") == GAIT_EINVAL);
    CHECK(gait_env_set(&env, NULL, "1") == GAIT_EINVAL);
    CHECK(gait_env_set(&env, "load", NULL) == GAIT_EINVAL);

    CHECK(gait_sim_init(NULL, p, NULL) == GAIT_EINVAL);
    CHECK(gait_eval(p, &env, NULL) == GAIT_EINVAL);
    memset(&r, 0x33, sizeof r);
    CHECK(gait_eval(NULL, &env, &r) == GAIT_EINVAL);
    CHECK(r.objective == GAIT_OBJECTIVE_INVALID);
    saw(GAIT_EINVAL);

    /* not promised by gait.h, but defended by the code today: NULL where a
     * careless caller may pass it (docs/hardening.md suggests documenting
     * these); a change that crashes here should be deliberate */
    gait_ode_options_default(NULL);
    CHECK(gait_ode_dense(NULL, 0.0, pos) == GAIT_EINVAL);
    memset(&ode, 0, sizeof ode);
    CHECK(gait_ode_dense(&ode, 0.0, NULL) == GAIT_EINVAL);
    CHECK(gait_param_index(NULL) == -1);
    gait_params_guess(NULL);
    gait_params_default(NULL);
    CHECK(gait_params_parse(NULL, 5, p, &line) != GAIT_OK);
    CHECK(gait_params_parse("G_SOL 1", 7, NULL, &line) != GAIT_OK);
    CHECK(gait_params_format(NULL, buf, sizeof buf) == 0 && buf[0] == '\0');
    CHECK(gait_params_format(p, NULL, 100) == gait_params_format(p, NULL, 0));
    gait_env_default(NULL);
    CHECK(gait_sim_step(NULL) == GAIT_EINVAL);
    CHECK(gait_sim_run(NULL) == GAIT_EINVAL);
    CHECK(gait_sim_time(NULL) == 0.0);
    CHECK(gait_sim_done(NULL) != 0);
    gait_sim_frame(NULL, NULL);
    gait_sim_result(NULL, NULL);
    memset(&r, 0x33, sizeof r);
    gait_sim_result(NULL, &r);
    CHECK(is_finite(r.objective));
    gait_energy(&m, q, qd, NULL, NULL);
    CHECK(gait_eval(NULL, NULL, NULL) == GAIT_EINVAL);
}

/* Parameter-table accessors at every kind of bad index. */
static void test_param_table_edges(void)
{
    static const int bad[] = {-1, GAIT_NPARAM, GAIT_NPARAM + 1, INT_MIN, INT_MAX, -GAIT_NPARAM};
    int i;
    CHECK(gait_param_count() == GAIT_NPARAM);
    for (i = 0; i < (int)(sizeof bad / sizeof bad[0]); i++) {
        CHECK(gait_param_name(bad[i]) == NULL);
        CHECK(gait_param_unit(bad[i]) == NULL);
        CHECK(gait_param_guess(bad[i]) == 0.0);
        CHECK(gait_param_lower(bad[i]) == 0.0);
        CHECK(gait_param_upper(bad[i]) == 0.0);
    }
    for (i = 0; i < GAIT_NPARAM; i++) {
        char name[80];
        CHECK(gait_param_index(gait_param_name(i)) == i);
        snprintf(name, sizeof name, "%sx", gait_param_name(i));
        CHECK(gait_param_index(name) == -1);
        snprintf(name, sizeof name, " %s", gait_param_name(i));
        CHECK(gait_param_index(name) == -1);
        CHECK(gait_param_lower(i) <= gait_param_guess(i));
        CHECK(gait_param_guess(i) <= gait_param_upper(i));
    }
    CHECK(gait_param_index("") == -1);
}

/* ------------------------------------------------------------- model */

static void test_model_hostile(void)
{
    /* the doubles next above double(pi/4), which itself lies below pi/4 */
    static const double bad_incline[] = {0.7853981633974484, -0.7853981633974484, 1.0, -2.0,
                                         1e300, -1e300};
    static const double bad_load[] = {-1e-300, -1.0, 1000.0000000001, 1e6, 1e308, -1e308};
    const double q4 = 0.7853981633974484;
    gait_model m, pattern;
    double q[GAIT_NQ] = {0}, qd[GAIT_NQ] = {0}, pos[2], vel[2];
    int i;
    memset(&pattern, 0x6b, sizeof pattern);
    for (i = 0; i < 6; i++) {
        m = pattern;
        CHECK(gait_model_init(&m, bad_incline[i], 0.0) == GAIT_EINVAL);
        CHECK(gait_model_init(&m, 0.0, bad_load[i]) == GAIT_EINVAL);
        CHECK(memcmp(&m, &pattern, sizeof m) == 0);
    }
    CHECK(gait_model_init(&m, NAN, 0.0) == GAIT_EINVAL);
    CHECK(gait_model_init(&m, INFINITY, 0.0) == GAIT_EINVAL);
    CHECK(gait_model_init(&m, 0.0, NAN) == GAIT_EINVAL);
    CHECK(gait_model_init(&m, 0.0, INFINITY) == GAIT_EINVAL);
    CHECK(gait_model_init(&m, -INFINITY, -INFINITY) == GAIT_EINVAL);
    CHECK(memcmp(&m, &pattern, sizeof m) == 0);
    /* the edges of the valid ranges */
    CHECK(gait_model_init(&m, nextafter(q4, 0.0), 1000.0) == GAIT_OK);
    CHECK(is_finite(m.total_mass) && m.total_mass == 1080.0);
    CHECK(gait_model_init(&m, nextafter(-q4, 0.0), -0.0) == GAIT_OK);
    CHECK(is_finite(m.body_inertia[0]) && m.total_mass == 80.0);
    /* point ids out of range fall back to a valid point (no out-of-bounds read) */
    q[GAIT_Q_Y] = 1.0;
    gait_point(&m, q, qd, -1, pos, vel);
    CHECK(is_finite(pos[0]) && is_finite(vel[1]));
    gait_point(&m, q, qd, GAIT_NPOINT, pos, vel);
    gait_point(&m, q, qd, INT_MIN, pos, vel);
    gait_point(&m, q, qd, INT_MAX, pos, vel);
    CHECK(is_finite(pos[1]));
    /* the contact laws on non-finite input: no force out of nothing */
    CHECK(gait_contact_normal(NAN, 0.0) == 0.0);
    CHECK(gait_contact_normal(-INFINITY, 1.0) == 0.0);
    CHECK(gait_contact_normal(1e-3, NAN) == 0.0);
    CHECK(gait_contact_normal(1e-3, -1e300) == 0.0);
    CHECK(is_finite(gait_contact_mu(1e300)) || gait_contact_mu(1e300) > 0.0);
    (void)gait_contact_mu(NAN);
    saw(GAIT_EINVAL);
}

/* --------------------------------------------------------- integrator */

/* A test ODE: y' = -rate y, failing (status or NaN) from t_fail on. */
typedef struct ode_user {
    double rate, t_fail;
    int mode; /* 0 decay, 1 return failure past t_fail, 2 NaN past t_fail,
                 3 stiff pull towards cos(t) at rate */
    long calls;
} ode_user;

static int ode_fn(double t, const double *y, double *dydt, void *user)
{
    ode_user *u = (ode_user *)user;
    u->calls++;
    if (u->mode == 1 && t >= u->t_fail) return 1;
    dydt[0] = u->mode == 3 ? -u->rate * (y[0] - cos(t)) : -u->rate * y[0];
    if (u->mode == 2 && t >= u->t_fail) dydt[0] = NAN;
    return 0;
}

/* A 64-dimensional decay that writes every component, for the canaries. */
static int ode_fn64(double t, const double *y, double *dydt, void *user)
{
    int i;
    (void)t;
    (void)user;
    for (i = 0; i < GAIT_ODE_MAXDIM; i++) dydt[i] = -(1.0 + i) * y[i];
    return 0;
}

typedef struct ode_box {
    unsigned char c0[CANARY];
    gait_ode ode;
    unsigned char c1[CANARY];
} ode_box;

/* Steps to t_end until a non-OK status; checks the budgets on the way. */
static int ode_run(gait_ode *ode, ode_user *u, double t_end, long max_calls)
{
    long k;
    int st = GAIT_OK;
    for (k = 0; k < max_calls && st == GAIT_OK; k++) {
        st = gait_ode_step(ode, ode_fn, u, t_end);
        CHECK(ode->evals <= ode->opt.max_evals);
        CHECK(ode->steps + ode->rejected <= ode->opt.max_steps);
        CHECK(is_finite(ode->t) && is_finite(ode->y[0]) && ode->t <= t_end);
    }
    CHECK(st != GAIT_OK); /* never more than max_calls accepted steps */
    saw(st);
    return st;
}

static void test_integrator_hostile(void)
{
    static ode_box box;
    gait_ode_options opt, bad;
    ode_user u = {2.385, 0.5, 0, 0};
    double y0[GAIT_ODE_MAXDIM], y[2];
    int i, k, st;

    for (i = 0; i < GAIT_ODE_MAXDIM; i++) y0[i] = 1.0 + 0.01 * i;
    gait_ode_options_default(&opt);

    /* bad options, dimensions and start values: EINVAL, ode untouched */
    for (k = 0; k < 33; k++) {
        int n = 1;
        double t0 = 0.0;
        bad = opt;
        switch (k) {
        case 0: bad.rtol = 0.0; break;
        case 1: bad.rtol = NAN; break;
        case 2: bad.rtol = INFINITY; break;
        case 3: bad.atol = -1e-9; break;
        case 4: bad.atol = NAN; break;
        case 5: bad.h_init = 0.0; break;
        case 6: bad.h_init = NAN; break;
        case 7: bad.h_min = 0.0; break;
        case 8: bad.h_min = 2.0, bad.h_max = 1.0; break;
        case 9: bad.h_max = NAN; break;
        case 10: bad.h_max = INFINITY; break;
        case 11: bad.safety = 0.0; break;
        case 12: bad.safety = 1.0; break;
        case 13: bad.safety = NAN; break;
        case 14: bad.fac_min = 0.0; break;
        case 15: bad.fac_min = 1.0; break;
        case 16: bad.fac_max = 1.0; break;
        case 17: bad.fac_max = INFINITY; break;
        case 18: bad.beta = -0.01; break;
        case 19: bad.beta = 0.21; break;
        case 20: bad.beta = NAN; break;
        case 21: bad.max_steps = 0; break;
        case 22: bad.max_steps = LONG_MIN; break;
        case 23: bad.max_evals = 0; break;
        case 24: bad.atol_scale[0] = -1.0; break;
        case 25: bad.atol_scale[0] = NAN; break;
        case 26: bad.atol_scale[0] = INFINITY; break;
        case 27: n = 0; break;
        case 28: n = GAIT_ODE_MAXDIM + 1; break;
        case 29: n = INT_MIN; break;
        case 30: t0 = NAN; break;
        case 31: t0 = -INFINITY; break;
        default: n = 2, y0[1] = NAN; break;
        }
        memset(&box, 0x77, sizeof box);
        canary_fill(box.c0, 1);
        canary_fill(box.c1, 2);
        {
            static ode_box before;
            before = box;
            st = gait_ode_init(&box.ode, &bad, n, t0, y0, ode_fn, &u);
            CHECK(st == GAIT_EINVAL);
            if (st != GAIT_EINVAL) printf("FAIL integrator: bad option case %d accepted\n", k);
            CHECK(memcmp(&box, &before, sizeof box) == 0);
        }
    }
    y0[1] = 1.01;
    saw(GAIT_EINVAL);

    /* a full-size system with canaries around the state */
    memset(&box, 0, sizeof box);
    canary_fill(box.c0, 3);
    canary_fill(box.c1, 4);
    CHECK(gait_ode_init(&box.ode, &opt, GAIT_ODE_MAXDIM, 0.0, y0, ode_fn64, NULL) == GAIT_OK);
    for (k = 0; k < 100000 && gait_ode_step(&box.ode, ode_fn64, NULL, 0.3) == GAIT_OK; k++) {}
    CHECK(box.ode.t == 0.3);
    CHECK(canary_ok(box.c0, 3) && canary_ok(box.c1, 4));

    /* GAIT_ENONFINITE: a callback that fails, one that returns NaN, one that
     * fails at t0 */
    for (k = 1; k <= 2; k++) {
        u.mode = k;
        CHECK(gait_ode_init(&box.ode, &opt, 1, 0.0, y0, ode_fn, &u) == GAIT_OK);
        st = ode_run(&box.ode, &u, 2.0, 100000);
        CHECK(st == GAIT_ENONFINITE);
        CHECK(box.ode.t < 0.5 && box.ode.t > 0.49);
        CHECK(is_finite(box.ode.y[0]) && is_finite(box.ode.f[0]));
        /* dense output refuses what it cannot interpolate, y untouched */
        y[0] = 12345.0;
        CHECK(gait_ode_dense(&box.ode, NAN, y) == GAIT_EINVAL && y[0] == 12345.0);
        CHECK(gait_ode_dense(&box.ode, INFINITY, y) == GAIT_EINVAL && y[0] == 12345.0);
        CHECK(gait_ode_dense(&box.ode, 1e300, y) == GAIT_ETIME && y[0] == 12345.0);
        CHECK(gait_ode_dense(&box.ode, nextafter(box.ode.t_prev, -1.0), y) == GAIT_ETIME &&
              y[0] == 12345.0);
        CHECK(gait_ode_dense(&box.ode, nextafter(box.ode.t, 10.0), y) == GAIT_ETIME && y[0] == 12345.0);
        CHECK(gait_ode_dense(&box.ode, box.ode.t, y) == GAIT_OK && y[0] == box.ode.y[0]);
        CHECK(gait_ode_dense(&box.ode, 0.5 * (box.ode.t_prev + box.ode.t), y) == GAIT_OK &&
              is_finite(y[0]));
    }
    u.t_fail = 0.0;
    u.mode = 1;
    st = gait_ode_init(&box.ode, &opt, 1, 0.0, y0, ode_fn, &u);
    CHECK(st == GAIT_ENONFINITE);
    CHECK(gait_ode_step(&box.ode, ode_fn, &u, 1.0) == GAIT_ENONFINITE);
    CHECK(box.ode.t == 0.0);
    saw(st);

    /* GAIT_EDONE: t_end at, before or far before the current time */
    u.mode = 0;
    CHECK(gait_ode_init(&box.ode, &opt, 1, 0.0, y0, ode_fn, &u) == GAIT_OK);
    CHECK(ode_run(&box.ode, &u, 0.25, 100000) == GAIT_EDONE);
    CHECK(box.ode.t == 0.25);
    CHECK(gait_ode_step(&box.ode, ode_fn, &u, 0.25) == GAIT_EDONE);
    CHECK(gait_ode_step(&box.ode, ode_fn, &u, -1.0) == GAIT_EDONE);
    CHECK(gait_ode_step(&box.ode, ode_fn, &u, -INFINITY) == GAIT_EINVAL);
    CHECK(gait_ode_step(&box.ode, ode_fn, &u, NAN) == GAIT_EINVAL);
    CHECK(gait_ode_step(&box.ode, NULL, &u, 1.0) == GAIT_EINVAL);
    box.ode.n = 0;
    CHECK(gait_ode_step(&box.ode, ode_fn, &u, 1.0) == GAIT_EINVAL);
    box.ode.n = GAIT_ODE_MAXDIM + 1;
    CHECK(gait_ode_step(&box.ode, ode_fn, &u, 1.0) == GAIT_EINVAL);
    CHECK(gait_ode_dense(&box.ode, 0.1, y) == GAIT_EINVAL);

    /* GAIT_EHMIN: a stiff pull that no step of h_min = h_max survives, and a
     * time so large that t + h == t */
    u.mode = 3;
    u.rate = 1e8;
    bad = opt;
    bad.h_min = bad.h_max = bad.h_init = 0.01;
    CHECK(gait_ode_init(&box.ode, &bad, 1, 0.0, y0, ode_fn, &u) == GAIT_OK);
    CHECK(ode_run(&box.ode, &u, 1.0, 1000) == GAIT_EHMIN);
    bad = opt;
    bad.h_min = bad.h_max = bad.h_init = 1.0;
    u.mode = 0;
    u.rate = 1e-30;
    CHECK(gait_ode_init(&box.ode, &bad, 1, 1e20, y0, ode_fn, &u) == GAIT_OK);
    CHECK(ode_run(&box.ode, &u, 1e30, 1000) == GAIT_EHMIN);
    CHECK(box.ode.t == 1e20);

    /* the review's case: t_end = +Inf from t0 = 1e308 with h = 1e308 called
     * f at t = +Inf until max_steps; now a non-finite t_end, or a span
     * t_end - t that overflows, is refused before f is called */
    bad = opt;
    bad.h_init = bad.h_max = 1e308;
    u.rate = 0.0;
    CHECK(gait_ode_init(&box.ode, &bad, 1, 1e308, y0, ode_fn, &u) == GAIT_OK);
    {
        long calls = u.calls, evals = box.ode.evals;
        static gait_ode before;
        before = box.ode;
        CHECK(gait_ode_step(&box.ode, ode_fn, &u, INFINITY) == GAIT_EINVAL);
        CHECK(u.calls == calls && box.ode.evals == evals);
        CHECK(memcmp(&before, &box.ode, sizeof before) == 0);
        /* a finite t_end: the step lands on it, no infinite time */
        CHECK(gait_ode_step(&box.ode, ode_fn, &u, DBL_MAX) == GAIT_OK);
        CHECK(box.ode.t == DBL_MAX && is_finite(box.ode.y[0]));
        CHECK(gait_ode_init(&box.ode, &bad, 1, -1e308, y0, ode_fn, &u) == GAIT_OK);
        calls = u.calls;
        CHECK(gait_ode_step(&box.ode, ode_fn, &u, 1e308) == GAIT_EINVAL); /* span 2e308 */
        CHECK(u.calls == calls && box.ode.t == -1e308);
        saw(GAIT_EINVAL);
    }

    /* GAIT_EMAXSTEPS and GAIT_EMAXEVALS at their smallest values */
    u.rate = 2.385;
    for (k = 1; k <= 4; k++) {
        bad = opt;
        bad.max_steps = k;
        CHECK(gait_ode_init(&box.ode, &bad, 1, 0.0, y0, ode_fn, &u) == GAIT_OK);
        CHECK(ode_run(&box.ode, &u, 1e9, 1000) == GAIT_EMAXSTEPS);
        CHECK(box.ode.steps + box.ode.rejected == k);
    }
    for (k = 1; k <= 20; k++) {
        bad = opt;
        bad.max_evals = k;
        CHECK(gait_ode_init(&box.ode, &bad, 1, 0.0, y0, ode_fn, &u) == GAIT_OK);
        CHECK(ode_run(&box.ode, &u, 1e9, 1000) == GAIT_EMAXEVALS);
        CHECK(box.ode.evals <= k && box.ode.evals > k - 6);
    }
    /* absurd tolerances: still finite and within budget. With 1e-300 the
     * error norm overflows, which docs/integrator.md counts as a non-finite
     * attempt: GAIT_ENONFINITE although f is smooth. */
    for (k = 0; k < 4; k++) {
        bad = opt;
        bad.rtol = k & 1 ? 1e300 : 1e-300;
        bad.atol = k & 2 ? 1e300 : 1e-300;
        bad.max_evals = 5000;
        u.mode = 0;
        CHECK(gait_ode_init(&box.ode, &bad, 1, 0.0, y0, ode_fn, &u) == GAIT_OK);
        st = ode_run(&box.ode, &u, 1.0, 10000);
        CHECK(st == GAIT_EDONE || st == GAIT_EMAXEVALS || st == GAIT_EHMIN ||
              (st == GAIT_ENONFINITE && bad.rtol < 1.0 && bad.atol < 1.0));
    }
}

/* ------------------------------------------------------- eval sweep */

/* Parameters, env and result between canaries, as a caller might lay them
 * out; gait_eval may write only `res`. */
typedef struct eval_box {
    unsigned char c0[CANARY];
    double p[GAIT_NPARAM];
    unsigned char c1[CANARY];
    gait_env env;
    unsigned char c2[CANARY];
    gait_result res;
    unsigned char c3[CANARY];
} eval_box;

static const double quarter_pi = 3.14159265358979323846 / 4.0;

/* Finite values that break naive arithmetic, and non-finite ones. */
static double extreme_finite(rng *r)
{
    static const double v[] = {DBL_MAX, -DBL_MAX, 1e308, -1e308, 1e300, -1e300, DBL_MIN,
                               -DBL_MIN, 4.9406564584124654e-324, -0.0, 1e-300, 1e150,
                               -1e150, 0.0};
    return v[rng_int(r, (int)(sizeof v / sizeof v[0]))];
}

static double non_finite(rng *r)
{
    switch (rng_int(r, 5)) {
    case 0: return NAN;
    case 1: return -NAN;
    case 2: return INFINITY;
    case 3: return -INFINITY;
    default: return bits_double(0x7ff0000000000001ull); /* a signalling NaN */
    }
}

enum {
    V_INSIDE, V_EDGE, V_SCALED, V_LOGRAND, V_SPECIAL, V_WILD, V_EXTREME, V_NONFINITE, V_NKIND
};
static const char *const kind_name[V_NKIND] = {"inside", "edge",    "scaled",  "logrand",
                                                "special", "wild",  "extreme", "nonfinite"};

/* A design vector of the given kind. One random draw per statement, so that
 * every compiler draws in the same order and the sweep is the same
 * everywhere. */
static void gen_params(rng *r, int kind, double *p)
{
    int i, k;
    double s;
    for (i = 0; i < GAIT_NPARAM; i++) {
        double lo = gait_param_lower(i), hi = gait_param_upper(i);
        p[i] = lo + rng_u(r) * (hi - lo);
    }
    switch (kind) {
    case V_EDGE: /* every variable at a bound or the middle; sometimes all lower/upper */
        k = rng_int(r, 4);
        for (i = 0; i < GAIT_NPARAM; i++) {
            int w = k < 3 ? k : rng_int(r, 3);
            double lo = gait_param_lower(i), hi = gait_param_upper(i);
            p[i] = w == 0 ? lo : w == 1 ? hi : 0.5 * (lo + hi);
        }
        break;
    case V_SCALED: { /* guess or bounds times +-1e3, +-1e6 */
        static const double f[] = {1e3, 1e6, -1.0, -1e3, -1e6, 1e-6};
        s = f[rng_int(r, 6)];
        k = rng_int(r, 3);
        for (i = 0; i < GAIT_NPARAM; i++) {
            double b = k == 0 ? gait_param_guess(i) : k == 1 ? gait_param_upper(i)
                                                             : gait_param_lower(i);
            p[i] = (b != 0.0 ? b : 0.1) * s;
        }
        break;
    }
    case V_LOGRAND: /* sign * 10^U(-320, 308) per variable */
        for (i = 0; i < GAIT_NPARAM; i++) {
            s = rng_u(r) < 0.5 ? -1.0 : 1.0; /* one draw per statement: the */
            p[i] = s * pow(10.0, -320.0 + 628.0 * rng_u(r)); /* order is fixed */
        }
        break;
    case V_SPECIAL: { /* one value everywhere */
        static const double v[] = {0.0, -0.0, 1.0, -1.0, 1e-300, DBL_MAX, -DBL_MAX, 0.5};
        s = v[rng_int(r, 8)];
        for (i = 0; i < GAIT_NPARAM; i++) p[i] = s;
        break;
    }
    case V_WILD: /* in range except a few variables far outside */
        k = 1 + rng_int(r, 4);
        while (k--) {
            i = rng_int(r, GAIT_NPARAM);
            s = rng_u(r) < 0.5 ? -1.0 : 1.0;
            p[i] = s * rng_logu(r, 1.0, 1e9);
        }
        break;
    case V_EXTREME:
        k = 1 + rng_int(r, 3);
        while (k--) {
            i = rng_int(r, GAIT_NPARAM);
            p[i] = extreme_finite(r);
        }
        break;
    case V_NONFINITE:
        k = 1 + rng_int(r, 3);
        while (k--) {
            i = rng_int(r, GAIT_NPARAM);
            p[i] = non_finite(r);
        }
        break;
    default:
        break;
    }
}

/* A valid but extreme env setting (case k of 22). */
static void env_extreme(gait_env *e, int k, rng *r)
{
    double h;
    switch (k) {
    case 0: e->load = 1000.0; break;
    case 1: e->load = 999.5 + rng_u(r); if (e->load > 1000.0) e->load = 1000.0; break;
    case 2: e->load = 4.9406564584124654e-324; break;
    case 3: e->incline = nextafter(quarter_pi, 0.0); break;
    case 4: e->incline = nextafter(-quarter_pi, 0.0); break;
    case 5: e->incline = (rng_u(r) < 0.5 ? -0.7 : 0.7); break;
    case 6: e->rtol = 1.0; break;
    case 7: e->rtol = 1e-12; break;
    case 8: e->atol = 1.0; break;
    case 9: e->atol = 1e-15; break;
    case 10: h = rng_logu(r, 1e-6, 0.005); e->h_min = e->h_max = e->h_init = h; break;
    case 11: e->h_max = e->h_init = 1e-6; if (e->h_min > 1e-6) e->h_min = 1e-6; break;
    case 12: e->max_steps = 1; break;
    case 13: e->max_evals = 7; break;
    case 14: e->duration = 1e-6; break;
    case 15: e->duration = 3600.0; break;
    case 16: e->target_speed = 0.0; break;
    case 17: e->target_speed = 10.0; break;
    case 18: e->duration = 1e-300; break;
    case 19: e->h_min = 1e-300; break;
    case 20: e->h_init = 1e-12; break;
    default: e->h_max = 0.005, e->h_init = 0.005; break;
    }
}
#define ENV_NEXTREME 22

/* An invalid env setting (case k of 34): gait_eval must say GAIT_EINVAL. */
static void env_invalid(gait_env *e, int k)
{
    switch (k) {
    case 0: e->incline = quarter_pi; break;
    case 1: e->incline = -quarter_pi; break;
    case 2: e->incline = NAN; break;
    case 3: e->incline = -INFINITY; break;
    case 4: e->load = -1e-300; break;
    case 5: e->load = nextafter(1000.0, 2000.0); break;
    case 6: e->load = 1e6; break;
    case 7: e->load = NAN; break;
    case 8: e->duration = 0.0; break;
    case 9: e->duration = -1.0; break;
    case 10: e->duration = nextafter(3600.0, 4000.0); break;
    case 11: e->duration = NAN; break;
    case 12: e->duration = INFINITY; break;
    case 13: e->target_speed = -1e-9; break;
    case 14: e->target_speed = 10.5; break;
    case 15: e->target_speed = NAN; break;
    case 16: e->rtol = 0.0; break;
    case 17: e->rtol = 0.99e-12; break;
    case 18: e->rtol = 1.5; break;
    case 19: e->rtol = NAN; break;
    case 20: e->atol = 0.0; break;
    case 21: e->atol = 1e-16; break;
    case 22: e->atol = INFINITY; break;
    case 23: e->h_init = 0.0; break;
    case 24: e->h_init = 2.0 * e->h_max; break;
    case 25: e->h_min = -1e-9; break;
    case 26: e->h_min = NAN; break;
    case 27: e->h_max = nextafter(0.005, 1.0); break;
    case 28: e->h_max = 0.0; break;
    case 29: e->max_steps = 0; break;
    case 30: e->max_steps = LONG_MIN; break;
    case 31: e->max_evals = 6; break;
    case 32: e->max_evals = -1; break;
    default: e->h_init = e->h_min = e->h_max = NAN; break;
    }
}
#define ENV_NINVALID 34

/* A short, cheap env: duration 1e-6..0.5 s, mostly at most 3000 calls. */
static void gen_env(rng *r, gait_env *e)
{
    gait_env_default(e);
    e->duration = rng_logu(r, 1e-6, 0.5);
    e->max_evals = (long)(rng_u(r) < 0.9 ? rng_logu(r, 7.0, 3000.0) : rng_logu(r, 3000.0, 2e4));
    if (rng_u(r) < 0.2) e->max_steps = (long)rng_logu(r, 1.0, 2000.0);
    if (rng_u(r) < 0.4) {
        int k = 1 + rng_int(r, 3);
        while (k--) env_extreme(e, rng_int(r, ENV_NEXTREME), r);
    }
    if (rng_u(r) < 0.08) env_invalid(e, rng_int(r, ENV_NINVALID));
}

typedef struct sweep_stats {
    long runs, invalid, end_reason[6], integrator_status[8], negative, evals;
    failure_log fail;
} sweep_stats;

/* One gait_eval with canaries; checks and tallies. `kind` for reports. */
static void sweep_one(sweep_stats *s, const double *p, const gait_env *e, const char *kind)
{
    static eval_box box;
    double pcopy[GAIT_NPARAM];
    gait_env ecopy;
    const char *why;
    int st, bad = 0;
    memset(&box, 0xcd, sizeof box);
    canary_fill(box.c0, 11), canary_fill(box.c1, 12);
    canary_fill(box.c2, 13), canary_fill(box.c3, 14);
    memcpy(box.p, p, sizeof box.p);
    box.env = *e;
    memcpy(pcopy, box.p, sizeof pcopy);
    ecopy = box.env;
    st = gait_eval(box.p, &box.env, &box.res);
    saw(st);
    s->runs++;
    if (st == GAIT_EINVAL) s->invalid++;
    if (!canary_ok(box.c0, 11) || !canary_ok(box.c1, 12) || !canary_ok(box.c2, 13) ||
        !canary_ok(box.c3, 14))
        bad |= failure_add(&s->fail, "eval: canary overwritten");
    if (memcmp(pcopy, box.p, sizeof pcopy) != 0)
        bad |= failure_add(&s->fail, "eval: params changed");
    if (memcmp(&ecopy, &box.env, sizeof ecopy) != 0)
        bad |= failure_add(&s->fail, "eval: env changed");
    why = check_eval_result(pcopy, &ecopy, st, &box.res);
    if (why) bad |= failure_add(&s->fail, why);
    if (st != GAIT_EINVAL) {
        const gait_result *r = &box.res;
        if (r->end_reason >= 0 && r->end_reason < 6) s->end_reason[r->end_reason]++;
        if ((r->end_reason == GAIT_END_INTEGRATOR || r->end_reason == GAIT_END_BUDGET) &&
            r->end_status <= 0 && r->end_status > -8) {
            s->integrator_status[-r->end_status]++;
            saw(r->end_status);
        }
        if (r->objective < 0.0) s->negative++;
        s->evals += r->evals;
    }
    if (bad) {
        const gait_result *r = &box.res;
        printf("  (%s) %s: st %d objective %.17g j_fail %g j_vel %g j_head %g j_effort %g "
               "speed %g distance %g t_end %g end %d/%d evals %ld steps %ld+%ld\n",
               kind, why ? why : "see above", st, r->objective, r->j_fail, r->j_vel, r->j_head,
               r->j_effort, r->speed, r->distance, r->t_end, r->end_reason, r->end_status,
               r->evals, r->steps, r->rejected);
        print_case(kind, s->runs, pcopy, &ecopy);
    }
}

static void test_eval_sweep(void)
{
    static const char *const fixed[] = {"guess", "default", "zero"};
    sweep_stats s;
    rng r = {0x5eed0f6a17ull};
    double p[GAIT_NPARAM], t0 = now_s();
    gait_env e;
    int v, k;
    long i, nfixed;
    memset(&s, 0, sizeof s);

    /* every extreme and every invalid env setting on three fixed vectors */
    for (v = 0; v < 3; v++) {
        if (v == 0) gait_params_guess(p);
        else if (v == 1) gait_params_default(p);
        else memset(p, 0, sizeof p);
        for (k = 0; k < ENV_NEXTREME + ENV_NINVALID; k++) {
            gait_env_default(&e);
            e.duration = 0.05;
            e.max_evals = 2000;
            if (k < ENV_NEXTREME) env_extreme(&e, k, &r);
            else env_invalid(&e, k - ENV_NEXTREME);
            sweep_one(&s, p, &e, fixed[v]);
        }
    }
    nfixed = s.runs;
    /* the random sweep */
    for (i = 0; i < SWEEP_RUNS; i++) {
        int kind = (int)(i % V_NKIND);
        gen_params(&r, kind, p);
        gen_env(&r, &e);
        sweep_one(&s, p, &e, kind_name[kind]);
    }
    failure_report(&s.fail, "eval sweep");
    CHECK(failure_total(&s.fail) == 0);
    CHECK(s.runs == nfixed + SWEEP_RUNS);
    printf("info: hostile sweep: %ld runs (%ld fixed + %d random), %ld invalid, ends: time %ld, "
           "fall %ld, range %ld, integrator %ld (nonfinite %ld), budget %ld (maxsteps %ld, "
           "maxevals %ld, hmin %ld), %ld negative objectives, %.2g derivative calls, %ld "
           "failures, in %.2f s\n",
           s.runs, nfixed, SWEEP_RUNS, s.invalid, s.end_reason[GAIT_END_TIME],
           s.end_reason[GAIT_END_FALL], s.end_reason[GAIT_END_RANGE],
           s.end_reason[GAIT_END_INTEGRATOR], s.integrator_status[5],
           s.end_reason[GAIT_END_BUDGET], s.integrator_status[2], s.integrator_status[3],
           s.integrator_status[4], s.negative, (double)s.evals, failure_total(&s.fail),
           now_s() - t0);
}

/* ------------------------------------ integrator statuses via gait_eval */

/* GAIT_EMAXEVALS, GAIT_EMAXSTEPS and GAIT_EHMIN reach the caller as
 * end_status with end_reason GAIT_END_BUDGET (not a fall), and as gait_eval's
 * return value; GAIT_ENONFINITE is an integrator end, gait_eval says OK. */
static void test_eval_integrator_ends(void)
{
    double p[GAIT_NPARAM];
    gait_env e;
    gait_result r;
    long k;
    gait_params_guess(p);
    for (k = 7; k <= 10007; k += 1000) {
        gait_env_default(&e);
        e.duration = 0.5;
        e.max_evals = k;
        CHECK(gait_eval(p, &e, &r) == GAIT_EMAXEVALS);
        CHECK(r.end_reason == GAIT_END_BUDGET && r.end_status == GAIT_EMAXEVALS);
        CHECK(r.evals <= k && r.evals > k - 6);
        CHECK(is_finite(r.objective) && r.t_end < e.duration && r.t_fall == r.t_end);
        saw(r.end_status);
    }
    for (k = 1; k <= 1001; k += 250) {
        gait_env_default(&e);
        e.duration = 0.5;
        e.max_steps = k;
        CHECK(gait_eval(p, &e, &r) == GAIT_EMAXSTEPS);
        CHECK(r.end_reason == GAIT_END_BUDGET && r.end_status == GAIT_EMAXSTEPS);
        CHECK(r.steps + r.rejected == k);
        CHECK(is_finite(r.objective));
        saw(r.end_status);
    }
    /* a fixed 5 ms step with tolerances no such step meets */
    gait_env_default(&e);
    e.duration = 0.5;
    e.rtol = 1e-12;
    e.atol = 1e-15;
    e.h_min = e.h_max = e.h_init = 0.005;
    CHECK(gait_eval(p, &e, &r) == GAIT_EHMIN);
    CHECK(r.end_reason == GAIT_END_BUDGET && r.end_status == GAIT_EHMIN);
    CHECK(r.rejected >= 1 && is_finite(r.objective));
    saw(r.end_status);
    /* the guess times 1e6: the muscle forces overflow at once */
    for (k = 0; k < GAIT_NPARAM; k++) p[k] = 1e6 * gait_param_guess((int)k);
    gait_env_default(&e);
    e.duration = 0.5;
    e.max_evals = 20000;
    CHECK(gait_eval(p, &e, &r) == GAIT_OK);
    CHECK(r.end_reason == GAIT_END_INTEGRATOR && r.end_status == GAIT_ENONFINITE);
    CHECK(is_finite(r.objective) && r.objective > 1e6);
    saw(r.end_status);
    /* the failure cost is monotone in the time survived: j_fail falls with t */
    {
        double last = HUGE_VAL;
        gait_params_guess(p);
        for (k = 100; k <= 3000; k += 700) {
            gait_env_default(&e);
            e.duration = 1.0;
            e.max_evals = k;
            CHECK(gait_eval(p, &e, &r) == GAIT_EMAXEVALS);
            CHECK(r.j_fail < last);
            last = r.j_fail;
        }
    }
}

/* Minimal reproducers of what the sweep and the fuzzers found (also in
 * tests/fuzz/regress/ as fuzz inputs; docs/hardening.md). */
static void test_eval_reproducers(void)
{
    double p[GAIT_NPARAM];
    gait_env e;
    gait_result r;
    /* a huge start position and a tiny duration: distance is NaN (capped to
     * 1e100) and speed = distance / t_end overflows */
    gait_params_guess(p);
    p[gait_param_index("q0_x")] = 1e307;
    gait_env_default(&e);
    e.duration = 1e-300;
    CHECK(gait_eval(p, &e, &r) == GAIT_OK);
    if (!is_finite(r.speed)) printf("FAIL reproducer: q0_x 1e307, duration 1e-300: speed %g\n", r.speed);
    CHECK(is_finite(r.speed) && is_finite(r.distance));
    /* a finite vector whose initial state is not finite (clearance / cos of
     * the incline overflows): the integrator's GAIT_EINVAL leaks out as
     * end_status (expected GAIT_ENONFINITE) */
    gait_params_guess(p);
    p[gait_param_index("q0_clearance")] = DBL_MAX;
    gait_env_default(&e);
    e.duration = 0.1;
    e.incline = 0.1;
    CHECK(gait_eval(p, &e, &r) == GAIT_OK);
    if (r.end_status == GAIT_EINVAL)
        printf("FAIL reproducer: q0_clearance DBL_MAX, incline 0.1: end %d with end_status "
               "GAIT_EINVAL\n", r.end_reason);
    CHECK(r.end_reason == GAIT_END_INTEGRATOR && r.end_status == GAIT_ENONFINITE);
    CHECK(is_finite(r.objective) && r.objective > 1e6);
}

/* ------------------------------------------------ step-level API */

/* A simulation, a frame and a result between canaries. */
typedef struct sim_box {
    unsigned char c0[CANARY];
    gait_sim sim;
    unsigned char c1[CANARY];
    gait_frame frame;
    unsigned char c2[CANARY];
    gait_result res;
    unsigned char c3[CANARY];
    gait_frame frame2;
} sim_box;

static void sim_box_arm(sim_box *b)
{
    memset(b, 0xcd, sizeof *b);
    canary_fill(b->c0, 21), canary_fill(b->c1, 22);
    canary_fill(b->c2, 23), canary_fill(b->c3, 24);
}

static int sim_box_intact(const sim_box *b)
{
    return canary_ok(b->c0, 21) && canary_ok(b->c1, 22) && canary_ok(b->c2, 23) &&
           canary_ok(b->c3, 24);
}

static int frame_finite(const gait_frame *f)
{
    const double *d = (const double *)f;
    size_t i, n = offsetof(gait_frame, mode) / sizeof(double);
    for (i = 0; i < n; i++)
        if (!is_finite(d[i])) return 0;
    return 1;
}

static int params_in_range(const double *p)
{
    int i;
    for (i = 0; i < GAIT_NPARAM; i++)
        if (!(p[i] >= gait_param_lower(i) && p[i] <= gait_param_upper(i))) return 0;
    return 1;
}

/* A sim whose init said GAIT_EINVAL: "set to a finished state" (gait.h). */
static void sim_failed_init(failure_log *fl, sim_box *box, const gait_result *ref, int *bad)
{
    static gait_sim after;
    if (!gait_sim_done(&box->sim)) *bad |= failure_add(fl, "failed init: sim not done");
    after = box->sim;
    if (gait_sim_step(&box->sim) != GAIT_EDONE)
        *bad |= failure_add(fl, "failed init: step not EDONE");
    if (memcmp(&after, &box->sim, sizeof after) != 0)
        *bad |= failure_add(fl, "failed init: step wrote to the sim");
    gait_sim_frame(&box->sim, &box->frame);
    if (!frame_finite(&box->frame))
        *bad |= failure_add(fl, "failed init: gait_sim_frame gives NaN/Inf");
    gait_sim_result(&box->sim, &box->res);
    if (!is_finite(box->res.objective) || !is_finite(box->res.speed))
        *bad |= failure_add(fl, "failed init: non-finite result");
    if (box->res.objective != GAIT_OBJECTIVE_INVALID)
        *bad |= failure_add(fl, "failed init: result objective is not GAIT_OBJECTIVE_INVALID");
    if (memcmp(&box->res, ref, sizeof *ref) != 0)
        *bad |= failure_add(fl, "failed init: gait_sim_result differs from gait_eval's");
}

/* One hostile run through init/step/frame/result; compared with gait_eval. */
static void sim_one(failure_log *fl, long run, const double *p, const gait_env *e, int kind)
{
    static sim_box box;
    static gait_sim after;
    gait_result ref;
    double t_last = 0.0;
    int st, ref_st, valid, bad = 0;
    long k, limit = e->max_steps > 0 && e->max_steps < 100000 ? e->max_steps + 2 : 100000;
    const char *why = NULL;
    sim_box_arm(&box);
    st = gait_sim_init(&box.sim, p, e);
    saw(st);
    valid = check_env_documented(e);
    for (k = 0; k < GAIT_NPARAM; k++)
        if (!is_finite(p[k])) valid = 0;
    ref_st = gait_eval(p, e, &ref);
    if (st != (valid ? GAIT_OK : GAIT_EINVAL) || (st == GAIT_EINVAL) != (ref_st == GAIT_EINVAL))
        why = "sim_init status differs from gait_eval";
    else if (!valid) sim_failed_init(fl, &box, &ref, &bad);
    /* step until the end; every 16th frame between canaries */
    for (k = 0; valid && !why && k < limit; k++) {
        st = gait_sim_step(&box.sim);
        saw(st);
        if (st != GAIT_OK && st != GAIT_EDONE) why = "sim_step status neither OK nor EDONE";
        else if (gait_sim_time(&box.sim) < t_last) why = "sim time went backwards";
        else if (gait_sim_time(&box.sim) > e->duration) why = "sim time past duration";
        else if ((st == GAIT_EDONE) != (gait_sim_done(&box.sim) != 0)) why = "done flag vs status";
        t_last = gait_sim_time(&box.sim);
        if (!why && (k % 16 == 0 || st == GAIT_EDONE)) {
            gait_sim_frame(&box.sim, &box.frame);
            int fst = gait_sim_frame_at(&box.sim, gait_sim_time(&box.sim), &box.frame2);
            if (box.frame.t != gait_sim_time(&box.sim)) why = "frame time";
            else if ((params_in_range(p) || st == GAIT_OK) && !frame_finite(&box.frame))
                why = "non-finite frame of a running sim or an in-range vector";
            else if ((fst == GAIT_ENONFINITE) != !frame_finite(&box.frame))
                why = "gait_sim_frame_at: GAIT_ENONFINITE not exactly for a non-finite frame";
            else if (memcmp(&box.frame, &box.frame2, sizeof box.frame) != 0)
                why = "gait_sim_frame_at(time) differs from gait_sim_frame";
        }
        if (st == GAIT_EDONE) break;
    }
    if (valid && !why && !gait_sim_done(&box.sim)) why = "sim not done within max_steps + 2 steps";
    if (valid && !why) {
        /* after the end: EDONE and nothing changes */
        after = box.sim;
        if (gait_sim_step(&box.sim) != GAIT_EDONE) why = "step after the end not EDONE";
        else if (memcmp(&after, &box.sim, sizeof after) != 0) why = "step after the end wrote";
        else if (gait_sim_run(&box.sim) != ref_st) why = "run after the end not gait_eval's status";
    }
    if (valid && !why) {
        gait_sim_result(&box.sim, &box.res);
        if (memcmp(&box.res, &ref, sizeof ref) != 0) why = "stepped result differs from gait_eval";
    }
    if (valid && !why) {
        /* advanced in the host's time, in 7 uneven increments past the end */
        double t = 0.0;
        CHECK(gait_sim_init(&box.sim, p, e) == GAIT_OK);
        for (k = 1; k <= 7 && !why; k++) {
            t = e->duration * (double)(k * k) / 40.0;
            st = gait_sim_advance(&box.sim, t);
            if (st != (gait_sim_done(&box.sim) ? GAIT_EDONE : GAIT_OK)) why = "advance status";
            else if (st == GAIT_OK && gait_sim_time(&box.sim) < t) why = "advance fell short";
        }
        gait_sim_result(&box.sim, &box.res);
        if (!why && memcmp(&box.res, &ref, sizeof ref) != 0)
            why = "result advanced in increments differs from gait_eval";
    }
    if (!sim_box_intact(&box)) why = "canary around sim/frame/result overwritten";
    if (why) bad |= failure_add(fl, why);
    if (bad) {
        printf("  sim %s: %s\n", kind_name[kind], why ? why : "(failed init, see summary)");
        print_case(kind_name[kind], run, p, e);
    }
}

static void test_sim_hostile(void)
{
    static sim_box box;
    static gait_sim branch;
    failure_log fl;
    rng r = {0xab5e17ull};
    double p[GAIT_NPARAM], t0 = now_s();
    gait_env e;
    gait_result r1, r2;
    long i;
    memset(&fl, 0, sizeof fl);
    for (i = 0; i < SIM_RUNS; i++) {
        int kind = (int)(i % V_NKIND);
        gen_params(&r, kind, p);
        gen_env(&r, &e);
        if (e.max_evals > 3000) e.max_evals = 3000;
        sim_one(&fl, i, p, &e, kind);
    }
    /* NULL env means the default env */
    gait_params_guess(p);
    sim_box_arm(&box);
    CHECK(gait_sim_init(&box.sim, p, NULL) == GAIT_OK);
    gait_env_default(&e);
    CHECK(memcmp(&box.sim.env, &e, sizeof e) == 0);
    for (i = 0; i < 20; i++) CHECK(gait_sim_step(&box.sim) == GAIT_OK);
    /* a copy by assignment branches the run: both branches give the same bits */
    e.duration = 0.1;
    e.max_evals = 20000;
    CHECK(gait_sim_init(&box.sim, p, &e) == GAIT_OK);
    for (i = 0; i < 50; i++) gait_sim_step(&box.sim);
    branch = box.sim;
    gait_sim_run(&box.sim);
    gait_sim_run(&branch);
    gait_sim_result(&box.sim, &r1);
    gait_sim_result(&branch, &r2);
    CHECK(memcmp(&r1, &r2, sizeof r1) == 0);
    CHECK(sim_box_intact(&box));
    /* the host's time: backwards and NaN refused, the sim untouched */
    CHECK(gait_sim_init(&box.sim, p, &e) == GAIT_OK);
    CHECK(gait_sim_advance(&box.sim, 0.02) == GAIT_OK);
    branch = box.sim;
    {
        int st = gait_sim_advance(&box.sim, 0.0199);
        saw(st);
        CHECK(st == GAIT_ETIME);
    }
    CHECK(gait_sim_advance(&box.sim, NAN) == GAIT_EINVAL);
    CHECK(gait_sim_frame_at(&box.sim, -1.0, &box.frame) == GAIT_ETIME);
    CHECK(memcmp(&branch, &box.sim, sizeof branch) == 0 && sim_box_intact(&box));
    /* re-initialising a sim from its own parameters and env (aliasing) */
    CHECK(gait_sim_init(&box.sim, p, &e) == GAIT_OK);
    CHECK(gait_sim_init(&box.sim, box.sim.param, &box.sim.env) == GAIT_OK);
    CHECK(box.sim.env.duration == 0.1 && memcmp(box.sim.param, p, sizeof p) == 0);
    failure_report(&fl, "sim sweep");
    CHECK(failure_total(&fl) == 0);
    printf("info: hostile step-level sweep: %d runs, %ld failures, in %.2f s\n", SIM_RUNS,
           failure_total(&fl), now_s() - t0);
}

/* ------------------------------------------------- text: parse, format */

/* Number strings strtod reads completely to a finite value (accepted), and
 * strings the parser must reject. */
static const char *const good_numbers[] = {
    "0", "-0", "+1.5", ".5", "5.", "2.385", "-2.385e-3", "1E5", "1e+2", "00012",
    "0x1p3", "0X1P-3", "1e-400", "4.9406564584124654e-324", "1.7976931348623157e308",
    "-1.7976931348623157E+308", "123456789012345678901234567890"};
static const char *const bad_numbers[] = {
    "1e999", "-1e999", "1e309", "nan", "NaN", "-nan", "inf", "-inf", "infinity", "1x",
    "0x", "--1", "1e", "1e+", ".", "+", "-", "1,5", "1..5", "0x1p", "1.5.", "e5", "#"};
#define N_GOOD (int)(sizeof good_numbers / sizeof good_numbers[0])
#define N_BAD (int)(sizeof bad_numbers / sizeof bad_numbers[0])

static size_t put(char *out, size_t n, const char *s)
{
    size_t k = strlen(s);
    memcpy(out + n, s, k);
    return n + k;
}

static size_t put_ws(rng *r, char *out, size_t n, int min)
{
    static const char ws[] = " \t\r";
    int k = min + rng_int(r, 3);
    while (k--) out[n++] = ws[rng_int(r, 3)];
    return n;
}

static size_t put_comment(rng *r, char *out, size_t n)
{
    int k = rng_int(r, 12);
    out[n++] = '#';
    while (k--) out[n++] = (char)(' ' + rng_int(r, 95)); /* printable, may be '#' */
    return n;
}

/* One generated line (no '\n') into out; returns its length. *kind: 1 an
 * assignment (*idx, *val), 0 blank or comment, -1 a line the parser must
 * reject. out must hold 256 bytes. */
static size_t gen_line(rng *r, char *out, int bad, int *kind, int *idx, double *val)
{
    size_t n = 0;
    int c = bad ? rng_int(r, 9) : rng_int(r, 10);
    const char *num = good_numbers[rng_int(r, N_GOOD)];
    *idx = rng_int(r, GAIT_NPARAM);
    *val = strtod(num, NULL);
    *kind = bad ? -1 : 1;
    if (!bad && c >= 8) { /* blank or comment only */
        n = put_ws(r, out, n, 0);
        if (c == 9) n = put_comment(r, out, n);
        *kind = 0;
        return n;
    }
    n = put_ws(r, out, n, 0);
    if (bad && c == 0) { /* unknown name: the real one with a suffix or prefix */
        int prefix = rng_u(r) < 0.5;
        if (prefix) n = put(out, n, "x");
        n = put(out, n, gait_param_name(*idx));
        if (!prefix || rng_u(r) < 0.5) n = put(out, n, rng_u(r) < 0.5 ? "_" : "0");
    } else if (bad && c == 1) { /* number only */
        n = put(out, n, num);
        return put_ws(r, out, n, 0);
    } else if (bad && c == 2) { /* name glued to a comment */
        n = put(out, n, gait_param_name(*idx));
        n = put(out, n, "#c ");
        return put(out, n, num);
    } else if (bad && c == 3) { /* a name of 70 characters */
        int k;
        for (k = 0; k < 70; k++) out[n++] = 'A';
    } else {
        n = put(out, n, gait_param_name(*idx));
    }
    if (bad && c == 4) return put_ws(r, out, n, 0); /* name only */
    n = put_ws(r, out, n, 1);
    n = put(out, n, bad && c == 5 ? bad_numbers[rng_int(r, N_BAD)] : num);
    if (bad && c == 6) { /* trailing garbage */
        n = put_ws(r, out, n, 1);
        n = put(out, n, rng_u(r) < 0.5 ? "1" : "x");
    }
    if (rng_u(r) < 0.5) n = put_ws(r, out, n, 0);
    if (rng_u(r) < 0.3) n = put_comment(r, out, n);
    if (bad && c >= 7) out[rng_int(r, (int)n)] = '\0'; /* a NUL anywhere in the line */
    return n;
}

/* Parses `text` from a heap copy of exactly len bytes (ASan sees any read
 * past the end), with the invariants of check_parse.h. */
static int parse_exact(const char *text, size_t len, double *p, int *line, failure_log *fl)
{
    char *copy = (char *)malloc(len ? len : 1);
    const char *why;
    int st;
    double start[GAIT_NPARAM];
    if (!copy) return GAIT_EINVAL;
    memcpy(copy, text, len);
    memcpy(start, p, sizeof start);
    why = check_parse_text(copy, len, start);
    if (why && failure_add(fl, why)) printf("  parse invariant: %s (len %lu)\n", why, (unsigned long)len);
    st = gait_params_parse(copy, len, p, line);
    saw(st);
    free(copy);
    return st;
}

static char text_buf[1 << 21];

static void test_parse_hostile(void)
{
    failure_log fl;
    rng r = {0x7e47ull};
    double start[GAIT_NPARAM], p[GAIT_NPARAM], expect[GAIT_NPARAM];
    gait_env e;
    int i, k, line, st, bad_line;
    long texts = 0, t_ok = 0;
    size_t n;
    memset(&fl, 0, sizeof fl);
    gait_params_guess(start);

    /* the empty text, NULL included (len 0 allows text == NULL) */
    memcpy(p, start, sizeof p);
    line = 99;
    CHECK(gait_params_parse(NULL, 0, p, &line) == GAIT_OK);
    CHECK(memcmp(p, start, sizeof p) == 0);
    CHECK(gait_params_parse("", 0, p, &line) == GAIT_OK);
    CHECK(gait_params_parse("G_SOL 1", 0, p, &line) == GAIT_OK);
    CHECK(memcmp(p, start, sizeof p) == 0);

    /* generated texts with a known outcome */
    for (i = 0; i < 3000; i++) {
        int nlines = rng_int(&r, 12), want_bad = rng_u(&r) < 0.4;
        int bad_at = want_bad && nlines ? rng_int(&r, nlines) : -1;
        n = 0;
        bad_line = 0;
        memcpy(expect, start, sizeof expect);
        for (k = 0; k < nlines; k++) {
            int kind, idx;
            double val;
            n += gen_line(&r, text_buf + n, k == bad_at, &kind, &idx, &val);
            if (kind < 0 && !bad_line) bad_line = k + 1;
            if (kind > 0 && !bad_line) expect[idx] = val;
            if (k < nlines - 1 || rng_u(&r) < 0.5) text_buf[n++] = '\n';
        }
        memcpy(p, start, sizeof p);
        line = -1;
        st = parse_exact(text_buf, n, p, &line, &fl);
        texts++;
        if (bad_line) {
            if (st != GAIT_EPARSE || line != bad_line || memcmp(p, start, sizeof p) != 0) {
                if (failure_add(&fl, "generated text: wrong error"))
                    printf("  text %d: status %d line %d, expected EPARSE at line %d:\n%.*s\n", i,
                           st, line, bad_line, (int)n, text_buf);
            }
        } else if (st != GAIT_OK || memcmp(p, expect, sizeof p) != 0) {
            if (failure_add(&fl, "generated text: wrong values"))
                printf("  text %d: status %d line %d, expected OK:\n%.*s\n", i, st, line, (int)n,
                       text_buf);
        } else {
            t_ok++;
        }
        /* the same bytes through the fuzz target's checks */
        {
            const char *why = check_parse_input((const uint8_t *)text_buf, n);
            if (why && failure_add(&fl, why)) printf("  text %d: %s\n", i, why);
        }
    }

    /* random bytes, biased to the parser's alphabet */
    for (i = 0; i < 2000; i++) {
        int len = rng_int(&r, 300);
        const char *why;
        for (k = 0; k < len; k++) {
            int c = rng_int(&r, 20);
            if (c < 6) text_buf[k] = (char)rng_int(&r, 256);
            else if (c < 8) text_buf[k] = '\n';
            else if (c < 9) text_buf[k] = '\0';
            else if (c < 10) text_buf[k] = '#';
            else if (c < 12) text_buf[k] = " \t\r"[rng_int(&r, 3)];
            else if (c < 16) text_buf[k] = "0123456789.+-eExXpP"[rng_int(&r, 19)];
            else {
                const char *nm = gait_param_name(rng_int(&r, GAIT_NPARAM));
                size_t m = strlen(nm);
                if (k + (int)m > len) m = (size_t)(len - k);
                memcpy(text_buf + k, nm, m);
                k += (int)m - 1;
            }
        }
        why = check_parse_input((const uint8_t *)text_buf, (size_t)len);
        if (why && failure_add(&fl, why)) printf("  random text %d: %s\n", i, why);
        texts++;
    }

    /* very long lines and very many lines */
    memset(text_buf, 'A', 200000);
    memcpy(p, start, sizeof p);
    CHECK(parse_exact(text_buf, 200000, p, &line, &fl) == GAIT_EPARSE && line == 1);
    memset(text_buf, ' ', 200000);
    CHECK(parse_exact(text_buf, 200000, p, &line, &fl) == GAIT_OK);
    n = 0;
    for (k = 0; k < 20000; k++) n = put(text_buf, n, k % 2 ? "G_SOL 1.25\n" : "# c\n");
    n = put(text_buf, n, "G_GAS 2.5\nqd0_x");
    memcpy(p, start, sizeof p);
    CHECK(parse_exact(text_buf, n, p, &line, &fl) == GAIT_EPARSE && line == 20002);
    CHECK(memcmp(p, start, sizeof p) == 0);
    CHECK(parse_exact(text_buf, n - 6, p, &line, &fl) == GAIT_OK);
    CHECK(p[16] == 1.25 && p[20] == 2.5);
    /* more than INT_MAX lines, for real: a 2 GB text, about 25 s, so only
     * with GAIT_TEST_BIG=1 (test_sim.c checks the count past INT_MAX fast) */
    if (getenv("GAIT_TEST_BIG")) {
        size_t big = (size_t)INT_MAX + 3;
        char *t = (char *)malloc(big + 8);
        if (!t) {
            printf("info: GAIT_TEST_BIG: no 2 GB buffer, skipped\n");
        } else {
            memset(t, '\n', big);
            memcpy(t + big, "G_SOL x\n", 8);
            memcpy(p, start, sizeof p);
            CHECK(gait_params_parse(t, big + 8, p, &line) == GAIT_EPARSE && line == INT_MAX);
            free(t);
            printf("info: GAIT_TEST_BIG: %zu lines parsed, error reported at line %d\n", big + 1,
                   line);
        }
    }
    /* a number of 63 characters is read, and (issue 11) so are longer ones,
     * to strtod's bits: 64 and 200,000 characters, 1000 significant digits
     * on either side of a rounding boundary, 100,000 leading zeros */
    n = put(text_buf, 0, "G_SOL 1.");
    for (k = 0; k < 61; k++) text_buf[n++] = '0';
    memcpy(p, start, sizeof p);
    CHECK(parse_exact(text_buf, n, p, &line, &fl) == GAIT_OK && p[16] == 1.0);
    text_buf[n++] = '0';
    CHECK(parse_exact(text_buf, n, p, &line, &fl) == GAIT_OK && p[16] == 1.0);
    for (k = 0; k < 200000; k++) text_buf[n++] = k % 7 ? '0' : '3';
    CHECK(parse_exact(text_buf, n, p, &line, &fl) == GAIT_OK);
    text_buf[n] = '\0';
    CHECK(p[16] == strtod(text_buf + 6, NULL));
    {
        /* 1 + 2^-53 is halfway between 1 and the next double: its 54 digits
         * round to even (1), any nonzero digit after them rounds up */
        static const char half[] = "1.00000000000000011102230246251565404236316680908203125";
        char num[1200];
        double v, w;
        for (k = 0; k < 3; k++) {
            size_t m = strlen(half);
            memcpy(num, half, m);
            while (m < 1100) num[m++] = '0';
            if (k == 1) num[m - 1] = '1';
            if (k == 2) num[54] = '4', memset(num + 55, '9', m - 55); /* just below */
            num[m] = '\0';
            n = put(text_buf, 0, "G_SOL ");
            n = put(text_buf, n, num);
            v = strtod(num, NULL);
            CHECK(parse_exact(text_buf, n, p, &line, &fl) == GAIT_OK);
            CHECK(memcmp(&p[16], &v, sizeof v) == 0);
            gait_env_default(&e);
            CHECK(gait_env_set(&e, "load", num) == GAIT_OK);
            w = e.load;
            CHECK(memcmp(&w, &v, sizeof v) == 0);
        }
        CHECK(strtod(num, NULL) == 1.0 && p[16] == 1.0); /* k = 2 rounds down */
        /* 2^-1075, halfway between 0 and the smallest denormal: all its 751
         * significant digits decide (ties to even: 0); one more nonzero
         * digit far behind them rounds up */
        {
            static const char tiny[] =
                "2.4703282292062327208828439643411068618252990130716238221279284125033775363510437"
                "593264991818081799618989828234772285886546332835517796989819938739800539093906315"
                "035659515570226392290858392449105184435931802849936536152500319370457678249219365"
                "623669863658480757001585769269903706311928279558551332927834338409351978015531246"
                "597263579574622766465272827220056374006485499977096599470454020828166226237857393"
                "450736339007967761930577506740176324673600968951340535537458516661134223766678604"
                "162159680461914467291840300530057530849048765391711386591646239524912623653881879"
                "636239373280423891018672348497668235089863388587925628302755995657524455507255189"
                "313690836254779186948667994968324049705821028513185451396213837722826145437693412"
                "532098591327667236328125";
            size_t m = strlen(tiny);
            memcpy(num, tiny, m);
            strcpy(num + m, "e-324");
            gait_env_default(&e);
            CHECK(gait_env_set(&e, "load", num) == GAIT_OK && e.load == 0.0);
            memcpy(num + m, "0000000000000001e-324", 22);
            CHECK(gait_env_set(&e, "load", num) == GAIT_OK && e.load == 4.9406564584124654e-324);
            CHECK(strtod(num, NULL) == e.load);
        }
    }
    n = put(text_buf, 0, "G_SOL 0.");
    for (k = 0; k < 100000; k++) text_buf[n++] = '0';
    n = put(text_buf, n, "2385e100001");
    CHECK(parse_exact(text_buf, n, p, &line, &fl) == GAIT_OK && p[16] == 2.385);
    n = put(text_buf, n, "0"); /* 10 times larger exponent: overflow */
    CHECK(parse_exact(text_buf, n, p, &line, &fl) == GAIT_EPARSE);
    CHECK(parse_exact("G_SOL 1 ", 7, p, &line, &fl) == GAIT_OK);
    CHECK(parse_exact("G_SOL", 5, p, &line, &fl) == GAIT_EPARSE && line == 1);
    CHECK(parse_exact("G_SOLX 1", 6, p, &line, &fl) == GAIT_EPARSE);
    CHECK(parse_exact("\n\n\nG_SOL 1e999\n", 15, p, &line, &fl) == GAIT_EPARSE && line == 4);

    failure_report(&fl, "parse");
    CHECK(failure_total(&fl) == 0);
    CHECK(t_ok > 1000);
    printf("info: hostile text: %ld parse inputs (%ld generated with known outcome), %ld "
           "failures\n", texts, t_ok, failure_total(&fl));
}

static void test_format_hostile(void)
{
    failure_log fl;
    rng r = {0xf0a7ull};
    double p[GAIT_NPARAM];
    char buf[64 + CANARY];
    size_t need, caps[6];
    int i, k, kind, line;
    memset(&fl, 0, sizeof fl);
    for (i = 0; i < 300; i++) {
        const char *why;
        kind = i % V_NKIND == V_NONFINITE ? V_EXTREME : i % V_NKIND;
        gen_params(&r, kind, p);
        need = gait_params_format(p, NULL, 0);
        caps[0] = (size_t)rng_int(&r, 64), caps[1] = need - 1, caps[2] = need;
        caps[3] = need + 1, caps[4] = (size_t)rng_int(&r, (int)need), caps[5] = i % 8;
        for (k = 0; k < 6; k++) {
            why = check_format_roundtrip(p, caps[k]);
            if (why && failure_add(&fl, why))
                printf("  format %s cap %lu: %s\n", kind_name[kind], (unsigned long)caps[k], why);
        }
    }
    /* caps 0..63 into a buffer with a canary right behind cap */
    gait_params_guess(p);
    need = gait_params_format(p, NULL, 0);
    for (k = 0; k < 64; k++) {
        memset(buf, 0x7e, sizeof buf);
        CHECK(gait_params_format(p, buf, (size_t)k) == need);
        for (i = k; i < (int)sizeof buf; i++)
            if ((unsigned char)buf[i] != 0x7e) break;
        CHECK(i == (int)sizeof buf);
        if (k > 0) CHECK(memchr(buf, '\0', (size_t)k) != NULL);
    }
    /* a non-finite vector formats (length exact) and does not parse back */
    for (i = 0; i < GAIT_NPARAM; i++) p[i] = i % 3 ? NAN : -INFINITY;
    need = gait_params_format(p, NULL, 0);
    {
        char *full = (char *)malloc(need + 1);
        double q[GAIT_NPARAM];
        if (full) {
            CHECK(gait_params_format(p, full, need + 1) == need && strlen(full) == need);
            gait_params_guess(q);
            CHECK(gait_params_parse(full, need, q, &line) == GAIT_EPARSE && line == 1);
            free(full);
        }
    }
    failure_report(&fl, "format");
    CHECK(failure_total(&fl) == 0);
}

static void test_env_set_hostile(void)
{
    static const char *const keys[] = {"incline", "load", "duration", "target_speed", "rtol",
                                       "atol", "h_init", "h_min", "h_max", "max_steps",
                                       "max_evals", "", "INCLINE", "incline ", " load",
                                       "loadx", "max_evals\n", "h", "duration=1", "rtol\t",
                                       "a_key_much_longer_than_any_field_of_the_env_struct"};
    static const char *const values[] = {"0.0873", "-0", "1e-300", " 5", "7", "1000", "1e3",
                                         "2147483647", "2147483648", "1.5", "0", "-1", "",
                                         " ", "abc", "1e999", "-1e999", "nan", "inf", "1x",
                                         "0x", "1 ", "1\n", "0x1p3", "+3", "1e-400",
                                         "99999999999999999999"};
    failure_log fl;
    gait_env e, before;
    int i, j;
    memset(&fl, 0, sizeof fl);
    for (i = 0; i < (int)(sizeof keys / sizeof keys[0]); i++)
        for (j = 0; j < (int)(sizeof values / sizeof values[0]); j++) {
            const char *why = check_env_set(keys[i], values[j]);
            if (why && failure_add(&fl, why))
                printf("  env_set(\"%s\", \"%s\"): %s\n", keys[i], values[j], why);
        }
    /* GAIT_EPARSE for a bad value, env unchanged */
    gait_env_default(&e);
    before = e;
    CHECK(gait_env_set(&e, "load", "heavy") == GAIT_EPARSE);
    CHECK(gait_env_set(&e, "incline", "nan") == GAIT_EPARSE);
    CHECK(gait_env_set(&e, "nope", "1") == GAIT_EINVAL);
    CHECK(memcmp(&e, &before, sizeof e) == 0);
    saw(GAIT_EPARSE);
    /* set, not range-checked: gait_env_check catches it */
    CHECK(gait_env_set(&e, "load", "-5") == GAIT_OK && e.load == -5.0);
    CHECK(gait_env_check(&e) == GAIT_EINVAL);
    failure_report(&fl, "env_set");
    CHECK(failure_total(&fl) == 0);
}

/* -------------------------------------------------------- determinism */

typedef struct det_job {
    const double *pa, *pb;
    const gait_env *env;
    gait_result ra[2], rb;
    int st;
} det_job;

static void *det_thread(void *arg)
{
    det_job *j = (det_job *)arg;
    memset(j->ra, 0x11, sizeof j->ra);
    memset(&j->rb, 0x22, sizeof j->rb);
    j->st = gait_eval(j->pa, j->env, &j->ra[0]);
    j->st |= gait_eval(j->pb, j->env, &j->rb);
    j->st |= gait_eval(j->pa, j->env, &j->ra[1]);
    return NULL;
}

static void test_determinism(void)
{
    rng r = {0xde7e12ull};
    double pa[GAIT_NPARAM], pb[GAIT_NPARAM], pc[GAIT_NPARAM];
    gait_env e;
    gait_result ref_a, ref_b, x;
    det_job jobs[4];
    pthread_t th[4];
    int n, i, created;

    gait_params_guess(pa);
    gait_params_default(pb);
    gen_params(&r, V_INSIDE, pc);
    gait_env_default(&e);
    e.duration = 0.1;
    e.max_evals = 20000;
    /* twice in a row, results prefilled with different bytes */
    memset(&ref_a, 0x00, sizeof ref_a);
    memset(&x, 0xff, sizeof x);
    CHECK(gait_eval(pa, &e, &ref_a) == GAIT_OK);
    CHECK(gait_eval(pa, &e, &x) == GAIT_OK);
    CHECK(memcmp(&ref_a, &x, sizeof x) == 0);
    CHECK(gait_eval(pb, &e, &ref_b) == GAIT_OK);
    /* after other vectors, including hostile ones (no hidden state) */
    gait_eval(pc, &e, &x);
    gen_params(&r, V_LOGRAND, pc);
    gait_eval(pc, &e, &x);
    gen_params(&r, V_NONFINITE, pc);
    gait_eval(pc, &e, &x);
    memset(&x, 0x5a, sizeof x);
    CHECK(gait_eval(pa, &e, &x) == GAIT_OK);
    CHECK(memcmp(&ref_a, &x, sizeof x) == 0);
    /* from 2 and then 4 threads at once */
    for (n = 2; n <= 4; n += 2) {
        created = 0;
        for (i = 0; i < n; i++) {
            jobs[i].pa = i % 2 ? pb : pa;
            jobs[i].pb = i % 2 ? pa : pb;
            jobs[i].env = &e;
            if (pthread_create(&th[i], NULL, det_thread, &jobs[i]) == 0) created++;
            else break;
        }
        CHECK(created == n);
        for (i = 0; i < created; i++) CHECK(pthread_join(th[i], NULL) == 0);
        for (i = 0; i < created; i++) {
            const gait_result *a = i % 2 ? &ref_b : &ref_a, *b = i % 2 ? &ref_a : &ref_b;
            CHECK(jobs[i].st == GAIT_OK);
            CHECK(memcmp(&jobs[i].ra[0], a, sizeof *a) == 0);
            CHECK(memcmp(&jobs[i].ra[1], a, sizeof *a) == 0);
            CHECK(memcmp(&jobs[i].rb, b, sizeof *b) == 0);
        }
    }
}

/* ------------------------------------------- fuzz regressions, corpus */

/* Replays every file of dir through the fuzz checks: `which` 'e' (eval), 'p'
 * (parse), 's' (spec: model text) or 0 (by the file name's prefix "eval" /
 * "parse" / "spec"). Returns the number of files, or -1 if dir cannot be
 * opened. */
static long replay_dir(const char *dir, int which, failure_log *fl)
{
    DIR *d = opendir(dir);
    struct dirent *de;
    long files = 0;
    if (!d) return -1;
    while ((de = readdir(d)) != NULL) {
        char path[1024];
        FILE *f;
        unsigned char *data;
        long len;
        int w = which;
        const char *why;
        if (de->d_name[0] == '.') continue;
        if (!w) w = strncmp(de->d_name, "eval", 4) == 0 ? 'e'
                    : strncmp(de->d_name, "parse", 5) == 0 ? 'p'
                    : strncmp(de->d_name, "spec", 4) == 0 ? 's'
                    : strncmp(de->d_name, "terrain", 7) == 0 ? 't' : 0;
        if (!w) continue;
        snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
        f = fopen(path, "rb");
        if (!f) continue;
        if (fseek(f, 0, SEEK_END) != 0 || (len = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
            fclose(f);
            continue;
        }
        data = (unsigned char *)malloc(len ? (size_t)len : 1);
        if (data && fread(data, 1, (size_t)len, f) == (size_t)len) {
            why = w == 'e' ? check_eval_input(data, (size_t)len)
                  : w == 's' ? check_spec_input(data, (size_t)len)
                  : w == 't' ? check_terrain_input(data, (size_t)len)
                             : check_parse_input(data, (size_t)len);
            if (why && failure_add(fl, why)) printf("  replay %s: %s\n", path, why);
            files++;
        }
        free(data);
        fclose(f);
    }
    closedir(d);
    return files;
}

static void test_fuzz_replay(void)
{
    static const struct {
        const char *dir;
        int which;
    } dirs[] = {{"tests/fuzz/regress", 0},
                {"tests/fuzz/corpus/eval", 'e'},
                {"tests/fuzz/corpus/parse", 'p'},
                {"tests/fuzz/corpus/spec", 's'},
                {"tests/fuzz/corpus/terrain", 't'}};
    failure_log fl;
    long n[5];
    int i;
    memset(&fl, 0, sizeof fl);
    for (i = 0; i < 5; i++) {
        char path[256];
        n[i] = replay_dir(dirs[i].dir, dirs[i].which, &fl);
        if (n[i] < 0) { /* run from build/ or tests/? */
            snprintf(path, sizeof path, "../%s", dirs[i].dir);
            n[i] = replay_dir(path, dirs[i].which, &fl);
        }
    }
    failure_report(&fl, "fuzz replay");
    CHECK(failure_total(&fl) == 0);
    if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[3] < 0 || n[4] < 0)
        printf("info: fuzz replay: tests/fuzz not found from the working directory, skipped\n");
    else
        printf("info: fuzz replay: %ld regression inputs, %ld + %ld + %ld + %ld seed inputs (eval, parse, "
               "spec, terrain), %ld failures\n", n[0], n[1], n[2], n[3], n[4], failure_total(&fl));
}

/* ------------------------------------------------------------- suite */

void test_hostile(void)
{
    double t0 = now_s();
    int i;
    memset(seen_status, 0, sizeof seen_status);
    test_status_strings();
    test_null_pointers();
    test_param_table_edges();
    test_model_hostile();
    test_integrator_hostile();
    test_eval_integrator_ends();
    test_eval_reproducers();
    test_eval_sweep();
    test_sim_hostile();
    test_parse_hostile();
    test_format_hostile();
    test_env_set_hostile();
    test_determinism();
    test_fuzz_replay();
    /* every status the library can return was provoked somewhere above */
    for (i = 0; i < 9; i++) {
        if (!seen_status[i]) printf("FAIL hostile: status %d never provoked\n", -i);
        CHECK(seen_status[i]);
    }
    printf("info: hostile suite: %.2f s\n", now_s() - t0);
}
