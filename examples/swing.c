/*
 * swing.c - does a gait use the late-swing mode, and if not, why not?
 *
 * The controller (model.md sec. 9) has three modes per leg: stance, early
 * swing (from toe-off) and late swing, entered from early swing when the
 * ankle joint centre is more than d_SWING (a design variable) ahead of the
 * whole-body COM along the ground. Dorn et al. 2015 found late swing needed
 * for human-like incline walking. This program runs a gait with the step API
 * and reports, per leg: the swings (toe-offs), how many of them entered late
 * swing, the share of the run spent in late swing, and the largest lead of
 * the ankle over the COM reached in early swing against d_SWING: a lead that
 * never reaches d_SWING means the trigger was never met, where the gait
 * stands is the search's choice of d_SWING.
 *
 *   swing [--params FILE] [--model FILE] [--incline DEG] [--load KG]
 *         [--duration S] [--tsv]
 *
 * --tsv prints one tab-separated line: swings_r, late_r, late_share_r,
 * lead_max_r_m, then the same for the left leg, d_SWING_m (the model study,
 * docs/model_study.md; n/a for a leg never in early swing). The lead is
 * sampled at step ends, where the trigger is tested too, so a leg that
 * enters late swing shows a largest lead just below d_SWING. Exit 0, 1 if
 * the gait did not walk its duration, 2 bad command line, 3 a file
 * unreadable or invalid, 5 out of memory.
 */
#define _POSIX_C_SOURCE 200809L /* toolkit.h: its clock */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gait.h"
#include "env_error.h"
#include "toolkit.h"

int main(int argc, char **argv)
{
    const char *pfile = NULL, *mfile = NULL;
    double p[GAIT_NPARAM], incline = 0.0, load = 0.0, duration = 10.0, dswing, dt, t_prev;
    double lead_max[2] = {-1e300, -1e300}, late_time[2] = {0.0, 0.0};
    int i, tsv = 0, L, swings[2] = {0, 0}, late[2] = {0, 0}, prev_mode[2], st;
    gait_spec spec;
    gait_env env;
    gait_frame fr;
    gait_result r;
    gait_sim *sim;

    gait_params_default(p);
    gait_spec_default(&spec);
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--tsv")) {
            tsv = 1;
            continue;
        }
        if (i + 1 >= argc) {
            fprintf(stderr, "swing: unknown option or missing value: %s\n", a);
            return 2;
        }
        if (!strcmp(a, "--params") || !strcmp(a, "--model")) {
            size_t len;
            int line = 0;
            const char *why = NULL;
            char *text = tk_read_file(argv[++i], 0, &len);
            if (!text) {
                fprintf(stderr, "swing: cannot read %s\n", argv[i]);
                return 3;
            }
            if (a[2] == 'm') {
                st = model_error(stderr, "swing", argv[i], text, len, &spec);
                free(text);
                if (st) return st;
                mfile = argv[i];
                continue;
            }
            if (input_empty(stderr, "swing", argv[i], text, len, 0)) {
                free(text);
                return 3;
            }
            st = gait_params_parse_why(text, len, p, &line, &why);
            if (st != GAIT_OK)
                input_error(stderr, "swing", argv[i], text, len, line, why ? why : gait_status_string(st),
                            "(gait presets --show level lists them)");
            free(text);
            if (st != GAIT_OK) return 3;
            pfile = argv[i];
        } else if (!strcmp(a, "--incline") || !strcmp(a, "--load") || !strcmp(a, "--duration")) {
            double v;
            if (tk_number(argv[++i], &v)) {
                fprintf(stderr, "swing: %s: not a number: %s\n", a, argv[i]);
                return 2;
            }
            if (a[2] == 'i') incline = v;
            else if (a[2] == 'l') load = v;
            else duration = v;
        } else {
            fprintf(stderr, "swing: unknown option: %s\n", a);
            return 2;
        }
    }
    gait_env_default(&env);
    env.incline = incline * (3.14159265358979323846 / 180.0);
    env.load = load;
    env.duration = duration;
    if (env_error(stderr, "swing", &env)) return 2;
    sim = malloc(sizeof *sim);
    if (!sim) return 5;
    if ((st = gait_sim_init_spec(sim, p, &env, &spec)) != GAIT_OK) {
        fprintf(stderr, "swing: %s\n", gait_status_string(st));
        free(sim);
        return 2;
    }
    dswing = p[gait_param_index("d_SWING")];
    gait_sim_frame(sim, &fr);
    for (L = 0; L < 2; L++) { /* a leg may start in swing: that is a swing too */
        prev_mode[L] = fr.mode[L];
        swings[L] = fr.mode[L] != GAIT_MODE_STANCE;
        late[L] = fr.mode[L] == GAIT_MODE_LATE_SWING;
    }
    t_prev = fr.t;
    for (;;) {
        st = gait_sim_step(sim);
        gait_sim_frame(sim, &fr);
        dt = fr.t - t_prev;
        t_prev = fr.t;
        for (L = 0; L < 2; L++) {
            if (fr.mode[L] == GAIT_MODE_EARLY_SWING) {
                double a[2], lead;
                gait_point(&sim->model, fr.q, NULL, L ? GAIT_PT_ANKLE_L : GAIT_PT_ANKLE_R, a, NULL);
                lead = (a[0] - fr.com[0]) * cos(env.incline) + (a[1] - fr.com[1]) * sin(env.incline);
                if (lead > lead_max[L]) lead_max[L] = lead;
            }
            if (fr.mode[L] == GAIT_MODE_LATE_SWING) late_time[L] += dt;
            if (fr.mode[L] == GAIT_MODE_EARLY_SWING && prev_mode[L] == GAIT_MODE_STANCE) swings[L]++;
            if (fr.mode[L] == GAIT_MODE_LATE_SWING && prev_mode[L] != GAIT_MODE_LATE_SWING) late[L]++;
            prev_mode[L] = fr.mode[L];
        }
        if (st != GAIT_OK) break;
    }
    gait_sim_result(sim, &r);
    free(sim);
    if (tsv) {
        for (L = 0; L < 2; L++) {
            printf("%d\t%d\t%.4f\t", swings[L], late[L], late_time[L] / r.t_end);
            if (lead_max[L] > -1e300) printf("%.4f\t", lead_max[L]);
            else printf("n/a\t"); /* never in early swing */
        }
        printf("%.4f\n", dswing);
    } else {
        printf("gait %s swing: %s, model %s, incline %g deg, load %g kg, %g s: %s at %.3f s\n",
               gait_version(), pfile ? pfile : "the default gait", mfile ? mfile : "model.md's",
               incline, load, duration, r.end_reason == GAIT_END_TIME ? "walks" : "FELL", r.t_end);
        for (L = 0; L < 2; L++)
            printf("%-5s leg: %d swings, %d entered late swing, %.1f %% of the run in late swing; "
                   "largest ankle lead over the COM in early swing %.3f m (d_SWING %.3f m: %s)\n",
                   L ? "left" : "right", swings[L], late[L], 100.0 * late_time[L] / r.t_end,
                   lead_max[L] > -1e300 ? lead_max[L] : NAN, dswing,
                   late[L] ? "reached" : "never reached");
    }
    return r.end_reason == GAIT_END_TIME ? 0 : 1;
}
