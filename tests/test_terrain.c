/* test_terrain.c - ground that is not a plane (src/terrain.c, the terrain
 * path of src/contact.c and the fall test of src/sim.c; docs/terrain.md):
 * a flat terrain, a step of 0 and rough ground of amplitude 0 give the
 * plane's bits; a step-down changes the run, and a large one makes the
 * default gait fall after its feet reach it; rough ground is the same for a
 * seed and another for another seed; the profile's heights (linear between
 * the points, flat beyond them, the step's ramp); the contact on a slope
 * piece (penetration from the distance to the segment's line, the force
 * along its normal, rotated by the incline too) and at a kink (continuous);
 * the fall test against the ground under the COM; and every error of the
 * forms, the text and the check, each with its reason and line. */
#include <string.h>
#include "../gait.h"
#include "golden.h"
#include "harness.h"

#define HC_K 9.4281e5 /* N m^-1.5, model.md sec. 5 */

static gait_sim sim; /* 30 kB: not on the stack */

static int same_result(const gait_result *a, const gait_result *b)
{
    return memcmp(a, b, sizeof *a) == 0;
}

static void eval_env(const gait_env *env, gait_result *r)
{
    double p[GAIT_NPARAM];
    gait_params_default(p);
    CHECK(gait_eval(p, env, r) == GAIT_OK);
}

/* -------------------------------------------------- the same bits */

static void test_same_bits(void)
{
    gait_env env;
    gait_result flat, r;
    const char *why = "x";
    gait_env_default(&env);
    eval_env(&env, &flat);
    CHECK(flat.objective == GOLDEN_DEFAULT_OBJECTIVE);
    /* gait_env_default's terrain is flat and zero-filled */
    CHECK(env.terrain.kind == GAIT_TERRAIN_FLAT && env.terrain.count == 0);
    /* "flat" through the text form */
    CHECK(gait_terrain_set(&env.terrain, "flat", &why) == GAIT_OK && why == NULL);
    eval_env(&env, &r);
    CHECK(same_result(&r, &flat));
    /* a step of 0 takes the terrain path (two points, flat pieces) */
    CHECK(gait_terrain_step(&env.terrain, 0.0, 3.217) == GAIT_OK);
    CHECK(env.terrain.kind == GAIT_TERRAIN_POINTS && env.terrain.count == 2);
    eval_env(&env, &r);
    CHECK(same_result(&r, &flat));
    CHECK(gait_terrain_set(&env.terrain, "step:0@1.5", NULL) == GAIT_OK);
    eval_env(&env, &r);
    CHECK(same_result(&r, &flat));
    /* the golden runs off the plane (tests/golden.h; make check-bits) */
    CHECK(gait_terrain_step(&env.terrain, -0.0043, 5.0) == GAIT_OK);
    eval_env(&env, &r);
    CHECK(r.objective == GOLDEN_STEP_OBJECTIVE && r.end_reason == GAIT_END_TIME);
    {
        double p[GAIT_NPARAM];
        gait_env e2;
        gait_env_default(&e2);
        e2.incline = 0.0873;
        CHECK(gait_terrain_rough(&e2.terrain, 0.003, 0.37, 5, -0.5) == GAIT_OK);
        gait_params_guess(p);
        CHECK(gait_eval(p, &e2, &r) == GAIT_OK);
        CHECK(r.objective == GOLDEN_ROUGH_OBJECTIVE && r.end_reason == GAIT_END_FALL);
    }
    /* rough ground of amplitude 0: every vertex at 0 */
    CHECK(gait_terrain_rough(&env.terrain, 0.0, 0.437, 7, 0.0) == GAIT_OK);
    eval_env(&env, &r);
    CHECK(same_result(&r, &flat));
}

/* ---------------------------------------------------------- steps */

/* The first time (s) a sphere centre of the default gait's level run
 * reaches x along the ground (0 if never within the run). */
