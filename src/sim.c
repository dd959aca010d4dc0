/*
 * sim.c - the simulation loop: the right-hand side of the 50-state ODE, the
 * initial state, the gait state machine (heel strike, toe-off debounce, late
 * swing), the 100 Hz objective samples and the objective of docs/model.md
 * section 11, the step API in the host's time (gait_sim_advance, frames at
 * given times from the dense output; docs/step.md), the ends of a run (a
 * budget stop apart from a fall) and gait_eval().
 *
 * State y: q[9], qdot[9], activation a[16], CE length l_CE[16] (m).
 * Events are evaluated at the end of accepted integrator steps only, so the
 * right-hand side is a pure function of (t, y) and the discrete state.
 * Reference: Dorn, Wang, Hicks & Delp 2015, PLoS ONE 10(4):e0121407.
 */
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "gait_internal.h"

#define Y_Q 0
#define Y_QD GAIT_NQ
#define Y_ACT (2 * GAIT_NQ)
#define Y_LCE (2 * GAIT_NQ + GAIT_NMUSCLE)

static const double sample_rate = 100.0;  /* Hz, objective samples */
static const double min_step_sample = 1e-3; /* s, shortest J_vel step */
static const double term_cap = 1e100;      /* bound on any accumulated term */
/* The fall height, the toe-off debounce, the joint-range stops (model.md
 * sec. 4) and the objective's weights and dead bands are the spec's
 * (gait_model.spec). */

/* gait events of one leg (env.locate_events) */
#define EV_HS 1  /* heel strike */
#define EV_LS 2  /* early -> late swing */
#define EV_OFF 4 /* stance foot leaves the ground (debounce starts) */
#define EV_ON 8  /* ... and touches again before it ends */
#define EV_TO 16 /* toe-off: the debounce has run out */

/* ------------------------------------------------------- right-hand side */

/* The devices' generalized forces (gait_spec's kinds, device.c, then the
 * caller's callback) into dev[GAIT_NQ]; 1 if there is any device. From
 * env.device_off_t on (when it is set, > 0) there is none: every device has
 * failed, its forces are 0 and so is its power (its events still run, so a
 * kind's state goes on as its sensors would; nothing reads it). */
static int device_forces(const gait_sim *s, const int mode[2], const double last_hs[2],
                         const gait_devstate *dst, double t, const double *q, const double *qd,
                         double dev[GAIT_NQ])
{
    int any = gaitX_any(&s->model.spec);
    memset(dev, 0, sizeof(double) * GAIT_NQ);
    if (s->env.device_off_t > 0.0 && t >= s->env.device_off_t) return 0;
    if (any) gaitX_forces(s, mode, last_hs, dst, t, q, dev);
    if (s->device) {
        gait_device_state ds;
        double extra[GAIT_NQ];
        int i;
        ds.t = t;
        ds.q = q;
        ds.qd = qd;
        ds.mode[0] = mode[0], ds.mode[1] = mode[1];
        ds.last_hs[0] = last_hs[0], ds.last_hs[1] = last_hs[1];
        memset(extra, 0, sizeof extra);
        s->device(&ds, s->device_user, extra);
        for (i = 0; i < GAIT_NQ; i++) dev[i] += extra[i];
        any = 1;
    }
    return any;
}

/* The right-hand side with the controller's gait state given; the
 * derivative into dy (o->dy, or the integrator's own vector). */
static void rhs_eval(const gait_sim *s, const int mode[2], const double last_hs[2],
                     const double th_to[2], const gait_devstate *dst, double t, const double *y,
                     gaitE_eval_out *o, double *dy)
{
    const gait_model *m = &s->model;
    const double *q = y + Y_Q, *qd = y + Y_QD, *act = y + Y_ACT, *lce = y + Y_LCE;
    double fworld[GAIT_NSPHERE][2], fext[GAIT_NBODY][3], tau[GAIT_NQ];
    int i, L, a;

    gaitK_kinematics(m, q, qd, &o->kin);

    /* contact: forces on the feet, through their COM plus a couple */
    o->ntouch = gaitC_contact_terrain(m, &s->env.terrain, &o->kin, o->cforce, o->cpoint, fworld,
                                      o->cground, NULL);
    memset(fext, 0, sizeof fext);
    for (i = 0; i < GAIT_NSPHERE; i++) {
        int b = m->point_body[m->sphere_point[i]];
        double com[2];
        if (o->cforce[i][1] <= 0.0) continue;
        gaitK_point_pos(&o->kin, b, m->body_com[b], com);
        fext[b][0] += fworld[i][0];
        fext[b][1] += fworld[i][1];
        fext[b][2] += (o->cpoint[i][0] - com[0]) * fworld[i][1] -
                      (o->cpoint[i][1] - com[1]) * fworld[i][0];
    }

    /* muscles, limits and controller */
    gaitM_joints_from_kin(q, qd, &o->kin, &o->jnt);
    gaitM_limits(&m->spec, &o->jnt, o->limit);
    gaitM_eval(m, &o->jnt, act, lce, &o->mus);
    gaitR_excitations_in(s, mode, last_hs, th_to, t, o->u);

    /* a torque increasing phi is minus the generalized force (model.md sec. 1) */
    tau[GAIT_Q_X] = tau[GAIT_Q_Y] = tau[GAIT_Q_LEAN] = 0.0;
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++)
            tau[GAIT_Q_HIP_R + 3 * L + a] = -(o->mus.torque[L][a] + o->limit[L][a]);

    /* devices on the joints (gait_spec's kinds, gait_sim_set_device) */
    if (device_forces(s, mode, last_hs, dst, t, q, qd, o->dev))
        for (i = 0; i < GAIT_NQ; i++) tau[i] += o->dev[i];

    /* a push on the trunk through its COM (gait_env.push_*); none by default */
    if ((s->env.push_fx != 0.0 || s->env.push_fy != 0.0) && t >= s->env.push_start &&
        t < s->env.push_start + s->env.push_duration) {
        fext[GAIT_BODY_TRUNK][0] += s->env.push_fx;
        fext[GAIT_BODY_TRUNK][1] += s->env.push_fy;
    }

    gaitK_aba(m, &o->kin, qd, tau, (const double(*)[3])fext, 1, dy + Y_QD);
    for (i = 0; i < GAIT_NQ; i++) dy[Y_Q + i] = qd[i];
    gaitM_activation_rates(m, o->u, act, dy + Y_ACT);
    for (i = 0; i < GAIT_NMUSCLE; i++) dy[Y_LCE + i] = o->mus.vce[i];
}

