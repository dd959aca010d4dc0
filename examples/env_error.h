/*
 * env_error.h - what the command-line tools print for an environment that
 * gait_env_check refuses: the first invalid field (gait_env_invalid), its
 * value and its allowed range, for example
 *
 *     gait eval: invalid environment: h_max = 0.01 is outside (0, 0.005] s
 *     gait eval: invalid environment: incline = 50 deg (0.8727 rad) is outside (-45, 45) deg
 *
 * The incline is shown in degrees, as the tools' --incline takes it. And
 * the same for a model file (model_error): its parse error with the line and
 * the reason, or its first field out of range with the range. Header only
 * (static inline functions: a tool that leaves one unused gets no warning),
 * for examples/gait.c, walk.c, optimize.c, results.c, swing.c and
 * toolkit.h's loaders (so every tool that includes toolkit.h).
 */
#ifndef GAIT_ENV_ERROR_H
#define GAIT_ENV_ERROR_H

#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include "gait.h"

/* Writes the value of a gait_env field, by name, into buf ("?" for a name
 * not in the table: tests/test_envmsg.c checks that every field of the
 * library's table, src/env_fields.def, is in it). */
static inline void env_error_value(const gait_env *env, const char *field, char *buf, size_t cap)
{
    static const struct {
        const char *name;
        size_t offset;
        int is_long;
    } fields[] = {
        {"incline", offsetof(gait_env, incline), 0}, /* rad; env_error shows it in degrees */
        {"load", offsetof(gait_env, load), 0},
        {"duration", offsetof(gait_env, duration), 0},
        {"target_speed", offsetof(gait_env, target_speed), 0},
        {"rtol", offsetof(gait_env, rtol), 0},
        {"atol", offsetof(gait_env, atol), 0},
        {"h_init", offsetof(gait_env, h_init), 0},
        {"h_min", offsetof(gait_env, h_min), 0},
        {"h_max", offsetof(gait_env, h_max), 0},
        {"max_steps", offsetof(gait_env, max_steps), 1},
        {"max_evals", offsetof(gait_env, max_evals), 1},
        {"integrator", offsetof(gait_env, integrator), 1},
        {"push_fx", offsetof(gait_env, push_fx), 0},
        {"push_fy", offsetof(gait_env, push_fy), 0},
        {"push_start", offsetof(gait_env, push_start), 0},
        {"push_duration", offsetof(gait_env, push_duration), 0},
        {"locate_events", offsetof(gait_env, locate_events), 1},
        {"device_off_t", offsetof(gait_env, device_off_t), 0},
    };
    size_t i;
    snprintf(buf, cap, "?");
    for (i = 0; i < sizeof fields / sizeof fields[0]; i++) {
        const char *at = (const char *)env + fields[i].offset;
        if (strcmp(field, fields[i].name) != 0) continue;
        if (fields[i].is_long) {
            long v;
            memcpy(&v, at, sizeof v);
            snprintf(buf, cap, "%ld", v);
        } else {
            double v;
            memcpy(&v, at, sizeof v);
            snprintf(buf, cap, "%.10g", v);
        }
    }
}

/* If env is invalid, prints "PREFIX: invalid environment: FIELD = VALUE is
 * outside RANGE" to f and returns 1; returns 0 for a valid env. */
