/* test_fenv.c - the floating-point environment the library runs in (issue 11,
 * defect 9: with FE_INVALID trapped by the host, a +Inf parameter crashed
 * with SIGFPE instead of returning GAIT_EINVAL, because finiteness was
 * tested by arithmetic, x - x == 0, and ranges by ordered comparisons that
 * a NaN makes raise FE_INVALID):
 *   - invalid input (NaN, +-Inf, a signalling NaN) to every checking entry
 *     point gives its documented status and raises no FE_INVALID (C99 fenv
 *     flags, any platform);
 *   - the shipped default gait and the guess raise no FE_INVALID;
 *   - under glibc, the same with FE_INVALID trapped (feenableexcept), in a
 *     child process, which must not die of SIGFPE. */
#define _GNU_SOURCE
#include <fenv.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../gait.h"
#include "harness.h"

#if defined(__GLIBC__) && defined(FE_INVALID)
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#define HAVE_TRAPS 1
#else
#define HAVE_TRAPS 0
#endif

static int ode_fn(double t, const double *y, double *dydt, void *user)
{
    (void)t;
    (void)user;
    dydt[0] = -2.385 * y[0];
    return 0;
}

/* The non-finite values: +Inf, -Inf, a quiet NaN and (where doubles are not
 * loaded into x87 registers, which would raise FE_INVALID in the caller) a
 * signalling NaN, made from bits. */
static int bad_values(double *v)
{
    const uint64_t snan_bits = UINT64_C(0x7ff0000000000001);
    int n = 0;
    v[n++] = HUGE_VAL;
    v[n++] = -HUGE_VAL;
    v[n++] = NAN;
#if FLT_EVAL_METHOD == 0
    memcpy(&v[n++], &snan_bits, sizeof v[0]);
#else
    (void)snan_bits;
#endif
    return n;
}

/* Every invalid-input path that takes a double; returns the number of calls
 * that did not give the documented status. */
static int invalid_inputs(void)
{
    static gait_sim sim;
    double p[GAIT_NPARAM], v[4], y0[1] = {1.0};
    gait_env env;
    gait_result r;
    gait_ode_options opt, o;
    gait_ode ode;
    gait_model m;
    gait_frame f;
    int nv = bad_values(v), i, k, wrong = 0;

    for (k = 0; k < nv; k++) {
        /* a parameter (the review's +Inf), at the first, a middle and the last index */
        for (i = 0; i < GAIT_NPARAM; i += 36) {
            gait_params_guess(p);
            p[i] = v[k];
            wrong += gait_eval(p, NULL, &r) != GAIT_EINVAL;
            wrong += gait_sim_init(&sim, p, NULL) != GAIT_EINVAL;
        }
        /* every double of the env */
        gait_params_guess(p);
        for (i = 0; i < 9; i++) {
            double *d[9];
            gait_env_default(&env);
            d[0] = &env.incline, d[1] = &env.load, d[2] = &env.duration;
            d[3] = &env.target_speed, d[4] = &env.rtol, d[5] = &env.atol;
            d[6] = &env.h_init, d[7] = &env.h_min, d[8] = &env.h_max;
            *d[i] = v[k];
            wrong += gait_env_check(&env) != GAIT_EINVAL;
            wrong += gait_env_invalid(&env, NULL) == NULL;
            wrong += gait_eval(p, &env, &r) != GAIT_EINVAL;
        }
        wrong += gait_model_init(&m, v[k], 0.0) != GAIT_EINVAL;
        wrong += gait_model_init(&m, 0.0, v[k]) != GAIT_EINVAL;
        /* every double option of the integrator, the start time and state */
        gait_ode_options_default(&opt);
        for (i = 0; i < 10; i++) {
            double *d[10];
            o = opt;
            d[0] = &o.rtol, d[1] = &o.atol, d[2] = &o.h_init, d[3] = &o.h_min;
            d[4] = &o.h_max, d[5] = &o.safety, d[6] = &o.fac_min, d[7] = &o.fac_max;
            d[8] = &o.beta, d[9] = &o.atol_scale[0];
            *d[i] = v[k];
            wrong += gait_ode_init(&ode, &o, 1, 0.0, y0, ode_fn, NULL) != GAIT_EINVAL;
        }
        wrong += gait_ode_init(&ode, &opt, 1, v[k], y0, ode_fn, NULL) != GAIT_EINVAL;
        y0[0] = v[k];
        wrong += gait_ode_init(&ode, &opt, 1, 0.0, y0, ode_fn, NULL) != GAIT_EINVAL;
        y0[0] = 1.0;
        wrong += gait_ode_init(&ode, &opt, 1, 0.0, y0, ode_fn, NULL) != GAIT_OK;
        wrong += gait_ode_step(&ode, ode_fn, NULL, v[k]) != GAIT_EINVAL;
        /* times of the step API */
        gait_env_default(&env);
        env.duration = 0.01;
        wrong += gait_sim_init(&sim, p, &env) != GAIT_OK;
        wrong += gait_sim_advance(&sim, v[k]) != GAIT_EINVAL;
        wrong += gait_sim_frame_at(&sim, v[k], &f) != GAIT_EINVAL;
    }
    /* text that reads as non-finite */
    gait_params_guess(p);
    gait_env_default(&env);
    wrong += gait_params_parse("G_SOL nan\n", 10, p, NULL) != GAIT_EPARSE;
    wrong += gait_params_parse("G_SOL -inf\n", 11, p, NULL) != GAIT_EPARSE;
    wrong += gait_params_parse("G_SOL 1e999\n", 12, p, NULL) != GAIT_EPARSE;
    wrong += gait_env_set(&env, "load", "nan") != GAIT_EPARSE;
    wrong += gait_env_set(&env, "h_max", "infinity") != GAIT_EPARSE;
    wrong += gait_env_set(&env, "max_evals", "nan") != GAIT_EPARSE;
    return wrong;
}

