/*
 * gait_osim.h - the OpenSim round trip (issue 34): the ground reaction
 * forces of a recording as an OpenSim .mot with its ExternalLoads .xml, and
 * an OpenSim 4 model (.osim) of the walker built from the model in use
 * (gait_spec). Used by examples/gait.c (`gait simulate --grf, --external-loads,
 * --osim`); tests/test_opensim.py reads the files back independently and
 * recomputes the joint moments by inverse dynamics. docs/opensim.md says
 * what carries over to OpenSim and what does not.
 *
 * Axes. The planar model's world x (forward) and y (up) are OpenSim's x and
 * y; OpenSim's z is lateral, + to the right (gait2392's convention). Every
 * rotation is about +z, counter-clockwise when seen with x right and y up,
 * so the .mot coordinates of gait_export.h (pelvis_tilt = -lean, knee_angle
 * = -knee flexion) are the generalized coordinates of this model.
 *
 * Tool-side code: header-only, every function static, writes to FILE
 * streams; it needs gait_export.h (the samples) first.
 */
#ifndef GAIT_OSIM_H
#define GAIT_OSIM_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gait.h"
#include "gait_export.h"

/* m, lateral offset of each hip joint (and so of each leg) from the trunk's
 * plane, right leg +z: gait2392's 0.0835. The planar model has both hips at
 * one point; the offset only separates the legs in OpenSim's 3D view and
 * moves no sagittal moment (every force lies in a plane z = const and every
 * joint axis is along z). */
#define GX_OSIM_HIP_Z 0.0835

/* Body names: the trunk (head, arms, trunk and pelvis in one body) is the
 * model's root, named pelvis as in OpenSim's gait models, so that the
 * coordinates pelvis_tilt/tx/ty of the .mot are its joint's. */
static const char *const gx_osim_body[GAIT_NBODY] = {"pelvis", "femur_r", "tibia_r", "calcn_r",
                                                     "femur_l", "tibia_l", "calcn_l"};
static const char *const gx_osim_jname[GAIT_NBODY] = {"ground_pelvis", "hip_r", "knee_r", "ankle_r",
                                                      "hip_l", "knee_l", "ankle_l"};
/* parent of each body (the trunk's is ground, -1) */
static const int gx_osim_parent[GAIT_NBODY] = {-1, 0, 1, 2, 0, 4, 5};

/* ============================================================ GRF .mot */

/* The column labels per foot (OpenSim 4's ExternalForce identifiers:
 * force_identifier ground_force_S_v, point_identifier ground_force_S_p,
 * torque_identifier ground_torque_S_, each followed by x, y, z). */
#define GX_GRF_NCOL (1 + 2 * 9)

/* The lateral (z) position of foot L's centre of pressure. */
static double gx_osim_side_z(int L) { return L ? -GX_OSIM_HIP_Z : GX_OSIM_HIP_Z; }

/* .mot of the ground reaction forces: per foot (right, then left) the force
 * on the foot in ground axes (N), its point of application (the centre of
 * pressure, m, in ground; the ball sphere's centre while the foot is in the
 * air, where the force is 0) and the free moment about that point (N m).
 * Returns 0, or -1 on a write error. */
static int gx_write_grf(FILE *f, const gx_track *tr, const char *name)
{
    static const char *const ax = "xyz";
    long k;
    int L, a;
    gx_osim_header(f, name, tr->n, GX_GRF_NCOL, 0);
    fprintf(f, "time");
    for (L = 0; L < 2; L++) {
        for (a = 0; a < 3; a++) fprintf(f, "\tground_force_%s_v%c", gx_side[L], ax[a]);
        for (a = 0; a < 3; a++) fprintf(f, "\tground_force_%s_p%c", gx_side[L], ax[a]);
        for (a = 0; a < 3; a++) fprintf(f, "\tground_torque_%s_%c", gx_side[L], ax[a]);
    }
    fputc('\n', f);
    for (k = 0; k < tr->n; k++) {
        const gx_sample *s = &tr->s[k];
        fprintf(f, "%.8f", s->f.t);
        for (L = 0; L < 2; L++)
            fprintf(f, "\t%.10g\t%.10g\t0\t%.10g\t%.10g\t%.10g\t0\t0\t%.10g", s->grf_world[L][0],
                    s->grf_world[L][1], s->cop[L][0], s->cop[L][1], gx_osim_side_z(L),
                    s->grf_torque[L]);
        fputc('\n', f);
    }
    return ferror(f) ? -1 : 0;
}