void gaitE_rhs_eval(const gait_sim *s, double t, const double *y, gaitE_eval_out *o)
{
    rhs_eval(s, s->mode, s->last_hs, s->th_to, &s->dev, t, y, o, o->dy);
}

void gaitE_rhs_eval_step(const gait_sim *s, double t, const double *y, gaitE_eval_out *o)
{
    rhs_eval(s, s->step_mode, s->step_last_hs, s->step_th_to, &s->step_dev, t, y, o, o->dy);
}

/* The integrator's derivative: gaitE_rhs_eval's, written straight into dydt
 * (o.dy is left unset). */
static int rhs(double t, const double *y, double *dydt, void *user)
{
    const gait_sim *s = (const gait_sim *)user;
    gaitE_eval_out o;
    rhs_eval(s, s->mode, s->last_hs, s->th_to, &s->dev, t, y, &o, dydt);
    return 0;
}

/* ---------------------------------------------------------------- helpers */

static double fwd(const gait_model *m, const double v[2])
{
    return v[0] * m->ground_t[0] + v[1] * m->ground_t[1];
}

static double Q(double d, double e)
{
    double r = fabs(d) > e ? d * d : 0.0;
    return r < term_cap ? r : term_cap;
}

static double capped(double x)
{
    return gaitF_isfinite(x) && x < term_cap ? x : term_cap;
}

/* x's exponent field plus one (gaitF_isfinite's test from the bits, inlined
 * for the loops below): it carries into bit 63 only for Inf and NaN, so an
 * OR of these over many values has bit 63 set iff one is not finite. */
static uint64_t exp_carry(double x)
{
    const uint64_t exponent = UINT64_C(0x7ff0000000000000), one = UINT64_C(0x0010000000000000);
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    return (bits & exponent) + one;
}

/* 1 if what frames show of a state is finite: the bodies' angles, positions
 * and velocities, the COM, the head point and the sensor signals (muscle
 * forces and lengths among them). A finite state can overflow in these (a
 * start 1e308 m above the ground has an infinite COM), and the integrator
 * checks only the state and its derivative. */
static int derived_finite(const gait_model *m, const gaitK_kin *k, const double com[2],
                          const double comv[2], const double *sig)
{
    double head[2], headv[2];
    uint64_t acc = 0;
    int b, i;
    gaitK_point(k, m->point_body[GAIT_PT_HEAD], m->point_local[GAIT_PT_HEAD], head, headv);
    for (b = 0; b < GAIT_NBODY; b++)
        acc |= exp_carry(k->th[b]) | exp_carry(k->w[b]) | exp_carry(k->org[b][0]) |
               exp_carry(k->org[b][1]) | exp_carry(k->org_v[b][0]) | exp_carry(k->org_v[b][1]);
    for (i = 0; i < 2; i++)
        acc |= exp_carry(com[i]) | exp_carry(comv[i]) | exp_carry(head[i]) | exp_carry(headv[i]);
    for (i = 0; i < GAIT_NSIGNAL; i++) acc |= exp_carry(sig[i]);
    return !(acc >> 63);
}

/* A budget status of the integrator (the run was stopped, it did not fail). */
static int is_budget(int status)
{
    return status == GAIT_EMAXSTEPS || status == GAIT_EMAXEVALS || status == GAIT_EHMIN;
}

/* A budget of 0 in gait_env (gait.h): per simulated second the larger of
 * `rate` and per_step / h_max (so that a small h_max, which needs 1 / h_max
 * steps a second, gets twice that), times the duration (at least 0.01 s),
 * rounded up, at most LONG_MAX. */
static long auto_budget(long budget, double rate, double per_step, const gait_env *env)
{
    double per_s = per_step / env->h_max, b;
    if (budget > 0) return budget;
    if (per_s < rate) per_s = rate;
    b = ceil(per_s * (env->duration > 0.01 ? env->duration : 0.01));
    return b < (double)LONG_MAX ? (long)b : LONG_MAX;
}

/* State at time t within the last accepted step (its callers ask for times
 * in it; one before it, which cannot happen, gets the step's start). */
static void state_at(const gait_sim *s, double t, double *y)
{
    if (t >= s->ode.t) memcpy(y, s->ode.y, sizeof(double) * GAIT_NSTATE);
    else if (gait_ode_dense(&s->ode, t, y) != GAIT_OK)
        memcpy(y, s->ode.dense[0], sizeof(double) * GAIT_NSTATE);
}

static double com_forward(const gait_model *m, const double *y)
{
    double c[2];
    gait_com(m, y + Y_Q, y + Y_QD, c, NULL);
    return fwd(m, c);
}

/* Metabolic power (W) and hyperextension penalty of an evaluated state. */
static void effort_terms(const gait_model *m, const gaitE_eval_out *o, const double *y,
                         double *met, double *hpe)
{
    int i, L, a;
    *met = 0.0;
    *hpe = 0.0;
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        double act = y[Y_ACT + i];
        double fce = gaitM_fmax(m, i) * act * o->mus.fl[i] * o->mus.fv[i];
        *met += gaitM_metabolic(m, i, o->u[i], act, o->mus.lnorm[i], o->mus.vce[i],
                                o->mus.force[i], fce);
    }
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++) *hpe += o->limit[L][a] * o->limit[L][a];
}

