/*
 * stand.c - the engine alone: the skeleton held standing by a PD controller.
 *
 * No muscles, reflexes or objective: gait_skeleton_* integrates the 9-DOF
 * skeleton with its ground contact and soft joint limits (gait.h, "the engine
 * alone"; docs/embedding.md) under joint torques this program computes. The
 * controller runs at a fixed rate (1 kHz by default) and holds each torque
 * over its tick (a zero-order hold, as on a robot): a PD law on the six leg
 * joints towards a crouched pose whose feet lie flat under the hips, so the
 * whole-body COM sits over the feet, and an ankle strategy: both ankles damp
 * the sway of the body as a whole (the trunk lean rate). The ankle's own
 * damping must stay small, because at a 1 ms hold a large gain on the light
 * foot's rate is unstable; without the sway damping the body topples within
 * a few seconds. An optional push at the hips (--push N, for 0.1 s from
 * t = 1 s) shows it recover.
 *
 * Prints a line every 0.5 s (hip height, COM, lean, ground force) and a
 * summary. Exit 0 if it is still standing at the end (COM height within 5 cm
 * of its start, both feet on the ground), 1 if it fell, 2 for bad options.
 *
 *   usage: stand [--duration S] [--rate HZ] [--push N] [--quiet]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gait.h"
#include "standpd.h"

static double com_height(const gait_model *m, const double *q)
{
    double c[2];
    gait_com(m, q, NULL, c, NULL);
    return c[1];
}

static int parse_double(const char *s, double *v)
{
    char *end;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && isfinite(*v);
}

int main(int argc, char **argv)
{
    static gait_skeleton sk; /* 5.8 kB: static, so the stack stays small */
    gait_model model;
    double ref[GAIT_NQ], tau[GAIT_NQ], force[GAIT_NSPHERE][2];
    double duration = 5.0, rate = 1000.0, push = 0.0, h0, hmin, h;
    long k, ticks, print_every;
    int i, st = GAIT_OK, quiet = 0, touching, standing;

    for (i = 1; i < argc; i++) {
        double *v = !strcmp(argv[i], "--duration") ? &duration
                    : !strcmp(argv[i], "--rate")   ? &rate
                    : !strcmp(argv[i], "--push")   ? &push
                                                   : NULL;
        if (!strcmp(argv[i], "--quiet")) {
            quiet = 1;
        } else if (!v || i + 1 >= argc || !parse_double(argv[++i], v)) {
            fprintf(stderr, "usage: %s [--duration S (0, 3600]] [--rate HZ [10, 1e5]] "
                            "[--push N] [--quiet]\n", argv[0]);
            return 2;
        }
    }
    if (!(duration > 0.0 && duration <= 3600.0) || !(rate >= 10.0 && rate <= 1e5)) {
        fprintf(stderr, "%s: --duration must be in (0, 3600] s, --rate in [10, 1e5] Hz\n",
                argv[0]);
        return 2;
    }

    gait_model_init(&model, 0.0, 0.0);
    standing_pose(&model, ref);
    st = gait_skeleton_init(&sk, &model, ref, NULL, GAIT_SKEL_ALL, NULL);
    if (st != GAIT_OK) {
        fprintf(stderr, "%s: gait_skeleton_init: %s\n", argv[0], gait_status_string(st));
        return 1;
    }
    h0 = hmin = com_height(&model, sk.ode.y);
    ticks = (long)ceil(duration * rate - 1e-9);
    print_every = (long)floor(0.5 * rate + 0.5);
    if (!quiet) printf("    t (s)  hip y (m)  COM x (m)  COM y (m)  lean (rad)  ground N (N)\n");

    for (k = 0; k < ticks && st == GAIT_OK; k++) {
        const double *q = sk.ode.y, *qd = sk.ode.y + GAIT_NQ;
        double t = (double)k / rate;
        pd_control(ref, q, qd, tau);
        if (t >= 1.0 && t < 1.1) tau[GAIT_Q_X] += push; /* a shove at the hips */
        st = gait_skeleton_advance(&sk, tau, (double)(k + 1) / rate);
        h = com_height(&model, sk.ode.y);
        if (h < hmin) hmin = h;
        if (!quiet && ((k + 1) % print_every == 0 || k + 1 == ticks)) {
            double c[2], fn = 0.0;
            gait_com(&model, sk.ode.y, NULL, c, NULL);
            gait_contact(&model, sk.ode.y, sk.ode.y + GAIT_NQ, force, NULL);
            for (i = 0; i < GAIT_NSPHERE; i++) fn += force[i][1];
            printf("%9.3f %10.4f %10.4f %10.4f %11.4f %13.1f\n", sk.ode.t, sk.ode.y[GAIT_Q_Y],
                   c[0], c[1], sk.ode.y[GAIT_Q_LEAN], fn);
        }
    }
    if (st != GAIT_OK) {
        fprintf(stderr, "%s: gait_skeleton_advance at t = %g s: %s\n", argv[0], sk.ode.t,
                gait_status_string(st));
        return 1;
    }
    gait_contact(&model, sk.ode.y, sk.ode.y + GAIT_NQ, force, NULL);
    touching = (force[0][1] > 0.0 || force[1][1] > 0.0) && (force[2][1] > 0.0 || force[3][1] > 0.0);
    h = com_height(&model, sk.ode.y);
    standing = touching && fabs(h - h0) < 0.05;
    printf("stand: %s after %.3g s at %g Hz: COM height %.4f m (start %.4f, lowest %.4f), "
           "lean %.4f rad, %ld steps, %ld derivative calls\n",
           standing ? "standing" : "FELL", sk.ode.t, rate, h, h0, hmin, sk.ode.y[GAIT_Q_LEAN],
           sk.ode.steps, sk.ode.evals);
    return standing ? 0 : 1;
}