/* The ExternalLoads file of gx_write_grf's data file datafile (as it should
 * be named in the XML: its path relative to this file's directory): one
 * ExternalForce per foot, applied to calcn_r / calcn_l, force and point
 * expressed in ground. Returns 0, or -1 on a write error. */
static int gx_write_external_loads(FILE *f, const char *datafile)
{
    int L;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
               "<!-- gait %s: the ground reaction forces of a gait simulate run (docs/opensim.md) -->\n"
               "<OpenSimDocument Version=\"40000\">\n"
               "\t<ExternalLoads name=\"gait_grf\">\n\t\t<objects>\n", gait_version());
    for (L = 0; L < 2; L++)
        fprintf(f, "\t\t\t<ExternalForce name=\"grf_%s\">\n"
                   "\t\t\t\t<applied_to_body>calcn_%s</applied_to_body>\n"
                   "\t\t\t\t<force_expressed_in_body>ground</force_expressed_in_body>\n"
                   "\t\t\t\t<point_expressed_in_body>ground</point_expressed_in_body>\n"
                   "\t\t\t\t<force_identifier>ground_force_%s_v</force_identifier>\n"
                   "\t\t\t\t<point_identifier>ground_force_%s_p</point_identifier>\n"
                   "\t\t\t\t<torque_identifier>ground_torque_%s_</torque_identifier>\n"
                   "\t\t\t\t<data_source_name>%s</data_source_name>\n"
                   "\t\t\t</ExternalForce>\n",
                gx_side[L], gx_side[L], gx_side[L], gx_side[L], gx_side[L], datafile);
    fprintf(f, "\t\t</objects>\n\t\t<groups />\n\t\t<datafile>%s</datafile>\n"
               "\t</ExternalLoads>\n</OpenSimDocument>\n", datafile);
    return ferror(f) ? -1 : 0;
}

/* ============================================================== .osim */

/* Planar pose of every body for coordinates q (the library's): the angle
 * (rad, ccw) and the world position of its origin (its proximal joint; the
 * trunk's is the hip joint centre), from the spec's geometry. */
static void gx_osim_pose(const gait_spec *sp, const double *q, double org[GAIT_NBODY][2],
                         double ang[GAIT_NBODY])
{
    int b;
    ang[0] = -q[GAIT_Q_LEAN];
    org[0][0] = q[GAIT_Q_X];
    org[0][1] = q[GAIT_Q_Y];
    for (b = 1; b < GAIT_NBODY; b++) {
        int p = gx_osim_parent[b], leg = b < 4 ? 0 : 3, j = (b - 1) % 3; /* 0 hip, 1 knee, 2 ankle */
        double qj = q[GAIT_Q_HIP_R + leg + j], c = cos(ang[p]), s = sin(ang[p]);
        ang[b] = ang[p] + (j == 1 ? -qj : qj);
        org[b][0] = org[p][0] + c * sp->body_joint[b][0] - s * sp->body_joint[b][1];
        org[b][1] = org[p][1] + s * sp->body_joint[b][0] + c * sp->body_joint[b][1];
    }
}

/* world -> body-frame position of w, and back */
static void gx_osim_to_local(const double org[2], double ang, const double w[2], double l[2])
{
    double c = cos(ang), s = sin(ang), dx = w[0] - org[0], dy = w[1] - org[1];
    l[0] = c * dx + s * dy;
    l[1] = -s * dx + c * dy;
}

static void gx_osim_to_world(const double org[2], double ang, const double l[2], double w[2])
{
    double c = cos(ang), s = sin(ang);
    w[0] = org[0] + c * l[0] - s * l[1];
    w[1] = org[1] + s * l[0] + c * l[1];
}

/* A muscle's straight-line path: two points, each fixed in a body. */
typedef struct gx_osim_path {
    int body[2];        /* proximal point's body, then the distal point's */
    double p[2][2];     /* m, the points in their bodies' frames */
    double l_ref;       /* m, the path's length with every crossed joint at
                           its phi_ref */
    double tendon_slack;/* m, l_ref - l_opt: the tendon slack length that puts
                           the fibre at l_opt at phi_ref, as in the model */
} gx_osim_path;

/* A straight line cannot hold a constant moment arm: its arm is largest
 * where the line is perpendicular to the radius and falls off as the cosine
 * of the angle from there. A constant lever is therefore centred on the
 * middle of the joint's range in level walking (interior angles, deg: hip
 * 170, 10 deg of flexion, in a stride's -10 to +30; knee 160, 20 deg of
 * flexion, in 5 to 65; ankle 90, in -20 to +15 deg), which halves the
 * largest error over a stride against centring it on phi_ref (GMAX's
 * phi_ref, 150, is at the end of the range). */
