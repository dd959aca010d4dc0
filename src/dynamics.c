/*
 * dynamics.c - planar kinematics and forward dynamics of the 7-body tree.
 *
 * The articulated-body algorithm in three passes (Featherstone, Rigid Body
 * Dynamics Algorithms, 2008, ch. 7, Table 7.1) on planar spatial vectors
 * (angular z, linear x, linear y), with the floating base as three one-DoF
 * joints (x slider, y slider, trunk rotation) so that the 9 "links" map one to
 * one onto the 9 coordinates. All spatial quantities are expressed in world
 * axes at the current hip joint centre O (so the numbers stay small far from
 * the origin). Gravity enters as a fictitious base acceleration (0, 0, +g).
 * An independent mass matrix from body Jacobians serves as the test oracle.
 *
 * Units: m, kg, s, rad; N and N m for forces.
 */
#include <math.h>
#include <string.h>
#include "gait_internal.h"

/* Parent link of each link (= coordinate); links 0 and 1 are massless sliders,
 * link i >= 2 carries body i - 2. */
static const int link_parent[GAIT_NQ] = {-1, 0, 1, 2, 3, 4, 2, 6, 7};

/* The kinematics of model.md's tree, the one gait_model_init builds and the
 * ABA below assumes (link_parent): body b has coordinate b + 2 and parent
 * body link_parent[b + 2] - 2 (-1 for the trunk). */
void gaitK_kinematics(const gait_model *m, const double *q, const double *qd, gaitK_kin *k)
{
    int b;
    /* absolute angles and rates, root first, then their sines and cosines */
    for (b = 0; b < GAIT_NBODY; b++) {
        int j = b + 2, p = link_parent[j] - 2;
        double ax = m->coord_axis[j];
        if (p < 0) {
            k->th[b] = ax * q[j];
            k->w[b] = ax * qd[j];
        } else {
            k->th[b] = k->th[p] + ax * q[j];
            k->w[b] = k->w[p] + ax * qd[j];
        }
    }
    gaitF_sincos_n(k->th, k->s, k->c, GAIT_NBODY);
    /* joint positions and velocities */
    for (b = 0; b < GAIT_NBODY; b++) {
        int p = link_parent[b + 2] - 2;
        if (p < 0) {
            k->org[b][0] = q[GAIT_Q_X];
            k->org[b][1] = q[GAIT_Q_Y];
            k->org_v[b][0] = qd[GAIT_Q_X];
            k->org_v[b][1] = qd[GAIT_Q_Y];
        } else {
            const double *jl = m->body_joint[b];
            double rx = k->c[p] * jl[0] - k->s[p] * jl[1];
            double ry = k->s[p] * jl[0] + k->c[p] * jl[1];
            k->org[b][0] = k->org[p][0] + rx;
            k->org[b][1] = k->org[p][1] + ry;
            k->org_v[b][0] = k->org_v[p][0] - k->w[p] * ry;
            k->org_v[b][1] = k->org_v[p][1] + k->w[p] * rx;
        }
    }
}

void gaitK_point(const gaitK_kin *k, int b, const double local[2], double pos[2], double vel[2])
{
    double rx = k->c[b] * local[0] - k->s[b] * local[1];
    double ry = k->s[b] * local[0] + k->c[b] * local[1];
    if (pos) {
        pos[0] = k->org[b][0] + rx;
        pos[1] = k->org[b][1] + ry;
    }
    if (vel) {
        vel[0] = k->org_v[b][0] - k->w[b] * ry;
        vel[1] = k->org_v[b][1] + k->w[b] * rx;
    }
}

