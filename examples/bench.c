/*
 * bench.c - how fast is one evaluation, where does the time go, and why.
 *
 * Prints one report (docs/performance.md explains every figure):
 *   1. evaluation time of the shipped gait in the default environment
 *      (median, min, max of several runs after a warm-up) and the real-time
 *      factor;
 *   2. throughput, evaluations per second, with 1 and 2 threads on a
 *      CMA-ES-like batch of perturbed design vectors;
 *   3. integrator statistics per simulated second and which state component
 *      limits the step (gait_sim.ode.err_index over accepted steps);
 *   4. stiffness: eigenvalues of a finite-difference Jacobian of the
 *      right-hand side at states sampled over one stride, and the step-size
 *      bound they impose on Dormand-Prince 5(4);
 *   5. where the time goes: ns per call of each piece of the right-hand side;
 *   6. accuracy against speed over integrator tolerances;
 *   7. memory: struct sizes and the peak stack use of gait_eval.
 *
 * Options: --quick (smoke run: 1 s simulated, 1 run each, no sweep, no
 * stiffness analysis), --one (a single evaluation, for callgrind), --runs N.
 *
 * Uses the internal declarations of src/gait_internal.h (included by a path
 * relative to this file) to time the pieces of the right-hand side, so it must
 * be linked with a libgait.a built from the same sources.
 */
#define _POSIX_C_SOURCE 200809L

#include <complex.h>
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

#include "../gait.h"
#include "../src/gait_internal.h"
#include "toolkit.h"

#define NS GAIT_NSTATE          /* 50 states */
#define Y_QD GAIT_NQ
#define Y_ACT (2 * GAIT_NQ)
#define Y_LCE (2 * GAIT_NQ + GAIT_NMUSCLE)
#define MAX_SNAP 64             /* sampled states */
#define SNAP_DT 0.05            /* s, sampling interval along the stride */
#define STRIDE_AFTER 2.0        /* s, first right heel strike looked for */
#define STRIDE_FALLBACK 5.0     /* s, sample by time if no heel strike by then */
#define BATCH_FULL 16           /* perturbed vectors per throughput batch */
#define BATCH_QUICK 4
#define PERTURB_REL 0.02        /* sigma = 0.02 max(|p|, 0.05 (upper - lower)) */
#define PERTURB_RANGE 0.05
#define SEED 0x5eedC0FFEEULL
#define STACK_BYTES (1u << 20)  /* thread stack for the stack-depth probe */
#define STACK_PATTERN 0xA5
#define SWEEP_RUNS 3            /* timed runs per tolerance of the sweep */
#define REF_RTOL 1e-9
#define REF_ATOL 1e-10
#define REF_HMIN 1e-14          /* s; the default 1e-9 stops rtol 1e-9 early */
#define NTOL 5

/* ================================================================ helpers */

/* CPU time of the calling thread (s): unlike wall time it does not count the
 * time the thread waits for a core, so it is steadier on a loaded machine. */
static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Percentile (0..100) of v[0..n-1], sorting v in place. */
static double percentile(double *v, long n, double pct)
{
    long i;
    if (n <= 0) return 0.0;
    qsort(v, (size_t)n, sizeof v[0], cmp_double);
    i = (long)floor(pct / 100.0 * (double)(n - 1) + 0.5);
    return v[i < 0 ? 0 : i >= n ? n - 1 : i];
}

typedef struct stats { double med, min, max; } stats;

static stats summarize(double *v, int n)
{
    stats s;
    s.min = percentile(v, n, 0.0);
    s.max = percentile(v, n, 100.0);
    s.med = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return s;
}

static double rel_err(double x, double ref)
{
    return fabs(x - ref) / (fabs(ref) > 0.0 ? fabs(ref) : 1.0);
}

static void *xmalloc(size_t n)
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

static void init_state_names(void)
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

static const char *end_name(int reason)
{
    static const char *names[] = {"running", "time", "fall", "range", "integrator", "budget"};
    return reason >= 0 && reason <= GAIT_END_BUDGET ? names[reason] : "?";
}

/* ========================================================== settings */

typedef struct bench_cfg {
    int quick, one;
    int runs;            /* timed runs of the default gait */
    double duration;     /* s, simulated time of every run */
    gait_env env;        /* default environment with that duration */
    double p[GAIT_NPARAM]; /* shipped gait */
} bench_cfg;

static void print_machine(const bench_cfg *c)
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
    printf("  bench.c      : optimised build\n");
#else
    printf("  bench.c      : NOT optimised (-O0): figures are meaningless\n");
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

/* ======================================================= 1. eval time */

/* Wall time (s) of one evaluation; its CPU time into *cpu if not NULL. */
static double time_eval(const double *p, const gait_env *env, gait_result *r, double *cpu)
{
    double t0 = tk_now(), c0 = cpu_s(), t;
    gait_eval(p, env, r);
    t = tk_now() - t0;
    if (cpu) *cpu = cpu_s() - c0;
    return t;
}

/* Returns the median CPU time (s) of one evaluation. */
static double bench_eval_time(const bench_cfg *c, gait_result *r)
{
    double t[64], u[64];
    int i, n = c->runs;
    stats s, sc;
    time_eval(c->p, &c->env, r, NULL); /* warm-up: caches, page faults, frequency */
    for (i = 0; i < n; i++) t[i] = time_eval(c->p, &c->env, r, &u[i]);
    s = summarize(t, n);
    sc = summarize(u, n);
    printf("\n1. Evaluation time, one core (%d run%s after a warm-up)\n", n, n > 1 ? "s" : "");
    printf("  result             : objective %.10g, speed %.4f m/s, end %s at %g s\n",
           r->objective, r->speed, end_name(r->end_reason), r->t_end);
    printf("  wall time          : median %.1f ms, min %.1f ms, max %.1f ms\n",
           1e3 * s.med, 1e3 * s.min, 1e3 * s.max);
    printf("  CPU time           : median %.1f ms (thread CPU clock; wall / CPU = %.2f:"
           " above ~1.05 the machine was busy)\n", 1e3 * sc.med, s.med / sc.med);
    printf("  real-time factor   : %.2f simulated s per wall s (median wall time)\n",
           r->t_end / s.med);
    printf("  time per derivative: %.0f ns wall, %.0f ns CPU"
           " (median time / %ld derivative calls)\n", 1e9 * s.med / (double)r->evals,
           1e9 * sc.med / (double)r->evals, r->evals);
    return sc.med;
}

/* =================================================== 2. throughput */

