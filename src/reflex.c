/*
 * reflex.c - sensors with transport delays and the reflex controller
 * (docs/model.md sections 8 and 9).
 *
 * Delays: every sensed signal (and the SOL activations, which the
 * myoelectric device of device.c reads) is sampled every GAIT_DELAY_DT from the
 * integrator's dense output into a fixed ring (gait_sim.hist), plus the exact
 * value at the last accepted step (gait_sim.head_sig); a delayed read
 * interpolates linearly between the two samples around t - D. With steps no
 * longer than the shortest delay (5 ms) every read lies in the accepted past,
 * so the history is read-only inside a step.
 *
 * Controller: GH2010's stance and swing laws with Wang et al. 2012's late-swing
 * PD terms (Geyer & Herr 2010, IEEE TNSRE 18(3):263-273; Wang, Hamner, Delp &
 * Koltun 2012, ACM TOG 31(4):25). Excitations are clamped to [0.01, 1].
 * Reads gait_sim (modes, history, parameters); writes only its outputs.
 */
#include <math.h>
#include "gait_internal.h"

/* Delay (s) of a signal: each MTU's force and length its own, the knee
 * angle and rate delay_knee, the lean, hip and COM velocity delay_trunk
 * (spec). */
double gaitD_delay(const gait_model *m, int sig)
{
    if (sig < GAIT_SIG_KNEE) return m->spec.mtu[sig % 8].delay;
    if (sig < GAIT_SIG_LEAN) return m->spec.delay_knee;
    if (sig >= GAIT_SIG_ACT_SOL) return m->spec.exo_emg_delay;
    return m->spec.delay_trunk;
}

void gaitD_signals(const gait_model *m, const double *y, double sig[GAIT_NSIGNAL])
{
    const double *q = y, *qd = y + GAIT_NQ, *lce = y + 2 * GAIT_NQ + GAIT_NMUSCLE;
    gaitM_joints j;
    gaitK_kin k;
    double lmtu[GAIT_NMUSCLE], v[2];
    int i, L;
    gaitM_joints_from_q(q, qd, &j);
    gaitM_lengths(m, &j, lmtu);
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        sig[GAIT_SIG_F + i] = gaitM_fse(m, i, lmtu[i], lce[i]);
        sig[GAIT_SIG_L + i] = lce[i] / gaitM_lopt(m, i);
    }
    for (L = 0; L < 2; L++) {
        sig[GAIT_SIG_KNEE + L] = q[GAIT_Q_KNEE_R + 3 * L];
        sig[GAIT_SIG_KNEED + L] = qd[GAIT_Q_KNEE_R + 3 * L];
        sig[GAIT_SIG_HIP + L] = q[GAIT_Q_HIP_R + 3 * L];
        sig[GAIT_SIG_HIPD + L] = qd[GAIT_Q_HIP_R + 3 * L];
    }
    sig[GAIT_SIG_LEAN] = q[GAIT_Q_LEAN];
    sig[GAIT_SIG_LEAND] = qd[GAIT_Q_LEAN];
    gaitK_kinematics(m, q, qd, &k);
    gaitK_com(m, &k, NULL, v);
    sig[GAIT_SIG_VCOM] = v[0] * m->ground_t[0] + v[1] * m->ground_t[1];
    for (L = 0; L < 2; L++) sig[GAIT_SIG_ACT_SOL + L] = y[2 * GAIT_NQ + GAIT_M_SOL + GAIT_MUSCLE_LEFT * L];
}

/* The two history rows around time t and the weight of the second. */
typedef struct delay_loc {
    const double *r0, *r1;
    double w;
} delay_loc;

/* The location of time t given the ring's last grid sample (last, at
 * t_last), which every location at one time shares. */
