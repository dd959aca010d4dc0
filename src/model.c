/*
 * model.c - the rigid-body model of docs/model.md sections 1-3: seven bodies
 * (GH2010 segments with the ankle raised 0.08 m), their tree, the named points,
 * the inclined ground and the backpack load merged into the trunk.
 *
 * Reference: Geyer & Herr 2010, IEEE TNSRE 18(3):263-273 (segments);
 * Dorn et al. 2015, PLoS ONE 10(4):e0121407 (load and incline).
 * Units: kg, m, kg m^2, rad. Writes every byte of gait_model.
 */
#include <math.h>
#include <string.h>
#include "gait_internal.h"

/* The tree of model.md section 2: parent and coordinate of the joint to the
 * parent of each body (the masses and geometry are the spec's). */
static const struct {
    int parent, coord;
} body_tree[GAIT_NBODY] = {
    {-1, GAIT_Q_LEAN},
    {GAIT_BODY_TRUNK, GAIT_Q_HIP_R},   {GAIT_BODY_THIGH_R, GAIT_Q_KNEE_R},
    {GAIT_BODY_SHANK_R, GAIT_Q_ANKLE_R}, {GAIT_BODY_TRUNK, GAIT_Q_HIP_L},
    {GAIT_BODY_THIGH_L, GAIT_Q_KNEE_L}, {GAIT_BODY_SHANK_L, GAIT_Q_ANKLE_L},
};

/* Axis sign of each coordinate w.r.t. counter-clockwise (model.md sec. 1). */
static const double axis_def[GAIT_NQ] = {0, 0, -1, 1, -1, 1, 1, -1, 1};

/* Bodies of the named points before the COM points: hip, knee_r, ankle_r,
 * knee_l, ankle_l (at their body's origin), head, heel_r, ball_r, heel_l,
 * ball_l. */
static const int point_body_def[GAIT_PT_COM_TRUNK] = {
    GAIT_BODY_TRUNK, GAIT_BODY_SHANK_R, GAIT_BODY_FOOT_R, GAIT_BODY_SHANK_L, GAIT_BODY_FOOT_L,
    GAIT_BODY_TRUNK, GAIT_BODY_FOOT_R,  GAIT_BODY_FOOT_R, GAIT_BODY_FOOT_L,  GAIT_BODY_FOOT_L,
};

/* Backpack (model.md sec. 3): point mass at load_pos in the trunk frame with
 * its own inertia load_inertia M (kg m^2). */
static void merge_load(gait_model *m, double load)
{
    const double *load_pos = m->spec.load_pos, load_inertia_per_kg = m->spec.load_inertia;
    double mt = m->body_mass[0], *c = m->body_com[0];
    double M = mt + load;
    double cx = (mt * c[0] + load * load_pos[0]) / M;
    double cy = (mt * c[1] + load * load_pos[1]) / M;
    double dtx = c[0] - cx, dty = c[1] - cy;
    double dlx = load_pos[0] - cx, dly = load_pos[1] - cy;
    /* parallel-axis theorem for both parts about the merged COM */
    m->body_inertia[0] += mt * (dtx * dtx + dty * dty) + load_inertia_per_kg * load +
                          load * (dlx * dlx + dly * dly);
    m->body_mass[0] = M;
    c[0] = cx;
    c[1] = cy;
}

/* Bounds as double objects, so that excess precision (x87) cannot move them;
 * incline_max is the double nearest pi/4, which lies below pi/4. */
static const double incline_max = 0.78539816339744828, load_max = 1000.0;

/* 1 if incline and load are in range (finite first: no NaN is compared). */
static int model_args_ok(double incline, double load)
{
    GAIT_STRICT_FP
    if (!gaitF_isfinite(incline) || !gaitF_isfinite(load)) return 0;
    return fabs(incline) <= incline_max && load >= 0.0 && load <= load_max;
}

int gait_model_init(gait_model *m, double incline, double load)
{
    return gait_model_init_spec(m, NULL, incline, load);
}

int gait_model_init_spec(gait_model *m, const gait_spec *spec, double incline, double load)
{
    const gait_spec *sp = spec ? spec : gaitS_default();
    int b, p;
    if (!m || !model_args_ok(incline, load) || gait_spec_check(sp) != GAIT_OK) return GAIT_EINVAL;

    /* padding too, so that equal inputs give equal bytes (memcmp, hashing) */
    memset(m, 0, sizeof *m);
    memcpy(&m->spec, sp, sizeof m->spec);
    gaitS_lever_trig(&m->spec, m->lever_trig);
    m->body_mass_noload = 0.0;
    for (b = 0; b < GAIT_NBODY; b++) {
        m->body_parent[b] = body_tree[b].parent;
        m->body_coord[b] = body_tree[b].coord;
        m->body_mass[b] = sp->body_mass[b];
        m->body_inertia[b] = sp->body_inertia[b];
        m->body_com[b][0] = sp->body_com[b][0];
        m->body_com[b][1] = sp->body_com[b][1];
        m->body_joint[b][0] = sp->body_joint[b][0];
        m->body_joint[b][1] = sp->body_joint[b][1];
        m->body_mass_noload += sp->body_mass[b];
    }
    for (p = 0; p < GAIT_NQ; p++) m->coord_axis[p] = axis_def[p];
    merge_load(m, load);

    for (p = 0; p < GAIT_NPOINT; p++) {
        if (p < GAIT_PT_COM_TRUNK) {
            const double *local = p == GAIT_PT_HEAD ? sp->head
                                  : p == GAIT_PT_HEEL_R || p == GAIT_PT_HEEL_L ? sp->heel
                                  : p == GAIT_PT_BALL_R || p == GAIT_PT_BALL_L ? sp->ball
                                  : NULL;
            m->point_body[p] = point_body_def[p];
            m->point_local[p][0] = local ? local[0] : 0.0;
            m->point_local[p][1] = local ? local[1] : 0.0;
        } else {
            b = p - GAIT_PT_COM_TRUNK;
            m->point_body[p] = b;
            m->point_local[p][0] = m->body_com[b][0];
            m->point_local[p][1] = m->body_com[b][1];
        }
    }
    m->sphere_point[0] = GAIT_PT_HEEL_R;
    m->sphere_point[1] = GAIT_PT_BALL_R;
    m->sphere_point[2] = GAIT_PT_HEEL_L;
    m->sphere_point[3] = GAIT_PT_BALL_L;
    m->sphere_radius = sp->sphere_radius;
    m->gravity = sp->gravity;
    m->incline = incline;
    gaitF_sincos(incline, &m->ground_t[1], &m->ground_t[0]);
    m->ground_n[0] = -m->ground_t[1];
    m->ground_n[1] = m->ground_t[0];
    m->load = load;
    m->total_mass = m->body_mass_noload + load;
    return GAIT_OK;
}
