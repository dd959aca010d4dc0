/*
 * muscle.c - the 16 Hill-type muscle-tendon units, their geometry, the soft
 * joint limits and the metabolic power (docs/model.md sections 4, 6, 7, 10).
 *
 * References: Geyer, Seyfarth & Blickhan 2003, Proc. R. Soc. B 270:2173-2183
 * (MTU model); Geyer & Herr 2010 (GH2010), IEEE TNSRE 18(3):263-273 (muscle
 * constants, moment arms); Wang, Hamner, Delp & Koltun 2012, ACM TOG 31(4):25
 * (metabolics, as implemented in SCONE). Units: m, m/s, N, N m, rad, W.
 * Reads joint angles and muscle states; writes forces, CE velocities, torques.
 */
#include <math.h>
#include "gait_internal.h"

/* One lever of an MTU at a leg joint (model.md sec. 7). For the variable
 * lever, cpm/spm = cos/sin(phi_max) and off = sin(phi_ref - phi_max) are the
 * exact values of the table's angles (test_muscle checks them). */
typedef struct lever {
    int joint, variable;
    double r0, phi_max, phi_ref, rho, s, sign;
    double cpm, spm, off;
} lever;

/* GAIT_EXPERIMENT_FMAX_SCALE: an experiment switch, never defined in a
 * normal build (model.md's strengths): every muscle's F_max (and with it its
 * mass in the metabolic model) times this factor, to test whether muscle
 * strength is what limits a result (docs/results_notes.md, the steep
 * inclines). The library's results are only those of the default. */
#ifdef GAIT_EXPERIMENT_FMAX_SCALE
#define FMAX(f) ((f) * (GAIT_EXPERIMENT_FMAX_SCALE))
#else
#define FMAX(f) (f)
#endif

static const struct mtu_def {
    double fmax, lopt, vmax, lslack, slow;
    int nlev;
    lever lev[2];
} mtu[8] = {
    /* ILPSO */ {FMAX(2000), 0.11, 12, 0.10, 0.50, 1,
                 {{GAIT_J_HIP, 0, 0.10, 0, 180, 0.5, +1, -1, 0, 0, 0}}},
    /* GMAX */ {FMAX(1500), 0.11, 12, 0.13, 0.50, 1,
                {{GAIT_J_HIP, 0, 0.10, 0, 150, 0.5, -1, +1, 0, 0, 0}}},
    /* HAMS */ {FMAX(3000), 0.10, 12, 0.31, 0.44, 2,
                {{GAIT_J_HIP, 0, 0.08, 0, 155, 0.7, -1, +1, 0, 0, 0},
                 {GAIT_J_KNEE, 1, 0.05, 180, 180, 0.7, +1, -1, -1.0,
                  1.2246467991473532e-16, 0.0}}},
    /* RF */ {FMAX(1200), 0.08, 12, 0.35, 0.45, 2,
              {{GAIT_J_HIP, 0, 0.08, 0, 170, 0.3, +1, -1, 0, 0, 0},
               {GAIT_J_KNEE, 1, 0.06, 165, 125, 0.5, -1, +1, -0.9659258262890682,
                0.25881904510252102, -0.64278760968653903}}},
    /* VAS */ {FMAX(6000), 0.08, 12, 0.23, 0.50, 1,
               {{GAIT_J_KNEE, 1, 0.06, 165, 125, 0.7, -1, +1, -0.9659258262890682,
                 0.25881904510252102, -0.64278760968653903}}},
    /* GAS */ {FMAX(1500), 0.05, 12, 0.40, 0.54, 2,
               {{GAIT_J_ANKLE, 1, 0.05, 110, 80, 0.7, -1, +1, -0.34202014332566871,
                 0.93969262078590843, -0.5},
                {GAIT_J_KNEE, 1, 0.05, 140, 165, 0.7, +1, -1, -0.7660444431189779,
                 0.64278760968653947, 0.42261826174069939}}},
    /* SOL */ {FMAX(4000), 0.04, 6, 0.26, 0.81, 1,
               {{GAIT_J_ANKLE, 1, 0.05, 110, 80, 0.5, -1, +1, -0.34202014332566871,
                 0.93969262078590843, -0.5}}},
    /* TA */ {FMAX(800), 0.06, 12, 0.24, 0.70, 1,
              {{GAIT_J_ANKLE, 1, 0.04, 80, 110, 0.7, +1, -1, 0.17364817766693041,
                0.98480775301220802, 0.5}}},
};

static const double tau_act = 0.01; /* s, activation time constant */
static const double ln_005 = -2.9957322735539909; /* ln(0.05) */
static const double fv_K = 5.0, fv_N = 1.5;

double gaitM_fmax(int i) { return mtu[i % 8].fmax; }
double gaitM_lopt(int i) { return mtu[i % 8].lopt; }
double gaitM_lslack(int i) { return mtu[i % 8].lslack; }
double gaitM_vmax(int i) { return mtu[i % 8].vmax; }
double gaitM_slowfrac(int i) { return mtu[i % 8].slow; }

