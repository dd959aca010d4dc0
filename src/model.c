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
#include <stdint.h>
#include <string.h>
#include "gait_internal.h"

int gait_isfinite(double x)
{
    const uint64_t exponent = UINT64_C(0x7ff0000000000000);
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    return (bits & exponent) != exponent;
}

/* Body table of model.md section 2: mass, inertia, COM, proximal joint in the
 * parent frame, parent, coordinate of the joint to the parent. */
static const struct {
    double mass, inertia, com[2], joint[2];
    int parent, coord;
} body_def[GAIT_NBODY] = {
    {53.5, 3.0, {0.0, 0.35}, {0.0, 0.0}, -1, GAIT_Q_LEAN},
    {8.5, 0.15, {0.0, -0.20}, {0.0, 0.0}, GAIT_BODY_TRUNK, GAIT_Q_HIP_R},
    {3.5, 0.05, {0.0, -0.20}, {0.0, -0.50}, GAIT_BODY_THIGH_R, GAIT_Q_KNEE_R},
    {1.25, 0.005, {0.02, -0.01}, {0.0, -0.50}, GAIT_BODY_SHANK_R, GAIT_Q_ANKLE_R},
    {8.5, 0.15, {0.0, -0.20}, {0.0, 0.0}, GAIT_BODY_TRUNK, GAIT_Q_HIP_L},
    {3.5, 0.05, {0.0, -0.20}, {0.0, -0.50}, GAIT_BODY_THIGH_L, GAIT_Q_KNEE_L},
    {1.25, 0.005, {0.02, -0.01}, {0.0, -0.50}, GAIT_BODY_SHANK_L, GAIT_Q_ANKLE_L},
};

/* Axis sign of each coordinate w.r.t. counter-clockwise (model.md sec. 1). */
static const double axis_def[GAIT_NQ] = {0, 0, -1, 1, -1, 1, 1, -1, 1};

/* Named points: body and position in its frame (COM points are filled from
 * the body table after the load is merged). */
static const struct {
    int body;
    double local[2];
} point_def[GAIT_PT_COM_TRUNK] = {
    {GAIT_BODY_TRUNK, {0.0, 0.0}},    {GAIT_BODY_SHANK_R, {0.0, 0.0}},
    {GAIT_BODY_FOOT_R, {0.0, 0.0}},   {GAIT_BODY_SHANK_L, {0.0, 0.0}},
    {GAIT_BODY_FOOT_L, {0.0, 0.0}},   {GAIT_BODY_TRUNK, {0.0, 0.80}},
    {GAIT_BODY_FOOT_R, {-0.04, -0.08}}, {GAIT_BODY_FOOT_R, {0.16, -0.08}},
    {GAIT_BODY_FOOT_L, {-0.04, -0.08}}, {GAIT_BODY_FOOT_L, {0.16, -0.08}},
};

/* Backpack (model.md sec. 3): point mass at (-0.10, 0.35) in the trunk frame
 * with its own inertia 0.15 M (kg m^2). */
static const double load_pos[2] = {-0.10, 0.35};
static const double load_inertia_per_kg = 0.15;

static void merge_load(gait_model *m, double load)
{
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
    if (!gait_isfinite(incline) || !gait_isfinite(load)) return 0;
    return fabs(incline) <= incline_max && load >= 0.0 && load <= load_max;
}

int gait_model_init(gait_model *m, double incline, double load)
{
    int b, p;
    if (!m || !model_args_ok(incline, load)) return GAIT_EINVAL;

    /* padding too, so that equal inputs give equal bytes (memcmp, hashing) */
    memset(m, 0, sizeof *m);
    m->body_mass_noload = 0.0;
    for (b = 0; b < GAIT_NBODY; b++) {
        m->body_parent[b] = body_def[b].parent;
        m->body_coord[b] = body_def[b].coord;
        m->body_mass[b] = body_def[b].mass;
        m->body_inertia[b] = body_def[b].inertia;
        m->body_com[b][0] = body_def[b].com[0];
        m->body_com[b][1] = body_def[b].com[1];
        m->body_joint[b][0] = body_def[b].joint[0];
        m->body_joint[b][1] = body_def[b].joint[1];
        m->body_mass_noload += body_def[b].mass;
    }
    for (p = 0; p < GAIT_NQ; p++) m->coord_axis[p] = axis_def[p];
    merge_load(m, load);

    for (p = 0; p < GAIT_NPOINT; p++) {
        if (p < GAIT_PT_COM_TRUNK) {
            m->point_body[p] = point_def[p].body;
            m->point_local[p][0] = point_def[p].local[0];
            m->point_local[p][1] = point_def[p].local[1];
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
    m->sphere_radius = 0.01;
    m->gravity = 9.81;
    m->incline = incline;
    gaitF_sincos(incline, &m->ground_t[1], &m->ground_t[0]);
    m->ground_n[0] = -m->ground_t[1];
    m->ground_n[1] = m->ground_t[0];
    m->load = load;
    m->total_mass = m->body_mass_noload + load;
    return GAIT_OK;
}
