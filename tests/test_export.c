/* test_export.c - the trajectory writers of examples/gait_export.h (the
 * `gait simulate` verb): fixed-rate sampling that is exact and independent of
 * the rate, the CSV's two header rows, the OpenSim storage header rules
 * (name line, version=1, nRows, nColumns, inDegrees, endheader, a "time"
 * label row, tab-separated, rows and columns as declared), values read back
 * from each written file, and the SVG's structure. Files go to tmpfile(). */
#include <stdlib.h>
#include <string.h>
#include "harness.h"
#include "../gait.h"
#include "../examples/gait_export.h"

#define LINE_CAP 65536

static char line[LINE_CAP];

/* Splits s in place at sep; returns the number of fields (at most cap). */
static int split(char *s, char sep, char **field, int cap)
{
    int n = 0;
    char *nl = strchr(s, '\n');
    if (nl) *nl = '\0';
    for (;;) {
        char *e = strchr(s, sep);
        if (n < cap) field[n] = s;
        n++;
        if (!e) break;
        *e = '\0';
        s = e + 1;
    }
    return n;
}

static int column(char **field, int n, const char *name)
{
    int i;
    for (i = 0; i < n; i++)
        if (!strcmp(field[i], name)) return i;
    return -1;
}

static double num(const char *s)
{
    char *end;
    double v = strtod(s, &end);
    return end != s && *end == '\0' ? v : NAN;
}

/* ------------------------------------------------------------- sampling */

static void check_sampling(const double *p, const gait_env *env, const gx_track *tr)
{
    gx_track coarse = {NULL, 0, 0};
    gait_result r, r2;
    long k;

    /* every 1/100 s from 0 to the end, at exactly k / rate */
    CHECK(tr->n == 51);
    for (k = 0; k < tr->n; k++) CHECK(tr->s[k].f.t == (double)k / 100.0);
    /* the recorder's run is gait_eval's run, to the bit */
    CHECK(gx_record(p, env, 10.0, 0.0, 1e300, &coarse, &r) == GAIT_OK);
    gait_eval(p, env, &r2);
    CHECK(memcmp(&r.objective, &r2.objective, sizeof(double)) == 0);
    CHECK(r.steps == r2.steps);
    /* a sample does not depend on the rate that asked for it */
    CHECK(coarse.n == 6);
    for (k = 0; k < coarse.n && 10 * k < tr->n; k++)
        CHECK(memcmp(&coarse.s[k], &tr->s[10 * k], sizeof coarse.s[k]) == 0);
    gx_track_free(&coarse);
    /* a window: from 0.213 to 0.3 s gives the samples 0.22 .. 0.30 */
    CHECK(gx_record(p, env, 100.0, 0.213, 0.3, &coarse, &r) == GAIT_OK);
    CHECK(coarse.n == 9);
    if (coarse.n == 9) {
        CHECK(coarse.s[0].f.t == 0.22 && coarse.s[8].f.t == 0.30);
        CHECK(memcmp(&coarse.s[0], &tr->s[22], sizeof coarse.s[0]) == 0);
    }
    gx_track_free(&coarse);
    CHECK(gx_record(p, env, 0.0, 0.0, 1.0, &coarse, &r) == GAIT_EINVAL);
    CHECK(coarse.n == 0);
}

/* A sample inside a step is the state there, not the step's end: it lies on
 * the chord between the frames at the step's ends to within the path's bend
 * over the step (h^2 qdd / 8 <= h |qd(t1) - qd(t0)| / 4, with margin) and 1 %
 * of the step's change, for every sample of the run; the step's end value
 * would be off the chord by (1 - w) of the change. */
