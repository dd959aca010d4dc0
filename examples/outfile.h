/*
 * outfile.h - the tools' one way of writing an output file (examples/gait.c,
 * walk.c, optimize.c, results.c; tests/test_outfile.c). Header-only, every
 * function static, so it needs no build rule of its own; tool-side code (it
 * allocates), never part of the library.
 *
 * The rule (docs/cli.md, "Output files"):
 *   - a regular file, or a name not taken yet, is written to a temporary file
 *     in the same directory (PATH.tmpXXXXXX, with the old file's permissions,
 *     or the umask's for a new one), flushed and synced, and renamed over PATH
 *     only when all of it was written: a failed or interrupted write leaves
 *     the old file as it was, never half a file;
 *   - a character device (/dev/null, /dev/tty) is written into, never replaced;
 *   - "-" is standard output where the tool passes OUTFILE_DASH;
 *   - anything else is refused, not followed and not replaced: a symbolic
 *     link (give the file it points to), a directory, a fifo, a socket, a
 *     block device; and an existing file without write permission.
 * outfile_check answers, before a long run, whether the output can be
 * written (by creating and removing a temporary file where it would go);
 * outfile_open checks again when it is time to write, and outfile_close
 * reports any failed write: the caller exits with its file error (3), never
 * with a success message.
 */
#ifndef GAIT_OUTFILE_H
#define GAIT_OUTFILE_H

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#define OUTFILE_DASH 1 /* "-" is standard output (else a file named "-") */

typedef struct outfile {
    FILE *f;          /* write here (NULL: not open) */
    const char *path; /* the output as given */
    char *tmp;        /* the temporary file renamed to path on success; NULL
                         when written in place (standard output, a device) */
    char why[320];    /* the reason of the last failure */
} outfile;

/* What path is, by lstat (a link is not followed): 0 nothing there yet, 1 a
 * regular file (its permission bits in *mode), 2 a character device, 3
 * standard output; -1 refused, the reason in why. */
static int outfile_kind_(const char *path, int flags, mode_t *mode, char *why, size_t cap)
{
    struct stat st;
    size_t n = strlen(path);
    if (n == 0) {
        snprintf(why, cap, "an empty file name");
        return -1;
    }
    if ((flags & OUTFILE_DASH) && !strcmp(path, "-")) return 3;
    if (path[n - 1] == '/') {
        snprintf(why, cap, "names a directory, not a file");
        return -1;
    }
    if (lstat(path, &st) != 0) {
        if (errno == ENOENT) return 0;
        snprintf(why, cap, "%s", strerror(errno));
        return -1;
    }
    if (S_ISLNK(st.st_mode)) {
        snprintf(why, cap, "a symbolic link: outputs are not written through links%s, give the "
                 "file it points to", flags & OUTFILE_DASH ? " (- is standard output)" : "");
        return -1;
    }
    if (S_ISDIR(st.st_mode)) {
        snprintf(why, cap, "a directory");
        return -1;
    }
    if (S_ISCHR(st.st_mode)) return 2;
    if (!S_ISREG(st.st_mode)) {
        snprintf(why, cap, "not a regular file (a %s is not written)",
                 S_ISFIFO(st.st_mode) ? "fifo" : S_ISBLK(st.st_mode) ? "block device" : "socket");
        return -1;
    }
    if (access(path, W_OK) != 0) {
        snprintf(why, cap, "not writable: %s", strerror(errno));
        return -1;
    }
    *mode = st.st_mode & 07777;
    return 1;
}

/* Creates the temporary file PATH.tmpXXXXXX (its name, malloc'd, in *tmp)
 * and returns its descriptor, or -1 with the reason in why. */
static int outfile_temp_(const char *path, char **tmp, char *why, size_t cap)
{
    size_t n = strlen(path);
    const char *slash = strrchr(path, '/');
    int fd;
    *tmp = malloc(n + sizeof ".tmpXXXXXX");
    if (!*tmp) {
        snprintf(why, cap, "out of memory");
        return -1;
    }
    memcpy(*tmp, path, n);
    memcpy(*tmp + n, ".tmpXXXXXX", sizeof ".tmpXXXXXX");
    fd = mkstemp(*tmp);
    if (fd < 0) {
        /* the directory the file would go into, as given */
        int e = errno, dn = slash ? (int)(slash - path) : 1;
        snprintf(why, cap, "cannot create a file in %.*s: %s", dn > 0 ? dn : 1,
                 slash ? (dn > 0 ? path : "/") : ".", strerror(e));
        free(*tmp);
        *tmp = NULL;
    }
    return fd;
}

