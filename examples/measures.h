/*
 * measures.h - the measures gait papers report, computed by the tools from
 * the library's frames (issue 34; docs/cli.md, "gait eval"): each muscle's
 * metabolic power, the joints' mechanical power and their positive and
 * negative work per stride. The library's API gives the frame (moments,
 * rates, muscle states) and the model (gait_spec); nothing here changes it.
 *
 *   gm_muscle_metabolic  per-muscle metabolic power (W) of a frame: the
 *                        library's model (model.md sec. 10, Wang et al. 2012
 *                        as in SCONE), term for term, with libm's sin, cos
 *                        and exp instead of the library's own (so the sum
 *                        over the muscles is gait_frame.metabolic to
 *                        rounding, not to the bit)
 *   gm_joint_power       each joint's power (W): its net internal moment of
 *                        muscles and soft limits (gait_frame.moment: hip
 *                        extensor +, knee extensor +, ankle plantarflexor +)
 *                        times its rate in the same sense (extension and
 *                        plantarflexion +, so -qd): + when the joint's
 *                        moment does work on the body (ankle push-off),
 *                        - when it absorbs it. The devices' power (exo,
 *                        AFO) is not in it: gait_result.device_power
 *
 * Header only (static functions); no allocation.
 */
#ifndef GAIT_MEASURES_H
#define GAIT_MEASURES_H

#include <math.h>
#include "gait.h"

#define GM_NJOINT 6 /* hip_r knee_r ankle_r hip_l knee_l ankle_l (gait_frame.moment) */

static const char *const gm_joint_name[GM_NJOINT] = {"hip_r", "knee_r", "ankle_r",
                                                     "hip_l", "knee_l", "ankle_l"};
static const char *const gm_muscle_name[GAIT_NMUSCLE] = {
    "ILPSO_r", "GMAX_r", "HAMS_r", "RF_r", "VAS_r", "GAS_r", "SOL_r", "TA_r",
    "ILPSO_l", "GMAX_l", "HAMS_l", "RF_l", "VAS_l", "GAS_l", "SOL_l", "TA_l"};

/* Metabolic power (W) of each of the 16 MTUs at frame f of a run with the
 * model sp: activation and maintenance heat, shortening heat and the
 * contractile element's positive work. The contractile force is recovered
 * from the frame as the library computes it: f_SE = force / F_max, the
 * force-length, parallel and buffer elasticity at l_CE / l_opt, f_V =
 * (f_SE + f_BE) / (a f_L + f_PE) (floored at 1e-12), F_CE = F_max a f_L f_V. */
static void gm_muscle_metabolic(const gait_spec *sp, const gait_frame *f, double met[GAIT_NMUSCLE])
{
    const double hp = 2.0 * atan(1.0), ln_005 = log(0.05);
    int i;
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        const gait_mtu_spec *d = &sp->mtu[i % 8];
        double a = f->muscle_act[i], u = f->muscle_exc[i], ln = f->muscle_len[i];
        double vce = f->muscle_vel[i], force = f->muscle_force[i];
        double mass = sp->muscle_density * d->fmax * d->lopt / sp->specific_tension, lam = d->slow;
        double x = fabs((ln - 1.0) / 0.56), fl = exp(ln_005 * x * x * x), fpe = 0.0, fbe = 0.0;
        double fse = force / d->fmax, den, fv, fce, g, heat, shorten = 0.0, work = 0.0;
        if (ln > 1.0) fpe = ((ln - 1.0) / 0.56) * ((ln - 1.0) / 0.56);
        if (ln < 0.44) fbe = ((ln - 0.44) / 0.28) * ((ln - 0.44) / 0.28);
        den = a * fl + fpe;
        if (!(den > 1e-12)) den = 1e-12;
        fv = (fse + fbe) / den;
        fce = d->fmax * a * fl * fv;
        g = ln < 0.5 ? 0.5 : ln < 1.0 ? ln : ln < 1.5 ? 3.0 - 2.0 * ln : 0.0;
        heat = mass * (sp->met_act_slow * lam * sin(hp * u) +
                       sp->met_act_fast * (1.0 - lam) * (1.0 - cos(hp * u)));
        heat += mass * g * (sp->met_maint_slow * lam * sin(hp * a) +
                            sp->met_maint_fast * (1.0 - lam) * (1.0 - cos(hp * a)));
        if (vce < 0.0) {
            shorten = sp->met_shorten * force * -vce;
            work = fce * -vce;
        }
        met[i] = heat + shorten + work;
    }
}

