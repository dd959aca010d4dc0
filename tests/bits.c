/* bits.c - the same-bits check of one build configuration (make check-bits,
 * tests/check_bits.sh): evaluates the shipped default and the initial guess at
 * the default environment and compares both objectives with golden.h to the
 * bit; and two runs off the plane (a step, rough ground on an incline). The script compiles this file together with the library's sources
 * under each compiler and flag set it tries, the way a host program that copies
 * the sources would, and runs it (under qemu-user for other architectures).
 * Prints one line; exit status 0 if both objectives match, 1 if they differ,
 * 2 if an evaluation did not return GAIT_OK (on x87 too: the range checks
 * must not depend on excess precision). */
#include <float.h>
#include <stdio.h>
#include "golden.h"
#include "../gait.h"

int main(int argc, char **argv)
{
    double p[GAIT_NPARAM];
    gait_result rd, rg, rs, rr;
    gait_env env;
    int sd, sg, ss, sr, same;

    gait_params_default(p);
    sd = gait_eval(p, NULL, &rd);
    gait_env_default(&env);
    gait_terrain_step(&env.terrain, -0.0043, 5.0);
    ss = gait_eval(p, &env, &rs);
    gait_params_guess(p);
    sg = gait_eval(p, NULL, &rg);
    gait_env_default(&env);
    env.incline = 0.0873;
    gait_terrain_rough(&env.terrain, 0.003, 0.37, 5, -0.5);
    sr = gait_eval(p, &env, &rr);
    same = sd == GAIT_OK && sg == GAIT_OK && rd.objective == GOLDEN_DEFAULT_OBJECTIVE &&
           rg.objective == GOLDEN_GUESS_OBJECTIVE && ss == GAIT_OK && sr == GAIT_OK &&
           rs.objective == GOLDEN_STEP_OBJECTIVE && rr.objective == GOLDEN_ROUGH_OBJECTIVE;
    printf("%-28s FLT_EVAL_METHOD %d: default %a (%.17g, %s), guess %a, step %a, rough %a: %s\n",
           argc > 1 ? argv[1] : "bits", (int)FLT_EVAL_METHOD, rd.objective, rd.objective,
           gait_status_string(sd), rg.objective, rs.objective, rr.objective,
           same ? "bit-identical" : "DIFFERENT");
    if (sd != GAIT_OK || sg != GAIT_OK || ss != GAIT_OK || sr != GAIT_OK) return 2;
    return same ? 0 : 1;
}
