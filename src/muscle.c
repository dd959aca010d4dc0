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

static const double ln_005 = -2.9957322735539909; /* ln(0.05) */
static const double fv_K = 5.0, fv_N = 1.5;

/* The MTU table is the model's spec (gait_spec, src/spec.c). */
#define MTU(m, i) (&(m)->spec.mtu[(i) % 8])

double gaitM_fmax(const gait_model *m, int i) { return MTU(m, i)->fmax; }
double gaitM_lopt(const gait_model *m, int i) { return MTU(m, i)->lopt; }
double gaitM_lslack(const gait_model *m, int i) { return MTU(m, i)->lslack; }
double gaitM_vmax(const gait_model *m, int i) { return MTU(m, i)->vmax; }
double gaitM_slowfrac(const gait_model *m, int i) { return MTU(m, i)->slow; }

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

/* Moment arm r and length change dl of one lever (trig: its cos, sin of
 * phi_max and sin(phi_ref - phi_max), gait_model.lever_trig). */
static void lever_eval(const gait_lever *lv, const double *trig, const gaitM_joints *j, int L,
                       double *r, double *dl)
{
    if (lv->variable) {
        double c = j->cphi[L][lv->joint], s = j->sphi[L][lv->joint];
        double cd = c * trig[0] + s * trig[1]; /* cos(phi - phi_max) */
        double sd = s * trig[0] - c * trig[1]; /* sin(phi - phi_max) */
        *r = lv->r0 * cd;
        *dl = lv->s * lv->rho * lv->r0 * (sd - trig[2]);
    } else {
        *r = lv->r0;
        *dl = lv->s * lv->rho * lv->r0 * (j->phi[L][lv->joint] - lv->phi_ref * GAIT_DEG);
    }
}

/* Levers of an MTU: lever[0], and lever[1] unless its joint is -1. */
static int nlev(const gait_mtu_spec *d) { return d->lever[1].joint >= 0 ? 2 : 1; }

double gaitM_moment_arm(const gait_model *m, int muscle, int joint, double phi)
{
    const gait_mtu_spec *d = &m->spec.mtu[((muscle % 8) + 8) % 8];
    int i;
    for (i = 0; i < nlev(d); i++) {
        const gait_lever *lv = &d->lever[i];
        if (lv->joint != joint) continue;
        return lv->variable ? lv->r0 * gaitF_cos(phi - lv->phi_max * GAIT_DEG) : lv->r0;
    }
    return 0.0;
}