static double time_reached(double x)
{
    double p[GAIT_NPARAM];
    gait_params_default(p);
    CHECK(gait_sim_init(&sim, p, NULL) == GAIT_OK);
    while (gait_sim_step(&sim) == GAIT_OK) {
        int i;
        for (i = 0; i < GAIT_NSPHERE; i++) {
            double c[2];
            gait_point(&sim.model, sim.ode.y, NULL, sim.model.sphere_point[i], c, NULL);
            if (c[0] >= x) return gait_sim_time(&sim);
        }
    }
    return 0.0;
}

static void test_steps(void)
{
    gait_env env;
    gait_result flat, small, small2, big;
    double t_reach = time_reached(5.0);
    gait_env_default(&env);
    eval_env(&env, &flat);
    CHECK(t_reach > 2.0 && t_reach < 5.0);
    /* a 4.3 mm step-down at 5 m: walked, and a different run */
    CHECK(gait_terrain_step(&env.terrain, -0.0043, 5.0) == GAIT_OK);
    eval_env(&env, &small);
    CHECK(small.end_reason == GAIT_END_TIME);
    CHECK(small.objective != flat.objective);
    CHECK(fabs(small.objective - flat.objective) < 0.1);
    eval_env(&env, &small2); /* deterministic */
    CHECK(same_result(&small, &small2));
    /* 10 cm down at 5 m: the default gait falls, after its feet get there */
    CHECK(gait_terrain_step(&env.terrain, -0.1, 5.0) == GAIT_OK);
    eval_env(&env, &big);
    CHECK(big.end_reason == GAIT_END_FALL || big.end_reason == GAIT_END_RANGE);
    CHECK(big.t_fall > t_reach);
    printf("info: terrain: the default gait's feet reach 5 m at %.3f s; a 4.3 mm step-down there: R %.10g "
           "(level %.10g); 10 cm: falls at %.3f s\n", t_reach, small.objective, flat.objective, big.t_fall);
}

/* ---------------------------------------------------- rough ground */

static void test_rough(void)
{
    gait_terrain t, t2;
    gait_env env;
    gait_result a, b, c;
    double lo = 1.0, hi = -1.0, sum = 0.0, diff = 0.0;
    long k, n = 20000;
    CHECK(gait_terrain_rough(&t, 0.0173, 0.29, 12345, 1.5) == GAIT_OK);
    CHECK(gait_terrain_rough(&t2, 0.0173, 0.29, 12346, 1.5) == GAIT_OK);
    /* flat before the first vertex, 0 at it, linear between vertices */
    CHECK(gait_terrain_height(&t, -3.0, NULL) == 0.0);
    CHECK(gait_terrain_height(&t, 1.5, NULL) == 0.0);
    {
        double h1 = gait_terrain_height(&t, 1.5 + 0.29, NULL), h2 = gait_terrain_height(&t, 1.5 + 0.58, NULL);
        double s, mid = gait_terrain_height(&t, 1.5 + 0.29 * 1.25, &s);
        CHECK_NEAR(mid, h1 + 0.25 * (h2 - h1), 1e-15);
        CHECK_NEAR(s, (h2 - h1) / 0.29, 1e-12);
    }
    /* vertex heights: in [-A, A), spread over it, centred, seed-dependent */
    for (k = 1; k <= n; k++) {
        double h = gait_terrain_height(&t, 1.5 + (double)k * 0.29, NULL);
        if (h < lo) lo = h;
        if (h > hi) hi = h;
        sum += h;
        diff += fabs(h - gait_terrain_height(&t2, 1.5 + (double)k * 0.29, NULL));
    }
    CHECK(lo >= -0.0173 && hi < 0.0173);
    CHECK(lo < -0.017 && hi > 0.017);
    CHECK(fabs(sum / (double)n) < 0.0173 * 0.02);
    CHECK(diff / (double)n > 0.0173 * 0.5); /* uniform: mean |a - b| = 2A/3 */
    /* far along: still defined and bounded (no table behind it) */
    CHECK(fabs(gait_terrain_height(&t, 123456.789, NULL)) < 0.0173);
    /* the same seed, the same run; another seed, another */
    gait_env_default(&env);
    CHECK(gait_terrain_rough(&env.terrain, 0.004, 0.5, 12345, 2.0) == GAIT_OK);
    eval_env(&env, &a);
    eval_env(&env, &b);
    CHECK(same_result(&a, &b));
    env.terrain.seed = 12346;
    eval_env(&env, &c);
    CHECK(c.objective != a.objective);
    printf("info: terrain: rough 4 mm every 0.5 m from 2 m, seed 12345: R %.10g, ends %d at %.2f s; seed "
           "12346: R %.10g, ends %d at %.2f s\n", a.objective, a.end_reason, a.t_end, c.objective,
           c.end_reason, c.t_end);
}

