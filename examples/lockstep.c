/*
 * lockstep.c - the walker in a host's own loop (docs/step.md): a 1 kHz
 * "controller" that reads the state every millisecond and a 60 Hz "renderer"
 * that draws a frame every 1/60 s, both on one simulation advanced with
 * gait_sim_advance and read with gait_sim_frame_at at exactly their times.
 *
 *   usage: lockstep [--duration S] [--quiet]
 *
 * The controller here only watches (peak vertical ground force, time in
 * double support); the renderer prints two lines a second. At the end the
 * result is compared with gait_eval's, which it must equal bit for bit:
 * advancing in the host's time does not change the integrator's steps.
 * Exit: 0 same bits, 1 different, 2 bad option.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gait.h"

#define CONTROL_HZ 1000
#define RENDER_HZ 60

int main(int argc, char **argv)
{
    gait_sim *sim = malloc(sizeof *sim); /* about 28 kB: not on the stack */
    double params[GAIT_NPARAM], peak_grf = 0.0, double_support = 0.0;
    gait_env env;
    gait_frame f;
    gait_result stepped, ref;
    long tick = 0, frame = 0, steps_before = 0;
    int quiet = 0, i, st = GAIT_OK, ref_st;

    gait_env_default(&env);
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quiet")) quiet = 1;
        else if (!strcmp(argv[i], "--duration") && i + 1 < argc) env.duration = atof(argv[++i]);
        else {
            fprintf(stderr, "usage: lockstep [--duration S] [--quiet]\n");
            free(sim);
            return 2;
        }
    }
    gait_params_default(params);
    if (!sim || gait_sim_init(sim, params, &env) != GAIT_OK) {
        fprintf(stderr, "lockstep: %s\n", sim ? "invalid environment" : "out of memory");
        free(sim);
        return 2;
    }

    /* The host's clock: the next controller tick or render frame, whichever
     * comes first. Times are k / rate, computed, never summed. */
    while (st == GAIT_OK) {
        double t_ctrl = (double)(tick + 1) / CONTROL_HZ, t_draw = (double)(frame + 1) / RENDER_HZ;
        int draw = t_draw <= t_ctrl, control = t_ctrl <= t_draw; /* both at a common time */
        double t = draw ? t_draw : t_ctrl;
        st = gait_sim_advance(sim, t);
        if (st != GAIT_OK && st != GAIT_EDONE) break;
        if (gait_sim_frame_at(sim, t, &f) == GAIT_EDONE) break; /* the run ended before t */
        if (draw) {
            frame++;
            if (!quiet && frame % (RENDER_HZ / 2) == 0)
                printf("render %5ld  t = %6.3f s  hip (%.3f, %.3f) m  modes %d %d  %ld steps "
                       "since\n",
                       frame, f.t, f.q[GAIT_Q_X], f.q[GAIT_Q_Y], f.mode[0], f.mode[1],
                       sim->ode.steps - steps_before);
            if (frame % (RENDER_HZ / 2) == 0) steps_before = sim->ode.steps;
        }
        if (control) {
            tick++;
            if (f.grf[0][1] + f.grf[1][1] > peak_grf) peak_grf = f.grf[0][1] + f.grf[1][1];
            if (f.touch[0] && f.touch[1]) double_support += 1.0 / CONTROL_HZ;
        }
    }
    gait_sim_result(sim, &stepped);
    ref_st = gait_eval(params, &env, &ref);
    printf("lockstep: %ld controller ticks, %ld frames, %ld integrator steps; peak vertical GRF "
           "%.0f N, double support %.2f s\n", tick, frame, stepped.steps, peak_grf, double_support);
    printf("lockstep: objective %.17g, gait_eval %.17g (%s): %s\n", stepped.objective,
           ref.objective, gait_status_string(ref_st),
           memcmp(&stepped, &ref, sizeof ref) == 0 ? "the same bits" : "DIFFERENT");
    free(sim);
    return memcmp(&stepped, &ref, sizeof ref) == 0 ? 0 : 1;
}