/* splitmix64: a small, fixed, portable generator. */
static unsigned long long rng_next(unsigned long long *s)
{
    unsigned long long z = (*s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

static double rng_uniform(unsigned long long *s)
{
    return ((double)(rng_next(s) >> 11) + 0.5) / 9007199254740992.0; /* (0, 1) */
}

static double rng_normal(unsigned long long *s)
{
    double u = rng_uniform(s), v = rng_uniform(s);
    return sqrt(-2.0 * log(u)) * cos(2.0 * GAIT_PI * v);
}

/* Vector 0 is the default; the others perturb each free variable (lower <
 * upper) by N(0, sigma^2), clamped to its bounds. */
static void make_batch(const double *p0, int n, double (*vec)[GAIT_NPARAM])
{
    unsigned long long seed = SEED;
    int k, i;
    for (k = 0; k < n; k++)
        for (i = 0; i < GAIT_NPARAM; i++) {
            double lo = gait_param_lower(i), hi = gait_param_upper(i), x = p0[i];
            double sig = PERTURB_REL * fmax(fabs(x), PERTURB_RANGE * (hi - lo));
            if (k > 0 && hi > lo) x = fmin(hi, fmax(lo, x + sig * rng_normal(&seed)));
            vec[k][i] = x;
        }
}

typedef struct batch_job {
    const double (*vec)[GAIT_NPARAM];
    const gait_env *env;
    gait_result *res;
    int n, next;
    pthread_mutex_t lock;
} batch_job;

static void *batch_worker(void *arg)
{
    batch_job *j = arg;
    for (;;) {
        int i;
        pthread_mutex_lock(&j->lock);
        i = j->next++;
        pthread_mutex_unlock(&j->lock);
        if (i >= j->n) return NULL;
        gait_eval(j->vec[i], j->env, &j->res[i]);
    }
}

/* Wall time (s) of the batch on nthread threads (<= 2). */
static double run_batch(batch_job *j, int nthread)
{
    pthread_t th[2];
    double t0;
    int i, started = 0;
    j->next = 0;
    t0 = tk_now();
    for (i = 0; i < nthread; i++)
        if (pthread_create(&th[i], NULL, batch_worker, j) == 0) started++;
    if (started == 0) batch_worker(j);
    for (i = 0; i < started; i++) pthread_join(th[i], NULL);
    return tk_now() - t0;
}

static void bench_throughput(const bench_cfg *c)
{
    int n = c->quick ? BATCH_QUICK : BATCH_FULL, i, same = 1, fell = 0;
    double (*vec)[GAIT_NPARAM] = xmalloc(sizeof(double[GAIT_NPARAM]) * (size_t)n);
    gait_result *r1 = xmalloc(sizeof *r1 * (size_t)n), *r2 = xmalloc(sizeof *r2 * (size_t)n);
    batch_job j;
    double w1, w2, simt = 0.0;

    make_batch(c->p, n, vec);
    j.vec = (const double(*)[GAIT_NPARAM])vec;
    j.env = &c->env;
    j.n = n;
    pthread_mutex_init(&j.lock, NULL);
    j.res = r1;
    w1 = run_batch(&j, 1);
    j.res = r2;
    w2 = run_batch(&j, 2);
    pthread_mutex_destroy(&j.lock);
    for (i = 0; i < n; i++) {
        same &= memcmp(&r1[i], &r2[i], sizeof r1[i]) == 0;
        fell += r1[i].end_reason != GAIT_END_TIME;
        simt += r1[i].t_end;
    }
    printf("\n2. Throughput on a batch of %d vectors (default + %d perturbed, sigma = %g"
           " max(|p_i|, %g (upper-lower)), seed %#llx)\n", n, n - 1, PERTURB_REL,
           PERTURB_RANGE, SEED);
    printf("  batch              : %d of %d ended early (fall/range), mean simulated %.2f s\n",
           fell, n, simt / n);
    printf("  1 thread           : %.2f evaluations/s (%.2f s wall, %.1f simulated s/s)\n",
           n / w1, w1, simt / w1);
    printf("  2 threads          : %.2f evaluations/s (%.2f s wall, %.1f simulated s/s)\n",
           n / w2, w2, simt / w2);
    printf("  speed-up           : %.2f x   results bit-identical across thread counts: %s\n",
           w1 / w2, same ? "yes" : "NO");
    free(vec);
    free(r1);
    free(r2);
}

/* =========================================== 3. integrator statistics */

/* A recorded state: the simulation there (for the controller's history) and
 * the inputs of each right-hand-side piece, for the stiffness analysis and
 * the timing loops. */
typedef struct snap {
    gait_sim *sim;
    double t, y[NS];
    double h_last;               /* s, the accepted step that ended here */
    int touch[2];
    gaitK_kin kin;
    gaitM_joints jnt;
    double tau[GAIT_NQ], fext[GAIT_NBODY][3];
} snap;

typedef struct step_record {
    long n, cap;
    double *h;                   /* accepted step sizes */
    long err_count[NS];          /* err_index histogram, accepted steps */
    snap snaps[MAX_SNAP];
    int nsnap;
    double stride_t0, stride_t1; /* s, sampled window; t1 < 0 if not closed */
    int by_time;                 /* no heel strike found: sampled by time */
} step_record;

/* Generalized forces and external loads exactly as gaitE_rhs_eval builds them. */
static void fill_inputs(snap *s)
{
    const gait_model *m = &s->sim->model;
    gaitE_eval_out o;
    int i, L, a;
    gaitE_rhs_eval(s->sim, s->t, s->y, &o);
    s->kin = o.kin;
    s->jnt = o.jnt;
    memset(s->fext, 0, sizeof s->fext);
    {
        double f[GAIT_NSPHERE][2], pt[GAIT_NSPHERE][2], fw[GAIT_NSPHERE][2];
        gaitC_contact(m, &s->kin, f, pt, fw);
        for (i = 0; i < GAIT_NSPHERE; i++) {
            int b = m->point_body[m->sphere_point[i]];
            double com[2];
            if (f[i][1] <= 0.0) continue;
            gaitK_point(&s->kin, b, m->body_com[b], com, NULL);
            s->fext[b][0] += fw[i][0];
            s->fext[b][1] += fw[i][1];
            s->fext[b][2] += (pt[i][0] - com[0]) * fw[i][1] - (pt[i][1] - com[1]) * fw[i][0];
        }
    }
    for (i = 0; i < 3; i++) s->tau[i] = 0.0;
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++)
            s->tau[GAIT_Q_HIP_R + 3 * L + a] = -(o.mus.torque[L][a] + o.limit[L][a]);
}

static void take_snap(step_record *rec, const gait_sim *sim)
{
    snap *s = &rec->snaps[rec->nsnap++];
    gait_frame f;
    s->sim = xmalloc(sizeof *s->sim);
    *s->sim = *sim;
    s->t = sim->ode.t;
    memcpy(s->y, sim->ode.y, sizeof s->y);
    s->h_last = sim->ode.t - sim->ode.t_prev;
    gait_sim_frame(sim, &f);
    s->touch[0] = f.touch[0];
    s->touch[1] = f.touch[1];
    fill_inputs(s);
}

/* Decides after each step whether to record it: in full mode every SNAP_DT
 * over the first stride (right heel strike to right heel strike) after
 * STRIDE_AFTER, in quick mode every SNAP_DT from the start. */
static void maybe_snap(step_record *rec, const gait_sim *sim, int right_hs, int quick,
                       double *next)
{
    double t = sim->ode.t;
    if (rec->nsnap >= MAX_SNAP || rec->stride_t1 >= 0.0) return;
    if (rec->stride_t0 < 0.0) {
        if (quick || (t >= STRIDE_AFTER && right_hs) || t >= STRIDE_FALLBACK) {
            rec->stride_t0 = t;
            rec->by_time = !quick && !right_hs;
            *next = quick ? SNAP_DT : t;
        }
        if (rec->stride_t0 < 0.0) return;
    } else if (!quick && (right_hs || (rec->by_time && t - rec->stride_t0 > 1.2))) {
        rec->stride_t1 = t;
        return;
    }
    if (t >= *next) {
        take_snap(rec, sim);
        *next += SNAP_DT;
    }
}

static void record_step(step_record *rec, const gait_sim *sim)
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

/* Runs the default gait step by step; sim is left at the end of the run. */
static void run_recorded(const bench_cfg *c, gait_sim *sim, step_record *rec)
{
    double next = 0.0;
    int prev_mode = -1;
    memset(rec, 0, sizeof *rec);
    rec->stride_t0 = rec->stride_t1 = -1.0;
    gait_sim_init(sim, c->p, &c->env);
    prev_mode = sim->mode[0];
    for (;;) {
        int st = gait_sim_step(sim), right_hs;
        if (sim->ode.steps > rec->n) record_step(rec, sim);
        right_hs = prev_mode != GAIT_MODE_STANCE && sim->mode[0] == GAIT_MODE_STANCE;
        prev_mode = sim->mode[0];
        if (st != GAIT_OK) break;
        maybe_snap(rec, sim, right_hs, c->quick, &next);
    }
}

static void print_err_histogram(const step_record *rec)
{
    long total = 0, shown = 0, grp[4] = {0, 0, 0, 0};
    int order[NS], i, j, k;
    for (i = 0; i < NS; i++) {
        order[i] = i;
        total += rec->err_count[i];
        grp[i < Y_QD ? 0 : i < Y_ACT ? 1 : i < Y_LCE ? 2 : 3] += rec->err_count[i];
    }
    for (i = 1; i < NS; i++) /* insertion sort, descending count */
        for (j = i; j > 0 && rec->err_count[order[j]] > rec->err_count[order[j - 1]]; j--) {
            k = order[j];
            order[j] = order[j - 1];
            order[j - 1] = k;
        }
    if (total == 0) return;
    printf("  step limited by    : (err_index over accepted steps: the component with the"
           " largest scaled error)\n");
    for (i = 0; i < 12 && rec->err_count[order[i]] * 200 >= total; i++) {
        printf("      %-16s %5.1f %%\n", state_name[order[i]],
               100.0 * (double)rec->err_count[order[i]] / (double)total);
        shown += rec->err_count[order[i]];
    }
    printf("      %-16s %5.1f %%\n", "(others)", 100.0 * (double)(total - shown) / (double)total);
    printf("    by group         : q %.1f %%, qdot %.1f %%, activation %.1f %%, l_CE %.1f %%\n",
           100.0 * grp[0] / total, 100.0 * grp[1] / total, 100.0 * grp[2] / total,
           100.0 * grp[3] / total);
}

/* Returns the mean accepted step (s). */
static double bench_integrator(const bench_cfg *c, gait_sim *sim, step_record *rec)
{
    double T, *h, mean;
    long n;
    run_recorded(c, sim, rec);
    T = sim->ode.t;
    n = rec->n > 1 ? rec->n - 1 : rec->n; /* the last step is clipped to t_end */
    mean = T / (double)sim->ode.steps;
    h = xmalloc(sizeof *h * (size_t)(n > 0 ? n : 1));
    memcpy(h, rec->h, sizeof *h * (size_t)n);
    printf("\n3. Integrator (Dormand-Prince 5(4)), default gait, per simulated second\n");
    printf("  accepted steps     : %.0f /s (%ld in %g s)\n", sim->ode.steps / T, sim->ode.steps, T);
    printf("  rejected steps     : %.0f /s (%.1f %% of attempts)\n", sim->ode.rejected / T,
           100.0 * sim->ode.rejected / (double)(sim->ode.steps + sim->ode.rejected));
    printf("  derivative calls   : %.0f /s (%ld)\n", sim->ode.evals / T, sim->ode.evals);
    printf("  step size          : mean %.1f us; 5th pct %.1f us, median %.1f us,"
           " 95th pct %.1f us, max %.1f us\n", 1e6 * mean, 1e6 * percentile(h, n, 5.0),
           1e6 * percentile(h, n, 50.0), 1e6 * percentile(h, n, 95.0),
           1e6 * percentile(h, n, 100.0));
    print_err_histogram(rec);
    free(h);
    return mean;
}

/* ===================================================== 4. stiffness */

/* DOPRI5 stability polynomial R(z) (Hairer & Wanner II, sec. IV.2). */
static double complex dopri_R(double complex z)
{
    return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6 + z * (1.0 / 24 + z * (1.0 / 120 + z / 600)))));
}

