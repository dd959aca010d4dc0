/*
 * toolkit.h - what every tool needs, written once (style.md, "The tools":
 * Lua's lauxlib, Box2D's shared/): reading a whole file, reading a number
 * from the command line, a clock, loading a parameter or a model file (with
 * env_error.h's messages). Used by examples/gait.c, optimize.c,
 * walk.c, results.c, exo.c, swing.c, bench.c (and the headers they include:
 * terrain_opt.h, gait_study.h, results_experiments.h). The including file
 * defines _POSIX_C_SOURCE 200809L before its first #include (the clock).
 * Header-only, every function static inline (a tool that leaves one unused
 * gets no warning), C99 against libc; tool-side code (it allocates), never
 * part of the library. The reader, the number and the clock print nothing:
 * each tool keeps its own messages; the loaders print the messages the tools
 * share ("PREFIX: ..." on stderr).
 */
#ifndef GAIT_TOOLKIT_H
#define GAIT_TOOLKIT_H

#if !defined(_POSIX_C_SOURCE) || _POSIX_C_SOURCE < 199309L
#error "toolkit.h: define _POSIX_C_SOURCE 200809L before the first #include (tk_now's clock)"
#endif

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "gait.h"
#include "env_error.h"

#define TK_DASH_STDIN 1 /* tk_read_file: "-" is standard input (else a file named "-") */

/* Reads the whole of path into a malloc'd buffer, with a NUL after the last
 * byte (not counted in *len; the text may hold NULs of its own, so parse by
 * *len). With flags TK_DASH_STDIN, "-" is standard input, read to its end
 * and left open. No limit on the size but memory; pipes and terminals are
 * read like files (no seeking). Returns the buffer (free it), or NULL with
 * errno saying why: fopen's reason (ENOENT, EACCES, ...), the failing read's
 * (EISDIR for a directory; EIO where the read left none) or ENOMEM. *len
 * (may be NULL) is set only on success. */
static inline char *tk_read_file(const char *path, int flags, size_t *len)
{
    int from_stdin = (flags & TK_DASH_STDIN) && !strcmp(path, "-");
    FILE *f = from_stdin ? stdin : fopen(path, "rb");
    char *buf = NULL;
    size_t n = 0, cap = 0, got;
    int err = 0;
    if (!f) return NULL;
    do {
        if (cap - n < 2) { /* room for one more byte and the NUL */
            size_t ncap = cap ? 2 * cap : 4096;
            char *nb = ncap > cap ? realloc(buf, ncap) : NULL;
            if (!nb) {
                err = ENOMEM;
                break;
            }
            buf = nb;
            cap = ncap;
        }
        errno = 0;
        got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
    } while (got > 0);
    if (!err && ferror(f)) err = errno ? errno : EIO;
    if (!from_stdin) fclose(f);
    if (err) {
        free(buf);
        errno = err;
        return NULL;
    }
    buf[n] = '\0';
    if (len) *len = n;
    return buf;
}

/* 1 if s holds a hexadecimal number (0x... or 0X..., which strtod reads):
 * numbers on the command line are decimal, so that a tool can refuse
 * --load 0x10 rather than take it for 16 kg. */
static inline int tk_has_hex(const char *s)
{
    for (; *s; s++)
        if (s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) return 1;
    return 0;
}

/* The number s, as strtod reads it (in the C locale: no tool calls
 * setlocale), all of s (leading white space allowed, nothing after), finite
 * and inside a double's range: strtod's ERANGE (an overflow, or an underflow
 * to zero or a subnormal) is refused. Hexadecimal is read: a tool that wants
 * decimal only asks tk_has_hex first. Returns 0, or -1; *v holds strtod's
 * value either way (for a message). */
static inline int tk_number(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end == s || *end != '\0' || errno == ERANGE || !isfinite(*v) ? -1 : 0;
}

/* Seconds on the monotonic clock, from an arbitrary origin: for elapsed
 * wall time (differences), never for a date. */
static inline double tk_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* "preset:NAME" in place of a parameter or model file names a shipped gait
 * (gait presets): its design vector, or its model (model.md's for a preset
 * without one of its own). How gait report and gait optimize hand a preset
 * to the programs linked into gait without a temporary file (docs/cli.md).
 * Returns the preset's index, -1 if path is not of that form, or -2 if NAME
 * is no preset (message printed after "PREFIX: "). */
#define TK_PRESET_FORM "preset:"
static inline int tk_preset_form(const char *prefix, const char *path)
{
    int k;
    if (strncmp(path, TK_PRESET_FORM, sizeof TK_PRESET_FORM - 1) != 0) return -1;
    k = gait_preset_index(path + sizeof TK_PRESET_FORM - 1);
    if (k < 0)
        fprintf(stderr, "%s: %s: no such preset (gait presets lists them; a file of that name: "
                "./%s)\n", prefix, path, path);
    return k < 0 ? -2 : k;
}

/* Reads the parameter file path ("-": standard input, with TK_DASH_STDIN)
 * over p (names it does not set keep their values; "preset:NAME": the
 * preset's whole vector, tk_preset_form). Returns 0, or 3 (the
 * tools' file error, docs/cli.md) with the message printed after "PREFIX: ":
 * "cannot read PATH: REASON", an input with no "name value" line
 * (input_empty), or a parse error with its line, reason and word
 * (input_error). */
static inline int tk_load_params(const char *prefix, const char *path, int flags, double *p)
{
    size_t len;
    int line = 0, st;
    const char *why = NULL;
    char *text;
    gait_env env;
    int k = tk_preset_form(prefix, path);
    if (k >= 0) return gait_preset(k, p, &env) == GAIT_OK ? 0 : 3;
    if (k == -2) return 3;
    text = tk_read_file(path, flags, &len);
    if (!text) {
        fprintf(stderr, "%s: cannot read %s: %s\n", prefix, path, strerror(errno));
        return 3;
    }
    if (input_empty(stderr, prefix, path, text, len, 0)) {
        free(text);
        return 3;
    }
    st = gait_params_parse_why(text, len, p, &line, &why);
    if (st != GAIT_OK) /* the reason with the word it is about */
        input_error(stderr, prefix, path, text, len, line, why ? why : gait_status_string(st),
                    "(gait presets --show level lists them)");
    free(text);
    return st == GAIT_OK ? 0 : 3;
}

/* Reads the model file path (flags as tk_load_params) over *sp (fields it
 * does not set keep their values; "preset:NAME": the preset's whole spec,
 * gait_preset_spec) and checks it (model_error). Returns 0,
 * 3 (unreadable: "PREFIX: cannot read PATH: REASON"; empty; a parse error)
 * or 2 (a field out of range, named with its range: the usage error);
 * message printed. */
static inline int tk_load_model(const char *prefix, const char *path, int flags, gait_spec *sp)
{
    size_t len;
    int st, k = tk_preset_form(prefix, path);
    char *text;
    if (k >= 0) return gait_preset_spec(k, sp) == GAIT_OK ? 0 : 3;
    if (k == -2) return 3;
    text = tk_read_file(path, flags, &len);
    if (!text) {
        fprintf(stderr, "%s: cannot read %s: %s\n", prefix, path, strerror(errno));
        return 3;
    }
    st = model_error(stderr, prefix, path, text, len, sp);
    free(text);
    return st;
}

#endif
