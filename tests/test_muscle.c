/* test_muscle.c - the muscle-tendon units, their geometry, the joint limits
 * and the metabolic power (src/muscle.c) against docs/model.md sections 4, 6,
 * 7 and 10: curve values at known points, force-velocity round trips, moment
 * arms as derivatives of MTU length, the anatomical sign of every muscle's
 * torque (down to the generalized forces of the full right-hand side), limit
 * torques and metabolic terms computed by hand. The geometry table below is
 * typed in again from model.md (degrees), independently of src/muscle.c. */
#include <math.h>
#include <string.h>
#include "../gait.h"
#include "../src/gait_internal.h"
#include "harness.h"
#include "model0.h"

/* model.md sec. 7, one row per (MTU, joint): variable lever?, r0, phi_max,
 * phi_ref (deg), rho, s, torque sign. */
typedef struct geo {
    int muscle, joint, variable;
    double r0, phi_max, phi_ref, rho, s, sign;
} geo;

static const geo geo_table[] = {
    {GAIT_M_SOL, GAIT_J_ANKLE, 1, 0.05, 110, 80, 0.5, -1, +1},
    {GAIT_M_TA, GAIT_J_ANKLE, 1, 0.04, 80, 110, 0.7, +1, -1},
    {GAIT_M_GAS, GAIT_J_ANKLE, 1, 0.05, 110, 80, 0.7, -1, +1},
    {GAIT_M_GAS, GAIT_J_KNEE, 1, 0.05, 140, 165, 0.7, +1, -1},
    {GAIT_M_VAS, GAIT_J_KNEE, 1, 0.06, 165, 125, 0.7, -1, +1},
    {GAIT_M_HAMS, GAIT_J_KNEE, 1, 0.05, 180, 180, 0.7, +1, -1},
    {GAIT_M_HAMS, GAIT_J_HIP, 0, 0.08, 0, 155, 0.7, -1, +1},
    {GAIT_M_GMAX, GAIT_J_HIP, 0, 0.10, 0, 150, 0.5, -1, +1},
    {GAIT_M_ILPSO, GAIT_J_HIP, 0, 0.10, 0, 180, 0.5, +1, -1},
    {GAIT_M_RF, GAIT_J_HIP, 0, 0.08, 0, 170, 0.3, +1, -1},
    {GAIT_M_RF, GAIT_J_KNEE, 1, 0.06, 165, 125, 0.5, -1, +1},
};
#define NGEO ((int)(sizeof geo_table / sizeof geo_table[0]))

/* model.md sec. 6: F_max, l_opt, v_max, l_slack, slow-twitch fraction. */
static const double mtu_table[8][5] = {
    {2000, 0.11, 12, 0.10, 0.50}, {1500, 0.11, 12, 0.13, 0.50},
    {3000, 0.10, 12, 0.31, 0.44}, {1200, 0.08, 12, 0.35, 0.45},
    {6000, 0.08, 12, 0.23, 0.50}, {1500, 0.05, 12, 0.40, 0.54},
    {4000, 0.04, 6, 0.26, 0.81},  {800, 0.06, 12, 0.24, 0.70},
};

static const geo *find_geo(int muscle, int joint)
{
    int i;
    for (i = 0; i < NGEO; i++)
        if (geo_table[i].muscle == muscle && geo_table[i].joint == joint) return &geo_table[i];
    return NULL;
}

/* Moment arm and length change of one lever from the degree table. */
static double geo_r(const geo *g, double phi)
{
    return g->variable ? g->r0 * cos(phi - g->phi_max * GAIT_DEG) : g->r0;
}

static double geo_dl(const geo *g, double phi)
{
    if (g->variable)
        return g->s * g->rho * g->r0 *
               (sin(phi - g->phi_max * GAIT_DEG) - sin((g->phi_ref - g->phi_max) * GAIT_DEG));
    return g->s * g->rho * g->r0 * (phi - g->phi_ref * GAIT_DEG);
}

