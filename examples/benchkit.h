/*
 * benchkit.h - what the two benchmark programs share: examples/bench.c (the
 * library through gait.h) and tests/bench_internal.c (the pieces of the
 * right-hand side, through src/gait_internal.h, which only src/ and tests/
 * include). CPU and wall clocks, medians, the state names, the settings and
 * the machine line, one timed evaluation, and the default gait run step by
 * step with its accepted steps recorded (a callback sees every step).
 * Header-only, static functions; tool-side code (it allocates and exits on
 * out of memory), never part of the library. The including file defines
 * _POSIX_C_SOURCE 200809L before its first #include (toolkit.h's clock).
 */
#ifndef GAIT_BENCHKIT_H
#define GAIT_BENCHKIT_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

#include "../gait.h"
#include "toolkit.h"

#define NS GAIT_NSTATE          /* 50 states */
#define Y_QD GAIT_NQ
#define Y_ACT (2 * GAIT_NQ)
#define Y_LCE (2 * GAIT_NQ + GAIT_NMUSCLE)

/* CPU time of the calling thread (s): unlike wall time it does not count the
 * time the thread waits for a core, so it is steadier on a loaded machine. */
static inline double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Percentile (0..100) of v[0..n-1], sorting v in place. */
static inline double percentile(double *v, long n, double pct)
{
    long i;
    if (n <= 0) return 0.0;
    qsort(v, (size_t)n, sizeof v[0], cmp_double);
    i = (long)floor(pct / 100.0 * (double)(n - 1) + 0.5);
    return v[i < 0 ? 0 : i >= n ? n - 1 : i];
}

typedef struct stats { double med, min, max; } stats;

static inline stats summarize(double *v, int n)
{
    stats s;
    s.min = percentile(v, n, 0.0);
    s.max = percentile(v, n, 100.0);
    s.med = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return s;
}

static inline double rel_err(double x, double ref)
{
    return fabs(x - ref) / (fabs(ref) > 0.0 ? fabs(ref) : 1.0);
}

static inline void *xmalloc(size_t n)
{
    void *p = malloc(n);
    if (!p) {
        fprintf(stderr, "bench: out of memory (%lu bytes)\n", (unsigned long)n);
        exit(1);
    }
    return p;
}

/* State names: q[9], qdot[9], activation[16], l_CE[16]. */
static char state_name[NS][24];

static inline void init_state_names(void)
{
    static const char *q[GAIT_NQ] = {"x", "y", "trunk_lean", "hip_r", "knee_r",
                                     "ankle_r", "hip_l", "knee_l", "ankle_l"};
    static const char *mus[8] = {"ILPSO", "GMAX", "HAMS", "RF", "VAS", "GAS", "SOL", "TA"};
    int i;
    for (i = 0; i < GAIT_NQ; i++) {
        snprintf(state_name[i], sizeof state_name[i], "q.%s", q[i]);
        snprintf(state_name[Y_QD + i], sizeof state_name[0], "qdot.%s", q[i]);
    }
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        const char *leg = i < GAIT_MUSCLE_LEFT ? "r" : "l";
        snprintf(state_name[Y_ACT + i], sizeof state_name[0], "act.%s_%s", mus[i % 8], leg);
        snprintf(state_name[Y_LCE + i], sizeof state_name[0], "lCE.%s_%s", mus[i % 8], leg);
    }
}

static inline const char *end_name(int reason)
{
    static const char *names[] = {"running", "time", "fall", "range", "integrator", "budget"};
    return reason >= 0 && reason <= GAIT_END_BUDGET ? names[reason] : "?";
}

typedef struct bench_cfg {
    int quick, one;
    int runs;            /* timed runs of the default gait */
    double duration;     /* s, simulated time of every run */
    gait_env env;        /* default environment with that duration */
    double p[GAIT_NPARAM]; /* shipped gait */
} bench_cfg;