/* Mechanical power (W) of each joint at frame f (gm_joint_name order). */
static void gm_joint_power(const gait_frame *f, double p[GM_NJOINT])
{
    int j;
    for (j = 0; j < GM_NJOINT; j++) p[j] = f->moment[j] * -f->qd[GAIT_Q_HIP_R + j];
}

/* Joint work over strides: feed gm_joints_add the power after every
 * accepted step (trapezoids between frames), gm_joints_stride at each
 * stride's end (counted if `analysed`), then read the means over the
 * counted strides: work_pos, work_neg (J per stride, >= 0 and <= 0), the
 * peak and the lowest power of each stride (W, averaged over the strides). */
typedef struct gm_joints {
    /* the open stride */
    double pos[GM_NJOINT], neg[GM_NJOINT], pmax[GM_NJOINT], pmin[GM_NJOINT];
    double t_prev, p_prev[GM_NJOINT];
    int have_prev, open;
    /* sums over the counted strides */
    int n;
    double sum_pos[GM_NJOINT], sum_neg[GM_NJOINT], sum_max[GM_NJOINT], sum_min[GM_NJOINT];
} gm_joints;

static void gm_joints_open(gm_joints *g)
{
    int j;
    for (j = 0; j < GM_NJOINT; j++) {
        g->pos[j] = g->neg[j] = 0.0;
        g->pmax[j] = -HUGE_VAL;
        g->pmin[j] = HUGE_VAL;
    }
    g->open = 1;
}

/* The power p at time t (after an accepted step). */
static void gm_joints_add(gm_joints *g, double t, const double p[GM_NJOINT])
{
    int j;
    if (g->open && g->have_prev && t > g->t_prev)
        for (j = 0; j < GM_NJOINT; j++) {
            double dt = t - g->t_prev, a = g->p_prev[j], b = p[j];
            g->pos[j] += 0.5 * dt * ((a > 0.0 ? a : 0.0) + (b > 0.0 ? b : 0.0));
            g->neg[j] += 0.5 * dt * ((a < 0.0 ? a : 0.0) + (b < 0.0 ? b : 0.0));
        }
    if (g->open)
        for (j = 0; j < GM_NJOINT; j++) {
            if (p[j] > g->pmax[j]) g->pmax[j] = p[j];
            if (p[j] < g->pmin[j]) g->pmin[j] = p[j];
        }
    for (j = 0; j < GM_NJOINT; j++) g->p_prev[j] = p[j];
    g->t_prev = t;
    g->have_prev = 1;
}

/* A stride ends at the last gm_joints_add's time (a right heel strike):
 * counted if analysed; the next one opens there. */
static void gm_joints_stride(gm_joints *g, int analysed)
{
    int j;
    if (g->open && analysed) {
        for (j = 0; j < GM_NJOINT; j++) {
            g->sum_pos[j] += g->pos[j];
            g->sum_neg[j] += g->neg[j];
            g->sum_max[j] += g->pmax[j];
            g->sum_min[j] += g->pmin[j];
        }
        g->n++;
    }
    gm_joints_open(g);
    /* the heel strike's own power starts the new stride's extremes */
    for (j = 0; j < GM_NJOINT; j++) g->pmax[j] = g->pmin[j] = g->p_prev[j];
}

#endif
