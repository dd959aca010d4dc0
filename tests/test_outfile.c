/* test_outfile.c - the tools' output files (examples/outfile.h): a new file
 * and a replaced one get all of their text or none of it, keep their
 * permissions and leave no temporary file; a discarded write leaves the old
 * file; a symbolic link, a directory, a fifo, a missing directory and an
 * unwritable file are refused by the check before any work and by the open,
 * and are still what they were; a character device is written into, not
 * replaced, and a failed write to it (/dev/full) is reported by the close. */
#define _XOPEN_SOURCE 700 /* mknod */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "../examples/outfile.h"
#include "harness.h"

static char dir[1024];

static const char *at(const char *name)
{
    static char buf[4][1200];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

/* The file's text, up to 255 bytes ("" if unreadable). */
static const char *text_of(const char *path)
{
    static char buf[256];
    FILE *f = fopen(path, "rb");
    size_t n = 0;
    if (f) {
        n = fread(buf, 1, sizeof buf - 1, f);
        fclose(f);
    }
    buf[n] = '\0';
    return buf;
}

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* Entries of dir whose name has ".tmp" in it (leftover temporary files). */
static int leftovers(void)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;
    if (!d) return -1;
    while ((e = readdir(d)) != NULL)
        if (strstr(e->d_name, ".tmp")) n++;
    closedir(d);
    return n;
}

static mode_t mode_of(const char *path, int follow)
{
    struct stat st;
    if ((follow ? stat(path, &st) : lstat(path, &st)) != 0) return 0;
    return st.st_mode;
}

/* The path is refused by the check and by the open, with a reason that has
 * `reason` in it. */
static void refused(const char *path, const char *reason)
{
    outfile o;
    char why[320];
    int st = outfile_check(path, 0, why, sizeof why);
    CHECK(st == -1);
    if (st == -1 && !strstr(why, reason)) printf("FAIL outfile: %s: '%s' lacks '%s'\n", path, why, reason);
    CHECK(st == -1 && strstr(why, reason) != NULL);
    CHECK(outfile_open(&o, path, 0) == -1 && o.f == NULL && strstr(o.why, reason) != NULL);
    CHECK(leftovers() == 0);
}