static inline void delay_locate_at(const gait_sim *s, long last, double t_last, double t,
                                   delay_loc *d)
{
    long k;
    d->w = 0.0;
    if (!(t > 0.0) || last < 0) { /* before t = 0: the t = 0 value */
        d->r0 = d->r1 = s->sig0;
        return;
    }
    if (t >= t_last) {
        /* between the last grid sample and the last accepted state */
        d->r0 = s->hist[(unsigned long)last % GAIT_DELAY_CAP];
        d->r1 = s->head_sig;
        if (t >= s->head_t) d->w = 1.0;
        else if (s->head_t > t_last) d->w = (t - t_last) / (s->head_t - t_last);
        return;
    }
    /* 0 < t / dt < last here, so the conversion's truncation is the floor */
    k = (long)(t / GAIT_DELAY_DT);
    if (k > last - 1) k = last - 1;
    if (k < last - (GAIT_DELAY_CAP - 1)) k = last - (GAIT_DELAY_CAP - 1); /* never in use */
    if (k < 0) k = 0;
    d->r0 = s->hist[(unsigned long)k % GAIT_DELAY_CAP];
    d->r1 = s->hist[(unsigned long)(k + 1) % GAIT_DELAY_CAP];
    d->w = (t - (double)k * GAIT_DELAY_DT) / GAIT_DELAY_DT;
    if (d->w > 1.0) d->w = 1.0;
}

static inline void delay_locate(const gait_sim *s, double t, delay_loc *d)
{
    long last = s->hist_count - 1;
    delay_locate_at(s, last, (double)last * GAIT_DELAY_DT, t, d);
}

static inline double delay_value(const delay_loc *d, int sig)
{
    return d->r0[sig] + d->w * (d->r1[sig] - d->r0[sig]);
}

double gaitD_read(const gait_sim *s, int sig, double t)
{
    delay_loc d;
    if (sig < 0 || sig >= GAIT_NSIGNAL) return 0.0;
    delay_locate(s, t, &d);
    return delay_value(&d, sig);
}

/* The delay locations at time t, shared by both legs: one per distinct
 * delay of the spec (model.md: 5, 10 and 20 ms), each MTU's and the knee's
 * and trunk's an index into them. */
typedef struct delay_set {
    delay_loc loc[10];
    int mtu[8], knee, trunk;
} delay_set;

/* The delay locations at time t under construction: the distinct delays
 * seen so far and the ring's last sample. */
typedef struct delay_build {
    double t, t_last, seen[10];
    long last;
    int n;
} delay_build;

/* Index of delay D in ds (added if new). */
static int delay_slot(const gait_sim *s, double D, delay_set *ds, delay_build *b)
{
    int i;
    for (i = 0; i < b->n; i++)
        if (b->seen[i] == D) return i;
    b->seen[b->n] = D;
    delay_locate_at(s, b->last, b->t_last, b->t - D, &ds->loc[b->n]);
    return b->n++;
}

static void delay_set_locate(const gait_sim *s, double t, delay_set *ds)
{
    const gait_spec *sp = &s->model.spec;
    delay_build b;
    int i;
    b.t = t;
    b.last = s->hist_count - 1;
    b.t_last = (double)b.last * GAIT_DELAY_DT;
    b.n = 0;
    ds->trunk = delay_slot(s, sp->delay_trunk, ds, &b);
    ds->knee = delay_slot(s, sp->delay_knee, ds, &b);
    for (i = 0; i < 8; i++) /* neighbours often share a delay: no search then */
        ds->mtu[i] = i > 0 && sp->mtu[i].delay == sp->mtu[i - 1].delay
                         ? ds->mtu[i - 1]
                         : delay_slot(s, sp->mtu[i].delay, ds, &b);
}

/* Delayed force and length of MTU i of the leg (o = 8 leg). */
static void sense_F(const delay_set *ds, int o, int i, gaitR_sense *in)
{
    in->F[i] = delay_value(&ds->loc[ds->mtu[i]], GAIT_SIG_F + o + i);
}

static void sense_l(const delay_set *ds, int o, int i, gaitR_sense *in)
{
    in->l[i] = delay_value(&ds->loc[ds->mtu[i]], GAIT_SIG_L + o + i);
}

/* Delayed lean, knee and their rates, and with thigh also the thigh angle
 * and rate (hip - lean) and the forward COM velocity. */
static inline void sense_trunk_knee(const delay_set *ds, int leg, int thigh, gaitR_sense *in)
{
    const delay_loc *tr = &ds->loc[ds->trunk], *kn = &ds->loc[ds->knee];
    in->th = delay_value(tr, GAIT_SIG_LEAN);
    in->thd = delay_value(tr, GAIT_SIG_LEAND);
    in->kn = delay_value(kn, GAIT_SIG_KNEE + leg);
    in->knd = delay_value(kn, GAIT_SIG_KNEED + leg);
    if (thigh) {
        double hip = delay_value(tr, GAIT_SIG_HIP + leg);
        double hipd = delay_value(tr, GAIT_SIG_HIPD + leg);
        in->thigh = hip - in->th;
        in->thighd = hipd - in->thd;
        in->v = delay_value(tr, GAIT_SIG_VCOM);
    }
}