/* One 100 Hz objective sample at time t (model.md sec. 11). */
static void take_sample(gait_sim *s, double t, const double *y)
{
    const gait_model *m = &s->model;
    gaitE_eval_out o;
    double hv[2], cv[2], met, hpe;
    gaitE_rhs_eval(s, t, y, &o);
    gaitK_point(&o.kin, m->point_body[GAIT_PT_HEAD], m->point_local[GAIT_PT_HEAD], NULL, hv);
    gaitK_com(m, &o.kin, NULL, cv);
    effort_terms(m, &o, y, &met, &hpe);
    s->jhead_sum += Q(fwd(m, hv) - fwd(m, cv), m->spec.head_tol);
    s->effort_sum += capped(met + m->spec.w_hpe * hpe);
    s->met_sum += capped(met);
    s->hpe_sum += capped(hpe);
    {   /* devices' mechanical power (not charged to J_effort) */
        double pw = 0.0;
        int i;
        for (i = 0; i < GAIT_NQ; i++) pw += o.dev[i] * y[Y_QD + i];
        s->dev_sum += pw;
        s->dev_pos_sum += pw > 0.0 ? pw : 0.0;
    }
    s->nsample++;
}

/* Closes the current J_vel step at time t (COM forward position x). */
static void close_step(gait_sim *s, double t, double x)
{
    double dt = t - s->step_t0;
    if (dt >= min_step_sample) {
        s->jvel_sum += Q((x - s->step_x0) / dt - s->env.target_speed, s->model.spec.vel_tol);
        s->jvel_n++;
    }
    s->step_t0 = t;
    s->step_x0 = x;
}

static void finish(gait_sim *s, int reason, int status)
{
    s->end_step_t0 = s->step_t0; /* for gait_sim_extend */
    s->end_step_x0 = s->step_x0;
    s->end_jvel_sum = s->jvel_sum;
    s->end_jvel_n = s->jvel_n;
    s->end_reason = reason;
    s->end_status = status;
    s->t_end = s->ode.t;
    close_step(s, s->ode.t, com_forward(&s->model, s->ode.y));
}

/* Iterations of the start's placement on a terrain (on an incline, moving
 * the walker up moves its spheres along the profile too). */
#define PLACE_ITER 4

/* Sets the initial state y from the design vector (model.md sec. 9.1). */
static void initial_state(const gait_model *m, const gait_terrain *tr, const double *p, double *y)
{
    double zero[GAIT_NQ] = {0}, lmtu[GAIT_NMUSCLE], lowest = 1e300, c[GAIT_NSPHERE][2];
    gaitM_joints j;
    int i, it;
    memset(y, 0, sizeof(double) * GAIT_NSTATE);
    y[GAIT_Q_X] = p[P_Q0];
    for (i = 2; i < GAIT_NQ; i++) y[i] = p[P_Q0 + i];
    for (i = 0; i < GAIT_NQ; i++) y[Y_QD + i] = p[P_QD0 + i];
    /* y(0) puts the lowest point of the lowest sphere at the clearance */
    for (i = 0; i < GAIT_NSPHERE; i++) {
        gait_point(m, y, zero, m->sphere_point[i], c[i], NULL);
        if (c[i][0] * m->ground_n[0] + c[i][1] * m->ground_n[1] < lowest)
            lowest = c[i][0] * m->ground_n[0] + c[i][1] * m->ground_n[1];
    }
    y[GAIT_Q_Y] = (p[P_Q0 + 1] + m->sphere_radius - lowest) / m->ground_n[1];
    /* on a terrain, the gap along n between each centre and the profile
     * under it (docs/terrain.md): y solves min_i (w_i(y) - h(u_i(y))) =
     * r + clearance, where raising the walker by y adds y n_y to w_i and
     * y t_y to u_i (a fixed point; one pass at incline 0) */
    for (it = 0; tr->kind != GAIT_TERRAIN_FLAT && it < PLACE_ITER; it++) {
        lowest = 1e300;
        for (i = 0; i < GAIT_NSPHERE; i++) {
            double u = c[i][0] * m->ground_t[0] + c[i][1] * m->ground_t[1] + y[GAIT_Q_Y] * m->ground_t[1];
            double g = c[i][0] * m->ground_n[0] + c[i][1] * m->ground_n[1] - gaitT_height(tr, u, NULL);
            if (g < lowest) lowest = g;
        }
        y[GAIT_Q_Y] = (p[P_Q0 + 1] + m->sphere_radius - lowest) / m->ground_n[1];
    }
    /* GH2010 muscle start: a = 0.01, tendon at slack length */
    gaitM_joints_from_q(y, y + Y_QD, &j);
    gaitM_lengths(m, &j, lmtu);
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        double l = lmtu[i] - gaitM_lslack(m, i), lmin = 0.1 * gaitM_lopt(m, i);
        y[Y_ACT + i] = 0.01;
        y[Y_LCE + i] = l > lmin ? l : lmin;
    }
}

/* The part of the right-hand side the events need: kinematics, contact and
 * joint angles (o->kin, o->cforce, o->cpoint, o->jnt). */
static void event_eval(const gait_sim *s, const double *y, gaitE_eval_out *o)
{
    const gait_model *m = &s->model;
    double fworld[GAIT_NSPHERE][2];
    gaitK_kinematics(m, y + Y_Q, y + Y_QD, &o->kin);
    o->ntouch = gaitC_contact_terrain(m, &s->env.terrain, &o->kin, o->cforce, o->cpoint, fworld,
                                      o->cground, NULL);
    gaitM_joints_from_kin(y + Y_Q, y + Y_QD, &o->kin, &o->jnt);
}