/* ---------------------------------------------------- the profile */

static void test_profile(void)
{
    gait_terrain t;
    static const char text[] = "# a ramp and a plateau\n-1.25 0.01\n0.5 0.0325 # up\n\n2.75 0.0325\n4 -0.02\n";
    int line = -1;
    const char *why = "x";
    double s;
    CHECK(gait_terrain_parse(text, sizeof text - 1, &t, &line, &why) == GAIT_OK);
    CHECK(why == NULL && t.kind == GAIT_TERRAIN_POINTS && t.count == 4);
    CHECK(gait_terrain_invalid(&t, NULL, NULL) == NULL);
    /* flat beyond the ends, linear between */
    CHECK(gait_terrain_height(&t, -7.0, &s) == 0.01 && s == 0.0);
    CHECK(gait_terrain_height(&t, 9.0, &s) == -0.02 && s == 0.0);
    CHECK_NEAR(gait_terrain_height(&t, -0.375, &s), 0.02125, 1e-15);
    CHECK_NEAR(s, 0.0225 / 1.75, 1e-15);
    CHECK(gait_terrain_height(&t, 1.7, NULL) == 0.0325);
    CHECK_NEAR(gait_terrain_height(&t, 3.375, NULL), 0.00625, 1e-15);
    CHECK(gait_terrain_height(&t, 0.5, NULL) == 0.0325);
    /* NaN and infinite x: 0; NULL or invalid terrain: 0 */
    CHECK(gait_terrain_height(&t, NAN, &s) == 0.0 && s == 0.0);
    CHECK(gait_terrain_height(&t, -INFINITY, NULL) == 0.0);
    CHECK(gait_terrain_height(NULL, 1.0, NULL) == 0.0);
    /* a step: 0 to x, its ramp, then the height */
    CHECK(gait_terrain_step(&t, -0.0731, 2.5) == GAIT_OK);
    CHECK(gait_terrain_height(&t, 2.5, NULL) == 0.0);
    CHECK_NEAR(gait_terrain_height(&t, 2.5 + GAIT_TERRAIN_STEP_WIDTH / 2, NULL), -0.0731 / 2, 1e-12);
    CHECK(gait_terrain_height(&t, 2.5 + GAIT_TERRAIN_STEP_WIDTH, NULL) == -0.0731);
    CHECK(gait_terrain_height(&t, 80.0, NULL) == -0.0731);
    CHECK(gait_terrain_set(&t, "step:0.035@-1.25", NULL) == GAIT_OK);
    CHECK(t.count == 2 && t.x[0] == -1.25 && t.h[0] == 0.0 && t.h[1] == 0.035);
    CHECK(gait_terrain_set(&t, "rough:0.025:0.4:77", NULL) == GAIT_OK);
    CHECK(t.kind == GAIT_TERRAIN_ROUGH && t.amplitude == 0.025 && t.cell == 0.4 && t.seed == 77 &&
          t.start == 0.0);
    CHECK(gait_terrain_set(&t, "rough:0.025:0.4:4294967295:-3.5", NULL) == GAIT_OK);
    CHECK(t.seed == 4294967295UL && t.start == -3.5);
}

