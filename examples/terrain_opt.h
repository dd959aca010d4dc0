/*
 * terrain_opt.h - the tools' --terrain option (docs/terrain.md): one reader
 * of its value for examples/gait.c, optimize.c and walk.c, and one line that
 * describes a terrain for their headers.
 *
 *   --terrain flat | step:H@X | rough:A:L:SEED[:X0] | file:PATH
 *
 * step and rough are the library's text forms (gait_terrain_set); file:PATH
 * reads a file of "x h" lines (m; "-" is standard input) and parses it with
 * gait_terrain_parse. Errors are printed as the tools print theirs:
 *
 *     gait eval: --terrain step:0.1: a step is step:H@X (H m, negative down, at X m)
 *     gait eval: t.txt:3: x not above the previous point's (...): '0.5 0.02'
 *
 * Numbers on the command line are decimal (a 0x... value is refused, as for
 * every option). Header only (static functions).
 */
#ifndef GAIT_TERRAIN_OPT_H
#define GAIT_TERRAIN_OPT_H

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "gait.h"
#include "toolkit.h"

/* Line `line` (1-based) of text, at most 60 bytes, non-printable bytes as
 * \xNN, into buf. */
static const char *terrain_line_text(const char *text, size_t len, int line, char *buf, size_t cap)
{
    size_t i = 0, o = 0;
    int ln = 1;
    while (i < len && ln < line)
        if (text[i++] == '\n') ln++;
    for (; i < len && text[i] != '\n' && o + 5 < cap && o < 60; i++) {
        unsigned char c = (unsigned char)text[i];
        if (c >= 0x20 && c < 0x7f) buf[o++] = (char)c;
        else if (c != '\r') o += (size_t)sprintf(buf + o, "\\x%02x", c);
    }
    buf[o] = '\0';
    return buf;
}

/* The terrain of a --terrain value into *t. Returns 0, 2 (a bad value,
 * message printed: "PREFIX: --terrain VALUE: reason") or 3 (a file that
 * cannot be read or parsed: "PREFIX: PATH:LINE: reason: 'the line'"). */
static int terrain_option(FILE *err, const char *prefix, const char *val, gait_terrain *t)
{
    const char *why = NULL;
    if (!strncmp(val, "file:", 5)) {
        const char *path = val + 5, *shown = strcmp(path, "-") ? path : "standard input";
        size_t len = 0;
        int line = 0, st;
        char *text, show[256];
        if (!*path) {
            fprintf(err, "%s: --terrain file: needs a path (file:PATH)\n", prefix);
            return 2;
        }
        text = tk_read_file(path, TK_DASH_STDIN, &len);
        if (!text) {
            fprintf(err, "%s: --terrain: cannot read %s: %s\n", prefix, shown, strerror(errno));
            return 3;
        }
        st = gait_terrain_parse(text, len, t, &line, &why);
        if (st != GAIT_OK && line > 0)
            fprintf(err, "%s: %s:%d: %s: '%s'\n", prefix, shown, line, why ? why : "parse error",
                    terrain_line_text(text, len, line, show, sizeof show));
        else if (st != GAIT_OK)
            fprintf(err, "%s: %s: %s\n", prefix, shown, why ? why : "parse error");
        free(text);
        return st == GAIT_OK ? 0 : 3;
    }
    if (tk_has_hex(val)) {
        fprintf(err, "%s: --terrain %s: a hexadecimal number; numbers on the command line are "
                "decimal\n", prefix, val);
        return 2;
    }
    if (gait_terrain_set(t, val, &why) != GAIT_OK) {
        fprintf(err, "%s: --terrain %s: %s\n", prefix, val, why ? why : "not a terrain");
        return 2;
    }
    return 0;
}

/* One line saying what t is, e.g. "step -0.05 m at 5 m", "rough: heights in
 * [-0.02, 0.02] m every 0.5 m from 0 m, seed 7", "12 points, x 0 to 9 m,
 * h -0.03 to 0.1 m"; "flat" for the plane. */
static const char *terrain_describe(const gait_terrain *t, char *buf, size_t cap)
{
    if (t->kind == GAIT_TERRAIN_ROUGH) {
        snprintf(buf, cap, "rough: heights in [-%g, %g] m every %g m from %g m, seed %lu", t->amplitude,
                 t->amplitude, t->cell, t->start, t->seed);
    } else if (t->kind == GAIT_TERRAIN_POINTS && t->count == 2 && t->h[0] == 0.0 &&
               t->x[1] == t->x[0] + GAIT_TERRAIN_STEP_WIDTH) {
        snprintf(buf, cap, "step %g m at %g m", t->h[1], t->x[0]);
    } else if (t->kind == GAIT_TERRAIN_POINTS && t->count >= 1 && t->count <= GAIT_TERRAIN_MAXPOINT) {
        double lo = t->h[0], hi = t->h[0];
        long i;
        for (i = 1; i < t->count; i++) {
            if (t->h[i] < lo) lo = t->h[i];
            if (t->h[i] > hi) hi = t->h[i];
        }
        snprintf(buf, cap, "%ld point%s, x %g to %g m, h %g to %g m", t->count, t->count == 1 ? "" : "s",
                 t->x[0], t->x[t->count - 1], lo, hi);
    } else {
        snprintf(buf, cap, "flat");
    }
    return buf;
}

#endif /* GAIT_TERRAIN_OPT_H */