/* Which feet touch (either sphere with F_n > 0) and ankle positions along t. */
static void foot_state(const gait_model *m, const gaitE_eval_out *o, int touch[2],
                       double ankle[2])
{
    int L;
    for (L = 0; L < 2; L++) {
        touch[L] = o->cforce[2 * L][1] > 0.0 || o->cforce[2 * L + 1][1] > 0.0;
        ankle[L] = fwd(m, o->kin.org[L ? GAIT_BODY_FOOT_L : GAIT_BODY_FOOT_R]);
    }
}

/* Start-up rules of model.md sec. 8. */
static void initial_modes(gait_sim *s)
{
    gaitE_eval_out o;
    int touch[2], L;
    double ankle[2];
    event_eval(s, s->ode.y, &o);
    foot_state(&s->model, &o, touch, ankle);
    for (L = 0; L < 2; L++) {
        s->mode[L] = touch[L] ? GAIT_MODE_STANCE : GAIT_MODE_EARLY_SWING;
        s->th_to[L] = s->ode.y[GAIT_Q_LEAN];
        s->off_since[L] = -1.0;
        s->last_hs[L] = touch[L] ? -1.0 : -3.0;
    }
    if (touch[0] && touch[1]) s->last_hs[ankle[0] < ankle[1] ? 0 : 1] = -2.0;
}

/* ------------------------------------------------------------------- API */

/* Keeps the gait state the next step is integrated with, for frames inside
 * it once its events have changed the state. */
static void keep_step_state(gait_sim *s)
{
    memcpy(s->step_mode, s->mode, sizeof s->step_mode);
    memcpy(s->step_last_hs, s->last_hs, sizeof s->step_last_hs);
    memcpy(s->step_th_to, s->th_to, sizeof s->step_th_to);
    s->step_dev = s->dev;
}

/* The finished state of a failed init: a valid model and env, so that
 * gait_sim_frame stays finite and gait_sim_result reports GAIT_EINVAL. */
static int init_failed(gait_sim *s)
{
    memset(s, 0, sizeof *s);
    s->magic = GAIT_SIM_MAGIC;
    gait_env_default(&s->env);
    gait_model_init(&s->model, 0.0, 0.0);
    s->ode.n = GAIT_NSTATE;
    s->end_reason = GAIT_END_INTEGRATOR;
    s->end_status = GAIT_EINVAL;
    return GAIT_EINVAL;
}

int gait_sim_init(gait_sim *s, const double *params, const gait_env *env)
{
    return gait_sim_init_spec(s, params, env, NULL);
}

int gait_sim_init_spec(gait_sim *s, const double *params, const gait_env *env,
                       const gait_spec *spec)
{
    gait_spec specc;
    double p[GAIT_NPARAM];
    gait_ode_options opt;
    size_t env_end = offsetof(gait_sim, env) + sizeof s->env;
    int i, st;
    if (!s) return GAIT_EINVAL;
    if (!params) return init_failed(s);
    /* copy first: params, env and spec may point into *s (re-initialisation).
     * The env (2 kB with its terrain) is moved straight into its place, not
     * copied through the stack (memmove: it may overlap), and the rest of
     * *s is cleared around it */
    if (spec) specc = *spec;
    else gait_spec_default(&specc);
    memcpy(p, params, sizeof p);
    params = p;
    if (!env) gait_env_default(&s->env);
    else if (env != &s->env) memmove(&s->env, env, sizeof s->env);
    env = &s->env;
    if (gait_env_check(env) != GAIT_OK) return init_failed(s);
    for (i = 0; i < GAIT_NPARAM; i++)
        if (!gaitF_isfinite(params[i])) return init_failed(s);
    memset(s, 0, offsetof(gait_sim, env));
    memset((char *)s + env_end, 0, sizeof *s - env_end);
    if (gait_spec_check(&specc) != GAIT_OK) return init_failed(s);
    if (gait_model_init_spec(&s->model, &specc, env->incline, env->load) != GAIT_OK)
        return init_failed(s);
    s->magic = GAIT_SIM_MAGIC;
    memcpy(s->param, params, sizeof s->param);

    /* initial state and the sensor history at t = 0 */
    initial_state(&s->model, &s->env.terrain, params, s->ode.y);
    s->ode.n = GAIT_NSTATE;
    gaitD_signals(&s->model, s->ode.y, s->hist[0]);
    memcpy(s->head_sig, s->hist[0], sizeof s->head_sig);
    memcpy(s->sig0, s->hist[0], sizeof s->sig0);
    s->hist_count = 1;
    s->head_t = 0.0;
    initial_modes(s);
    gaitX_init(s);
    keep_step_state(s);
    s->x0 = s->step_x0 = com_forward(&s->model, s->ode.y);
    s->end_reason = GAIT_END_NONE;
    s->end_status = GAIT_OK;

    gait_ode_options_default(&opt);
    opt.rtol = env->rtol;
    opt.atol = env->atol;
    opt.h_init = env->h_init;
    opt.h_min = env->h_min;
    opt.h_max = env->h_max;
    opt.max_steps = auto_budget(env->max_steps, (double)GAIT_STEPS_PER_S, 2.0, env);
    opt.max_evals = auto_budget(env->max_evals, (double)GAIT_EVALS_PER_S, 12.0, env);
    opt.method = (int)env->integrator;
    if (opt.method == GAIT_ODE_RKC && opt.h_max > GAIT_RKC_H_MAX && !env->locate_events) {
        opt.h_max = GAIT_RKC_H_MAX;
        if (opt.h_init > opt.h_max) opt.h_init = opt.h_max;
        if (opt.h_min > opt.h_max) opt.h_min = opt.h_max;
    }
    {
        double y0[GAIT_NSTATE];
        memcpy(y0, s->ode.y, sizeof y0);
        st = gait_ode_init(&s->ode, &opt, GAIT_NSTATE, 0.0, y0, rhs, s);
    }
    if (st != GAIT_OK) {
        /* the options passed gait_env_check, so EINVAL means a y0 that is
         * not finite (a finite but huge parameter vector) */
        s->end_reason = GAIT_END_INTEGRATOR;
        s->end_status = st == GAIT_EINVAL ? GAIT_ENONFINITE : st;
        s->t_end = 0.0;
        return GAIT_OK;
    }
    {
        gaitE_eval_out o;
        double com[2], comv[2];
        event_eval(s, s->ode.y, &o);
        gaitK_com(&s->model, &o.kin, com, comv);
        if (!derived_finite(&s->model, &o.kin, com, comv, s->head_sig)) {
            s->end_reason = GAIT_END_INTEGRATOR;
            s->end_status = GAIT_ENONFINITE;
            s->t_end = 0.0;
            return GAIT_OK;
        }
    }
    take_sample(s, 0.0, s->ode.y);
    return GAIT_OK;
}

