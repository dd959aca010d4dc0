/*
 * budget.h - a per-run budget too small to reach the duration (issue 34):
 * the tools that take one (examples/gait.c's --max-calls, examples/
 * optimize.c's --max-calls and --env max_evals / max_steps) refuse it
 * before anything runs, rather than scoring every run as stopped:
 *
 *     gait eval: a budget of 5000 derivative calls per run (--max-calls) cannot reach
 *     the 10 s duration: steps of at most 0.005 s take at least 2000 of them and 12001
 *     calls (DOPRI5: 6 a step; ...); raise it, or give 0 (...)
 *
 * Header only (static functions).
 */
#ifndef GAIT_BUDGET_H
#define GAIT_BUDGET_H

#include <math.h>
#include <stdio.h>
#include "gait.h"

/* The largest step of a run of env (s): h_max, or for RKC GAIT_RKC_H_MAX
 * if smaller, unless locate_events lifts that cap (gait.h). */
static double budget_h_cap(const gait_env *env)
{
    if (env->integrator == GAIT_ODE_RKC && !env->locate_events && env->h_max > GAIT_RKC_H_MAX)
        return GAIT_RKC_H_MAX;
    return env->h_max;
}

/* The least any run of env needs to reach `duration` (s), whatever the
 * gait: its steps are at most budget_h_cap long, so there are at least
 * floor(duration / h) of them, and each costs at least 6 derivative calls
 * (DOPRI5, FSAL) or 2 (RKC: 2 stages or more), after the first call
 * (gait_ode_init). The integrator stops before a step its budget cannot pay
 * for (docs/integrator.md), so a max_steps below *steps or a max_evals below
 * *calls never reaches the duration. */
static void budget_floor(const gait_env *env, double duration, long *steps, long *calls)
{
    double h = budget_h_cap(env), n = h > 0.0 ? floor(duration / h) : 0.0;
    if (!(n < 1e15)) n = 1e15; /* fits a long with room for the calls */
    *steps = (long)n;
    *calls = (long)n * (env->integrator == GAIT_ODE_RKC ? 2 : 6) + 1;
}

/* If a per-run budget of env (max_evals or max_steps, when not 0: 0 is
 * scaled with the duration and always enough) cannot reach `duration`
 * (budget_floor), prints why to f, naming `option` as the way to set it
 * (e.g. "--max-calls"), and returns 1; else 0. */
static int budget_error(FILE *f, const char *prefix, const gait_env *env, double duration,
                        const char *option)
{
    long steps, calls;
    budget_floor(env, duration, &steps, &calls);
    if (env->max_evals > 0 && env->max_evals < calls) {
        fprintf(f, "%s: a budget of %ld derivative calls per run (%s) cannot reach the %g s "
                "duration: steps of at most %g s take at least %ld of them and %ld calls (%s a "
                "step; the shipped gaits take about 36000 calls a simulated second); raise it, "
                "or give 0 (scaled with the duration: %ld a simulated second)\n",
                prefix, env->max_evals, option, duration, budget_h_cap(env), steps, calls,
                env->integrator == GAIT_ODE_RKC ? "RKC: at least 2" : "DOPRI5: 6",
                GAIT_EVALS_PER_S);
        return 1;
    }
    if (env->max_steps > 0 && env->max_steps < steps) {
        fprintf(f, "%s: a budget of %ld integrator steps per run (max_steps) cannot reach the %g s "
                "duration: steps of at most %g s take at least %ld; raise it, or give 0 (scaled "
                "with the duration)\n", prefix, env->max_steps, duration, budget_h_cap(env), steps);
        return 1;
    }
    return 0;
}

#endif
