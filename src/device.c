/*
 * device.c - gait_spec's assistive devices at the ankles (docs/spec.md,
 * "Devices"): their generalized forces for the right-hand side, the discrete
 * state some of them keep (gait_devstate, changed at step ends as the gait
 * modes are); the checks that relate their fields are spec.c's (the model
 * as data checks itself, below every file that runs it). None is in model.md;
 * all are off in gait_spec_default, and a kind that is off adds nothing and
 * changes no state, so the default model keeps its bits.
 *
 * Five kinds, each on both legs, their torques summed on q_ankle (dorsiflexion
 * +, so plantarflexion is -):
 *   - the fixed-time assist (exo_*, issue 22): exo_peak N m rising linearly
 *     from exo_onset s after the leg's heel strike to its peak at
 *     exo_peak_time and back to 0 at exo_offset, in stance only;
 *   - the ankle-foot orthosis (afo_*): a linear spring on q_ankle;
 *   - the phase profile (exo_phase_*; the parameters of Zhang et al. 2017,
 *     Science 356:1280): a peak in N m/kg at a time in % of the stride, with
 *     rise and fall times in % of the stride, the stride timed by the leg's
 *     own heel strikes (the phase is the time since the last one over the
 *     previous stride's duration, as a device's controller measures it);
 *   - the proportional myoelectric assist (exo_emg_*; after Ferris et al.
 *     2006 and Sawicki & Ferris 2008): gain x the leg's SOL activation
 *     delayed by exo_emg_delay, capped at exo_emg_max N m/kg;
 *   - the passive clutch-spring (clutch_k; Collins, Wiggin & Sawicki 2015,
 *     Nature 522:212): a spring in parallel with the ankle, engaged at foot
 *     flat, released after toe-off once it is slack, so it does no net work.
 * N m/kg is per kg of the body, gait_model.body_mass_noload (the spec's seven
 * bodies, 80 kg in model.md; a backpack does not scale the torque).
 * Reads gait_sim (spec, history, gait state); writes only its outputs and, in
 * the event functions, gait_sim.dev.
 */
#include "gait_internal.h"

/* ------------------------------------------------------- torque shapes */

/* The phase profile's fraction of its peak at phase p (% of the stride): a
 * piecewise cubic Hermite through (onset, 0), (peak time, 1), (offset, 0)
 * with zero slopes at all three, s^2 (3 - 2 s) of the rising or falling
 * segment's normalised time s (C1, within [0, 1]); 0 outside (onset,
 * offset). Zhang et al. 2017 drew the same three nodes with zero slopes as
 * cubic splines. */
double gaitX_phase_shape(const gait_spec *sp, double p)
{
    double peak = sp->exo_phase_peak_time, on = peak - sp->exo_phase_rise,
           off = peak + sp->exo_phase_fall, s;
    if (!(p > on) || !(p < off)) return 0.0;
    s = p <= peak ? (p - on) / sp->exo_phase_rise : (off - p) / sp->exo_phase_fall;
    return s * s * (3.0 - 2.0 * s);
}

/* The phase profile's plantarflexion torque (N m, >= 0) for a body of mass
 * kg, since_hs s after the leg's last heel strike, the stride timed by
 * stride s (0: no heel strike yet, no torque). */
double gaitX_phase_torque(const gait_spec *sp, double mass, double since_hs, double stride)
{
    if (!(stride > 0.0)) return 0.0;
    return sp->exo_phase_peak * mass * gaitX_phase_shape(sp, 100.0 * since_hs / stride);
}

/* The myoelectric assist's plantarflexion torque (N m, >= 0) for a body of
 * mass kg at the (delayed) SOL activation act: gain x act, capped. */
double gaitX_emg_torque(const gait_spec *sp, double mass, double act)
{
    double tq = sp->exo_emg_gain * act;
    if (tq > sp->exo_emg_max) tq = sp->exo_emg_max;
    if (!(tq > 0.0)) tq = 0.0;
    return tq * mass;
}

/* The clutch-spring's plantarflexion torque (N m, >= 0): clutch_k times the
 * dorsiflexion beyond the engagement angle q0 while engaged; a spring on a
 * cable, so it pulls only (slack below q0). q, q0 in rad (q_ankle). */
double gaitX_clutch_torque(const gait_spec *sp, int clutch, double q0, double q)
{
    if (clutch != GAIT_CLUTCH_ENGAGED || !(q > q0)) return 0.0;
    return sp->clutch_k * (q - q0);
}

/* 1 if any of gait_spec's device kinds is on. */
int gaitX_any(const gait_spec *sp)
{
    return sp->exo_peak > 0.0 || sp->afo_k > 0.0 || sp->exo_phase_peak > 0.0 ||
           sp->exo_emg_gain > 0.0 || sp->clutch_k > 0.0;
}

/* ------------------------------------------------------ the right-hand side */