void gaitK_com(const gait_model *m, const gaitK_kin *k, double pos[2], double vel[2])
{
    double p[2] = {0, 0}, v[2] = {0, 0}, pb[2], vb[2];
    int b;
    for (b = 0; b < GAIT_NBODY; b++) {
        gaitK_point(k, b, m->body_com[b], pb, vb);
        p[0] += m->body_mass[b] * pb[0];
        p[1] += m->body_mass[b] * pb[1];
        v[0] += m->body_mass[b] * vb[0];
        v[1] += m->body_mass[b] * vb[1];
    }
    if (pos) {
        pos[0] = p[0] / m->total_mass;
        pos[1] = p[1] / m->total_mass;
    }
    if (vel) {
        vel[0] = v[0] / m->total_mass;
        vel[1] = v[1] / m->total_mass;
    }
}

/* Joint motion subspace of link i in world axes at O. */
static inline void link_axis(const gait_model *m, const gaitK_kin *k, int i, double S[3])
{
    if (i == 0) {
        S[0] = 0, S[1] = 1, S[2] = 0;
    } else if (i == 1) {
        S[0] = 0, S[1] = 0, S[2] = 1;
    } else {
        int b = i - 2;
        double ax = m->coord_axis[i];
        double px = k->org[b][0] - k->org[0][0], py = k->org[b][1] - k->org[0][1];
        S[0] = ax, S[1] = ax * py, S[2] = -ax * px;
    }
}

/* Symmetric 3x3 matrices are stored as their upper triangle
 * {a00, a01, a02, a11, a12, a22}. */
enum { S00, S01, S02, S11, S12, S22 };

static inline void sym_vec(const double A[6], const double x[3], double y[3])
{
    y[0] = A[S00] * x[0] + A[S01] * x[1] + A[S02] * x[2];
    y[1] = A[S01] * x[0] + A[S11] * x[1] + A[S12] * x[2];
    y[2] = A[S02] * x[0] + A[S12] * x[1] + A[S22] * x[2];
}

/* Spatial inertia at O of body b (model.md sec. 2 values, load merged),
 * and its COM relative to O. */
static inline void body_inertia(const gait_model *m, const gaitK_kin *k, int b, double I[6],
                         double cr[2])
{
    double pos[2], mass = m->body_mass[b];
    gaitK_point(k, b, m->body_com[b], pos, NULL);
    cr[0] = pos[0] - k->org[0][0];
    cr[1] = pos[1] - k->org[0][1];
    I[S00] = m->body_inertia[b] + mass * (cr[0] * cr[0] + cr[1] * cr[1]);
    I[S01] = -mass * cr[1];
    I[S02] = mass * cr[0];
    I[S11] = I[S22] = mass;
    I[S12] = 0.0;
}

/* Motion cross product v x m and force cross product v x* f (planar). */
static inline void crm(const double v[3], const double a[3], double out[3])
{
    out[0] = 0.0;
    out[1] = v[2] * a[0] - v[0] * a[2];
    out[2] = -v[1] * a[0] + v[0] * a[1];
}

static inline void crf(const double v[3], const double f[3], double out[3])
{
    out[0] = v[1] * f[2] - v[2] * f[1];
    out[1] = -v[0] * f[2];
    out[2] = v[0] * f[1];
}

static inline double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The ABA's per-link quantities (Featherstone's names), link = coordinate. */
typedef struct aba_links {
    double S[GAIT_NQ][3], v[GAIT_NQ][3], c[GAIT_NQ][3], IA[GAIT_NQ][6], pA[GAIT_NQ][3];
    double U[GAIT_NQ][3], Dinv[GAIT_NQ], u[GAIT_NQ], a[GAIT_NQ][3];
} aba_links;

/*
 * The two sliders (links 0, x, and 1, y) have unit axes and, before their
 * children add to them, zero inertia and bias; for finite inputs that makes
 * much of their arithmetic known to the bit (for +-0, x + (-0) = x for every
 * x, and x + (+0) = x for every x but -0):
 *  - IA[1] and pA[1] are 0.0 + (link 2's terms), IA[0] and pA[0] 0.0 + (link
 *    1's), so no entry of theirs is -0; then a product with an axis entry 0
 *    is a zero that adds nothing: U = IA S is IA's column, D = S.U its
 *    diagonal entry and S.pA pA's entry, exactly;
 *  - c[0] = v[0] x vj and c[1] = v[1] x vj are zeros (v[0] = (+0, 0 + qd0,
 *    +0), v[1] = (+0, 0 + qd0, 0 + qd1), vj along the axis), c[1][1] = +0
 *    whatever the signs; so Ia c for link 1 is a zero added to pA[1] (not
 *    -0), and in pass 3 the root's a = (0, 0, g) + c[0] is (+0, +0, g) and
 *    a[0] + c[1] is a[0], for g != 0. Only for g = 0 (no gravity) do c[0][2]
 *    and c[1][2] set the sign of a zero, and there they are formed.
 * Every other value is computed as the general loop computes it.
 */
