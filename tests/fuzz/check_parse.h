/* check_parse.h - what fuzz_parse.c checks on one input, shared with the
 * replay of tests/fuzz/regress/ and of the seed corpus in
 * tests/test_hostile.c.
 *
 * The input bytes are used three ways:
 *   1. as "name value" text for gait_params_parse (exactly `size` bytes in a
 *      buffer of that size, no NUL terminator), starting from the guess:
 *      status GAIT_OK or GAIT_EPARSE; on GAIT_EPARSE a line in 1..lines and p
 *      unchanged; on GAIT_OK every value finite; the same with line = NULL;
 *   2. split at the first '=' into key and value for gait_env_set (each cut at
 *      its first NUL): GAIT_EINVAL exactly for an unknown key, otherwise
 *      GAIT_OK exactly when strtod reads the value, white space around it
 *      allowed, to a finite number (an integer in [0, 2^31 - 1] for the
 *      counts), the field set to that value and nothing else changed, or
 *      GAIT_EPARSE (env unchanged);
 *   3. the vector from 1 goes through gait_params_format -> gait_params_parse
 *      and must come back bit for bit; a truncated gait_params_format (cap
 *      taken from the first byte) must return the full length, NUL-terminate
 *      a prefix of the full text and write nothing at or past cap. */
#ifndef GAIT_CHECK_PARSE_H
#define GAIT_CHECK_PARSE_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "../../gait.h"

/* Largest formatted vector: 74 lines of a name and 24 characters. */
#define FUZZ_FORMAT_CAP 4096
#define FUZZ_CANARY 32

static int check_parse_finite(double x) { return x - x == 0.0; }

/* Number of lines as the parser counts them: '\n'-separated, the empty rest
 * after a final '\n' not counted. */
static int check_parse_lines(const char *text, size_t len)
{
    size_t i;
    int n = 0;
    for (i = 0; i < len; i++)
        if (text[i] == '\n') n++;
    return n + (len > 0 && text[len - 1] != '\n');
}

/* Parses text (a heap copy of exactly len bytes) starting from `start`. */
static const char *check_parse_text(const char *text, size_t len, const double *start)
{
    double p[GAIT_NPARAM], p2[GAIT_NPARAM];
    int line = -12345, st, st2, i;
    memcpy(p, start, sizeof p);
    memcpy(p2, start, sizeof p2);
    st = gait_params_parse(text, len, p, &line);
    if (st != GAIT_OK && st != GAIT_EPARSE) return "parse: status neither OK nor EPARSE";
    if (st == GAIT_EPARSE) {
        if (line < 1 || line > check_parse_lines(text, len)) return "parse: error line out of range";
        if (memcmp(p, start, sizeof p) != 0) return "parse: p changed on error";
    } else {
        for (i = 0; i < GAIT_NPARAM; i++)
            if (!check_parse_finite(p[i])) return "parse: accepted a non-finite value";
    }
    st2 = gait_params_parse(text, len, p2, NULL);
    if (st2 != st || memcmp(p, p2, sizeof p) != 0) return "parse: line = NULL changes the outcome";
    return NULL;
}

/* Format -> parse round trip of p, and truncated formats with cap `cap`. */
static const char *check_format_roundtrip(const double *p, size_t cap)
{
    static const double zero[GAIT_NPARAM] = {0};
    char full[FUZZ_FORMAT_CAP], small[FUZZ_FORMAT_CAP + FUZZ_CANARY];
    double q[GAIT_NPARAM];
    size_t need, got, i;
    char *heap;
    int line = 0;
    need = gait_params_format(p, NULL, 0);
    if (need == 0 || need >= FUZZ_FORMAT_CAP) return "format: implausible length";
    if (gait_params_format(p, full, sizeof full) != need) return "format: length depends on cap";
    if (strlen(full) != need) return "format: text length differs from the returned one";
    heap = (char *)malloc(need ? need : 1);
    if (!heap) return NULL;
    memcpy(heap, full, need);
    memcpy(q, zero, sizeof q);
    if (gait_params_parse(heap, need, q, &line) != GAIT_OK) {
        free(heap);
        return "format -> parse: the formatted text does not parse";
    }
    free(heap);
    if (memcmp(p, q, sizeof q) != 0) return "format -> parse: not bit-identical";
    /* truncated: nothing written at or past cap, a NUL-terminated prefix */
    if (cap > FUZZ_FORMAT_CAP) cap = FUZZ_FORMAT_CAP;
    memset(small, 0x7e, sizeof small);
    got = gait_params_format(p, small, cap);
    if (got != need) return "format: truncated call returns a different length";
    for (i = cap; i < sizeof small; i++)
        if ((unsigned char)small[i] != 0x7e) return "format: wrote at or past cap";
    if (cap > 0) {
        size_t n = strlen(small); /* terminated within cap, else the canary stops it */
        if (n >= cap) return "format: no NUL within cap";
        if (memcmp(small, full, n) != 0) return "format: truncated text is not a prefix";
    }
    return NULL;
}

/* The env keys: the library's own field table (src/env_fields.def, from
 * which gait_env_set knows its keys), so that a new field cannot be missing
 * here. Each key with its offset and whether it is a count (a long). */