/* q (coordinates) from interior angles of both legs (model.md sec. 1). */
static void q_from_phi(const double *phi, double *q)
{
    int L;
    memset(q, 0, sizeof(double) * GAIT_NQ);
    for (L = 0; L < 2; L++) {
        q[GAIT_Q_HIP_R + 3 * L] = GAIT_PI - phi[3 * L + GAIT_J_HIP];
        q[GAIT_Q_KNEE_R + 3 * L] = GAIT_PI - phi[3 * L + GAIT_J_KNEE];
        q[GAIT_Q_ANKLE_R + 3 * L] = 0.5 * GAIT_PI - phi[3 * L + GAIT_J_ANKLE];
    }
}

/* phi: both legs' interior angles, 3 per leg (hip, knee, ankle). */
static void joints_at(const double *phi, gaitM_joints *j)
{
    double q[GAIT_NQ], qd[GAIT_NQ] = {0};
    q_from_phi(phi, q);
    gaitM_joints_from_q(q, qd, j);
}

/* A posture inside every limit, left and right different (rad). */
static const double posture[2][GAIT_NJ] = {
    {2.7385, 2.6123, 1.4417}, /* hip 156.9, knee 149.7, ankle 82.6 deg */
    {3.3017, 2.9451, 1.8123}, /* hip 189.2, knee 168.7, ankle 103.8 deg */
};

static void test_curves(void)
{
    double f, v;
    int i;
    /* force-length: 1 at l_opt, 0.05 at 1 +- 0.56, 0.05^(|dl|/0.56)^3 between */
    CHECK_NEAR(gaitM_force_length(1.0), 1.0, 1e-15);
    CHECK_REL(gaitM_force_length(1.56), 0.05, 1e-12, 0);
    CHECK_REL(gaitM_force_length(0.44), 0.05, 1e-12, 0);
    CHECK_REL(gaitM_force_length(1.2385), pow(0.05, pow(0.2385 / 0.56, 3)), 1e-12, 0);
    CHECK_REL(gaitM_force_length(0.6171), pow(0.05, pow(0.3829 / 0.56, 3)), 1e-12, 0);

    /* forward force-velocity: isometric 1, f_V(-1) = 0 (v_max), N at v~ = 1 */
    CHECK_NEAR(gaitM_fv_forward(0.0), 1.0, 1e-15);
    CHECK_NEAR(gaitM_fv_forward(-1.0), 0.0, 1e-15);
    CHECK_NEAR(gaitM_fv_forward(1.0), 1.5, 1e-15);
    CHECK_REL(gaitM_fv_forward(-0.2385), 0.7615 / 2.1925, 1e-14, 0);
    /* inverse at hand-computed points of each branch */
    CHECK_NEAR(gaitM_fv_inverse(1.0), 0.0, 1e-15);
    CHECK_NEAR(gaitM_fv_inverse(0.0), -1.0, 1e-15);
    CHECK_REL(gaitM_fv_inverse(0.4), -0.2, 1e-14, 0);
    CHECK_REL(gaitM_fv_inverse(1.25), 0.25 / 9.95, 1e-14, 0);
    CHECK_NEAR(gaitM_fv_inverse(1.5), 1.0, 1e-15);
    CHECK_REL(gaitM_fv_inverse(2.385), 1.00885, 1e-14, 0);
    /* inverse and forward agree for f_V <= N, both ways, at many points */
    for (i = 0; i <= 300; i++) {
        f = 1.5 * i / 300.0;
        CHECK_NEAR(gaitM_fv_forward(gaitM_fv_inverse(f)), f, 1e-12);
    }
    for (i = 0; i < 200; i++) {
        v = -0.9973 + 1.9973 * i / 199.0;
        CHECK_NEAR(gaitM_fv_inverse(gaitM_fv_forward(v)), v, 1e-12);
    }
    /* continuity of the inverse at the branch points */
    CHECK_NEAR(gaitM_fv_inverse(1.0 + 1e-12), gaitM_fv_inverse(1.0), 1e-10);
    CHECK_NEAR(gaitM_fv_inverse(1.5 + 1e-12), gaitM_fv_inverse(1.5), 1e-10);

    /* activation dynamics, tau = 10 ms */
    CHECK_REL(gaitM_activation_rate(TM, 0.7, 0.2385), 46.15, 1e-13, 0);
    CHECK_REL(gaitM_activation_rate(TM, 0.01, 0.6), -59.0, 1e-13, 0);
}

