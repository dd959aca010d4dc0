/*
 * params.c - the design-vector table (src/params.def, docs/model.md sec. 9.1),
 * its text form ("name value" lines), and the environment (defaults, checks,
 * text setters).
 *
 * Reads and writes only caller-owned buffers; the tables are const.
 */
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stddef.h>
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

/* ---------------------------------------------------- C-locale numbers */

/* The host's decimal point (LC_NUMERIC), "." in the C locale. */
static const char *locale_point(void)
{
    const struct lconv *lc = localeconv();
    return lc && lc->decimal_point && lc->decimal_point[0] ? lc->decimal_point : ".";
}

/* What a number's text gave: a finite double, not a number (the syntax), or
 * a number beyond the doubles (it overflows to infinity). */
enum { NUM_BAD = 0, NUM_OK = 1, NUM_RANGE = 2 };

/* strtod with the C conventions whatever the host's locale, for [s, e)
 * shorter than 128 bytes, which must be one finite number written with '.'.
 * It is rewritten into the locale's form for strtod; text containing the
 * locale's own decimal point (e.g. ',') is rejected, as in the C locale.
 * NUM_OK = parsed (NUM_BAD, NUM_RANGE otherwise). Used for what c_number
 * does not take apart (hexadecimal). */
static int c_strtod(const char *s, const char *e, double *v)
{
    char buf[128 + 8], *end;
    const char *dp = locale_point();
    size_t dl = strlen(dp), n = 0;
    for (; s < e; s++) {
        if (dp[0] != '.' && (size_t)(e - s) >= dl && strncmp(s, dp, dl) == 0) return 0;
        if (*s == '.') {
            if (n + dl >= 128) return 0;
            memcpy(buf + n, dp, dl);
            n += dl;
        } else {
            if (n + 1 >= 128) return 0;
            buf[n++] = *s;
        }
    }
    buf[n] = '\0';
    if (n == 0) return 0;
    *v = strtod(buf, &end);
    if (*end != '\0') return NUM_BAD;
    return gait_isfinite(*v) ? NUM_OK : NUM_RANGE;
}

static int is_c_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

static int is_digit(char c) { return c >= '0' && c <= '9'; }

/* Significant digits kept of a decimal number: more than the 767 that can
 * decide the rounding of a double; later digits only matter as "some were
 * not zero", which one extra digit 1 records. */
#define NUM_DIGITS 800
/* Beyond this decimal exponent every kept mantissa over- or underflows. */
#define NUM_EXP_LIMIT 100000LL

/* One number, [s, e), exactly as strtod reads it in the C locale: leading
 * white space skipped, then a decimal floating constant of any length (or a
 * hexadecimal one, through c_strtod), and nothing after it. The decimal form
 * is rewritten as [-]digits e exponent, without a decimal point, which
 * strtod reads alike in every locale and which rounds as the original (the
 * dropped digits leave the same side of every rounding boundary). NUM_OK =
 * a finite number, NUM_RANGE = a number that overflows, NUM_BAD = not a
 * number. */
