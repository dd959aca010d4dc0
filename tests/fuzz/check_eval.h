/* check_eval.h - what fuzz_eval.c checks on one input, shared with the replay
 * of tests/fuzz/regress/ and of the seed corpus in tests/test_hostile.c.
 *
 * Input layout (all host byte order, copied with memcpy, so any bytes are a
 * valid input):
 *   bytes   0..591  the 74 design variables (doubles); a shorter input
 *                   overwrites only its leading bytes of the initial guess
 *   bytes 592..663  env doubles: incline, load, duration, target_speed, rtol,
 *                   atol, h_init, h_min, h_max (missing ones keep fuzz_env_base)
 *   bytes 664..679  env max_steps, max_evals (int64)
 * To keep one execution cheap, duration is clamped to <= FUZZ_MAX_DURATION and
 * max_evals to <= FUZZ_MAX_EVALS (larger values, +inf included, are lowered to
 * them; NaN and negative values are kept and must give GAIT_EINVAL; 0 is the
 * budget scaled with the duration).
 *
 * Properties (docs/hardening.md): GAIT_EINVAL and GAIT_OBJECTIVE_INVALID
 * exactly when a parameter is non-finite or the env is outside the ranges
 * documented in gait.h; otherwise GAIT_OK, or the budget's status exactly
 * when a budget stopped the run (GAIT_END_BUDGET), with finite objective,
 * terms and metrics, a documented end reason and status, the budgets kept,
 * t_end <= duration; inputs never written. */
#ifndef GAIT_CHECK_EVAL_H
#define GAIT_CHECK_EVAL_H

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "../../gait.h"

#define FUZZ_MAX_DURATION 0.3
#define FUZZ_MAX_EVALS 50000L
#define FUZZ_EVAL_PARAM_BYTES (GAIT_NPARAM * 8)
#define FUZZ_EVAL_ENV_DOUBLES 9
#define FUZZ_EVAL_BYTES (FUZZ_EVAL_PARAM_BYTES + FUZZ_EVAL_ENV_DOUBLES * 8 + 16)

/* The env of an input too short to carry one: the defaults, but 0.1 s and at
 * most 5000 derivative calls (about 1 ms at -O2, 5 ms under the sanitizers). */
static void fuzz_env_base(gait_env *env)
{
    gait_env_default(env);
    env->duration = 0.1;
    env->max_evals = 5000;
}

/* The ranges of struct gait_env as gait.h documents them, written out here
 * independently of gait_env_check. */
static int check_env_documented(const gait_env *e)
{
    /* the double nearest pi/4 lies below pi/4, so it is inside (-pi/4, pi/4) */
    const double quarter_pi = 0.78539816339744830961566084581988;
    return e->incline >= -quarter_pi && e->incline <= quarter_pi &&
           e->load >= 0.0 && e->load <= 1000.0 &&
           e->duration > 0.0 && e->duration <= 3600.0 &&
           e->target_speed >= 0.0 && e->target_speed <= 10.0 &&
           e->rtol >= 1e-12 && e->rtol <= 1.0 &&
           e->atol >= 1e-15 && e->atol <= 1.0 &&
           e->h_max > 0.0 && e->h_max <= 0.005 &&
           e->h_init > 0.0 && e->h_init <= e->h_max &&
           e->h_min > 0.0 && e->h_min <= e->h_max &&
           (e->max_steps >= 1 || e->max_steps == 0) && (e->max_evals >= 7 || e->max_evals == 0);
}

/* The budget a run gets (gait.h): b, or for b = 0 the larger of rate and
 * per_step / h_max per simulated second, times max(duration, 0.01 s),
 * rounded up (at most LONG_MAX). */
static long check_budget(long b, double rate, double per_step, const gait_env *e)
{
    double r = per_step / e->h_max > rate ? per_step / e->h_max : rate;
    double n = ceil(r * (e->duration > 0.01 ? e->duration : 0.01));
    return b ? b : n < 9.2e18 && n < (double)LONG_MAX ? (long)n : LONG_MAX;
}

static int check_finite(double x) { return x - x == 0.0; }

/* Checks one gait_eval call: status, result, budgets. params and env are
 * what was passed (and must be unchanged: the caller compares copies).
 * Returns NULL if every property holds, else what failed. */