/* First r > 0 with |R(r e^{i theta})| > 1 (scan, then bisection). */
static double stability_radius(double theta)
{
    double complex d = cexp(I * theta);
    double lo = 0.0, hi = 0.0, r;
    int k;
    for (r = 1e-3; r < 10.0; r += 1e-3)
        if (cabs(dopri_R(r * d)) > 1.0) {
            hi = r;
            lo = r - 1e-3;
            break;
        }
    if (hi == 0.0) return 10.0;
    for (k = 0; k < 60; k++) {
        double mid = 0.5 * (lo + hi);
        if (cabs(dopri_R(mid * d)) > 1.0) hi = mid;
        else lo = mid;
    }
    return lo;
}

/* Balancing (Parlett & Reinsch 1969; EISPACK balanc), 1-based a[1..n][1..n]. */
static void balance(double a[][NS + 1], int n)
{
    int done = 0, i, j;
    while (!done) {
        done = 1;
        for (i = 1; i <= n; i++) {
            double r = 0.0, c = 0.0, f = 1.0, g, s;
            for (j = 1; j <= n; j++)
                if (j != i) {
                    c += fabs(a[j][i]);
                    r += fabs(a[i][j]);
                }
            if (c == 0.0 || r == 0.0) continue;
            s = c + r;
            for (g = r / 2.0; c < g; c *= 4.0) f *= 2.0;
            for (g = r * 2.0; c > g; c /= 4.0) f /= 2.0;
            if ((c + r) / f < 0.95 * s) {
                done = 0;
                for (j = 1; j <= n; j++) a[i][j] /= f;
                for (j = 1; j <= n; j++) a[j][i] *= f;
            }
        }
    }
}

/* Reduction to upper Hessenberg form by stabilised elementary similarity
 * transformations (EISPACK elmhes); the multipliers are then cleared. */
static void hessenberg(double a[][NS + 1], int n)
{
    int m, i, j;
    for (m = 2; m < n; m++) {
        double x = 0.0, y;
        int piv = m;
        for (j = m; j <= n; j++)
            if (fabs(a[j][m - 1]) > fabs(x)) {
                x = a[j][m - 1];
                piv = j;
            }
        if (piv != m) {
            for (j = m - 1; j <= n; j++) { y = a[piv][j]; a[piv][j] = a[m][j]; a[m][j] = y; }
            for (j = 1; j <= n; j++) { y = a[j][piv]; a[j][piv] = a[j][m]; a[j][m] = y; }
        }
        if (x == 0.0) continue;
        for (i = m + 1; i <= n; i++) {
            y = a[i][m - 1];
            if (y == 0.0) continue;
            y /= x;
            a[i][m - 1] = 0.0;
            for (j = m; j <= n; j++) a[i][j] -= y * a[m][j];
            for (j = 1; j <= n; j++) a[j][m] += y * a[j][i];
        }
    }
}

/* One Francis double-shift QR sweep on rows/columns l..nn (EISPACK hqr).
 * x, y, w define the shifts. */
static void francis_sweep(double a[][NS + 1], int l, int nn, double x, double y, double w)
{
    double p = 0.0, q = 0.0, r = 0.0, s, z, u, v;
    int m, i, j, k;
    for (m = nn - 2; m >= l; m--) { /* look for two small subdiagonals */
        z = a[m][m];
        r = x - z;
        s = y - z;
        p = (r * s - w) / a[m + 1][m] + a[m][m + 1];
        q = a[m + 1][m + 1] - z - r - s;
        r = a[m + 2][m + 1];
        s = fabs(p) + fabs(q) + fabs(r);
        p /= s;
        q /= s;
        r /= s;
        if (m == l) break;
        u = fabs(a[m][m - 1]) * (fabs(q) + fabs(r));
        v = fabs(p) * (fabs(a[m - 1][m - 1]) + fabs(z) + fabs(a[m + 1][m + 1]));
        if (u <= DBL_EPSILON * v) break;
    }
    for (i = m + 2; i <= nn; i++) {
        a[i][i - 2] = 0.0;
        if (i != m + 2) a[i][i - 3] = 0.0;
    }
    for (k = m; k <= nn - 1; k++) { /* chase the bulge with 3x3 reflectors */
        if (k != m) {
            p = a[k][k - 1];
            q = a[k + 1][k - 1];
            r = k != nn - 1 ? a[k + 2][k - 1] : 0.0;
            x = fabs(p) + fabs(q) + fabs(r);
            if (x != 0.0) {
                p /= x;
                q /= x;
                r /= x;
            }
        }
        s = sqrt(p * p + q * q + r * r);
        if (p < 0.0) s = -s;
        if (s == 0.0) continue;
        if (k == m) {
            if (l != m) a[k][k - 1] = -a[k][k - 1];
        } else {
            a[k][k - 1] = -s * x;
        }
        p += s;
        x = p / s;
        y = q / s;
        z = r / s;
        q /= p;
        r /= p;
        for (j = k; j <= nn; j++) {
            p = a[k][j] + q * a[k + 1][j];
            if (k != nn - 1) {
                p += r * a[k + 2][j];
                a[k + 2][j] -= p * z;
            }
            a[k + 1][j] -= p * y;
            a[k][j] -= p * x;
        }
        for (i = l; i <= (nn < k + 3 ? nn : k + 3); i++) {
            p = x * a[i][k] + y * a[i][k + 1];
            if (k != nn - 1) {
                p += z * a[i][k + 2];
                a[i][k + 2] -= p * r;
            }
            a[i][k + 1] -= p * q;
            a[i][k] -= p;
        }
    }
}

