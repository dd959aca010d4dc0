/*
 * native.c - the browser page's run of the default gait, natively.
 *
 * Drives examples/web/web.c exactly as the page's JavaScript does (preset
 * "level" as set up by the page, advanced in chunks of simulated time), then
 * evaluates the same gait with gait_eval. Prints "key value" lines that
 * tests/web/check_web.py compares with the page in Chromium:
 *   objective_hex   the objective's IEEE-754 bits, chunked step run
 *   eval_hex        the same from gait_eval (must be equal: exit 1 if not)
 *   objective, end_reason, heel_strikes, strides, pct_*,
 *   eval_ms, eval_cpu_ms  wall and CPU time of the gait_eval
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <string.h>
#include <time.h>

#include "../../gait.h"

/* The shim's exports (examples/web/web.c; offsets as there). */
double *web_frame(void);
int web_setup(int preset, int text_len, double incline, double load, double target_speed,
              double duration, int integrator);
int web_advance(double dt);
const double *web_cycle(void);
double web_eval_default(void);
int web_preset_env(int i);

enum { F_END_REASON = 2, F_OBJ = 4, F_HS_R = 11, F_HS_L = 12, F_INCLINE = 19, F_LOAD,
       F_TARGET, F_DURATION, F_INTEGRATOR = 30 };
enum { C_STRIDES = 0, C_PCT = 8 };

static unsigned long long bits(double x)
{
    unsigned long long u;
    memcpy(&u, &x, sizeof u);
    return u;
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

int main(void)
{
    static const char *const var[6] = {"hip", "knee", "ankle", "mhip", "mknee", "mankle"};
    double *f = web_frame(), obj, eval_obj, t0, eval_ms, eval_cpu_ms;
    clock_t c0;
    const double *c;
    int st, v;

    web_preset_env(0);
    st = web_setup(0, 0, f[F_INCLINE], f[F_LOAD], f[F_TARGET], f[F_DURATION],
                   (int)f[F_INTEGRATOR]);
    if (st != GAIT_OK) {
        fprintf(stderr, "native: web_setup: %s\n", gait_status_string(st));
        return 1;
    }
    while (!web_advance(0.05)) {}
    obj = f[F_OBJ];
    c = web_cycle();
    printf("objective %.17g\nobjective_hex %016llx\n", obj, bits(obj));
    printf("end_reason %d\nheel_strikes %d %d\nstrides %d\n", (int)f[F_END_REASON],
           (int)f[F_HS_R], (int)f[F_HS_L], (int)c[C_STRIDES]);
    for (v = 0; v < 6; v++) printf("pct_%s %.0f\n", var[v], c[C_PCT + v]);

    t0 = now_ms();
    c0 = clock();
    eval_obj = web_eval_default();
    eval_cpu_ms = 1e3 * (double)(clock() - c0) / CLOCKS_PER_SEC;
    eval_ms = now_ms() - t0;
    printf("eval_hex %016llx\neval_ms %.0f\neval_cpu_ms %.0f\n", bits(eval_obj), eval_ms,
           eval_cpu_ms);
    if (bits(eval_obj) != bits(obj)) {
        fprintf(stderr, "native: the chunked run and gait_eval differ\n");
        return 1;
    }
    return 0;
}
