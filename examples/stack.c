/*
 * stack.c - how much stack the library needs, measured (docs/embedding.md).
 *
 * For each way of running it, two figures:
 *   depth   bytes of stack the call writes below its caller's frame: a thread
 *           runs it on a 1 MiB stack painted with a pattern, and the deepest
 *           byte no longer holding the pattern marks the peak (what an RTOS
 *           task or any other stack must leave free for the call);
 *   thread  the smallest pthread_attr_setstacksize with which a thread runs
 *           the call to its end: a binary search to 64 bytes, each try in a
 *           forked child whose thread has a 256 KiB guard, so an overflow
 *           faults in the guard instead of writing past it. It includes
 *           glibc's thread descriptor and static TLS, which sit at the top of
 *           the thread's stack.
 * The ways:
 *   gait_eval        the simulation on the call's stack;
 *   gait_eval_sim    the same evaluation with a static gait_sim;
 *   step API         gait_sim_init, then gait_sim_step to the end with
 *                    gait_sim_frame every 10 steps, and gait_sim_result,
 *                    static gait_sim and gait_frame;
 *   skeleton         gait_skeleton_init, then gait_skeleton_advance at 1 kHz
 *                    under a PD law (examples/stand.c), static gait_skeleton.
 * The walker runs the shipped gait in the default environment for --duration
 * seconds (10, the default duration; every path the run takes is covered).
 *
 *   usage: stack [--duration S] [--label TEXT] [--no-search] [--tsv]
 *
 * --tsv prints the figures as lines "LABEL<TAB>KIND<TAB>NAME<TAB>VALUE"
 * instead of the table: KIND compiler (NAME id: "gcc 12.2.0"), machine (arch,
 * libc), sizeof (the public structs), depth and thread (per path; a thread
 * of "<=16384" is PTHREAD_STACK_MIN) and stated (gait.h's sizes).
 *
 * `make stack-sizes` builds the library and this program with each compiler
 * and optimisation level, prints the table and writes the figures to
 * docs/generated/stack.tsv, from which tests/doc_figures.sh fills the figures
 * of the docs (make check-docs measures again and compares). Exit 0, or 1 if
 * a run failed or a measurement could not be made.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include "gait.h"
#include "sanitized.h" /* sanitizer builds: figures reported, not held against gait.h's */
#include "standpd.h"

#define PAINT_BYTES (1u << 20)
#define PAINT 0xA5
#define GUARD_BYTES (256u << 10)
#define SEARCH_STEP 64u

enum { PATH_EVAL, PATH_EVAL_SIM, PATH_STEP, PATH_SKELETON, NPATH };
static const char *const path_name[NPATH] = {"gait_eval", "gait_eval_sim", "step API",
                                             "skeleton"};

/* Caller-owned objects of the paths that keep them off the stack. */
static gait_sim sim;
static gait_frame frame;
static gait_skeleton skel;

typedef struct job {
    int path;
    double duration;
    int ok;                /* the run reached its end */
    const char *entry;     /* a local of the thread's first frame */
} job;

static int run_walker(const job *j)
{
    gait_env env;
    gait_result r;
    double p[GAIT_NPARAM];
    long n = 0;
    gait_params_default(p);
    gait_env_default(&env);
    env.duration = j->duration;
    if (j->path == PATH_EVAL) {
        if (gait_eval(p, &env, &r) != GAIT_OK) return 0;
    } else if (j->path == PATH_EVAL_SIM) {
        if (gait_eval_sim(&sim, p, &env, &r) != GAIT_OK) return 0;
    } else {
        if (gait_sim_init(&sim, p, &env) != GAIT_OK) return 0;
        while (gait_sim_step(&sim) == GAIT_OK)
            if (n++ % 10 == 0) gait_sim_frame(&sim, &frame);
        gait_sim_frame(&sim, &frame);
        gait_sim_result(&sim, &r);
    }
    return r.end_reason == GAIT_END_TIME;
}

/* The skeleton standing under the PD law of examples/stand.c. */
static int run_skeleton(const job *j)
{
    gait_model m;
    double ref[GAIT_NQ], tau[GAIT_NQ];
    long k, ticks = (long)(j->duration * 1000.0 + 0.5);
    gait_model_init(&m, 0.0, 0.0);
    standing_pose(&m, ref);
    if (gait_skeleton_init(&skel, &m, ref, NULL, GAIT_SKEL_ALL, NULL) != GAIT_OK) return 0;
    for (k = 0; k < ticks; k++) {
        pd_control(ref, skel.ode.y, skel.ode.y + GAIT_NQ, tau);
        if (gait_skeleton_advance(&skel, tau, (double)(k + 1) / 1000.0) != GAIT_OK) return 0;
    }
    return 1;
}