static void aba_sliders_pass1(const double *qd, double g, aba_links *w)
{
    int i, r;
    for (i = 0; i < 2; i++) {
        double vj[3];
        w->S[i][0] = 0.0, w->S[i][1] = i == 0 ? 1.0 : 0.0, w->S[i][2] = i == 1 ? 1.0 : 0.0;
        for (r = 0; r < 3; r++) {
            vj[r] = w->S[i][r] * qd[i];
            w->v[i][r] = (i == 0 ? 0.0 : w->v[0][r]) + vj[r];
        }
        if (g == 0.0) crm(w->v[i], vj, w->c[i]);
        for (r = 0; r < 6; r++) w->IA[i][r] = 0.0;
        w->pA[i][0] = w->pA[i][1] = w->pA[i][2] = 0.0;
    }
}

/* Pass 1 of body link i (>= 2): axis, velocity, velocity-product
 * acceleration, rigid-body inertia and bias force (with the external load). */
static void aba_body_pass1(const gait_model *m, const gaitK_kin *k, const double *qd,
                           const double (*fext)[3], int i, aba_links *w)
{
    int p = link_parent[i], b = i - 2, r;
    double vj[3], Iv[3], cr[2];
    link_axis(m, k, i, w->S[i]);
    for (r = 0; r < 3; r++) {
        vj[r] = w->S[i][r] * qd[i];
        w->v[i][r] = w->v[p][r] + vj[r];
    }
    crm(w->v[i], vj, w->c[i]);
    body_inertia(m, k, b, w->IA[i], cr);
    sym_vec(w->IA[i], w->v[i], Iv);
    crf(w->v[i], Iv, w->pA[i]);
    if (fext) {
        /* force through the COM plus couple, moved to O */
        const double *f = fext[b];
        w->pA[i][0] -= f[2] + cr[0] * f[1] - cr[1] * f[0];
        w->pA[i][1] -= f[0];
        w->pA[i][2] -= f[1];
    }
}

/* Pass 2 of body link i (>= 2): U, 1/D, u; the articulated inertia and bias
 * force it passes to its parent: Ia = IA - U U^T / D, pa = pA + Ia c + U u / D. */
static void aba_body_pass2(const double *tau, int i, aba_links *w)
{
    int p = link_parent[i], r;
    const double *Ui = w->U[i], *IAi = w->IA[i];
    double Ia[6], Iac[3], ud, w0, w1, w2, Dinv;
    sym_vec(IAi, w->S[i], w->U[i]);
    Dinv = w->Dinv[i] = 1.0 / dot3(w->S[i], Ui);
    w->u[i] = tau[i] - dot3(w->S[i], w->pA[i]);
    ud = w->u[i] * Dinv;
    w0 = Ui[0] * Dinv, w1 = Ui[1] * Dinv, w2 = Ui[2] * Dinv;
    Ia[S00] = IAi[S00] - Ui[0] * w0;
    Ia[S01] = IAi[S01] - Ui[0] * w1;
    Ia[S02] = IAi[S02] - Ui[0] * w2;
    Ia[S11] = IAi[S11] - Ui[1] * w1;
    Ia[S12] = IAi[S12] - Ui[1] * w2;
    Ia[S22] = IAi[S22] - Ui[2] * w2;
    sym_vec(Ia, w->c[i], Iac);
    for (r = 0; r < 3; r++) w->pA[p][r] += w->pA[i][r] + Iac[r] + Ui[r] * ud;
    for (r = 0; r < 6; r++) w->IA[p][r] += Ia[r];
}

