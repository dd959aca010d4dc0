/*
 * env.c - the environment (gait_env, gait.h): its defaults, the range of
 * every field (env_fields.def; the terrain's from terrain.c), the check that
 * names the first field out of range, and the text setters that read a
 * field's value as the tools and files give it (numbers through text.c).
 *
 * Reads and writes only caller-owned structs; the field table is const.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>
#include "gait_internal.h"

void gait_env_default(gait_env *env)
{
    if (!env) return;
    memset(env, 0, sizeof *env); /* padding too (32-bit hosts have some) */
    env->incline = 0.0;
    env->load = 0.0;
    env->duration = 10.0;
    env->target_speed = 1.5;
    env->rtol = 1e-5;
    env->atol = 1e-6;
    env->h_init = 1e-4;
    env->h_min = 1e-9;
    env->h_max = 0.005;
    env->max_steps = 0; /* scaled with the duration (GAIT_STEPS_PER_S) */
    env->max_evals = 0; /* scaled with the duration (GAIT_EVALS_PER_S) */
    env->integrator = GAIT_ODE_DOPRI5;
}

/* The range of every gait_env field, in declaration order (env_fields.def:
 * a new field is one more row there). The bounds are double objects, not literals:
 * with x87 excess precision (FLT_EVAL_METHOD 2) a literal such as 0.005 is
 * taken in long double and differs from the double 0.005 a caller stores, so
 * comparing with it would reject the default. */
enum { ENV_DOUBLE, ENV_LONG };
enum { UPPER_FIXED, UPPER_H_MAX, ZERO_OK }; /* h_init, h_min are bounded by
                                              h_max; budgets may be 0 */
static const struct env_field {
    const char *name;
    size_t offset;
    int type;
    double lo, hi;
    int lo_open, hi_open, upper;
    const char *range;
} env_fields[] = {
#define E(name, type, lo, hi, lo_open, hi_open, upper, range) \
    {#name, offsetof(gait_env, name), type, lo, hi, lo_open, hi_open, upper, range},
#include "env_fields.def"
#undef E
};
#define NENV_FIELD ((int)(sizeof env_fields / sizeof env_fields[0]))

/* 1 if field f of e is in its range. A long row with hi < lo has no upper
 * bound. */
static int env_field_ok(const gait_env *e, const struct env_field *f)
{
    GAIT_STRICT_FP
    const char *base = (const char *)e + f->offset;
    double v, hi;
    if (f->type == ENV_LONG) {
        long n;
        memcpy(&n, base, sizeof n);
        if (n == 0 && f->upper == ZERO_OK) return 1;
        return (double)n >= f->lo && (f->hi < f->lo || (double)n <= f->hi);
    }
    memcpy(&v, base, sizeof v);
    if (!gaitF_isfinite(v)) return 0;
    if (f->lo_open ? !(v > f->lo) : !(v >= f->lo)) return 0;
    /* a NaN or infinite h_max is h_max's fault, and must not be compared
     * (an ordered comparison with NaN raises FE_INVALID) */
    if (f->upper == UPPER_H_MAX && !gaitF_isfinite(e->h_max)) return 1;
    hi = f->upper == UPPER_H_MAX ? e->h_max : f->hi;
    return f->hi_open ? v < hi : v <= hi;
}

const char *gait_env_invalid(const gait_env *env, const char **range)
{
    int i;
    if (range) *range = NULL;
    if (!env) {
        if (range) *range = "a gait_env (not NULL)";
        return "env";
    }
    for (i = 0; i < NENV_FIELD; i++) {
        if (env_field_ok(env, &env_fields[i])) continue;
        if (range) *range = env_fields[i].range;
        return env_fields[i].name;
    }
    /* the terrain, the last field: its own first invalid field */
    return gait_terrain_invalid(&env->terrain, NULL, range);
}

int gait_env_check(const gait_env *e)
{
    return gait_env_invalid(e, NULL) ? GAIT_EINVAL : GAIT_OK;
}

/* 1 if [s, e) is the word w. */
static int is_word(const char *s, const char *e, const char *w)
{
    size_t n = strlen(w);
    return (size_t)(e - s) == n && memcmp(s, w, n) == 0;
}

int gait_env_set_why(gait_env *env, const char *key, const char *value, const char **why)
{
    const struct env_field *f = NULL;
    double v;
    const char *end, *w = NULL;
    int i, st = GAIT_OK;
    if (!env || !key || !value) {
        w = "NULL argument";
        st = GAIT_EINVAL;
        goto out;
    }
    for (i = 0; i < NENV_FIELD; i++)
        if (strcmp(key, env_fields[i].name) == 0) f = &env_fields[i];
    if (!f) {
        w = "no gait_env field of that name";
        st = GAIT_EINVAL;
        goto out;
    }
    /* white space around the value, as a line read from a file has */
    end = value + strlen(value);
    gaitN_trim(&value, &end);
    if (f->offset == offsetof(gait_env, integrator)) { /* a method name or its number */
        if (is_word(value, end, "dopri5") || is_word(value, end, "0"))
            env->integrator = GAIT_ODE_DOPRI5;
        else if (is_word(value, end, "rkc") || is_word(value, end, "1"))
            env->integrator = GAIT_ODE_RKC;
        else {
            w = "unknown integrator (dopri5 or rkc, or 0 or 1)";
            st = GAIT_EPARSE;
        }
        goto out;
    }
    if (value == end || !gaitN_number(value, end, &v, &w)) {
        if (value == end) w = "no value";
        st = GAIT_EPARSE;
        goto out;
    }
    if (f->type == ENV_DOUBLE) {
        memcpy((char *)env + f->offset, &v, sizeof v);
    } else {
        long n;
        if (!(v >= 0.0 && v <= 2147483647.0)) {
            w = "out of range (an integer field: 0 to 2147483647)";
            st = GAIT_EPARSE;
            goto out;
        }
        if (v != floor(v)) {
            w = "not a whole number (an integer field)";
            st = GAIT_EPARSE;
            goto out;
        }
        n = (long)v;
        memcpy((char *)env + f->offset, &n, sizeof n);
    }
out:
    if (why) *why = w;
    return st;
}

int gait_env_set(gait_env *env, const char *key, const char *value)
{
    return gait_env_set_why(env, key, value, NULL);
}

const char *gait_env_range(const char *field)
{
    int i;
    if (!field) return NULL;
    for (i = 0; i < NENV_FIELD; i++)
        if (strcmp(field, env_fields[i].name) == 0) return env_fields[i].range;
    return gaitT_range(field);
}

