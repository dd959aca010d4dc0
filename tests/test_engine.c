/* test_engine.c - the engine alone (src/engine.c; gait.h "the engine
 * alone"): the joint-limit torque against the law of docs/model.md section 4
 * written out here and against the walker's own frames; the generalized
 * contact force against J^T F with J from finite differences of the feet's
 * material points (gait_body_point), and against the walker's way of applying
 * contact (body loads in gait_forward_dynamics); the skeleton derivative;
 * a free flight that keeps its energy and a COM that falls as g t^2 / 2;
 * forces held over an interval; a standing pose held by a PD controller at
 * 1 kHz; and every invalid input refused with a status. */
#include <float.h>
#include <math.h>
#include <string.h>
#include "../gait.h"
#include "harness.h"
#include "../examples/standpd.h"

#define DEG (3.14159265358979323846 / 180.0)
/* model.md sec. 4: 2 N m/deg and 0.2 N m s/deg, converted exactly */
#define LIM_K (2.0 / DEG)
#define LIM_C (0.2 / DEG)

/* ------------------------------------------------------- joint limits */

/* The limit law of model.md sec. 4 for one joint, as a generalized force
 * on its coordinate: interior angle phi (deg bounds lo, hi; < 0 = none) and
 * its rate phid; the push-back torque k d + c ddot >= 0 acts towards the
 * range, and a torque increasing phi is minus the generalized force. */
static double spec_limit(double phi, double phid, double lo_deg, double hi_deg)
{
    double d, push;
    if (hi_deg >= 0 && (d = phi - hi_deg * DEG) > 0.0) {
        push = fmax(0.0, LIM_K * d + LIM_C * phid); /* decreases phi */
        return push;
    }
    if (lo_deg >= 0 && (d = lo_deg * DEG - phi) > 0.0) {
        push = fmax(0.0, LIM_K * d - LIM_C * phid); /* increases phi */
        return -push;
    }
    return 0.0;
}

/* Interior angles of model.md sec. 1 from one leg's hip, knee, ankle. */
static double interior(int joint, double q)
{
    return joint == 2 ? 0.5 * 3.14159265358979323846 - q : 3.14159265358979323846 - q;
}

static void check_limits_at(const double *q, const double *qd)
{
    static const double lo[3] = {-1, -1, 70}, hi[3] = {230, 175, 130};
    double tau[GAIT_NQ];
    int L, a;
    gait_joint_limit_torque(q, qd, tau);
    CHECK(tau[GAIT_Q_X] == 0.0 && tau[GAIT_Q_Y] == 0.0 && tau[GAIT_Q_LEAN] == 0.0);
    for (L = 0; L < 2; L++)
        for (a = 0; a < 3; a++) {
            int i = GAIT_Q_HIP_R + 3 * L + a;
            double phid = qd ? -qd[i] : 0.0;
            CHECK_NEAR(tau[i], spec_limit(interior(a, q[i]), phid, lo[a], hi[a]), 1e-9);
        }
}