void gaitM_lengths(const gait_model *m, const gaitM_joints *j, double lmtu[GAIT_NMUSCLE])
{
    int i, n;
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        const gait_mtu_spec *d = MTU(m, i);
        double l = d->lopt + d->lslack, r, dl;
        for (n = 0; n < nlev(d); n++) {
            lever_eval(&d->lever[n], m->lever_trig[i % 8][n], j, i / 8, &r, &dl);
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

double gaitM_fse(const gait_model *m, int i, double lmtu, double lce)
{
    const gait_mtu_spec *d = MTU(m, i);
    double e = (lmtu - lce - d->lslack) / d->lslack;
    return e > 0.0 ? (e / 0.04) * (e / 0.04) : 0.0;
}

/* Smallest denominator of the force balance: a f_L + f_PE >= 0.01 f_L > 0 in
 * exact arithmetic, but f_L underflows to 0 at extreme lengths; this floor
 * keeps f_V finite there and never acts in a physiological state. */
static const double fv_den_min = 1e-12;

/* Per-MTU terms of gaitM_eval carried from its first pass to its last. */
typedef struct mtu_terms {
    double r[GAIT_NMUSCLE][2];   /* moment arms of the levers */
    double fpe[GAIT_NMUSCLE];    /* parallel elasticity */
    double fsb[GAIT_NMUSCLE];    /* f_SE + f_BE, the force balance's numerator */
    double arg[GAIT_NMUSCLE];    /* ln(0.05) x^3, the force-length exponent */
} mtu_terms;

/* Moment arms and lengths l[L] of MTU type k in both legs L: each lever's
 * terms (lever_eval) added in lever order to l_opt + l_slack. */
static void mtu_geometry(const gait_model *m, int k, const gaitM_joints *j, double l[2],
                         mtu_terms *w)
{
    const gait_mtu_spec *d = &m->spec.mtu[k];
    int n, L, nl = nlev(d);
    double dl;
    l[0] = l[1] = d->lopt + d->lslack;
    for (n = 0; n < nl; n++)
        for (L = 0; L < 2; L++) {
            lever_eval(&d->lever[n], m->lever_trig[k][n], j, L, &w->r[8 * L + k][n], &dl);
            l[L] += dl;
        }
}

/* First pass, MTU i of type d and length l: series elasticity, normalised
 * CE length and the terms of the force-length, parallel and buffer curves,
 * each as gaitM_fse and gaitM_force_length compute them. */
static void mtu_pass1(const gait_mtu_spec *d, int i, double l, double lce, gaitM_out *o,
                      mtu_terms *w)
{
    double e, fse, ln, t, x, fbe = 0.0;
    e = (l - lce - d->lslack) / d->lslack;
    fse = e > 0.0 ? (e / 0.04) * (e / 0.04) : 0.0;
    ln = lce / d->lopt;
    t = (ln - 1.0) / 0.56;
    x = fabs(t);
    w->arg[i] = ln_005 * x * x * x;
    w->fpe[i] = ln > 1.0 ? t * t : 0.0; /* t t = x x, the bits of fl's x */
    if (ln < 0.44) fbe = ((ln - 0.44) / 0.28) * ((ln - 0.44) / 0.28);
    w->fsb[i] = fse + fbe;
    o->lmtu[i] = l;
    o->fse[i] = fse;
    o->lnorm[i] = ln;
}

/* Last pass, MTU i of type d: force balance with the PE scaled by f_V
 * (GH2010's code), CE velocity and force. */
static void mtu_pass3(const gait_mtu_spec *d, int i, double act, const mtu_terms *w,
                      gaitM_out *o)
{
    double den = act * o->fl[i] + w->fpe[i], fv;
    if (!(den > fv_den_min)) den = fv_den_min;
    fv = w->fsb[i] / den;
    o->fv[i] = fv;
    o->vce[i] = gaitM_fv_inverse(fv) * d->vmax * d->lopt;
    o->force[i] = d->fmax * o->fse[i];
}

/* The torques of MTU type k's forces in both legs, lever by lever. */
static void mtu_torques(const gait_mtu_spec *d, int k, const mtu_terms *w, gaitM_out *o)
{
    int n, L, nl = nlev(d);
    for (n = 0; n < nl; n++)
        for (L = 0; L < 2; L++)
            o->torque[L][d->lever[n].joint] +=
                d->lever[n].sign * w->r[8 * L + k][n] * o->force[8 * L + k];
}

/* The 16 MTUs in three passes, so that the force-length exponentials are
 * one batch (gaitF_exp_n), each pass by MTU type and then leg, so that a
 * type's constants are read once for both legs. Every value is computed by
 * the same operations as one MTU at a time, and each leg's torques are
 * summed in the same order (by MTU, then lever). */
void gaitM_eval(const gait_model *m, const gaitM_joints *j, const double *act,
                const double *lce, gaitM_out *o)
{
    mtu_terms w;
    int k, L, a;
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++) o->torque[L][a] = 0.0;
    for (k = 0; k < 8; k++) {
        double l[2];
        mtu_geometry(m, k, j, l, &w);
        for (L = 0; L < 2; L++) mtu_pass1(&m->spec.mtu[k], 8 * L + k, l[L], lce[8 * L + k], o, &w);
    }
    gaitF_exp_n(w.arg, o->fl, GAIT_NMUSCLE);
    for (k = 0; k < 8; k++) {
        for (L = 0; L < 2; L++) mtu_pass3(&m->spec.mtu[k], 8 * L + k, act[8 * L + k], &w, o);
        mtu_torques(&m->spec.mtu[k], k, &w, o);
    }
}

/* Activation derivative (model.md sec. 6). */
double gaitM_activation_rate(const gait_model *m, double u, double a)
{
    return (u - a) / m->spec.tau_act;
}

void gaitM_activation_rates(const gait_model *m, const double *u, const double *a, double *dadt)
{
    double tau = m->spec.tau_act;
    int i;
    for (i = 0; i < GAIT_NMUSCLE; i++) dadt[i] = (u[i] - a[i]) / tau;
}

/* Soft joint limits (model.md sec. 4): interior-angle bounds in degrees
 * (-1 = none) with stiffness and damping, from the spec (model.md: 2 N m/deg
 * and 0.2 N m s/deg). */
void gaitM_limits(const gait_spec *sp, const gaitM_joints *j, double torque[2][GAIT_NJ])
{
    const double *limit_lo_deg = sp->limit_lo, *limit_hi_deg = sp->limit_hi;
    const double *limit_k = sp->limit_k, *limit_c = sp->limit_c;
    int L, a;
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++) {
            double phi = j->phi[L][a], phid = j->phid[L][a], t = 0.0, d;
            if (limit_hi_deg[a] >= 0 && (d = phi - limit_hi_deg[a] * GAIT_DEG) > 0.0) {
                t = limit_k[a] * d + limit_c[a] * phid;
                t = t > 0.0 ? -t : 0.0;
            } else if (limit_lo_deg[a] >= 0 && (d = limit_lo_deg[a] * GAIT_DEG - phi) > 0.0) {
                t = limit_k[a] * d - limit_c[a] * phid;
                t = t > 0.0 ? t : 0.0;
            }
            torque[L][a] = t;
        }
}

double gaitM_metabolic(const gait_model *m, int i, double u, double a, double ln, double vce,
                       double force, double fce)
{
    const gait_spec *sp = &m->spec;
    const gait_mtu_spec *d = MTU(m, i);
    double mass = sp->muscle_density * d->fmax * d->lopt / sp->specific_tension, lam = d->slow;
    double g, act, maint, shorten = 0.0, work = 0.0, su, cu, sa, ca;
    double hp = 0.5 * GAIT_PI;
    if (ln < 0.5) g = 0.5;
    else if (ln < 1.0) g = ln;
    else if (ln < 1.5) g = 3.0 - 2.0 * ln;
    else g = 0.0;
    gaitF_sincos(hp * u, &su, &cu);
    gaitF_sincos(hp * a, &sa, &ca);
    act = mass * (sp->met_act_slow * lam * su + sp->met_act_fast * (1.0 - lam) * (1.0 - cu));
    maint = mass * g * (sp->met_maint_slow * lam * sa + sp->met_maint_fast * (1.0 - lam) * (1.0 - ca));
    if (vce < 0.0) {
        shorten = sp->met_shorten * force * -vce;
        work = fce * -vce;
    }
    return act + maint + shorten + work;
}