static void *job_thread(void *arg)
{
    job *j = (job *)arg;
    volatile char mark = 0;
    j->entry = (const char *)&mark;
    j->ok = j->path == PATH_SKELETON ? run_skeleton(j) : run_walker(j);
    return NULL;
}

/* Peak depth below the thread's first frame on a painted stack; -1 if the
 * thread could not be made or the run failed. */
static long paint_depth(int path, double duration)
{
    unsigned char *buf = NULL;
    pthread_attr_t attr;
    pthread_t th;
    job j;
    size_t i = 0;
    long depth = -1;
    void *mem;
    if (posix_memalign(&mem, 4096, PAINT_BYTES) != 0) return -1;
    buf = mem;
    memset(buf, PAINT, PAINT_BYTES);
    memset(&j, 0, sizeof j);
    j.path = path;
    j.duration = duration;
    if (pthread_attr_init(&attr) == 0) {
        if (pthread_attr_setstack(&attr, buf, PAINT_BYTES) == 0 &&
            pthread_create(&th, &attr, job_thread, &j) == 0) {
            pthread_join(th, NULL);
            while (i < PAINT_BYTES && buf[i] == PAINT) i++;
            if (j.ok) depth = (long)(j.entry - (const char *)(buf + i));
        }
        pthread_attr_destroy(&attr);
    }
    free(buf);
    return depth;
}

/* 1 if a thread of the given stack size runs the path to its end, 0 if it
 * dies or fails, -1 if no such thread can be made. In a forked child, so a
 * fault ends the child only. */
static int runs_with(int path, double duration, size_t size)
{
    pid_t pid;
    int status;
    fflush(stdout);
    pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        pthread_attr_t attr;
        pthread_t th;
        job j;
        memset(&j, 0, sizeof j);
        j.path = path;
        j.duration = duration;
        if (pthread_attr_init(&attr) != 0 || pthread_attr_setstacksize(&attr, size) != 0 ||
            pthread_attr_setguardsize(&attr, GUARD_BYTES) != 0 ||
            pthread_create(&th, &attr, job_thread, &j) != 0)
            _exit(3);
        pthread_join(th, NULL);
        _exit(j.ok ? 0 : 1);
    }
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 3) return -1;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/* Smallest working thread stack size, to SEARCH_STEP bytes; 0 if the search
 * failed. Starts from the painted depth (a lower bound, give or take the
 * thread's own top of stack). */
static size_t thread_minimum(int path, double duration, long depth)
{
    size_t lo, hi, min = (size_t)PTHREAD_STACK_MIN;
    int r;
    hi = ((size_t)(depth > 0 ? depth : 0) + 8192u + SEARCH_STEP - 1) / SEARCH_STEP * SEARCH_STEP;
    if (hi < min) hi = min;
    while ((r = runs_with(path, duration, hi)) == 0) {
        if (hi >= (64u << 20)) return 0;
        hi *= 2;
    }
    if (r < 0) return 0;
    if (runs_with(path, duration, min) == 1) return min;
    lo = min; /* fails */
    while (hi - lo > SEARCH_STEP) {
        size_t mid = lo + (hi - lo) / 2 / SEARCH_STEP * SEARCH_STEP;
        if (mid <= lo) mid = lo + SEARCH_STEP;
        r = runs_with(path, duration, mid);
        if (r < 0) return 0;
        if (r) hi = mid;
        else lo = mid;
    }
    return hi;
}