/* The COM's height above the ground under it: above the incline's line,
 * vertically, less the terrain's height at the COM's distance along the
 * incline, made vertical (h / cos a; docs/terrain.md). */
static double com_height(const gait_sim *s, const double com[2])
{
    const gait_model *m = &s->model;
    double above = com[1] - com[0] * gaitF_tan(m->incline);
    if (s->env.terrain.kind == GAIT_TERRAIN_FLAT) return above;
    return above - gaitT_height(&s->env.terrain, fwd(m, com), NULL) / m->ground_t[0];
}

/* Samples, history and events after an accepted step (t0, t1]. */
static void after_step(gait_sim *s)
{
    const gait_model *m = &s->model;
    double t1 = s->ode.t, y[GAIT_NSTATE], ankle[2], com[2], comv[2], x;
    gaitE_eval_out o;
    int touch[2], L, a;

    /* objective samples with the modes that held during the step */
    for (;;) {
        double ts = (double)s->nsample / sample_rate;
        if (ts > t1) break;
        state_at(s, ts, y);
        take_sample(s, ts, y);
    }
    /* sensor history on the fixed grid, then the exact value at t1 */
    for (;;) {
        double tg = (double)s->hist_count * GAIT_DELAY_DT;
        if (tg > t1) break;
        state_at(s, tg, y);
        gaitD_signals(m, y, s->hist[s->hist_count % GAIT_DELAY_CAP]);
        s->hist_count++;
    }
    gaitD_signals(m, s->ode.y, s->head_sig);
    s->head_t = t1;

    /* a state whose derived positions overflow, then the fall and the
     * joint-range stop */
    event_eval(s, s->ode.y, &o);
    gaitK_com(m, &o.kin, com, comv);
    if (!derived_finite(m, &o.kin, com, comv, s->head_sig)) {
        finish(s, GAIT_END_INTEGRATOR, GAIT_ENONFINITE);
        return;
    }
    if (com_height(s, com) < m->spec.fall_height) {
        finish(s, GAIT_END_FALL, GAIT_OK);
        return;
    }
    for (L = 0; L < 2; L++) {
        const double *phi = o.jnt.phi[L];
        if (phi[GAIT_J_ANKLE] < m->spec.range_ankle_lo * GAIT_DEG ||
            phi[GAIT_J_ANKLE] > m->spec.range_ankle_hi * GAIT_DEG ||
            phi[GAIT_J_KNEE] > m->spec.range_knee_hi * GAIT_DEG ||
            phi[GAIT_J_HIP] > m->spec.range_hip_hi * GAIT_DEG) {
            finish(s, GAIT_END_RANGE, GAIT_OK);
            return;
        }
    }

    /* gait events (model.md sec. 8-9) */
    foot_state(m, &o, touch, ankle);
    x = fwd(m, com);
    for (L = 0; L < 2; L++) {
        int forced = s->ev_forced[L];
        a = 1 - L;
        s->ev_forced[L] = 0;
        if (s->mode[L] != GAIT_MODE_STANCE) {
            if ((touch[L] && ankle[L] > ankle[a]) || (forced & EV_HS)) {
                s->mode[L] = GAIT_MODE_STANCE;
                gaitX_heel_strike(s, L, t1);
                s->last_hs[L] = t1;
                s->off_since[L] = -1.0;
                s->heel_strikes[L]++;
                close_step(s, t1, x);
            } else if (s->mode[L] == GAIT_MODE_EARLY_SWING &&
                       (ankle[L] - x > s->param[P_D_SWING] || (forced & EV_LS))) {
                s->mode[L] = GAIT_MODE_LATE_SWING;
            }
        } else if ((touch[L] && !(forced & (EV_OFF | EV_TO))) || (forced & EV_ON)) {
            s->off_since[L] = -1.0;
        } else {
            if (s->off_since[L] < 0.0) s->off_since[L] = t1;
            if (t1 - s->off_since[L] >= m->spec.toe_off_debounce || (forced & EV_TO)) {
                s->mode[L] = GAIT_MODE_EARLY_SWING;
                s->th_to[L] = gaitD_read(s, GAIT_SIG_LEAN, t1 - gaitD_delay(m, GAIT_SIG_LEAN));
                s->off_since[L] = -1.0;
            }
        }
    }
    gaitX_step_end(s, (const double(*)[2])o.cforce); /* the clutch-spring's engagement and release */
    if (t1 >= s->env.duration) finish(s, GAIT_END_TIME, GAIT_OK);
}

/* --------------------------------------------- events inside the step */

/* env.locate_events (docs/stability.md): the gait events of one leg that a
 * state y at time t would fire with the sim's current gait state, as bits;
 * the same conditions as after_step's. */
static int leg_events(const gait_sim *s, int L, double t, const double *y)
{
    gaitE_eval_out o;
    int touch[2], ev = 0;
    double ankle[2], com[2];
    event_eval(s, y, &o);
    foot_state(&s->model, &o, touch, ankle);
    if (s->mode[L] != GAIT_MODE_STANCE) {
        if (touch[L] && ankle[L] > ankle[1 - L]) ev |= EV_HS;
        else if (s->mode[L] == GAIT_MODE_EARLY_SWING) {
            gaitK_com(&s->model, &o.kin, com, NULL);
            if (ankle[L] - fwd(&s->model, com) > s->param[P_D_SWING]) ev |= EV_LS;
        }
    } else if (s->off_since[L] < 0.0) {
        if (!touch[L]) ev |= EV_OFF;
    } else if (touch[L]) {
        ev |= EV_ON;
    } else if (t - s->off_since[L] >= s->model.spec.toe_off_debounce) {
        ev |= EV_TO;
    }
    return ev;
}