static inline int env_error(FILE *f, const char *prefix, const gait_env *env)
{
    const char *range = NULL, *field = gait_env_invalid(env, &range);
    char value[64];
    if (!field) return 0;
    if (!strcmp(field, "incline")) {
        fprintf(f, "%s: invalid environment: incline = %.10g deg (%.4g rad) is outside "
                "(-45, 45) deg\n",
                prefix, env->incline * (180.0 / 3.14159265358979323846), env->incline);
        return 1;
    }
    if (!strcmp(field, "env")) {
        fprintf(f, "%s: invalid environment: none given\n", prefix);
        return 1;
    }
    if (!strncmp(field, "terrain", 7)) { /* its own fields (gait_terrain_invalid) */
        const gait_terrain *t = &env->terrain;
        int k = -1;
        gait_terrain_invalid(t, &k, NULL);
        if (!strcmp(field, "terrain.x") && k >= 0) snprintf(value, sizeof value, "[%d] = %.10g", k, t->x[k]);
        else if (!strcmp(field, "terrain.h") && k >= 0) snprintf(value, sizeof value, "[%d] = %.10g", k, t->h[k]);
        else if (!strcmp(field, "terrain.amplitude")) snprintf(value, sizeof value, " = %.10g", t->amplitude);
        else if (!strcmp(field, "terrain.cell")) snprintf(value, sizeof value, " = %.10g", t->cell);
        else if (!strcmp(field, "terrain.start")) snprintf(value, sizeof value, " = %.10g", t->start);
        else if (!strcmp(field, "terrain.seed")) snprintf(value, sizeof value, " = %lu", t->seed);
        else if (!strcmp(field, "terrain.count")) snprintf(value, sizeof value, " = %ld", t->count);
        else snprintf(value, sizeof value, " = %ld", t->kind);
        fprintf(f, "%s: invalid environment: %s%s is outside %s\n", prefix, field, value,
                range ? range : "its range");
        return 1;
    }
    env_error_value(env, field, value, sizeof value);
    fprintf(f, "%s: invalid environment: %s = %s is outside %s\n", prefix, field, value,
            range ? range : "its range");
    return 1;
}

/* An input with no "name value" line (nothing, or blank lines and comments
 * only) would run the default gait or model unchanged without a word (an
 * empty pipe: gait presets --show nope | gait eval --params -), so the tools
 * refuse it: prints "PREFIX: PATH: empty ..." and returns 1 if text is such
 * an input (is_model: a model file, else a parameter file), 0 otherwise. */
static inline int input_empty(FILE *f, const char *prefix, const char *path, const char *text, size_t len,
                              int is_model)
{
    size_t i = 0;
    while (i < len) {
        while (i < len && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) i++;
        if (i < len && text[i] != '\n' && text[i] != '#') return 0; /* a line with a word */
        while (i < len && text[i] != '\n') i++;
        i++;
    }
    fprintf(f, "%s: %s: empty %s: no \"name value\" line (%s): it would change nothing, so it is "
            "refused\n", prefix, strcmp(path, "-") ? path : "standard input",
            is_model ? "model file" : "parameter file", len ? "blank lines and comments only" : "no text");
    return 1;
}

/* The word [s, e) for a message: at most 40 bytes, a byte that is not
 * printable ASCII as \xNN. */
static inline const char *input_show(const char *s, const char *e, char *buf, size_t cap)
{
    size_t n = 0;
    int k;
    for (k = 0; s < e && k < 40 && n + 5 < cap; s++, k++) {
        unsigned char c = (unsigned char)*s;
        if (c >= 0x20 && c < 0x7f) buf[n++] = (char)c;
        else n += (size_t)snprintf(buf + n, cap - n, "\\x%02x", c);
    }
    if (s < e && n + 4 < cap) {
        memcpy(buf + n, "...", 3);
        n += 3;
    }
    buf[n] = '\0';
    return buf;
}

static inline int input_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* The words of line `line` (1-based) of text as the parsers split it: w[0]
 * the name, w[1] the value, w[2] what follows (to a '#'), each [start, end). */
static inline void input_words(const char *text, size_t len, int line, const char *w[3][2])
{
    const char *s = text, *end = text + len, *e;
    int k;
    for (k = 1; k < line && s < end; k++) {
        const char *nl = (const char *)memchr(s, '\n', (size_t)(end - s));
        s = nl ? nl + 1 : end;
    }
    e = (const char *)memchr(s, '\n', (size_t)(end - s));
    if (!e) e = end;
    for (k = 0; k < 3; k++) {
        while (s < e && input_space(*s)) s++;
        w[k][0] = s;
        if (k < 2)
            while (s < e && !input_space(*s) && *s != '#') s++;
        else
            while (s < e && *s != '#') s++;
        w[k][1] = s;
        if (s < e && *s == '#') s = e;
    }
    while (w[2][1] > w[2][0] && input_space(w[2][1][-1])) w[2][1]--;
}