/* The compiler as "gcc 12.2.0" or "clang 14.0.6". */
static void compiler_id(char *buf, size_t cap)
{
#if defined(__clang__)
    snprintf(buf, cap, "clang %d.%d.%d", __clang_major__, __clang_minor__, __clang_patchlevel__);
#elif defined(__GNUC__)
    snprintf(buf, cap, "gcc %d.%d.%d", __GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
    snprintf(buf, cap, "unknown");
#endif
}

/* The figures as TSV lines (see the top of the file). */
static void tsv_head(const char *label)
{
    char cc[64], libc[64] = "unknown libc";
    struct utsname u;
    compiler_id(cc, sizeof cc);
#ifdef _CS_GNU_LIBC_VERSION
    if (confstr(_CS_GNU_LIBC_VERSION, libc, sizeof libc) == 0) snprintf(libc, sizeof libc, "unknown libc");
#endif
    printf("%s\tcompiler\tid\t%s\n", label, cc);
    printf("%s\tmachine\tarch\t%s\n", label, uname(&u) == 0 ? u.machine : "unknown");
    printf("%s\tmachine\tlibc\t%s\n", label, libc);
#define SIZE_LINE(T) printf("%s\tsizeof\t%s\t%lu\n", label, #T, (unsigned long)sizeof(T))
    SIZE_LINE(gait_sim);
    SIZE_LINE(gait_env);
    SIZE_LINE(gait_terrain);
    SIZE_LINE(gait_model);
    SIZE_LINE(gait_spec);
    SIZE_LINE(gait_result);
    SIZE_LINE(gait_frame);
    SIZE_LINE(gait_ode);
    SIZE_LINE(gait_skeleton);
#undef SIZE_LINE
    printf("%s\tstated\tGAIT_EVAL_STACK_SIZE\t%ld\n", label, (long)GAIT_EVAL_STACK_SIZE);
    printf("%s\tstated\tGAIT_SIM_STACK_SIZE\t%ld\n", label, (long)GAIT_SIM_STACK_SIZE);
    printf("%s\tstated\tGAIT_SKEL_STACK_SIZE\t%ld\n", label, (long)GAIT_SKEL_STACK_SIZE);
}

static int parse_args(int argc, char **argv, double *duration, const char **label,
                      int *search, int *tsv)
{
    int i;
    for (i = 1; i < argc; i++) {
        char *end;
        if (!strcmp(argv[i], "--duration") && i + 1 < argc) {
            *duration = strtod(argv[++i], &end);
            if (*end || !(*duration > 0.0 && *duration <= 3600.0)) return 0;
        } else if (!strcmp(argv[i], "--label") && i + 1 < argc) {
            *label = argv[++i];
        } else if (!strcmp(argv[i], "--no-search")) {
            *search = 0;
        } else if (!strcmp(argv[i], "--tsv")) {
            *tsv = 1;
        } else {
            return 0;
        }
    }
    return 1;
}

int main(int argc, char **argv)
{
    double duration = 10.0;
    const char *label = "this build";
    int search = 1, tsv = 0, p, failed = 0;
    if (!parse_args(argc, argv, &duration, &label, &search, &tsv)) {
        fprintf(stderr, "usage: %s [--duration S (0, 3600]] [--label TEXT] [--no-search] [--tsv]\n",
                argv[0]);
        return 2;
    }
    if (getenv("LD_PRELOAD") && strstr(getenv("LD_PRELOAD"), "vgpreload")) {
        printf("stack: not measured under valgrind (it treats a finished thread's stack as"
               " inaccessible)\n");
        return 0;
    }
    if (SANITIZED) search = 0;
    if (tsv) tsv_head(label);
    else {
        printf("stack: %s (compiler %s), %g s runs; bytes\n", label,
#ifdef __VERSION__
               __VERSION__,
#else
               "unknown",
#endif
               duration);
        if (SANITIZED) printf("  (a sanitizer build: depths only, not held against gait.h's figures)\n");
        printf("  %-14s %8s %9s   stated (gait.h)\n", "path", "depth", "thread");
    }
    for (p = 0; p < NPATH; p++) {
        long depth = paint_depth(p, duration);
        size_t thread = depth > 0 && search ? thread_minimum(p, duration, depth) : 0;
        long stated = p == PATH_EVAL ? GAIT_EVAL_STACK_SIZE
                      : p == PATH_SKELETON ? GAIT_SKEL_STACK_SIZE : GAIT_SIM_STACK_SIZE;
        int over = search && !SANITIZED && thread > (size_t)stated;
        char th[32];
        if (!search) snprintf(th, sizeof th, "-");
        else snprintf(th, sizeof th, "%s%lu", thread == (size_t)PTHREAD_STACK_MIN ? "<=" : "",
                      (unsigned long)thread);
        if (depth <= 0 || (search && thread == 0)) failed = 1;
        if (tsv) {
            printf("%s\tdepth\t%s\t%ld\n", label, path_name[p], depth);
            if (search) printf("%s\tthread\t%s\t%s\n", label, path_name[p], th);
        } else
            printf("  %-14s %8ld %9s   %ld%s\n", path_name[p], depth, th, stated,
                   over ? "  EXCEEDED" : "");
        if (over) failed = 1;
    }
    if (!tsv)
        printf("  (depth: below the caller's frame; thread: smallest pthread_attr_setstacksize,"
               " <= for PTHREAD_STACK_MIN)\n");
    return failed;
}