static void check_exact(const double *p, const gait_env *env, const gx_track *tr)
{
    static gait_sim sim;
    gait_frame a, b;
    long k = 1, inside = 0;
    int bad = 0;
    gait_sim_init(&sim, p, env);
    gait_sim_frame(&sim, &a);
    while (k < tr->n && gait_sim_step(&sim) != GAIT_EINVAL) {
        b = a;
        gait_sim_frame(&sim, &a);
        for (; k < tr->n && tr->s[k].f.t <= a.t; k++) {
            double w = (tr->s[k].f.t - b.t) / (a.t - b.t);
            int i;
            for (i = 0; i < GAIT_NQ; i++) {
                double chord = b.q[i] + w * (a.q[i] - b.q[i]);
                double bend = (a.t - b.t) * fabs(a.qd[i] - b.qd[i]) / 4.0;
                bad |= !(fabs(tr->s[k].f.q[i] - chord) <= 0.01 * fabs(a.q[i] - b.q[i]) + bend + 1e-12);
            }
            inside += w < 0.99;
        }
        if (gait_sim_done(&sim)) break;
    }
    CHECK(!bad);
    CHECK(k == tr->n);
    CHECK(inside > tr->n / 2); /* most samples fall strictly inside a step */
}

/* ------------------------------------------------------------------ CSV */

static void check_csv(const gx_track *tr, int degrees)
{
    static const char *const units[] = {"s", "m", "rad", "deg", "m/s", "rad/s", "deg/s", "-", "N", "N m", "W"};
    char *name[GX_CSV_NCOL + 1], *unit[GX_CSV_NCOL + 1], *val[GX_CSV_NCOL + 1];
    static char names[LINE_CAP], unitrow[LINE_CAP];
    FILE *f = tmpfile();
    int n, nu, i, j, c_hip, c_sol, c_grf, c_t, c_mom, c_m, c_pw;
    long rows = 0;
    double a = degrees ? 180.0 / 3.14159265358979323846 : 1.0;
    CHECK(f != NULL);
    if (!f) return;
    CHECK(gx_write_csv(f, tr, degrees) == 0);
    rewind(f);
    /* row 1: unique names; row 2: a unit for each, from a known set */
    CHECK(fgets(names, sizeof names, f) != NULL);
    CHECK(fgets(unitrow, sizeof unitrow, f) != NULL);
    n = split(names, ',', name, GX_CSV_NCOL + 1);
    nu = split(unitrow, ',', unit, GX_CSV_NCOL + 1);
    CHECK(n == GX_CSV_NCOL && nu == n);
    if (n != GX_CSV_NCOL || nu != n) return;
    for (i = 0; i < n; i++) {
        int known = 0;
        for (j = 0; j < i; j++) CHECK(strcmp(name[i], name[j]) != 0);
        for (j = 0; j < (int)(sizeof units / sizeof units[0]); j++) known |= !strcmp(unit[i], units[j]);
        CHECK(known);
        CHECK(name[i][0] != '\0' && !strchr(name[i], ' ') && !strchr(name[i], '"'));
    }
    CHECK(!strcmp(name[0], "time") && !strcmp(unit[0], "s"));
    c_t = column(name, n, "time");
    c_hip = column(name, n, "q_hip_r");
    c_sol = column(name, n, "force_SOL_l");
    c_grf = column(name, n, "grf_normal_r");
    c_mom = column(name, n, "moment_knee_l");
    c_m = column(name, n, "metabolic");
    c_pw = column(name, n, "power_ankle_r");
    CHECK(c_hip > 0 && c_sol > 0 && c_grf > 0 && c_mom > 0 && c_m > 0 && c_pw > 0);
    if (c_hip < 0 || c_sol < 0 || c_grf < 0 || c_mom < 0 || c_m < 0 || c_pw < 0) return;
    CHECK(!strcmp(unit[c_pw], "W"));
    CHECK(!strcmp(unit[c_hip], degrees ? "deg" : "rad"));
    CHECK(!strcmp(unit[c_sol], "N") && !strcmp(unit[c_mom], "N m") && !strcmp(unit[c_m], "W"));
    CHECK(!strcmp(unit[column(name, n, "qd_knee_r")], degrees ? "deg/s" : "rad/s"));
    CHECK(!strcmp(unit[column(name, n, "q_x")], "m"));
    /* the rows read back, all numbers, to the 10 digits written */
    while (fgets(line, sizeof line, f)) {
        const gx_sample *s = &tr->s[rows < tr->n ? rows : tr->n - 1];
        int bad = 0;
        CHECK(split(line, ',', val, GX_CSV_NCOL + 1) == n);
        for (i = 0; i < n; i++) bad |= !isfinite(num(val[i]));
        CHECK(!bad);
        CHECK_REL(num(val[c_t]), s->f.t, 1e-9, 1e-12);
        CHECK_REL(num(val[c_hip]), s->f.q[GAIT_Q_HIP_R] * a, 1e-9, 1e-12);
        CHECK_REL(num(val[c_sol]), s->f.muscle_force[GAIT_MUSCLE_LEFT + GAIT_M_SOL], 1e-9, 1e-9);
        CHECK_REL(num(val[c_grf]), s->f.grf[0][1], 1e-9, 1e-9);
        CHECK_REL(num(val[c_mom]), s->f.moment[4], 1e-9, 1e-9);
        /* the ankle's power: its plantarflexor moment times its plantarflexion rate */
        CHECK_REL(num(val[c_pw]), s->f.moment[2] * -s->f.qd[GAIT_Q_ANKLE_R], 1e-9, 1e-9);
        rows++;
    }
    CHECK(rows == tr->n);
    fclose(f);
}