/* All eigenvalues of an upper Hessenberg matrix (EISPACK hqr: Francis double
 * shift QR with deflation and exceptional shifts). Returns 0, or -1 if an
 * eigenvalue did not converge in 60 iterations. a is destroyed. */
static int hqr(double a[][NS + 1], int n, double complex *lam)
{
    double anorm = 0.0, t = 0.0;
    int nn = n, i, j, l, its;
    for (i = 1; i <= n; i++)
        for (j = i > 1 ? i - 1 : 1; j <= n; j++) anorm += fabs(a[i][j]);
    while (nn >= 1) {
        its = 0;
        do {
            double x, y, w;
            for (l = nn; l >= 2; l--) { /* a small subdiagonal splits the matrix */
                double s = fabs(a[l - 1][l - 1]) + fabs(a[l][l]);
                if (s == 0.0) s = anorm;
                if (fabs(a[l][l - 1]) <= DBL_EPSILON * s) {
                    a[l][l - 1] = 0.0;
                    break;
                }
            }
            x = a[nn][nn];
            if (l == nn) { /* one root */
                lam[--nn] = x + t;
                continue;
            }
            y = a[nn - 1][nn - 1];
            w = a[nn][nn - 1] * a[nn - 1][nn];
            if (l == nn - 1) { /* two roots of the trailing 2x2 block */
                double p = 0.5 * (y - x), q = p * p + w, z = sqrt(fabs(q));
                x += t;
                if (q >= 0.0) {
                    z = p + (p >= 0.0 ? z : -z);
                    lam[nn - 2] = x + z;
                    lam[nn - 1] = z != 0.0 ? x - w / z : x + z;
                } else {
                    lam[nn - 2] = (x + p) + I * z;
                    lam[nn - 1] = (x + p) - I * z;
                }
                nn -= 2;
                continue;
            }
            if (its == 60) return -1;
            if (its > 0 && its % 10 == 0) { /* exceptional shift */
                double s;
                t += x;
                for (i = 1; i <= nn; i++) a[i][i] -= x;
                s = fabs(a[nn][nn - 1]) + fabs(a[nn - 1][nn - 2]);
                x = y = 0.75 * s;
                w = -0.4375 * s * s;
            }
            its++;
            francis_sweep(a, l, nn, x, y, w);
        } while (l < nn - 1);
    }
    return 0;
}

/* Eigenvector of J for eigenvalue lam by inverse iteration (complex LU with
 * partial pivoting). Returns the relative residual |Jv - lam v| / |J|_F. */
static double eigvec(const double J[NS][NS], double complex lam, double complex *v)
{
    static double complex B[NS][NS];
    double complex w[NS];
    int piv[NS], i, j, k, it;
    double norm = 0.0, res = 0.0, vn;
    for (i = 0; i < NS; i++)
        for (j = 0; j < NS; j++) norm += J[i][j] * J[i][j];
    norm = sqrt(norm);
    for (i = 0; i < NS; i++) {
        for (j = 0; j < NS; j++) B[i][j] = J[i][j];
        B[i][i] -= lam * (1.0 + 1e-12);
    }
    for (k = 0; k < NS; k++) { /* LU, B = P L U in place */
        int p = k;
        for (i = k + 1; i < NS; i++)
            if (cabs(B[i][k]) > cabs(B[p][k])) p = i;
        piv[k] = p;
        for (j = 0; j < NS; j++) { double complex s = B[k][j]; B[k][j] = B[p][j]; B[p][j] = s; }
        if (cabs(B[k][k]) < DBL_EPSILON * norm) B[k][k] = DBL_EPSILON * norm;
        for (i = k + 1; i < NS; i++) {
            B[i][k] /= B[k][k];
            for (j = k + 1; j < NS; j++) B[i][j] -= B[i][k] * B[k][j];
        }
    }
    for (i = 0; i < NS; i++) v[i] = 1.0;
    for (it = 0; it < 4; it++) {
        for (k = 0; k < NS; k++) { double complex s = v[k]; v[k] = v[piv[k]]; v[piv[k]] = s; }
        for (i = 0; i < NS; i++)
            for (j = 0; j < i; j++) v[i] -= B[i][j] * v[j];
        for (i = NS - 1; i >= 0; i--) {
            for (j = i + 1; j < NS; j++) v[i] -= B[i][j] * v[j];
            v[i] /= B[i][i];
        }
        for (vn = 0.0, i = 0; i < NS; i++) vn += creal(v[i] * conj(v[i]));
        for (vn = sqrt(vn), i = 0; i < NS; i++) v[i] /= vn;
    }
    for (i = 0; i < NS; i++) {
        w[i] = -lam * v[i];
        for (j = 0; j < NS; j++) w[i] += J[i][j] * v[j];
        res += creal(w[i] * conj(w[i]));
    }
    return sqrt(res) / norm;
}

/* Central-difference Jacobian of the right-hand side at a recorded state. */
static void jacobian(const snap *s, double J[NS][NS])
{
    gaitE_eval_out op, om;
    double y[NS];
    int i, j;
    memcpy(y, s->y, sizeof y);
    for (j = 0; j < NS; j++) {
        double typ = j < Y_ACT ? 0.1 : 0.01, d = 1e-6 * fmax(fabs(y[j]), typ);
        y[j] = s->y[j] + d;
        gaitE_rhs_eval(s->sim, s->t, y, &op);
        y[j] = s->y[j] - d;
        gaitE_rhs_eval(s->sim, s->t, y, &om);
        y[j] = s->y[j];
        for (i = 0; i < NS; i++) J[i][j] = (op.dy[i] - om.dy[i]) / (2.0 * d);
    }
}

typedef struct spectrum {
    int ok;
    double rho;                  /* 1/s, max |lambda| */
    double complex most_neg;     /* eigenvalue with the most negative real part */
    double complex limiting;     /* eigenvalue giving the smallest stable h */
    double h_real;               /* s, x_R / rho (real-axis bound) */
    double h_ray;                /* s, min over Re < 0 of r(arg lambda) / |lambda| */
    double max_re;               /* 1/s, largest real part (growth rate) */
    int n_growing;               /* eigenvalues with Re > 0.01 1/s */
    double trace_err;            /* |sum lambda - trace J| / sum |J_ii| */
} spectrum;

static spectrum analyse(const double J[NS][NS], double x_real)
{
    static double a[NS + 1][NS + 1];
    double complex lam[NS];
    double tr = 0.0, tra = 0.0;
    double complex sum = 0.0;
    spectrum sp;
    int i, j;
    memset(&sp, 0, sizeof sp);
    for (i = 0; i < NS; i++) {
        for (j = 0; j < NS; j++) a[i + 1][j + 1] = J[i][j];
        tr += J[i][i];
        tra += fabs(J[i][i]);
    }
    balance(a, NS);
    hessenberg(a, NS);
    if (hqr(a, NS, lam) != 0) return sp;
    sp.ok = 1;
    sp.h_ray = HUGE_VAL;
    sp.max_re = -HUGE_VAL;
    sp.most_neg = lam[0];
    for (i = 0; i < NS; i++) {
        double m = cabs(lam[i]), re = creal(lam[i]);
        sum += lam[i];
        if (m > sp.rho) sp.rho = m;
        if (re < creal(sp.most_neg)) sp.most_neg = lam[i];
        if (re > sp.max_re) sp.max_re = re;
        if (re > 0.01) sp.n_growing++;
        if (re < 0.0 && m > 0.0) {
            double h = stability_radius(carg(lam[i])) / m;
            if (h < sp.h_ray) {
                sp.h_ray = h;
                sp.limiting = lam[i];
            }
        }
    }
    sp.h_real = sp.rho > 0.0 ? x_real / sp.rho : HUGE_VAL;
    sp.trace_err = cabs(sum - tr) / (tra > 0.0 ? tra : 1.0);
    return sp;
}