void test_outfile(void)
{
    outfile o;
    char why[320];
    mode_t mask;
    const char *t = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/gait-outfile-XXXXXX", t && *t && strlen(t) < 900 ? t : "/tmp");
    if (!mkdtemp(dir)) {
        printf("FAIL outfile: mkdtemp failed\n");
        harness_fail++;
        return;
    }

    /* a new file: all of it, the umask's permissions, no temporary file */
    CHECK(outfile_check(at("new.txt"), 0, why, sizeof why) == 0);
    CHECK(access(at("new.txt"), F_OK) != 0 && leftovers() == 0); /* the check leaves nothing */
    CHECK(outfile_open(&o, at("new.txt"), 0) == 0 && o.f != NULL);
    fputs("2.385 first\n", o.f);
    CHECK(access(at("new.txt"), F_OK) != 0); /* nothing at the path before the close */
    CHECK(outfile_close(&o, 1) == 0);
    CHECK(!strcmp(text_of(at("new.txt")), "2.385 first\n"));
    mask = umask(022);
    umask(mask);
    CHECK((mode_of(at("new.txt"), 0) & 0777) == (0666 & ~mask));
    CHECK(leftovers() == 0);

    /* a replaced file: the new text, its own permissions kept */
    chmod(at("new.txt"), 0640);
    CHECK(outfile_open(&o, at("new.txt"), 0) == 0);
    fputs("7.5 second\n", o.f);
    CHECK(!strcmp(text_of(at("new.txt")), "2.385 first\n")); /* the old text until the close */
    CHECK(outfile_close(&o, 1) == 0);
    CHECK(!strcmp(text_of(at("new.txt")), "7.5 second\n"));
    CHECK((mode_of(at("new.txt"), 0) & 0777) == 0640);

    /* a discarded write: the old file as it was */
    CHECK(outfile_open(&o, at("new.txt"), 0) == 0);
    fputs("never\n", o.f);
    CHECK(outfile_close(&o, 0) == 0);
    CHECK(!strcmp(text_of(at("new.txt")), "7.5 second\n") && leftovers() == 0);

    /* "-" is standard output only when asked for */
    CHECK(outfile_check("-", OUTFILE_DASH, why, sizeof why) == 0);
    CHECK(outfile_open(&o, "-", OUTFILE_DASH) == 0 && o.f == stdout && o.tmp == NULL);
    CHECK(outfile_close(&o, 1) == 0);

    /* refused: a missing directory, a directory, a symbolic link (to a
     * file, and dangling), a fifo, an unwritable file, an empty name */
    refused(at("nodir/x.txt"), "cannot create a file in");
    refused(at("nodir/x.txt"), "No such file or directory");
    mkdir(at("sub"), 0755);
    refused(at("sub"), "a directory");
    refused(at("sub/"), "names a directory");
    CHECK(symlink("new.txt", at("link.txt")) == 0);
    refused(at("link.txt"), "a symbolic link");
    CHECK(S_ISLNK(mode_of(at("link.txt"), 0)) && !strcmp(text_of(at("new.txt")), "7.5 second\n"));
    CHECK(symlink("nothing-here", at("dangling.txt")) == 0);
    refused(at("dangling.txt"), "a symbolic link");
    CHECK(access(at("nothing-here"), F_OK) != 0);
    CHECK(mkfifo(at("fifo"), 0644) == 0);
    refused(at("fifo"), "a fifo");
    CHECK(S_ISFIFO(mode_of(at("fifo"), 0)));
    refused("", "an empty file name");
    if (geteuid() != 0) {
        put(at("ro.txt"), "kept\n");
        chmod(at("ro.txt"), 0444);
        refused(at("ro.txt"), "Permission denied");
        CHECK(!strcmp(text_of(at("ro.txt")), "kept\n"));
        chmod(at("sub"), 0555);
        refused(at("sub/x.txt"), "Permission denied");
        chmod(at("sub"), 0755);
    } else if (access("/proc/version", F_OK) == 0) {
        /* root may write any file mode: a file of a read-only tree instead */
        char v[256];
        snprintf(v, sizeof v, "%s", text_of("/proc/version"));
        CHECK(outfile_check("/proc/version", 0, why, sizeof why) == -1);
        CHECK(!strcmp(text_of("/proc/version"), v));
    }

    /* a character device: written into, not replaced; /dev/full's failure
     * is the close's. As root, copies of /dev/null and /dev/full (mknod), so
     * that a broken rule could never replace the system's own. */
    {
        const char *null = "/dev/null", *full = "/dev/full";
        if (geteuid() == 0) {
            struct stat sn, sf;
            null = full = NULL;
            if (stat("/dev/null", &sn) == 0 && S_ISCHR(sn.st_mode) && stat("/dev/full", &sf) == 0 &&
                S_ISCHR(sf.st_mode) && mknod(at("null"), S_IFCHR | 0666, sn.st_rdev) == 0 &&
                mknod(at("full"), S_IFCHR | 0666, sf.st_rdev) == 0 &&
                outfile_check(at("null"), 0, why, sizeof why) == 0)
                null = at("null"), full = at("full");
            else printf("info: outfile: mknod failed: the device cases are not checked\n");
        }
        if (null) {
            CHECK(outfile_check(null, 0, why, sizeof why) == 0);
            CHECK(outfile_open(&o, null, 0) == 0 && o.tmp == NULL);
            fputs("discarded\n", o.f);
            CHECK(outfile_close(&o, 1) == 0);
            CHECK(S_ISCHR(mode_of(null, 0)));
        }
        if (full && access(full, W_OK) == 0) {
            CHECK(outfile_open(&o, full, 0) == 0 && o.tmp == NULL);
            fputs("no room\n", o.f);
            CHECK(outfile_close(&o, 1) == -1 && strstr(o.why, "No space") != NULL);
            CHECK(S_ISCHR(mode_of(full, 0)));
        }
        remove(at("null"));
        remove(at("full"));
    }

    /* the path turned into a link while it was written: not replaced */
    CHECK(outfile_open(&o, at("race.txt"), 0) == 0);
    fputs("late\n", o.f);
    CHECK(symlink("new.txt", at("race.txt")) == 0);
    CHECK(outfile_close(&o, 1) == -1 && strstr(o.why, "symbolic link") != NULL);
    CHECK(S_ISLNK(mode_of(at("race.txt"), 0)) && leftovers() == 0);

    remove(at("race.txt"));
    remove(at("fifo"));
    remove(at("dangling.txt"));
    remove(at("link.txt"));
    remove(at("ro.txt"));
    rmdir(at("sub"));
    remove(at("new.txt"));
    CHECK(rmdir(dir) == 0); /* nothing else was left in it */
}