static void test_constants_and_fse(void)
{
    int i;
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        const double *c = mtu_table[i % 8];
        double ls = c[3], lce = 0.0937;
        CHECK(gaitM_fmax(TM, i) == c[0]);
        CHECK(gaitM_lopt(TM, i) == c[1]);
        CHECK(gaitM_vmax(TM, i) == c[2]);
        CHECK(gaitM_lslack(TM, i) == c[3]);
        CHECK(gaitM_slowfrac(TM, i) == c[4]);
        /* f_SE: 1 at strain 0.04, quadratic below, 0 at and below slack */
        CHECK_REL(gaitM_fse(TM, i, lce + 1.04 * ls, lce), 1.0, 1e-12, 0);
        CHECK_REL(gaitM_fse(TM, i, lce + 1.02385 * ls, lce), pow(0.02385 / 0.04, 2), 1e-10, 0);
        CHECK(gaitM_fse(TM, i, lce + ls, lce) == 0.0);
        CHECK(gaitM_fse(TM, i, lce + 0.97 * ls, lce) == 0.0);
    }
}

/* Geometry: moment arms, reference lengths, d l_MTU / d phi = s rho r. */
static void test_geometry(void)
{
    const double h = 1e-6;
    double lmtu[GAIT_NMUSCLE], lp[GAIT_NMUSCLE], lm[GAIT_NMUSCLE], phi[2][GAIT_NJ];
    gaitM_joints j;
    int i, L, a, k;

    /* every (MTU, joint) pair: the moment-arm function against the table; a
     * joint an MTU does not cross has arm 0 */
    for (i = 0; i < 8; i++)
        for (a = 0; a < GAIT_NJ; a++) {
            const geo *g = find_geo(i, a);
            for (k = 0; k < 5; k++) {
                double ph = (60.0 + 37.3 * k) * GAIT_DEG;
                CHECK_NEAR(gaitM_moment_arm(TM, i, a, ph), g ? geo_r(g, ph) : 0.0, 1e-15);
                CHECK_NEAR(gaitM_moment_arm(TM, i + 8, a, ph), g ? geo_r(g, ph) : 0.0, 1e-15);
            }
        }

    /* at the reference angles of its joints an MTU has l_opt + l_slack */
    for (i = 0; i < 8; i++) {
        memcpy(phi, posture, sizeof phi);
        for (a = 0; a < GAIT_NJ; a++) {
            const geo *g = find_geo(i, a);
            if (g) phi[0][a] = phi[1][a] = g->phi_ref * GAIT_DEG;
        }
        joints_at(&phi[0][0], &j);
        gaitM_lengths(TM, &j, lmtu);
        CHECK_NEAR(lmtu[i], mtu_table[i][1] + mtu_table[i][3], 1e-14);
        CHECK_NEAR(lmtu[i + 8], mtu_table[i][1] + mtu_table[i][3], 1e-14);
    }

    /* at a general posture: l_MTU from the degree table (tests the cos/sin
     * constants cpm, spm, off of src/muscle.c) */
    joints_at(&posture[0][0], &j);
    gaitM_lengths(TM, &j, lmtu);
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        double l = mtu_table[i % 8][1] + mtu_table[i % 8][3];
        for (a = 0; a < GAIT_NJ; a++) {
            const geo *g = find_geo(i % 8, a);
            if (g) l += geo_dl(g, posture[i / 8][a]);
        }
        CHECK_NEAR(lmtu[i], l, 1e-14);
    }

    /* central differences: d l_MTU / d phi_j = s rho r(phi_j), every MTU and
     * every joint of both legs (0 where it does not cross) */
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++) {
            memcpy(phi, posture, sizeof phi);
            phi[L][a] = posture[L][a] + h;
            joints_at(&phi[0][0], &j);
            gaitM_lengths(TM, &j, lp);
            phi[L][a] = posture[L][a] - h;
            joints_at(&phi[0][0], &j);
            gaitM_lengths(TM, &j, lm);
            for (i = 0; i < GAIT_NMUSCLE; i++) {
                const geo *g = find_geo(i % 8, a);
                double d = (lp[i] - lm[i]) / (2 * h), expect = 0.0;
                if (g && i / 8 == L) expect = g->s * g->rho * geo_r(g, posture[L][a]);
                CHECK_NEAR(d, expect, 2e-9);
            }
        }
}

