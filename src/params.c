/*
 * params.c - the design-vector table (src/params.def, docs/model.md sec. 9.1)
 * and its text form ("name value" lines; the numbers read and written by
 * text.c).
 *
 * Reads and writes only caller-owned buffers; the tables are const.
 */
#include <limits.h>
#include <stddef.h>
#include <stdio.h>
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

/* The reasons gait_params_parse_why gives besides gaitN_number's (static,
 * so they cannot name the token: the caller has the text and shows it). */
static const char WHY_NAME[] = "unknown design variable";
static const char WHY_NOVALUE[] = "no value after the name";
static const char WHY_TRAILING[] = "trailing text after the value";
static const char WHY_BINARY[] = "a NUL or control byte (binary data, not a text file)";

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
    if (!gaitN_number(s, t, value, why)) return -1;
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
        n = (int)gaitN_point(line, (size_t)n);
        if (buf && total + (size_t)n < cap) memcpy(buf + total, line, (size_t)n + 1);
        else if (buf && cap) buf[total < cap ? total : cap - 1] = '\0';
        total += (size_t)n;
    }
    return total;
}