/* A parse error of a parameter or model file in the words of the file:
 * "PREFIX: PATH:LINE: " and the library's reason why (gait_params_parse_why,
 * gait_spec_parse: static texts) with the word it is about quoted; hint
 * follows an unknown name (where the names are listed). */
static inline void input_error(FILE *f, const char *prefix, const char *path, const char *text, size_t len,
                               int line, const char *why, const char *hint)
{
    const char *w[3][2];
    char a[200];
    if (!why) why = "parse error";
    input_words(text, len, line, w);
    fprintf(f, "%s: %s:%d: ", prefix, strcmp(path, "-") ? path : "standard input", line);
    if (!strncmp(why, "unknown ", 8))
        fprintf(f, "%s '%s' %s\n", why, input_show(w[0][0], w[0][1], a, sizeof a), hint);
    else if (!strncmp(why, "no value", 8))
        fprintf(f, "no value after '%s'\n", input_show(w[0][0], w[0][1], a, sizeof a));
    else if (!strncmp(why, "not a number", 12) || !strncmp(why, "not finite", 10) ||
             !strncmp(why, "not an integer", 14))
        fprintf(f, "'%s' is %s\n", input_show(w[1][0], w[1][1], a, sizeof a), why);
    else if (!strncmp(why, "out of range", 12))
        fprintf(f, "value %s %s\n", input_show(w[1][0], w[1][1], a, sizeof a), why);
    else if (!strncmp(why, "trailing text", 13))
        fprintf(f, "%s: '%s'\n", why, input_show(w[2][0], w[2][1], a, sizeof a));
    else fprintf(f, "%s\n", why);
}

/* The last line of text whose name is field (0 if none). */
static inline int input_field_line(const char *text, size_t len, const char *field)
{
    const char *w[3][2];
    int line, lines = 1, found = 0;
    size_t i, n = strlen(field);
    for (i = 0; i < len; i++) lines += text[i] == '\n';
    for (line = 1; line <= lines; line++) {
        input_words(text, len, line, w);
        if ((size_t)(w[0][1] - w[0][0]) == n && !memcmp(w[0][0], field, n)) found = line;
    }
    return found;
}

/* Parses a model file's text (path names it in messages) over *sp with
 * gait_spec_parse and checks the result with gait_spec_invalid. Prints
 * "PREFIX: PATH:LINE: REASON" and returns 3 for a parse error (or an empty
 * file, input_empty), "PREFIX: PATH:
 * model field F out of range (allowed: R)" and returns 2 for a field out of
 * range (the tools' exit codes, docs/cli.md); 0 for a good model. */
static inline int model_error(FILE *f, const char *prefix, const char *path, const char *text, size_t len,
                              gait_spec *sp)
{
    int line = 0, st;
    const char *why = NULL, *field, *range = NULL;
    if (input_empty(f, prefix, path, text, len, 1)) return 3;
    st = gait_spec_parse(text, len, sp, &line, &why);
    if (st != GAIT_OK) {
        input_error(f, prefix, path, text, len, line, why ? why : gait_status_string(st),
                    "(gait model --show lists them)");
        return 3;
    }
    if ((field = gait_spec_invalid(sp, &range)) != NULL) {
        /* the line that set it (none: the preset's model under the file) */
        int at = input_field_line(text, len, field);
        const char *w[3][2];
        char a[200];
        if (at) {
            input_words(text, len, at, w);
            fprintf(f, "%s: %s:%d: model field %s = %s out of range (allowed: %s)\n", prefix,
                    strcmp(path, "-") ? path : "standard input", at, field,
                    input_show(w[1][0], w[1][1], a, sizeof a), range);
        } else
            fprintf(f, "%s: %s: model field %s out of range (allowed: %s)\n", prefix, path, field, range);
        return 2;
    }
    return 0;
}

#endif
