/* test_stack.c - the stack sizes gait.h states (GAIT_EVAL_STACK_SIZE,
 * GAIT_SIM_STACK_SIZE, GAIT_SKEL_STACK_SIZE; docs/embedding.md): each call
 * runs to its end in a thread created with pthread_attr_setstacksize of that
 * size, with the same result bits as on the main thread; and, so that the
 * test can fail, gait_eval in a thread smaller than its own gait_sim is seen
 * to die. Each thread runs in a forked child with a 256 KiB guard below its
 * stack, so an overflow faults there instead of writing past it, and the
 * fault ends the child, not the runner. Also: gait_eval_sim gives gait_eval's
 * result to the bit and leaves the finished run in the caller's gait_sim.
 * Sanitizer builds need more stack (AddressSanitizer: 18-80 % deeper): there
 * the sizes are not checked. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#include "../gait.h"
#include "harness.h"
#include "../examples/sanitized.h"

#define GUARD_BYTES (256u << 10)

enum { RUN_EVAL, RUN_EVAL_SIM, RUN_STEP, RUN_SKELETON };

static gait_sim sim;
static gait_frame frame;
static gait_skeleton skel;

typedef struct job {
    int what;
    gait_result r; /* walker runs */
    double y[GAIT_SKEL_NSTATE]; /* skeleton: final state */
    int ok;
} job;

static void walker_env(gait_env *env, double *p, int what)
{
    gait_params_default(p);
    gait_env_default(env); /* 10 s: the whole run, as gait.h states it */
    if (what == RUN_STEP) env->duration = 1.0;
}

static void run(job *j)
{
    gait_env env;
    double p[GAIT_NPARAM];
    long n = 0;
    if (j->what == RUN_SKELETON) {
        gait_model m;
        double q[GAIT_NQ] = {0.0, 1.0796, 0.05, 0.15, 0.20, 0.10, 0.15, 0.20, 0.10};
        double tau[GAIT_NQ] = {0, 0, 0, 11.3, -27.9, 4.1, 11.3, -27.9, 4.1};
        int k;
        gait_model_init(&m, 0.0, 0.0);
        j->ok = gait_skeleton_init(&skel, &m, q, NULL, GAIT_SKEL_ALL, NULL) == GAIT_OK;
        for (k = 1; k <= 500 && j->ok; k++)
            j->ok = gait_skeleton_advance(&skel, tau, k / 1000.0) == GAIT_OK;
        memcpy(j->y, skel.ode.y, sizeof j->y);
        return;
    }
    walker_env(&env, p, j->what);
    if (j->what == RUN_EVAL) {
        j->ok = gait_eval(p, &env, &j->r) == GAIT_OK;
    } else if (j->what == RUN_EVAL_SIM) {
        j->ok = gait_eval_sim(&sim, p, &env, &j->r) == GAIT_OK;
    } else {
        j->ok = gait_sim_init(&sim, p, &env) == GAIT_OK;
        while (j->ok && gait_sim_step(&sim) == GAIT_OK)
            if (n++ % 10 == 0) gait_sim_frame(&sim, &frame);
        gait_sim_frame(&sim, &frame);
        gait_sim_result(&sim, &j->r);
    }
    j->ok = j->ok && j->r.end_reason == GAIT_END_TIME;
}

static void *thread_main(void *arg)
{
    run((job *)arg);
    return NULL;
}

/* Runs job j in a thread of `size` bytes of stack in a forked child and
 * copies its outcome back through a pipe. Returns 1 if it ran to its end, 0
 * if the child died or the run failed, -1 if no thread or child was made. */
static int in_thread(job *j, size_t size, int *signal_no)
{
    int fd[2], status;
    pid_t pid;
    ssize_t got = 0;
    *signal_no = 0;
    if (pipe(fd) != 0) return -1;
    fflush(stdout);
    pid = fork();
    if (pid < 0) {
        close(fd[0]);
        close(fd[1]);
        return -1;
    }
    if (pid == 0) {
        pthread_attr_t attr;
        pthread_t th;
        close(fd[0]);
        if (pthread_attr_init(&attr) != 0 || pthread_attr_setstacksize(&attr, size) != 0 ||
            pthread_attr_setguardsize(&attr, GUARD_BYTES) != 0 ||
            pthread_create(&th, &attr, thread_main, j) != 0)
            _exit(3);
        pthread_join(th, NULL);
        if (write(fd[1], j, sizeof *j) != (ssize_t)sizeof *j) _exit(4);
        _exit(0);
    }
    close(fd[1]);
    while (got < (ssize_t)sizeof *j) {
        ssize_t n = read(fd[0], (char *)j + got, sizeof *j - (size_t)got);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        got += n;
    }
    close(fd[0]);
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    if (WIFSIGNALED(status)) *signal_no = WTERMSIG(status);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 3) return -1;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 && got == (ssize_t)sizeof *j && j->ok;
}

