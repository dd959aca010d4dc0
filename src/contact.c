/*
 * contact.c - foot-ground contact of docs/model.md section 5: two spheres per
 * foot against the (inclined) ground line, or against the nearest piece of a
 * terrain's profile (terrain.c, docs/terrain.md), Hunt-Crossley normal force
 * with Simbody-style friction acting at the midpoint of the overlap.
 *
 * References: Hunt & Crossley 1975, J. Appl. Mech. 42:440-445; Sherman, Seth &
 * Delp 2011, Procedia IUTAM 2:241-261 (Simbody's HuntCrossleyForce and its
 * friction model). Units: m, m/s, N.
 */
#include <math.h>
#include "gait_internal.h"

/* The contact law with the constants of sp (stiffness N m^-1.5, dissipation
 * s/m, friction). */
static double normal_force(const gait_spec *sp, double h, double hdot)
{
    double f;
    if (!(h > 0.0)) return 0.0;
    f = sp->contact_k * h * sqrt(h) * (1.0 + 1.5 * sp->contact_c * hdot);
    return f > 0.0 ? f : 0.0;
}

static double friction_mu(const gait_spec *sp, double slip)
{
    double s = fabs(slip), x = s / sp->v_transition;
    double xm = isless(x, 1.0) ? x : 1.0; /* fmin(x, 1.0) (1 for NaN), without the libm call */
    return xm * (sp->mu_dynamic + 2.0 * (sp->mu_static - sp->mu_dynamic) / (1.0 + x * x)) +
           sp->mu_viscous * s;
}

double gait_contact_normal(double h, double hdot) { return normal_force(gaitS_default(), h, hdot); }

double gait_contact_mu(double slip) { return friction_mu(gaitS_default(), slip); }

/* The contact law of one sphere (model.md sec. 5) with centre c on body b,
 * penetration h > 0 against a ground line of unit normal n and tangent t:
 * its force {along t, along n} into force, the contact point and the world
 * force; 1 if it pushes. */
static int sphere_force(const gait_model *m, const gaitK_kin *k, int b, const double c[2], double h,
                        const double *n, const double *t, double force[2], double point[2],
                        double fworld[2])
{
    double p[2], local[2], v[2], fn, ft, slip, r = m->sphere_radius;
    /* contact point: midpoint of the overlap; velocity of the foot there */
    p[0] = c[0] - (r - 0.5 * h) * n[0];
    p[1] = c[1] - (r - 0.5 * h) * n[1];
    local[0] = p[0] - k->org[b][0];
    local[1] = p[1] - k->org[b][1];
    v[0] = k->org_v[b][0] - k->w[b] * local[1];
    v[1] = k->org_v[b][1] + k->w[b] * local[0];
    point[0] = p[0], point[1] = p[1];
    fn = normal_force(&m->spec, h, -(v[0] * n[0] + v[1] * n[1]));
    if (!(fn > 0.0)) return 0;
    slip = v[0] * t[0] + v[1] * t[1];
    ft = -friction_mu(&m->spec, slip) * fn * (slip > 0.0 ? 1.0 : slip < 0.0 ? -1.0 : 0.0);
    force[0] = ft;
    force[1] = fn;
    fworld[0] = fn * n[0] + ft * t[0];
    fworld[1] = fn * n[1] + ft * t[1];
    return 1;
}

/* The plane through the origin along the incline. */
static int contact_plane(const gait_model *m, const gaitK_kin *k, double force[GAIT_NSPHERE][2],
                         double point[GAIT_NSPHERE][2], double fworld[GAIT_NSPHERE][2])
{
    const double *n = m->ground_n, *t = m->ground_t, r = m->sphere_radius;
    int i, count = 0;
    for (i = 0; i < GAIT_NSPHERE; i++) {
        int pt = m->sphere_point[i], b = m->point_body[pt];
        double c[2], h;
        gaitK_point_pos(k, b, m->point_local[pt], c);
        force[i][0] = force[i][1] = 0.0;
        fworld[i][0] = fworld[i][1] = 0.0;
        point[i][0] = c[0], point[i][1] = c[1];
        h = r - (c[0] * n[0] + c[1] * n[1]);
        if (!(h > 0.0)) continue;
        count += sphere_force(m, k, b, c, h, n, t, force[i], point[i], fworld[i]);
    }
    return count;
}

int gaitC_contact(const gait_model *m, const gaitK_kin *k, double force[GAIT_NSPHERE][2],
                  double point[GAIT_NSPHERE][2], double fworld[GAIT_NSPHERE][2])
{
    return contact_plane(m, k, force, point, fworld);
}