static const char *phase_name(const snap *s)
{
    return s->touch[0] && s->touch[1] ? "double" : s->touch[0] ? "R stance"
         : s->touch[1] ? "L stance" : "flight";
}

static void print_lambda(const char *label, double complex l)
{
    printf("%s%.4g %c %.4gi 1/s", label, creal(l), cimag(l) < 0 ? '-' : '+', fabs(cimag(l)));
}

/* The three largest components of the eigenvector of lam: state index and
 * share of |v|^2. Returns the inverse-iteration residual. */
static double dominant(const double J[NS][NS], double complex lam, int idx[3], double pct[3])
{
    double complex v[NS];
    double share[NS], tot = 0.0, res = eigvec(J, lam, v);
    int k, i;
    for (i = 0; i < NS; i++) tot += share[i] = creal(v[i] * conj(v[i]));
    for (k = 0; k < 3; k++) {
        int b = 0;
        for (i = 1; i < NS; i++)
            if (share[i] > share[b]) b = i;
        idx[k] = b;
        pct[k] = 100.0 * share[b] / tot;
        share[b] = -1.0;
    }
    return res;
}

static void print_dominant(const char *label, const double J[NS][NS], double complex lam)
{
    int idx[3], k;
    double pct[3], res = dominant(J, lam, idx, pct);
    print_lambda(label, lam);
    printf("; eigenvector (residual %.1e):", res);
    for (k = 0; k < 3; k++) printf(" %s %.0f%%", state_name[idx[k]], pct[k]);
    printf("\n");
}

static void bench_stiffness(const step_record *rec, double h_mean)
{
    static double J[NS][NS], Jw[NS][NS];
    double x_real = stability_radius(GAIT_PI), rho_max = 0.0, h_min = HUGE_VAL, h_sum = 0.0,
           tr_max = 0.0;
    int i, worst = -1, nok = 0, idx[3];
    double pct[3];
    if (rec->nsnap == 0) {
        printf("\n4. Stiffness: no states recorded (the run ended before %g s)\n", STRIDE_AFTER);
        return;
    }
    printf("\n4. Stiffness along one stride (%s, t = %.3f..%.3f s, every %g s)\n",
           rec->by_time ? "no right heel strike found: by time"
                        : "right heel strike to right heel strike",
           rec->stride_t0, rec->stride_t1 >= 0.0 ? rec->stride_t1 : rec->snaps[rec->nsnap - 1].t,
           SNAP_DT);
    printf("  DOPRI5 real stability boundary: |R(x)| = 1 at x = %.4f, so h_stable = %.4f"
           " / |lambda|\n", -x_real, x_real);
    printf("  %7s %-9s %10s %11s %8s %8s %8s %4s  %s\n", "t (s)", "contact", "max|l| 1/s",
           "minRe l 1/s", "h_real", "h_ray", "h_taken", "grow", "stiffest mode (|v|^2 share)");
    printf("  %7s %-9s %10s %11s %8s %8s %8s %4s\n", "", "", "", "", "us", "us", "us", "");
    for (i = 0; i < rec->nsnap; i++) {
        const snap *s = &rec->snaps[i];
        spectrum sp;
        jacobian(s, J);
        sp = analyse((const double(*)[NS])J, x_real);
        if (!sp.ok) {
            printf("  %7.3f %-9s QR did not converge\n", s->t, phase_name(s));
            continue;
        }
        nok++;
        dominant((const double(*)[NS])J, sp.most_neg, idx, pct);
        printf("  %7.3f %-9s %10.4g %11.4g %8.1f %8.1f %8.1f %4d  %s %.0f%%, %s %.0f%%\n", s->t,
               phase_name(s), sp.rho, creal(sp.most_neg), 1e6 * sp.h_real, 1e6 * sp.h_ray,
               1e6 * s->h_last, sp.n_growing, state_name[idx[0]], pct[0], state_name[idx[1]],
               pct[1]);
        if (sp.rho > rho_max) {
            rho_max = sp.rho;
            worst = i;
            memcpy(Jw, J, sizeof J);
        }
        if (sp.h_ray < h_min) h_min = sp.h_ray;
        h_sum += sp.h_real;
        if (sp.trace_err > tr_max) tr_max = sp.trace_err;
    }
    if (worst < 0) return;
    {
        spectrum sp = analyse((const double(*)[NS])Jw, x_real);
        printf("  summary            : max |lambda| %.4g 1/s at t = %.3f s (%s); "
               "min h_stable (real axis) %.1f us, (ray) %.1f us\n", sp.rho, rec->snaps[worst].t,
               phase_name(&rec->snaps[worst]), 1e6 * sp.h_real, 1e6 * h_min);
        printf("  mean h_stable      : %.1f us (real axis, over %d states); measured mean step"
               " %.1f us = %.2f x h_stable(mean)\n", 1e6 * h_sum / nok, nok, 1e6 * h_mean,
               h_mean / (h_sum / nok));
        print_dominant("  most negative      : ", (const double(*)[NS])Jw, sp.most_neg);
        if (cabs(sp.limiting - sp.most_neg) > 1e-9 * sp.rho)
            print_dominant("  limiting (ray)     : ", (const double(*)[NS])Jw, sp.limiting);
        printf("  growing modes      : %d with Re > 0.01 1/s, largest Re %.3g 1/s "
               "(physical instability, not a step limit)\n", sp.n_growing, sp.max_re);
        printf("  eigen check        : max |sum(lambda) - trace(J)| / sum|J_ii| = %.1e\n", tr_max);
    }
}

/* ============================================== 5. where the time goes */

typedef void (*piece_fn)(const snap *s, volatile double *sink);

static void piece_kin(const snap *s, volatile double *sink)
{
    gaitK_kin k;
    gaitK_kinematics(&s->sim->model, s->y, s->y + Y_QD, &k);
    *sink += k.org[GAIT_BODY_FOOT_R][1];
}

static void piece_contact(const snap *s, volatile double *sink)
{
    double f[GAIT_NSPHERE][2], p[GAIT_NSPHERE][2], fw[GAIT_NSPHERE][2];
    *sink += gaitC_contact(&s->sim->model, &s->kin, f, p, fw) + f[0][1];
}

static void piece_muscles(const snap *s, volatile double *sink)
{
    gaitM_joints j;
    gaitM_out o;
    double lim[2][GAIT_NJ];
    gaitM_joints_from_kin(s->y, s->y + Y_QD, &s->kin, &j);
    gaitM_limits(&s->sim->model.spec, &j, lim);
    gaitM_eval(&s->sim->model, &j, s->y + Y_ACT, s->y + Y_LCE, &o);
    *sink += o.vce[0] + lim[0][0];
}

static void piece_reflex(const snap *s, volatile double *sink)
{
    double u[GAIT_NMUSCLE];
    gaitR_excitations(s->sim, s->t, u);
    *sink += u[0];
}

static void piece_activation(const snap *s, volatile double *sink)
{
    double acc = 0.0;
    int i;
    for (i = 0; i < GAIT_NMUSCLE; i++)
        acc += gaitM_activation_rate(&s->sim->model, 0.5, s->y[Y_ACT + i]);
    *sink += acc;
}

static void piece_aba(const snap *s, volatile double *sink)
{
    double qdd[GAIT_NQ];
    gaitK_aba(&s->sim->model, &s->kin, s->y + Y_QD, s->tau, (const double(*)[3])s->fext, 1, qdd);
    *sink += qdd[0];
}

static void piece_fd(const snap *s, volatile double *sink)
{
    double qdd[GAIT_NQ];
    gait_forward_dynamics(&s->sim->model, s->y, s->y + Y_QD, s->tau,
                          (const double(*)[3])s->fext, 1, qdd);
    *sink += qdd[0];
}

