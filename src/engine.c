/*
 * engine.c - the engine alone: the skeleton, its ground contact and its soft
 * joint limits driven by the caller's generalized forces, without muscles,
 * reflexes or objective (gait.h, "the engine alone"; docs/embedding.md).
 *
 * Wraps the walker's own pieces without changing them: gaitK_kinematics and
 * gaitK_aba (dynamics.c), gaitC_contact (contact.c), gaitM_limits
 * (muscle.c, model.md sec. 4), and the generic integrator. The one new
 * computation is the contact forces' generalized form J^T F, from the same
 * chain of joint centres as gait_mass_matrix's Jacobians.
 *
 * Units: m, s, rad; N for x and y, N m for the angles. No allocation, no
 * globals; reads the model and state, writes only the caller's outputs.
 */
#include <string.h>
#include "gait_internal.h"

static int finite_vec(const double *v, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (!gaitF_isfinite(v[i])) return 0;
    return 1;
}

/* ---------------------------------------------------- limits and contact */

/* The joint-limit torques of spec sp. */
static void limit_torque(const gait_spec *sp, const double *q, const double *qd,
                         double tau[GAIT_NQ])
{
    double zero[GAIT_NQ] = {0}, lim[2][GAIT_NJ];
    gaitM_joints j;
    int L, a;
    gaitM_joints_from_q(q, qd ? qd : zero, &j);
    gaitM_limits(sp, &j, lim);
    /* a torque increasing phi is minus the generalized force (model.md sec. 1) */
    tau[GAIT_Q_X] = tau[GAIT_Q_Y] = tau[GAIT_Q_LEAN] = 0.0;
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++) tau[GAIT_Q_HIP_R + 3 * L + a] = -lim[L][a];
}

void gait_joint_limit_torque(const double *q, const double *qd, double tau[GAIT_NQ])
{
    limit_torque(gaitS_default(), q, qd, tau);
}

/* Adds J^T f to tau for a world force f at world point p fixed to body b:
 * the x and y sliders take f itself; each revolute coordinate on the chain
 * from b to the trunk takes the moment of f about its joint centre, times
 * the coordinate's axis sign. */
static void add_point_force(const gait_model *m, const gaitK_kin *k, int b, const double p[2],
                            const double f[2], double tau[GAIT_NQ])
{
    for (; b >= 0; b = m->body_parent[b]) {
        int j = m->body_coord[b];
        double rx = p[0] - k->org[b][0], ry = p[1] - k->org[b][1];
        tau[j] += m->coord_axis[j] * (rx * f[1] - ry * f[0]);
    }
    tau[GAIT_Q_X] += f[0];
    tau[GAIT_Q_Y] += f[1];
}

/* Generalized contact force from a kinematics record; returns the count. */
static int contact_generalized(const gait_model *m, const gaitK_kin *k, double tau[GAIT_NQ])
{
    double force[GAIT_NSPHERE][2], point[GAIT_NSPHERE][2], fworld[GAIT_NSPHERE][2];
    int i, n = gaitC_contact(m, k, force, point, fworld);
    for (i = 0; i < GAIT_NQ; i++) tau[i] = 0.0;
    for (i = 0; i < GAIT_NSPHERE; i++)
        if (force[i][1] > 0.0)
            add_point_force(m, k, m->point_body[m->sphere_point[i]], point[i], fworld[i], tau);
    return n;
}

int gait_contact_generalized(const gait_model *m, const double *q, const double *qd,
                             double tau[GAIT_NQ])
{
    gaitK_kin k;
    gaitK_kinematics(m, q, qd, &k);
    return contact_generalized(m, &k, tau);
}

/* ------------------------------------------------------------ derivative */

void gait_skeleton_deriv(const gait_model *m, const double *y, const double *tau, int forces,
                         double *dydt)
{
    const double *q = y, *qd = y + GAIT_NQ;
    double t[GAIT_NQ], extra[GAIT_NQ], qdd[GAIT_NQ];
    gaitK_kin k;
    int i;
    gaitK_kinematics(m, q, qd, &k);
    for (i = 0; i < GAIT_NQ; i++) t[i] = tau ? tau[i] : 0.0;
    if (forces & GAIT_SKEL_LIMITS) {
        limit_torque(&m->spec, q, qd, extra);
        for (i = 0; i < GAIT_NQ; i++) t[i] += extra[i];
    }
    if (forces & GAIT_SKEL_CONTACT) {
        contact_generalized(m, &k, extra);
        for (i = 0; i < GAIT_NQ; i++) t[i] += extra[i];
    }
    gaitK_aba(m, &k, qd, t, NULL, (forces & GAIT_SKEL_GRAVITY) != 0, qdd);
    for (i = 0; i < GAIT_NQ; i++) dydt[i] = qd[i];
    for (i = 0; i < GAIT_NQ; i++) dydt[GAIT_NQ + i] = qdd[i];
}

