/* install_prog.c - a program built against an installed gait (tests/
 * check_install.sh): checks that header and library match, evaluates the
 * shipped gait for 0.5 s and prints its objective to 17 digits, so that every
 * way of linking it can be compared bit for bit. Exit 0 on success. */
#include <stdio.h>
#include <string.h>
#include <gait.h>

int main(void)
{
    gait_env env;
    gait_result r;
    double p[GAIT_NPARAM];
    int st;
    if (strcmp(gait_version(), GAIT_VERSION_STRING) != 0 ||
        gait_version_number() != GAIT_VERSION_NUMBER) {
        printf("header %s, library %s\n", GAIT_VERSION_STRING, gait_version());
        return 1;
    }
    gait_env_default(&env);
    env.duration = 0.5;
    gait_params_default(p);
    st = gait_eval(p, &env, &r);
    printf("gait %s: %s, objective %.17g\n", gait_version(), gait_status_string(st),
           r.objective);
    return st == GAIT_OK && r.end_reason == GAIT_END_TIME ? 0 : 1;
}
