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
 *     NUL byte, an integer field given 0.5, or one beyond int's range such as
 *     1e10, which was converted to int before its range was known: undefined
 *     behaviour) give GAIT_EPARSE with the line and a reason, and leave the
 *     spec untouched;
 *   - the lever trigonometry (issue 36): every angle of spec.c's table of
 *     fixed values gets its own sine and cosine as phi_max and its sine as
 *     phi_ref - phi_max, in every lever slot, as does every half degree of
 *     the range (the cosines of -40, -30, 25 and 30 deg were 0); the rows
 *     whose cosine that fixed are read for their sine alone by every shipped
 *     model (the default, the presets' models, docs/models/), so those keep
 *     their bits; a lever at exactly 30 deg walks as one at 30 + 1e-9 deg. */
#define _POSIX_C_SOURCE 200112L
#include <dirent.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "harness.h"
#include "golden.h"
#include "../gait.h"
#include "../src/gait_internal.h"

/* text is refused on line want_line with a reason (containing why_has, if
 * not NULL), and the spec is untouched. */
static int parse_fails_why(const char *text, int want_line, const char *why_has)
{
    gait_spec sp, before;
    int line = -1, st;
    const char *why = NULL;
    gait_spec_default(&sp);
    before = sp;
    st = gait_spec_parse(text, strlen(text), &sp, &line, &why);
    if (st != GAIT_EPARSE || line != want_line || !why || (why_has && !strstr(why, why_has)) ||
        memcmp(&sp, &before, sizeof sp) != 0) {
        printf("FAIL   parse of '%s': status %d, line %d (want %d), why %s\n", text, st, line,
               want_line, why ? why : "NULL");
        return 0;
    }
    return 1;
}

static int parse_fails(const char *text, int want_line) { return parse_fails_why(text, want_line, NULL); }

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

/* An integer field given a value beyond int's range: refused with the
 * range as the reason (not "not an integer"), spec untouched. */
static int int_out_of_range(const char *text) { return parse_fails_why(text, 1, "range"); }

#define TEST_PI 3.14159265358979323846

/* Every lever slot's trigonometry with phi_max = pmax and phi_ref = pref
 * against libm's sine and cosine of the angles in radians (tol); counts the
 * bad values into *bad, printing the first few. */
static void lever_trig_against_libm(double pmax, double pref, double tol, long *bad)
{
    gait_spec sp;
    double trig[8][2][3];
    int i, k, c;
    gait_spec_default(&sp);
    for (i = 0; i < 8; i++)
        for (k = 0; k < 2; k++) {
            sp.mtu[i].lever[k].phi_max = pmax;
            sp.mtu[i].lever[k].phi_ref = pref;
        }
    gaitS_lever_trig(&sp, trig);
    for (i = 0; i < 8; i++)
        for (k = 0; k < 2; k++) {
            const double want[3] = {cos(pmax * (TEST_PI / 180.0)), sin(pmax * (TEST_PI / 180.0)),
                                    sin((pref - pmax) * (TEST_PI / 180.0))};
            for (c = 0; c < 3; c++)
                if (!(fabs(trig[i][k][c] - want[c]) <= tol)) {
                    if (++*bad <= 5)
                        printf("FAIL   lever trig [%d][%d][%d] for phi_max %g, phi_ref %g: "
                               "%.17g, libm %.17g\n", i, k, c, pmax, pref, trig[i][k][c], want[c]);
                }
        }
}

/* Which angles of the fixed table a model's variable levers read: bit i of
 *cos_rows for phi_max (sine and cosine), of *sin_rows for phi_ref - phi_max
 * (sine only). Constant levers read neither. */
static void table_rows_read(const gait_spec *sp, unsigned *cos_rows, unsigned *sin_rows)
{
    int i, k, r;
    double deg;
    for (i = 0; i < 8; i++)
        for (k = 0; k < 2; k++) {
            const gait_lever *lv = &sp->mtu[i].lever[k];
            if (!lv->variable || lv->joint < 0) continue;
            for (r = 0; gaitS_exact_angle(r, &deg); r++) {
                if (lv->phi_max == deg) *cos_rows |= 1u << r;
                if (lv->phi_ref - lv->phi_max == deg) *sin_rows |= 1u << r;
            }
        }
}

/* The table's angles of the bits in rows, as text. */
static const char *rows_text(unsigned rows, char *buf, size_t cap)
{
    int r;
    double deg;
    size_t n = 0;
    buf[0] = '\0';
    for (r = 0; gaitS_exact_angle(r, &deg) && n < cap; r++)
        if (rows & (1u << r)) n += (size_t)snprintf(buf + n, cap - n, "%s%g", n ? " " : "", deg);
    return buf;
}

/* The model files of docs/models/ and docs/models/v1/ over the default, read
 * from the working directory or its parent: the rows they read (added to *cos_rows,
 * *sin_rows); the number of files, -1 if the directory is not found. */
static int model_files_rows(unsigned *cos_rows, unsigned *sin_rows, int *bad)
{
    const char *dirs[4] = {"docs/models", "../docs/models", "docs/models/v1", "../docs/models/v1"};
    int d, files = 0, found = 0;
    for (d = 0; d < 4; d++) {
        DIR *dir = opendir(dirs[d]);
        struct dirent *de;
        if (!dir || (d % 2 == 1 && found & (1 << (d - 1)))) { /* the first found of each pair */
            if (dir) closedir(dir);
            continue;
        }
        found |= 1 << d;
        while ((de = readdir(dir)) != NULL) {
            char path[512], text[8192];
            size_t n, len = strlen(de->d_name);
            FILE *f;
            gait_spec sp;
            if (len < 5 || strcmp(de->d_name + len - 4, ".txt") != 0) continue;
            snprintf(path, sizeof path, "%s/%s", dirs[d], de->d_name);
            f = fopen(path, "rb");
            if (!f) continue;
            n = fread(text, 1, sizeof text, f);
            fclose(f);
            gait_spec_default(&sp);
            if (n == sizeof text || gait_spec_parse(text, n, &sp, NULL, NULL) != GAIT_OK ||
                gait_spec_check(&sp) != GAIT_OK) {
                printf("FAIL   model file %s: not read\n", path);
                ++*bad;
                continue;
            }
            table_rows_read(&sp, cos_rows, sin_rows);
            files++;
        }
        closedir(dir);
    }
    return found ? files : -1;
}

static void test_lever_table(void)
{
    gait_spec d, e;
    gait_model m;
    gait_env env;
    gait_result r0, r1;
    double p[GAIT_NPARAM], deg, x;
    long bad = 0;
    int i, rows = 0, files, file_bad = 0;
    unsigned cos_rows = 0, sin_rows = 0, fixed_cos = 0;
    int nfixed = 0;
    char b1[128], b2[128];

    gait_spec_default(&d);
    /* every row in both uses, through gait_model_init_spec (TA's lever) and
     * in every lever slot; the table's values are within 3e-16 of the exact
     * ones, libm's of the rounded radians within about as much */
    for (i = 0; gaitS_exact_angle(i, &deg); i++) {
        double rad = deg * (TEST_PI / 180.0);
        rows++;
        e = d;
        e.mtu[7].lever[0].phi_max = deg;
        e.mtu[7].lever[0].phi_ref = deg + 0.5;
        CHECK(gait_model_init_spec(&m, &e, 0.0, 0.0) == GAIT_OK);
        CHECK_NEAR(m.lever_trig[7][0][0], cos(rad), 1e-15);
        CHECK_NEAR(m.lever_trig[7][0][1], sin(rad), 1e-15);
        e.mtu[7].lever[0].phi_max = 0.5;
        e.mtu[7].lever[0].phi_ref = deg + 0.5; /* phi_ref - phi_max = deg exactly */
        CHECK(gait_model_init_spec(&m, &e, 0.0, 0.0) == GAIT_OK);
        CHECK_NEAR(m.lever_trig[7][0][2], sin(rad), 1e-15);
        lever_trig_against_libm(deg, deg + 0.5, 1e-15, &bad);
        lever_trig_against_libm(0.5, deg + 0.5, 1e-15, &bad);
        lever_trig_against_libm(deg, 0.0, 1e-15, &bad); /* -deg: the table's or computed */
        if (deg == -40.0 || deg == -30.0 || deg == 25.0 || deg == 30.0) {
            fixed_cos |= 1u << i;
            nfixed++;
        }
    }
    CHECK(rows >= 10 && rows <= 32);
    CHECK(nfixed == 4); /* the four rows whose cosine was 0 are in the table */
    /* every half degree of the range as phi_max (whatever the table holds),
     * and phi_ref - phi_max from -360 to 720; wider tolerance for |x| up
     * to 4 pi (the rounding of the radians) */
    for (x = -360.0; x <= 360.0; x += 0.5) lever_trig_against_libm(x, x / 2.0 + 180.0, 4e-15, &bad);
    for (x = -360.0; x <= 360.0; x += 0.5) lever_trig_against_libm(0.0, x, 4e-15, &bad);
    for (x = -360.0; x <= 360.0; x += 0.5) lever_trig_against_libm(-360.0, x, 4e-15, &bad);
    CHECK(bad == 0);

    /* the shipped models: the default, the presets' models, docs/models/ */
    table_rows_read(&d, &cos_rows, &sin_rows);
    for (i = 0; i < gait_preset_count(); i++) {
        CHECK(gait_preset_spec(i, &e) == GAIT_OK);
        table_rows_read(&e, &cos_rows, &sin_rows);
    }
    files = model_files_rows(&cos_rows, &sin_rows, &file_bad);
    CHECK(file_bad == 0);
    printf("info: lever table: the default, %d preset models and %d files of docs/models and docs/models/v1%s read "
           "phi_max at %s (sine and cosine), phi_ref - phi_max at %s (sine)\n", gait_preset_count(),
           files < 0 ? 0 : files, files < 0 ? " (not found, skipped)" : "",
           rows_text(cos_rows, b1, sizeof b1), rows_text(sin_rows, b2, sizeof b2));
    CHECK(cos_rows != 0 && sin_rows != 0);
    CHECK((cos_rows & fixed_cos) == 0); /* none reads a corrected cosine: same bits */

    /* a lever at exactly 30 deg behaves as its neighbours (it fell at 0.98 s
     * with a moment arm of 0, against 1.59 s at 30 + 1e-9 deg) */
    gait_params_default(p);
    gait_env_default(&env);
    env.duration = 2.0;
    e = d;
    e.mtu[7].lever[0].phi_max = 30.0;
    CHECK(gait_model_init_spec(&m, &e, 0.0, 0.0) == GAIT_OK && m.lever_trig[7][0][0] > 0.866);
    CHECK(gait_eval_spec(p, &env, &e, &r0) == GAIT_OK);
    e.mtu[7].lever[0].phi_max = 30.0 + 1e-9;
    CHECK(gait_eval_spec(p, &env, &e, &r1) == GAIT_OK);
    printf("info: TA's phi_max at 30 deg: ends %.3f s (%d), at 30 + 1e-9 deg %.3f s (%d)\n",
           r0.t_end, r0.end_reason, r1.t_end, r1.end_reason);
    CHECK(r0.end_reason == r1.end_reason && fabs(r0.t_end - r1.t_end) < 0.01);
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
    /* integer fields beyond int's range, and non-finite ones */
    CHECK(int_out_of_range("mtu.SOL.lever0.joint 1e10\n"));
    CHECK(int_out_of_range("mtu.SOL.lever0.joint -1e10\n"));
    CHECK(int_out_of_range("mtu.SOL.lever0.joint 1e300\n"));
    CHECK(int_out_of_range("mtu.SOL.lever0.joint -1e300\n"));
    CHECK(int_out_of_range("mtu.TA.lever1.variable 2147483648\n"));
    CHECK(int_out_of_range("mtu.TA.lever1.variable -2147483649\n"));
    CHECK(int_out_of_range("mtu.TA.lever1.variable 0x1p31\n"));
    CHECK(parse_fails("mtu.SOL.lever0.joint nan\n", 1));
    CHECK(parse_fails("mtu.SOL.lever0.joint inf\n", 1));
    CHECK(parse_fails("mtu.SOL.lever0.joint -inf\n", 1));
    CHECK(parse_fails("mtu.SOL.lever0.joint 1e400\n", 1));
    CHECK(parse_fails("mtu.SOL.lever0.joint 2147483647.5\n", 1));
    /* int's ends themselves are integers (then out of the field's range) */
    e = d;
    CHECK(gait_spec_parse("mtu.SOL.lever0.joint 2147483647\n", 32, &e, &line, &why) == GAIT_OK &&
          e.mtu[6].lever[0].joint == 2147483647 && named(&e, "mtu.SOL.lever0.joint"));
    e = d;
    CHECK(gait_spec_parse("mtu.SOL.lever0.joint -2147483648\n", 33, &e, &line, &why) == GAIT_OK &&
          e.mtu[6].lever[0].joint == -2147483647 - 1 && named(&e, "mtu.SOL.lever0.joint"));
    e = d;
    CHECK(gait_spec_parse("mtu.SOL.lever0.joint -0\n", 24, &e, &line, &why) == GAIT_OK &&
          e.mtu[6].lever[0].joint == 0);
    {
        const char nul[] = "gravity 9.81\ngra\0vity 1\n";
        gait_spec sp = d;
        CHECK(gait_spec_parse(nul, sizeof nul - 1, &sp, &line, &why) == GAIT_EPARSE && line == 2);
    }
    CHECK(gait_spec_parse("gravity 1", 9, NULL, &line, &why) == GAIT_EINVAL);
    e = d;
    CHECK(gait_spec_parse("gravity 1.5 # comment\n  \n# only a comment\n", 42, &e, &line, &why) == GAIT_OK &&
          e.gravity == 1.5);

    test_lever_table();
}