/* The interior angles from q and from a kinematics record agree. */
static void test_joint_angles(void)
{
    gait_model m;
    gaitK_kin k;
    gaitM_joints j1, j2;
    double q[GAIT_NQ] = {0.31, 1.07, 0.2385, 0.7123, 0.4417, -0.1931, -0.3179, 1.0413, 0.2873};
    double qd[GAIT_NQ] = {1.2, -0.3, 0.71, -2.3, 3.1, 0.9, 1.7, -0.4, -1.3};
    int L, a;
    CHECK(gait_model_init(&m, 0.0, 0.0) == GAIT_OK);
    gaitK_kinematics(&m, q, qd, &k);
    gaitM_joints_from_q(q, qd, &j1);
    gaitM_joints_from_kin(q, qd, &k, &j2);
    for (L = 0; L < 2; L++) {
        CHECK_NEAR(j1.phi[L][GAIT_J_HIP], GAIT_PI - q[3 + 3 * L], 1e-15);
        CHECK_NEAR(j1.phi[L][GAIT_J_KNEE], GAIT_PI - q[4 + 3 * L], 1e-15);
        CHECK_NEAR(j1.phi[L][GAIT_J_ANKLE], 0.5 * GAIT_PI - q[5 + 3 * L], 1e-15);
        for (a = 0; a < GAIT_NJ; a++) {
            CHECK(j1.phid[L][a] == -qd[3 + 3 * L + a]);
            CHECK(j2.phi[L][a] == j1.phi[L][a]);
            CHECK(j2.phid[L][a] == j1.phid[L][a]);
            CHECK_NEAR(j2.cphi[L][a], cos(j1.phi[L][a]), 1e-14);
            CHECK_NEAR(j2.sphi[L][a], sin(j1.phi[L][a]), 1e-14);
            CHECK_NEAR(j1.cphi[L][a], cos(j1.phi[L][a]), 1e-15);
            CHECK_NEAR(j1.sphi[L][a], sin(j1.phi[L][a]), 1e-15);
        }
    }
}

/* CE lengths: muscle `on` (or none if -1) with tendon strain e_on, every
 * other MTU slack (strain -0.1). */
static void stretch(const double *lmtu, int on, double e_on, double *lce)
{
    int i;
    for (i = 0; i < GAIT_NMUSCLE; i++)
        lce[i] = lmtu[i] - gaitM_lslack(TM, i) * (1.0 + (i == on ? e_on : -0.1));
}

/* Force balance, f_V, v_CE and the torque sign of every MTU (model.md sec.
 * 6-7): SOL plantarflexes, TA dorsiflexes, GAS plantarflexes and flexes the
 * knee, VAS extends the knee, HAMS extends the hip and flexes the knee, RF
 * flexes the hip and extends the knee, GMAX extends the hip, ILPSO flexes
 * the hip. "Increasing phi" = plantarflexion / knee extension / hip
 * extension. */