/* -------------------------------------------------------------- OpenSim */

/* Reads an OpenSim storage header; returns the declared rows and columns and
 * leaves f at the label row. Checks the rules every reader relies on. */
static void read_header(FILE *f, const char *name, int in_degrees, long *nrows, int *ncols)
{
    int have_version = 0, have_rows = 0, have_cols = 0, have_deg = 0, end = 0;
    *nrows = -1;
    *ncols = -1;
    CHECK(fgets(line, sizeof line, f) != NULL);
    CHECK(!strncmp(line, name, strlen(name)) && line[strlen(name)] == '\n');
    while (fgets(line, sizeof line, f)) {
        char *eq = strchr(line, '=');
        if (!strcmp(line, "endheader\n")) {
            end = 1;
            break;
        }
        CHECK(eq != NULL); /* every header line is key=value */
        if (!eq) continue;
        *eq = '\0';
        if (!strcmp(line, "version")) have_version = !strcmp(eq + 1, "1\n");
        else if (!strcmp(line, "nRows")) have_rows = sscanf(eq + 1, "%ld", nrows) == 1;
        else if (!strcmp(line, "nColumns")) have_cols = sscanf(eq + 1, "%d", ncols) == 1;
        else if (!strcmp(line, "inDegrees")) have_deg = !strcmp(eq + 1, in_degrees ? "yes\n" : "no\n");
    }
    CHECK(end && have_version && have_rows && have_cols && have_deg);
}

/* The label row and the data rows: counts as declared, time increasing.
 * Returns the rows read; labels and values of row `want` in lab / val. */
static long read_table(FILE *f, long nrows, int ncols, char **lab, char *labrow, char **val, char *valrow,
                       long want)
{
    char *field[512];
    long rows = 0;
    double tprev = -1.0;
    CHECK(fgets(labrow, LINE_CAP, f) != NULL);
    CHECK(split(labrow, '\t', lab, 512) == ncols);
    CHECK(!strcmp(lab[0], "time"));
    while (fgets(line, sizeof line, f)) {
        int n, i, bad = 0;
        if (rows == want) memcpy(valrow, line, LINE_CAP);
        n = split(line, '\t', field, 512);
        CHECK(n == ncols);
        for (i = 0; i < n && i < 512; i++) bad |= !isfinite(num(field[i]));
        CHECK(!bad);
        CHECK(num(field[0]) > tprev);
        tprev = num(field[0]);
        rows++;
    }
    CHECK(rows == nrows);
    if (want < rows) split(valrow, '\t', val, 512);
    return rows;
}