/* GH2010 interior angles phi and their rates of one leg (model.md sec. 1). */
static void interior_angles(const double *q, const double *qd, int L, gaitM_joints *j)
{
    const double *ql = q + GAIT_Q_HIP_R + 3 * L, *qdl = qd + GAIT_Q_HIP_R + 3 * L;
    int a;
    j->phi[L][GAIT_J_HIP] = GAIT_PI - ql[0];
    j->phi[L][GAIT_J_KNEE] = GAIT_PI - ql[1];
    j->phi[L][GAIT_J_ANKLE] = 0.5 * GAIT_PI - ql[2];
    for (a = 0; a < GAIT_NJ; a++) j->phid[L][a] = -qdl[a];
}

void gaitM_joints_from_q(const double *q, const double *qd, gaitM_joints *j)
{
    int L, a;
    for (L = 0; L < 2; L++) {
        interior_angles(q, qd, L, j);
        for (a = 0; a < GAIT_NJ; a++) {
            gaitF_sincos(j->phi[L][a], &j->sphi[L][a], &j->cphi[L][a]);
        }
    }
}

/* Relative angle trig from absolute body trig: angle = th_child - th_parent. */
static void rel_trig(const gaitK_kin *k, int child, int parent, double *c, double *s)
{
    *c = k->c[child] * k->c[parent] + k->s[child] * k->s[parent];
    *s = k->s[child] * k->c[parent] - k->c[child] * k->s[parent];
}

void gaitM_joints_from_kin(const double *q, const double *qd, const gaitK_kin *k,
                           gaitM_joints *j)
{
    int L;
    for (L = 0; L < 2; L++) {
        int th = L ? GAIT_BODY_THIGH_L : GAIT_BODY_THIGH_R;
        double ch, sh, ck, sk, ca, sa;
        interior_angles(q, qd, L, j);
        /* hip = th_thigh - th_trunk; knee = th_thigh - th_shank;
         * ankle = th_foot - th_shank */
        rel_trig(k, th, GAIT_BODY_TRUNK, &ch, &sh);
        rel_trig(k, th, th + 1, &ck, &sk);
        rel_trig(k, th + 2, th + 1, &ca, &sa);
        j->cphi[L][GAIT_J_HIP] = -ch, j->sphi[L][GAIT_J_HIP] = sh;
        j->cphi[L][GAIT_J_KNEE] = -ck, j->sphi[L][GAIT_J_KNEE] = sk;
        j->cphi[L][GAIT_J_ANKLE] = sa, j->sphi[L][GAIT_J_ANKLE] = ca;
    }
}

/* Moment arm r and length change dl of one lever at the leg's joints. */
static void lever_eval(const lever *lv, const gaitM_joints *j, int L, double *r, double *dl)
{
    if (lv->variable) {
        double c = j->cphi[L][lv->joint], s = j->sphi[L][lv->joint];
        double cd = c * lv->cpm + s * lv->spm; /* cos(phi - phi_max) */
        double sd = s * lv->cpm - c * lv->spm; /* sin(phi - phi_max) */
        *r = lv->r0 * cd;
        *dl = lv->s * lv->rho * lv->r0 * (sd - lv->off);
    } else {
        *r = lv->r0;
        *dl = lv->s * lv->rho * lv->r0 * (j->phi[L][lv->joint] - lv->phi_ref * GAIT_DEG);
    }
}

double gaitM_moment_arm(int muscle, int joint, double phi)
{
    const struct mtu_def *d = &mtu[((muscle % 8) + 8) % 8];
    int i;
    for (i = 0; i < d->nlev; i++) {
        const lever *lv = &d->lev[i];
        if (lv->joint != joint) continue;
        return lv->variable ? lv->r0 * gaitF_cos(phi - lv->phi_max * GAIT_DEG) : lv->r0;
    }
    return 0.0;
}

void gaitM_lengths(const gaitM_joints *j, double lmtu[GAIT_NMUSCLE])
{
    int i, n;
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        const struct mtu_def *d = &mtu[i % 8];
        double l = d->lopt + d->lslack, r, dl;
        for (n = 0; n < d->nlev; n++) {
            lever_eval(&d->lev[n], j, i / 8, &r, &dl);
            l += dl;
        }
        lmtu[i] = l;
    }
}

double gaitM_force_length(double l)
{
    double x = fabs((l - 1.0) / 0.56);
    return gaitF_exp(ln_005 * x * x * x);
}

double gaitM_fv_inverse(double fv)
{
    if (fv <= 1.0) return (fv - 1.0) / (1.0 + fv_K * fv);
    if (fv <= fv_N) return (fv - 1.0) / ((fv_N - 1.0) - 7.56 * fv_K * (fv - fv_N));
    return 1.0 + 0.01 * (fv - fv_N);
}

double gaitM_fv_forward(double v)
{
    if (v < 0.0) return (1.0 + v) / (1.0 - fv_K * v);
    return fv_N + (fv_N - 1.0) * (v - 1.0) / (7.56 * fv_K * v + 1.0);
}

double gaitM_fse(int i, double lmtu, double lce)
{
    const struct mtu_def *d = &mtu[i % 8];
    double e = (lmtu - lce - d->lslack) / d->lslack;
    return e > 0.0 ? (e / 0.04) * (e / 0.04) : 0.0;
}