static void test_eval_and_signs(void)
{
    /* expected sign of the torque (increasing phi) at hip, knee, ankle */
    static const int expect_sign[8][GAIT_NJ] = {
        /* ILPSO */ {-1, 0, 0}, /* GMAX */ {+1, 0, 0}, /* HAMS */ {+1, -1, 0},
        /* RF */ {-1, +1, 0},   /* VAS */ {0, +1, 0},  /* GAS */ {0, -1, +1},
        /* SOL */ {0, 0, +1},   /* TA */ {0, 0, -1},
    };
    double lmtu[GAIT_NMUSCLE], lce[GAIT_NMUSCLE], act[GAIT_NMUSCLE];
    gaitM_joints j;
    gaitM_out o;
    int i, k, L, a;

    joints_at(&posture[0][0], &j);
    gaitM_lengths(TM, &j, lmtu);
    for (i = 0; i < GAIT_NMUSCLE; i++) act[i] = 0.2385 + 0.01 * i;

    /* all slack: no force, no torque; f_V = 0, so v~ = -1 (unloaded
     * shortening at v_max) unless the BE pushes */
    stretch(lmtu, -1, 0, lce);
    gaitM_eval(TM, &j, act, lce, &o);
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++) CHECK(o.torque[L][a] == 0.0);
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        CHECK(o.force[i] == 0.0);
        if (o.lnorm[i] >= 0.44) CHECK_REL(o.vce[i], -gaitM_vmax(TM, i) * gaitM_lopt(TM, i), 1e-14, 0);
    }

    for (i = 0; i < GAIT_NMUSCLE; i++) {
        double e = 0.0312, fse = (e / 0.04) * (e / 0.04), F = gaitM_fmax(TM, i) * fse;
        double ln, fl, fpe, fbe, fv, vinv;
        stretch(lmtu, i, e, lce);
        gaitM_eval(TM, &j, act, lce, &o);
        CHECK_NEAR(o.lmtu[i], lmtu[i], 1e-15);
        CHECK_REL(o.fse[i], fse, 1e-9, 0);
        CHECK_REL(o.force[i], F, 1e-9, 0);
        for (k = 0; k < GAIT_NMUSCLE; k++)
            if (k != i) CHECK(o.force[k] == 0.0);
        /* force balance by hand: f_V = (f_SE + f_BE) / (a f_L + f_PE) */
        ln = lce[i] / gaitM_lopt(TM, i);
        fl = pow(0.05, pow(fabs(ln - 1.0) / 0.56, 3));
        fpe = ln > 1.0 ? pow((ln - 1.0) / 0.56, 2) : 0.0;
        fbe = ln < 0.44 ? pow((ln - 0.44) / 0.28, 2) : 0.0;
        fv = (fse + fbe) / (act[i] * fl + fpe);
        CHECK_REL(o.lnorm[i], ln, 1e-14, 0);
        CHECK_REL(o.fl[i], fl, 1e-12, 0);
        CHECK_REL(o.fv[i], fv, 1e-9, 0);
        vinv = fv <= 1.0 ? (fv - 1.0) / (1.0 + 5.0 * fv)
             : fv <= 1.5 ? (fv - 1.0) / (0.5 - 37.8 * (fv - 1.5)) : 1.0 + 0.01 * (fv - 1.5);
        CHECK_REL(o.vce[i], vinv * gaitM_vmax(TM, i) * gaitM_lopt(TM, i), 1e-8, 1e-15);
        /* torques: sign x r x F at the crossed joints of its own leg only */
        for (L = 0; L < 2; L++)
            for (a = 0; a < GAIT_NJ; a++) {
                const geo *g = find_geo(i % 8, a);
                int sg = L == i / 8 ? expect_sign[i % 8][a] : 0;
                double t = o.torque[L][a];
                if (sg == 0) {
                    CHECK(t == 0.0);
                    continue;
                }
                CHECK(sg > 0 ? t > 0.0 : t < 0.0);
                CHECK(g != NULL && g->sign == sg);
                if (g) CHECK_REL(t, g->sign * geo_r(g, posture[L][a]) * F, 1e-9, 0);
            }
    }

    /* parallel elasticity (l~ = 1.2385) and buffer elasticity (l~ = 0.3171)
     * in the force balance, hand-computed for VAS_r (l_opt 0.08) */
    {
        double lnv[2] = {1.2385, 0.3171};
        for (k = 0; k < 2; k++) {
            double ln = lnv[k], e, fse, fl, fpe, fbe, fv;
            i = GAIT_M_VAS;
            stretch(lmtu, -1, 0, lce);
            lce[i] = ln * 0.08;
            e = (lmtu[i] - lce[i] - 0.23) / 0.23;
            fse = e > 0 ? (e / 0.04) * (e / 0.04) : 0.0;
            fl = pow(0.05, pow(fabs(ln - 1.0) / 0.56, 3));
            fpe = ln > 1.0 ? pow((ln - 1.0) / 0.56, 2) : 0.0;
            fbe = ln < 0.44 ? pow((ln - 0.44) / 0.28, 2) : 0.0;
            CHECK(k == 0 ? fpe > 0.1 : fbe > 0.1); /* the case is informative */
            fv = (fse + fbe) / (act[i] * fl + fpe);
            gaitM_eval(TM, &j, act, lce, &o);
            CHECK_REL(o.fv[i], fv, 1e-9, 0);
            CHECK_REL(o.force[i], 6000.0 * fse, 1e-9, 0);
        }
    }
}