static int c_number_kind(const char *s, const char *e, double *v)
{
    char buf[1 + NUM_DIGITS + 1 + 24], *end;
    long long exp10 = 0, written = 0;
    size_t nd = 0;
    int any = 0, sticky = 0, frac = 0, neg = 0;
    const char *num;
    while (s < e && is_c_space(*s)) s++;
    num = s;
    if (s < e && (*s == '+' || *s == '-')) neg = *s++ == '-';
    if (e - s >= 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) return c_strtod(num, e, v);
    for (; s < e; s++) {
        if (*s == '.' && !frac) {
            frac = 1;
            continue;
        }
        if (!is_digit(*s)) break;
        any = 1;
        if (nd == 0 && *s == '0') {
            exp10 -= frac; /* a leading zero: only its place counts */
        } else if (nd < NUM_DIGITS) {
            buf[1 + nd++] = *s;
            exp10 -= frac;
        } else {
            exp10 += !frac; /* a dropped digit of the integer part */
            sticky |= *s != '0';
        }
    }
    if (!any) return 0;
    if (s < e && (*s == 'e' || *s == 'E')) {
        int eneg = 0, edigits = 0;
        s++;
        if (s < e && (*s == '+' || *s == '-')) eneg = *s++ == '-';
        for (; s < e && is_digit(*s); s++, edigits++)
            if (written < 1000000000000000LL) written = 10 * written + (*s - '0');
        if (!edigits) return 0;
        if (eneg) written = -written;
    }
    if (s != e) return 0;
    if (sticky) {
        buf[1 + nd++] = '1';
        exp10--;
    }
    buf[0] = neg ? '-' : '+';
    if (nd == 0) {
        buf[1] = '0';
        buf[2] = '\0';
    } else {
        long long x = written + exp10;
        if (x > NUM_EXP_LIMIT) x = NUM_EXP_LIMIT;
        if (x < -NUM_EXP_LIMIT) x = -NUM_EXP_LIMIT;
        snprintf(buf + 1 + nd, sizeof buf - 1 - nd, "e%ld", (long)x);
    }
    *v = strtod(buf, &end);
    if (*end != '\0') return NUM_BAD;
    return gait_isfinite(*v) ? NUM_OK : NUM_RANGE;
}

/* Replaces the locale's decimal point in the NUL-terminated line by '.';
 * returns the new length. */
static size_t c_point(char *line, size_t n)
{
    const char *dp = locale_point();
    size_t dl = strlen(dp), i, o = 0;
    if (dp[0] == '.' && dl == 1) return n;
    for (i = 0; i < n;) {
        if (strncmp(line + i, dp, dl) == 0) {
            line[o++] = '.';
            i += dl;
        } else {
            line[o++] = line[i++];
        }
    }
    line[o] = '\0';
    return o;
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

/* The reasons gait_params_parse_why and gait_env_set_why give (static, so
 * they cannot name the token: the caller has the text and shows it). */
static const char WHY_NAME[] = "unknown design variable";
static const char WHY_NOVALUE[] = "no value after the name";
static const char WHY_COMMA[] = "not a number (use '.' as the decimal point)";
static const char WHY_NOTNUM[] = "not a number";
static const char WHY_INF[] = "not finite (nan and inf are not values)";
static const char WHY_RANGE[] = "out of range (beyond the largest double, about 1.8e308)";
static const char WHY_TRAILING[] = "trailing text after the value";
static const char WHY_BINARY[] = "a NUL or control byte (binary data, not a text file)";

/* 1 if [s, e) is a non-finite word strtod would take: [+-]nan, nan(...),
 * inf or infinity, in any case. */
static int is_nonfinite_word(const char *s, const char *e)
{
    static const char *const words[3] = {"nan", "inf", "infinity"};
    size_t n, k, i;
    if (s < e && (*s == '+' || *s == '-')) s++;
    n = (size_t)(e - s);
    for (k = 0; k < 3; k++) {
        size_t wl = strlen(words[k]);
        if (n < wl || (n > wl && !(k == 0 && s[wl] == '('))) continue;
        for (i = 0; i < wl; i++)
            if ((s[i] | 0x20) != words[k][i]) break;
        if (i == wl) return 1;
    }
    return 0;
}

/* Why [s, e), which is not a finite number, is not: kind from
 * c_number_kind. */
static const char *number_why(const char *s, const char *e, int kind)
{
    if (kind == NUM_RANGE) return WHY_RANGE;
    if (is_nonfinite_word(s, e)) return WHY_INF;
    return memchr(s, ',', (size_t)(e - s)) ? WHY_COMMA : WHY_NOTNUM;
}

int gaitP_number(const char *s, const char *e, double *v, const char **why)
{
    int kind = c_number_kind(s, e, v);
    if (why) *why = kind == NUM_OK ? NULL : number_why(s, e, kind);
    return kind == NUM_OK;
}

/* 1 if [s, e) holds a control byte other than tab and CR (or DEL). */
static int has_control(const char *s, const char *e)
{
    for (; s < e; s++) {
        unsigned char c = (unsigned char)*s;
        if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) return 1;
    }
    return 0;
}

