/*
 * exo.c - an ankle exoskeleton on the walker (issue 22; docs/spec.md,
 * "Devices"): the two ways to attach a device, and what it does to the
 * metabolic power.
 *
 *   exo [--params FILE] [--duration S] [--model FILE] [--base FILE] [--phase PEAK]
 *
 * --model FILE: the model ("name value" lines over gait_spec_default) the
 * gaits run on, the assist added to it; --base FILE: the gait of 1-3
 * instead of the shipped default (e.g. docs/runs/v1/level.txt with
 * docs/models/v1.txt: the gaits of model version 1, which the committed
 * docs/runs/exo/ search was made under).
 *
 * 1. The shipped gait without a device: the baseline.
 * 2. The same gait with an ideal powered plantarflexion assist given as data
 *    (gait_spec's exo_* fields: 20 N m peak, from 0.25 s after each heel
 *    strike to its peak at 0.45 s and back to 0 at 0.55 s, as
 *    docs/models/exo_assist.txt), so that gait_eval_spec stays a pure
 *    function of data.
 * 3. The same profile as a caller's device (gait_sim_set_device): a callback
 *    that the library calls at every derivative evaluation; it gives the same
 *    bits as (2).
 * 4. With --params FILE, a gait re-optimised with the assist (e.g. the
 *    vector of `gait optimize --model docs/models/exo_assist.txt ...`,
 *    docs/runs/exo/): the predicted change of metabolic power with the
 *    controller adapted to the device.
 * 5. With --phase PEAK, another kind of device as data (issue 31): the phase
 *    profile, PEAK N m/kg (of the 80 kg body) timed in % of each leg's
 *    stride by the leg's own heel strikes (gait_spec's exo_phase_*: peak at
 *    50 %, rising over 25 % and falling over 10 % of the previous stride),
 *    on the gait of 1-3. The other kinds are set the same way
 *    (exo_emg_gain, clutch_k; docs/spec.md, "Devices").
 *
 * The device's mechanical power is reported (gait_result.device_power) and
 * is not charged to J_effort: the objective scores what the muscles spend.
 * Exit 0, or 1 if a run does not walk its duration, 2 on a bad command line.
 */
#define _POSIX_C_SOURCE 200809L /* toolkit.h: its clock */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "gait.h"
#include "toolkit.h"

/* The assist profile: N m of plantarflexion at a time since heel strike. */
typedef struct profile {
    double peak, onset, peak_time, offset;
} profile;

static double assist(const profile *p, double since_hs)
{
    if (!(since_hs > p->onset) || !(since_hs < p->offset)) return 0.0;
    /* the fraction of the peak first, as the library's exo does (the same
     * rounding, so the same bits) */
    if (since_hs <= p->peak_time)
        return p->peak * ((since_hs - p->onset) / (p->peak_time - p->onset));
    return p->peak * ((p->offset - since_hs) / (p->offset - p->peak_time));
}

/* The caller's device: the same assist in each leg's stance. */
static void exo_device(const gait_device_state *st, void *user, double *tau)
{
    const profile *p = user;
    int L;
    for (L = 0; L < 2; L++)
        if (st->mode[L] == GAIT_MODE_STANCE)
            tau[GAIT_Q_ANKLE_R + 3 * L] -= assist(p, st->t - st->last_hs[L]); /* -q: plantarflexion */
}

static void report(const char *what, const gait_result *r, double base_met, double mass)
{
    printf("%-34s %s  metabolic %6.1f W (%.3f W/kg)", what,
           r->end_reason == GAIT_END_TIME ? "walks" : "FALLS", r->metabolic, r->metabolic / mass);
    if (base_met > 0) printf(" %+6.1f %%", 100.0 * (r->metabolic / base_met - 1.0));
    printf("  speed %.3f m/s  device %+.1f W (positive %.1f W)  R %.4f\n", r->speed,
           r->device_power, r->device_power_pos, r->objective);
}

/* Reads the parameter file path over p; 0, or -1 with the message printed. */
static int read_params(const char *path, double *p)
{
    size_t len = 0;
    int line = 0;
    char *text = tk_read_file(path, 0, &len);
    if (!text || gait_params_parse(text, len, p, &line) != GAIT_OK) {
        fprintf(stderr, "exo: cannot read %s (line %d)\n", path, line);
        free(text);
        return -1;
    }
    free(text);
    return 0;
}