static void piece_rhs(const snap *s, volatile double *sink)
{
    gaitE_eval_out o;
    gaitE_rhs_eval(s->sim, s->t, s->y, &o);
    *sink += o.dy[0];
}

static void piece_signals(const snap *s, volatile double *sink)
{
    double sig[GAIT_NSIGNAL];
    gaitD_signals(&s->sim->model, s->y, sig);
    *sink += sig[0];
}

/* CPU ns per call: median over blocks, each block about block_s of CPU. */
static double time_piece(piece_fn f, const step_record *rec, int blocks, double block_s)
{
    volatile double sink = 0.0;
    double t[16], t0;
    long reps = 1, calls, r;
    int b, i;
    for (;;) { /* calibrate the repetitions of one block */
        t0 = cpu_s();
        for (r = 0; r < reps; r++)
            for (i = 0; i < rec->nsnap; i++) f(&rec->snaps[i], &sink);
        if (cpu_s() - t0 > 0.1 * block_s || reps > (1L << 30)) break;
        reps *= 2;
    }
    reps = (long)ceil((double)reps * block_s / fmax(cpu_s() - t0, 1e-9));
    calls = reps * rec->nsnap;
    for (b = 0; b < blocks; b++) {
        t0 = cpu_s();
        for (r = 0; r < reps; r++)
            for (i = 0; i < rec->nsnap; i++) f(&rec->snaps[i], &sink);
        t[b] = 1e9 * (cpu_s() - t0) / (double)calls;
    }
    return summarize(t, blocks).med;
}

/* The integrator alone: y' = -y, n = 50, steps capped at 0.1 ms. */
static int lin_rhs(double t, const double *y, double *dydt, void *user)
{
    int i;
    (void)t;
    (void)user;
    for (i = 0; i < NS; i++) dydt[i] = -y[i];
    return 0;
}

/* CPU ns per attempted step of gait_ode_step without its 6 derivative calls,
 * and per gait_ode_dense call; medians over blocks. */
static void time_dopri(int blocks, double *ns_attempt, double *ns_dense)
{
    int (*volatile f)(double, const double *, double *, void *) = lin_rhs;
    volatile double sink = 0.0;
    double ta[16], td[16], y0[NS], y[NS], dy[NS];
    gait_ode_options opt;
    gait_ode ode;
    int b, i;
    long k, attempts;
    gait_ode_options_default(&opt);
    opt.h_init = opt.h_max = 1e-4;
    for (i = 0; i < NS; i++) y0[i] = 1.0 + 0.01 * i;
    for (b = 0; b < blocks; b++) {
        double c0 = cpu_s(), tf;
        gait_ode_init(&ode, &opt, NS, 0.0, y0, lin_rhs, NULL);
        while (gait_ode_step(&ode, lin_rhs, NULL, 1.0) == GAIT_OK) {}
        attempts = ode.steps + ode.rejected;
        ta[b] = cpu_s() - c0;
        c0 = cpu_s();
        for (k = 0; k < ode.evals; k++) f(0.0, y0, dy, NULL);
        tf = cpu_s() - c0;
        ta[b] = 1e9 * (ta[b] - tf) / (double)attempts;
        c0 = cpu_s();
        for (k = 0; k < 100000; k++) {
            gait_ode_dense(&ode, ode.t_prev + 1e-5 * (double)(k % 10), y);
            sink += y[k % NS];
        }
        (void)sink; /* read: the stores must happen (clang: set but not used) */
        td[b] = 1e9 * (cpu_s() - c0) / 100000.0;
    }
    *ns_attempt = summarize(ta, blocks).med;
    *ns_dense = summarize(td, blocks).med;
}

static void bench_breakdown(const bench_cfg *c, const step_record *rec, const gait_sim *sim,
                            double t_eval)
{
    static const struct { const char *name; piece_fn f; } pieces[] = {
        {"gaitK_kinematics", piece_kin},
        {"gaitC_contact", piece_contact},
        {"gaitM_joints_from_kin+limits+eval", piece_muscles},
        {"gaitR_excitations", piece_reflex},
        {"16 x gaitM_activation_rate", piece_activation},
        {"gaitK_aba", piece_aba},
    };
    int np = (int)(sizeof pieces / sizeof pieces[0]), i, blocks = c->quick ? 3 : 5;
    double block_s = c->quick ? 0.02 : 0.1, sum = 0.0, t_rhs, t_sig, t_att, t_dense;
    double total_ns = 1e9 * t_eval, deriv_ns, extra_rhs, n_sig, n_att, n_dense, rest;
    if (rec->nsnap == 0) return;
    t_rhs = time_piece(piece_rhs, rec, blocks, block_s);
    {
        double t_fd = time_piece(piece_fd, rec, blocks, block_s);
        printf("\n  forward dynamics (gait_forward_dynamics: kinematics + ABA): %.0f ns,"
               " %.2f million calls/s\n", t_fd, 1e3 / t_fd);
    }
    t_sig = time_piece(piece_signals, rec, blocks, block_s);
    time_dopri(blocks, &t_att, &t_dense);
    printf("\n5. Where the time goes (CPU ns per call, median of %d block%s, %d recorded states"
           " in a loop)\n", blocks, blocks > 1 ? "s" : "", rec->nsnap);
    for (i = 0; i < np; i++) {
        double t = time_piece(pieces[i].f, rec, blocks, block_s);
        sum += t;
        printf("  %-34s: %7.0f ns  %5.1f %% of the rhs\n", pieces[i].name, t, 100.0 * t / t_rhs);
    }
    printf("  %-34s: %7.0f ns  %5.1f %% (assembly of tau, fext, dy)\n", "rest of gaitE_rhs_eval",
           t_rhs - sum, 100.0 * (t_rhs - sum) / t_rhs);
    printf("  %-34s: %7.0f ns\n", "gaitE_rhs_eval (whole)", t_rhs);
    printf("  %-34s: %7.0f ns  (delayed-signal sample)\n", "gaitD_signals", t_sig);
    printf("  %-34s: %7.0f ns  (without its 6 calls; y' = -y, n = 50)\n",
           "gait_ode_step, per attempt", t_att);
    printf("  %-34s: %7.0f ns\n", "gait_ode_dense", t_dense);
    /* The evaluation: integrator derivative calls, then the per-step work of
     * sim.c (one rhs per accepted step and per 100 Hz sample, signal samples
     * on the 0.5 ms grid and at each step end), then the remainder. */
    deriv_ns = (double)sim->ode.evals * t_rhs;
    extra_rhs = (double)sim->nsample; /* step ends use a cheaper partial evaluation */
    n_sig = (double)(sim->hist_count + sim->ode.steps);
    n_att = (double)(sim->ode.steps + sim->ode.rejected);
    n_dense = (double)(sim->hist_count + sim->nsample);
    rest = total_ns - deriv_ns - extra_rhs * t_rhs - n_sig * t_sig - n_att * t_att -
           n_dense * t_dense;
    printf("  evaluation (%.1f ms CPU, median) split:\n", 1e3 * t_eval);
    printf("    derivative calls of the integrator %9ld x rhs    = %7.1f ms %5.1f %%\n",
           sim->ode.evals, 1e-6 * deriv_ns, 100.0 * deriv_ns / total_ns);
    printf("    bookkeeping = eval - calls x rhs                      = %7.1f ms %5.1f %%,"
           " of which\n", 1e-6 * (total_ns - deriv_ns), 100.0 * (total_ns - deriv_ns) / total_ns);
    printf("      rhs at the 100 Hz samples           %9.0f x rhs = %7.1f ms %5.1f %%\n",
           extra_rhs, 1e-6 * extra_rhs * t_rhs, 100.0 * extra_rhs * t_rhs / total_ns);
    printf("      sensor signals                      %9.0f x sig = %7.1f ms %5.1f %%\n",
           n_sig, 1e-6 * n_sig * t_sig, 100.0 * n_sig * t_sig / total_ns);
    printf("      DOPRI5 arithmetic                   %9.0f x att = %7.1f ms %5.1f %%\n",
           n_att, 1e-6 * n_att * t_att, 100.0 * n_att * t_att / total_ns);
    printf("      dense output                        %9.0f x den = %7.1f ms %5.1f %%\n",
           n_dense, 1e-6 * n_dense * t_dense, 100.0 * n_dense * t_dense / total_ns);
    printf("      unaccounted (events, objective, cache misses in situ) = %7.1f ms %5.1f %%\n",
           1e-6 * rest, 100.0 * rest / total_ns);
    printf("  repeatable instruction counts: valgrind --tool=callgrind build/bench --one\n");
}