static const char *check_eval_result(const double *params, const gait_env *env, int st,
                                     const gait_result *r)
{
    int i, valid = check_env_documented(env);
    for (i = 0; i < GAIT_NPARAM; i++)
        if (!check_finite(params[i])) valid = 0;
    if ((gait_env_check(env) == GAIT_OK) != check_env_documented(env))
        return "gait_env_check disagrees with the ranges documented in gait.h";
    if (!valid) {
        if (st != GAIT_EINVAL) return "invalid input: status is not GAIT_EINVAL";
        if (r->objective != GAIT_OBJECTIVE_INVALID)
            return "invalid input: objective is not GAIT_OBJECTIVE_INVALID";
        return NULL;
    }
    if (r->end_reason == GAIT_END_BUDGET) {
        if (st != r->end_status) return "budget stop: status is not the budget's";
    } else if (st != GAIT_OK) {
        return "valid input: status is not GAIT_OK";
    }
    if (!check_finite(r->objective)) return "non-finite objective";
    if (!check_finite(r->j_fail) || !check_finite(r->j_vel) || !check_finite(r->j_head) ||
        !check_finite(r->j_effort))
        return "non-finite objective term";
    if (!check_finite(r->t_fall) || !check_finite(r->t_end)) return "non-finite t_fall/t_end";
    if (!check_finite(r->distance) || !check_finite(r->speed)) return "non-finite distance/speed";
    if (!check_finite(r->metabolic) || !check_finite(r->hpe)) return "non-finite metabolic/hpe";
    if (r->objective >= GAIT_OBJECTIVE_INVALID) return "valid run with objective >= INVALID";
    if (r->evals > check_budget(env->max_evals, 400000.0, 12.0, env))
        return "evals > max_evals";
    if (r->steps + r->rejected > check_budget(env->max_steps, 100000.0, 2.0, env))
        return "steps + rejected > max_steps";
    if (r->evals < 0 || r->steps < 0 || r->rejected < 0) return "negative counters";
    if (!(r->t_end >= 0.0 && r->t_end <= env->duration)) return "t_end outside [0, duration]";
    if (!(r->t_fall >= 0.0 && r->t_fall <= env->duration)) return "t_fall outside [0, duration]";
    if (r->end_reason < GAIT_END_TIME || r->end_reason > GAIT_END_BUDGET)
        return "end_reason not a documented final reason";
    if (r->end_reason == GAIT_END_INTEGRATOR) {
        if (r->end_status != GAIT_ENONFINITE) return "integrator end with another status";
    } else if (r->end_reason == GAIT_END_BUDGET) {
        if (r->end_status != GAIT_EMAXSTEPS && r->end_status != GAIT_EMAXEVALS &&
            r->end_status != GAIT_EHMIN)
            return "budget end with a non-budget status";
        if (r->t_fall != r->t_end) return "budget end not charged as a fall at t_end";
    } else if (r->end_status != GAIT_OK) {
        return "end_status set although the integrator did not fail";
    }
    if (r->end_reason == GAIT_END_TIME && r->t_end != env->duration)
        return "END_TIME before the duration";
    if (r->heel_strikes != r->heel_strikes_leg[0] + r->heel_strikes_leg[1] ||
        r->heel_strikes_leg[0] < 0 || r->heel_strikes_leg[1] < 0)
        return "heel strike counts inconsistent";
    return NULL;
}

/* Decodes a fuzz input into params and env (see the layout above). */
static void check_eval_decode(const uint8_t *data, size_t size, double *params, gait_env *env)
{
    double ed[FUZZ_EVAL_ENV_DOUBLES];
    int64_t el[2];
    size_t n;
    gait_params_guess(params);
    fuzz_env_base(env);
    ed[0] = env->incline, ed[1] = env->load, ed[2] = env->duration;
    ed[3] = env->target_speed, ed[4] = env->rtol, ed[5] = env->atol;
    ed[6] = env->h_init, ed[7] = env->h_min, ed[8] = env->h_max;
    el[0] = env->max_steps, el[1] = env->max_evals;
    n = size < FUZZ_EVAL_PARAM_BYTES ? size : FUZZ_EVAL_PARAM_BYTES;
    memcpy(params, data, n);
    if (size > FUZZ_EVAL_PARAM_BYTES) {
        size_t m = size - FUZZ_EVAL_PARAM_BYTES;
        if (m > sizeof ed) m = sizeof ed;
        memcpy(ed, data + FUZZ_EVAL_PARAM_BYTES, m);
    }
    if (size > FUZZ_EVAL_PARAM_BYTES + sizeof ed) {
        size_t m = size - FUZZ_EVAL_PARAM_BYTES - sizeof ed;
        if (m > sizeof el) m = sizeof el;
        memcpy(el, data + FUZZ_EVAL_PARAM_BYTES + sizeof ed, m);
    }
    env->incline = ed[0], env->load = ed[1], env->duration = ed[2];
    env->target_speed = ed[3], env->rtol = ed[4], env->atol = ed[5];
    env->h_init = ed[6], env->h_min = ed[7], env->h_max = ed[8];
    if (env->duration > FUZZ_MAX_DURATION) env->duration = FUZZ_MAX_DURATION;
    if (el[1] > FUZZ_MAX_EVALS) el[1] = FUZZ_MAX_EVALS;
    env->max_steps = (long)el[0];
    env->max_evals = (long)el[1];
}

/* Runs one fuzz input: decode, evaluate, check. NULL if it passes. */
static const char *check_eval_input(const uint8_t *data, size_t size)
{
    double params[GAIT_NPARAM], pcopy[GAIT_NPARAM];
    gait_env env, ecopy;
    gait_result r;
    const char *why;
    int st;
    check_eval_decode(data, size, params, &env);
    memcpy(pcopy, params, sizeof pcopy);
    memcpy(&ecopy, &env, sizeof ecopy);
    memset(&r, 0x5a, sizeof r);
    st = gait_eval(params, &env, &r);
    if (memcmp(pcopy, params, sizeof pcopy) != 0) return "gait_eval wrote to params";
    if (memcmp(&ecopy, &env, sizeof ecopy) != 0) return "gait_eval wrote to env";
    why = check_eval_result(params, &env, st, &r);
    return why;
}

#endif