/* The first time in (t0, t1] at which leg L's events `ev` hold, by
 * bisection on the dense output (they do not at t0: they would have fired
 * there). */
static double event_time(const gait_sim *s, int L, int ev, double t0, double t1)
{
    double y[GAIT_NSTATE];
    int k;
    if (ev & EV_TO) {
        double t_to = s->off_since[L] + s->model.spec.toe_off_debounce;
        return t_to > t0 ? t_to : t1;
    }
    for (k = 0; k < 60 && t1 - t0 > 1e-12; k++) {
        double tm = 0.5 * (t0 + t1);
        state_at(s, tm, y);
        if (leg_events(s, L, tm, y) & ev) t1 = tm;
        else t0 = tm;
    }
    return t1;
}

/* After an accepted step [t0, t1]: if an event falls inside it, takes the
 * step again from t0 to the event's time, so that the event is at a step
 * end, and marks it to fire there (ev_forced). Returns the integrator's
 * status of the step taken again (GAIT_OK if none). */
static int locate_events(gait_sim *s)
{
    double t0 = s->ode.t_prev, t1 = s->ode.t, te = t1, t_ev[2];
    int L, ev[2], first[2] = {0, 0}, st;
    long steps, rejected, evals;
    for (L = 0; L < 2; L++) {
        ev[L] = leg_events(s, L, t1, s->ode.y);
        t_ev[L] = ev[L] ? event_time(s, L, ev[L], t0, t1) : t1;
        if (t_ev[L] < te) te = t_ev[L];
    }
    if (!(te < t1)) return GAIT_OK;
    for (L = 0; L < 2; L++)
        if (ev[L] && t_ev[L] == te) first[L] = ev[L];
    /* the step again, cut at te; the discarded step's work is counted */
    steps = s->ode.steps - s->ode_prev.steps;
    rejected = s->ode.rejected - s->ode_prev.rejected;
    evals = s->ode.evals - s->ode_prev.evals;
    s->ode = s->ode_prev;
    s->ode.rejected += steps + rejected;
    s->ode.evals += evals;
    st = gait_ode_step(&s->ode, rhs, s, te);
    if (st == GAIT_OK && s->ode.t == te)
        for (L = 0; L < 2; L++) s->ev_forced[L] = first[L];
    return st;
}

/* 1 if the gait state that the right-hand side reads changed. */
static int gait_state_changed(const gait_sim *s)
{
    return memcmp(s->mode, s->step_mode, sizeof s->mode) != 0 ||
           memcmp(s->last_hs, s->step_last_hs, sizeof s->last_hs) != 0 ||
           memcmp(s->th_to, s->step_th_to, sizeof s->th_to) != 0 ||
           memcmp(&s->dev, &s->step_dev, sizeof s->dev) != 0;
}

/* 1 for a sim that gait_sim_init has set up (not NULL, not zero-filled). */
static int sim_ok(const gait_sim *s)
{
    return s && s->magic == GAIT_SIM_MAGIC;
}

int gait_sim_step(gait_sim *s)
{
    int st;
    if (!sim_ok(s)) return GAIT_EINVAL;
    if (s->end_reason != GAIT_END_NONE) return GAIT_EDONE;
    keep_step_state(s);
    if (s->env.locate_events) s->ode_prev = s->ode;
    st = gait_ode_step(&s->ode, rhs, s, s->env.duration);
    if (st == GAIT_OK && s->env.locate_events) st = locate_events(s);
    if (st != GAIT_OK) {
        finish(s, is_budget(st) ? GAIT_END_BUDGET : GAIT_END_INTEGRATOR, st);
        return GAIT_EDONE;
    }
    after_step(s);
    /* the derivative at the step end with the new gait state (the next
     * step's first stage), where events changed it */
    if (s->env.locate_events && s->end_reason == GAIT_END_NONE && gait_state_changed(s)) {
        rhs(s->ode.t, s->ode.y, s->ode.f, s);
        s->ode.evals++;
    }
    return s->end_reason == GAIT_END_NONE ? GAIT_OK : GAIT_EDONE;
}

/* What gait_eval returns for a finished sim: the budget's status, GAIT_EINVAL
 * after a failed init, else GAIT_OK. */
static int end_return(const gait_sim *s)
{
    if (s->end_reason == GAIT_END_BUDGET) return s->end_status;
    if (s->end_reason == GAIT_END_INTEGRATOR && s->end_status == GAIT_EINVAL) return GAIT_EINVAL;
    return GAIT_OK;
}

/* The number of 100 Hz objective samples a run of the given duration takes
 * (t = k / sample_rate <= duration, as after_step computes them). */
static double samples_in(double duration)
{
    double k = floor(duration * sample_rate);
    while ((k + 1.0) / sample_rate <= duration) k += 1.0;
    while (k > 0.0 && k / sample_rate > duration) k -= 1.0;
    return k + 1.0;
}

double gait_sim_bound(const gait_sim *s)
{
    double n;
    if (!sim_ok(s)) return GAIT_OBJECTIVE_INVALID;
    if (s->end_reason != GAIT_END_NONE) {
        gait_result r;
        gait_sim_result(s, &r);
        return r.objective;
    }
    /* the same operations as gait_sim_result's with J_fail = J_vel = 0 and
     * the final sample count: each is monotone, so this is <= the final R */
    n = samples_in(s->env.duration);
    return s->model.spec.w_head * (s->jhead_sum / n) + s->effort_sum / (s->model.total_mass * n);
}

