/* test_env.c - environment checks (issue: embedding on every platform):
 *   - every out-of-range field is named by gait_env_invalid, with its range,
 *     and the first invalid field in declaration order wins;
 *   - the range checks do not depend on excess precision: the default (and
 *     the exact bounds written as literals) pass, also when this file is
 *     compiled for x87 (FLT_EVAL_METHOD 2);
 *   - incline = M_PI/4 (a double just below pi/4) is inside (-pi/4, pi/4);
 *   - the budgets 0 (scaled with the duration) are valid;
 *   - gait_model_init and gait_env_default write every byte, padding too. */
#include <float.h>
#include <string.h>
#include "harness.h"
#include "../gait.h"

static int named(const gait_env *e, const char *field)
{
    const char *range = "unset", *f = gait_env_invalid(e, &range);
    int ok = f && strcmp(f, field) == 0 && range && range[0] != '\0' &&
             gait_env_check(e) == GAIT_EINVAL;
    if (!ok) printf("FAIL   expected field %s, got %s (%s)\n", field, f ? f : "NULL",
                    range ? range : "NULL");
    return ok;
}

void test_env(void)
{
    gait_env d, e;
    const char *range = "unset";
    volatile double pi4 = 0.78539816339744830961566084581988; /* M_PI / 4 */

    gait_env_default(&d);
    CHECK(gait_env_check(&d) == GAIT_OK);
    CHECK(gait_env_invalid(&d, &range) == NULL && range == NULL);
    CHECK(gait_env_invalid(&d, NULL) == NULL);
    CHECK(named(NULL, "env"));

    /* the bounds themselves, as a caller writes them */
    e = d; e.h_max = 0.005; e.h_init = 0.005; e.h_min = 0.005;
    CHECK(gait_env_check(&e) == GAIT_OK);
    e = d; e.rtol = 1e-12; e.atol = 1e-15; e.duration = 3600.0; e.load = 1000.0;
    e.target_speed = 10.0;
    CHECK(gait_env_check(&e) == GAIT_OK);
    e = d; e.rtol = 1.0; e.atol = 1.0; e.target_speed = 0.0; e.max_steps = 1; e.max_evals = 7;
    CHECK(gait_env_check(&e) == GAIT_OK);
    e = d; e.incline = pi4;
    CHECK(gait_env_check(&e) == GAIT_OK);
    e.incline = -pi4;
    CHECK(gait_env_check(&e) == GAIT_OK);
    {
        gait_model m;
        CHECK(gait_model_init(&m, pi4, 1000.0) == GAIT_OK);
        CHECK(gait_model_init(&m, -pi4, 0.0) == GAIT_OK);
        CHECK(gait_model_init(&m, 0.7853981633974484, 0.0) == GAIT_EINVAL); /* next double */
    }

    /* each field named, with the examples */
    e = d; e.incline = 10.0; CHECK(named(&e, "incline"));
    e = d; e.incline = 0.7853981633974484; CHECK(named(&e, "incline"));
    e = d; e.load = -20.0; CHECK(named(&e, "load"));
    e = d; e.duration = 0.0; CHECK(named(&e, "duration"));
    e = d; e.duration = 3600.5; CHECK(named(&e, "duration"));
    e = d; e.target_speed = -0.25; CHECK(named(&e, "target_speed"));
    e = d; e.rtol = 2.385e-13; CHECK(named(&e, "rtol"));
    e = d; e.atol = 0.0; CHECK(named(&e, "atol"));
    e = d; e.h_init = 0.006; CHECK(named(&e, "h_init"));
    e = d; e.h_min = -1e-9; CHECK(named(&e, "h_min"));
    e = d; e.h_max = 0.01; e.h_init = 1e-4; CHECK(named(&e, "h_max"));
    e = d; e.max_steps = -1; CHECK(named(&e, "max_steps"));
    e = d; e.max_evals = 6; CHECK(named(&e, "max_evals"));
    e = d; e.max_evals = 1; CHECK(named(&e, "max_evals"));
    e = d; e.max_evals = -7; CHECK(named(&e, "max_evals"));
    /* 0: the budgets scaled with the duration (the default) */
    CHECK(d.max_steps == 0 && d.max_evals == 0);
    e = d; e.max_steps = 0; e.max_evals = 0; CHECK(gait_env_check(&e) == GAIT_OK);
    e = d; e.max_steps = 1; e.max_evals = 7; CHECK(gait_env_check(&e) == GAIT_OK);
    e = d; e.integrator = 2; CHECK(named(&e, "integrator"));
    e = d; e.integrator = -1; CHECK(named(&e, "integrator"));
    e = d; e.integrator = GAIT_ODE_RKC; CHECK(gait_env_check(&e) == GAIT_OK);
    e = d; e.load = 0.0 / 0.0; CHECK(named(&e, "load"));
    e = d; e.duration = DBL_MAX * 2.0; CHECK(named(&e, "duration"));
    /* the first invalid field in declaration order */
    e = d; e.atol = 0.0; e.load = -20.0; CHECK(named(&e, "load"));
    gait_env_invalid(&e, &range);
    CHECK(range && strcmp(range, "[0, 1000] kg") == 0);
    e = d; e.h_max = 0.01; gait_env_invalid(&e, &range);
    CHECK(range && strcmp(range, "(0, 0.005] s") == 0);
    e = d; e.max_evals = 3; gait_env_invalid(&e, &range);
    CHECK(range && strstr(range, ">= 7") && strstr(range, "or 0"));

    /* equal inputs, equal bytes: padding written too (issue 11: the model
     * had 4 bytes after sphere_point left as they were, so two models of the
     * same incline and load differed by memcmp) */
    {
        static gait_model ma, mb;
        gait_env ea, eb;
        memset(&ma, 0xa5, sizeof ma);
        memset(&mb, 0x5a, sizeof mb);
        CHECK(gait_model_init(&ma, 0.0523, 12.5) == GAIT_OK);
        CHECK(gait_model_init(&mb, 0.0523, 12.5) == GAIT_OK);
        CHECK(memcmp(&ma, &mb, sizeof ma) == 0);
        memset(&ea, 0xa5, sizeof ea);
        memset(&eb, 0x5a, sizeof eb);
        gait_env_default(&ea);
        gait_env_default(&eb);
        CHECK(memcmp(&ea, &eb, sizeof ea) == 0);
    }
}
