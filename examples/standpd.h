/*
 * standpd.h - the standing controller of examples/stand.c, shared with
 * examples/stack.c (the skeleton's stack measurement) and tests/test_engine.c
 * (standing under PD): a crouched pose whose feet lie flat under the hips,
 * and a PD law on the six leg joints with sway damping at the ankles.
 * Header-only (static functions); include after gait.h.
 */
#ifndef GAIT_STANDPD_H
#define GAIT_STANDPD_H

#include <string.h>

/* Crouched pose (rad): hip h + lean, knee 2h, ankle h keep each shank and
 * thigh at +-h from vertical with the foot flat and the ankle under the hip;
 * the extra hip flexion tilts the trunk forward by `lean`, over the feet. */
static const double standpd_crouch = 0.10, standpd_lean = 0.12; /* 0.05 under model version 1 */
/* PD gains per leg joint: hip, knee, ankle (N m/rad, N m s/rad); the
 * ankle's stiffness exceeds the body's toppling stiffness m g h (about
 * 750 N m/rad) on its own. Sway damping at each ankle (N m s/rad). */
static const double standpd_kp[3] = {1500.0, 1500.0, 2500.0};
static const double standpd_kd[3] = {60.0, 60.0, 8.0};
static const double standpd_sway_damping = 300.0;

/* The pose, with the hip height that puts the lowest sphere on the ground. */
static void standing_pose(const gait_model *m, double q[GAIT_NQ])
{
    double lowest = 1e300, c[2];
    int L, s;
    memset(q, 0, sizeof(double) * GAIT_NQ);
    q[GAIT_Q_LEAN] = standpd_lean;
    for (L = 0; L < 2; L++) {
        q[GAIT_Q_HIP_R + 3 * L] = standpd_crouch + standpd_lean;
        q[GAIT_Q_KNEE_R + 3 * L] = 2.0 * standpd_crouch;
        q[GAIT_Q_ANKLE_R + 3 * L] = standpd_crouch;
    }
    for (s = 0; s < GAIT_NSPHERE; s++) {
        gait_point(m, q, NULL, m->sphere_point[s], c, NULL);
        if (c[0] * m->ground_n[0] + c[1] * m->ground_n[1] < lowest)
            lowest = c[0] * m->ground_n[0] + c[1] * m->ground_n[1];
    }
    q[GAIT_Q_Y] = (m->sphere_radius - lowest) / m->ground_n[1];
}

/* Joint torques of the controller (generalized forces; zero on x, y and
 * the lean, which no joint drives). A forward sway (lean rate > 0) is met by
 * plantarflexion (a negative ankle force), which tips the body back. */
static void pd_control(const double ref[GAIT_NQ], const double *q, const double *qd,
                       double tau[GAIT_NQ])
{
    int i;
    for (i = 0; i < GAIT_NQ; i++) tau[i] = 0.0;
    for (i = GAIT_Q_HIP_R; i < GAIT_NQ; i++) {
        int a = (i - GAIT_Q_HIP_R) % 3;
        tau[i] = standpd_kp[a] * (ref[i] - q[i]) - standpd_kd[a] * qd[i];
        if (a == 2) tau[i] -= standpd_sway_damping * qd[GAIT_Q_LEAN];
    }
}

#endif /* GAIT_STANDPD_H */