static void test_limit_law(void)
{
    double q[GAIT_NQ] = {0.31, 1.02, 0.043}, qd[GAIT_NQ] = {0.7, -0.2, 0.11};
    double tau[GAIT_NQ], tau0[GAIT_NQ];
    int i;

    /* inside every range: no torque */
    q[GAIT_Q_HIP_R] = 0.41, q[GAIT_Q_KNEE_R] = 0.63, q[GAIT_Q_ANKLE_R] = 0.07;
    q[GAIT_Q_HIP_L] = -0.29, q[GAIT_Q_KNEE_L] = 0.21, q[GAIT_Q_ANKLE_L] = -0.33;
    gait_joint_limit_torque(q, qd, tau);
    for (i = 0; i < GAIT_NQ; i++) CHECK(tau[i] == 0.0);

    /* past each limit: hip extension past -50 deg flexion (phi_hip > 230),
     * knee hyperextension past 5 deg (phi_knee > 175), ankle past +20 deg
     * dorsiflexion (phi_ankle < 70) and past -40 deg (phi_ankle > 130) */
    q[GAIT_Q_HIP_R] = -53.7 * DEG, q[GAIT_Q_KNEE_R] = 2.15 * DEG, q[GAIT_Q_ANKLE_R] = 23.9 * DEG;
    q[GAIT_Q_HIP_L] = -50.8 * DEG, q[GAIT_Q_KNEE_L] = -1.3 * DEG, q[GAIT_Q_ANKLE_L] = -44.6 * DEG;
    qd[GAIT_Q_HIP_R] = -0.37, qd[GAIT_Q_KNEE_R] = 0.21, qd[GAIT_Q_ANKLE_R] = 0.83;
    qd[GAIT_Q_HIP_L] = 0.06, qd[GAIT_Q_KNEE_L] = -1.9, qd[GAIT_Q_ANKLE_L] = -0.44;
    check_limits_at(q, qd);
    gait_joint_limit_torque(q, qd, tau);
    /* the signs: each pushes back into the range */
    CHECK(tau[GAIT_Q_HIP_R] > 0.0 && tau[GAIT_Q_HIP_L] > 0.0);   /* towards flexion */
    CHECK(tau[GAIT_Q_KNEE_R] > 0.0 && tau[GAIT_Q_KNEE_L] > 0.0); /* towards flexion */
    CHECK(tau[GAIT_Q_ANKLE_R] < 0.0);                            /* towards plantarflexion */
    CHECK(tau[GAIT_Q_ANKLE_L] > 0.0);                            /* towards dorsiflexion */
    /* the spring alone, at rest: k d, with k = 2 N m/deg */
    gait_joint_limit_torque(q, NULL, tau0);
    CHECK_NEAR(tau0[GAIT_Q_KNEE_R], 2.0 * (5.0 - 2.15), 1e-9);
    CHECK_NEAR(tau0[GAIT_Q_ANKLE_L], 2.0 * (44.6 - 40.0), 1e-9);
    CHECK_NEAR(tau0[GAIT_Q_HIP_R], 2.0 * (53.7 - 50.0), 1e-9);
    /* and the damper, 0.2 N m s/deg of the rate going further past */
    CHECK_NEAR(tau[GAIT_Q_KNEE_L] - tau0[GAIT_Q_KNEE_L], 0.2 * 1.9 / DEG, 1e-9);
    check_limits_at(q, NULL);

    /* moving back fast enough: the damper would pull, so it is clamped */
    qd[GAIT_Q_KNEE_R] = 3.7; /* flexing at 212 deg/s, 2.85 deg past the limit */
    gait_joint_limit_torque(q, qd, tau);
    CHECK(tau[GAIT_Q_KNEE_R] == 0.0);
    check_limits_at(q, qd);
}

/* The same torques as the walker's frames report (gait_frame.limit_torque). */
static void test_limit_walker(void)
{
    static gait_sim sim;
    double p[GAIT_NPARAM], tau[GAIT_NQ];
    gait_frame f;
    gait_env env;
    int k, n = 0, nonzero = 0, same = 1;
    gait_params_default(p);
    gait_env_default(&env);
    env.duration = 1.5;
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    while (gait_sim_step(&sim) == GAIT_OK) {
        if (n++ % 7) continue;
        gait_sim_frame(&sim, &f);
        gait_joint_limit_torque(f.q, f.qd, tau);
        for (k = 0; k < 6; k++) {
            if (f.limit_torque[k] != -tau[GAIT_Q_HIP_R + k]) same = 0;
            if (f.limit_torque[k] != 0.0) nonzero++;
        }
    }
    CHECK(same);
    CHECK(nonzero > 0); /* the shipped gait uses its limits */
}

/* ------------------------------------------------------------- contact */

/* A pose with the feet in the ground and moving: two or three spheres in
 * contact (depending on the slope), sliding, with friction. */
static void contact_state(const gait_model *m, double q[GAIT_NQ], double qd[GAIT_NQ])
{
    static const double q0[GAIT_NQ] = {0.137, 0.0, 0.071, 0.123, 0.212, 0.150,
                                       0.131, 0.232, 0.149};
    static const double qd0[GAIT_NQ] = {0.23, -0.17, 0.41, -0.62, 0.35, 0.94,
                                        0.27, -0.48, -0.77};
    double c[2], lowest = 1e300;
    int s;
    memcpy(q, q0, sizeof q0);
    memcpy(qd, qd0, sizeof qd0);
    for (s = 0; s < 2; s++) {
        gait_point(m, q, NULL, m->sphere_point[s], c, NULL);
        lowest = fmin(lowest, c[0] * m->ground_n[0] + c[1] * m->ground_n[1]);
    }
    /* the right foot's lower sphere 3.1 mm deep */
    q[GAIT_Q_Y] = (m->sphere_radius - 0.0031 - lowest) / m->ground_n[1];
}

/* World force of sphere s from gait_contact's {tangential, normal}. */
static void world_force(const gait_model *m, const double f[2], double w[2])
{
    w[0] = f[1] * m->ground_n[0] + f[0] * m->ground_t[0];
    w[1] = f[1] * m->ground_n[1] + f[0] * m->ground_t[1];
}