static const double gx_osim_mid_deg[3] = {170.0, 160.0, 90.0};

/* The library's coordinate value of leg joint j (0 hip, 1 knee, 2 ankle) at
 * interior angle phi (deg; model.md sec. 1). */
static double gx_osim_joint_q(int j, double phi_deg)
{
    double phi = phi_deg / GX_DEG;
    return j == 2 ? GX_PI / 2 - phi : GX_PI - phi;
}

/* The path's length (m) at coordinates q. */
static double gx_osim_path_length(const gait_spec *sp, const gx_osim_path *pa, const double *q)
{
    double org[GAIT_NBODY][2], ang[GAIT_NBODY], w[2][2];
    int i;
    gx_osim_pose(sp, q, org, ang);
    for (i = 0; i < 2; i++) gx_osim_to_world(org[pa->body[i]], ang[pa->body[i]], pa->p[i], w[i]);
    return hypot(w[1][0] - w[0][0], w[1][1] - w[0][1]);
}

/* Builds the path of MTU m (0-7) on leg L (0 right, 1 left). Each lever of
 * model.md sec. 7 becomes a point at distance r0 from its joint, placed so
 * that the line of pull is perpendicular to that radius at phi_max (a
 * variable lever) or mid-range (a constant one, gx_osim_mid_deg), on the side that gives the
 * lever's torque sign: the moment arm of the line, -dL/dq, is then r0 there
 * and falls off as cos(phi - phi_max) around it, as model.md's variable
 * lever does (a constant lever gets the same cosine fall-off around mid-range). The line runs along the thigh (levers
 * at the hip or knee) or the shank (ankle), or between the two joints of a
 * biarticular MTU. A one-joint MTU's other point lies along that segment,
 * as far from the joint as makes the path at phi_ref l_opt + l_slack long
 * (model.md's l_MTU there), so its tendon slack length is the model's; a
 * two-joint MTU's length is what its two points give, and its tendon slack
 * length is set to keep the fibre at l_opt at phi_ref. */
static void gx_osim_make_path(const gait_spec *sp, int m, int L, gx_osim_path *pa)
{
    const gait_mtu_spec *mu = &sp->mtu[m];
    const gait_lever *lv[2];
    double q[GAIT_NQ], qref[GAIT_NQ], org[GAIT_NBODY][2], ang[GAIT_NBODY], d[2], n[2], w[2][2];
    int nl = 0, i, leg = 3 * L, seg;

    for (i = 0; i < 2; i++)
        if (mu->lever[i].joint >= 0 && mu->lever[i].joint <= 2) lv[nl++] = &mu->lever[i];
    if (nl == 2 && lv[1]->joint < lv[0]->joint) {
        const gait_lever *t = lv[0];
        lv[0] = lv[1];
        lv[1] = t;
    }
    if (nl == 2 && lv[1]->joint == lv[0]->joint) nl = 1;
    /* the design pose: each crossed joint where its arm is largest */
    memset(q, 0, sizeof q);
    memset(qref, 0, sizeof qref);
    for (i = 0; i < nl; i++) {
        q[GAIT_Q_HIP_R + leg + lv[i]->joint] =
            gx_osim_joint_q(lv[i]->joint, lv[i]->variable ? lv[i]->phi_max : gx_osim_mid_deg[lv[i]->joint]);
        qref[GAIT_Q_HIP_R + leg + lv[i]->joint] = gx_osim_joint_q(lv[i]->joint, lv[i]->phi_ref);
    }
    gx_osim_pose(sp, q, org, ang);
    /* the segment the line runs along (body index), its axis d (down the
     * leg) and the normal n = d turned ccw by 90 deg (forward when upright) */
    if (nl == 2) seg = 1 + leg / 3 * 3 + lv[0]->joint; /* the child of the first joint */
    else seg = 1 + L * 3 + (lv[0]->joint == 2 ? 1 : 0);
    d[0] = sin(ang[seg]);
    d[1] = -cos(ang[seg]);
    n[0] = -d[1];
    n[1] = d[0];
    for (i = 0; i < nl; i++) {
        int j = lv[i]->joint, child = 1 + L * 3 + j, parent = j == 0 ? 0 : child - 1;
        int other = seg == child ? parent : child;
        /* the arm w.r.t. the OpenSim coordinate (ccw rotation of the child):
         * torque on increasing phi is sign r F, and increasing phi is cw for
         * the hip and ankle, ccw for the knee (model.md sec. 1) */
        double mc = (j == 1 ? 1.0 : -1.0) * lv[i]->sign, side = mc >= 0.0 ? 1.0 : -1.0;
        double jw[2] = {org[child][0], org[child][1]}, pw[2];
        pw[0] = jw[0] + side * lv[i]->r0 * n[0];
        pw[1] = jw[1] + side * lv[i]->r0 * n[1];
        /* proximal point first: the parent-side one */
        pa->body[other == parent ? 0 : 1] = other;
        w[other == parent ? 0 : 1][0] = pw[0];
        w[other == parent ? 0 : 1][1] = pw[1];
        if (nl == 1) {
            /* the far point along the segment, from the joint toward the
             * segment's other end: found by bisection on the distance */
            double dir = seg == child ? 1.0 : -1.0, lo = lv[i]->r0, hi = 3.0, target = mu->lopt + mu->lslack;
            int it, slot = other == parent ? 1 : 0;
            pa->body[slot] = seg;
            for (it = 0; it < 100; it++) {
                double t = 0.5 * (lo + hi), len;
                w[slot][0] = pw[0] + dir * t * d[0];
                w[slot][1] = pw[1] + dir * t * d[1];
                gx_osim_to_local(org[other], ang[other], pw, pa->p[1 - slot]);
                gx_osim_to_local(org[seg], ang[seg], w[slot], pa->p[slot]);
                len = gx_osim_path_length(sp, pa, qref);
                if (len > target) hi = t;
                else lo = t;
            }
        }
    }
    for (i = 0; i < 2; i++) gx_osim_to_local(org[pa->body[i]], ang[pa->body[i]], w[i], pa->p[i]);
    pa->l_ref = gx_osim_path_length(sp, pa, qref);
    pa->tendon_slack = pa->l_ref - mu->lopt;
}