/* ------------------------------------------------------- contact */

/* A default model posed with all joints straight, its hip at (x, y). */
static void pose(double *q, double x, double y)
{
    memset(q, 0, sizeof(double) * GAIT_NQ);
    q[GAIT_Q_X] = x;
    q[GAIT_Q_Y] = y;
}

/* The contact of sphere 0 (heel_r) alone against the slope line through
 * (x0, h0) of angle th on a model of incline a: the terrain is that one
 * long segment, the hip is placed so that heel_r penetrates its line by pen,
 * and the force must be k pen^1.5 along the segment's normal rotated by a
 * (no velocity: no damping, no friction). */
static void check_slope(double a, double th, double pen)
{
    gait_model m;
    gait_terrain t;
    double q[GAIT_NQ], c[2], f[GAIT_NSPHERE][2], pt[GAIT_NSPHERE][2], nr[GAIT_NSPHERE][2];
    double x0 = 0.37, h0 = 0.011, len = 3.0, nu, nw, N[2], u, w, d;
    int i;
    CHECK(gait_model_init(&m, a, 0.0) == GAIT_OK);
    memset(&t, 0, sizeof t);
    t.kind = GAIT_TERRAIN_POINTS;
    t.count = 2;
    t.x[0] = x0 - len * cos(th), t.h[0] = h0 - len * sin(th);
    t.x[1] = x0 + len * cos(th), t.h[1] = h0 + len * sin(th);
    CHECK(gait_terrain_invalid(&t, NULL, NULL) == NULL);
    nu = -sin(th), nw = cos(th); /* the segment's normal in the ground frame */
    /* the heel's centre, with the hip at the origin, in the ground frame */
    pose(q, 0.0, 0.0);
    gait_point(&m, q, NULL, m.sphere_point[0], c, NULL);
    u = c[0] * m.ground_t[0] + c[1] * m.ground_t[1];
    w = c[0] * m.ground_n[0] + c[1] * m.ground_n[1];
    /* move the hip along the ground normal by s so that the heel's
     * distance to the line, (u - x0, w + s - h0) . (nu, nw), is r - pen;
     * the ball, 17 cm ahead along the foot, stays clear on a gentle slope */
    d = (u - x0) * nu + (w - h0) * nw;
    {
        double s = (m.sphere_radius - pen - d) / nw;
        pose(q, s * m.ground_n[0], s * m.ground_n[1]);
    }
    CHECK(gait_contact_terrain(&m, &t, q, NULL, f, pt, nr) >= 1);
    CHECK_REL(f[0][1], HC_K * pen * sqrt(pen), 1e-9, 0.0);
    CHECK(f[0][0] == 0.0);
    N[0] = nu * m.ground_t[0] + nw * m.ground_n[0];
    N[1] = nu * m.ground_t[1] + nw * m.ground_n[1];
    CHECK_NEAR(nr[0][0], N[0], 1e-15);
    CHECK_NEAR(nr[0][1], N[1], 1e-15);
    CHECK_NEAR(nr[0][0], -sin(a + th), 1e-15);
    CHECK_NEAR(nr[0][1], cos(a + th), 1e-15);
    /* the contact point: the midpoint of the overlap along that normal */
    gait_point(&m, q, NULL, m.sphere_point[0], c, NULL);
    for (i = 0; i < 2; i++) CHECK_NEAR(pt[0][i], c[i] - (m.sphere_radius - pen / 2) * N[i], 1e-12);
    /* an invalid terrain is taken as the plane, not read out of its table */
    {
        double f2[GAIT_NSPHERE][2], f3[GAIT_NSPHERE][2];
        gait_terrain bad = t;
        bad.count = 0;
        gait_contact_terrain(&m, &bad, q, NULL, f2, NULL, NULL);
        gait_contact_terrain(&m, NULL, q, NULL, f3, NULL, NULL);
        CHECK(memcmp(f2, f3, sizeof f2) == 0);
    }
    /* the plane (NULL terrain) is gait_contact */
    {
        double f2[GAIT_NSPHERE][2], f3[GAIT_NSPHERE][2], zero[GAIT_NQ] = {0};
        CHECK(gait_contact_terrain(&m, NULL, q, zero, f2, NULL, NULL) == gait_contact(&m, q, zero, f3, NULL));
        CHECK(memcmp(f2, f3, sizeof f2) == 0);
    }
}