/* The generalized forces of the full right-hand side: tau_q = -T_phi
 * (model.md sec. 1), recovered as M * (qdd - qdd_0) with the feet in the air
 * and zero velocity, one stretched MTU at a time. Clinically: SOL gives a
 * negative (plantarflexing) ankle force, VAS a negative (extending) knee
 * force, ILPSO a positive (flexing) hip force. */
static void test_rhs_signs(void)
{
    static gait_sim s;
    static gaitE_eval_out o0, o1;
    double p[GAIT_NPARAM], y[GAIT_NSTATE], q[GAIT_NQ], M[GAIT_NQ * GAIT_NQ];
    double lmtu[GAIT_NMUSCLE];
    gaitM_joints j;
    int i, r, c;

    gait_params_guess(p);
    CHECK(gait_sim_init(&s, p, NULL) == GAIT_OK);
    memcpy(y, s.ode.y, sizeof y);
    q_from_phi(&posture[0][0], q);
    q[GAIT_Q_X] = 0.4;
    q[GAIT_Q_Y] = 1.6; /* feet far above the ground */
    q[GAIT_Q_LEAN] = 0.0731;
    memcpy(y, q, sizeof q);
    for (i = 0; i < GAIT_NQ; i++) y[GAIT_NQ + i] = 0.0;
    gaitM_joints_from_q(q, y + GAIT_NQ, &j);
    gaitM_lengths(TM, &j, lmtu);
    stretch(lmtu, -1, 0, y + 2 * GAIT_NQ + GAIT_NMUSCLE);
    gaitE_rhs_eval(&s, 0.0, y, &o0);
    CHECK(o0.ntouch == 0);
    gait_mass_matrix(&s.model, q, M);

    for (i = 0; i < GAIT_NMUSCLE; i++) {
        double yi[GAIT_NSTATE], tau[GAIT_NQ], F = gaitM_fmax(TM, i) * pow(0.0287 / 0.04, 2);
        int L = i / 8, a;
        memcpy(yi, y, sizeof yi);
        stretch(lmtu, i, 0.0287, yi + 2 * GAIT_NQ + GAIT_NMUSCLE);
        gaitE_rhs_eval(&s, 0.0, yi, &o1);
        for (r = 0; r < GAIT_NQ; r++) {
            tau[r] = 0.0;
            for (c = 0; c < GAIT_NQ; c++)
                tau[r] += M[r * GAIT_NQ + c] * (o1.dy[GAIT_NQ + c] - o0.dy[GAIT_NQ + c]);
        }
        /* no force on x, y, lean or on the other leg */
        for (r = 0; r < 3; r++) CHECK_NEAR(tau[r], 0.0, 1e-7 * F);
        for (a = 0; a < GAIT_NJ; a++) {
            const geo *g = find_geo(i % 8, a);
            double expect = g ? -g->sign * geo_r(g, posture[L][a]) * F : 0.0;
            CHECK_NEAR(tau[GAIT_Q_HIP_R + 3 * L + a], expect, 1e-7 * F);
            CHECK_NEAR(tau[GAIT_Q_HIP_R + 3 * (1 - L) + a], 0.0, 1e-7 * F);
        }
        if (i % 8 == GAIT_M_SOL) CHECK(tau[GAIT_Q_ANKLE_R + 3 * L] < 0.0);
        if (i % 8 == GAIT_M_TA) CHECK(tau[GAIT_Q_ANKLE_R + 3 * L] > 0.0);
        if (i % 8 == GAIT_M_VAS) CHECK(tau[GAIT_Q_KNEE_R + 3 * L] < 0.0);
        if (i % 8 == GAIT_M_ILPSO) CHECK(tau[GAIT_Q_HIP_R + 3 * L] > 0.0);
        if (i % 8 == GAIT_M_GMAX) CHECK(tau[GAIT_Q_HIP_R + 3 * L] < 0.0);
        /* SOL alone must accelerate the ankle toward plantarflexion */
        if (i % 8 == GAIT_M_SOL)
            CHECK(o1.dy[GAIT_NQ + GAIT_Q_ANKLE_R + 3 * L] <
                  o0.dy[GAIT_NQ + GAIT_Q_ANKLE_R + 3 * L]);
    }
}