/* ============================================= 6. accuracy vs speed */

static void bench_sweep(const bench_cfg *c)
{
    static const double rtol[NTOL] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7};
    static const double atol[NTOL] = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
    gait_env e = c->env;
    gait_result ref, r;
    double t_ref, t[SWEEP_RUNS], u[SWEEP_RUNS];
    int i, k, runs = c->runs < SWEEP_RUNS ? c->runs : SWEEP_RUNS;

    e.rtol = REF_RTOL;
    e.atol = REF_ATOL;
    e.h_min = REF_HMIN;
    e.max_steps = 100000000L;
    e.max_evals = 1000000000L;
    t_ref = time_eval(c->p, &e, &ref, NULL);
    printf("\n6. Accuracy against speed (reference: rtol %g, atol %g, h_min %g s: objective %.10g,"
           " speed %.6f m/s, %.0f ms, end %s)\n", REF_RTOL, REF_ATOL, REF_HMIN, ref.objective,
           ref.speed, 1e3 * t_ref, end_name(ref.end_reason));
    printf("  %8s %8s %9s %9s %11s %11s %9s %9s %6s\n", "rtol", "atol", "steps/s", "evals/s",
           "rel.err obj", "rel.err v", "wall ms", "CPU ms", "end");
    for (k = 0; k < NTOL; k++) {
        int def = fabs(rtol[k] - c->env.rtol) <= 1e-12 * c->env.rtol &&
                  fabs(atol[k] - c->env.atol) <= 1e-12 * c->env.atol;
        e = c->env;
        e.rtol = rtol[k];
        e.atol = atol[k];
        for (i = 0; i < runs; i++) t[i] = time_eval(c->p, &e, &r, &u[i]);
        printf("  %8.0e %8.0e %9.0f %9.0f %11.2e %11.2e %9.1f %9.1f %6s%s\n", rtol[k],
               atol[k], r.steps / r.t_end, r.evals / r.t_end, rel_err(r.objective, ref.objective),
               rel_err(r.speed, ref.speed), 1e3 * summarize(t, runs).med,
               1e3 * summarize(u, runs).med, end_name(r.end_reason), def ? "  <- default" : "");
    }
    e.rtol = 1e-8;
    e.atol = 1e-9;
    e.h_min = REF_HMIN;
    e.max_steps = 100000000L;
    e.max_evals = 1000000000L;
    gait_eval(c->p, &e, &r);
    printf("  reference check    : rtol 1e-8 vs reference: rel.err obj %.2e, speed %.2e\n",
           rel_err(r.objective, ref.objective), rel_err(r.speed, ref.speed));
}

/* ================================================ 8. DOPRI5 versus RKC */

#define RKC_RTOL 1e-4  /* the tolerance RKC is used at (optimiser example) */
#define REF_RTOL 1e-9  /* the tight DOPRI5 reference */

typedef struct method_run {
    gait_result r;
    double ms;         /* CPU time of the evaluation (thread clock: robust on a busy machine) */
} method_run;

static void run_method(const double *p, const gait_env *base, int method, double rtol,
                       int timed_runs, method_run *out)
{
    gait_env env = *base;
    double t[16];
    int i, n = timed_runs < 1 ? 1 : timed_runs > 16 ? 16 : timed_runs;
    env.integrator = method;
    env.rtol = rtol;
    for (i = 0; i < n; i++) time_eval(p, &env, &out->r, &t[i]);
    out->ms = 1e3 * summarize(t, n).med;
}

static int same_gait(const gait_result *a, const gait_result *b)
{
    return a->end_reason == b->end_reason && a->heel_strikes_leg[0] == b->heel_strikes_leg[0] &&
           a->heel_strikes_leg[1] == b->heel_strikes_leg[1];
}

/* Step size and stage count of RKC along one right stride of the default. */
static void rkc_stride(const bench_cfg *c)
{
    static gait_sim sim;
    gait_env env = c->env;
    int prev_mode, phase = 0, printed = 0;
    double t_hs = -1.0, t_next = 0.0, h_sum = 0, st_sum = 0, n_st = 0, n_sw = 0, h_sw = 0, st_sw = 0;
    env.integrator = GAIT_ODE_RKC;
    env.rtol = RKC_RTOL;
    if (gait_sim_init(&sim, c->p, &env) != GAIT_OK) return;
    prev_mode = sim.mode[0];
    printf("  along one right stride (RKC, rtol %g; every 5 %% of the stride's time):\n", RKC_RTOL);
    printf("    %8s %6s %10s %7s %10s %6s\n", "t (s)", "right", "h (ms)", "stages", "rho (1/s)", "err");
    while (gait_sim_step(&sim) == GAIT_OK) {
        int hs = prev_mode != GAIT_MODE_STANCE && sim.mode[0] == GAIT_MODE_STANCE;
        double t = gait_sim_time(&sim), h = sim.ode.h_last;
        prev_mode = sim.mode[0];
        if (hs && t > 2.0 && phase == 0) { phase = 1; t_hs = t; t_next = t; continue; }
        if (phase == 1 && hs) break;
        if (phase != 1) continue;
        if (sim.mode[0] == GAIT_MODE_STANCE) { h_sum += h; st_sum += sim.ode.stages; n_st++; }
        else { h_sw += h; st_sw += sim.ode.stages; n_sw++; }
        if (t >= t_next && printed < 21) {
            printf("    %8.4f %6s %10.4f %7d %10.3g %6.2f\n", t,
                   sim.mode[0] == GAIT_MODE_STANCE ? "stance" : "swing", 1e3 * h, sim.ode.stages,
                   sim.ode.rho, sim.ode.err_last);
            t_next += 0.05 * 1.1; /* about 5 % of a 1.1 s stride */
            printed++;
        }
    }
    if (n_st > 0 && n_sw > 0)
        printf("    right stance: %.0f steps, mean h %.3f ms, mean %.2f stages; right swing: %.0f steps, "
               "mean h %.3f ms, mean %.2f stages (stride from %.3f s)\n", n_st, 1e3 * h_sum / n_st,
               st_sum / n_st, n_sw, 1e3 * h_sw / n_sw, st_sw / n_sw, t_hs);
}

