/* test_walk.c - the shipped walking gait (gait_params_default) walks: at the
 * default environment it stays up for the whole 10 s, its heel strikes
 * alternate between the legs, and its mean forward speed is within the
 * paper's 1.45-1.55 m/s band (Dorn et al. 2015: J_vel tolerance 0.05 m/s).
 * Also a golden value of its objective (update deliberately when the model
 * or the default vector changes; see docs/walking.md). */
#include <string.h>
#include "harness.h"
#include "golden.h"
#include "../gait.h"

/* Objective of gait_params_default() at gait_env_default(), to the bit. */
static const double golden_objective = GOLDEN_DEFAULT_OBJECTIVE;

void test_walk(void)
{
    static gait_sim sim;
    double p[GAIT_NPARAM], last_t = -1.0;
    gait_env env;
    gait_result r, r2;
    int prev[2] = {0, 0}, last_leg = -1, alternations = 0, repeats = 0, i;

    gait_params_default(p);
    gait_env_default(&env);
    for (i = 0; i < GAIT_NPARAM; i++) {
        CHECK(p[i] >= gait_param_lower(i) && p[i] <= gait_param_upper(i));
    }

    /* step through the run, recording which leg makes each heel strike */
    CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK);
    while (gait_sim_step(&sim) == GAIT_OK) {
        int L;
        for (L = 0; L < 2; L++) {
            if (sim.heel_strikes[L] == prev[L]) continue;
            prev[L] = sim.heel_strikes[L];
            if (last_leg >= 0) {
                if (L != last_leg) alternations++;
                else repeats++;
            }
            last_leg = L;
            last_t = gait_sim_time(&sim);
        }
    }
    gait_sim_result(&sim, &r);

    /* no fall: the run reaches the duration */
    CHECK(r.end_reason == GAIT_END_TIME);
    CHECK(r.t_fall == env.duration);
    CHECK(r.j_fail == 0.0);
    /* heel strikes alternate, about one step per 0.5 s, both legs alike */
    CHECK(r.heel_strikes >= 14);
    CHECK(repeats == 0);
    CHECK(alternations == r.heel_strikes - 1);
    CHECK(r.heel_strikes_leg[0] - r.heel_strikes_leg[1] <= 1 &&
          r.heel_strikes_leg[1] - r.heel_strikes_leg[0] <= 1);
    CHECK(last_t > env.duration - 1.0); /* still stepping at the end */
    /* speed within the target band */
    CHECK(r.speed >= 1.45 && r.speed <= 1.55);
    printf("info: default gait: objective %.17g (J_fail %g, J_vel %.6g, J_head %.6g, "
           "J_effort %.6g), speed %.4f m/s, heel strikes %d + %d\n",
           r.objective, r.j_fail, r.j_vel, r.j_head, r.j_effort, r.speed,
           r.heel_strikes_leg[0], r.heel_strikes_leg[1]);

    /* gait_eval gives the same bits as the stepped run */
    CHECK(gait_eval(p, &env, &r2) == GAIT_OK);
    CHECK(memcmp(&r, &r2, sizeof r) == 0);
    if (r.objective != golden_objective)
        printf("FAIL   default gait objective %a, golden %a\n", r.objective, golden_objective);
    CHECK(r.objective == golden_objective);
}