static void test_contact_slope(void)
{
    check_slope(0.0, 0.1107, 0.0023);
    check_slope(0.0, -0.2317, 0.0041);
    check_slope(0.0873, 0.0591, 0.0017);
    check_slope(-0.1745, -0.0712, 0.0031);
}

/* Across a convex kink (a 30 deg ridge) and a step's ramp the normal force
 * of a sphere moved along u at a fixed height changes by little between
 * positions 0.05 mm apart: no jump where the piece under its centre changes
 * (the nearest point, not the piece below, decides). */
static void test_contact_kink(void)
{
    gait_model m;
    gait_terrain t;
    double q[GAIT_NQ], c[2], f[GAIT_NSPHERE][2], prev = -1.0, worst = 0.0, x;
    int k;
    CHECK(gait_model_init(&m, 0.0, 0.0) == GAIT_OK);
    for (k = 0; k < 2; k++) {
        memset(&t, 0, sizeof t);
        t.kind = GAIT_TERRAIN_POINTS;
        if (k == 0) { /* a ridge */
            t.count = 3;
            t.x[0] = -1.0, t.h[0] = -0.5774;
            t.x[1] = 0.0, t.h[1] = 0.0;
            t.x[2] = 1.0, t.h[2] = -0.5774;
        } else {
            CHECK(gait_terrain_step(&t, -0.05, 0.0) == GAIT_OK);
        }
        pose(q, 0.0, 0.0);
        gait_point(&m, q, NULL, m.sphere_point[0], c, NULL);
        prev = -1.0;
        worst = 0.0;
        for (x = -0.04; x < 0.04; x += 0.00005) {
            double fn;
            /* the heel's centre at (x, r - 2 mm) over the kink at 0 */
            pose(q, x - c[0], m.sphere_radius - 0.002 - c[1]);
            gait_contact_terrain(&m, &t, q, NULL, f, NULL, NULL);
            fn = f[0][1];
            if (prev >= 0.0 && fabs(fn - prev) > worst) worst = fabs(fn - prev);
            prev = fn;
        }
        /* 2 mm at the kink is k 0.002^1.5 = 84 N; a jump of the piece
         * under the centre would change it by tens of N */
        CHECK(worst < 4.0);
    }
}

/* ---------------------------------------------------- the fall test */

static void test_fall_relative(void)
{
    gait_env env;
    gait_result flat, r;
    gait_env_default(&env);
    eval_env(&env, &flat);
    /* the whole ground 0.5 m lower (one point, flat both ways): the COM is
     * about 0.5 m above the plane y = 0, below the 0.7 m of the fall test,
     * but 1 m above the ground under it: walks, as on the plane */
    memset(&env.terrain, 0, sizeof env.terrain);
    env.terrain.kind = GAIT_TERRAIN_POINTS;
    env.terrain.count = 1;
    env.terrain.h[0] = -0.5;
    eval_env(&env, &r);
    CHECK(r.end_reason == GAIT_END_TIME);
    CHECK(fabs(r.objective - flat.objective) < 0.05);
    /* the same on an incline: h is along its normal, h / cos a vertically */
    env.incline = 0.05;
    eval_env(&env, &r);
    CHECK(r.t_end > 1.0);
}

/* ------------------------------------------------------- errors */