/* Local coordinates in body b of the world point p at q. */
static void to_local(const gait_model *m, const double *q, int b, const double p[2],
                     double loc[2])
{
    static const double o[2] = {0, 0}, ex[2] = {1, 0}, ey[2] = {0, 1};
    double po[2], px[2], py[2];
    gait_body_point(m, q, NULL, b, o, po, NULL);
    gait_body_point(m, q, NULL, b, ex, px, NULL);
    gait_body_point(m, q, NULL, b, ey, py, NULL);
    loc[0] = (p[0] - po[0]) * (px[0] - po[0]) + (p[1] - po[1]) * (px[1] - po[1]);
    loc[1] = (p[0] - po[0]) * (py[0] - po[0]) + (p[1] - po[1]) * (py[1] - po[1]);
}

/* J^T F summed over the touching spheres, J by central differences of the
 * foot's material point at each contact point. */
static int fd_generalized(const gait_model *m, const double *q, const double *qd,
                          double tau[GAIT_NQ])
{
    double force[GAIT_NSPHERE][2], point[GAIT_NSPHERE][2], w[2], loc[2], qp[GAIT_NQ],
        qm[GAIT_NQ], pp[2], pm[2];
    const double dq = 1e-6;
    int s, i, n = 0;
    gait_contact(m, q, qd, force, point);
    for (i = 0; i < GAIT_NQ; i++) tau[i] = 0.0;
    for (s = 0; s < GAIT_NSPHERE; s++) {
        int b = m->point_body[m->sphere_point[s]];
        if (!(force[s][1] > 0.0)) continue;
        n++;
        world_force(m, force[s], w);
        to_local(m, q, b, point[s], loc);
        for (i = 0; i < GAIT_NQ; i++) {
            memcpy(qp, q, sizeof qp);
            memcpy(qm, q, sizeof qm);
            qp[i] += dq;
            qm[i] -= dq;
            gait_body_point(m, qp, NULL, b, loc, pp, NULL);
            gait_body_point(m, qm, NULL, b, loc, pm, NULL);
            tau[i] += (pp[0] - pm[0]) / (2 * dq) * w[0] + (pp[1] - pm[1]) / (2 * dq) * w[1];
        }
    }
    return n;
}

static void check_contact_model(const gait_model *m)
{
    double q[GAIT_NQ], qd[GAIT_NQ], tau[GAIT_NQ], ref[GAIT_NQ], force[GAIT_NSPHERE][2];
    double point[GAIT_NSPHERE][2], fext[GAIT_NBODY][3], a1[GAIT_NQ], a2[GAIT_NQ], scale = 0.0;
    int i, s, n;
    contact_state(m, q, qd);
    n = gait_contact_generalized(m, q, qd, tau);
    CHECK(n == gait_contact(m, q, qd, force, point));
    CHECK(n >= 2 && n <= 3);
    CHECK(fd_generalized(m, q, qd, ref) == n);
    for (s = 0; s < GAIT_NSPHERE; s++) scale += fabs(force[s][0]) + fabs(force[s][1]);
    CHECK(scale > 100.0);
    CHECK(fabs(force[0][0]) + fabs(force[1][0]) > 1.0); /* friction too */
    for (i = 0; i < GAIT_NQ; i++) CHECK_NEAR(tau[i], ref[i], 1e-7 * scale);
    /* the x and y rows are the total force along the world axes */
    {
        double fx = 0, fy = 0, w[2];
        for (s = 0; s < GAIT_NSPHERE; s++) {
            world_force(m, force[s], w);
            fx += w[0], fy += w[1];
        }
        CHECK_REL(tau[GAIT_Q_X], fx, 1e-12, 1e-12);
        CHECK_REL(tau[GAIT_Q_Y], fy, 1e-12, 1e-12);
    }
    /* the walker applies contact as body loads: force through the COM plus
     * its couple. The dynamics must not tell the two apart. */
    memset(fext, 0, sizeof fext);
    for (s = 0; s < GAIT_NSPHERE; s++) {
        int b = m->point_body[m->sphere_point[s]];
        double w[2], com[2];
        if (!(force[s][1] > 0.0)) continue;
        world_force(m, force[s], w);
        gait_point(m, q, NULL, GAIT_PT_COM_TRUNK + b, com, NULL);
        fext[b][0] += w[0];
        fext[b][1] += w[1];
        fext[b][2] += (point[s][0] - com[0]) * w[1] - (point[s][1] - com[1]) * w[0];
    }
    gait_forward_dynamics(m, q, qd, tau, NULL, 1, a1);
    gait_forward_dynamics(m, q, qd, NULL, (const double(*)[3])fext, 1, a2);
    for (i = 0; i < GAIT_NQ; i++) CHECK_REL(a1[i], a2[i], 1e-9, 1e-9);
    /* feet off the ground: nothing */
    q[GAIT_Q_Y] += 0.05;
    CHECK(gait_contact_generalized(m, q, qd, tau) == 0);
    for (i = 0; i < GAIT_NQ; i++) CHECK(tau[i] == 0.0);
}

