/* check_terrain.h - what fuzz_terrain.c checks on one input, shared with the
 * replay of tests/fuzz/regress/terrain-* and of the seed corpus
 * tests/fuzz/corpus/terrain/ in tests/test_hostile.c. The input is terrain
 * text (docs/terrain.md):
 *   1. gait_terrain_parse of exactly `size` bytes (no NUL terminator):
 *      GAIT_OK or GAIT_EPARSE; on GAIT_EPARSE a reason, a line in 1..lines
 *      (0 only for a text with no points) and the terrain unchanged; on
 *      GAIT_OK a valid POINTS terrain (gait_terrain_invalid NULL, x strictly
 *      increasing, every value finite, checked here independently);
 *   2. gait_terrain_set of the first line (up to its '\n' or NUL, at most
 *      255 bytes): GAIT_OK with a valid terrain, or GAIT_EPARSE with a reason
 *      and the terrain unchanged;
 *   3. each terrain that parsed: gait_terrain_height finite and within the
 *      terrain's heights at its vertices, between them and far beyond; a
 *      short gait_eval of the default gait on it (check_eval.h's
 *      fuzz_env_base: 0.1 s, at most 5000 derivative calls) meets every
 *      property of check_eval_result. */
#ifndef GAIT_CHECK_TERRAIN_H
#define GAIT_CHECK_TERRAIN_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "../../gait.h"
#include "check_eval.h"

/* Lines as the parser counts them (check_spec.h's rule). */
static int check_terrain_lines(const char *text, size_t len)
{
    size_t i;
    int n = 0;
    for (i = 0; i < len; i++)
        if (text[i] == '\n') n++;
    return n + (len > 0 && text[len - 1] != '\n');
}

/* A terrain that parsed: valid, its heights bounded, and it runs. */
static const char *check_terrain_runs(const gait_terrain *t)
{
    static const double far[4] = {-1e7, -3.5, 0.37, 2e7};
    double lo = 0.0, hi = 0.0, params[GAIT_NPARAM], h, s;
    gait_env env;
    gait_result r;
    long i;
    int st;
    if (gait_terrain_invalid(t, NULL, NULL)) return "a parsed terrain is invalid";
    if (t->kind == GAIT_TERRAIN_POINTS) {
        if (t->count < 1 || t->count > GAIT_TERRAIN_MAXPOINT) return "points: count out of range";
        lo = hi = t->h[0];
        for (i = 0; i < t->count; i++) {
            if (!check_finite(t->x[i]) || !check_finite(t->h[i])) return "points: a value not finite";
            if (i > 0 && !(t->x[i] > t->x[i - 1])) return "points: x not strictly increasing";
            if (t->h[i] < lo) lo = t->h[i];
            if (t->h[i] > hi) hi = t->h[i];
        }
        for (i = 0; i < t->count; i++) {
            double x = i + 1 < t->count ? 0.5 * (t->x[i] + t->x[i + 1]) : t->x[i];
            h = gait_terrain_height(t, t->x[i], &s);
            if (h != t->h[i] || !check_finite(s)) return "height at a vertex is not its h";
            h = gait_terrain_height(t, x, &s);
            if (!(h >= lo && h <= hi) || !check_finite(s)) return "height between vertices out of their range";
        }
    } else if (t->kind == GAIT_TERRAIN_ROUGH) {
        lo = -t->amplitude, hi = t->amplitude;
        if (!(t->cell > 0.0) || !check_finite(t->start)) return "rough: a bad field";
    }
    for (i = 0; i < 4; i++) {
        h = gait_terrain_height(t, far[i], &s);
        if (!(h >= lo && h <= hi) || !check_finite(s)) return "height far away out of range";
    }
    gait_params_default(params);
    fuzz_env_base(&env);
    env.terrain = *t;
    memset(&r, 0x5a, sizeof r);
    st = gait_eval(params, &env, &r);
    if (st == GAIT_EINVAL) return "a valid terrain: GAIT_EINVAL";
    return check_eval_result(params, &env, st, &r);
}

/* Runs one fuzz input. NULL if it passes. */
static const char *check_terrain_input(const uint8_t *data, size_t size)
{
    gait_terrain t, before;
    const char *reason = NULL, *why;
    char *text, first[256];
    size_t n = 0;
    int line = -12345, st;
    text = (char *)malloc(size ? size : 1);
    if (!text) return NULL;
    memcpy(text, data, size);
    memset(&t, 0x5a, sizeof t);
    memcpy(&before, &t, sizeof t);
    st = gait_terrain_parse(text, size, &t, &line, &reason);
    free(text);
    if (st != GAIT_OK && st != GAIT_EPARSE) return "terrain_parse: status neither OK nor EPARSE";
    if (st == GAIT_EPARSE) {
        if (!reason) return "terrain_parse: an error without a reason";
        if (line < 0 || line > check_terrain_lines((const char *)data, size))
            return "terrain_parse: error line out of range";
        if (line == 0 && strncmp(reason, "no points", 9)) return "terrain_parse: line 0 but points";
        if (memcmp(&t, &before, sizeof t) != 0) return "terrain_parse: terrain changed on error";
    } else {
        if (t.kind != GAIT_TERRAIN_POINTS) return "terrain_parse: not a POINTS terrain";
        if ((why = check_terrain_runs(&t)) != NULL) return why;
    }
    /* the first line as a --terrain form */
    while (n < size && n + 1 < sizeof first && data[n] != '\n' && data[n] != '\0') {
        first[n] = (char)data[n];
        n++;
    }
    first[n] = '\0';
    memset(&t, 0x5a, sizeof t);
    reason = NULL;
    st = gait_terrain_set(&t, first, &reason);
    if (st == GAIT_EPARSE) {
        if (!reason) return "terrain_set: an error without a reason";
        if (memcmp(&t, &before, sizeof t) != 0) return "terrain_set: terrain changed on error";
        return NULL;
    }
    if (st != GAIT_OK) return "terrain_set: status neither OK nor EPARSE";
    if (reason) return "terrain_set: a reason on success";
    return check_terrain_runs(&t);
}

#endif
