/* test_contact.c - foot-ground contact (src/contact.c) against docs/model.md
 * section 5: the spec's test values of the Hunt-Crossley normal force and the
 * friction coefficient; no pulling force; friction continuous through zero
 * slip; and gait_contact on posed models, level and inclined, where a sphere
 * penetrates the ground by a known depth: force k h^1.5 (1 + 1.5 c hdot)
 * along n, friction -mu F_n sign(s) along t from the velocity of the foot's
 * material point at the midpoint of the overlap, no force at all from a
 * sphere that does not touch or separates fast. The expected values are
 * written here from the spec; sphere centres come from gait_point (tested
 * in test_dynamics.c) and the radius r from the model (m->sphere_radius,
 * checked against model.md's 0.03 m), so the laws are tested as laws; the
 * posed tests run on model.md version 2's foot (the default) and again on
 * version 1's (r = 0.01 m at (-0.04, -0.08), (0.16, -0.08): docs/models/v1.txt),
 * a model whose contact differs in r and the sphere centres alone. */
#include <math.h>
#include <string.h>
#include "../gait.h"
#include "harness.h"

/* model.md sec. 5 */
#define HC_K 9.4281e5 /* N m^-1.5 */
#define HC_C 2.0      /* s/m */
#define RADIUS 0.03   /* m, version 2 (sec. 2); version 1: 0.01 */

static double spec_normal(double h, double hdot)
{
    double f = HC_K * pow(h, 1.5) * (1.0 + 1.5 * HC_C * hdot);
    return h > 0.0 && f > 0.0 ? f : 0.0;
}

static double spec_mu(double s)
{
    double a = fabs(s);
    return 0.8 * fmin(a / 0.1, 1.0) + 0.5 * a;
}

static double sgn(double x)
{
    return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0;
}

/* ----------------------------------------------------- the force laws */

static void test_normal_law(void)
{
    double h;
    /* the spec's test values */
    CHECK_NEAR(gait_contact_normal(0.005, 0.0), 333.33, 0.01);
    CHECK_NEAR(gait_contact_normal(0.005, 0.1), 433.33, 0.01);
    CHECK_REL(gait_contact_normal(0.005, 0.0), HC_K * 0.005 * sqrt(0.005), 1e-14, 0.0);
    CHECK_REL(gait_contact_normal(0.00271, 0.0437), spec_normal(0.00271, 0.0437), 1e-14, 0.0);
    /* h^1.5, not h or h^2 */
    CHECK_REL(gait_contact_normal(2 * 0.00173, 0.0) / gait_contact_normal(0.00173, 0.0),
              2.0 * sqrt(2.0), 1e-14, 0.0);
    /* no force out of contact */
    CHECK(gait_contact_normal(0.0, 0.0) == 0.0);
    CHECK(gait_contact_normal(0.0, 0.37) == 0.0);
    CHECK(gait_contact_normal(-0.0013, 0.0) == 0.0);
    CHECK(gait_contact_normal(-0.0013, 0.71) == 0.0);
    /* separating: damping reduces the force, and never makes it pull */
    CHECK_REL(gait_contact_normal(0.0037, -0.2), HC_K * pow(0.0037, 1.5) * 0.4, 1e-13, 0.0);
    CHECK(gait_contact_normal(0.0037, -0.5) == 0.0);
    CHECK(gait_contact_normal(0.0037, -1.0 / 3.0 - 1e-9) == 0.0);
    CHECK(gait_contact_normal(0.0081, -7.3) == 0.0);
    for (h = -0.002; h < 0.01; h += 0.000137) {
        double hd;
        for (hd = -1.3; hd < 1.3; hd += 0.0719) CHECK(gait_contact_normal(h, hd) >= 0.0);
    }
}