/* Soft joint limits (model.md sec. 4), 2 N m/deg and 0.2 N m s/deg, computed
 * here in degrees. */
static void test_limits(void)
{
    gaitM_joints j;
    double t[2][GAIT_NJ], q[GAIT_NQ], qd[GAIT_NQ];
    int L, a;
    memset(&j, 0, sizeof j);
    /* inside every limit: zero, whatever the rates */
    for (L = 0; L < 2; L++) {
        j.phi[L][GAIT_J_HIP] = 229.5 * GAIT_DEG;
        j.phi[L][GAIT_J_KNEE] = 10.0 * GAIT_DEG; /* no lower knee limit */
        j.phi[L][GAIT_J_ANKLE] = 70.5 * GAIT_DEG;
        for (a = 0; a < GAIT_NJ; a++) j.phid[L][a] = 3.7;
    }
    j.phi[1][GAIT_J_HIP] = 20.0 * GAIT_DEG; /* no lower hip limit */
    j.phi[1][GAIT_J_ANKLE] = 129.5 * GAIT_DEG;
    gaitM_limits(&TM->spec, &j, t);
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++) CHECK(t[L][a] == 0.0);

    /* past the upper limits, going further: -(k d + c ddot), d in degrees */
    j.phi[0][GAIT_J_HIP] = (230 + 4.13) * GAIT_DEG, j.phid[0][GAIT_J_HIP] = 0.37;
    j.phi[0][GAIT_J_KNEE] = (175 + 1.71) * GAIT_DEG, j.phid[0][GAIT_J_KNEE] = 0.29;
    j.phi[0][GAIT_J_ANKLE] = (130 + 3.85) * GAIT_DEG, j.phid[0][GAIT_J_ANKLE] = 0.41;
    /* past the lower ankle limit going further (phi decreasing) */
    j.phi[1][GAIT_J_ANKLE] = (70 - 2.57) * GAIT_DEG, j.phid[1][GAIT_J_ANKLE] = -0.31;
    /* past the upper knee limit but returning fast: clamped to 0 */
    j.phi[1][GAIT_J_KNEE] = (175 + 0.5) * GAIT_DEG, j.phid[1][GAIT_J_KNEE] = -1.0;
    /* past the upper hip limit, returning slowly: still pushes back */
    j.phi[1][GAIT_J_HIP] = (230 + 2.2) * GAIT_DEG, j.phid[1][GAIT_J_HIP] = -0.1;
    gaitM_limits(&TM->spec, &j, t);
    CHECK_REL(t[0][GAIT_J_HIP], -(2 * 4.13 + 0.2 * 0.37 / GAIT_DEG), 1e-12, 0);
    CHECK_REL(t[0][GAIT_J_KNEE], -(2 * 1.71 + 0.2 * 0.29 / GAIT_DEG), 1e-12, 0);
    CHECK_REL(t[0][GAIT_J_ANKLE], -(2 * 3.85 + 0.2 * 0.41 / GAIT_DEG), 1e-12, 0);
    CHECK_REL(t[1][GAIT_J_ANKLE], 2 * 2.57 + 0.2 * 0.31 / GAIT_DEG, 1e-12, 0);
    CHECK(t[1][GAIT_J_KNEE] == 0.0); /* 1 N m - 11.5 N m < 0: never pulls in */
    CHECK_REL(t[1][GAIT_J_HIP], -(2 * 2.2 - 0.2 * 0.1 / GAIT_DEG), 1e-12, 0);
    /* lower ankle limit moving back inside fast: clamped */
    j.phid[1][GAIT_J_ANKLE] = 2.0;
    gaitM_limits(&TM->spec, &j, t);
    CHECK(t[1][GAIT_J_ANKLE] == 0.0);

    /* through the coordinates: knee hyperextended by 3.3 deg (phi = 183.3,
     * 8.3 deg past) pushes into flexion, i.e. tau_knee = -T > 0 */
    memset(q, 0, sizeof q);
    memset(qd, 0, sizeof qd);
    q[GAIT_Q_KNEE_L] = -3.3 * GAIT_DEG;
    q[GAIT_Q_ANKLE_R] = 27.1 * GAIT_DEG; /* dorsiflexed 7.1 deg past 20 */
    q[GAIT_Q_HIP_R] = -52.0 * GAIT_DEG;  /* hip extended 2 deg past -50 */
    gaitM_joints_from_q(q, qd, &j);
    gaitM_limits(&TM->spec, &j, t);
    CHECK_REL(-t[1][GAIT_J_KNEE], 2 * 8.3, 1e-10, 0);
    /* phi_ankle = 62.9 deg < 70: plantarflexing torque (T > 0, tau < 0) */
    CHECK_REL(t[0][GAIT_J_ANKLE], 2 * 7.1, 1e-10, 0);
    /* hip extended 2 deg past its limit: tau_hip = -T > 0 pushes into flexion */
    CHECK_REL(-t[0][GAIT_J_HIP], 2 * 2.0, 1e-10, 0);
}