/* A terrain (docs/terrain.md): each sphere against the nearest point of the
 * profile, in the frame of the piece it lies on (the incline's own t and n,
 * exactly, on a flat piece, so that flat ground at height 0 gives the
 * plane's bits). fground: the force in the incline's axes (along t, n). */
int gaitC_contact_terrain(const gait_model *m, const gait_terrain *tr, const gaitK_kin *k,
                          double force[GAIT_NSPHERE][2], double point[GAIT_NSPHERE][2],
                          double fworld[GAIT_NSPHERE][2], double fground[GAIT_NSPHERE][2],
                          double normal[GAIT_NSPHERE][2])
{
    const double *n = m->ground_n, *t = m->ground_t, r = m->sphere_radius;
    int i, count = 0;
    if (!tr || tr->kind == GAIT_TERRAIN_FLAT) {
        count = contact_plane(m, k, force, point, fworld);
        for (i = 0; i < GAIT_NSPHERE; i++) {
            fground[i][0] = force[i][0], fground[i][1] = force[i][1];
            if (normal) normal[i][0] = n[0], normal[i][1] = n[1];
        }
        return count;
    }
    for (i = 0; i < GAIT_NSPHERE; i++) {
        int pt = m->sphere_point[i], b = m->point_body[pt], flat;
        double c[2], u, w, d, nl[2], N[2], T[2], h;
        const double *pn = n, *pt_ = t;
        gaitK_point_pos(k, b, m->point_local[pt], c);
        force[i][0] = force[i][1] = 0.0;
        fworld[i][0] = fworld[i][1] = 0.0;
        fground[i][0] = fground[i][1] = 0.0;
        point[i][0] = c[0], point[i][1] = c[1];
        if (normal) normal[i][0] = n[0], normal[i][1] = n[1];
        u = c[0] * t[0] + c[1] * t[1];
        w = c[0] * n[0] + c[1] * n[1];
        if (!gaitF_isfinite(u) || !gaitF_isfinite(w)) continue;
        flat = gaitT_nearest(tr, u, w, r, &d, nl);
        h = r - d;
        if (!(h > 0.0)) continue;
        if (!flat) { /* the piece's normal and tangent in world axes */
            N[0] = nl[0] * t[0] + nl[1] * n[0];
            N[1] = nl[0] * t[1] + nl[1] * n[1];
            T[0] = nl[1] * t[0] - nl[0] * n[0];
            T[1] = nl[1] * t[1] - nl[0] * n[1];
            pn = N, pt_ = T;
        }
        if (normal) normal[i][0] = pn[0], normal[i][1] = pn[1];
        if (!sphere_force(m, k, b, c, h, pn, pt_, force[i], point[i], fworld[i])) continue;
        count++;
        if (flat) {
            fground[i][0] = force[i][0], fground[i][1] = force[i][1];
        } else {
            fground[i][0] = fworld[i][0] * t[0] + fworld[i][1] * t[1];
            fground[i][1] = fworld[i][0] * n[0] + fworld[i][1] * n[1];
        }
    }
    return count;
}

int gait_contact(const gait_model *m, const double *q, const double *qd,
                 double force[GAIT_NSPHERE][2], double point[GAIT_NSPHERE][2])
{
    gaitK_kin k;
    double pt[GAIT_NSPHERE][2], fw[GAIT_NSPHERE][2];
    gaitK_kinematics(m, q, qd, &k);
    return gaitC_contact(m, &k, force, point ? point : pt, fw);
}

int gait_contact_terrain(const gait_model *m, const gait_terrain *terrain, const double *q,
                         const double *qd, double force[GAIT_NSPHERE][2],
                         double point[GAIT_NSPHERE][2], double normal[GAIT_NSPHERE][2])
{
    gaitK_kin k;
    double pt[GAIT_NSPHERE][2], fw[GAIT_NSPHERE][2], fg[GAIT_NSPHERE][2], nr[GAIT_NSPHERE][2];
    double zero[GAIT_NQ] = {0};
    gaitK_kinematics(m, q, qd ? qd : zero, &k);
    /* a caller's terrain is checked (the sim's is, by gait_env_check): an
     * invalid one meets the plane rather than reading outside its table */
    if (terrain && gait_terrain_invalid(terrain, NULL, NULL)) terrain = NULL;
    return gaitC_contact_terrain(m, terrain, &k, force, point ? point : pt, fw, fg,
                                 normal ? normal : nr);
}