static void test_friction_law(void)
{
    static const double s_list[] = {0.0037, 0.0371, 0.0999, 0.1001, 0.2173, 0.7, 2.9};
    const double fn = 433.33;
    size_t i;
    /* the spec's test values */
    CHECK_NEAR(gait_contact_mu(0.05), 0.425, 1e-14);
    CHECK_NEAR(gait_contact_mu(0.0), 0.0, 0.0);
    CHECK_NEAR(gait_contact_mu(0.1), 0.85, 1e-14);
    CHECK_NEAR(gait_contact_mu(0.3), 0.95, 1e-14);
    CHECK_NEAR(gait_contact_mu(1.7), 0.8 + 0.85, 1e-14);
    for (i = 0; i < sizeof s_list / sizeof s_list[0]; i++) {
        double s = s_list[i];
        CHECK_NEAR(gait_contact_mu(s), spec_mu(s), 1e-14);
        CHECK(gait_contact_mu(-s) == gait_contact_mu(s));
    }
    /* continuity: the friction force -mu F sign(s) goes to 0 from both sides
     * (mu ~ 8.5 s near 0), and is continuous at the transition speed */
    CHECK(gait_contact_mu(1e-9) * fn <= 8.5e-9 * fn);
    CHECK(gait_contact_mu(-1e-9) * fn <= 8.5e-9 * fn);
    CHECK_NEAR(gait_contact_mu(1e-7) / 1e-7, 8.5, 1e-6);
    CHECK_NEAR(gait_contact_mu(0.1 + 1e-9), gait_contact_mu(0.1 - 1e-9), 1e-8);
    /* never decreasing in |s| */
    {
        double s, prev = 0.0;
        int mono = 1;
        for (s = 0.0; s < 3.0; s += 0.00731) {
            double mu = gait_contact_mu(s);
            if (mu < prev) mono = 0;
            prev = mu;
        }
        CHECK(mono);
    }
}

/* ---------------------------------------------------- posed models */

/* Clearance of a sphere: c . n - r (negative = penetration). */
static double clearance(const gait_model *m, const double *q, int sphere)
{
    double c[2];
    gait_point(m, q, NULL, m->sphere_point[sphere], c, NULL);
    return c[0] * m->ground_n[0] + c[1] * m->ground_n[1] - m->sphere_radius;
}

/* Puts the hip at x and at the height where sphere `sphere` penetrates the
 * ground by h (its centre on the line c . n = r - h). */
static void place(const gait_model *m, double *q, double x, int sphere, double h)
{
    double c0[2];
    const double *n = m->ground_n;
    q[GAIT_Q_X] = 0.0, q[GAIT_Q_Y] = 0.0;
    gait_point(m, q, NULL, m->sphere_point[sphere], c0, NULL);
    q[GAIT_Q_X] = x;
    q[GAIT_Q_Y] = (m->sphere_radius - h - (c0[0] + x) * n[0]) / n[1] - c0[1];
}

/* Expected contact of sphere 0 (heel_r) from the spec: the foot's material
 * velocity at p = c - (r - h/2) n is v_c + w x (p - c). */
static void expected_heel(const gait_model *m, const double *q, const double *qd, double h,
                          double f[2], double p[2])
{
    const double *n = m->ground_n, *t = m->ground_t;
    double c[2], vc[2], v[2], d = m->sphere_radius - 0.5 * h, fn, s;
    double w = -qd[GAIT_Q_LEAN] + qd[GAIT_Q_HIP_R] - qd[GAIT_Q_KNEE_R] + qd[GAIT_Q_ANKLE_R];
    gait_point(m, q, qd, GAIT_PT_HEEL_R, c, vc);
    p[0] = c[0] - d * n[0];
    p[1] = c[1] - d * n[1];
    v[0] = vc[0] - w * (p[1] - c[1]);
    v[1] = vc[1] + w * (p[0] - c[0]);
    fn = spec_normal(h, -(v[0] * n[0] + v[1] * n[1]));
    s = v[0] * t[0] + v[1] * t[1];
    f[0] = fn > 0.0 ? -spec_mu(s) * fn * sgn(s) : 0.0;
    f[1] = fn;
}

/* gait_contact against the expectation: sphere 0 touching, the others free. */
static void check_heel_only(const gait_model *m, const double *q, const double *qd, double h,
                            int touching)
{
    double f[GAIT_NSPHERE][2], p[GAIT_NSPHERE][2], fe[2], pe[2], f2[GAIT_NSPHERE][2];
    int n, i;
    expected_heel(m, q, qd, h, fe, pe);
    n = gait_contact(m, q, qd, f, p);
    CHECK(n == touching);
    CHECK_REL(f[0][1], fe[1], 1e-9, 1e-9);
    CHECK_REL(f[0][0], fe[0], 1e-9, 1e-9);
    if (touching) {
        CHECK_NEAR(p[0][0], pe[0], 1e-14);
        CHECK_NEAR(p[0][1], pe[1], 1e-14);
    }
    for (i = 1; i < GAIT_NSPHERE; i++) CHECK(f[i][0] == 0.0 && f[i][1] == 0.0);
    /* point may be NULL */
    CHECK(gait_contact(m, q, qd, f2, NULL) == n);
    CHECK(memcmp(f, f2, sizeof f) == 0);
}

