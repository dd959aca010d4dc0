/*
 * contact.c - foot-ground contact of docs/model.md section 5: two spheres per
 * foot against the (inclined) ground line, Hunt-Crossley normal force with
 * Simbody-style friction acting at the midpoint of the overlap.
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

int gaitC_contact(const gait_model *m, const gaitK_kin *k, double force[GAIT_NSPHERE][2],
                  double point[GAIT_NSPHERE][2], double fworld[GAIT_NSPHERE][2])
{
    const double *n = m->ground_n, *t = m->ground_t, r = m->sphere_radius;
    int i, count = 0;
    for (i = 0; i < GAIT_NSPHERE; i++) {
        int pt = m->sphere_point[i], b = m->point_body[pt];
        double c[2], p[2], local[2], v[2], h, fn, ft, slip;
        gaitK_point_pos(k, b, m->point_local[pt], c);
        force[i][0] = force[i][1] = 0.0;
        fworld[i][0] = fworld[i][1] = 0.0;
        point[i][0] = c[0], point[i][1] = c[1];
        h = r - (c[0] * n[0] + c[1] * n[1]);
        if (!(h > 0.0)) continue;
        /* contact point: midpoint of the overlap; velocity of the foot there */
        p[0] = c[0] - (r - 0.5 * h) * n[0];
        p[1] = c[1] - (r - 0.5 * h) * n[1];
        local[0] = p[0] - k->org[b][0];
        local[1] = p[1] - k->org[b][1];
        v[0] = k->org_v[b][0] - k->w[b] * local[1];
        v[1] = k->org_v[b][1] + k->w[b] * local[0];
        point[i][0] = p[0], point[i][1] = p[1];
        fn = normal_force(&m->spec, h, -(v[0] * n[0] + v[1] * n[1]));
        if (!(fn > 0.0)) continue;
        slip = v[0] * t[0] + v[1] * t[1];
        ft = -friction_mu(&m->spec, slip) * fn * (slip > 0.0 ? 1.0 : slip < 0.0 ? -1.0 : 0.0);
        force[i][0] = ft;
        force[i][1] = fn;
        fworld[i][0] = fn * n[0] + ft * t[0];
        fworld[i][1] = fn * n[1] + ft * t[1];
        count++;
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