/* Metabolic power (model.md sec. 10), figures computed by hand for SOL
 * (m = 1059.7 * 4000 * 0.04 / 0.25e6 = 0.678208 kg, lambda 0.81). */
static void test_metabolic(void)
{
    const int sol = GAIT_M_SOL;
    int i;
    /* nothing at zero excitation, activation and velocity */
    CHECK(gaitM_metabolic(TM, sol, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0) == 0.0);
    /* activation heat alone */
    CHECK_REL(gaitM_metabolic(TM, sol, 1.0, 0.0, 0.8, 0.0, 0.0, 0.0), 39.11225536, 1e-9, 0);
    CHECK_REL(gaitM_metabolic(TM, sol, 0.3, 0.0, 0.8, 0.0, 0.0, 0.0), 11.843924286491482, 1e-9, 0);
    /* maintenance heat, a = 0.2385, each branch of g(l~) */
    CHECK_REL(gaitM_metabolic(TM, sol, 0.0, 0.2385, 0.3, 0.0, 0.0, 0.0), 7.933944198904838, 1e-9, 0);
    CHECK_REL(gaitM_metabolic(TM, sol, 0.0, 0.2385, 0.7, 0.0, 0.0, 0.0), 11.107521878466773, 1e-9, 0);
    CHECK_REL(gaitM_metabolic(TM, sol, 0.0, 0.2385, 1.2, 0.0, 0.0, 0.0), 9.520733038685806, 1e-9, 0);
    CHECK(gaitM_metabolic(TM, sol, 0.0, 0.2385, 1.6, 0.0, 0.0, 0.0) == 0.0);
    /* shortening heat and work only while shortening: 0.25 F (-v) + F_CE (-v) */
    CHECK_REL(gaitM_metabolic(TM, sol, 0.0, 0.0, 0.8, -0.05, 1234.0, 987.0), 64.775, 1e-12, 0);
    CHECK(gaitM_metabolic(TM, sol, 0.0, 0.0, 0.8, 0.05, 1234.0, 987.0) == 0.0);
    /* every MTU's mass through its activation heat at u = 1 */
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        const double *c = mtu_table[i % 8];
        double m = 1059.7 * c[0] * c[1] / 0.25e6;
        CHECK_REL(gaitM_metabolic(TM, i, 1.0, 0.0, 0.9, 0.0, 0.0, 0.0),
                  m * (40 * c[4] + 133 * (1 - c[4])), 1e-12, 0);
        /* maintenance at a = 1, l~ = 0.5 (g = 0.5) */
        CHECK_REL(gaitM_metabolic(TM, i, 0.0, 1.0, 0.5, 0.0, 0.0, 0.0),
                  m * 0.5 * (74 * c[4] + 111 * (1 - c[4])), 1e-12, 0);
    }
}

void test_muscle(void)
{
    test_curves();
    test_constants_and_fse();
    test_geometry();
    test_joint_angles();
    test_eval_and_signs();
    test_rhs_signs();
    test_limits();
    test_metabolic();
}