/* Pass 2 of the sliders, y (link 1) then x (link 0), as the comment above. */
static void aba_sliders_pass2(const double *tau, aba_links *w)
{
    const double *A = w->IA[1];
    double Ia[6], ud, w0, w1, w2, Dinv;
    int r;
    /* link 1, axis (0, 0, 1): U = IA's third column */
    w->U[1][0] = A[S02], w->U[1][1] = A[S12], w->U[1][2] = A[S22];
    Dinv = w->Dinv[1] = 1.0 / A[S22];
    w->u[1] = tau[1] - w->pA[1][2];
    ud = w->u[1] * Dinv;
    w0 = A[S02] * Dinv, w1 = A[S12] * Dinv, w2 = A[S22] * Dinv;
    Ia[S00] = A[S00] - A[S02] * w0;
    Ia[S01] = A[S01] - A[S02] * w1;
    Ia[S02] = A[S02] - A[S02] * w2;
    Ia[S11] = A[S11] - A[S12] * w1;
    Ia[S12] = A[S12] - A[S12] * w2;
    Ia[S22] = A[S22] - A[S22] * w2;
    for (r = 0; r < 3; r++) w->pA[0][r] += w->pA[1][r] + w->U[1][r] * ud;
    for (r = 0; r < 6; r++) w->IA[0][r] += Ia[r];
    /* link 0, axis (0, 1, 0): U = IA's second column */
    A = w->IA[0];
    w->U[0][0] = A[S01], w->U[0][1] = A[S11], w->U[0][2] = A[S12];
    w->Dinv[0] = 1.0 / A[S11];
    w->u[0] = tau[0] - w->pA[0][1];
}

/* Pass 3 of the sliders: accelerations of links 0 and 1 (see above). */
static void aba_sliders_pass3(double g, aba_links *w, double *qdd)
{
    double ap[3];
    ap[0] = 0.0, ap[1] = 0.0, ap[2] = g != 0.0 ? g : g + w->c[0][2];
    qdd[0] = (w->u[0] - dot3(w->U[0], ap)) * w->Dinv[0];
    w->a[0][0] = 0.0, w->a[0][1] = ap[1] + qdd[0], w->a[0][2] = ap[2] + 0.0 * qdd[0];
    ap[0] = 0.0, ap[1] = w->a[0][1], ap[2] = g != 0.0 ? w->a[0][2] : w->a[0][2] + w->c[1][2];
    qdd[1] = (w->u[1] - dot3(w->U[1], ap)) * w->Dinv[1];
    w->a[1][0] = 0.0, w->a[1][1] = ap[1], w->a[1][2] = ap[2] + qdd[1];
}

/* Pass 3 of body link i (>= 2): its acceleration from its parent's. */
static void aba_body_pass3(int i, aba_links *w, double *qdd)
{
    int p = link_parent[i], r;
    double ap[3];
    for (r = 0; r < 3; r++) ap[r] = w->a[p][r] + w->c[i][r];
    qdd[i] = (w->u[i] - dot3(w->U[i], ap)) * w->Dinv[i];
    for (r = 0; r < 3; r++) w->a[i][r] = ap[r] + w->S[i][r] * qdd[i];
}

void gaitK_aba(const gait_model *m, const gaitK_kin *k, const double *qd, const double *tau,
               const double (*fext)[3], int gravity_on, double *qdd)
{
    static const double no_tau[GAIT_NQ] = {0.0}; /* tau = NULL: 0.0 - S.pA, as before */
    aba_links w;
    double g = gravity_on ? m->gravity : 0.0;
    int i;
    if (!tau) tau = no_tau;
    /* pass 1, root to leaves; pass 2, leaves to root; pass 3, root to leaves */
    aba_sliders_pass1(qd, g, &w);
    for (i = 2; i < GAIT_NQ; i++) aba_body_pass1(m, k, qd, fext, i, &w);
    for (i = GAIT_NQ - 1; i >= 2; i--) aba_body_pass2(tau, i, &w);
    aba_sliders_pass2(tau, &w);
    aba_sliders_pass3(g, &w, qdd);
    for (i = 2; i < GAIT_NQ; i++) aba_body_pass3(i, &w, qdd);
}

