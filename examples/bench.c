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
 *   4. and 5., the stiffness of the right-hand side and where its time goes,
 *      are tests/bench_internal.c's (build/bench-internal; make bench runs
 *      both): they time the library's internal pieces;
 *   6. accuracy against speed over integrator tolerances;
 *   7. memory: struct sizes and the peak stack use of gait_eval.
 *
 * Options: --quick (smoke run: 1 s simulated, 1 run each, no sweep), --one (a
 * single evaluation, for callgrind), --runs N. Section 8 compares DOPRI5 and RKC.
 *
 * The library through gait.h only; the helpers both benchmark programs share
 * are in benchkit.h.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "benchkit.h"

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

/* ======================================================= 1. eval time */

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
    return sqrt(-2.0 * log(u)) * cos(2.0 * 3.14159265358979323846 * v);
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
    run_recorded(c, sim, rec, NULL, NULL);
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
           " gait_ode %lu B\n",
           (unsigned long)sizeof(gait_sim), (unsigned long)sizeof(gait_model),
           (unsigned long)sizeof(gait_env), (unsigned long)sizeof(gait_result),
           (unsigned long)sizeof(gait_frame), (unsigned long)sizeof(gait_ode));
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
    double t0 = tk_now();
    int st;

    memset(&c, 0, sizeof c);
    c.runs = 7;
    if ((st = parse_args(argc, argv, &c)) >= 0) return st;
    bench_cfg_finish(&c);

    if (c.one) {
        double t = time_eval(c.p, &c.env, &r, NULL);
        printf("one evaluation: objective %.10g, %ld derivative calls, %.1f ms\n", r.objective,
               r.evals, 1e3 * t);
        return 0;
    }
    print_machine(&c);
    bench_eval_time(&c, &r);
    bench_throughput(&c);
    bench_integrator(&c, &sim, &rec);
    printf("\n4. Stiffness and 5. where the time goes: build/bench-internal"
           " (tests/bench_internal.c; it times the library's internal pieces)\n");
    if (!c.quick) bench_sweep(&c);
    bench_memory(&c);
    bench_methods(&c);
    printf("\nbench: %.1f s wall in total%s\n", tk_now() - t0,
           c.quick ? "" : "; re-measure on an idle machine for publishable figures");
    free(rec.h);
    return 0;
}