static void test_contact_generalized(void)
{
    gait_model m;
    CHECK(gait_model_init(&m, 0.0, 0.0) == GAIT_OK);
    check_contact_model(&m);
    CHECK(gait_model_init(&m, 0.0873, 8.3) == GAIT_OK); /* 5 deg uphill, loaded */
    check_contact_model(&m);
    CHECK(gait_model_init(&m, -0.061, 0.0) == GAIT_OK);
    check_contact_model(&m);
}

/* ---------------------------------------------------------- derivative */

static void test_deriv(void)
{
    gait_model m;
    double q[GAIT_NQ], qd[GAIT_NQ], y[GAIT_SKEL_NSTATE], dy[GAIT_SKEL_NSTATE];
    double tau[GAIT_NQ] = {3.1, -7.4, 0.0, 12.7, -23.3, 4.9, -8.8, 15.1, -2.6};
    double lim[GAIT_NQ], con[GAIT_NQ], sum[GAIT_NQ], qdd[GAIT_NQ];
    int i;
    gait_model_init(&m, 0.0, 0.0);
    contact_state(&m, q, qd);
    q[GAIT_Q_KNEE_L] = 1.7 * DEG; /* a limit acts too */
    memcpy(y, q, sizeof q);
    memcpy(y + GAIT_NQ, qd, sizeof qd);
    gait_joint_limit_torque(q, qd, lim);
    gait_contact_generalized(&m, q, qd, con);
    CHECK(lim[GAIT_Q_KNEE_L] != 0.0);
    /* everything: the dynamics under tau + limits + contact */
    for (i = 0; i < GAIT_NQ; i++) sum[i] = tau[i] + lim[i] + con[i];
    gait_skeleton_deriv(&m, y, tau, GAIT_SKEL_ALL, dy);
    gait_forward_dynamics(&m, q, qd, sum, NULL, 1, qdd);
    for (i = 0; i < GAIT_NQ; i++) {
        CHECK(dy[i] == qd[i]);
        CHECK_REL(dy[GAIT_NQ + i], qdd[i], 1e-12, 1e-12);
    }
    /* each flag alone */
    gait_skeleton_deriv(&m, y, tau, GAIT_SKEL_GRAVITY, dy);
    gait_forward_dynamics(&m, q, qd, tau, NULL, 1, qdd);
    for (i = 0; i < GAIT_NQ; i++) CHECK(dy[GAIT_NQ + i] == qdd[i]);
    for (i = 0; i < GAIT_NQ; i++) sum[i] = tau[i] + lim[i];
    gait_skeleton_deriv(&m, y, tau, GAIT_SKEL_LIMITS, dy);
    gait_forward_dynamics(&m, q, qd, sum, NULL, 0, qdd);
    for (i = 0; i < GAIT_NQ; i++) CHECK_REL(dy[GAIT_NQ + i], qdd[i], 1e-12, 1e-12);
    for (i = 0; i < GAIT_NQ; i++) sum[i] = con[i];
    gait_skeleton_deriv(&m, y, NULL, GAIT_SKEL_CONTACT, dy);
    gait_forward_dynamics(&m, q, qd, sum, NULL, 0, qdd);
    for (i = 0; i < GAIT_NQ; i++) CHECK_REL(dy[GAIT_NQ + i], qdd[i], 1e-12, 1e-12);
    /* weightless, at rest, no forces: nothing moves */
    memset(y + GAIT_NQ, 0, sizeof qd);
    gait_skeleton_deriv(&m, y, NULL, 0, dy);
    for (i = 0; i < GAIT_SKEL_NSTATE; i++) CHECK(dy[i] == 0.0);
}

/* ------------------------------------------------------------ skeleton */

/* Free flight (gravity only: no ground, no limits): the energy stays, the
 * COM falls as a thrown point mass. */