#define CHECK_ENV_DOUBLE 0
#define CHECK_ENV_LONG 1
static const struct check_env_field {
    const char *name;
    size_t offset;
    int is_long;
} check_env_fields[] = {
#define E(name, type, lo, hi, lo_open, hi_open, upper, range) \
    {#name, offsetof(gait_env, name), CHECK_##type},
#include "../../src/env_fields.def"
#undef E
};
#define CHECK_NENV ((int)(sizeof check_env_fields / sizeof check_env_fields[0]))

/* The index of key in check_env_fields, or -1. */
static int check_env_key(const char *key)
{
    int i;
    for (i = 0; i < CHECK_NENV; i++)
        if (strcmp(key, check_env_fields[i].name) == 0) return i;
    return -1;
}

static int check_c_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

/* What gait_env_set must answer for a number field: 1 if strtod (C locale)
 * reads all of value but white space around it to a finite number (an
 * integer in [0, 2^31 - 1] for a count), 0 if not, -1 if not decided here
 * (a hexadecimal number of 128 or more characters, which the library may
 * refuse). */
static int check_env_value_ok(const char *value, int count)
{
    char buf[4096], *end;
    size_t n = strlen(value), b = 0;
    const char *h;
    double v;
    while (n > 0 && check_c_space(value[n - 1])) n--;
    while (b < n && check_c_space(value[b])) b++;
    if (n - b >= sizeof buf) return -1;
    memcpy(buf, value + b, n - b);
    buf[n - b] = '\0';
    h = buf + (buf[0] == '+' || buf[0] == '-');
    if (h[0] == '0' && (h[1] == 'x' || h[1] == 'X') && n - b >= 128) return -1;
    if (buf[0] == '\0') return 0;
    v = strtod(buf, &end);
    if (*end != '\0' || !check_parse_finite(v)) return 0;
    return !count || (v >= 0.0 && v <= 2147483647.0 && v == floor(v));
}

static const char *check_env_set(const char *key, const char *value)
{
    gait_env env, before;
    int st, ok, k = check_env_key(key), is_long;
    gait_env_default(&env);
    before = env;
    st = gait_env_set(&env, key, value);
    if (k >= 0 && check_env_fields[k].offset == offsetof(gait_env, integrator)) {
        if (st != GAIT_OK && st != GAIT_EPARSE) return "env_set: integrator neither OK nor EPARSE";
        if (st != GAIT_OK && memcmp(&env, &before, sizeof env) != 0)
            return "env_set: env changed on error";
        return NULL;
    }
    is_long = k >= 0 && check_env_fields[k].is_long;
    if (k < 0) {
        if (st != GAIT_EINVAL) return "env_set: unknown key not GAIT_EINVAL";
    } else if (st != GAIT_OK && st != GAIT_EPARSE) {
        return "env_set: known key gives neither OK nor EPARSE";
    } else if ((ok = check_env_value_ok(value, is_long)) >= 0 && ok != (st == GAIT_OK)) {
        return ok ? "env_set: refused a number strtod reads (white space around it allowed)"
                  : "env_set: accepted what strtod does not read as one finite number";
    }
    if (st != GAIT_OK) {
        if (memcmp(&env, &before, sizeof env) != 0) return "env_set: env changed on error";
        return NULL;
    }
    {
        /* exactly the named field may change, to strtod's (finite) value */
        gait_env expect = before;
        double v = strtod(value, NULL); /* strtod skips the leading space */
        char *at = (char *)&expect + check_env_fields[k].offset;
        if (!check_parse_finite(v)) return "env_set: accepted a non-finite value";
        if (is_long) {
            long n;
            if (v != floor(v) || v < 0.0) return "env_set: accepted a bad count";
            n = (long)v;
            memcpy(at, &n, sizeof n);
        } else memcpy(at, &v, sizeof v);
        if (memcmp(&env, &expect, sizeof env) != 0) return "env_set: not exactly the field set";
    }
    return NULL;
}

/* Runs one fuzz input through all three uses. NULL if it passes. */
static const char *check_parse_input(const uint8_t *data, size_t size)
{
    double start[GAIT_NPARAM], p[GAIT_NPARAM];
    char *text, *key, *value;
    const char *why;
    size_t eq, n;
    gait_params_guess(start);
    text = (char *)malloc(size ? size : 1);
    if (!text) return NULL;
    memcpy(text, data, size);
    /* never NULL here: (NULL, 0) is a case of tests/test_hostile.c */
    why = check_parse_text(text, size, start);
    /* the parsed vector, for the round trip */
    memcpy(p, start, sizeof p);
    if (!why) gait_params_parse(text, size, p, NULL);
    free(text);
    if (why) return why;
    why = check_format_roundtrip(p, size ? data[0] : 0);
    if (why) return why;
    /* key=value for gait_env_set */
    for (eq = 0; eq < size && data[eq] != '='; eq++) {}
    key = (char *)malloc(eq + 1);
    n = eq < size ? size - eq - 1 : 0;
    value = (char *)malloc(n + 1);
    if (key && value) {
        memcpy(key, data, eq);
        key[eq] = '\0';
        if (n) memcpy(value, data + eq + 1, n);
        value[n] = '\0';
        why = check_env_set(key, value);
    }
    free(key);
    free(value);
    return why;
}

#endif