/* Smallest denominator of the force balance: a f_L + f_PE >= 0.01 f_L > 0 in
 * exact arithmetic, but f_L underflows to 0 at extreme lengths; this floor
 * keeps f_V finite there and never acts in a physiological state. */
static const double fv_den_min = 1e-12;

void gaitM_eval(const gaitM_joints *j, const double *act, const double *lce, gaitM_out *o)
{
    int i, n, L, a;
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++) o->torque[L][a] = 0.0;
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        const struct mtu_def *d = &mtu[i % 8];
        double r[2], dl, l = d->lopt + d->lslack, fse, ln, fl, fpe = 0.0, fbe = 0.0, den, fv;
        L = i / 8;
        for (n = 0; n < d->nlev; n++) {
            lever_eval(&d->lev[n], j, L, &r[n], &dl);
            l += dl;
        }
        /* series elasticity, force-length, parallel and buffer elasticity */
        fse = gaitM_fse(i, l, lce[i]);
        ln = lce[i] / d->lopt;
        fl = gaitM_force_length(ln);
        if (ln > 1.0) fpe = ((ln - 1.0) / 0.56) * ((ln - 1.0) / 0.56);
        if (ln < 0.44) fbe = ((ln - 0.44) / 0.28) * ((ln - 0.44) / 0.28);
        /* force balance with the PE scaled by f_V (GH2010's code) */
        den = act[i] * fl + fpe;
        if (!(den > fv_den_min)) den = fv_den_min;
        fv = (fse + fbe) / den;
        o->lmtu[i] = l;
        o->fse[i] = fse;
        o->lnorm[i] = ln;
        o->fl[i] = fl;
        o->fv[i] = fv;
        o->vce[i] = gaitM_fv_inverse(fv) * d->vmax * d->lopt;
        o->force[i] = d->fmax * fse;
        for (n = 0; n < d->nlev; n++)
            o->torque[L][d->lev[n].joint] += d->lev[n].sign * r[n] * o->force[i];
    }
}

/* Activation derivative (model.md sec. 6). */
double gaitM_activation_rate(double u, double a)
{
    return (u - a) / tau_act;
}

/* Soft joint limits (model.md sec. 4): interior-angle bounds in degrees
 * (-1 = none), stiffness 2 N m/deg and damping 0.2 N m s/deg.
 * GAIT_EXPERIMENT_ANKLE_LO_DEG is an experiment switch, never defined in a
 * normal build: the interior angle of the ankle's dorsiflexion limit in
 * place of model.md's 70 deg (dorsiflexion +20 deg), to test whether that
 * limit is what holds the steep inclines back (docs/results_notes.md). */
#ifdef GAIT_EXPERIMENT_ANKLE_LO_DEG
static const double limit_lo_deg[GAIT_NJ] = {-1, -1, GAIT_EXPERIMENT_ANKLE_LO_DEG};
#else
static const double limit_lo_deg[GAIT_NJ] = {-1, -1, 70};
#endif
static const double limit_hi_deg[GAIT_NJ] = {230, 175, 130};
static const double limit_k = 360.0 / GAIT_PI, limit_c = 36.0 / GAIT_PI;

void gaitM_limits(const gaitM_joints *j, double torque[2][GAIT_NJ])
{
    int L, a;
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++) {
            double phi = j->phi[L][a], phid = j->phid[L][a], t = 0.0, d;
            if (limit_hi_deg[a] >= 0 && (d = phi - limit_hi_deg[a] * GAIT_DEG) > 0.0) {
                t = limit_k * d + limit_c * phid;
                t = t > 0.0 ? -t : 0.0;
            } else if (limit_lo_deg[a] >= 0 && (d = limit_lo_deg[a] * GAIT_DEG - phi) > 0.0) {
                t = limit_k * d - limit_c * phid;
                t = t > 0.0 ? t : 0.0;
            }
            torque[L][a] = t;
        }
}

double gaitM_metabolic(int i, double u, double a, double ln, double vce, double force,
                       double fce)
{
    const struct mtu_def *d = &mtu[i % 8];
    double mass = 1059.7 * d->fmax * d->lopt / 0.25e6, lam = d->slow;
    double g, act, maint, shorten = 0.0, work = 0.0, su, cu, sa, ca;
    double hp = 0.5 * GAIT_PI;
    if (ln < 0.5) g = 0.5;
    else if (ln < 1.0) g = ln;
    else if (ln < 1.5) g = 3.0 - 2.0 * ln;
    else g = 0.0;
    gaitF_sincos(hp * u, &su, &cu);
    gaitF_sincos(hp * a, &sa, &ca);
    act = mass * (40.0 * lam * su + 133.0 * (1.0 - lam) * (1.0 - cu));
    maint = mass * g * (74.0 * lam * sa + 111.0 * (1.0 - lam) * (1.0 - ca));
    if (vce < 0.0) {
        shorten = 0.25 * force * -vce;
        work = fce * -vce;
    }
    return act + maint + shorten + work;
}