int gait_sim_run(gait_sim *s)
{
    if (!sim_ok(s)) return GAIT_EINVAL;
    while (gait_sim_step(s) == GAIT_OK) {}
    return end_return(s);
}

/* 1 if the finite time t is not before lo (kept after the finiteness test). */
static int not_before(double t, double lo)
{
    GAIT_STRICT_FP
    return t >= lo;
}

int gait_sim_advance(gait_sim *s, double t)
{
    if (!sim_ok(s) || !gaitF_isfinite(t)) return GAIT_EINVAL;
    if (!not_before(t, s->t_advance)) return GAIT_ETIME;
    s->t_advance = t;
    while (s->end_reason == GAIT_END_NONE && s->ode.t < t) gait_sim_step(s);
    return s->end_reason == GAIT_END_NONE ? GAIT_OK : GAIT_EDONE;
}

void gaitE_set_duration(gait_sim *s, double duration)
{
    s->env.duration = duration;
    s->ode.opt.max_steps = auto_budget(s->env.max_steps, (double)GAIT_STEPS_PER_S, 2.0, &s->env);
    s->ode.opt.max_evals = auto_budget(s->env.max_evals, (double)GAIT_EVALS_PER_S, 12.0, &s->env);
}

int gait_sim_extend(gait_sim *s, double duration)
{
    if (!sim_ok(s) || !gaitF_isfinite(duration)) return GAIT_EINVAL;
    if (!not_before(duration, s->env.duration) || duration == s->env.duration ||
        duration > 3600.0)
        return GAIT_EINVAL;
    if (s->end_reason != GAIT_END_TIME) return GAIT_EDONE;
    gaitE_set_duration(s, duration);
    s->step_t0 = s->end_step_t0;
    s->step_x0 = s->end_step_x0;
    s->jvel_sum = s->end_jvel_sum;
    s->jvel_n = s->end_jvel_n;
    s->end_reason = GAIT_END_NONE;
    s->end_status = GAIT_OK;
    s->t_end = 0.0;
    return GAIT_OK;
}

int gait_sim_set_device(gait_sim *s, gait_device_fn fn, void *user)
{
    if (!sim_ok(s) || s->ode.steps != 0 || s->ode.rejected != 0 || s->ode.t != 0.0)
        return GAIT_EINVAL;
    s->device = fn;
    s->device_user = fn ? user : NULL;
    if (s->end_reason != GAIT_END_NONE) return GAIT_OK;
    /* what gait_sim_init computed with the right-hand side: the slope the
     * first step starts from, and the objective's sample at t = 0 */
    rhs(s->ode.t, s->ode.y, s->ode.f, s);
    s->ode.evals++;
    s->jhead_sum = s->effort_sum = s->met_sum = s->hpe_sum = 0.0;
    s->dev_sum = s->dev_pos_sum = 0.0;
    s->nsample = 0;
    take_sample(s, 0.0, s->ode.y);
    return GAIT_OK;
}

double gait_sim_time(const gait_sim *s) { return sim_ok(s) ? s->ode.t : 0.0; }

int gait_sim_done(const gait_sim *s) { return !sim_ok(s) || s->end_reason != GAIT_END_NONE; }

/* 1 if every double of the frame is finite. */
static int frame_finite(const gait_frame *f)
{
    uint64_t acc = exp_carry(f->t) | exp_carry(f->metabolic);
    int i;
    for (i = 0; i < GAIT_NQ; i++) acc |= exp_carry(f->q[i]) | exp_carry(f->qd[i]);
    for (i = 0; i < 6; i++) acc |= exp_carry(f->moment[i]) | exp_carry(f->limit_torque[i]);
    for (i = 0; i < GAIT_NMUSCLE; i++)
        acc |= exp_carry(f->muscle_force[i]) | exp_carry(f->muscle_act[i]) |
               exp_carry(f->muscle_exc[i]) | exp_carry(f->muscle_len[i]) |
               exp_carry(f->muscle_vel[i]);
    for (i = 0; i < 2; i++)
        acc |= exp_carry(f->grf[i][0]) | exp_carry(f->grf[i][1]) | exp_carry(f->com[i]) |
               exp_carry(f->com_vel[i]) | exp_carry(f->head_vel[i]);
    return !(acc >> 63);
}

/* The frame of state y at time t, with the gait state of the last step
 * (inside it) or the current one (at its end). */
static void frame_of(const gait_sim *s, double t, const double *y, int inside, gait_frame *f)
{
    const gait_model *m = &s->model;
    gaitE_eval_out o;
    double hpe;
    int i, L, a;
    memset(f, 0, sizeof *f);
    f->t = t;
    if (inside) gaitE_rhs_eval_step(s, t, y, &o);
    else gaitE_rhs_eval(s, t, y, &o);
    memcpy(f->q, y + Y_Q, sizeof f->q);
    memcpy(f->qd, y + Y_QD, sizeof f->qd);
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++) {
            f->moment[3 * L + a] = o.mus.torque[L][a] + o.limit[L][a];
            f->limit_torque[3 * L + a] = o.limit[L][a];
        }
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        f->muscle_force[i] = o.mus.force[i];
        f->muscle_act[i] = y[Y_ACT + i];
        f->muscle_exc[i] = o.u[i];
        f->muscle_len[i] = o.mus.lnorm[i];
        f->muscle_vel[i] = o.mus.vce[i];
    }
    for (i = 0; i < GAIT_NSPHERE; i++) {
        f->grf[i / 2][0] += o.cground[i][0];
        f->grf[i / 2][1] += o.cground[i][1];
    }
    for (L = 0; L < 2; L++) {
        f->mode[L] = inside ? s->step_mode[L] : s->mode[L];
        f->touch[L] = o.cforce[2 * L][1] > 0.0 || o.cforce[2 * L + 1][1] > 0.0;
    }
    gaitK_com(m, &o.kin, f->com, f->com_vel);
    gaitK_point(&o.kin, m->point_body[GAIT_PT_HEAD], m->point_local[GAIT_PT_HEAD], NULL,
                f->head_vel);
    effort_terms(&s->model, &o, y, &f->metabolic, &hpe);
}