static void test_flight(void)
{
    static gait_skeleton sk;
    gait_model m;
    double q[GAIT_NQ] = {0.21, 3.7, 0.13, 0.35, 0.52, 0.08, -0.27, 0.33, -0.12};
    double qd[GAIT_NQ] = {0.9, 1.3, -0.8, 1.7, -2.1, 3.3, -1.4, 2.6, -1.9};
    double c0[2], v0[2], c[2], k0, p0, k1, p1, T = 0.431;
    gait_ode_options opt;
    int k;
    gait_model_init(&m, 0.0, 12.5);
    gait_ode_options_default(&opt);
    opt.rtol = 1e-10;
    opt.atol = 1e-12;
    CHECK(gait_skeleton_init(&sk, &m, q, qd, GAIT_SKEL_GRAVITY, &opt) == GAIT_OK);
    gait_com(&m, q, qd, c0, v0);
    gait_energy(&m, q, qd, &k0, &p0);
    for (k = 1; k <= 10; k++)
        CHECK(gait_skeleton_advance(&sk, NULL, k < 10 ? T * k / 10 : T) == GAIT_OK);
    CHECK(sk.ode.t == T);
    gait_com(&m, sk.ode.y, NULL, c, NULL);
    gait_energy(&m, sk.ode.y, sk.ode.y + GAIT_NQ, &k1, &p1);
    CHECK_REL(k1 + p1, k0 + p0, 1e-8, 0.0);
    CHECK_NEAR(c[0], c0[0] + v0[0] * T, 1e-8);
    CHECK_NEAR(c[1], c0[1] + v0[1] * T - 0.5 * 9.81 * T * T, 1e-8);
    CHECK(fabs(k1 - k0) > 1.0); /* it did exchange energy */
}

/* Forces held over each interval: switching them between two advances acts
 * from the switch on. Against a tight reference integration restarted at
 * the switch; and the first short step after a switch moves the state along
 * the derivative under the new forces (a stale stored derivative, taken
 * under the old ones, would show in it; the error control hides most of it
 * in the longer run). */
typedef struct held { const gait_model *m; const double *tau; } held;

static int held_rhs(double t, const double *y, double *dy, void *user)
{
    const held *h = (const held *)user;
    (void)t;
    gait_skeleton_deriv(h->m, y, h->tau, GAIT_SKEL_ALL, dy);
    return 0;
}

static void test_hold(void)
{
    static gait_skeleton sk;
    static gait_ode ref;
    gait_model m;
    gait_ode_options opt, tight;
    double q[GAIT_NQ], qd[GAIT_NQ], y[GAIT_SKEL_NSTATE], dy[GAIT_SKEL_NSTATE];
    static const double tau1[GAIT_NQ] = {0, 0, 0, 40.3, -35.1, 27.7, -18.2, 22.9, -31.4};
    static const double tau2[GAIT_NQ] = {0, 0, 0, -52.6, 44.1, -29.8, 35.5, -41.2, 19.3};
    const double t1 = 0.0173, t2 = 0.0291, dt = 1e-9;
    held h;
    int i;
    gait_model_init(&m, 0.0, 0.0);
    contact_state(&m, q, qd);
    gait_ode_options_default(&opt);
    opt.rtol = 1e-9;
    opt.atol = 1e-11;
    CHECK(gait_skeleton_init(&sk, &m, q, qd, GAIT_SKEL_ALL, &opt) == GAIT_OK);
    CHECK(gait_skeleton_advance(&sk, tau1, t1) == GAIT_OK);
    CHECK(gait_skeleton_advance(&sk, tau2, t2) == GAIT_OK);
    CHECK(sk.ode.t == t2);
    for (i = 0; i < GAIT_NQ; i++) CHECK(sk.tau[i] == tau2[i]);

    tight = opt;
    tight.rtol = 1e-11;
    tight.atol = 1e-13;
    tight.h_min = 1e-16;
    h.m = &m;
    memcpy(y, q, sizeof q);
    memcpy(y + GAIT_NQ, qd, sizeof qd);
    h.tau = tau1;
    CHECK(gait_ode_init(&ref, &tight, GAIT_SKEL_NSTATE, 0.0, y, held_rhs, &h) == GAIT_OK);
    while (gait_ode_step(&ref, held_rhs, &h, t1) == GAIT_OK) {}
    memcpy(y, ref.y, sizeof y);
    h.tau = tau2;
    CHECK(gait_ode_init(&ref, &tight, GAIT_SKEL_NSTATE, t1, y, held_rhs, &h) == GAIT_OK);
    while (gait_ode_step(&ref, held_rhs, &h, t2) == GAIT_OK) {}
    CHECK(ref.t == t2);
    for (i = 0; i < GAIT_SKEL_NSTATE; i++)
        CHECK_NEAR(sk.ode.y[i], ref.y[i], 1e-6 * (1.0 + fabs(ref.y[i])));

    /* one short step after switching back to tau1 */
    memcpy(y, sk.ode.y, sizeof y);
    gait_skeleton_deriv(&m, y, tau1, GAIT_SKEL_ALL, dy);
    CHECK(gait_skeleton_advance(&sk, tau1, t2 + dt) == GAIT_OK);
    for (i = GAIT_NQ; i < GAIT_SKEL_NSTATE; i++)
        CHECK_NEAR((sk.ode.y[i] - y[i]) / dt, dy[i], 1e-4 * (1.0 + fabs(dy[i])));

    /* an empty interval changes nothing, not even the held forces */
    CHECK(gait_skeleton_advance(&sk, tau2, t2 + dt) == GAIT_OK);
    for (i = 0; i < GAIT_NQ; i++) CHECK(sk.tau[i] == tau1[i]);
}