/* %.17g of a 3-vector (the same bits back) */
static void gx_osim_vec(FILE *f, double x, double y, double z)
{
    fprintf(f, "%.17g %.17g %.17g", x, y, z);
}

static void gx_osim_coordinate(FILE *f, const char *name, double lo, double hi, double def)
{
    fprintf(f, "\t\t\t\t\t\t<Coordinate name=\"%s\">\n"
               "\t\t\t\t\t\t\t<default_value>%.17g</default_value>\n"
               "\t\t\t\t\t\t\t<default_speed_value>0</default_speed_value>\n"
               "\t\t\t\t\t\t\t<range>%.17g %.17g</range>\n"
               "\t\t\t\t\t\t\t<clamped>false</clamped>\n"
               "\t\t\t\t\t\t\t<locked>false</locked>\n"
               "\t\t\t\t\t\t</Coordinate>\n", name, def, lo, hi);
}

static void gx_osim_offset_frame(FILE *f, const char *name, const char *parent, double x, double y,
                                 double z)
{
    fprintf(f, "\t\t\t\t\t\t<PhysicalOffsetFrame name=\"%s\">\n"
               "\t\t\t\t\t\t\t<socket_parent>%s</socket_parent>\n"
               "\t\t\t\t\t\t\t<translation>", name, parent);
    gx_osim_vec(f, x, y, z);
    fprintf(f, "</translation>\n\t\t\t\t\t\t\t<orientation>0 0 0</orientation>\n"
               "\t\t\t\t\t\t</PhysicalOffsetFrame>\n");
}

/* The range (deg) of leg joint j's OpenSim coordinate: the joint-range stops
 * of model.md sec. 4 where the model has one (hip extension, knee
 * hyperextension, both ankle directions), else a wide anatomical bound. */
static void gx_osim_joint_range(const gait_spec *sp, int j, double *lo, double *hi)
{
    if (j == 0) {
        *lo = 180.0 - sp->range_hip_hi;
        *hi = 120.0;
    } else if (j == 1) {
        *lo = -150.0;
        *hi = sp->range_knee_hi - 180.0;
    } else {
        *lo = 90.0 - sp->range_ankle_hi;
        *hi = 90.0 - sp->range_ankle_lo;
    }
}

/* The soft limit of joint j as OpenSim coordinate limits (deg): model.md's
 * interior-angle limits mapped to the coordinate (hip_flexion = 180 - phi,
 * knee_angle = phi - 180, ankle_angle = 90 - phi); a missing limit (-1) is
 * an unreachable bound with no stiffness. */