void gait_forward_dynamics(const gait_model *m, const double *q, const double *qd,
                           const double *tau, const double (*fext)[3], int gravity_on,
                           double *qdd)
{
    gaitK_kin k;
    gaitK_kinematics(m, q, qd, &k);
    gaitK_aba(m, &k, qd, tau, fext, gravity_on, qdd);
}

void gait_mass_matrix(const gait_model *m, const double *q, double *M)
{
    double zero[GAIT_NQ] = {0};
    gaitK_kin k;
    int b, r, s;
    gaitK_kinematics(m, q, zero, &k);
    memset(M, 0, sizeof(double) * GAIT_NQ * GAIT_NQ);
    for (b = 0; b < GAIT_NBODY; b++) {
        double Jx[GAIT_NQ] = {0}, Jy[GAIT_NQ] = {0}, Jw[GAIT_NQ] = {0}, com[2];
        int j;
        gaitK_point(&k, b, m->body_com[b], com, NULL);
        /* columns of the COM and angular Jacobians along the chain to the root */
        for (j = b + 2; j >= 0; j = link_parent[j]) {
            if (j == 0) {
                Jx[0] = 1.0;
            } else if (j == 1) {
                Jy[1] = 1.0;
            } else {
                double ax = m->coord_axis[j];
                const double *pj = k.org[j - 2];
                Jw[j] = ax;
                Jx[j] = -ax * (com[1] - pj[1]);
                Jy[j] = ax * (com[0] - pj[0]);
            }
        }
        for (r = 0; r < GAIT_NQ; r++)
            for (s = 0; s < GAIT_NQ; s++)
                M[r * GAIT_NQ + s] += m->body_mass[b] * (Jx[r] * Jx[s] + Jy[r] * Jy[s]) +
                                      m->body_inertia[b] * Jw[r] * Jw[s];
    }
}

void gait_body_point(const gait_model *m, const double *q, const double *qd, int body,
                     const double local[2], double pos[2], double vel[2])
{
    double zero[GAIT_NQ] = {0};
    gaitK_kin k;
    gaitK_kinematics(m, q, qd ? qd : zero, &k);
    gaitK_point(&k, body, local, pos, vel);
}

void gait_point(const gait_model *m, const double *q, const double *qd, int point,
                double pos[2], double vel[2])
{
    if (point < 0 || point >= GAIT_NPOINT) point = GAIT_PT_HIP;
    gait_body_point(m, q, qd, m->point_body[point], m->point_local[point], pos, vel);
}

void gait_com(const gait_model *m, const double *q, const double *qd, double pos[2],
              double vel[2])
{
    double zero[GAIT_NQ] = {0};
    gaitK_kin k;
    gaitK_kinematics(m, q, qd ? qd : zero, &k);
    gaitK_com(m, &k, pos, vel);
}

void gait_energy(const gait_model *m, const double *q, const double *qd, double *kinetic,
                 double *potential)
{
    gaitK_kin k;
    double ke = 0.0, pe = 0.0, p[2], v[2];
    int b;
    gaitK_kinematics(m, q, qd, &k);
    for (b = 0; b < GAIT_NBODY; b++) {
        gaitK_point(&k, b, m->body_com[b], p, v);
        ke += 0.5 * m->body_mass[b] * (v[0] * v[0] + v[1] * v[1]) +
              0.5 * m->body_inertia[b] * k.w[b] * k.w[b];
        pe += m->body_mass[b] * m->gravity * p[1];
    }
    if (kinetic) *kinetic = ke;
    if (potential) *potential = pe;
}