/* Mean world x of the four contact sphere centres: with the feet flat, side
 * by side, the middle of the support. */
static double support_middle(const gait_model *m, const double *q)
{
    double c[2], x = 0.0;
    int s;
    for (s = 0; s < GAIT_NSPHERE; s++) {
        gait_point(m, q, NULL, m->sphere_point[s], c, NULL);
        x += 0.25 * c[0];
    }
    return x;
}

/* standing_pose (examples/standpd.h) with the trunk re-leaned over the feet:
 * lean and both hips changed by the same d keep the legs' world angles, so
 * the feet and the hip height stay; d is found by bisection such that the
 * whole-body COM lies over the middle of the support (the COM x grows with
 * the lean). */
static void centred_pose(const gait_model *m, double q[GAIT_NQ])
{
    double lo = -0.3, hi = 0.5, c[2], base[GAIT_NQ];
    int it;
    standing_pose(m, base);
    for (it = 0; it < 60; it++) {
        double d = 0.5 * (lo + hi);
        memcpy(q, base, sizeof base);
        q[GAIT_Q_LEAN] += d, q[GAIT_Q_HIP_R] += d, q[GAIT_Q_HIP_L] += d;
        gait_com(m, q, NULL, c, NULL);
        if (c[0] < support_middle(m, q)) lo = d;
        else hi = d;
    }
}

/* Standing under PD at 1 kHz (the law of examples/stand.c, examples/standpd.h):
 * crouched pose with flat feet, joint PD, and sway damping at the ankles.
 * Model version 2: standpd's pose leaves the COM 0.019 m ahead of the ankle,
 * 0.032 m behind the middle of version 2's shorter foot (heel -0.034, ball
 * 0.136 m: middle 0.051 m; version 1's: -0.04, 0.16, middle 0.06 m) and 0.053
 * m ahead of its heel (0.059 m on version 1's); under this law the body then
 * rocks back onto its heels, the balls unload by 1.75 s and it topples
 * backwards within 4 s (it stood on version 1's foot). So the test stands the
 * body with its COM over the middle of its feet (centred_pose; trunk lean
 * 0.187 rad on version 2's foot, 0.226 on version 1's), where this law holds
 * it on either foot. */