static void gx_osim_limit(const gait_spec *sp, int j, double *lo, double *klo, double *hi,
                          double *khi)
{
    double a = sp->limit_lo[j], b = sp->limit_hi[j], k = sp->limit_k[j] / GX_DEG;
    double from_lo, from_hi; /* the coordinate values at phi = limit_lo, limit_hi */
    from_lo = j == 0 ? 180.0 - a : j == 1 ? a - 180.0 : 90.0 - a;
    from_hi = j == 0 ? 180.0 - b : j == 1 ? b - 180.0 : 90.0 - b;
    /* hip and ankle coordinates fall as phi rises, the knee's rises */
    if (j == 1) {
        *lo = a >= 0.0 ? from_lo : -360.0, *klo = a >= 0.0 ? k : 0.0;
        *hi = b >= 0.0 ? from_hi : 360.0, *khi = b >= 0.0 ? k : 0.0;
    } else {
        *lo = b >= 0.0 ? from_hi : -360.0, *klo = b >= 0.0 ? k : 0.0;
        *hi = a >= 0.0 ? from_lo : 360.0, *khi = a >= 0.0 ? k : 0.0;
    }
}

/* Simbody's Hunt-Crossley stiffness (Pa) of two equal materials that gives
 * the model's F_n = k h^1.5 for a sphere of radius R on a plane: Simbody's
 * force is (4/3) sqrt(R) E h^1.5 with E = s / 2^1.5 for two materials of
 * stiffness s (the paper's k = 9.4281e5 is s = 2e7 at R = 0.01, model.md
 * sec. 5), so s = 3 k 2^1.5 / (4 sqrt(R)). */
static double gx_osim_hc_stiffness(double k, double R)
{
    return 3.0 * k * pow(2.0, 1.5) / (4.0 * sqrt(R));
}

static void gx_osim_bodies(FILE *f, const gait_model *mdl)
{
    int b;
    fprintf(f, "\t\t<BodySet name=\"bodyset\">\n\t\t\t<objects>\n");
    for (b = 0; b < GAIT_NBODY; b++) {
        double I = mdl->body_inertia[b];
        fprintf(f, "\t\t\t\t<Body name=\"%s\">\n\t\t\t\t\t<mass>%.17g</mass>\n\t\t\t\t\t<mass_center>",
                gx_osim_body[b], mdl->body_mass[b]);
        gx_osim_vec(f, mdl->body_com[b][0], mdl->body_com[b][1], 0.0);
        /* Izz is the model's; Ixx = Iyy = Izz only make the tensor valid
         * (they act in no sagittal motion) */
        fprintf(f, "</mass_center>\n\t\t\t\t\t<inertia>%.17g %.17g %.17g 0 0 0</inertia>\n"
                   "\t\t\t\t</Body>\n", I, I, I);
    }
    fprintf(f, "\t\t\t</objects>\n\t\t\t<groups />\n\t\t</BodySet>\n");
}

static void gx_osim_joints(FILE *f, const gait_spec *sp)
{
    int b;
    fprintf(f, "\t\t<JointSet name=\"jointset\">\n\t\t\t<objects>\n");
    /* the trunk's three degrees of freedom: rotation about z, then the
     * translation of its origin (the hip joint centre) in ground */
    fprintf(f, "\t\t\t\t<PlanarJoint name=\"ground_pelvis\">\n"
               "\t\t\t\t\t<socket_parent_frame>ground_offset</socket_parent_frame>\n"
               "\t\t\t\t\t<socket_child_frame>pelvis_offset</socket_child_frame>\n"
               "\t\t\t\t\t<coordinates>\n");
    gx_osim_coordinate(f, "pelvis_tilt", -GX_PI / 2, GX_PI / 2, 0.0);
    gx_osim_coordinate(f, "pelvis_tx", -10.0, 100.0, 0.0);
    gx_osim_coordinate(f, "pelvis_ty", -1.0, 3.0, 1.09);
    fprintf(f, "\t\t\t\t\t</coordinates>\n\t\t\t\t\t<frames>\n");
    gx_osim_offset_frame(f, "ground_offset", "/ground", 0, 0, 0);
    gx_osim_offset_frame(f, "pelvis_offset", "/bodyset/pelvis", 0, 0, 0);
    fprintf(f, "\t\t\t\t\t</frames>\n\t\t\t\t</PlanarJoint>\n");
    for (b = 1; b < GAIT_NBODY; b++) {
        int p = gx_osim_parent[b], j = (b - 1) % 3, L = b < 4 ? 0 : 1;
        char cname[32], ppath[40], cpath[40], pf[40], cf[40];
        double lo, hi;
        sprintf(cname, "%s", gx_osim_coord[GAIT_Q_HIP_R + 3 * L + j]);
        sprintf(ppath, "/bodyset/%s", gx_osim_body[p]);
        sprintf(cpath, "/bodyset/%s", gx_osim_body[b]);
        sprintf(pf, "%s_offset", gx_osim_body[p]);
        sprintf(cf, "%s_offset", gx_osim_body[b]);
        gx_osim_joint_range(sp, j, &lo, &hi);
        fprintf(f, "\t\t\t\t<PinJoint name=\"%s\">\n"
                   "\t\t\t\t\t<socket_parent_frame>%s</socket_parent_frame>\n"
                   "\t\t\t\t\t<socket_child_frame>%s</socket_child_frame>\n"
                   "\t\t\t\t\t<coordinates>\n", gx_osim_jname[b], pf, cf);
        gx_osim_coordinate(f, cname, lo / GX_DEG, hi / GX_DEG, 0.0);
        fprintf(f, "\t\t\t\t\t</coordinates>\n\t\t\t\t\t<frames>\n");
        gx_osim_offset_frame(f, pf, ppath, sp->body_joint[b][0], sp->body_joint[b][1],
                             j == 0 ? gx_osim_side_z(L) : 0.0);
        gx_osim_offset_frame(f, cf, cpath, 0, 0, 0);
        fprintf(f, "\t\t\t\t\t</frames>\n\t\t\t\t</PinJoint>\n");
    }
    fprintf(f, "\t\t\t</objects>\n\t\t\t<groups />\n\t\t</JointSet>\n");
}

