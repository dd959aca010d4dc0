/* test_spec.c - the model as data (gait_spec, issue 22; docs/spec.md):
 *   - the default spec is valid and gives the golden objective to the bit,
 *     through gait_eval_spec with NULL and with the filled struct, and
 *     through a format -> parse round trip (the same bytes);
 *   - an edited spec changes the result (a weaker soleus, a stiffer ankle
 *     limit, a changed lever angle) and an edited copy leaves the default
 *     untouched;
 *   - gait_spec_invalid names the first bad field with its range;
 *     gait_model_init_spec, gait_sim_init_spec and gait_eval_spec refuse
 *     an invalid spec;
 *   - parse errors (unknown name, '1,25', nan, inf, 1e400, trailing text, a
 *     NUL byte, an integer field given 0.5) give GAIT_EPARSE with the line
 *     and a reason, and leave the spec untouched. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "harness.h"
#include "golden.h"
#include "../gait.h"

static int parse_fails(const char *text, int want_line)
{
    gait_spec sp, before;
    int line = -1, st;
    const char *why = NULL;
    gait_spec_default(&sp);
    before = sp;
    st = gait_spec_parse(text, strlen(text), &sp, &line, &why);
    if (st != GAIT_EPARSE || line != want_line || !why || memcmp(&sp, &before, sizeof sp) != 0) {
        printf("FAIL   parse of '%s': status %d, line %d (want %d), why %s\n", text, st, line,
               want_line, why ? why : "NULL");
        return 0;
    }
    return 1;
}

/* A caller's device: the same spring as gait_spec's AFO (k N m/rad, slack
 * at the neutral dorsiflexion), written the same way. */
typedef struct afo_user {
    double k, neutral_deg;
    long calls;
} afo_user;

static void afo_device(const gait_device_state *st, void *user, double *tau)
{
    afo_user *u = user;
    int L;
    for (L = 0; L < 2; L++)
        tau[GAIT_Q_ANKLE_R + 3 * L] -=
            u->k * (st->q[GAIT_Q_ANKLE_R + 3 * L] - u->neutral_deg * (3.14159265358979323846 / 180.0));
    u->calls++;
}

static int named(const gait_spec *sp, const char *field)
{
    const char *range = NULL, *f = gait_spec_invalid(sp, &range);
    int ok = f && !strcmp(f, field) && range && range[0] && gait_spec_check(sp) == GAIT_EINVAL;
    if (!ok) printf("FAIL   expected field %s, got %s\n", field, f ? f : "NULL");
    return ok;
}

/* The file at path (relative to the repository's top, where make test runs)
 * in a malloc'd buffer, NUL-terminated; NULL if unreadable. */
static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    long n;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (buf = malloc((size_t)n + 1)) != NULL) {
        *len = fread(buf, 1, (size_t)n, f);
        buf[*len] = '\0';
    }
    fclose(f);
    return buf;
}

/* Model version 1 stays reachable (issue 29): docs/models/v1.txt over the
 * default is version 1's foot, and with version 1's default vector
 * (docs/runs/v1/level.txt) gives that default's golden objective. */
static void test_model_v1(void)
{
    gait_spec v1, d;
    gait_result r;
    double p[GAIT_NPARAM];
    size_t nm = 0, np = 0;
    int line = 0;
    char *model = slurp("docs/models/v1.txt", &nm), *params = slurp("docs/runs/v1/level.txt", &np);
    CHECK(model != NULL && params != NULL);
    if (!model || !params) { free(model); free(params); return; }
    gait_spec_default(&d);
    CHECK(d.sphere_radius == 0.03 && d.heel[0] == -0.034 && d.heel[1] == -0.06 && d.ball[0] == 0.136 &&
          d.ball[1] == -0.06); /* version 2 */
    v1 = d;
    CHECK(gait_spec_parse(model, nm, &v1, &line, NULL) == GAIT_OK);
    CHECK(v1.sphere_radius == 0.01 && v1.heel[0] == -0.04 && v1.heel[1] == -0.08 && v1.ball[0] == 0.16 &&
          v1.ball[1] == -0.08);
    v1.sphere_radius = d.sphere_radius; /* nothing else differs */
    memcpy(v1.heel, d.heel, sizeof v1.heel);
    memcpy(v1.ball, d.ball, sizeof v1.ball);
    CHECK(memcmp(&v1, &d, offsetof(gait_spec, toe_off_debounce) + sizeof(double)) == 0);
    v1 = d;
    CHECK(gait_spec_parse(model, nm, &v1, &line, NULL) == GAIT_OK);
    gait_params_default(p);
    CHECK(gait_params_parse(params, np, p, &line) == GAIT_OK);
    CHECK(gait_eval_spec(p, NULL, &v1, &r) == GAIT_OK && r.objective == GOLDEN_V1_DEFAULT_OBJECTIVE);
    /* and under version 2 that vector is another gait */
    CHECK(gait_eval_spec(p, NULL, &d, &r) == GAIT_OK && r.objective != GOLDEN_V1_DEFAULT_OBJECTIVE);
    free(model);
    free(params);
}