/* Can path be written? 0, or -1 with the reason in why (of size cap).
 * Nothing is left behind: a probe file is created and removed again. */
static int outfile_check(const char *path, int flags, char *why, size_t cap)
{
    mode_t mode = 0;
    char *tmp;
    int fd, kind = outfile_kind_(path, flags, &mode, why, cap);
    if (kind < 0) return -1;
    if (kind == 3) return 0;
    if (kind == 2) {
        fd = open(path, O_WRONLY | O_NOCTTY);
        if (fd < 0) {
            snprintf(why, cap, "%s", strerror(errno));
            return -1;
        }
        close(fd);
        return 0;
    }
    fd = outfile_temp_(path, &tmp, why, cap);
    if (fd < 0) return -1;
    close(fd);
    remove(tmp);
    free(tmp);
    return 0;
}

/* Opens path for writing (the rule above): 0 with o->f to write to, or -1
 * with the reason in o->why. */
static int outfile_open(outfile *o, const char *path, int flags)
{
    mode_t mode = 0, mask;
    int fd, kind;
    memset(o, 0, sizeof *o);
    o->path = path;
    kind = outfile_kind_(path, flags, &mode, o->why, sizeof o->why);
    if (kind < 0) return -1;
    if (kind == 3) {
        o->f = stdout;
        return 0;
    }
    if (kind == 2) {
        fd = open(path, O_WRONLY | O_NOCTTY);
        if (fd < 0 || !(o->f = fdopen(fd, "w"))) {
            snprintf(o->why, sizeof o->why, "%s", strerror(errno));
            if (fd >= 0) close(fd);
            return -1;
        }
        return 0;
    }
    if (kind == 0) { /* a new file: the permissions the umask leaves */
        mask = umask(022);
        umask(mask);
        mode = 0666 & ~mask;
    }
    fd = outfile_temp_(path, &o->tmp, o->why, sizeof o->why);
    if (fd < 0) return -1;
    if (fchmod(fd, mode) != 0 || !(o->f = fdopen(fd, "w"))) {
        snprintf(o->why, sizeof o->why, "%s", strerror(errno));
        close(fd);
        remove(o->tmp);
        free(o->tmp);
        o->tmp = NULL;
        return -1;
    }
    return 0;
}

/* Ends the write: with commit, flushes, syncs and renames the temporary file
 * over the path (0, or -1 with the reason in o->why: a write failed, or the
 * path became something that is not replaced); without, discards what was
 * written (the old file stays) and returns 0. */
static int outfile_close(outfile *o, int commit)
{
    int bad = 0;
    mode_t mode;
    char why[sizeof o->why];
    if (!o->f) return -1;
    if (fflush(o->f) != 0) {
        snprintf(o->why, sizeof o->why, "%s", strerror(errno));
        bad = 1;
    } else if (ferror(o->f)) {
        snprintf(o->why, sizeof o->why, "a write failed");
        bad = 1;
    }
    if (o->f == stdout) {
        o->f = NULL;
        return bad && commit ? -1 : 0;
    }
    if (!bad && commit && o->tmp && fsync(fileno(o->f)) != 0) {
        snprintf(o->why, sizeof o->why, "%s", strerror(errno));
        bad = 1;
    }
    if (fclose(o->f) != 0 && !bad) {
        snprintf(o->why, sizeof o->why, "%s", strerror(errno));
        bad = 1;
    }
    o->f = NULL;
    if (!o->tmp) return bad && commit ? -1 : 0;
    /* what is at the path now must still be a file that may be replaced */
    if (!bad && commit) {
        int kind = outfile_kind_(o->path, 0, &mode, why, sizeof why);
        if (kind < 0 || kind == 2) {
            snprintf(o->why, sizeof o->why, "%s", kind < 0 ? why : "a device now (not replaced)");
            bad = 1;
        }
    }
    if (!bad && commit && rename(o->tmp, o->path) != 0) {
        snprintf(o->why, sizeof o->why, "%s", strerror(errno));
        bad = 1;
    }
    if (bad || !commit) remove(o->tmp);
    free(o->tmp);
    o->tmp = NULL;
    return bad && commit ? -1 : 0;
}

#endif