static void bench_methods(const bench_cfg *c)
{
    int nb = c->quick ? 2 : 8, k, i, nrows = nb + 2, robust = 0, robust_n = 0;
    double (*vec)[GAIT_NPARAM] = xmalloc(sizeof(double[GAIT_NPARAM]) * (size_t)(nb + 1));
    double calls_ratio[16], time_ratio[16], err_dp[16], err_rk[16];
    int timed = c->quick ? 1 : 5;

    make_batch(c->p, nb + 1, vec);
    printf("\n8. DOPRI5 (rtol %g) against RKC (rtol %g), one core; reference DOPRI5 rtol %g\n",
           c->env.rtol, RKC_RTOL, REF_RTOL);
    printf("  %-11s %11s %9s %9s %9s | %9s %10s %9s | %6s %6s | %s\n", "vector", "ref R", "DP calls",
           "DP cpu ms", "DP err", "RKC calls", "RKC cpu ms", "RKC err", "calls", "time", "same gait at 0.5x/1x/2x");
    for (k = 0; k < nrows; k++) {
        const double *p;
        double guess[GAIT_NPARAM];
        char name[16];
        method_run ref, dp, rk, rk_lo, rk_hi;
        int same;
        if (k == 0) { p = c->p; strcpy(name, "default"); }
        else if (k == 1) { gait_params_guess(guess); p = guess; strcpy(name, "guess"); }
        else { p = vec[k - 1]; sprintf(name, "perturbed %d", k - 1); }
        run_method(p, &c->env, GAIT_ODE_DOPRI5, REF_RTOL, 1, &ref);
        run_method(p, &c->env, GAIT_ODE_DOPRI5, c->env.rtol, k == 0 ? timed : 1, &dp);
        run_method(p, &c->env, GAIT_ODE_RKC, RKC_RTOL, k == 0 ? timed : 1, &rk);
        run_method(p, &c->env, GAIT_ODE_RKC, 0.5 * RKC_RTOL, 1, &rk_lo);
        run_method(p, &c->env, GAIT_ODE_RKC, 2.0 * RKC_RTOL, 1, &rk_hi);
        same = same_gait(&rk.r, &rk_lo.r) && same_gait(&rk.r, &rk_hi.r) && same_gait(&rk.r, &ref.r);
        calls_ratio[k] = (double)dp.r.evals / (double)rk.r.evals;
        time_ratio[k] = dp.ms / rk.ms;
        err_dp[k] = rel_err(dp.r.objective, ref.r.objective);
        err_rk[k] = rel_err(rk.r.objective, ref.r.objective);
        if (ref.r.end_reason == GAIT_END_TIME) { robust_n++; robust += same; }
        printf("  %-11s %11.6g %9ld %9.1f %8.2f%% | %9ld %10.1f %8.2f%% | %5.2fx %5.2fx | %s (%s %d+%d)\n",
               name, ref.r.objective, dp.r.evals, dp.ms, 100 * err_dp[k], rk.r.evals, rk.ms,
               100 * err_rk[k], calls_ratio[k], time_ratio[k], same ? "yes" : "NO",
               end_name(rk.r.end_reason), rk.r.heel_strikes_leg[0], rk.r.heel_strikes_leg[1]);
    }
    {
        double cr[16], tr[16], md = 0, mr = 0;
        for (i = 0; i < nrows; i++) {
            cr[i] = calls_ratio[i];
            tr[i] = time_ratio[i];
            md = fmax(md, err_dp[i]);
            mr = fmax(mr, err_rk[i]);
        }
        printf("  summary            : fewer derivative calls with RKC, median %.2fx (default %.2fx);"
               " less CPU time, median %.2fx (default %.2fx, median of %d runs each)\n",
               summarize(cr, nrows).med, calls_ratio[0], summarize(tr, nrows).med, time_ratio[0], timed);
        printf("  objective error    : max %.2f %% (DOPRI5) and %.2f %% (RKC) against the reference;"
               " walkers with the same gait at RKC 0.5x/1x/2x rtol as the reference: %d of %d\n",
               100 * md, 100 * mr, robust, robust_n);
    }
    rkc_stride(c);
    free(vec);
}

/* ======================================================== 7. memory */

typedef struct stack_probe {
    const bench_cfg *c;
    gait_result r;
    char *entry;             /* address of a local in the thread's first frame */
} stack_probe;

static void *stack_thread(void *arg)
{
    stack_probe *sp = arg;
    volatile char mark = 0;
    sp->entry = (char *)&mark;
    gait_eval(sp->c->p, &sp->c->env, &sp->r);
    return NULL;
}

static void bench_memory(const bench_cfg *c)
{
    stack_probe sp;
    pthread_attr_t attr;
    pthread_t th;
    void *buf = NULL;
    unsigned char *b;
    unsigned long depth;
    size_t i = 0;
    printf("\n7. Memory\n");
    printf("  sizeof             : gait_sim %lu B, gait_model %lu B, gait_env %lu B,"
           " gait_result %lu B,\n                       gait_frame %lu B,"
           " gaitE_eval_out %lu B (internal), gait_ode %lu B\n",
           (unsigned long)sizeof(gait_sim), (unsigned long)sizeof(gait_model),
           (unsigned long)sizeof(gait_env), (unsigned long)sizeof(gait_result),
           (unsigned long)sizeof(gait_frame), (unsigned long)sizeof(gaitE_eval_out),
           (unsigned long)sizeof(gait_ode));
    sp.c = c;
    sp.entry = NULL;
    /* Memcheck marks a finished thread's stack inaccessible, so the scan
     * below would be reported as invalid reads. */
    if (getenv("LD_PRELOAD") && strstr(getenv("LD_PRELOAD"), "vgpreload")) {
        printf("  peak stack         : not measured under valgrind\n");
        return;
    }
    if (posix_memalign(&buf, 4096, STACK_BYTES) != 0) return;
    memset(buf, STACK_PATTERN, STACK_BYTES);
    b = buf;
    if (pthread_attr_init(&attr) != 0 || pthread_attr_setstack(&attr, buf, STACK_BYTES) != 0 ||
        pthread_create(&th, &attr, stack_thread, &sp) != 0) {
        printf("  peak stack         : could not start a thread on a given stack\n");
        free(buf);
        return;
    }
    pthread_join(th, NULL);
    pthread_attr_destroy(&attr);
    while (i < STACK_BYTES && b[i] == STACK_PATTERN) i++; /* deepest written byte */
    depth = (unsigned long)(sp.entry - (char *)(b + i));
    printf("  peak stack         : gait_eval %lu B (%.1f KiB) below the caller's frame;"
           " whole thread %lu B of a %u KiB stack\n", depth, (double)depth / 1024.0,
           (unsigned long)(STACK_BYTES - i), STACK_BYTES / 1024u);
    free(buf);
}

/* ========================================================== main */

static int parse_args(int argc, char **argv, bench_cfg *c)
{
    int i;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--quick") == 0) c->quick = 1;
        else if (strcmp(argv[i], "--one") == 0) c->one = 1;
        else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc) c->runs = atoi(argv[++i]);
        else {
            int help = strcmp(argv[i], "--help") == 0;
            fprintf(help ? stdout : stderr,
                    "usage: %s [--quick] [--one] [--runs N (1..64)]\n"
                    "  --quick  smoke run: 1 s simulated, 1 run each, no sweep, no stiffness\n"
                    "  --one    one evaluation only (valgrind --tool=callgrind %s --one)\n"
                    "  --runs N timed runs of the default gait (default 7)\n",
                    argv[0], argv[0]);
            return help ? 0 : 2;
        }
    }
    if (c->runs < 1 || c->runs > 64) {
        fprintf(stderr, "bench: --runs must be in 1..64\n");
        return 2;
    }
    return -1;
}

int main(int argc, char **argv)
{
    static gait_sim sim;
    static step_record rec;
    bench_cfg c;
    gait_result r;
    double t0 = tk_now(), t_eval, h_mean;
    int st, i;

    memset(&c, 0, sizeof c);
    c.runs = 7;
    if ((st = parse_args(argc, argv, &c)) >= 0) return st;
    if (c.quick) c.runs = 1;
    gait_params_default(c.p);
    gait_env_default(&c.env);
    c.duration = c.quick ? 1.0 : c.env.duration;
    c.env.duration = c.duration;
    init_state_names();

    if (c.one) {
        double t = time_eval(c.p, &c.env, &r, NULL);
        printf("one evaluation: objective %.10g, %ld derivative calls, %.1f ms\n", r.objective,
               r.evals, 1e3 * t);
        return 0;
    }
    print_machine(&c);
    t_eval = bench_eval_time(&c, &r);
    bench_throughput(&c);
    h_mean = bench_integrator(&c, &sim, &rec);
    if (!c.quick) bench_stiffness(&rec, h_mean);
    bench_breakdown(&c, &rec, &sim, t_eval);
    if (!c.quick) bench_sweep(&c);
    bench_memory(&c);
    bench_methods(&c);
    printf("\nbench: %.1f s wall in total%s\n", tk_now() - t0,
           c.quick ? "" : "; re-measure on an idle machine for publishable figures");
    for (i = 0; i < rec.nsnap; i++) free(rec.snaps[i].sim);
    free(rec.h);
    return 0;
}