static void check_mot(const gx_track *tr)
{
    static const char *const coord[GAIT_NQ] = {"pelvis_tilt", "pelvis_tx", "pelvis_ty", "hip_flexion_r",
                                               "knee_angle_r", "ankle_angle_r", "hip_flexion_l",
                                               "knee_angle_l", "ankle_angle_l"};
    static char labrow[LINE_CAP], valrow[LINE_CAP];
    char *lab[512], *val[512];
    FILE *f = tmpfile();
    long nrows, want = tr->n / 2;
    int ncols, i;
    const gait_frame *fr = &tr->s[want].f;
    double deg = 180.0 / 3.14159265358979323846;
    CHECK(f != NULL);
    if (!f) return;
    CHECK(gx_write_mot(f, tr, "walk.mot") == 0);
    rewind(f);
    read_header(f, "walk.mot", 1, &nrows, &ncols);
    CHECK(nrows == tr->n && ncols == 1 + GAIT_NQ);
    if (ncols != 1 + GAIT_NQ) return;
    CHECK(read_table(f, nrows, ncols, lab, labrow, val, valrow, want) == tr->n);
    for (i = 0; i < GAIT_NQ; i++) CHECK(column(lab, ncols, coord[i]) == i + 1);
    /* OpenSim's signs: pelvis tilt = -lean, knee angle = -flexion, degrees */
    CHECK_REL(num(val[column(lab, ncols, "pelvis_tilt")]), -fr->q[GAIT_Q_LEAN] * deg, 1e-9, 1e-12);
    CHECK_REL(num(val[column(lab, ncols, "pelvis_tx")]), fr->q[GAIT_Q_X], 1e-9, 1e-12);
    CHECK_REL(num(val[column(lab, ncols, "hip_flexion_l")]), fr->q[GAIT_Q_HIP_L] * deg, 1e-9, 1e-12);
    CHECK_REL(num(val[column(lab, ncols, "knee_angle_r")]), -fr->q[GAIT_Q_KNEE_R] * deg, 1e-9, 1e-12);
    CHECK_REL(num(val[column(lab, ncols, "ankle_angle_l")]), fr->q[GAIT_Q_ANKLE_L] * deg, 1e-9, 1e-12);
    CHECK_NEAR(num(val[0]), fr->t, 1e-8);
    fclose(f);
}

static void check_sto(const gx_track *tr)
{
    static char labrow[LINE_CAP], valrow[LINE_CAP];
    char *lab[512], *val[512];
    FILE *f = tmpfile();
    long nrows, want = tr->n - 1;
    int ncols, i, c;
    const gx_sample *s = &tr->s[want];
    CHECK(f != NULL);
    if (!f) return;
    CHECK(gx_write_sto(f, tr, "walk.sto") == 0);
    rewind(f);
    read_header(f, "walk.sto", 0, &nrows, &ncols);
    CHECK(nrows == tr->n && ncols == 1 + 5 * GAIT_NMUSCLE);
    if (ncols != 1 + 5 * GAIT_NMUSCLE) return;
    CHECK(read_table(f, nrows, ncols, lab, labrow, val, valrow, want) == tr->n);
    for (i = 1; i < ncols; i++) CHECK(!strncmp(lab[i], "/forceset/", 10));
    c = column(lab, ncols, "/forceset/soleus_l/activation");
    CHECK(c > 0);
    if (c > 0) CHECK_REL(num(val[c]), s->f.muscle_act[GAIT_MUSCLE_LEFT + GAIT_M_SOL], 1e-9, 1e-15);
    c = column(lab, ncols, "/forceset/vasti_r|tendon_force");
    CHECK(c > 0);
    if (c > 0) CHECK_REL(num(val[c]), s->f.muscle_force[GAIT_M_VAS], 1e-9, 1e-9);
    c = column(lab, ncols, "/forceset/tib_ant_r/fiber_length");
    CHECK(c > 0);
    if (c > 0) {
        CHECK_REL(num(val[c]), s->lce[GAIT_M_TA], 1e-9, 1e-15);
        CHECK(num(val[c]) > 0.01 && num(val[c]) < 0.2); /* m, not l_opt units */
    }
    fclose(f);
}

/* ------------------------------------------------------------------ SVG */

/* Reads a whole stream into a malloc'd string. */
static char *read_all(FILE *f)
{
    long n;
    char *s;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    rewind(f);
    s = malloc((size_t)n + 1);
    if (!s) return NULL;
    s[fread(s, 1, (size_t)n, f)] = '\0';
    return s;
}

/* Tags balance (a stack of names; self-closing tags and <?...?> skipped). */
static int tags_balance(const char *s)
{
    char stack[64][32];
    int depth = 0;
    while ((s = strchr(s, '<')) != NULL) {
        const char *e = strchr(s, '>');
        int close = s[1] == '/', selfc;
        char nm[32];
        size_t k = 0;
        if (!e) return 0;
        selfc = e[-1] == '/';
        for (s += 1 + close; *s && *s != ' ' && *s != '>' && *s != '/' && k < 31; s++) nm[k++] = *s;
        nm[k] = '\0';
        if (close) {
            if (depth == 0 || strcmp(stack[depth - 1], nm)) return 0;
            depth--;
        } else if (!selfc) {
            if (depth == 64) return 0;
            strcpy(stack[depth++], nm);
        }
        s = e + 1;
    }
    return depth == 0;
}

