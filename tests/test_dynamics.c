/* test_dynamics.c - the rigid-body model and its dynamics (src/model.c,
 * src/dynamics.c) against docs/model.md sections 1-3.
 *
 * The oracle is written here from the spec alone: its own body table (with
 * the load merged by a different formula), its own chain kinematics with
 * analytic COM Jacobians, and an inverse dynamics by d'Alembert's principle
 * (generalised force = sum over bodies of J^T (m a + m g, I alpha) - J^T fext).
 * Checks: the model fields; named points at known poses; point velocities
 * against finite differences; the mass matrix (symmetric, positive definite,
 * total mass on the slider diagonal, equal to the oracle's, 2T = qd^T M qd);
 * the oracle's bias against the Lagrangian one by finite differences of
 * gait_mass_matrix and gait_energy; the ABA against M qdd = tau + J^T f - h on
 * 240 random states; energy, COM and angular-momentum conservation of the free
 * system and momentum conservation without gravity (a fixed-step RK4 here, so
 * the test does not depend on src/integrator.c); gait_model_init's rejects.
 * Measured figures are printed as "info:" lines. */
#include <math.h>
#include <string.h>
#include "../gait.h"
#include "harness.h"

#define NQ GAIT_NQ
#define NB GAIT_NBODY
#define G_SPEC 9.81

/* ------------------------------------------------------------------ PRNG */

/* splitmix64 (Steele, Lea & Flood 2014): deterministic, no libc state. */
typedef struct { unsigned long long s; } rng_t;