/* Heel of the right foot touches (ankle dorsiflexed so the ball is up), left
 * leg folded up; depth 3.7 mm. */
static void heel_pose(const gait_model *m, double *q, double x, double h)
{
    int i;
    for (i = 0; i < GAIT_NQ; i++) q[i] = 0.0;
    q[GAIT_Q_ANKLE_R] = 0.4517 + m->incline;
    q[GAIT_Q_HIP_L] = 0.5113;
    q[GAIT_Q_KNEE_L] = 1.1071;
    place(m, q, x, 0, h);
}

/* Model version 1's foot (model.md's opening note; docs/models/v1.txt): the
 * default with r = 0.01 m, heel (-0.04, -0.08), ball (0.16, -0.08). */
static void spec_v1(gait_spec *sp)
{
    gait_spec_default(sp);
    sp->sphere_radius = 0.01;
    sp->heel[0] = -0.04, sp->heel[1] = -0.08;
    sp->ball[0] = 0.16, sp->ball[1] = -0.08;
}

static void test_level(const gait_spec *sp)
{
    const double h = 0.0037, fn0 = HC_K * 0.0037 * sqrt(0.0037);
    gait_model m;
    double q[GAIT_NQ], qd[GAIT_NQ] = {0}, f[GAIT_NSPHERE][2], p[GAIT_NSPHERE][2], c[2], r, stand;
    int i;
    CHECK(gait_model_init_spec(&m, sp, 0.0, 0.0) == GAIT_OK);
    r = m.sphere_radius;
    CHECK(r == sp->sphere_radius);
    heel_pose(&m, q, 0.4371, h);
    CHECK_NEAR(clearance(&m, q, 0), -h, 1e-15);
    for (i = 1; i < GAIT_NSPHERE; i++) CHECK(clearance(&m, q, i) > 0.005);

    /* at rest: k h^1.5 straight up at the midpoint of the overlap */
    CHECK(gait_contact(&m, q, qd, f, p) == 1);
    CHECK_REL(f[0][1], fn0, 1e-10, 0.0);
    CHECK(f[0][0] == 0.0);
    gait_point(&m, q, NULL, GAIT_PT_HEEL_R, c, NULL);
    CHECK_NEAR(p[0][0], c[0], 1e-15);
    CHECK_NEAR(p[0][1], c[1] - (r - 0.5 * h), 1e-15);
    /* on level ground the centre is at y = r - h, so p_y = (r - h) - (r - h/2)
     * = -h/2 = -0.00185 m whatever the radius */
    CHECK_NEAR(p[0][1], -0.00185, 1e-14);
    for (i = 1; i < GAIT_NSPHERE; i++) CHECK(f[i][0] == 0.0 && f[i][1] == 0.0);

    /* sliding forward: friction backward, mu(0.0437) = 0.8 * 0.437 + 0.5 * 0.0437 */
    qd[GAIT_Q_X] = 0.0437;
    CHECK(gait_contact(&m, q, qd, f, p) == 1);
    CHECK_REL(f[0][1], fn0, 1e-10, 0.0);
    CHECK_REL(f[0][0], -(0.3496 + 0.02185) * fn0, 1e-10, 0.0);
    check_heel_only(&m, q, qd, h, 1);
    /* sliding backward: friction forward */
    qd[GAIT_Q_X] = -0.0613;
    CHECK(gait_contact(&m, q, qd, f, p) == 1);
    CHECK(f[0][0] > 0.0);
    CHECK_REL(f[0][0], spec_mu(0.0613) * fn0, 1e-10, 0.0);
    /* sinking: damping adds 1.5 c hdot */
    qd[GAIT_Q_X] = 0.0, qd[GAIT_Q_Y] = -0.0271;
    CHECK(gait_contact(&m, q, qd, f, p) == 1);
    CHECK_REL(f[0][1], fn0 * (1.0 + 3.0 * 0.0271), 1e-10, 0.0);
    CHECK(f[0][0] == 0.0);
    /* rolling about the ankle: the slip and the normal rate are those of the
     * material point at p, not of the sphere centre */
    qd[GAIT_Q_Y] = 0.0, qd[GAIT_Q_ANKLE_R] = 3.17;
    check_heel_only(&m, q, qd, h, 1);
    {
        double fe[2], pe[2], vc[2];
        expected_heel(&m, q, qd, h, fe, pe);
        gait_point(&m, q, qd, GAIT_PT_HEEL_R, c, vc);
        /* the centre's slip differs by w (r - h/2): 3.17 (0.03 - 0.00185) =
         * 0.0892 m/s for version 2's foot, 3.17 (0.01 - 0.00185) = 0.0258
         * m/s for version 1's */
        CHECK(fabs(fabs(fe[0]) - spec_mu(vc[0]) * fe[1]) > 0.01 * fe[1]);
    }
    /* separating fast, still sliding: no force at all, no friction either */
    qd[GAIT_Q_ANKLE_R] = 0.0, qd[GAIT_Q_Y] = 0.4127, qd[GAIT_Q_X] = 0.2;
    CHECK(gait_contact(&m, q, qd, f, p) == 0);
    for (i = 0; i < GAIT_NSPHERE; i++) CHECK(f[i][0] == 0.0 && f[i][1] == 0.0);
    /* separating slowly: reduced normal force, friction with it */
    qd[GAIT_Q_Y] = 0.1139;
    check_heel_only(&m, q, qd, h, 1);

    /* all four spheres: standing with the feet flat, 2.9 mm deep. With the
     * spheres just touching the hip is at r - heel_y + 0.5 + 0.5 (sec. 2):
     * 0.03 + 0.06 + 1.0 = 1.09 m in version 2, 0.01 + 0.08 + 1.0 = 1.09 m in
     * version 1 (the sole 0.09 m below the ankle in both) */
    CHECK(sp->heel[1] == sp->ball[1]); /* a flat sole */
    stand = r - sp->heel[1] + 0.5 + 0.5;
    CHECK_NEAR(stand, 1.09, 1e-15);
    for (i = 0; i < GAIT_NQ; i++) q[i] = 0.0, qd[i] = 0.0;
    q[GAIT_Q_X] = -0.283, q[GAIT_Q_Y] = stand - 0.0029;
    CHECK(gait_contact(&m, q, qd, f, p) == 4);
    for (i = 0; i < GAIT_NSPHERE; i++) {
        CHECK_REL(f[i][1], HC_K * pow(0.0029, 1.5), 1e-9, 0.0);
        CHECK(f[i][0] == 0.0);
    }
    /* just out of contact */
    q[GAIT_Q_Y] = stand + 1e-9;
    CHECK(gait_contact(&m, q, qd, f, p) == 0);
}