void test_spec(void)
{
    gait_spec d, e, back;
    gait_result r;
    gait_model m;
    static gait_sim sim;
    double p[GAIT_NPARAM];
    char *buf;
    size_t n;
    int line = 0;
    const char *why = NULL;

    test_model_v1();
    gait_params_default(p);
    gait_spec_default(&d);
    CHECK(gait_spec_check(&d) == GAIT_OK && gait_spec_invalid(&d, NULL) == NULL);
    CHECK(named(NULL, "spec"));
    CHECK(gait_eval_spec(p, NULL, NULL, &r) == GAIT_OK && r.objective == GOLDEN_DEFAULT_OBJECTIVE);
    CHECK(gait_eval_spec(p, NULL, &d, &r) == GAIT_OK && r.objective == GOLDEN_DEFAULT_OBJECTIVE);

    /* text round trip: every field, the same bytes, the same run */
    n = gait_spec_format(&d, NULL, 0);
    CHECK(n > 1000);
    buf = malloc(n + 1);
    CHECK(buf != NULL);
    if (!buf) return;
    CHECK(gait_spec_format(&d, buf, n + 1) == n && strlen(buf) == n);
    CHECK(strstr(buf, "mtu.SOL.fmax 4000\n") != NULL && strstr(buf, "contact_k 942810\n") != NULL);
    memset(&back, 0x5a, sizeof back);
    CHECK(gait_spec_parse(buf, n, &back, &line, &why) == GAIT_OK && line == 0 && why == NULL);
    CHECK(memcmp(&back, &d, offsetof(gait_spec, toe_off_debounce) + sizeof(double)) == 0);
    CHECK(gait_eval_spec(p, NULL, &back, &r) == GAIT_OK && r.objective == GOLDEN_DEFAULT_OBJECTIVE);
    free(buf);

    /* edits change the result; the default is a copy */
    e = d;
    CHECK(gait_spec_parse("# weaker soleus\nmtu.SOL.fmax 1600\n", 34, &e, &line, &why) == GAIT_OK);
    CHECK(e.mtu[6].fmax == 1600.0 && d.mtu[6].fmax == 4000.0);
    CHECK(gait_eval_spec(p, NULL, &e, &r) == GAIT_OK && r.objective != GOLDEN_DEFAULT_OBJECTIVE);
    e = d;
    e.limit_k[2] = 500.0; /* SCONE's ankle limit stiffness */
    CHECK(gait_eval_spec(p, NULL, &e, &r) == GAIT_OK && r.objective != GOLDEN_DEFAULT_OBJECTIVE);
    e = d;
    e.mtu[4].lever[0].phi_max = 166.0; /* a lever angle outside the exact table */
    CHECK(gait_model_init_spec(&m, &e, 0.0, 0.0) == GAIT_OK);
    CHECK(m.lever_trig[4][0][0] != -0.9659258262890682 && m.lever_trig[4][0][0] < -0.96);
    CHECK(gait_eval_spec(p, NULL, &e, &r) == GAIT_OK && r.objective != GOLDEN_DEFAULT_OBJECTIVE);
    CHECK(gait_model_init_spec(&m, NULL, 0.0, 0.0) == GAIT_OK &&
          m.lever_trig[4][0][0] == -0.9659258262890682 && m.spec.mtu[6].fmax == 4000.0);

    /* invalid fields are named, in declaration order */
    e = d; e.sphere_radius = 0.0; CHECK(named(&e, "sphere_radius"));
    e = d; e.body_mass[3] = -1.0; CHECK(named(&e, "body.foot_r.mass"));
    e = d; e.mtu[0].lever[0].joint = 3; CHECK(named(&e, "mtu.ILPSO.lever0.joint"));
    e = d; e.mtu[0].lever[0].joint = -1; CHECK(named(&e, "mtu.ILPSO.lever0.joint"));
    e = d; e.mtu[7].lever[1].s = 0.5; CHECK(named(&e, "mtu.TA.lever1.s"));
    e = d; e.limit_lo[2] = -2.0; CHECK(named(&e, "limit_lo.ankle"));
    e = d; e.limit_lo[2] = -1.0; CHECK(gait_spec_check(&e) == GAIT_OK); /* no limit */
    e = d; e.contact_k = NAN; CHECK(named(&e, "contact_k"));
    e = d; e.toe_off_debounce = 1.0; e.gravity = -1.0; CHECK(named(&e, "gravity"));
    e = d; e.mtu[6].fmax = -1.0;
    CHECK(gait_model_init_spec(&m, &e, 0.0, 0.0) == GAIT_EINVAL);
    CHECK(gait_sim_init_spec(&sim, p, NULL, &e) == GAIT_EINVAL && gait_sim_done(&sim));
    CHECK(gait_eval_spec(p, NULL, &e, &r) == GAIT_EINVAL && r.objective == GAIT_OBJECTIVE_INVALID);

    /* devices: none by default (0 power); an exo and an AFO change the run
     * and report their power; a callback equal to the spec's AFO gives its
     * bits; a bad profile is named */
    CHECK(gait_eval_spec(p, NULL, &d, &r) == GAIT_OK && r.device_power == 0.0 &&
          r.device_power_pos == 0.0);
    e = d;
    e.exo_peak = 40.0, e.exo_onset = 0.25, e.exo_peak_time = 0.45, e.exo_offset = 0.6;
    CHECK(gait_eval_spec(p, NULL, &e, &r) == GAIT_OK && r.objective != GOLDEN_DEFAULT_OBJECTIVE);
    CHECK(r.device_power_pos > 1.0 && r.device_power_pos >= r.device_power);
    printf("info: ideal plantarflexion assist, 40 N m peak, on the default gait: %.1f W mean, "
           "%.1f W positive, muscles %.1f W (default %s)\n", r.device_power, r.device_power_pos,
           r.metabolic, r.end_reason == GAIT_END_TIME ? "walks" : "falls");
    e = d;
    e.exo_onset = 0.5, e.exo_peak_time = 0.4, e.exo_offset = 0.6;
    CHECK(named(&e, "exo_onset"));
    e = d;
    e.exo_onset = 0.1, e.exo_peak_time = 0.7, e.exo_offset = 0.6;
    CHECK(named(&e, "exo_offset"));
    {
        gait_result ra, rb;
        afo_user u;
        gait_env env;
        gait_env_default(&env);
        env.duration = 2.0;
        e = d;
        e.afo_k = 50.0, e.afo_neutral = 5.0;
        CHECK(gait_eval_spec(p, &env, &e, &ra) == GAIT_OK && ra.device_power != 0.0);
        u.k = 50.0, u.neutral_deg = 5.0, u.calls = 0;
        CHECK(gait_sim_set_device(NULL, afo_device, &u) == GAIT_EINVAL);
        CHECK(gait_sim_init_spec(&sim, p, &env, NULL) == GAIT_OK);
        CHECK(gait_sim_set_device(&sim, afo_device, &u) == GAIT_OK);
        gait_sim_run(&sim);
        gait_sim_result(&sim, &rb);
        CHECK(u.calls == rb.evals || u.calls > rb.evals); /* every derivative call, and the samples */
        CHECK(rb.objective == ra.objective && rb.device_power == ra.device_power);
        printf("info: a callback AFO (50 N m/rad) and gait_spec's: objective %.17g both, "
               "device power %.4f W\n", rb.objective, rb.device_power);
        CHECK(gait_sim_set_device(&sim, afo_device, &u) == GAIT_EINVAL); /* it has stepped */
        CHECK(gait_sim_init(&sim, p, &env) == GAIT_OK && sim.device == NULL);
    }

    /* parse errors */
    CHECK(parse_fails("mtu.SOL.fmax 4000\nmtu.SOL.fmx 1\n", 2));
    CHECK(parse_fails("mtu.SOL.fmax 1,25\n", 1));
    CHECK(parse_fails("\n\nmtu.SOL.fmax nan\n", 3));
    CHECK(parse_fails("mtu.SOL.fmax inf\n", 1));
    CHECK(parse_fails("mtu.SOL.fmax 1e400\n", 1));
    CHECK(parse_fails("mtu.SOL.fmax 4000 N\n", 1));
    CHECK(parse_fails("mtu.SOL.fmax\n", 1));
    CHECK(parse_fails("mtu.SOL.lever0.joint 0.5\n", 1));
    {
        const char nul[] = "gravity 9.81\ngra\0vity 1\n";
        gait_spec sp = d;
        CHECK(gait_spec_parse(nul, sizeof nul - 1, &sp, &line, &why) == GAIT_EPARSE && line == 2);
    }
    CHECK(gait_spec_parse("gravity 1", 9, NULL, &line, &why) == GAIT_EINVAL);
    e = d;
    CHECK(gait_spec_parse("gravity 1.5 # comment\n  \n# only a comment\n", 42, &e, &line, &why) == GAIT_OK &&
          e.gravity == 1.5);
}