static void gx_osim_write_muscle(FILE *f, const gait_spec *sp, int m, int L)
{
    const gait_mtu_spec *mu = &sp->mtu[m];
    gx_osim_path pa;
    int i;
    gx_osim_make_path(sp, m, L, &pa);
    fprintf(f, "\t\t\t\t<!-- %s_%s (the model's %s): path length %.4f m with its joints at phi_ref, "
               "where model.md's l_MTU is l_opt + l_slack = %.4f m; tendon_slack_length %.4f m "
               "(the model's l_slack %.4f m) -->\n",
            gx_osim_muscle[m], gx_side[L], gx_muscle[m], pa.l_ref, mu->lopt + mu->lslack,
            pa.tendon_slack, mu->lslack);
    fprintf(f, "\t\t\t\t<Millard2012EquilibriumMuscle name=\"%s_%s\">\n"
               "\t\t\t\t\t<GeometryPath name=\"geometrypath\">\n"
               "\t\t\t\t\t\t<PathPointSet>\n\t\t\t\t\t\t\t<objects>\n",
            gx_osim_muscle[m], gx_side[L]);
    for (i = 0; i < 2; i++) {
        fprintf(f, "\t\t\t\t\t\t\t\t<PathPoint name=\"%s_%s-P%d\">\n"
                   "\t\t\t\t\t\t\t\t\t<socket_parent_frame>/bodyset/%s</socket_parent_frame>\n"
                   "\t\t\t\t\t\t\t\t\t<location>",
                gx_osim_muscle[m], gx_side[L], i + 1, gx_osim_body[pa.body[i]]);
        gx_osim_vec(f, pa.p[i][0], pa.p[i][1], pa.body[i] == 0 ? gx_osim_side_z(L) : 0.0);
        fprintf(f, "</location>\n\t\t\t\t\t\t\t\t</PathPoint>\n");
    }
    fprintf(f, "\t\t\t\t\t\t\t</objects>\n\t\t\t\t\t\t\t<groups />\n\t\t\t\t\t\t</PathPointSet>\n"
               "\t\t\t\t\t</GeometryPath>\n"
               "\t\t\t\t\t<max_isometric_force>%.17g</max_isometric_force>\n"
               "\t\t\t\t\t<optimal_fiber_length>%.17g</optimal_fiber_length>\n"
               "\t\t\t\t\t<tendon_slack_length>%.17g</tendon_slack_length>\n"
               "\t\t\t\t\t<pennation_angle_at_optimal>0</pennation_angle_at_optimal>\n"
               "\t\t\t\t\t<max_contraction_velocity>%.17g</max_contraction_velocity>\n"
               "\t\t\t\t\t<activation_time_constant>%.17g</activation_time_constant>\n"
               "\t\t\t\t\t<deactivation_time_constant>%.17g</deactivation_time_constant>\n"
               "\t\t\t\t\t<minimum_activation>0.01</minimum_activation>\n"
               /* the model's curves where Millard's have a parameter for
                * them: tendon strain 0.04 and passive strain 0.56 at F_max,
                * eccentric force 1.5 F_max, isometric slope 1 + K = 6 */
               "\t\t\t\t\t<ForceVelocityCurve name=\"%s_%s_ForceVelocityCurve\">\n"
               "\t\t\t\t\t\t<isometric_slope>6</isometric_slope>\n"
               "\t\t\t\t\t\t<max_eccentric_velocity_force_multiplier>1.5</max_eccentric_velocity_force_multiplier>\n"
               "\t\t\t\t\t</ForceVelocityCurve>\n"
               "\t\t\t\t\t<FiberForceLengthCurve name=\"%s_%s_FiberForceLengthCurve\">\n"
               "\t\t\t\t\t\t<strain_at_one_norm_force>0.56</strain_at_one_norm_force>\n"
               "\t\t\t\t\t</FiberForceLengthCurve>\n"
               "\t\t\t\t\t<TendonForceLengthCurve name=\"%s_%s_TendonForceLengthCurve\">\n"
               "\t\t\t\t\t\t<strain_at_one_norm_force>0.04</strain_at_one_norm_force>\n"
               "\t\t\t\t\t</TendonForceLengthCurve>\n"
               "\t\t\t\t</Millard2012EquilibriumMuscle>\n",
            mu->fmax, mu->lopt, pa.tendon_slack, mu->vmax, sp->tau_act, sp->tau_act, gx_osim_muscle[m],
            gx_side[L], gx_osim_muscle[m], gx_side[L], gx_osim_muscle[m], gx_side[L]);
}