/* The shipped default (10 s) and the guess (duration s): 0 if both run. */
static int valid_runs(double duration)
{
    double p[GAIT_NPARAM];
    gait_env env;
    gait_result r;
    int wrong = 0;
    gait_params_default(p);
    gait_env_default(&env);
    wrong += gait_eval(p, &env, &r) != GAIT_OK || r.end_reason != GAIT_END_TIME;
    gait_params_guess(p);
    env.duration = duration;
    wrong += gait_eval(p, &env, &r) != GAIT_OK;
    return wrong;
}

#if HAVE_TRAPS
/* Runs the checks in a child with FE_INVALID trapped: 0 if it exited 0. */
static int trapped_child(void)
{
    int status = 0;
    pid_t pid;
    fflush(stdout);
    pid = fork();
    if (pid == 0) {
        int wrong;
        feclearexcept(FE_ALL_EXCEPT);
        feenableexcept(FE_INVALID);
        wrong = invalid_inputs() + valid_runs(1.0);
        _exit(wrong ? 2 : 0);
    }
    if (pid < 0) return -1;
    if (waitpid(pid, &status, 0) != pid) return -1;
    if (WIFSIGNALED(status))
        printf("FAIL fenv: the child with FE_INVALID trapped died of signal %d\n",
               WTERMSIG(status));
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
#endif

void test_fenv(void)
{
    int wrong;
    feclearexcept(FE_ALL_EXCEPT);
    wrong = invalid_inputs();
    CHECK(wrong == 0);
    if (fetestexcept(FE_INVALID)) printf("FAIL fenv: invalid input raised FE_INVALID\n");
    CHECK(fetestexcept(FE_INVALID) == 0);
    feclearexcept(FE_ALL_EXCEPT);
    wrong = valid_runs(2.0);
    CHECK(wrong == 0);
    if (fetestexcept(FE_INVALID)) printf("FAIL fenv: the shipped gaits raised FE_INVALID\n");
    CHECK(fetestexcept(FE_INVALID) == 0);
    feclearexcept(FE_ALL_EXCEPT);
#if HAVE_TRAPS
    wrong = trapped_child();
    if (wrong) printf("FAIL fenv: the trapped child exited with %d\n", wrong);
    CHECK(wrong == 0);
    printf("info: fenv: no FE_INVALID from invalid input or the shipped gaits, also trapped\n");
#else
    printf("info: fenv: no FE_INVALID from invalid input or the shipped gaits (traps not "
           "tested: no feenableexcept)\n");
#endif
}