/* Where t lies for gait_sim_frame_at: GAIT_OK inside the last step,
 * GAIT_EDONE after the end of a finished run (*t is moved to the end),
 * GAIT_ETIME elsewhere, GAIT_EINVAL if not finite (tested first). */
static int frame_time(const gait_sim *s, double *t)
{
    GAIT_STRICT_FP
    int st = GAIT_OK;
    if (!gaitF_isfinite(*t)) return GAIT_EINVAL;
    if (*t > s->ode.t && s->end_reason != GAIT_END_NONE) {
        *t = s->ode.t; /* after the end: the final frame */
        st = GAIT_EDONE;
    }
    if (*t < s->ode.t_prev || *t > s->ode.t) return GAIT_ETIME;
    return st;
}

int gait_sim_frame_at(const gait_sim *s, double t, gait_frame *f)
{
    double y[GAIT_NSTATE];
    int st;
    if (!sim_ok(s) || !f) return GAIT_EINVAL;
    st = frame_time(s, &t);
    if (st != GAIT_OK && st != GAIT_EDONE) return st;
    /* dense output, which gives the step's end states bit for bit */
    state_at(s, t, y);
    frame_of(s, t, y, t < s->ode.t, f);
    return frame_finite(f) ? st : GAIT_ENONFINITE;
}

void gait_sim_frame(const gait_sim *s, gait_frame *f)
{
    if (!f) return;
    if (!sim_ok(s)) {
        memset(f, 0, sizeof *f);
        return;
    }
    gait_sim_frame_at(s, s->ode.t, f);
}

void gait_sim_result(const gait_sim *s, gait_result *r)
{
    double T, tf, jvel;
    int fell;
    if (!r) return;
    memset(r, 0, sizeof *r);
    if (!sim_ok(s) || (s->end_reason == GAIT_END_INTEGRATOR && s->end_status == GAIT_EINVAL)) {
        r->objective = GAIT_OBJECTIVE_INVALID; /* as gait_eval reports it */
        r->end_reason = GAIT_END_INTEGRATOR;
        r->end_status = GAIT_EINVAL;
        return;
    }
    /* a budget stop is not a fall, but is charged as one at t_end (model.md
     * sec. 11): nothing unfinished scores like a walk */
    T = s->env.duration;
    fell = s->end_reason == GAIT_END_FALL || s->end_reason == GAIT_END_RANGE ||
           s->end_reason == GAIT_END_INTEGRATOR || s->end_reason == GAIT_END_BUDGET;
    r->t_end = s->end_reason == GAIT_END_NONE ? s->ode.t : s->t_end;
    tf = fell ? r->t_end : T;
    r->t_fall = tf;
    r->j_fail = (T - tf) / (tf > 1e-3 ? tf : 1e-3);
    jvel = s->jvel_n > 0 ? s->jvel_sum / (double)s->jvel_n
                         : s->env.target_speed * s->env.target_speed;
    r->j_vel = jvel;
    r->j_head = s->nsample > 0 ? s->jhead_sum / (double)s->nsample : 0.0;
    r->j_effort = s->nsample > 0 ? s->effort_sum / (s->model.total_mass * (double)s->nsample)
                                 : 0.0;
    r->objective = s->model.spec.w_fail * r->j_fail + s->model.spec.w_vel * r->j_vel +
                   s->model.spec.w_head * r->j_head + r->j_effort;
    r->end_reason = s->end_reason;
    r->end_status = s->end_status;
    r->distance = capped(com_forward(&s->model, s->ode.y) - s->x0);
    r->speed = r->t_end > 0.0 ? capped(r->distance / r->t_end) : 0.0;
    r->heel_strikes_leg[0] = s->heel_strikes[0];
    r->heel_strikes_leg[1] = s->heel_strikes[1];
    r->heel_strikes = s->heel_strikes[0] + s->heel_strikes[1];
    r->metabolic = s->nsample > 0 ? s->met_sum / (double)s->nsample : 0.0;
    r->hpe = s->nsample > 0 ? s->hpe_sum / (double)s->nsample : 0.0;
    r->device_power = s->nsample > 0 ? capped(s->dev_sum / (double)s->nsample) : 0.0;
    r->device_power_pos = s->nsample > 0 ? capped(s->dev_pos_sum / (double)s->nsample) : 0.0;
    r->steps = s->ode.steps;
    r->rejected = s->ode.rejected;
    r->evals = s->ode.evals;
}

/* gait_eval_sim with a spec. */
static int eval_sim_spec(gait_sim *sim, const double *params, const gait_env *env,
                         const gait_spec *spec, gait_result *result)
{
    int st;
    if (!result) return GAIT_EINVAL;
    st = gait_sim_init_spec(sim, params, env, spec);
    if (st != GAIT_OK) {
        memset(result, 0, sizeof *result);
        result->objective = GAIT_OBJECTIVE_INVALID;
        result->end_reason = GAIT_END_INTEGRATOR;
        result->end_status = st;
        return st;
    }
    st = gait_sim_run(sim);
    gait_sim_result(sim, result);
    return st;
}

int gait_eval_sim(gait_sim *sim, const double *params, const gait_env *env,
                  gait_result *result)
{
    return eval_sim_spec(sim, params, env, NULL, result);
}

/* The simulation on this function's stack (sizeof(gait_sim) of it). */
int gait_eval(const double *params, const gait_env *env, gait_result *result)
{
    gait_sim sim;
    return eval_sim_spec(&sim, params, env, NULL, result);
}

int gait_eval_spec(const double *params, const gait_env *env, const gait_spec *spec,
                   gait_result *result)
{
    gait_sim sim;
    return eval_sim_spec(&sim, params, env, spec, result);
}
