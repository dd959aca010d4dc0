/*
 * params.c - the design-vector table (src/params.def, docs/model.md sec. 9.1),
 * its text form ("name value" lines), and the environment (defaults, checks,
 * text setters).
 *
 * Reads and writes only caller-owned buffers; the tables are const.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "gait_internal.h"

static const struct param_def {
    const char *name, *unit;
    double guess, lower, upper;
} param_table[GAIT_NPARAM] = {
#define X(name, unit, guess, lo, hi) {#name, unit, guess, lo, hi},
#include "params.def"
#undef X
};

/* The shipped walking gait (see docs/walking.md for how it was found). */
static const double default_params[GAIT_NPARAM] = {
#include "default_params.def"
};

int gait_param_count(void) { return GAIT_NPARAM; }

static int in_range(int i) { return i >= 0 && i < GAIT_NPARAM; }

const char *gait_param_name(int i) { return in_range(i) ? param_table[i].name : NULL; }
const char *gait_param_unit(int i) { return in_range(i) ? param_table[i].unit : NULL; }
double gait_param_guess(int i) { return in_range(i) ? param_table[i].guess : 0.0; }
double gait_param_lower(int i) { return in_range(i) ? param_table[i].lower : 0.0; }
double gait_param_upper(int i) { return in_range(i) ? param_table[i].upper : 0.0; }

int gait_param_index(const char *name)
{
    int i;
    if (!name) return -1;
    for (i = 0; i < GAIT_NPARAM; i++)
        if (strcmp(name, param_table[i].name) == 0) return i;
    return -1;
}

void gait_params_guess(double *p)
{
    int i;
    if (!p) return;
    for (i = 0; i < GAIT_NPARAM; i++) p[i] = param_table[i].guess;
}

void gait_params_default(double *p)
{
    if (p) memcpy(p, default_params, sizeof default_params);
}

/* Copies at most cap-1 bytes of [s, e) into buf; returns 0 if it did not fit. */
static int token_copy(const char *s, const char *e, char *buf, size_t cap)
{
    size_t n = (size_t)(e - s);
    if (n == 0 || n >= cap) return 0;
    memcpy(buf, s, n);
    buf[n] = '\0';
    return 1;
}

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* Parses one line [s, e) into (index, value); 1 = parsed, 0 = blank/comment,
 * -1 = error. */
static int parse_line(const char *s, const char *e, int *index, double *value)
{
    char name[64], num[64], *end;
    const char *t;
    while (s < e && is_space(*s)) s++;
    if (s == e || *s == '#') return 0;
    for (t = s; t < e && !is_space(*t) && *t != '#'; t++) {}
    if (!token_copy(s, t, name, sizeof name)) return -1;
    *index = gait_param_index(name);
    if (*index < 0) return -1;
    for (s = t; s < e && is_space(*s); s++) {}
    for (t = s; t < e && !is_space(*t) && *t != '#'; t++) {}
    if (!token_copy(s, t, num, sizeof num)) return -1;
    *value = strtod(num, &end);
    if (*end != '\0' || !gait_isfinite(*value)) return -1;
    for (s = t; s < e && is_space(*s); s++) {}
    return (s == e || *s == '#') ? 1 : -1;
}

int gait_params_parse(const char *text, size_t len, double *p, int *line)
{
    double tmp[GAIT_NPARAM];
    const char *s, *end;
    int ln = 0;
    if (line) *line = 0;
    if (!p || (!text && len)) return GAIT_EINVAL;
    if (len == 0) return GAIT_OK; /* text may be NULL: no pointer arithmetic on it */
    s = text;
    end = text + len;
    memcpy(tmp, p, sizeof tmp);
    while (s < end) {
        const char *e = memchr(s, '\n', (size_t)(end - s));
        int idx = 0, r;
        double v = 0.0;
        if (!e) e = end;
        ln++;
        if (memchr(s, '\0', (size_t)(e - s))) r = -1;
        else r = parse_line(s, e, &idx, &v);
        if (r < 0) {
            if (line) *line = ln;
            return GAIT_EPARSE;
        }
        if (r > 0) tmp[idx] = v;
        if (e == end) break; /* e + 1 would point past the end */
        s = e + 1;
    }
    memcpy(p, tmp, sizeof tmp);
    return GAIT_OK;
}