/* The fixed-time assist's plantarflexion torque of a leg (issue 22; the
 * fraction of the peak first, as examples/exo.c's callback computes it). */
static double fixed_time_torque(const gait_spec *sp, int mode, double a)
{
    double f;
    if (mode != GAIT_MODE_STANCE || !(a > sp->exo_onset) || !(a < sp->exo_offset)) return 0.0;
    if (a <= sp->exo_peak_time)
        f = sp->exo_peak_time > sp->exo_onset ? (a - sp->exo_onset) / (sp->exo_peak_time - sp->exo_onset) : 1.0;
    else
        f = (sp->exo_offset - a) / (sp->exo_offset - sp->exo_peak_time);
    return sp->exo_peak * f;
}

void gaitX_forces(const gait_sim *s, const int mode[2], const double last_hs[2],
                  const gait_devstate *ds, double t, const double *q, double dev[GAIT_NQ])
{
    const gait_spec *sp = &s->model.spec;
    double mass = s->model.body_mass_noload;
    int L;
    for (L = 0; L < 2; L++) {
        double *d = &dev[GAIT_Q_ANKLE_R + 3 * L];
        if (sp->exo_peak > 0.0) *d -= fixed_time_torque(sp, mode[L], t - last_hs[L]);
        if (sp->afo_k > 0.0) *d -= sp->afo_k * (q[GAIT_Q_ANKLE_R + 3 * L] - sp->afo_neutral * GAIT_DEG);
        if (sp->exo_phase_peak > 0.0) *d -= gaitX_phase_torque(sp, mass, t - last_hs[L], ds->stride[L]);
        if (sp->exo_emg_gain > 0.0)
            *d -= gaitX_emg_torque(sp, mass, gaitD_read(s, GAIT_SIG_ACT_SOL + L, t - sp->exo_emg_delay));
        if (sp->clutch_k > 0.0)
            *d -= gaitX_clutch_torque(sp, ds->clutch[L], ds->clutch_q0[L], q[GAIT_Q_ANKLE_R + 3 * L]);
    }
}

/* ------------------------------------------------------------ the events */

void gaitX_init(gait_sim *s)
{
    int L;
    /* both kinds with events wait for the leg's first heel strike: a leg in
     * stance at t = 0 (from rest) has none to time a stride or arm a clutch */
    for (L = 0; L < 2; L++) {
        s->dev.stride[L] = 0.0;
        s->dev.clutch_q0[L] = 0.0;
        s->dev.clutch[L] = GAIT_CLUTCH_FREE;
    }
}

/* A heel strike of leg L at t1 (before last_hs and heel_strikes record it):
 * the phase profile's stride becomes the one just ended (the nominal one for
 * the leg's first heel strike), and the clutch is armed, released first if
 * it is still engaged (not slack since toe-off: the energy it still holds is
 * lost, the one case in which its work over a cycle is not 0 but negative). */
void gaitX_heel_strike(gait_sim *s, int L, double t1)
{
    const gait_spec *sp = &s->model.spec;
    if (sp->exo_phase_peak > 0.0)
        s->dev.stride[L] = s->heel_strikes[L] > 0 ? t1 - s->last_hs[L] : sp->exo_phase_stride0;
    if (sp->clutch_k > 0.0) s->dev.clutch[L] = GAIT_CLUTCH_ARMED;
}

/* The clutch at a step end, after the gait modes' events (o: the contact at
 * the end state): an armed clutch engages at foot flat (the leg in stance and
 * both its spheres, heel and ball, in contact), at the ankle angle of that
 * moment; an engaged one releases once the leg has toed off (model.md sec.
 * 8: the foot off the ground for toe_off_debounce) and the spring is slack
 * (q_ankle <= its engagement angle), so it never releases a load: the work
 * it takes in is all given back, and its net work over a cycle is 0 (a
 * clutch not slack by the next heel strike is released there:
 * gaitX_heel_strike). */
void gaitX_step_end(gait_sim *s, const double cforce[GAIT_NSPHERE][2])
{
    int L;
    if (!(s->model.spec.clutch_k > 0.0)) return;
    for (L = 0; L < 2; L++) {
        double q = s->ode.y[GAIT_Q_ANKLE_R + 3 * L];
        if (s->dev.clutch[L] == GAIT_CLUTCH_ARMED && s->mode[L] == GAIT_MODE_STANCE &&
            cforce[2 * L][1] > 0.0 && cforce[2 * L + 1][1] > 0.0) {
            s->dev.clutch[L] = GAIT_CLUTCH_ENGAGED;
            s->dev.clutch_q0[L] = q;
        } else if (s->dev.clutch[L] == GAIT_CLUTCH_ENGAGED && s->mode[L] != GAIT_MODE_STANCE &&
                   !(q > s->dev.clutch_q0[L])) {
            s->dev.clutch[L] = GAIT_CLUTCH_FREE;
        }
    }
}