/* Random rates of every coordinate, several depths: the contact of the
 * heel against the spec's formulas. */
static void test_level_random(void)
{
    unsigned long long s = 0x5eedc0ffeeULL;
    gait_model m;
    int it, j;
    CHECK(gait_model_init(&m, 0.0, 8.3) == GAIT_OK);
    for (it = 0; it < 50; it++) {
        double q[GAIT_NQ], qd[GAIT_NQ], h;
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        h = 0.0005 + 0.007 * (double)(s >> 11) / 9007199254740992.0;
        heel_pose(&m, q, 0.1 * it, h);
        for (j = 0; j < GAIT_NQ; j++) {
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            qd[j] = 0.6 * ((double)(s >> 11) / 9007199254740992.0 - 0.5);
        }
        {
            double fe[2], pe[2];
            expected_heel(&m, q, qd, h, fe, pe);
            check_heel_only(&m, q, qd, h, fe[1] > 0.0);
        }
    }
}

/* On a slope the normal is n = (-sin a, cos a) and friction acts along
 * t = (cos a, sin a); the pose is built so the heel penetrates the inclined
 * line by 3.1 mm. */
static void test_incline(const gait_spec *sp)
{
    static const double slopes[2] = {0.2618, -0.2618};
    const double h = 0.0031, fn0 = HC_K * 0.0031 * sqrt(0.0031), r = sp->sphere_radius;
    int is, i;
    for (is = 0; is < 2; is++) {
        gait_model m;
        double q[GAIT_NQ], qd[GAIT_NQ] = {0}, f[GAIT_NSPHERE][2], p[GAIT_NSPHERE][2], c[2];
        double a = slopes[is], n[2], t[2], v[2];
        CHECK(gait_model_init_spec(&m, sp, a, 0.0) == GAIT_OK);
        CHECK(m.sphere_radius == r);
        n[0] = -sin(a), n[1] = cos(a), t[0] = cos(a), t[1] = sin(a);
        heel_pose(&m, q, 0.8131, h);
        gait_point(&m, q, NULL, GAIT_PT_HEEL_R, c, NULL);
        CHECK_NEAR(r - (c[0] * n[0] + c[1] * n[1]), h, 1e-15);
        for (i = 1; i < GAIT_NSPHERE; i++) CHECK(clearance(&m, q, i) > 0.005);

        /* at rest */
        CHECK(gait_contact(&m, q, qd, f, p) == 1);
        CHECK_REL(f[0][1], fn0, 1e-10, 0.0);
        CHECK(fabs(f[0][0]) <= 1e-12 * fn0);
        CHECK_NEAR(p[0][0], c[0] - (r - 0.5 * h) * n[0], 1e-15);
        CHECK_NEAR(p[0][1], c[1] - (r - 0.5 * h) * n[1], 1e-15);
        for (i = 1; i < GAIT_NSPHERE; i++) CHECK(f[i][0] == 0.0 && f[i][1] == 0.0);

        /* translating at v = 0.0529 t - 0.0187 n: slip 0.0529, hdot 0.0187 */
        v[0] = 0.0529 * t[0] - 0.0187 * n[0];
        v[1] = 0.0529 * t[1] - 0.0187 * n[1];
        qd[GAIT_Q_X] = v[0], qd[GAIT_Q_Y] = v[1];
        CHECK(gait_contact(&m, q, qd, f, p) == 1);
        CHECK_REL(f[0][1], fn0 * (1.0 + 3.0 * 0.0187), 1e-9, 0.0);
        CHECK_REL(f[0][0], -spec_mu(0.0529) * fn0 * (1.0 + 3.0 * 0.0187), 1e-9, 0.0);
        check_heel_only(&m, q, qd, h, 1);
        /* downhill slip: friction uphill */
        qd[GAIT_Q_X] = -0.0733 * t[0], qd[GAIT_Q_Y] = -0.0733 * t[1];
        CHECK(gait_contact(&m, q, qd, f, p) == 1);
        CHECK_REL(f[0][1], fn0, 1e-9, 0.0);
        CHECK_REL(f[0][0], spec_mu(0.0733) * fn0, 1e-9, 0.0);
        /* moving horizontally at 0.05 m/s is not pure slip on the slope:
         * part of it is along n */
        qd[GAIT_Q_X] = 0.05, qd[GAIT_Q_Y] = 0.0;
        CHECK(gait_contact(&m, q, qd, f, p) == 1);
        CHECK_REL(f[0][1], fn0 * (1.0 - 3.0 * 0.05 * n[0]), 1e-9, 0.0);
        CHECK_REL(f[0][0], -spec_mu(0.05 * t[0]) * f[0][1], 1e-9, 0.0);
        /* separating fast along n while sliding: nothing */
        qd[GAIT_Q_X] = 0.05 * t[0] + 0.4 * n[0];
        qd[GAIT_Q_Y] = 0.05 * t[1] + 0.4 * n[1];
        CHECK(gait_contact(&m, q, qd, f, p) == 0);
        for (i = 0; i < GAIT_NSPHERE; i++) CHECK(f[i][0] == 0.0 && f[i][1] == 0.0);
        /* lifted 0.1 mm clear of the slope: nothing */
        for (i = 0; i < GAIT_NQ; i++) qd[i] = 0.0;
        place(&m, q, 0.8131, 0, -0.0001);
        CHECK(gait_contact(&m, q, qd, f, p) == 0);
        CHECK(f[0][0] == 0.0 && f[0][1] == 0.0);
    }
}

void test_contact(void)
{
    gait_spec v2, v1;
    gait_model m;
    test_normal_law();
    test_friction_law();
    /* the default is model.md version 2's foot (sec. 2) */
    gait_spec_default(&v2);
    CHECK(v2.sphere_radius == RADIUS);
    CHECK(v2.heel[0] == -0.034 && v2.heel[1] == -0.06 && v2.ball[0] == 0.136 && v2.ball[1] == -0.06);
    CHECK(gait_model_init(&m, 0.0, 0.0) == GAIT_OK && m.sphere_radius == RADIUS);
    spec_v1(&v1);
    test_level(&v2);
    test_level(&v1);
    test_level_random();
    test_incline(&v2);
    test_incline(&v1);
}