/* The delayed inputs of a leg: all of them (sense_all), or those the laws of
 * one gait mode read (sense_for: stance_laws reads the SOL, GAS and VAS
 * forces, the TA length, the lean, the knee and their rates; swing_laws the
 * TA, ILPSO and HAMS lengths and the HAMS and GMAX forces, and in late swing
 * also the knee, the thigh and the COM velocity); every value the same
 * expression in both. */
static void sense_all(const delay_set *ds, int leg, gaitR_sense *in)
{
    int i;
    for (i = 0; i < 8; i++) {
        sense_F(ds, 8 * leg, i, in);
        sense_l(ds, 8 * leg, i, in);
    }
    sense_trunk_knee(ds, leg, 1, in);
}

static void sense_for(const delay_set *ds, int leg, int mode, gaitR_sense *in)
{
    int o = 8 * leg;
    sense_l(ds, o, GAIT_M_TA, in);
    if (mode == GAIT_MODE_STANCE) {
        sense_F(ds, o, GAIT_M_SOL, in);
        sense_F(ds, o, GAIT_M_GAS, in);
        sense_F(ds, o, GAIT_M_VAS, in);
        sense_trunk_knee(ds, leg, 0, in);
    } else {
        sense_F(ds, o, GAIT_M_HAMS, in);
        sense_F(ds, o, GAIT_M_GMAX, in);
        sense_l(ds, o, GAIT_M_ILPSO, in);
        sense_l(ds, o, GAIT_M_HAMS, in);
        if (mode == GAIT_MODE_LATE_SWING) sense_trunk_knee(ds, leg, 1, in);
    }
}

void gaitR_sense_read(const gait_sim *s, int leg, double t, gaitR_sense *in)
{
    delay_set ds;
    delay_set_locate(s, t, &ds);
    sense_all(&ds, leg, in);
}

static double pos(double x) { return x > 0.0 ? x : 0.0; }

static double clamp_u(double u)
{
    if (!(u >= 0.01)) return 0.01; /* also maps NaN to the floor */
    return u > 1.0 ? 1.0 : u;
}

static void stance_laws(const double *p, int trailing, const gaitR_sense *in, double u[8])
{
    double e = in->th - p[P_TH_REF];
    u[GAIT_M_SOL] = p[P_S_ST + GAIT_M_SOL] + p[P_G_SOL] * in->F[GAIT_M_SOL];
    u[GAIT_M_TA] = p[P_S_ST + GAIT_M_TA] + p[P_G_TA_ST] * pos(in->l[GAIT_M_TA] - p[P_H_TA_ST]) -
                   p[P_G_SOL_TA] * in->F[GAIT_M_SOL];
    u[GAIT_M_GAS] = p[P_S_ST + GAIT_M_GAS] + p[P_G_GAS] * in->F[GAIT_M_GAS];
    u[GAIT_M_VAS] = p[P_S_ST + GAIT_M_VAS] + p[P_G_VAS] * in->F[GAIT_M_VAS];
    if (in->knd < 0.0) u[GAIT_M_VAS] -= p[P_K_KNEE] * pos(p[P_KNEE_OFF] - in->kn);
    u[GAIT_M_RF] = p[P_S_ST + GAIT_M_RF];
    u[GAIT_M_HAMS] = p[P_S_ST + GAIT_M_HAMS];
    u[GAIT_M_GMAX] = p[P_S_ST + GAIT_M_GMAX];
    u[GAIT_M_ILPSO] = p[P_S_ST + GAIT_M_ILPSO];
    if (!trailing) {
        /* trunk balance by hip PD (GH2010 eq. for HAMS, GMAX, HFL) */
        u[GAIT_M_HAMS] += pos(p[P_KP_HAMS] * e + p[P_KD_HAMS] * in->thd);
        u[GAIT_M_GMAX] += pos(p[P_KP_GMAX] * e + p[P_KD_GMAX] * in->thd);
        u[GAIT_M_ILPSO] += pos(-p[P_KP_ILPSO] * e - p[P_KD_ILPSO] * in->thd);
    } else {
        /* swing initiation of the trailing leg */
        u[GAIT_M_VAS] -= p[P_DSI_VAS];
        u[GAIT_M_RF] += p[P_DSI_RF];
        u[GAIT_M_GMAX] -= p[P_DSI_GMAX];
        u[GAIT_M_ILPSO] += p[P_DSI_ILPSO];
    }
}