static void parse_fails(const char *text, int want_line, const char *want_why)
{
    gait_terrain t;
    int line = -1;
    const char *why = NULL;
    memset(&t, 0x5a, sizeof t);
    CHECK(gait_terrain_parse(text, strlen(text), &t, &line, &why) == GAIT_EPARSE);
    CHECK(line == want_line);
    CHECK(why && !strncmp(why, want_why, strlen(want_why)));
    if (!why || strncmp(why, want_why, strlen(want_why)))
        printf("  text '%s': why '%s', want '%s'\n", text, why ? why : "(null)", want_why);
    { /* untouched */
        unsigned char b[sizeof t];
        memset(b, 0x5a, sizeof b);
        CHECK(memcmp(&t, b, sizeof t) == 0);
    }
}

static void set_fails(const char *spec, const char *want_why)
{
    gait_terrain t;
    const char *why = NULL;
    memset(&t, 0x5a, sizeof t);
    CHECK(gait_terrain_set(&t, spec, &why) == GAIT_EPARSE);
    CHECK(why && !strncmp(why, want_why, strlen(want_why)));
    if (!why || strncmp(why, want_why, strlen(want_why)))
        printf("  spec '%s': why '%s', want '%s'\n", spec, why ? why : "(null)", want_why);
}

static void test_errors(void)
{
    gait_terrain t;
    gait_env env;
    char big[GAIT_TERRAIN_MAXPOINT * 16 + 64];
    const char *r = NULL, *why;
    int i, idx, line;
    size_t n = 0, n256 = 0;
    /* text */
    parse_fails("0 0\n1 0.01\n0.5 0.02\n", 3, "x not above the previous point's");
    parse_fails("0 0\n0 0.01\n", 2, "x not above the previous point's");
    parse_fails("0 0\n\n1 nan\n", 3, "not finite");
    parse_fails("inf 0\n", 1, "not finite");
    parse_fails("0 1e400\n", 1, "out of range (beyond the largest double");
    parse_fails("1,5 0\n", 1, "not a number (use '.'");
    parse_fails("# c\n0\n", 2, "one number on the line");
    parse_fails("0 0 7\n", 1, "trailing text after the height");
    parse_fails("0 0\nabc 1\n", 2, "not a number");
    parse_fails("0 11\n", 1, "height out of range");
    parse_fails("2e6 0\n", 1, "x out of range");
    parse_fails("", 0, "no points");
    parse_fails("# only a comment\n\n", 0, "no points");
    {
        static const char nul[] = "0 0\n1\0 2\n";
        int ln = -1;
        CHECK(gait_terrain_parse(nul, sizeof nul - 1, &t, &ln, &why) == GAIT_EPARSE && ln == 2 &&
              !strncmp(why, "a NUL or control byte", 21));
    }
    for (i = 0; i <= GAIT_TERRAIN_MAXPOINT; i++) {
        if (i == GAIT_TERRAIN_MAXPOINT) n256 = n;
        n += (size_t)sprintf(big + n, "%d 0.001\n", i);
    }
    parse_fails(big, GAIT_TERRAIN_MAXPOINT + 1, "more than GAIT_TERRAIN_MAXPOINT");
    big[n256] = '\0'; /* exactly 256 points */
    CHECK(gait_terrain_parse(big, strlen(big), &t, &line, &why) == GAIT_OK && t.count == GAIT_TERRAIN_MAXPOINT);
    CHECK(gait_terrain_parse(NULL, 0, NULL, &line, &why) == GAIT_EINVAL);
    CHECK(gait_terrain_parse(NULL, 3, &t, &line, &why) == GAIT_EINVAL);
    /* text forms */
    set_fails("hill", "unknown terrain");
    set_fails("file:x.txt", "unknown terrain");
    set_fails("step:0.1", "a step is step:H@X");
    set_fails("step:abc@1", "not a number");
    set_fails("step:@1", "a number is missing");
    set_fails("step:nan@1", "not finite");
    set_fails("step:20@1", "step height out of range");
    set_fails("step:-0.1@2e6", "step position out of range");
    set_fails("rough:0.1:1", "rough ground is rough:A:L:SEED");
    set_fails("rough:0.1:1:2:3:4", "rough ground is rough:A:L:SEED");
    set_fails("rough:0.1:0:1", "rough cell length out of range");
    set_fails("rough:-0.01:1:1", "rough amplitude out of range");
    set_fails("rough:0.01:1:-3", "the seed is not a whole number");
    set_fails("rough:0.01:1:4294967296", "the seed is not a whole number");
    set_fails("rough:0.01:1:1.5", "the seed is not a whole number");
    set_fails("rough:0.01:1:1:5e6", "rough start out of range");
    CHECK(gait_terrain_set(NULL, "flat", &why) == GAIT_EINVAL);
    CHECK(gait_terrain_set(&t, NULL, &why) == GAIT_EINVAL);
    CHECK(gait_terrain_step(NULL, 0.1, 1.0) == GAIT_EINVAL);
    CHECK(gait_terrain_step(&t, NAN, 1.0) == GAIT_EINVAL);
    CHECK(gait_terrain_rough(&t, 0.1, 1.0, 4294967296UL > 4294967295UL ? 4294967295UL : 0, INFINITY) == GAIT_EINVAL);
    /* the check names the field, its range and the point */
    CHECK(gait_terrain_step(&t, -0.05, 1.0) == GAIT_OK);
    t.x[1] = 0.5;
    CHECK(!strcmp(gait_terrain_invalid(&t, &idx, &r), "terrain.x") && idx == 1 && r != NULL);
    t.x[1] = 1.001;
    t.h[0] = NAN;
    CHECK(!strcmp(gait_terrain_invalid(&t, &idx, &r), "terrain.h") && idx == 0);
    t.h[0] = 0.0;
    t.count = 0;
    CHECK(!strcmp(gait_terrain_invalid(&t, &idx, &r), "terrain.count") && idx == -1);
    t.count = GAIT_TERRAIN_MAXPOINT + 1;
    CHECK(!strcmp(gait_terrain_invalid(&t, NULL, NULL), "terrain.count"));
    t.kind = 7;
    CHECK(!strcmp(gait_terrain_invalid(&t, NULL, NULL), "terrain.kind"));
    CHECK(!strcmp(gait_terrain_invalid(NULL, NULL, NULL), "terrain"));
    CHECK(gait_terrain_rough(&t, 0.01, 0.5, 3, 0.0) == GAIT_OK);
    t.cell = 0.0;
    CHECK(!strcmp(gait_terrain_invalid(&t, NULL, NULL), "terrain.cell"));
    t.cell = 0.5, t.amplitude = INFINITY;
    CHECK(!strcmp(gait_terrain_invalid(&t, NULL, NULL), "terrain.amplitude"));
    /* an env with a bad terrain: refused, named, its range known */
    gait_env_default(&env);
    CHECK(gait_terrain_step(&env.terrain, -0.05, 1.0) == GAIT_OK);
    env.terrain.x[1] = -2.0;
    CHECK(gait_env_check(&env) == GAIT_EINVAL);
    CHECK(!strcmp(gait_env_invalid(&env, &r), "terrain.x") && r != NULL);
    CHECK(gait_env_range("terrain.x") == r);
    CHECK(gait_env_range("terrain.seed") != NULL);
    {
        double p[GAIT_NPARAM];
        gait_result res;
        gait_params_default(p);
        CHECK(gait_eval(p, &env, &res) == GAIT_EINVAL && res.objective == GAIT_OBJECTIVE_INVALID);
    }
}

void test_terrain(void)
{
    test_same_bits();
    test_profile();
    test_contact_slope();
    test_contact_kink();
    test_errors();
    test_steps();
    test_rough();
    test_fall_relative();
}