static long count(const char *s, const char *what)
{
    long n = 0;
    while ((s = strstr(s, what)) != NULL) {
        n++;
        s += strlen(what);
    }
    return n;
}

static void check_svg(const gx_track *tr)
{
    gx_meta meta = {"test \"gait\"", 0.05, 8.0, 100.0, NULL};
    gx_svg_opts o;
    FILE *f = tmpfile();
    char *s, *v;
    long frames = (long)floor((tr->s[tr->n - 1].f.t - tr->s[0].f.t) * 25.0 + 1e-9) + 1;
    CHECK(f != NULL);
    if (!f) return;
    gx_svg_opts_default(&o);
    CHECK(gx_write_svg(f, tr, &meta, &o) == 0);
    s = read_all(f);
    fclose(f);
    CHECK(s != NULL);
    if (!s) return;
    CHECK(!strncmp(s, "<svg xmlns='http://www.w3.org/2000/svg'", 39));
    CHECK(strlen(s) > 7 && !strcmp(s + strlen(s) - 7, "</svg>\n"));
    CHECK(tags_balance(s));
    /* 6 shapes (the pack: load > 0) + head cx, cy, each with a value per
     * frame; one ground camera move; a clock text per tenth of a second */
    CHECK(count(s, "<animate attributeName='points'") == 6);
    CHECK(count(s, "<animate attributeName='c") == 2);
    CHECK(count(s, "<animateTransform") == 1);
    CHECK(count(s, ">t = ") == (long)floor((double)(frames - 1) / 25.0 * 10.0 + 1e-9) + 1);
    v = strstr(s, "<animate attributeName='points'");
    if (v) {
        char *e = strstr(v, "'/>");
        long semis = 0;
        for (; v < e; v++) semis += *v == ';';
        CHECK(semis + 1 == frames);
    }
    CHECK(strstr(s, "nan") == NULL && strstr(s, "inf") == NULL);
    free(s);
    /* a static frame: no animation, still balanced */
    o.static_frame = 3;
    f = tmpfile();
    CHECK(f != NULL);
    if (!f) return;
    CHECK(gx_write_svg(f, tr, &meta, &o) == 0);
    s = read_all(f);
    fclose(f);
    CHECK(s && count(s, "<animate") == 0 && tags_balance(s) && count(s, ">t = ") == 1);
    free(s);
}

void test_export(void)
{
    double p[GAIT_NPARAM];
    gait_env env;
    gait_result r;
    gx_track tr = {NULL, 0, 0};
    gait_params_default(p);
    gait_env_default(&env);
    env.duration = 0.5;
    CHECK(gx_record(p, &env, 100.0, 0.0, 1e300, &tr, &r) == GAIT_OK);
    CHECK(r.end_reason == GAIT_END_TIME);
    if (tr.n < 38) {
        CHECK(tr.n >= 38);
        gx_track_free(&tr);
        return;
    }
    check_sampling(p, &env, &tr);
    check_exact(p, &env, &tr);
    check_csv(&tr, 0);
    check_csv(&tr, 1);
    check_mot(&tr);
    check_sto(&tr);
    check_svg(&tr);
    gx_track_free(&tr);
    /* the second integrator's dense output samples the same way */
    env.integrator = GAIT_ODE_RKC;
    env.rtol = 1e-4;
    env.duration = 0.2;
    CHECK(gx_record(p, &env, 100.0, 0.0, 1e300, &tr, &r) == GAIT_OK);
    CHECK(tr.n == 21 && r.end_reason == GAIT_END_TIME);
    if (tr.n == 21) {
        long k;
        int bad = 0;
        for (k = 0; k < tr.n; k++) bad |= tr.s[k].f.t != (double)k / 100.0 || !isfinite(tr.s[k].f.q[GAIT_Q_KNEE_R]);
        CHECK(!bad);
        CHECK_NEAR(tr.s[20].f.t, 0.2, 0.0);
    }
    gx_track_free(&tr);
}