/* Parses one line [s, e) into (index, value); 1 = parsed, 0 = blank/comment,
 * -1 = error (*why: the reason). */
static int parse_line(const char *s, const char *e, int *index, double *value, const char **why)
{
    char name[64];
    const char *t;
    int kind;
    while (s < e && is_space(*s)) s++;
    if (s == e || *s == '#') return 0;
    for (t = s; t < e && !is_space(*t) && *t != '#'; t++) {}
    *why = WHY_NAME;
    if (!token_copy(s, t, name, sizeof name)) return -1;
    *index = gait_param_index(name);
    if (*index < 0) return -1;
    for (s = t; s < e && is_space(*s); s++) {}
    for (t = s; t < e && !is_space(*t) && *t != '#'; t++) {}
    *why = WHY_NOVALUE;
    if (t == s) return -1;
    kind = c_number_kind(s, t, value);
    if (kind != NUM_OK) {
        *why = number_why(s, t, kind);
        return -1;
    }
    for (s = t; s < e && is_space(*s); s++) {}
    *why = WHY_TRAILING;
    return (s == e || *s == '#') ? 1 : -1;
}

/* gaitP_params_parse with the reason of an error in *why. */
static int params_parse(const char *text, size_t len, double *p, int *line, size_t line0,
                        const char **why)
{
    double tmp[GAIT_NPARAM];
    const char *s, *end;
    size_t ln = line0; /* not an int: texts may have more than INT_MAX lines */
    if (line) *line = 0;
    *why = NULL;
    if (!p || (!text && len)) {
        *why = !p ? "no vector (p is NULL)" : "no text (NULL with a length)";
        return GAIT_EINVAL;
    }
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
        if (memchr(s, '\0', (size_t)(e - s))) {
            r = -1;
            *why = WHY_BINARY;
        } else {
            r = parse_line(s, e, &idx, &v, why);
            /* a line that fails for a control byte fails as binary data
             * (a line that parses keeps them: the status is unchanged) */
            if (r < 0 && has_control(s, e)) *why = WHY_BINARY;
        }
        if (r < 0) {
            if (line) *line = ln < (size_t)INT_MAX ? (int)ln : INT_MAX;
            return GAIT_EPARSE;
        }
        if (r > 0) tmp[idx] = v;
        if (e == end) break; /* e + 1 would point past the end */
        s = e + 1;
    }
    *why = NULL;
    memcpy(p, tmp, sizeof tmp);
    return GAIT_OK;
}

int gait_params_parse(const char *text, size_t len, double *p, int *line)
{
    return gaitP_params_parse(text, len, p, line, 0);
}

int gait_params_parse_why(const char *text, size_t len, double *p, int *line, const char **why)
{
    const char *w;
    int st = params_parse(text, len, p, line, 0, &w);
    if (why) *why = w;
    return st;
}

int gaitP_params_parse(const char *text, size_t len, double *p, int *line, size_t line0)
{
    const char *w;
    return params_parse(text, len, p, line, line0, &w);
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
        if (n < 0 || (size_t)n >= sizeof line) return total;
        n = (int)c_point(line, (size_t)n);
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
    if (!gait_isfinite(v)) return 0;
    if (f->lo_open ? !(v > f->lo) : !(v >= f->lo)) return 0;
    /* a NaN or infinite h_max is h_max's fault, and must not be compared
     * (an ordered comparison with NaN raises FE_INVALID) */
    if (f->upper == UPPER_H_MAX && !gait_isfinite(e->h_max)) return 1;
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
    int i, kind, st = GAIT_OK;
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
    while (end > value && is_c_space(end[-1])) end--;
    while (value < end && is_c_space(*value)) value++;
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
    kind = value < end ? c_number_kind(value, end, &v) : NUM_BAD;
    if (kind != NUM_OK) {
        w = value < end ? number_why(value, end, kind) : "no value";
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

size_t gaitP_point(char *line, size_t n) { return c_point(line, n); }