/* ------------------------------------------------------------- skeleton */

/* A model the dynamics can run on: the tree, points and spheres exactly as
 * gait_model_init builds them (the articulated-body algorithm assumes that
 * tree; bad indices would read out of bounds), and finite, positive masses,
 * inertias and sizes, so that a hand-edited model cannot crash it. */
static int model_valid(const gait_model *m)
{
    gait_model ref;
    int b, p;
    if (!gaitF_isfinite(m->incline) || !gaitF_isfinite(m->load) ||
        gait_model_init(&ref, m->incline, m->load) != GAIT_OK)
        return 0;
    for (b = 0; b < GAIT_NBODY; b++) {
        if (m->body_parent[b] != ref.body_parent[b] || m->body_coord[b] != ref.body_coord[b] ||
            !(m->body_mass[b] > 0.0) || !(m->body_inertia[b] > 0.0) ||
            !finite_vec(m->body_com[b], 2) || !finite_vec(m->body_joint[b], 2) ||
            !gaitF_isfinite(m->body_mass[b]) || !gaitF_isfinite(m->body_inertia[b]))
            return 0;
    }
    for (p = 0; p < GAIT_NPOINT; p++)
        if (m->point_body[p] != ref.point_body[p] || !finite_vec(m->point_local[p], 2)) return 0;
    for (p = 0; p < GAIT_NSPHERE; p++)
        if (m->sphere_point[p] != ref.sphere_point[p]) return 0;
    return finite_vec(m->coord_axis, GAIT_NQ) && finite_vec(m->ground_t, 2) &&
           finite_vec(m->ground_n, 2) && m->sphere_radius > 0.0 &&
           gaitF_isfinite(m->sphere_radius) && m->gravity >= 0.0 && gaitF_isfinite(m->gravity) &&
           m->total_mass > 0.0 && gaitF_isfinite(m->total_mass);
}

static int skeleton_rhs(double t, const double *y, double *dydt, void *user)
{
    const gait_skeleton *s = (const gait_skeleton *)user;
    (void)t;
    gait_skeleton_deriv(&s->model, y, s->tau, s->forces, dydt);
    return 0;
}

int gait_skeleton_init(gait_skeleton *s, const gait_model *model, const double *q,
                       const double *qd, int forces, const gait_ode_options *opt)
{
    gait_ode_options o;
    double y0[GAIT_SKEL_NSTATE];
    int i, st;
    if (!s || !model || !q || (forces & ~GAIT_SKEL_ALL) != 0 || !model_valid(model) ||
        !finite_vec(q, GAIT_NQ) || (qd && !finite_vec(qd, GAIT_NQ)))
        return GAIT_EINVAL;
    /* copy first: model, q, qd and opt may point into *s (re-initialisation) */
    for (i = 0; i < GAIT_NQ; i++) {
        y0[i] = q[i];
        y0[GAIT_NQ + i] = qd ? qd[i] : 0.0;
    }
    if (opt) o = *opt;
    else gait_ode_options_default(&o);
    if (model != &s->model) s->model = *model;
    for (i = 0; i < GAIT_NQ; i++) s->tau[i] = 0.0;
    s->forces = forces;
    st = gait_ode_init(&s->ode, &o, GAIT_SKEL_NSTATE, 0.0, y0, skeleton_rhs, s);
    if (st == GAIT_EINVAL) s->ode.n = 0; /* bad options: refused by advance */
    return st;
}

int gait_skeleton_advance(gait_skeleton *s, const double *tau, double t_end)
{
    double t[GAIT_NQ];
    int i, st;
    if (!s || !gaitF_isfinite(t_end) || s->ode.n != GAIT_SKEL_NSTATE ||
        (s->forces & ~GAIT_SKEL_ALL) != 0 || !model_valid(&s->model) ||
        !gaitF_isfinite(s->ode.t) || (tau && !finite_vec(tau, GAIT_NQ)) || t_end < s->ode.t)
        return GAIT_EINVAL;
    if (!(t_end > s->ode.t)) return GAIT_OK;
    for (i = 0; i < GAIT_NQ; i++) t[i] = tau ? tau[i] : 0.0;
    if (memcmp(t, s->tau, sizeof t) != 0) {
        /* New forces from here on: the integrator's stored derivative at
         * (t, y) (its first stage) was taken under the old ones. */
        memcpy(s->tau, t, sizeof t);
        s->ode.evals++;
        gait_skeleton_deriv(&s->model, s->ode.y, s->tau, s->forces, s->ode.f);
        if (!finite_vec(s->ode.f, GAIT_SKEL_NSTATE)) return GAIT_ENONFINITE;
    }
    while (s->ode.t < t_end) {
        st = gait_ode_step(&s->ode, skeleton_rhs, s, t_end);
        if (st != GAIT_OK) return st;
    }
    return GAIT_OK;
}