static void swing_laws(const double *p, int late, double th_to, const gaitR_sense *in,
                       double u[8])
{
    u[GAIT_M_SOL] = p[P_S_SW + GAIT_M_SOL];
    u[GAIT_M_GAS] = p[P_S_SW + GAIT_M_GAS];
    u[GAIT_M_VAS] = p[P_S_SW + GAIT_M_VAS];
    u[GAIT_M_RF] = p[P_S_SW + GAIT_M_RF];
    u[GAIT_M_TA] = p[P_S_SW + GAIT_M_TA] + p[P_G_TA_SW] * pos(in->l[GAIT_M_TA] - p[P_H_TA_SW]);
    u[GAIT_M_HAMS] = p[P_S_SW + GAIT_M_HAMS] + p[P_G_HAMS] * in->F[GAIT_M_HAMS];
    u[GAIT_M_GMAX] = p[P_S_SW + GAIT_M_GMAX] + p[P_G_GMAX] * in->F[GAIT_M_GMAX];
    u[GAIT_M_ILPSO] = p[P_S_SW + GAIT_M_ILPSO] + p[P_K_LEAN] * (th_to - p[P_TH_REF]) +
                      p[P_G_ILPSO] * pos(in->l[GAIT_M_ILPSO] - p[P_H_ILPSO]) -
                      p[P_G_HAMS_ILPSO] * pos(in->l[GAIT_M_HAMS] - p[P_H_HAMS]);
    if (late) {
        /* late-swing PD on the knee and on the thigh (Wang et al. 2012) */
        double ek = in->kn - p[P_KNEE_REF];
        double et = in->thigh - (p[P_THIGH_REF] + p[P_C_V] * in->v);
        u[GAIT_M_VAS] += pos(p[P_KP_VAS_LS] * ek + p[P_KD_VAS_LS] * in->knd);
        u[GAIT_M_HAMS] += pos(-p[P_KP_HAMS_LS] * ek - p[P_KD_HAMS_LS] * in->knd);
        u[GAIT_M_GMAX] += pos(p[P_KP_GMAX_LS] * et + p[P_KD_GMAX_LS] * in->thighd);
        u[GAIT_M_ILPSO] += pos(-p[P_KP_ILPSO_LS] * et - p[P_KD_ILPSO_LS] * in->thighd);
    }
}

static inline void laws(const double *p, int mode, int trailing, double th_to,
                        const gaitR_sense *in, double u[8])
{
    int i;
    if (mode == GAIT_MODE_STANCE) stance_laws(p, trailing, in, u);
    else swing_laws(p, mode == GAIT_MODE_LATE_SWING, th_to, in, u);
    for (i = 0; i < 8; i++) u[i] = clamp_u(u[i]);
}

void gaitR_laws(const double *p, int mode, int trailing, double th_to, const gaitR_sense *in,
                double u[8])
{
    laws(p, mode, trailing, th_to, in, u);
}

void gaitR_excitations_in(const gait_sim *s, const int mode[2], const double last_hs[2],
                          const double th_to[2], double t, double u[GAIT_NMUSCLE])
{
    int L;
    int both = mode[0] == GAIT_MODE_STANCE && mode[1] == GAIT_MODE_STANCE;
    delay_set ds;
    delay_set_locate(s, t, &ds);
    for (L = 0; L < 2; L++) {
        gaitR_sense in;
        int trailing = both && last_hs[L] < last_hs[1 - L];
        sense_for(&ds, L, mode[L], &in);
        laws(s->param, mode[L], trailing, th_to[L], &in, u + 8 * L);
    }
}

void gaitR_excitations(const gait_sim *s, double t, double u[GAIT_NMUSCLE])
{
    gaitR_excitations_in(s, s->mode, s->last_hs, s->th_to, t, u);
}