static double rng_uniform(rng_t *r, double lo, double hi)
{
    unsigned long long z = (r->s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return lo + (hi - lo) * ((double)(z >> 11) * (1.0 / 9007199254740992.0));
}

/* ------------------------------------------------------ the spec's tables */

/* model.md sections 1-2, bodies in order trunk, thigh_r, shank_r, foot_r,
 * thigh_l, shank_l, foot_l; body b hangs on coordinate b + 2. */
static const int spec_parent[NB] = {-1, 0, 1, 2, 0, 4, 5};
static const double spec_axis[NB] = {-1, 1, -1, 1, 1, -1, 1};
static const double spec_joint[NB][2] = {
    {0, 0}, {0, 0}, {0, -0.5}, {0, -0.5}, {0, 0}, {0, -0.5}, {0, -0.5}};
static const double spec_mass[NB] = {53.5, 8.5, 3.5, 1.25, 8.5, 3.5, 1.25};
static const double spec_inertia[NB] = {3.0, 0.15, 0.05, 0.005, 0.15, 0.05, 0.005};
static const double spec_com[NB][2] = {
    {0, 0.35}, {0, -0.20}, {0, -0.20}, {0.02, -0.01}, {0, -0.20}, {0, -0.20}, {0.02, -0.01}};
/* the foot's contact spheres, model.md version 2 (sec. 2; version 1 had
 * r = 0.01 at (-0.04, -0.08) and (0.16, -0.08)); the sole, r below the
 * centres, is 0.09 m below the ankle in both */
static const double spec_heel[2] = {-0.034, -0.06}, spec_ball[2] = {0.136, -0.06};
#define SPEC_RADIUS 0.03

/* Body parameters with the backpack merged (model.md sec. 3): inertia
 * about the trunk origin first, then shifted to the merged COM. */
typedef struct {
    double mass[NB], inertia[NB], com[NB][2];
} ref_body;

static void ref_bodies(double load, ref_body *rb)
{
    const double lp[2] = {-0.10, 0.35};
    const double *ct = spec_com[0];
    double mt = spec_mass[0], M = mt + load, io;
    int b;
    for (b = 0; b < NB; b++) {
        rb->mass[b] = spec_mass[b];
        rb->inertia[b] = spec_inertia[b];
        rb->com[b][0] = spec_com[b][0];
        rb->com[b][1] = spec_com[b][1];
    }
    io = spec_inertia[0] + mt * (ct[0] * ct[0] + ct[1] * ct[1]) + 0.15 * load +
         load * (lp[0] * lp[0] + lp[1] * lp[1]);
    rb->mass[0] = M;
    rb->com[0][0] = (mt * ct[0] + load * lp[0]) / M;
    rb->com[0][1] = (mt * ct[1] + load * lp[1]) / M;
    rb->inertia[0] = io - M * (rb->com[0][0] * rb->com[0][0] + rb->com[0][1] * rb->com[0][1]);
}

/* ------------------------------------------------- the oracle kinematics */

typedef struct {
    double th[NB], w[NB], al[NB];               /* ccw angle, rate, acceleration */
    double org[NB][2], vorg[NB][2], aorg[NB][2]; /* proximal joint */
    double com[NB][2], vcom[NB][2], acom[NB][2];
    double Jv[NB][2][NQ], Jw[NB][NQ];           /* COM and angular Jacobians */
} ref_kin;

static void rot(double th, const double l[2], double r[2])
{
    r[0] = cos(th) * l[0] - sin(th) * l[1];
    r[1] = sin(th) * l[0] + cos(th) * l[1];
}

/* Point at world offset r from a point with (v0, a0) on a body (w, al). */
static void ride(const double v0[2], const double a0[2], double w, double al,
                 const double r[2], double v[2], double a[2])
{
    v[0] = v0[0] - w * r[1];
    v[1] = v0[1] + w * r[0];
    a[0] = a0[0] - al * r[1] - w * w * r[0];
    a[1] = a0[1] + al * r[0] - w * w * r[1];
}

static void ref_jacobians(ref_kin *k)
{
    int b, a;
    memset(k->Jv, 0, sizeof k->Jv);
    memset(k->Jw, 0, sizeof k->Jw);
    for (b = 0; b < NB; b++) {
        k->Jv[b][0][GAIT_Q_X] = 1.0;
        k->Jv[b][1][GAIT_Q_Y] = 1.0;
        for (a = b; a >= 0; a = spec_parent[a]) {
            double ax = spec_axis[a];
            k->Jw[b][a + 2] = ax;
            k->Jv[b][0][a + 2] = -ax * (k->com[b][1] - k->org[a][1]);
            k->Jv[b][1][a + 2] = ax * (k->com[b][0] - k->org[a][0]);
        }
    }
}

static void ref_kinematics(const ref_body *rb, const double *q, const double *qd,
                           const double *qdd, ref_kin *k)
{
    int b;
    for (b = 0; b < NB; b++) {
        int p = spec_parent[b], j = b + 2;
        double ax = spec_axis[b], r[2];
        if (p < 0) {
            k->th[b] = ax * q[j];
            k->w[b] = ax * qd[j];
            k->al[b] = ax * qdd[j];
            k->org[b][0] = q[0], k->org[b][1] = q[1];
            k->vorg[b][0] = qd[0], k->vorg[b][1] = qd[1];
            k->aorg[b][0] = qdd[0], k->aorg[b][1] = qdd[1];
        } else {
            k->th[b] = k->th[p] + ax * q[j];
            k->w[b] = k->w[p] + ax * qd[j];
            k->al[b] = k->al[p] + ax * qdd[j];
            rot(k->th[p], spec_joint[b], r);
            k->org[b][0] = k->org[p][0] + r[0];
            k->org[b][1] = k->org[p][1] + r[1];
            ride(k->vorg[p], k->aorg[p], k->w[p], k->al[p], r, k->vorg[b], k->aorg[b]);
        }
        rot(k->th[b], rb->com[b], r);
        k->com[b][0] = k->org[b][0] + r[0];
        k->com[b][1] = k->org[b][1] + r[1];
        ride(k->vorg[b], k->aorg[b], k->w[b], k->al[b], r, k->vcom[b], k->acom[b]);
    }
    ref_jacobians(k);
}

/* World position and velocity of a point given in body b's frame. */
static void ref_point(const ref_kin *k, int b, const double local[2], double p[2], double v[2])
{
    double r[2], a0[2] = {0, 0}, a[2];
    rot(k->th[b], local, r);
    p[0] = k->org[b][0] + r[0];
    p[1] = k->org[b][1] + r[1];
    ride(k->vorg[b], a0, k->w[b], 0.0, r, v, a);
}

/* ------------------------------------------------ the oracle dynamics */

/* d'Alembert: tau = sum_b Jv^T (m (a + g y) - f) + Jw^T (I alpha - mz). */
static void ref_inverse_dynamics(const ref_body *rb, const double *q, const double *qd,
                                 const double *qdd, const double (*fext)[3], double g,
                                 double *tau)
{
    ref_kin k;
    int b, j;
    ref_kinematics(rb, q, qd, qdd, &k);
    for (j = 0; j < NQ; j++) tau[j] = 0.0;
    for (b = 0; b < NB; b++) {
        double fx = rb->mass[b] * k.acom[b][0] - (fext ? fext[b][0] : 0.0);
        double fy = rb->mass[b] * (k.acom[b][1] + g) - (fext ? fext[b][1] : 0.0);
        double mz = rb->inertia[b] * k.al[b] - (fext ? fext[b][2] : 0.0);
        for (j = 0; j < NQ; j++)
            tau[j] += k.Jv[b][0][j] * fx + k.Jv[b][1][j] * fy + k.Jw[b][j] * mz;
    }
}

/* Generalised force of fext: J^T f summed over bodies. */
static void ref_jt_force(const ref_kin *k, const double (*fext)[3], double *Q)
{
    int b, j;
    for (j = 0; j < NQ; j++) Q[j] = 0.0;
    for (b = 0; b < NB; b++)
        for (j = 0; j < NQ; j++)
            Q[j] += k->Jv[b][0][j] * fext[b][0] + k->Jv[b][1][j] * fext[b][1] +
                    k->Jw[b][j] * fext[b][2];
}

static void ref_mass_matrix(const ref_body *rb, const ref_kin *k, double *M)
{
    int b, r, s;
    for (r = 0; r < NQ * NQ; r++) M[r] = 0.0;
    for (b = 0; b < NB; b++)
        for (r = 0; r < NQ; r++)
            for (s = 0; s < NQ; s++)
                M[r * NQ + s] += rb->mass[b] * (k->Jv[b][0][r] * k->Jv[b][0][s] +
                                                k->Jv[b][1][r] * k->Jv[b][1][s]) +
                                 rb->inertia[b] * k->Jw[b][r] * k->Jw[b][s];
}

/* Solves A x = b (NQ x NQ, row-major) by Gaussian elimination with partial
 * pivoting; returns 0 if a pivot vanishes. A and b are overwritten. */
static int solve(double *A, double *b, double *x)
{
    int c, r, s, piv;
    for (c = 0; c < NQ; c++) {
        piv = c;
        for (r = c + 1; r < NQ; r++)
            if (fabs(A[r * NQ + c]) > fabs(A[piv * NQ + c])) piv = r;
        if (A[piv * NQ + c] == 0.0) return 0;
        if (piv != c) {
            double t;
            for (s = 0; s < NQ; s++) {
                t = A[c * NQ + s], A[c * NQ + s] = A[piv * NQ + s], A[piv * NQ + s] = t;
            }
            t = b[c], b[c] = b[piv], b[piv] = t;
        }
        for (r = c + 1; r < NQ; r++) {
            double f = A[r * NQ + c] / A[c * NQ + c];
            for (s = c; s < NQ; s++) A[r * NQ + s] -= f * A[c * NQ + s];
            b[r] -= f * b[c];
        }
    }
    for (r = NQ - 1; r >= 0; r--) {
        double acc = b[r];
        for (s = r + 1; s < NQ; s++) acc -= A[r * NQ + s] * x[s];
        x[r] = acc / A[r * NQ + r];
    }
    return 1;
}

/* Cholesky factorisation in place; returns 1 if A is positive definite. */
static int cholesky(double *A)
{
    int i, j, k;
    for (j = 0; j < NQ; j++) {
        double d = A[j * NQ + j];
        for (k = 0; k < j; k++) d -= A[j * NQ + k] * A[j * NQ + k];
        if (!(d > 0.0)) return 0;
        A[j * NQ + j] = sqrt(d);
        for (i = j + 1; i < NQ; i++) {
            double s = A[i * NQ + j];
            for (k = 0; k < j; k++) s -= A[i * NQ + k] * A[j * NQ + k];
            A[i * NQ + j] = s / A[j * NQ + j];
        }
    }
    return 1;
}

static void random_state(rng_t *r, double *q, double *qd)
{
    int j;
    q[0] = rng_uniform(r, -3.1, 7.3);
    q[1] = rng_uniform(r, -0.6, 2.2);
    qd[0] = rng_uniform(r, -2.3, 2.7);
    qd[1] = rng_uniform(r, -1.9, 1.7);
    for (j = 2; j < NQ; j++) {
        q[j] = rng_uniform(r, -1.45, 1.55);
        qd[j] = rng_uniform(r, -4.3, 4.1);
    }
}

/* Angular momentum about the whole-body COM (oracle kinematics). */
static double ref_angular_momentum(const ref_body *rb, const ref_kin *k)
{
    double M = 0, c[2] = {0, 0}, v[2] = {0, 0}, L = 0;
    int b;
    for (b = 0; b < NB; b++) {
        M += rb->mass[b];
        c[0] += rb->mass[b] * k->com[b][0], c[1] += rb->mass[b] * k->com[b][1];
        v[0] += rb->mass[b] * k->vcom[b][0], v[1] += rb->mass[b] * k->vcom[b][1];
    }
    c[0] /= M, c[1] /= M, v[0] /= M, v[1] /= M;
    for (b = 0; b < NB; b++) {
        double rx = k->com[b][0] - c[0], ry = k->com[b][1] - c[1];
        double vx = k->vcom[b][0] - v[0], vy = k->vcom[b][1] - v[1];
        L += rb->inertia[b] * k->w[b] + rb->mass[b] * (rx * vy - ry * vx);
    }
    return L;
}

/* ------------------------------------------------------- model fields */

static void test_model_fields(void)
{
    static const double loads[2] = {0.0, 23.7};
    int il, b, p;
    for (il = 0; il < 2; il++) {
        gait_model m;
        ref_body rb;
        double L = loads[il];
        CHECK(gait_model_init(&m, 0.1745, L) == GAIT_OK);
        ref_bodies(L, &rb);
        for (b = 0; b < NB; b++) {
            CHECK(m.body_parent[b] == spec_parent[b]);
            CHECK(m.body_coord[b] == b + 2);
            CHECK_NEAR(m.coord_axis[b + 2], spec_axis[b], 0.0);
            CHECK_NEAR(m.body_mass[b], rb.mass[b], 1e-12);
            CHECK_NEAR(m.body_inertia[b], rb.inertia[b], 1e-12);
            CHECK_NEAR(m.body_com[b][0], rb.com[b][0], 1e-14);
            CHECK_NEAR(m.body_com[b][1], rb.com[b][1], 1e-14);
            CHECK_NEAR(m.body_joint[b][0], spec_joint[b][0], 0.0);
            CHECK_NEAR(m.body_joint[b][1], spec_joint[b][1], 0.0);
        }
        CHECK_NEAR(m.coord_axis[0], 0.0, 0.0);
        CHECK_NEAR(m.coord_axis[1], 0.0, 0.0);
        CHECK_NEAR(m.total_mass, 80.0 + L, 1e-12);
        CHECK_NEAR(m.body_mass_noload, 80.0, 1e-12);
        CHECK_NEAR(m.load, L, 0.0);
        CHECK_NEAR(m.gravity, G_SPEC, 0.0);
        CHECK_NEAR(m.sphere_radius, SPEC_RADIUS, 0.0);
        CHECK_NEAR(spec_heel[1] - SPEC_RADIUS, -0.09, 1e-15);
        CHECK_NEAR(m.incline, 0.1745, 0.0);
        CHECK_NEAR(m.ground_t[0], cos(0.1745), 1e-15);
        CHECK_NEAR(m.ground_t[1], sin(0.1745), 1e-15);
        CHECK_NEAR(m.ground_n[0], -sin(0.1745), 1e-15);
        CHECK_NEAR(m.ground_n[1], cos(0.1745), 1e-15);
        CHECK(m.sphere_point[0] == GAIT_PT_HEEL_R && m.sphere_point[1] == GAIT_PT_BALL_R);
        CHECK(m.sphere_point[2] == GAIT_PT_HEEL_L && m.sphere_point[3] == GAIT_PT_BALL_L);
        for (p = 0; p < GAIT_NSPHERE; p++) {
            const double *e = p % 2 ? spec_ball : spec_heel;
            int sp = m.sphere_point[p];
            CHECK(m.point_body[sp] == (p < 2 ? GAIT_BODY_FOOT_R : GAIT_BODY_FOOT_L));
            CHECK_NEAR(m.point_local[sp][0], e[0], 0.0);
            CHECK_NEAR(m.point_local[sp][1], e[1], 0.0);
        }
        for (p = GAIT_PT_COM_TRUNK; p < GAIT_NPOINT; p++) {
            b = p - GAIT_PT_COM_TRUNK;
            CHECK(m.point_body[p] == b);
            CHECK_NEAR(m.point_local[p][0], rb.com[b][0], 1e-14);
            CHECK_NEAR(m.point_local[p][1], rb.com[b][1], 1e-14);
        }
    }
}

/* The load of model.md sec. 3, in closed form: trunk mass 53.5 + L, COM on
 * the segment to (-0.10, 0.35), inertia by the parallel-axis theorem. */
static void test_load_merge(void)
{
    const double L = 23.7, M = 53.5 + L;
    const double d_trunk = 0.10 * L / M, d_load = 0.10 * 53.5 / M;
    gait_model m;
    CHECK(gait_model_init(&m, 0.0, L) == GAIT_OK);
    CHECK_NEAR(m.body_mass[GAIT_BODY_TRUNK], 77.2, 1e-12);
    CHECK_NEAR(m.body_com[0][0], -d_trunk, 1e-15);
    CHECK_NEAR(m.body_com[0][0], -0.030699481865284973, 1e-15);
    CHECK_NEAR(m.body_com[0][1], 0.35, 1e-15);
    CHECK_NEAR(m.body_inertia[0],
               3.0 + 53.5 * d_trunk * d_trunk + 0.15 * L + L * d_load * d_load, 1e-12);
    CHECK_NEAR(m.body_inertia[0], 6.719242227979274, 1e-12);
    CHECK_NEAR(m.point_local[GAIT_PT_COM_TRUNK][0], -d_trunk, 1e-15);
    /* the other bodies are untouched */
    CHECK_NEAR(m.body_mass[GAIT_BODY_FOOT_L], 1.25, 0.0);
    CHECK_NEAR(m.body_inertia[GAIT_BODY_THIGH_R], 0.15, 0.0);
}

/* ----------------------------------------------------------- kinematics */

static void point_at(const gait_model *m, const double *q, int pt, double p[2])
{
    gait_point(m, q, NULL, pt, p, NULL);
}

static void check_point(const gait_model *m, const double *q, int pt, double x, double y)
{
    double p[2];
    point_at(m, q, pt, p);
    CHECK_NEAR(p[0], x, 1e-14);
    CHECK_NEAR(p[1], y, 1e-14);
}

static void test_zero_pose(const gait_model *m)
{
    double q[NQ] = {0}, c[2], pe, ke, qd[NQ] = {0};
    const double mc_y = 53.5 * 0.35 - 2 * 8.5 * 0.2 - 2 * 3.5 * 0.7 - 2 * 1.25 * 1.01;
    check_point(m, q, GAIT_PT_HIP, 0.0, 0.0);
    check_point(m, q, GAIT_PT_HEAD, 0.0, 0.8);
    check_point(m, q, GAIT_PT_KNEE_R, 0.0, -0.5);
    check_point(m, q, GAIT_PT_KNEE_L, 0.0, -0.5);
    check_point(m, q, GAIT_PT_ANKLE_R, 0.0, -1.0);
    check_point(m, q, GAIT_PT_ANKLE_L, 0.0, -1.0);
    /* sphere centres: ankle (0, -1) + (0.136, -0.06) and (-0.034, -0.06) */
    check_point(m, q, GAIT_PT_BALL_R, 0.136, -1.06);
    check_point(m, q, GAIT_PT_HEEL_R, -0.034, -1.06);
    check_point(m, q, GAIT_PT_BALL_L, 0.136, -1.06);
    check_point(m, q, GAIT_PT_HEEL_L, -0.034, -1.06);
    check_point(m, q, GAIT_PT_COM_TRUNK, 0.0, 0.35);
    check_point(m, q, GAIT_PT_COM_THIGH_L, 0.0, -0.2);
    check_point(m, q, GAIT_PT_COM_SHANK_R, 0.0, -0.7);
    check_point(m, q, GAIT_PT_COM_FOOT_L, 0.02, -1.01);
    /* whole-body COM = mass-weighted body COMs (feet are the only x offset) */
    gait_com(m, q, NULL, c, NULL);
    CHECK_NEAR(c[0], 2 * 1.25 * 0.02 / 80.0, 1e-15);
    CHECK_NEAR(c[1], mc_y / 80.0, 1e-15);
    /* potential energy at q = 0, y = 0: sum m g y_com */
    gait_energy(m, q, qd, &ke, &pe);
    CHECK_NEAR(pe, G_SPEC * mc_y, 1e-10);
    CHECK_NEAR(pe, 77.499, 1e-9);
    CHECK_NEAR(ke, 0.0, 0.0);
    /* raising the hip by y adds M g y */
    q[GAIT_Q_Y] = 1.0861;
    gait_energy(m, q, qd, NULL, &pe);
    CHECK_NEAR(pe, G_SPEC * (mc_y + 80.0 * 1.0861), 1e-9);
}

/* One coordinate at a time, the sign conventions of model.md sec. 1. */
static void test_pose_signs(const gait_model *m)
{
    const double hip = 0.5236, lean = 0.2113, knee = 0.4137, ank = 0.3071;
    double q[NQ] = {0}, p[2], a[2], pl[2];

    q[GAIT_Q_HIP_R] = hip; /* thigh swings forward */
    check_point(m, q, GAIT_PT_KNEE_R, 0.5 * sin(hip), -0.5 * cos(hip));
    check_point(m, q, GAIT_PT_ANKLE_R, sin(hip), -cos(hip));
    check_point(m, q, GAIT_PT_KNEE_L, 0.0, -0.5);

    q[GAIT_Q_HIP_R] = 0.0, q[GAIT_Q_LEAN] = lean; /* trunk forward, legs follow it back */
    check_point(m, q, GAIT_PT_HEAD, 0.8 * sin(lean), 0.8 * cos(lean));
    check_point(m, q, GAIT_PT_KNEE_L, -0.5 * sin(lean), -0.5 * cos(lean));
    point_at(m, q, GAIT_PT_HEAD, p);
    CHECK(p[0] > 0.0);

    q[GAIT_Q_LEAN] = 0.0, q[GAIT_Q_KNEE_L] = knee; /* shank swings back */
    check_point(m, q, GAIT_PT_ANKLE_L, -0.5 * sin(knee), -0.5 - 0.5 * cos(knee));
    point_at(m, q, GAIT_PT_ANKLE_L, a);
    CHECK(a[0] < 0.0);

    q[GAIT_Q_KNEE_L] = 0.0, q[GAIT_Q_ANKLE_R] = ank; /* toes up */
    /* the foot turns ccw by ank about the ankle (0, -1): (x, y) -> (x cos -
     * y sin, x sin + y cos) with the centres (0.136, -0.06), (-0.034, -0.06) */
    check_point(m, q, GAIT_PT_BALL_R, 0.136 * cos(ank) + 0.06 * sin(ank),
                -1.0 + 0.136 * sin(ank) - 0.06 * cos(ank));
    check_point(m, q, GAIT_PT_HEEL_R, -0.034 * cos(ank) + 0.06 * sin(ank),
                -1.0 - 0.034 * sin(ank) - 0.06 * cos(ank));
    point_at(m, q, GAIT_PT_BALL_R, p);
    point_at(m, q, GAIT_PT_BALL_L, pl);
    /* the ball rises by 0.136 sin(ank) + 0.06 (1 - cos(ank)) = 0.0439 m */
    CHECK(p[1] > -1.06 + 0.04);
    CHECK_NEAR(pl[1], -1.06, 1e-14);
}

/* Random states: every named point equals the oracle's; x, y translate
 * every point; velocities match central differences along qd. */
static void test_points_random(const gait_model *m, const ref_body *rb)
{
    static const double zero[NQ] = {0};
    rng_t r = {0x5eed0001ULL};
    int it, pt, j;
    double fd_err = 0.0;
    for (it = 0; it < 40; it++) {
        double q[NQ], qd[NQ], qs[NQ], qp[NQ], qm[NQ], eps = 1e-6;
        ref_kin k;
        random_state(&r, q, qd);
        ref_kinematics(rb, q, qd, zero, &k);
        for (j = 0; j < NQ; j++) {
            qs[j] = j == 0 ? q[j] + 0.4173 : j == 1 ? q[j] - 0.2791 : q[j];
            qp[j] = q[j] + eps * qd[j];
            qm[j] = q[j] - eps * qd[j];
        }
        for (pt = 0; pt < GAIT_NPOINT; pt++) {
            double p[2], v[2], pr[2], vr[2], ps[2], pp[2], pm[2], vb[2], pb[2];
            int b = m->point_body[pt];
            gait_point(m, q, qd, pt, p, v);
            ref_point(&k, b, m->point_local[pt], pr, vr);
            CHECK_NEAR(p[0], pr[0], 1e-12);
            CHECK_NEAR(p[1], pr[1], 1e-12);
            CHECK_NEAR(v[0], vr[0], 1e-11);
            CHECK_NEAR(v[1], vr[1], 1e-11);
            gait_body_point(m, q, qd, b, m->point_local[pt], pb, vb);
            CHECK(pb[0] == p[0] && pb[1] == p[1] && vb[0] == v[0] && vb[1] == v[1]);
            point_at(m, qs, pt, ps);
            CHECK_NEAR(ps[0] - p[0], 0.4173, 1e-12);
            CHECK_NEAR(ps[1] - p[1], -0.2791, 1e-12);
            /* FD error: eps^2 |d3p| ~ 1e-12 * 1e2, rounding 1e-16 * 10 / eps */
            point_at(m, qp, pt, pp);
            point_at(m, qm, pt, pm);
            for (j = 0; j < 2; j++) {
                double fd = (pp[j] - pm[j]) / (2 * eps);
                CHECK_NEAR(v[j], fd, 1e-7);
                fd_err = fmax(fd_err, fabs(v[j] - fd));
            }
        }
        /* whole-body COM and its velocity */
        {
            double c[2], cv[2], sc[2] = {0, 0}, sv[2] = {0, 0}, M = 0;
            int b;
            for (b = 0; b < NB; b++) {
                M += rb->mass[b];
                sc[0] += rb->mass[b] * k.com[b][0], sc[1] += rb->mass[b] * k.com[b][1];
                sv[0] += rb->mass[b] * k.vcom[b][0], sv[1] += rb->mass[b] * k.vcom[b][1];
            }
            gait_com(m, q, qd, c, cv);
            CHECK_NEAR(c[0], sc[0] / M, 1e-12);
            CHECK_NEAR(c[1], sc[1] / M, 1e-12);
            CHECK_NEAR(cv[0], sv[0] / M, 1e-11);
            CHECK_NEAR(cv[1], sv[1] / M, 1e-11);
        }
    }
    printf("info: dynamics: point velocities vs central differences (load %.1f kg), max "
           "error %.2e m/s\n", m->load, fd_err);
}

static void test_kinematics(void)
{
    gait_model m, ml;
    ref_body rb;
    CHECK(gait_model_init(&m, 0.0, 0.0) == GAIT_OK);
    test_zero_pose(&m);
    test_pose_signs(&m);
    ref_bodies(0.0, &rb);
    test_points_random(&m, &rb);
    CHECK(gait_model_init(&ml, -0.2618, 23.7) == GAIT_OK);
    ref_bodies(23.7, &rb);
    test_points_random(&ml, &rb);
    {
        /* with the load at q = 0 the COM moves back by 23.7 * 0.1 / 103.7 */
        double q[NQ] = {0}, c0[2], c1[2];
        gait_com(&m, q, NULL, c0, NULL);
        gait_com(&ml, q, NULL, c1, NULL);
        CHECK_NEAR(c1[0], (80.0 * c0[0] - 23.7 * 0.10) / 103.7, 1e-15);
        CHECK_NEAR(c1[1], (80.0 * c0[1] + 23.7 * 0.35) / 103.7, 1e-15);
    }
}

/* -------------------------------------------------------- mass matrix */

static void test_mass_matrix(void)
{
    static const double loads[2] = {0.0, 23.7};
    static const double zero[NQ] = {0};
    rng_t r = {0x5eed0002ULL};
    int il, it, i, j;
    for (il = 0; il < 2; il++) {
        gait_model m;
        ref_body rb;
        CHECK(gait_model_init(&m, 0.1745, loads[il]) == GAIT_OK);
        ref_bodies(loads[il], &rb);
        for (it = 0; it < 30; it++) {
            double q[NQ], qd[NQ], M[NQ * NQ], Mr[NQ * NQ], C[NQ * NQ], ke, ker = 0, qMq = 0;
            double mmax = 0;
            ref_kin k;
            int sym = 1;
            random_state(&r, q, qd);
            gait_mass_matrix(&m, q, M);
            ref_kinematics(&rb, q, qd, zero, &k);
            ref_mass_matrix(&rb, &k, Mr);
            for (i = 0; i < NQ * NQ; i++) mmax = fmax(mmax, fabs(M[i]));
            for (i = 0; i < NQ; i++)
                for (j = 0; j < NQ; j++) {
                    if (fabs(M[i * NQ + j] - M[j * NQ + i]) > 1e-14 * mmax) sym = 0;
                    CHECK_NEAR(M[i * NQ + j], Mr[i * NQ + j], 1e-13 * mmax);
                    qMq += qd[i] * M[i * NQ + j] * qd[j];
                }
            CHECK(sym);
            CHECK_NEAR(M[0], 80.0 + loads[il], 1e-12);
            CHECK_NEAR(M[NQ + 1], 80.0 + loads[il], 1e-12);
            CHECK_NEAR(M[1], 0.0, 0.0);
            memcpy(C, M, sizeof C);
            CHECK(cholesky(C));
            /* kinetic energy three ways */
            for (i = 0; i < NB; i++)
                ker += 0.5 * rb.mass[i] * (k.vcom[i][0] * k.vcom[i][0] + k.vcom[i][1] * k.vcom[i][1]) +
                       0.5 * rb.inertia[i] * k.w[i] * k.w[i];
            gait_energy(&m, q, qd, &ke, NULL);
            CHECK_REL(ke, 0.5 * qMq, 1e-12, 1e-12);
            CHECK_REL(ke, ker, 1e-12, 1e-12);
        }
    }
}

/* ------------------------------------------------------- bias and ABA */

/* Lagrangian bias h_i = (dM_ij/dq_k) qd_k qd_j - 1/2 qd^T (dM/dq_i) qd + dV/dq_i
 * by central differences of gait_mass_matrix and gait_energy. */
static void lagrange_bias(const gait_model *m, const double *q, const double *qd, double d,
                          double *h)
{
    double dM[NQ][NQ * NQ];
    double dV[NQ];
    int i, j, k;
    for (k = 0; k < NQ; k++) {
        double qp[NQ], qm[NQ], Mp[NQ * NQ], Mm[NQ * NQ], vp, vm;
        memcpy(qp, q, sizeof qp);
        memcpy(qm, q, sizeof qm);
        qp[k] += d, qm[k] -= d;
        gait_mass_matrix(m, qp, Mp);
        gait_mass_matrix(m, qm, Mm);
        gait_energy(m, qp, qd, NULL, &vp);
        gait_energy(m, qm, qd, NULL, &vm);
        for (i = 0; i < NQ * NQ; i++) dM[k][i] = (Mp[i] - Mm[i]) / (2 * d);
        dV[k] = (vp - vm) / (2 * d);
    }
    for (i = 0; i < NQ; i++) {
        double s = dV[i];
        for (j = 0; j < NQ; j++)
            for (k = 0; k < NQ; k++)
                s += dM[k][i * NQ + j] * qd[k] * qd[j] - 0.5 * dM[i][j * NQ + k] * qd[j] * qd[k];
        h[i] = s;
    }
}

/* The oracle's Newton-Euler bias against the Lagrangian one. FD error
 * (step 1e-5): truncation d^2 |d3M| |qd|^2 ~ 1e-10 * 1e2 * 20 = 2e-7, rounding
 * 1e-16 * |M| |qd|^2 / d ~ 2e-8 N; tolerance 2e-6 relative to max |h|. */
static void test_bias_lagrange(void)
{
    static const double zero[NQ] = {0};
    rng_t r = {0x5eed0003ULL};
    gait_model m;
    ref_body rb;
    double worst = 0.0;
    int it, i;
    CHECK(gait_model_init(&m, 0.0, 23.7) == GAIT_OK);
    ref_bodies(23.7, &rb);
    for (it = 0; it < 20; it++) {
        double q[NQ], qd[NQ], h[NQ], hl[NQ], hmax = 0.0, e = 0.0;
        random_state(&r, q, qd);
        ref_inverse_dynamics(&rb, q, qd, zero, NULL, G_SPEC, h);
        lagrange_bias(&m, q, qd, 1e-5, hl);
        for (i = 0; i < NQ; i++) hmax = fmax(hmax, fabs(h[i]));
        for (i = 0; i < NQ; i++) e = fmax(e, fabs(h[i] - hl[i]));
        CHECK(e <= 2e-6 * hmax);
        worst = fmax(worst, e / hmax);
    }
    printf("info: dynamics: Newton-Euler bias vs Lagrangian (finite differences), "
           "max relative mismatch %.2e\n", worst);
}

/* ABA vs M qdd = tau + J^T f - h (M from gait_mass_matrix, h and J^T f from
 * the oracle, Gaussian elimination). Both sides are exact up to rounding,
 * no finite differences: cond(M) is 1.9e4-2.4e4 over random poses, so the
 * mismatch should be ~1e-16 * 2e4 = 2e-12 relative or less; tolerance 1e-9
 * relative to max |qdd|. */
static void test_aba(void)
{
    static const double incl[2] = {0.0, 0.1745}, loads[2] = {0.0, 23.7};
    static const double zero[NQ] = {0};
    rng_t r = {0x5eed0004ULL};
    double worst = 0.0, worst_res = 0.0;
    int ic, il, it, i, j, n = 0;
    for (ic = 0; ic < 2; ic++)
        for (il = 0; il < 2; il++) {
            gait_model m, m0;
            ref_body rb;
            CHECK(gait_model_init(&m, incl[ic], loads[il]) == GAIT_OK);
            CHECK(gait_model_init(&m0, 0.0, loads[il]) == GAIT_OK);
            ref_bodies(loads[il], &rb);
            for (it = 0; it < 60; it++, n++) {
                double q[NQ], qd[NQ], tau[NQ], f[NB][3], M[NQ * NQ], h[NQ], Jf[NQ];
                double rhs[NQ], x[NQ], qdd[NQ], qdd0[NQ], tres[NQ], xmax = 0, e = 0, er = 0;
                int grav = it % 5 != 4, use_tau = it % 7 != 6, use_f = it % 3 != 2;
                ref_kin k;
                random_state(&r, q, qd);
                tau[0] = rng_uniform(&r, -230, 190), tau[1] = rng_uniform(&r, -170, 260);
                for (j = 2; j < NQ; j++) tau[j] = rng_uniform(&r, -63, 57);
                for (i = 0; i < NB; i++) {
                    f[i][0] = rng_uniform(&r, -310, 290);
                    f[i][1] = rng_uniform(&r, -270, 330);
                    f[i][2] = rng_uniform(&r, -23, 19);
                }
                if (!use_tau) memset(tau, 0, sizeof tau);
                if (!use_f) memset(f, 0, sizeof f);
                gait_forward_dynamics(&m, q, qd, use_tau ? tau : NULL,
                                      use_f ? (const double(*)[3])f : NULL, grav, qdd);
                /* gravity stays vertical: the incline does not enter the dynamics */
                gait_forward_dynamics(&m0, q, qd, use_tau ? tau : NULL,
                                      use_f ? (const double(*)[3])f : NULL, grav, qdd0);
                gait_mass_matrix(&m, q, M);
                ref_inverse_dynamics(&rb, q, qd, zero, NULL, grav ? G_SPEC : 0.0, h);
                ref_kinematics(&rb, q, qd, zero, &k);
                ref_jt_force(&k, (const double(*)[3])f, Jf);
                for (j = 0; j < NQ; j++) rhs[j] = tau[j] + Jf[j] - h[j];
                CHECK(solve(M, rhs, x));
                for (j = 0; j < NQ; j++) xmax = fmax(xmax, fabs(x[j]));
                for (j = 0; j < NQ; j++) {
                    e = fmax(e, fabs(qdd[j] - x[j]));
                    CHECK(qdd[j] == qdd0[j]);
                }
                CHECK(e <= 1e-9 * xmax);
                worst = fmax(worst, e / xmax);
                /* residual: inverse dynamics of the ABA's qdd gives tau back */
                ref_inverse_dynamics(&rb, q, qd, qdd, (const double(*)[3])f,
                                     grav ? G_SPEC : 0.0, tres);
                for (j = 0; j < NQ; j++) er = fmax(er, fabs(tres[j] - tau[j]));
                worst_res = fmax(worst_res, er);
                CHECK(er <= 1e-8 * (1.0 + fabs(tau[1]) + 80 * G_SPEC));
            }
        }
    printf("info: dynamics: ABA vs mass-matrix solve on %d random states, max relative "
           "mismatch %.2e (inverse-dynamics residual %.2e N)\n", n, worst, worst_res);
}

/* The axis signs seen through the ABA: from rest without gravity, a torque on
 * one coordinate gives qdd = M^-1 e_j, so M qdd = e_j exactly. */
static void test_aba_unit_torques(void)
{
    static const double zero[NQ] = {0};
    double q[NQ] = {0.37, 1.09, 0.1173, 0.6281, 0.3319, -0.2113, -0.1871, 0.0757, 0.1433};
    double M[NQ * NQ];
    gait_model m;
    int j, i, l;
    CHECK(gait_model_init(&m, 0.0, 0.0) == GAIT_OK);
    gait_mass_matrix(&m, q, M);
    for (j = 0; j < NQ; j++) {
        double tau[NQ] = {0}, qdd[NQ];
        tau[j] = 2.385;
        gait_forward_dynamics(&m, q, zero, tau, NULL, 0, qdd);
        for (i = 0; i < NQ; i++) {
            double s = 0.0;
            for (l = 0; l < NQ; l++) s += M[i * NQ + l] * qdd[l];
            CHECK_NEAR(s, tau[i], 1e-11);
        }
    }
    {
        /* standing at rest in gravity: the whole body falls at g, nothing turns */
        double qdd[NQ], q0[NQ] = {0};
        gait_forward_dynamics(&m, q0, zero, NULL, NULL, 1, qdd);
        CHECK_NEAR(qdd[GAIT_Q_Y], -G_SPEC, 1e-12);
        for (j = 0; j < NQ; j++)
            if (j != GAIT_Q_Y) CHECK_NEAR(qdd[j], 0.0, 1e-12);
    }
}

/* ------------------------------------------------ conservation (RK4) */

typedef struct {
    const gait_model *m;
    int gravity;
    double kp[NQ], kd[NQ], qref[NQ]; /* internal PD torques on joints 3..8 */
    double tau_const[NQ];            /* plus constant generalised forces */
} sys_t;

static void deriv(const sys_t *s, const double *y, double *dy)
{
    double tau[NQ];
    int j;
    for (j = 0; j < NQ; j++) {
        tau[j] = s->tau_const[j] - s->kp[j] * (y[j] - s->qref[j]) - s->kd[j] * y[NQ + j];
        dy[j] = y[NQ + j];
    }
    gait_forward_dynamics(s->m, y, y + NQ, tau, NULL, s->gravity, dy + NQ);
}

static void rk4_step(const sys_t *s, double *y, double h)
{
    double k1[2 * NQ], k2[2 * NQ], k3[2 * NQ], k4[2 * NQ], t[2 * NQ];
    int i;
    deriv(s, y, k1);
    for (i = 0; i < 2 * NQ; i++) t[i] = y[i] + 0.5 * h * k1[i];
    deriv(s, t, k2);
    for (i = 0; i < 2 * NQ; i++) t[i] = y[i] + 0.5 * h * k2[i];
    deriv(s, t, k3);
    for (i = 0; i < 2 * NQ; i++) t[i] = y[i] + h * k3[i];
    deriv(s, t, k4);
    for (i = 0; i < 2 * NQ; i++) y[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* Whole-body quantities of a state: COM, its velocity, angular momentum
 * about it, total and internal (relative to the COM) kinetic energy. */
typedef struct {
    double c[2], v[2], L, E, K_int;
} sys_obs;

static void observe(const gait_model *m, const ref_body *rb, const double *y, sys_obs *o)
{
    static const double zero[NQ] = {0};
    ref_kin k;
    double ke, pe;
    gait_com(m, y, y + NQ, o->c, o->v);
    gait_energy(m, y, y + NQ, &ke, &pe);
    ref_kinematics(rb, y, y + NQ, zero, &k);
    o->L = ref_angular_momentum(rb, &k);
    o->E = ke + pe;
    o->K_int = ke - 0.5 * m->total_mass * (o->v[0] * o->v[0] + o->v[1] * o->v[1]);
}

/* Free flight with gravity, tau = 0, no ground, 3 s: total energy and the
 * internal kinetic energy are conserved, the COM is ballistic, and the
 * angular momentum about the COM is conserved (uniform gravity has no moment
 * about it). RK4 at h = 1e-4 s: global error ~ (h w)^4 ~ 1e-12 per unit. */
static void test_free_flight(void)
{
    const double h = 1e-4, T = 3.0, g = G_SPEC;
    const int nstep = (int)(T / h + 0.5);
    rng_t r = {0x5eed0005ULL};
    gait_model m;
    ref_body rb;
    sys_t s;
    sys_obs o0, o;
    double y[2 * NQ], dE = 0, dK = 0, dL = 0, dc = 0;
    int n, j;
    CHECK(gait_model_init(&m, 0.1745, 23.7) == GAIT_OK);
    ref_bodies(23.7, &rb);
    memset(&s, 0, sizeof s);
    s.m = &m, s.gravity = 1;
    random_state(&r, y, y + NQ);
    for (j = 2; j < NQ; j++) y[NQ + j] *= 0.6;
    observe(&m, &rb, y, &o0);
    for (n = 1; n <= nstep; n++) {
        double t = n * h, cx, cy;
        rk4_step(&s, y, h);
        if (n % 100) continue;
        observe(&m, &rb, y, &o);
        cx = o0.c[0] + o0.v[0] * t;
        cy = o0.c[1] + o0.v[1] * t - 0.5 * g * t * t;
        dE = fmax(dE, fabs(o.E - o0.E));
        dK = fmax(dK, fabs(o.K_int - o0.K_int));
        dL = fmax(dL, fabs(o.L - o0.L));
        dc = fmax(dc, fmax(fabs(o.c[0] - cx), fabs(o.c[1] - cy)));
    }
    CHECK(o0.K_int > 10.0);
    CHECK(dE <= 1e-8 * o0.K_int);
    CHECK(dK <= 1e-8 * o0.K_int);
    CHECK(dL <= 1e-8 * fabs(o0.L) + 1e-10);
    CHECK(dc <= 1e-9);
    printf("info: dynamics: free flight 3 s (RK4 h=1e-4): |dE| %.2e J (relative to internal "
           "KE %.1f J: %.2e), internal KE drift %.2e, |dL| %.2e of %.3f kg m^2/s, COM "
           "off ballistic %.2e m\n",
           dE, o0.K_int, dE / o0.K_int, dK / o0.K_int, dL, o0.L, dc);
}

/* Weightless, internal PD torques on joints 3..8 only: linear momentum and
 * angular momentum about the COM stay constant. Then the controls: a
 * constant lean torque T (an external couple on the trunk, axis -1) changes
 * L by -T t; a constant x force F changes the momentum by F t. */
static void test_momentum(void)
{
    const double h = 1e-4;
    rng_t r = {0x5eed0006ULL};
    gait_model m;
    ref_body rb;
    sys_t s;
    sys_obs o0, o;
    double y[2 * NQ], y0[2 * NQ], dP = 0, dL = 0, P0;
    int n, j;
    CHECK(gait_model_init(&m, 0.0, 23.7) == GAIT_OK);
    ref_bodies(23.7, &rb);
    memset(&s, 0, sizeof s);
    s.m = &m, s.gravity = 0;
    random_state(&r, y, y + NQ);
    for (j = 3; j < NQ; j++) {
        s.kp[j] = rng_uniform(&r, 17, 43);
        s.kd[j] = rng_uniform(&r, 0.11, 0.37);
        s.qref[j] = rng_uniform(&r, -0.7, 0.9);
    }
    memcpy(y0, y, sizeof y);
    observe(&m, &rb, y, &o0);
    P0 = hypot(o0.v[0], o0.v[1]) * m.total_mass;
    for (n = 1; n <= 15000; n++) {
        rk4_step(&s, y, h);
        if (n % 100) continue;
        observe(&m, &rb, y, &o);
        dP = fmax(dP, m.total_mass * hypot(o.v[0] - o0.v[0], o.v[1] - o0.v[1]));
        dL = fmax(dL, fabs(o.L - o0.L));
    }
    CHECK(dP <= 1e-10 * (1.0 + P0));
    CHECK(dL <= 1e-9 * (1.0 + fabs(o0.L)));
    printf("info: dynamics: weightless 1.5 s with internal joint torques: |dP| %.2e of %.2f "
           "kg m/s, |dL| %.2e of %.3f kg m^2/s\n", dP, P0, dL, o0.L);

    /* controls, 0.3 s each: an external lean torque (a pure couple: the
     * momentum stays), then an x force at the hip (it also has a moment
     * about the COM, so only the momentum is checked) */
    memcpy(y, y0, sizeof y);
    s.tau_const[GAIT_Q_LEAN] = 0.3719;
    for (n = 1; n <= 3000; n++) rk4_step(&s, y, h);
    observe(&m, &rb, y, &o);
    CHECK_NEAR(o.L - o0.L, -0.3719 * 0.3, 1e-9);
    CHECK_NEAR(m.total_mass * hypot(o.v[0] - o0.v[0], o.v[1] - o0.v[1]), 0.0, 1e-9);
    memcpy(y, y0, sizeof y);
    s.tau_const[GAIT_Q_LEAN] = 0.0;
    s.tau_const[GAIT_Q_X] = 4.271;
    for (n = 1; n <= 3000; n++) rk4_step(&s, y, h);
    observe(&m, &rb, y, &o);
    CHECK_NEAR(m.total_mass * (o.v[0] - o0.v[0]), 4.271 * 0.3, 1e-9);
    CHECK_NEAR(m.total_mass * (o.v[1] - o0.v[1]), 0.0, 1e-9);
}

/* ------------------------------------------------------------ bad input */

static void test_init_rejects(void)
{
    static const double bad[][2] = {
        {NAN, 0.0}, {INFINITY, 0.0}, {-INFINITY, 0.0},
        {0.1, NAN}, {0.1, INFINITY}, {0.1, -INFINITY},
        {0.1, -0.37},     {0.1, -1e-300}, {0.1, 1000.5},
        {0.7853981633974484, 0.0}, {-0.7853981633974484, 0.0}, {0.8, 0.0}, {-1.3, 5.0},
    };
    unsigned char canary[sizeof(gait_model)], buf[sizeof(gait_model)];
    gait_model m;
    size_t i;
    memset(canary, 0xA5, sizeof canary);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        memcpy(&m, canary, sizeof m);
        CHECK(gait_model_init(&m, bad[i][0], bad[i][1]) == GAIT_EINVAL);
        memcpy(buf, &m, sizeof buf);
        CHECK(memcmp(buf, canary, sizeof buf) == 0);
    }
    CHECK(gait_model_init(NULL, 0.0, 0.0) == GAIT_EINVAL);
    /* the edges that are allowed */
    CHECK(gait_model_init(&m, 0.7853, 0.0) == GAIT_OK);
    CHECK(gait_model_init(&m, -0.7853, 1000.0) == GAIT_OK);
    CHECK_NEAR(m.total_mass, 1080.0, 1e-12);
}

void test_dynamics(void)
{
    test_model_fields();
    test_load_merge();
    test_kinematics();
    test_mass_matrix();
    test_bias_lagrange();
    test_aba();
    test_aba_unit_torques();
    test_free_flight();
    test_momentum();
    test_init_rejects();
}