/* Runs `what` in a thread of `size` bytes and compares with ref, the same
 * run on the runner's own stack (NULL: made here). */
static void check_size(int what, size_t size, const char *name, const job *ref)
{
    job t, own;
    int sig, r;
    memset(&t, 0, sizeof t);
    t.what = what;
    if (!ref) {
        memset(&own, 0, sizeof own);
        own.what = what;
        run(&own);
        ref = &own;
    }
    CHECK(ref->ok);
    r = in_thread(&t, size, &sig);
    CHECK(r == 1);
    if (r != 1)
        printf("FAIL %s in a thread of %lu B: %s (signal %d)\n", name, (unsigned long)size,
               r < 0 ? "no thread" : "died or failed", sig);
    if (what == RUN_SKELETON) CHECK(memcmp(t.y, ref->y, sizeof t.y) == 0);
    else CHECK(memcmp(&t.r, &ref->r, sizeof t.r) == 0);
}

static void test_eval_sim(job *a_out)
{
    job a, b;
    gait_result bad;
    gait_env env;
    double p[GAIT_NPARAM];
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    a.what = RUN_EVAL;
    b.what = RUN_EVAL_SIM;
    run(&a);
    run(&b);
    CHECK(a.ok && b.ok);
    CHECK(memcmp(&a.r, &b.r, sizeof a.r) == 0);
    /* the finished run stays in the caller's gait_sim */
    CHECK(gait_sim_done(&sim));
    CHECK(gait_sim_time(&sim) == a.r.t_end);
    /* a NULL sim is an invalid argument, reported like invalid params */
    walker_env(&env, p, RUN_EVAL);
    CHECK(gait_eval_sim(NULL, p, &env, &bad) == GAIT_EINVAL);
    CHECK(bad.objective == GAIT_OBJECTIVE_INVALID && bad.end_status == GAIT_EINVAL);
    CHECK(gait_eval_sim(&sim, NULL, &env, &bad) == GAIT_EINVAL);
    CHECK(bad.objective == GAIT_OBJECTIVE_INVALID);
    CHECK(gait_eval_sim(&sim, p, &env, NULL) == GAIT_EINVAL);
    *a_out = a;
}

void test_stack(void)
{
    job eval;
    test_eval_sim(&eval);
    /* the stated sizes are whole-thread sizes a caller can pass on */
    CHECK(GAIT_EVAL_STACK_SIZE >= PTHREAD_STACK_MIN && GAIT_SIM_STACK_SIZE >= PTHREAD_STACK_MIN &&
          GAIT_SKEL_STACK_SIZE >= PTHREAD_STACK_MIN);
    CHECK(GAIT_EVAL_STACK_SIZE > (long)sizeof(gait_sim) + GAIT_SIM_STACK_SIZE / 4);
    if (SANITIZED) {
        printf("info: stack: a sanitizer build; the stated stack sizes are not checked\n");
        return;
    }
    check_size(RUN_EVAL, GAIT_EVAL_STACK_SIZE, "gait_eval", &eval);
    check_size(RUN_EVAL_SIM, GAIT_SIM_STACK_SIZE, "gait_eval_sim", &eval); /* same bits */
    check_size(RUN_STEP, GAIT_SIM_STACK_SIZE, "the step API", NULL);
    check_size(RUN_SKELETON, GAIT_SKEL_STACK_SIZE, "the skeleton", NULL);
    /* the control: too small a stack is seen to fail (the gait_sim alone
     * does not fit), as a fault in the guard */
    {
        job t;
        int sig, r;
        size_t small = sizeof(gait_sim) * 3 / 4;
        if (small < (size_t)PTHREAD_STACK_MIN) small = PTHREAD_STACK_MIN;
        memset(&t, 0, sizeof t);
        t.what = RUN_EVAL;
        r = in_thread(&t, small, &sig);
        CHECK(r == 0);
        CHECK(sig != 0);
    }
}