static void gx_osim_forces(FILE *f, const gait_spec *sp)
{
    static const char *const sph[2] = {"heel", "toe"};
    int L, m, j, s;
    fprintf(f, "\t\t<ForceSet name=\"forceset\">\n\t\t\t<objects>\n");
    for (L = 0; L < 2; L++)
        for (m = 0; m < 8; m++) gx_osim_write_muscle(f, sp, m, L);
    /* the soft joint limits of model.md sec. 4 (N m/deg, N m s/deg) */
    for (L = 0; L < 2; L++)
        for (j = 0; j < 3; j++) {
            double lo, klo, hi, khi;
            gx_osim_limit(sp, j, &lo, &klo, &hi, &khi);
            fprintf(f, "\t\t\t\t<CoordinateLimitForce name=\"%s_limit_%s\">\n"
                       "\t\t\t\t\t<coordinate>%s</coordinate>\n"
                       "\t\t\t\t\t<upper_stiffness>%.17g</upper_stiffness>\n"
                       "\t\t\t\t\t<upper_limit>%.17g</upper_limit>\n"
                       "\t\t\t\t\t<lower_stiffness>%.17g</lower_stiffness>\n"
                       "\t\t\t\t\t<lower_limit>%.17g</lower_limit>\n"
                       "\t\t\t\t\t<damping>%.17g</damping>\n"
                       "\t\t\t\t\t<transition>0.1</transition>\n"
                       "\t\t\t\t</CoordinateLimitForce>\n",
                    j == 0 ? "hip" : j == 1 ? "knee" : "ankle", gx_side[L],
                    gx_osim_coord[GAIT_Q_HIP_R + 3 * L + j], khi, hi, klo, lo, sp->limit_c[j] / GX_DEG);
        }
    /* ground contact (model.md sec. 5): one Hunt-Crossley force per sphere */
    for (L = 0; L < 2; L++)
        for (s = 0; s < 2; s++)
            fprintf(f, "\t\t\t\t<HuntCrossleyForce name=\"contact_%s_%s\">\n"
                       "\t\t\t\t\t<HuntCrossleyForce::ContactParametersSet name=\"contact_parameters\">\n"
                       "\t\t\t\t\t\t<objects>\n\t\t\t\t\t\t\t<HuntCrossleyForce::ContactParameters>\n"
                       "\t\t\t\t\t\t\t\t<geometry>ground %s_%s</geometry>\n"
                       "\t\t\t\t\t\t\t\t<stiffness>%.17g</stiffness>\n"
                       "\t\t\t\t\t\t\t\t<dissipation>%.17g</dissipation>\n"
                       "\t\t\t\t\t\t\t\t<static_friction>%.17g</static_friction>\n"
                       "\t\t\t\t\t\t\t\t<dynamic_friction>%.17g</dynamic_friction>\n"
                       "\t\t\t\t\t\t\t\t<viscous_friction>%.17g</viscous_friction>\n"
                       "\t\t\t\t\t\t\t</HuntCrossleyForce::ContactParameters>\n"
                       "\t\t\t\t\t\t</objects>\n\t\t\t\t\t\t<groups />\n"
                       "\t\t\t\t\t</HuntCrossleyForce::ContactParametersSet>\n"
                       "\t\t\t\t\t<transition_velocity>%.17g</transition_velocity>\n"
                       "\t\t\t\t</HuntCrossleyForce>\n",
                    sph[s], gx_side[L], sph[s], gx_side[L],
                    gx_osim_hc_stiffness(sp->contact_k, sp->sphere_radius), sp->contact_c,
                    sp->mu_static, sp->mu_dynamic, sp->mu_viscous, sp->v_transition);
    fprintf(f, "\t\t\t</objects>\n\t\t\t<groups />\n\t\t</ForceSet>\n");
}