size_t gait_params_format(const double *p, char *buf, size_t cap)
{
    size_t total = 0;
    int i;
    char line[96];
    if (buf && cap) buf[0] = '\0';
    if (!p) return 0;
    for (i = 0; i < GAIT_NPARAM; i++) {
        int n = snprintf(line, sizeof line, "%s %.17g\n", param_table[i].name, p[i]);
        if (n < 0) return total;
        if (buf && total + (size_t)n < cap) memcpy(buf + total, line, (size_t)n + 1);
        else if (buf && cap) buf[total < cap ? total : cap - 1] = '\0';
        total += (size_t)n;
    }
    return total;
}

/* ------------------------------------------------------------ environment */

void gait_env_default(gait_env *env)
{
    if (!env) return;
    env->incline = 0.0;
    env->load = 0.0;
    env->duration = 10.0;
    env->target_speed = 1.5;
    env->rtol = 1e-5;
    env->atol = 1e-6;
    env->h_init = 1e-4;
    env->h_min = 1e-9;
    env->h_max = 0.005;
    env->max_steps = 1000000;
    env->max_evals = 4000000;
    env->integrator = GAIT_ODE_DOPRI5;
}

int gait_env_check(const gait_env *e)
{
    if (!e) return GAIT_EINVAL;
    if (!gait_isfinite(e->incline) || !(fabs(e->incline) < GAIT_PI / 4)) return GAIT_EINVAL;
    if (!(e->load >= 0.0 && e->load <= 1000.0)) return GAIT_EINVAL;
    if (!(e->duration > 0.0 && e->duration <= 3600.0)) return GAIT_EINVAL;
    if (!(e->target_speed >= 0.0 && e->target_speed <= 10.0)) return GAIT_EINVAL;
    if (!(e->rtol >= 1e-12 && e->rtol <= 1.0)) return GAIT_EINVAL;
    if (!(e->atol >= 1e-15 && e->atol <= 1.0)) return GAIT_EINVAL;
    if (!(e->h_max > 0.0 && e->h_max <= 0.005)) return GAIT_EINVAL;
    if (!(e->h_init > 0.0 && e->h_init <= e->h_max)) return GAIT_EINVAL;
    if (!(e->h_min > 0.0 && e->h_min <= e->h_max)) return GAIT_EINVAL;
    if (e->max_steps < 1 || e->max_evals < 7) return GAIT_EINVAL;
    if (e->integrator != GAIT_ODE_DOPRI5 && e->integrator != GAIT_ODE_RKC) return GAIT_EINVAL;
    return GAIT_OK;
}

int gait_env_set(gait_env *env, const char *key, const char *value)
{
    static const char *const keys[] = {"incline", "load", "duration", "target_speed",
                                       "rtol", "atol", "h_init", "h_min", "h_max",
                                       "max_steps", "max_evals", "integrator"};
    double *fields[9];
    char *end;
    double v;
    int i;
    if (!env || !key || !value) return GAIT_EINVAL;
    fields[0] = &env->incline, fields[1] = &env->load, fields[2] = &env->duration;
    fields[3] = &env->target_speed, fields[4] = &env->rtol, fields[5] = &env->atol;
    fields[6] = &env->h_init, fields[7] = &env->h_min, fields[8] = &env->h_max;
    for (i = 0; i < 12; i++)
        if (strcmp(key, keys[i]) == 0) break;
    if (i == 12) return GAIT_EINVAL;
    if (i == 11) { /* a method name or its number */
        if (strcmp(value, "dopri5") == 0 || strcmp(value, "0") == 0) env->integrator = GAIT_ODE_DOPRI5;
        else if (strcmp(value, "rkc") == 0 || strcmp(value, "1") == 0) env->integrator = GAIT_ODE_RKC;
        else return GAIT_EPARSE;
        return GAIT_OK;
    }
    v = strtod(value, &end);
    if (end == value || *end != '\0' || !gait_isfinite(v)) return GAIT_EPARSE;
    if (i < 9) {
        *fields[i] = v;
    } else {
        if (!(v >= 1.0 && v <= 2147483647.0) || v != floor(v)) return GAIT_EPARSE;
        if (i == 9) env->max_steps = (long)v;
        else env->max_evals = (long)v;
    }
    return GAIT_OK;
}