static void test_stand(void)
{
    static gait_skeleton sk;
    gait_model m;
    double ref[GAIT_NQ], tau[GAIT_NQ], c[2], h0, force[GAIT_NSPHERE][2], fn = 0.0;
    double maxrate = 0.0, p0[2], p1[2], x_heel, x_ball;
    int s, i, k, st = GAIT_OK;
    gait_model_init(&m, 0.0, 0.0);
    centred_pose(&m, ref);
    gait_com(&m, ref, NULL, c, NULL);
    CHECK_NEAR(c[0], support_middle(&m, ref), 1e-12);
    CHECK(ref[GAIT_Q_LEAN] > 0.0);
    /* the feet flat, lowest spheres just touching: all four at r */
    for (s = 0; s < GAIT_NSPHERE; s++) {
        gait_point(&m, ref, NULL, m.sphere_point[s], p0, NULL);
        CHECK_NEAR(p0[1], m.sphere_radius, 1e-12);
    }
    CHECK(gait_skeleton_init(&sk, &m, ref, NULL, GAIT_SKEL_ALL, NULL) == GAIT_OK);
    h0 = c[1];
    for (k = 0; k < 2500 && st == GAIT_OK; k++) {
        pd_control(ref, sk.ode.y, sk.ode.y + GAIT_NQ, tau);
        st = gait_skeleton_advance(&sk, tau, (k + 1) / 1000.0);
    }
    CHECK(st == GAIT_OK);
    CHECK(sk.ode.t == 2.5);
    gait_com(&m, sk.ode.y, NULL, c, NULL);
    /* still up, settled a few mm into the ground, the trunk forward and near
     * its reference (it sags forward under its weight: the hip's PD gives
     * 0.03 rad to the trunk's 43 N m, and the body rocks a little onto the
     * balls), the feet where they were (no slip) and the COM over them:
     * between the heel and the ball sphere centres */
    CHECK(c[1] > h0 - 0.02 && c[1] < h0);
    CHECK(fabs(sk.ode.y[GAIT_Q_X] - ref[GAIT_Q_X]) < 0.05);
    CHECK(sk.ode.y[GAIT_Q_LEAN] > 0.0 && fabs(sk.ode.y[GAIT_Q_LEAN] - ref[GAIT_Q_LEAN]) < 0.1);
    for (s = 0; s < GAIT_NSPHERE; s++) {
        gait_point(&m, ref, NULL, m.sphere_point[s], p0, NULL);
        gait_point(&m, sk.ode.y, NULL, m.sphere_point[s], p1, NULL);
        CHECK_NEAR(p1[0], p0[0], 0.002);
    }
    gait_point(&m, sk.ode.y, NULL, GAIT_PT_HEEL_R, p0, NULL);
    gait_point(&m, sk.ode.y, NULL, GAIT_PT_BALL_R, p1, NULL);
    x_heel = p0[0], x_ball = p1[0];
    CHECK(c[0] > x_heel && c[0] < x_ball);
    for (i = 0; i < GAIT_NQ; i++) maxrate = fmax(maxrate, fabs(sk.ode.y[GAIT_NQ + i]));
    CHECK(maxrate < 0.05);
    /* both feet flat on the ground, carrying the body's weight */
    gait_contact(&m, sk.ode.y, sk.ode.y + GAIT_NQ, force, NULL);
    for (s = 0; s < GAIT_NSPHERE; s++) {
        CHECK(force[s][1] > 50.0);
        fn += force[s][1];
    }
    CHECK_REL(fn, 80.0 * 9.81, 0.01, 0.0);
    printf("info: engine: standing 2.5 s under PD, reference lean %.4f rad: lean %.4f, hip x "
           "%+.4f m, COM x %+.4f m (heel %+.4f, ball %+.4f), max rate %.4f, least sphere "
           "force %.1f N\n", ref[GAIT_Q_LEAN], sk.ode.y[GAIT_Q_LEAN], sk.ode.y[GAIT_Q_X], c[0],
           x_heel, x_ball, maxrate,
           fmin(fmin(force[0][1], force[1][1]), fmin(force[2][1], force[3][1])));
}

/* ------------------------------------------------------------ bad input */