/* The settings after the options: one run in --quick, the shipped gait in
 * gait_env_default with the run's duration (1 s in --quick), the state names. */
static inline void bench_cfg_finish(bench_cfg *c)
{
    if (c->quick) c->runs = 1;
    gait_params_default(c->p);
    gait_env_default(&c->env);
    c->duration = c->quick ? 1.0 : c->env.duration;
    c->env.duration = c->duration;
    init_state_names();
}

static inline void print_machine(const bench_cfg *c)
{
    struct utsname u;
    FILE *f = fopen("/proc/loadavg", "r");
    double load = -1.0;
    printf("gait %s benchmark%s\n", gait_version(), c->quick ? " (--quick)" : "");
    printf("  machine      : %ld online cores, %s\n", sysconf(_SC_NPROCESSORS_ONLN),
           uname(&u) == 0 ? u.machine : "?");
#ifdef __VERSION__
    printf("  compiler     : %s\n", __VERSION__);
#endif
#ifdef __OPTIMIZE__
    printf("  build        : optimised\n");
#else
    printf("  build        : NOT optimised (-O0): figures are meaningless\n");
#endif
    if (f) {
        if (fscanf(f, "%lf", &load) == 1)
            printf("  load average : %.2f (1 min) at start%s\n", load,
                   load > 0.5 ? "  <- machine busy: timings are contended" : "");
        fclose(f);
    }
    printf("  workload     : gait_params_default(), gait_env_default(), duration %g s,"
           " rtol %g, atol %g\n", c->duration, c->env.rtol, c->env.atol);
}

/* Wall time (s) of one evaluation; its CPU time into *cpu if not NULL. */
static inline double time_eval(const double *p, const gait_env *env, gait_result *r,
                               double *cpu)
{
    double t0 = tk_now(), c0 = cpu_s(), t;
    gait_eval(p, env, r);
    t = tk_now() - t0;
    if (cpu) *cpu = cpu_s() - c0;
    return t;
}

/* The accepted steps of a recorded run: their sizes and which state
 * component limited each (gait_sim.ode.err_index). */
typedef struct step_record {
    long n, cap;
    double *h;                   /* accepted step sizes */
    long err_count[NS];          /* err_index histogram, accepted steps */
} step_record;

/* Called after every successful step of run_recorded, with whether it was a
 * right heel strike (the right leg entered stance). */
typedef void (*step_fn)(void *user, const gait_sim *sim, int right_hs);

static inline void record_step(step_record *rec, const gait_sim *sim)
{
    if (rec->n == rec->cap) {
        double *h;
        rec->cap = rec->cap ? 2 * rec->cap : 65536;
        h = realloc(rec->h, sizeof *h * (size_t)rec->cap);
        if (!h) {
            fprintf(stderr, "bench: out of memory\n");
            exit(1);
        }
        rec->h = h;
    }
    rec->h[rec->n++] = sim->ode.t - sim->ode.t_prev;
    if (sim->ode.err_index >= 0 && sim->ode.err_index < NS) rec->err_count[sim->ode.err_index]++;
}

/* Runs the default gait step by step; sim is left at the end of the run.
 * rec->h is malloc'd (the caller frees it). */
static inline void run_recorded(const bench_cfg *c, gait_sim *sim, step_record *rec,
                                step_fn on_step, void *user)
{
    int prev_mode = -1;
    memset(rec, 0, sizeof *rec);
    gait_sim_init(sim, c->p, &c->env);
    prev_mode = sim->mode[0];
    for (;;) {
        int st = gait_sim_step(sim), right_hs;
        if (sim->ode.steps > rec->n) record_step(rec, sim);
        right_hs = prev_mode != GAIT_MODE_STANCE && sim->mode[0] == GAIT_MODE_STANCE;
        prev_mode = sim->mode[0];
        if (st != GAIT_OK) break;
        if (on_step) on_step(user, sim, right_hs);
    }
}

#endif /* GAIT_BENCHKIT_H */