static void gx_osim_contact_geometry(FILE *f, const gait_spec *sp, double incline)
{
    static const char *const sph[2] = {"heel", "toe"};
    int L, s;
    /* the ground: OpenSim's half space is x > 0 of its frame, so its frame's
     * x points into the ground, along -n (model.md sec. 3) */
    fprintf(f, "\t\t<ContactGeometrySet name=\"contactgeometryset\">\n\t\t\t<objects>\n"
               "\t\t\t\t<ContactHalfSpace name=\"ground\">\n"
               "\t\t\t\t\t<socket_frame>/ground</socket_frame>\n"
               "\t\t\t\t\t<location>0 0 0</location>\n"
               "\t\t\t\t\t<orientation>0 0 %.17g</orientation>\n"
               "\t\t\t\t</ContactHalfSpace>\n", incline - GX_PI / 2);
    for (L = 0; L < 2; L++)
        for (s = 0; s < 2; s++) {
            const double *c = s ? sp->ball : sp->heel;
            fprintf(f, "\t\t\t\t<ContactSphere name=\"%s_%s\">\n"
                       "\t\t\t\t\t<socket_frame>/bodyset/calcn_%s</socket_frame>\n"
                       "\t\t\t\t\t<location>", sph[s], gx_side[L], gx_side[L]);
            gx_osim_vec(f, c[0], c[1], 0.0);
            fprintf(f, "</location>\n\t\t\t\t\t<orientation>0 0 0</orientation>\n"
                       "\t\t\t\t\t<radius>%.17g</radius>\n\t\t\t\t</ContactSphere>\n",
                    sp->sphere_radius);
        }
    fprintf(f, "\t\t\t</objects>\n\t\t\t<groups />\n\t\t</ContactGeometrySet>\n");
}

/* The .osim of the walker for the model spec (NULL: gait_spec_default) with
 * a backpack load (kg, merged into the trunk as the library does, model.md
 * sec. 3) on a ground of slope incline (rad; the contact half space's tilt).
 * source names what it was made from (a comment). Returns 0; -1 on a write
 * error or an invalid spec, incline or load (gait_model_init_spec). */
static int gx_write_osim(FILE *f, const gait_spec *spec, double incline, double load,
                         const char *source)
{
    gait_model *mdl = malloc(sizeof *mdl);
    const gait_spec *sp;
    if (!mdl) return -1;
    if (gait_model_init_spec(mdl, spec, incline, load) != GAIT_OK) {
        free(mdl);
        return -1;
    }
    sp = &mdl->spec;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
               "<!-- gait %s: the planar walker of docs/model.md as an OpenSim 4 model, from %s; "
               "load %.17g kg merged into the trunk (pelvis). Axes: x forward, y up, z lateral "
               "(right +). What carries over and what does not: docs/opensim.md -->\n"
               "<OpenSimDocument Version=\"40000\">\n"
               "\t<Model name=\"gait_walker\">\n"
               "\t\t<credits>gait %s (Dorn et al. 2015, PLoS ONE 10(4): e0121407; Geyer and Herr 2010)</credits>\n"
               "\t\t<length_units>meters</length_units>\n"
               "\t\t<force_units>N</force_units>\n"
               "\t\t<gravity>0 %.17g 0</gravity>\n",
            gait_version(), source, load, gait_version(), -sp->gravity);
    gx_osim_bodies(f, mdl);
    gx_osim_joints(f, sp);
    gx_osim_forces(f, sp);
    gx_osim_contact_geometry(f, sp, incline);
    fprintf(f, "\t</Model>\n</OpenSimDocument>\n");
    free(mdl);
    return ferror(f) ? -1 : 0;
}

#endif /* GAIT_OSIM_H */