static void test_invalid(void)
{
    static gait_skeleton sk, zero, before;
    gait_model m, bad;
    gait_ode_options opt;
    double q[GAIT_NQ] = {0, 1.2}, tau[GAIT_NQ] = {0}, big[GAIT_NQ] = {0};
    int i;
    gait_model_init(&m, 0.0, 0.0);
    gait_ode_options_default(&opt);

    CHECK(gait_skeleton_init(NULL, &m, q, NULL, GAIT_SKEL_ALL, NULL) == GAIT_EINVAL);
    CHECK(gait_skeleton_init(&sk, NULL, q, NULL, GAIT_SKEL_ALL, NULL) == GAIT_EINVAL);
    CHECK(gait_skeleton_init(&sk, &m, NULL, NULL, GAIT_SKEL_ALL, NULL) == GAIT_EINVAL);
    CHECK(gait_skeleton_init(&sk, &m, q, NULL, 8, NULL) == GAIT_EINVAL);
    CHECK(gait_skeleton_init(&sk, &m, q, NULL, -1, NULL) == GAIT_EINVAL);
    q[GAIT_Q_KNEE_R] = NAN;
    CHECK(gait_skeleton_init(&sk, &m, q, NULL, GAIT_SKEL_ALL, NULL) == GAIT_EINVAL);
    q[GAIT_Q_KNEE_R] = 0.1;
    tau[GAIT_Q_HIP_L] = INFINITY;
    CHECK(gait_skeleton_init(&sk, &m, q, tau, GAIT_SKEL_ALL, NULL) == GAIT_EINVAL);
    tau[GAIT_Q_HIP_L] = 0.0;
    /* models that are not gait_model_init's */
    bad = m;
    bad.body_parent[GAIT_BODY_FOOT_R] = 9;
    CHECK(gait_skeleton_init(&sk, &bad, q, NULL, GAIT_SKEL_ALL, NULL) == GAIT_EINVAL);
    bad = m;
    bad.point_body[GAIT_PT_HEEL_L] = -3;
    CHECK(gait_skeleton_init(&sk, &bad, q, NULL, GAIT_SKEL_ALL, NULL) == GAIT_EINVAL);
    bad = m;
    bad.body_mass[GAIT_BODY_SHANK_L] = 0.0;
    CHECK(gait_skeleton_init(&sk, &bad, q, NULL, GAIT_SKEL_ALL, NULL) == GAIT_EINVAL);
    bad = m;
    bad.gravity = NAN;
    CHECK(gait_skeleton_init(&sk, &bad, q, NULL, GAIT_SKEL_ALL, NULL) == GAIT_EINVAL);
    memset(&bad, 0, sizeof bad);
    CHECK(gait_skeleton_init(&sk, &bad, q, NULL, GAIT_SKEL_ALL, NULL) == GAIT_EINVAL);
    /* bad options leave a skeleton that advance refuses */
    opt.rtol = 0.0;
    CHECK(gait_skeleton_init(&sk, &m, q, NULL, GAIT_SKEL_ALL, &opt) == GAIT_EINVAL);
    CHECK(gait_skeleton_advance(&sk, NULL, 0.01) == GAIT_EINVAL);
    /* never initialised */
    CHECK(gait_skeleton_advance(&zero, NULL, 0.01) == GAIT_EINVAL);
    CHECK(gait_skeleton_advance(NULL, NULL, 0.01) == GAIT_EINVAL);

    CHECK(gait_skeleton_init(&sk, &m, q, NULL, GAIT_SKEL_ALL, NULL) == GAIT_OK);
    CHECK(gait_skeleton_advance(&sk, NULL, 0.004) == GAIT_OK);
    memcpy(&before, &sk, sizeof sk);
    CHECK(gait_skeleton_advance(&sk, NULL, NAN) == GAIT_EINVAL);
    CHECK(gait_skeleton_advance(&sk, NULL, INFINITY) == GAIT_EINVAL);
    CHECK(gait_skeleton_advance(&sk, NULL, -INFINITY) == GAIT_EINVAL);
    CHECK(gait_skeleton_advance(&sk, NULL, 0.0039) == GAIT_EINVAL); /* back in time */
    tau[GAIT_Q_ANKLE_R] = NAN;
    CHECK(gait_skeleton_advance(&sk, tau, 0.005) == GAIT_EINVAL);
    tau[GAIT_Q_ANKLE_R] = -INFINITY;
    CHECK(gait_skeleton_advance(&sk, tau, 0.005) == GAIT_EINVAL);
    CHECK(memcmp(&before, &sk, sizeof sk) == 0); /* nothing changed */
    sk.forces = 99;
    CHECK(gait_skeleton_advance(&sk, NULL, 0.005) == GAIT_EINVAL);
    sk.forces = GAIT_SKEL_ALL;
    sk.model.body_coord[GAIT_BODY_SHANK_R] = 40;
    CHECK(gait_skeleton_advance(&sk, NULL, 0.005) == GAIT_EINVAL);
    memcpy(&sk, &before, sizeof sk);

    /* forces too large to integrate: a status, and the state stays finite */
    for (i = GAIT_Q_HIP_R; i < GAIT_NQ; i++) big[i] = (i % 2 ? 1 : -1) * DBL_MAX;
    {
        int st = gait_skeleton_advance(&sk, big, 0.01);
        CHECK(st == GAIT_ENONFINITE || st == GAIT_EHMIN || st == GAIT_EMAXSTEPS);
        for (i = 0; i < GAIT_SKEL_NSTATE; i++) CHECK(isfinite(sk.ode.y[i]));
        CHECK(sk.ode.t >= 0.004 && sk.ode.t < 0.01);
    }
    /* step budgets count from init */
    memcpy(&sk, &before, sizeof sk);
    sk.ode.opt.max_steps = sk.ode.steps + sk.ode.rejected + 3;
    CHECK(gait_skeleton_advance(&sk, NULL, 1.0) == GAIT_EMAXSTEPS);
    CHECK(sk.ode.t > 0.004 && sk.ode.t < 1.0);
}

void test_engine(void)
{
    test_limit_law();
    test_limit_walker();
    test_contact_generalized();
    test_deriv();
    test_flight();
    test_hold();
    test_stand();
    test_invalid();
}