int main(int argc, char **argv)
{
    const profile prof = {20.0, 0.25, 0.45, 0.55};
    const char *params_file = NULL, *model_file = NULL, *base_file = NULL;
    double p[GAIT_NPARAM], mass = 80.0, phase_peak = 0.0;
    gait_env env;
    gait_spec spec, base_spec;
    gait_result base, data, cb, reopt;
    gait_sim *sim;
    int i, ok = 1;

    gait_env_default(&env);
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--params") && i + 1 < argc) params_file = argv[++i];
        else if (!strcmp(argv[i], "--duration") && i + 1 < argc) env.duration = atof(argv[++i]);
        else if (!strcmp(argv[i], "--model") && i + 1 < argc) model_file = argv[++i];
        else if (!strcmp(argv[i], "--base") && i + 1 < argc) base_file = argv[++i];
        else if (!strcmp(argv[i], "--phase") && i + 1 < argc) phase_peak = atof(argv[++i]);
        else {
            fprintf(stderr, "usage: exo [--params FILE] [--duration S] [--model FILE] [--base FILE] "
                            "[--phase PEAK]\n");
            return 2;
        }
    }
    if (gait_env_check(&env) != GAIT_OK) {
        fprintf(stderr, "exo: invalid --duration\n");
        return 2;
    }
    gait_params_default(p);
    gait_spec_default(&spec);
    if (model_file) {
        size_t len = 0;
        int line = 0;
        char *text = tk_read_file(model_file, 0, &len);
        if (!text || gait_spec_parse(text, len, &spec, &line, NULL) != GAIT_OK) {
            fprintf(stderr, "exo: cannot read the model %s (line %d)\n", model_file, line);
            free(text);
            return 2;
        }
        free(text);
    }
    if (base_file && read_params(base_file, p) != 0) return 2;
    base_spec = spec;

    /* 1-2: without and with the assist as data */
    gait_eval_spec(p, &env, &spec, &base);
    spec.exo_peak = prof.peak;
    spec.exo_onset = prof.onset;
    spec.exo_peak_time = prof.peak_time;
    spec.exo_offset = prof.offset;
    gait_eval_spec(p, &env, &spec, &data);

    /* 3: the same assist as a callback on the step API */
    sim = malloc(sizeof *sim);
    if (!sim) return 2;
    gait_sim_init_spec(sim, p, &env, &base_spec);
    gait_sim_set_device(sim, exo_device, (void *)&prof);
    gait_sim_run(sim);
    gait_sim_result(sim, &cb);

    printf("ankle exoskeleton: ideal plantarflexion assist, %.0f N m peak (%.2f N m/kg) from %.2f s\n"
           "after each heel strike, peak at %.2f s, off at %.2f s; %.0f s runs (metabolic: muscles only)\n",
           prof.peak, prof.peak / mass, prof.onset, prof.peak_time, prof.offset, env.duration);
    report("shipped gait, no device", &base, 0.0, mass);
    report("shipped gait, assist (gait_spec)", &data, base.metabolic, mass);
    report("shipped gait, assist (callback)", &cb, base.metabolic, mass);
    printf("callback and gait_spec give the same bits: %s\n",
           cb.objective == data.objective && cb.device_power == data.device_power ? "yes" : "NO");
    if (base.end_reason != GAIT_END_TIME) ok = 0;
    if (cb.objective != data.objective) ok = 0;

    /* 5: the phase profile, timed by each leg's strides */
    if (phase_peak > 0.0) {
        gait_spec ps = base_spec;
        gait_result ph;
        ps.exo_phase_peak = phase_peak; /* N m/kg; the timing fields keep their defaults */
        if (gait_spec_check(&ps) != GAIT_OK) {
            fprintf(stderr, "exo: invalid --phase (in [0, 3] N m/kg)\n");
            free(sim);
            return 2;
        }
        gait_eval_spec(p, &env, &ps, &ph);
        printf("phase profile: %.3f N m/kg (%.1f N m) at %.0f %% of the stride, rise %.0f %%, fall %.0f %%\n",
               ps.exo_phase_peak, ps.exo_phase_peak * mass, ps.exo_phase_peak_time, ps.exo_phase_rise,
               ps.exo_phase_fall);
        report("shipped gait, phase profile", &ph, base.metabolic, mass);
    }

    /* 4: a gait re-optimised with the assist */
    if (params_file) {
        if (read_params(params_file, p) != 0) {
            free(sim);
            return 2;
        }
        gait_eval_spec(p, &env, &spec, &reopt);
        report("re-optimised gait, assist", &reopt, base.metabolic, mass);
        if (reopt.end_reason != GAIT_END_TIME) ok = 0;
    }
    free(sim);
    return ok ? 0 : 1;
}
