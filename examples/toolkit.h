/*
 * toolkit.h - what every tool needs, written once (style.md, "The tools":
 * Lua's lauxlib, Box2D's shared/): reading a whole file. Used by
 * examples/gait.c, optimize.c, walk.c, results.c, exo.c, swing.c (and the
 * headers they include: terrain_opt.h, gait_study.h, results_experiments.h).
 * Header-only, every function static inline (a tool that leaves one unused
 * gets no warning), C99 against libc; tool-side code (it allocates), never
 * part of the library. Each tool keeps its own messages: these functions
 * print nothing and leave the wording to the caller.
 */
#ifndef GAIT_TOOLKIT_H
#define GAIT_TOOLKIT_H

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

#endif
