/*
 * gait_study.h - the study verbs of the gait tool (issue 34; docs/fair_study.md):
 *
 *   gait compare GAIT GAIT...   the measures of `gait eval --json` for each
 *                               gait side by side, each against the first
 *                               (B - A, absolute and %), an ensemble of
 *                               independent searches as its median and
 *                               range, fallers marked; text, --json, --csv,
 *                               and --svg: the overlay of the mean gait
 *                               cycles over Bovi et al. 2011's band
 *   gait sweep                  one gait over a range of one model field
 *                               (as multipliers of its value, or absolute
 *                               values) or environment field, each point
 *                               as it is or re-optimised from the previous
 *                               point's best (--reoptimise GENS, by the
 *                               optimiser gait optimize runs)
 *
 * Included once by examples/gait.c, after its helpers: it uses their
 * gaitspec, common_option and make_gait (the common options, the preset and
 * its model), run_gait (eval's run and measures, so that every number here
 * is the bits of `gait eval --json`), the JSON writers, write_temp and
 * run_helper (the optimiser linked into gait, as `gait optimize` runs it). The mean
 * gait cycle and the percentages within 1 SD of Bovi 2011 are gaitcycle.h's
 * analysis (that of gait-walk, `gait report`) of a second run of the same
 * gait, since run_gait takes no frame hook. Static functions; tool-side code
 * (it allocates), never the library's.
 */
#ifndef GAIT_STUDY_H
#define GAIT_STUDY_H

#include <dirent.h>
#include <sys/stat.h>

#include "gaitcycle.h"
#include "svgplot.h"
#include "data/bovi2011_medium.h"

#define GS_MAX_GAITS 16     /* gaits of one comparison */
#define GS_MAX_MEMBERS 64   /* searches of one ensemble */
#define GS_NPCT 6           /* Bovi 2011 % within 1 SD: three angles, three moments */
#define GS_NCYC 8           /* gait-cycle variables drawn: GC_HIP ... GC_GRFAP */
#define GS_MAX_POINTS 1001  /* points of one sweep */

/* =============================================== the measures of one run */

/* One evaluated gait: eval's run and measures, and (compare) its mean
 * gait cycle and the percentages within 1 SD of Bovi 2011. */
typedef struct gs_run {
    char source[512];
    char name[64];              /* an ensemble member: its seed ("s2901") */
    gait_env env;
    gait_result r;
    strides sd;
    measures ms;
    double body;                /* kg, the model's body (no load) */
    int cyc_n;                  /* analysed strides of the cycle (0: none, or not analysed) */
    double pct[GS_NPCT];        /* %, NAN where not analysed */
    double cyc[GS_NCYC][GC_NPT]; /* the mean cycle (gaitcycle.h units) */
} gs_run;

/* The scalar measures, with eval --json's names and units (docs/cli.md);
 * cadence and metabolic_basal_w_per_kg are eval's text figures. */
#define GS_NSCALAR 26
static const char *const gs_scalar[GS_NSCALAR][2] = {
    {"objective", "-"}, {"j_fail", "-"}, {"j_vel", "(m/s)^2"}, {"j_head", "(m/s)^2"},
    {"j_effort", "W/kg"}, {"t_end", "s"}, {"t_fall", "s"}, {"distance", "m"}, {"speed", "m/s"},
    {"strides_speed", "m/s"}, {"strides", "-"}, {"stride_length", "m"}, {"stride_time", "s"},
    {"cadence", "steps/min"}, {"heel_strikes_right", "-"}, {"heel_strikes_left", "-"},
    {"body_mass_kg", "kg"}, {"metabolic_w", "W"}, {"metabolic_w_per_kg", "W/kg"},
    {"metabolic_basal_w_per_kg", "W/kg"}, {"strides_metabolic_w", "W"},
    {"cot_j_per_kg_m", "J/(kg m)"}, {"cot_basal_j_per_kg_m", "J/(kg m)"},
    {"cot_strides_j_per_kg_m", "J/(kg m)"}, {"cot_basal_strides_j_per_kg_m", "J/(kg m)"},
    {"evals", "-"}};
static const char *const gs_joint_key[5] = {"work_pos_j", "work_neg_j", "work_net_j", "power_max_w",
                                            "power_min_w"};
static const char *const gs_pct_name[GS_NPCT] = {"hip_angle", "knee_angle", "ankle_angle",
                                                 "hip_moment", "knee_moment", "ankle_moment"};
#define GS_NMEASURE_RUN (GS_NSCALAR + GAIT_NMUSCLE + 5 * GM_NJOINT) /* without the cycle's */
#define GS_NMEASURE (GS_NMEASURE_RUN + GS_NPCT)

/* The name of measure k ("objective", "muscle_metabolic_w.SOL_r",
 * "joints.ankle_r.work_pos_j", "bovi_within_1sd_pct.knee_angle") into buf;
 * its unit in *unit. */
static const char *gs_key(int k, char *buf, size_t cap, const char **unit)
{
    if (k < GS_NSCALAR) {
        *unit = gs_scalar[k][1];
        snprintf(buf, cap, "%s", gs_scalar[k][0]);
    } else if ((k -= GS_NSCALAR) < GAIT_NMUSCLE) {
        *unit = "W";
        snprintf(buf, cap, "muscle_metabolic_w.%s", gm_muscle_name[k]);
    } else if ((k -= GAIT_NMUSCLE) < 5 * GM_NJOINT) {
        *unit = k % 5 < 3 ? "J" : "W";
        snprintf(buf, cap, "joints.%s.%s", gm_joint_name[k / 5], gs_joint_key[k % 5]);
    } else {
        *unit = "%";
        snprintf(buf, cap, "bovi_within_1sd_pct.%s", gs_pct_name[k - 5 * GM_NJOINT]);
    }
    return buf;
}

/* The value of measure k of run u, as eval --json computes it (NAN where
 * it prints null; also the stride figures of a run with no analysed
 * stride, which eval prints as 0). */
static double gs_value(const gs_run *u, int k)
{
    const gait_result *r = &u->r;
    const measures *m = &u->ms;
    double body = u->body, basal = BASAL_W_PER_KG * body, v = strides_speed(&u->sd);
    double ms = strides_metabolic(m), n = m->joints.n > 0 ? (double)m->joints.n : NAN;
    int j;
    switch (k) {
    case 0: return r->objective;
    case 1: return r->j_fail;
    case 2: return r->j_vel;
    case 3: return r->j_head;
    case 4: return r->j_effort;
    case 5: return r->t_end;
    case 6: return r->t_fall;
    case 7: return r->distance;
    case 8: return r->speed;
    case 9: return v;
    case 10: return u->sd.n;
    case 11: return u->sd.n > 0 ? u->sd.length : NAN;
    case 12: return u->sd.n > 0 ? u->sd.time : NAN;
    case 13: return u->sd.n > 0 && u->sd.time > 0.0 ? 120.0 / u->sd.time : NAN;
    case 14: return r->heel_strikes_leg[0];
    case 15: return r->heel_strikes_leg[1];
    case 16: return body;
    case 17: return r->metabolic;
    case 18: return r->metabolic / body;
    case 19: return r->metabolic / body + BASAL_W_PER_KG;
    case 20: return ms;
    case 21: return cot(r->metabolic, body, r->speed);
    case 22: return cot(r->metabolic + basal, body, r->speed);
    case 23: return cot(ms, body, v);
    case 24: return cot(ms + basal, body, v);
    case 25: return (double)r->evals;
    default: break;
    }
    if ((k -= GS_NSCALAR) < GAIT_NMUSCLE)
        return m->nsample > 0 ? m->met[k] / (double)m->nsample : NAN;
    if ((k -= GAIT_NMUSCLE) < 5 * GM_NJOINT) {
        j = k / 5;
        switch (k % 5) {
        case 0: return m->joints.sum_pos[j] / n;
        case 1: return m->joints.sum_neg[j] / n;
        case 2: return (m->joints.sum_pos[j] + m->joints.sum_neg[j]) / n;
        case 3: return m->joints.sum_max[j] / n;
        default: return m->joints.sum_min[j] / n;
        }
    }
    return u->pct[k - 5 * GM_NJOINT];
}

/* "walks", "FELL at 3.214 s (fall)", "STOPPED at 2.000 s (budget)" */
static const char *gs_end_text(const gait_result *r, char *buf, size_t cap)
{
    if (walked(r)) snprintf(buf, cap, "walks");
    else snprintf(buf, cap, "%s at %.3f s (%s)", r->end_reason == GAIT_END_BUDGET ? "STOPPED" : "FELL",
                  r->t_end, end_name(r->end_reason));
    return buf;
}

/* The exit code of a set of runs, as presets --eval: 1 if one fell, else 4
 * if a budget stopped one, else 0. */
static int gs_fold_exit(int rc, const gait_result *r)
{
    int e = run_exit(r);
    if (rc == EXIT_FELL || e == EXIT_FELL) return EXIT_FELL;
    return e ? e : rc;
}

/* The mean cycle and Bovi 2011 percentages of u (gaitcycle.h's analysis, as
 * gait-walk's with its medium band: the simulated mean within the
 * experimental mean +/- 1 SD at each of the 101 points, the ankle data
 * shifted +20 deg). Returns 0, or -1 out of memory. */
static int gs_cycle(gs_run *u, const double *p, const gait_spec *spec)
{
    gc_recorder *rec = calloc(1, sizeof *rec);
    gait_result r;
    int st, v, i;
    if (!rec) return -1;
    gc_init(rec, u->env.incline);
    if (gc_simulate(p, &u->env, spec, rec, &r, &st) != 0 || rec->out_of_memory) {
        free(rec->buf);
        free(rec);
        return -1;
    }
    u->cyc_n = (int)rec->cyc[0][0].n;
    for (v = 0; v < GS_NCYC; v++)
        for (i = 0; i < GC_NPT; i++) u->cyc[v][i] = u->cyc_n > 0 ? rec->cyc[v][i].mean : NAN;
    for (v = 0; v < GS_NPCT; v++) {
        int in = 0;
        for (i = 0; i < GC_NPT && u->cyc_n > 0; i++) {
            double e = bovi2011_medium[i][2 * v] + (v == GC_ANKLE ? BOVI_ANKLE_OFFSET_DEG : 0.0);
            if (fabs(u->cyc[v][i] - e) <= bovi2011_medium[i][2 * v + 1]) in++;
        }
        u->pct[v] = u->cyc_n > 0 ? 100.0 * in / GC_NPT : NAN;
    }
    (void)gc_stat_sd; /* gaitcycle.h's, not needed here */
    (void)gc_body_mass;
    free(rec->buf);
    free(rec);
    return 0;
}

/* Runs the gait of g (make_gait's) into u; the cycle too if cycle. Returns
 * 0 or an exit code (message printed). */
static int gs_run_gait(const char *verb, gaitspec *g, gs_run *u, int cycle)
{
    double p[GAIT_NPARAM], wall;
    int st, k;
    if ((st = make_gait(verb, g, p, &u->env, u->source, sizeof u->source)) != 0) return st;
    push_note(verb, &u->env, u->env.duration);
    st = run_gait(p, &u->env, g->has_model ? &g->spec : NULL, &u->r, &u->sd, &u->ms, &wall, 1);
    if (st < 0 || (cycle && gs_cycle(u, p, g->has_model ? &g->spec : NULL) != 0)) {
        errmsg(verb, "%s", "out of memory");
        return EXIT_NOMEM;
    }
    if (st != GAIT_OK) {
        errmsg(verb, "the simulation could not start: %s", gait_status_string(st));
        return EXIT_USAGE;
    }
    u->body = body_mass(&g->spec);
    if (!cycle) {
        u->cyc_n = 0;
        for (k = 0; k < GS_NPCT; k++) u->pct[k] = NAN;
    }
    return 0;
}

/* A CSV field: quoted when it holds a comma, a quote or a line break. */
static void gs_csv_str(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

/* A CSV number: 17 digits, empty where not defined. */
static void gs_csv_num(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.17g", v);
}

/* ================================================================ compare */

enum { GS_PRESET, GS_FILE, GS_ENSEMBLE };

/* One side of a comparison: a preset, a parameter file or an ensemble. */
typedef struct gs_gait {
    char label[64];
    const char *arg;            /* as given */
    int kind;
    char head[1024];            /* the preset name, the parameter file or DIR/RECIPE */
    char model[1024];           /* :MODEL, or the recipe's --model ('' none) */
    char *recipe;               /* the recipe's text (tokens point into it), owned */
    const char *renv[8][2];     /* the recipe's environment options */
    int nrenv;
    char *member[GS_MAX_MEMBERS]; /* an ensemble's parameter files, owned */
    int n;                      /* runs (1, or the ensemble's searches) */
    gs_run *run;
} gs_gait;

static int gs_seed_cmp(const void *a, const void *b)
{
    const char *x = *(char *const *)a, *y = *(char *const *)b;
    size_t lx = strlen(x), ly = strlen(y);
    return lx != ly ? (lx < ly ? -1 : 1) : strcmp(x, y); /* by seed: same prefix and suffix */
}

/* The ensemble runner's verified bests of DIR/RECIPE (RECIPE_sSEED.verified.txt,
 * examples/ensemble.sh) into G->member, in seed order. Returns their number,
 * or -1 out of memory or too many (message printed). */
static int gs_members(const char *verb, gs_gait *G)
{
    static const char tail[] = ".verified.txt";
    const char *slash = strrchr(G->head, '/'), *recipe = slash ? slash + 1 : G->head;
    char dir[1024];
    size_t rl = strlen(recipe);
    DIR *d;
    struct dirent *e;
    int n = 0;
    if (!slash) snprintf(dir, sizeof dir, ".");
    else if (slash == G->head) snprintf(dir, sizeof dir, "/");
    else snprintf(dir, sizeof dir, "%.*s", (int)(slash - G->head), G->head);
    if (rl == 0 || !(d = opendir(dir))) return 0;
    while ((e = readdir(d)) != NULL) {
        const char *nm = e->d_name, *q;
        size_t len = strlen(nm);
        if (strncmp(nm, recipe, rl) || strncmp(nm + rl, "_s", 2) || len < rl + 3 + sizeof tail - 1 ||
            strcmp(nm + len - (sizeof tail - 1), tail))
            continue;
        for (q = nm + rl + 2; q < nm + len - (sizeof tail - 1) && *q >= '0' && *q <= '9'; q++) {}
        if (q != nm + len - (sizeof tail - 1)) continue;
        if (n == GS_MAX_MEMBERS) {
            fprintf(stderr, "%s %s: %s: more than %d searches\n", prog, verb, G->head, GS_MAX_MEMBERS);
            n = -1;
            break;
        }
        {   /* DIR/NAME as the argument named it: NAME alone for a RECIPE without DIR */
            size_t cap = strlen(dir) + len + 2;
            if (!(G->member[n] = malloc(cap))) {
                errmsg(verb, "%s", "out of memory");
                n = -1;
                break;
            }
            if (slash) snprintf(G->member[n++], cap, "%s%s%s", dir, slash == G->head ? "" : "/", nm);
            else snprintf(G->member[n++], cap, "%s", nm);
        }
    }
    closedir(d);
    if (n > 0) qsort(G->member, (size_t)n, sizeof G->member[0], gs_seed_cmp);
    return n;
}

/* Reads DIR/RECIPE.recipe if there is one: its --model, and --incline,
 * --load, --speed and --duration as the members' environment (the search's
 * --env settings, RKC and its tolerance, are the search's, not the
 * evaluation's: the members are the verified bests, evaluated as eval
 * does). Returns 0 or an exit code (message printed). */
static int gs_recipe(const char *verb, gs_gait *G)
{
    static const char *const envopt[4] = {"--incline", "--load", "--speed", "--duration"};
    char path[1100], *tok, *save = NULL;
    size_t len;
    int k;
    snprintf(path, sizeof path, "%s.recipe", G->head);
    if (access(path, F_OK) != 0) return 0;
    if (!(G->recipe = tk_read_file(path, 0, &len))) { /* NUL-terminated */
        fprintf(stderr, "%s %s: cannot read %s: %s\n", prog, verb, path, strerror(errno));
        return EXIT_FILE;
    }
    for (tok = strtok_r(G->recipe, " \t\r\n", &save); tok; tok = strtok_r(NULL, " \t\r\n", &save)) {
        int is_env = -1;
        for (k = 0; k < 4; k++)
            if (!strcmp(tok, envopt[k])) is_env = k;
        if (is_env < 0 && strcmp(tok, "--model")) continue;
        {
            const char *v = strtok_r(NULL, " \t\r\n", &save);
            if (!v) break;
            if (is_env < 0) {
                if (G->model[0]) {
                    fprintf(stderr, "%s %s: %s: its recipe %s runs the model %s: give no :MODEL with "
                            "an ensemble (its model is its recipe's)\n", prog, verb, G->arg, path, v);
                    return EXIT_USAGE;
                }
                snprintf(G->model, sizeof G->model, "%s", v);
            } else if (G->nrenv < 8) {
                G->renv[G->nrenv][0] = envopt[is_env];
                G->renv[G->nrenv++][1] = v;
            }
        }
    }
    return 0;
}

/* Parses one GAIT argument: [LABEL=](NAME | FILE | DIR/RECIPE)[:MODEL].
 * Returns 0 or an exit code (message printed). */
static int gs_parse_gait(const char *verb, const char *arg, gs_gait *G)
{
    const char *s = arg, *eq = strchr(arg, '='), *colon;
    struct stat stt;
    size_t hl;
    memset(G, 0, sizeof *G);
    G->arg = arg;
    if (eq && eq > arg && !memchr(arg, '/', (size_t)(eq - arg)) && !memchr(arg, ':', (size_t)(eq - arg))) {
        snprintf(G->label, sizeof G->label, "%.*s", (int)(eq - arg), arg);
        s = eq + 1;
    }
    colon = strchr(s, ':');
    hl = colon ? (size_t)(colon - s) : strlen(s);
    if (hl == 0 || hl >= sizeof G->head || (colon && (!colon[1] || strlen(colon + 1) >= sizeof G->model))) {
        errmsg(verb, "a gait is [LABEL=]NAME, FILE or DIR/RECIPE, with :MODEL after it if you "
               "like, not '%s' (see gait compare --help)", arg);
        return EXIT_USAGE;
    }
    memcpy(G->head, s, hl);
    G->head[hl] = '\0';
    if (colon) snprintf(G->model, sizeof G->model, "%s", colon + 1);
    if (!G->label[0]) snprintf(G->label, sizeof G->label, "%s", s);
    G->n = 1;
    if (gait_preset_index(G->head) >= 0) G->kind = GS_PRESET;
    else if (stat(G->head, &stt) == 0 && S_ISDIR(stt.st_mode)) {
        fprintf(stderr, "%s %s: %s is a directory: an ensemble is DIR/RECIPE (its searches are "
                "DIR/RECIPE_sSEED.verified.txt)\n", prog, verb, G->head);
        return EXIT_FILE;
    } else if (!strcmp(G->head, "-") || stat(G->head, &stt) == 0) G->kind = GS_FILE;
    else {
        int n = gs_members(verb, G), st;
        if (n < 0) return EXIT_NOMEM;
        if (n == 0) {
            fprintf(stderr, "%s %s: '%s' is not a preset (gait presets lists them), a parameter "
                    "file or an ensemble (DIR/RECIPE: DIR/RECIPE_sSEED.verified.txt of "
                    "examples/ensemble.sh)\n", prog, verb, G->head);
            return EXIT_FILE;
        }
        G->kind = GS_ENSEMBLE;
        G->n = n;
        if ((st = gs_recipe(verb, G)) != 0) return st;
    }
    G->run = calloc((size_t)G->n, sizeof *G->run);
    if (!G->run) {
        errmsg(verb, "%s", "out of memory");
        return EXIT_NOMEM;
    }
    return 0;
}

static void gs_gait_free(gs_gait *G)
{
    int k;
    for (k = 0; k < GS_MAX_MEMBERS; k++) free(G->member[k]);
    free(G->recipe);
    free(G->run);
}

/* Evaluates every run of G: the environment options of the command line
 * (common) over each gait's own (a preset's, an ensemble recipe's, or the
 * default), each with its model. Returns 0 or an exit code. */
static int gs_eval_gait(const char *verb, gs_gait *G, const gaitspec *common)
{
    int m, k, st;
    for (m = 0; m < G->n; m++) {
        gaitspec g;
        gs_run *u = &G->run[m];
        memset(&g, 0, sizeof g);
        if (G->kind == GS_PRESET) g.preset = G->head;
        else g.params_file = G->kind == GS_FILE ? G->head : G->member[m];
        g.model_file = G->model[0] ? G->model : NULL;
        for (k = 0; k < G->nrenv; k++) {
            g.env_args[g.nenv][0] = G->renv[k][0];
            g.env_args[g.nenv++][1] = G->renv[k][1];
        }
        if (G->nrenv + common->nenv > 64) {
            errmsg(verb, "%s", "too many environment options");
            return EXIT_USAGE;
        }
        for (k = 0; k < common->nenv; k++) {
            g.env_args[g.nenv][0] = common->env_args[k][0];
            g.env_args[g.nenv++][1] = common->env_args[k][1];
        }
        if (G->kind == GS_ENSEMBLE) {
            const char *b = strrchr(G->member[m], '_');
            snprintf(u->name, sizeof u->name, "%.*s", (int)strcspn(b + 1, "."), b + 1);
        }
        if ((st = gs_run_gait(verb, &g, u, 1)) != 0) return st;
    }
    return 0;
}

/* The runs of G that its figures are taken over: those that walked the
 * duration, or all of them if none did. */
static int gs_used(const gs_gait *G, int m)
{
    int k, any = 0;
    for (k = 0; k < G->n; k++) any |= walked(&G->run[k].r);
    return !any || walked(&G->run[m].r);
}

static int gs_dbl_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Measure k of G: its value (a run's, or the median over an ensemble's
 * used runs), their range and number (NAN and 0 when none is defined). */
typedef struct gs_stat {
    double value, lo, median, hi;
    int n;
} gs_stat;

static gs_stat gs_stats(const gs_gait *G, int k)
{
    double v[GS_MAX_MEMBERS];
    gs_stat s;
    int m, n = 0;
    for (m = 0; m < G->n; m++) {
        double x = gs_value(&G->run[m], k);
        if (gs_used(G, m) && isfinite(x)) v[n++] = x;
    }
    s.n = n;
    if (n == 0) {
        s.value = s.lo = s.median = s.hi = NAN;
        return s;
    }
    qsort(v, (size_t)n, sizeof v[0], gs_dbl_cmp);
    s.lo = v[0];
    s.hi = v[n - 1];
    s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    s.value = s.median;
    return s;
}

/* B - A, 100 (B - A) / |A|, and whether the ranges of A and B are apart
 * (-1: not an ensemble on either side, or not defined). */
static void gs_diff(const gs_gait *A, const gs_stat *a, const gs_gait *B, const gs_stat *b,
                    double *d, double *pct, int *beyond)
{
    *d = b->value - a->value;
    *pct = a->value != 0.0 ? 100.0 * *d / fabs(a->value) : NAN;
    *beyond = -1;
    if ((A->kind == GS_ENSEMBLE || B->kind == GS_ENSEMBLE) && isfinite(*d))
        *beyond = b->lo > a->hi || b->hi < a->lo;
}

/* "preset level", "FILE", "ensemble DIR/RECIPE (4 searches)" and the model */
static void gs_describe(FILE *f, const gs_gait *G)
{
    if (G->kind == GS_PRESET) fprintf(f, "preset %s", G->head);
    else if (G->kind == GS_FILE) fprintf(f, "%s", G->head);
    else fprintf(f, "ensemble %s (%d searches)", G->head, G->n);
    if (G->model[0]) fprintf(f, ", model %s%s", G->kind == GS_PRESET ? "over the preset's: " : "",
                             G->model);
    else if (G->kind == GS_PRESET && gait_preset_model(gait_preset_index(G->head)))
        fprintf(f, ", the preset's model");
}

/* The text table's column of G, and whether comparison i has a spread
 * column (an ensemble on either side). */
static int gs_width(const gs_gait *G) { return G->kind == GS_ENSEMBLE ? 32 : 14; }
static int gs_has_spread(const gs_gait *G, int i)
{
    return G[0].kind == GS_ENSEMBLE || G[i].kind == GS_ENSEMBLE;
}

static void gs_print_text(const gs_gait *G, int ng)
{
    char key[80], cell[96], e[96];
    const char *unit;
    int i, k, m;
    printf("gait %s compare: %d gait%s, each in its own environment with the options over it; each "
           "against A\n", gait_version(), ng, ng == 1 ? "" : "s");
    for (i = 0; i < ng; i++) {
        const gs_run *u = &G[i].run[0];
        int walks = 0;
        for (m = 0; m < G[i].n; m++) walks += walked(&G[i].run[m].r);
        printf("  %c  %-14s ", 'A' + i, G[i].label);
        gs_describe(stdout, &G[i]);
        printf("; ");
        print_env(stdout, &u->env);
        if (G[i].kind != GS_ENSEMBLE) printf(": %s\n", gs_end_text(&u->r, e, sizeof e));
        else {
            printf(": %d of %d walk\n", walks, G[i].n);
            for (m = 0; m < G[i].n; m++)
                printf("       %-8s %s, R %.10g\n", G[i].run[m].name, gs_end_text(&G[i].run[m].r, e, sizeof e),
                       G[i].run[m].r.objective);
        }
    }
    printf("%-34s %-10s", "measure", "unit");
    for (i = 0; i < ng; i++) {
        snprintf(cell, sizeof cell, "%c %s", 'A' + i, G[i].label);
        printf(" %*.*s", gs_width(&G[i]), gs_width(&G[i]), cell);
        if (i > 0) {
            snprintf(cell, sizeof cell, "%c-A", 'A' + i);
            printf(" %11s %9s", cell, "%");
            if (gs_has_spread(G, i)) printf(" %-7s", "spread");
        }
    }
    printf("\n%-34s %-10s", "end", "-");
    for (i = 0; i < ng; i++) {
        int walks = 0;
        for (m = 0; m < G[i].n; m++) walks += walked(&G[i].run[m].r);
        if (G[i].kind == GS_ENSEMBLE) snprintf(cell, sizeof cell, "%d of %d walk", walks, G[i].n);
        else if (walks) snprintf(cell, sizeof cell, "walks");
        else snprintf(cell, sizeof cell, "%s %.3f s", G[i].run[0].r.end_reason == GAIT_END_BUDGET ?
                      "STOPPED" : "FELL", G[i].run[0].r.t_end);
        printf(" %*s", gs_width(&G[i]), cell);
        if (i > 0) printf(" %11s %9s%s", "", "", gs_has_spread(G, i) ? "        " : "");
    }
    printf("\n");
    for (k = 0; k < GS_NMEASURE; k++) {
        gs_stat a = gs_stats(&G[0], k);
        gs_key(k, key, sizeof key, &unit);
        printf("%-34s %-10s", key, unit);
        for (i = 0; i < ng; i++) {
            gs_stat b = gs_stats(&G[i], k);
            if (!isfinite(b.value)) snprintf(cell, sizeof cell, "-");
            else if (G[i].kind == GS_ENSEMBLE)
                snprintf(cell, sizeof cell, "%.6g [%.6g, %.6g]", b.value, b.lo, b.hi);
            else snprintf(cell, sizeof cell, "%.6g", b.value);
            printf(" %*s", gs_width(&G[i]), cell);
            if (i > 0) {
                double d, pct;
                int beyond;
                gs_diff(&G[0], &a, &G[i], &b, &d, &pct, &beyond);
                if (isfinite(d)) printf(" %+11.4g", d);
                else printf(" %11s", "-");
                if (isfinite(pct)) printf(" %+8.1f%%", pct);
                else printf(" %9s", "-");
                if (gs_has_spread(G, i)) printf(" %-7s", beyond < 0 ? "-" : beyond ? "beyond" : "within");
            }
        }
        printf("\n");
    }
    printf("An ensemble's cell is the median [min, max] over its searches that walk (all of them if "
           "none does);\nthe differences are of the medians; spread: 'beyond' when the two ranges "
           "do not overlap,\n'within' when they do. %% = 100 (X - A) / |A|. A gait that fell is "
           "measured up to its fall:\nits figures are not those of walking. bovi_within_1sd_pct: "
           "the mean cycle's points within\nBovi et al. 2011's mean +/- 1 SD (adults, medium "
           "speed; the ankle data +20 deg), as gait report.\n");
}

static void gs_json_nums(FILE *f, const char *name, const double *v, int n)
{
    int i;
    fprintf(f, ", \"%s\": [", name);
    for (i = 0; i < n; i++) {
        if (i) fputs(", ", f);
        json_num(f, v[i]);
    }
    fputc(']', f);
}

static void gs_print_json(const gs_gait *G, int ng)
{
    char key[80];
    const char *unit;
    int i, k, m;
    printf("{\"gaits\": [");
    for (i = 0; i < ng; i++) {
        const gs_run *u = &G[i].run[0];
        printf("%s\n  {\"label\": ", i ? "," : "");
        json_str(stdout, G[i].label);
        printf(", \"arg\": ");
        json_str(stdout, G[i].arg);
        printf(", \"kind\": \"%s\", \"model\": ", G[i].kind == GS_PRESET ? "preset" : G[i].kind ==
               GS_FILE ? "params" : "ensemble");
        if (G[i].model[0]) json_str(stdout, G[i].model);
        else printf(G[i].kind == GS_PRESET && gait_preset_model(gait_preset_index(G[i].head))
                    ? "\"preset\"" : "null");
        printf(", \"incline_deg\": %.17g, \"load_kg\": %.17g, \"duration\": %.17g, \"target_speed\": "
               "%.17g, \"members\": [", u->env.incline * GX_DEG, u->env.load, u->env.duration,
               u->env.target_speed);
        for (m = 0; m < G[i].n; m++) {
            const gs_run *w = &G[i].run[m];
            printf("%s\n    {\"source\": ", m ? "," : "");
            json_str(stdout, w->source);
            printf(", \"end\": \"%s\", \"t_end\": %.17g, \"objective\": %.17g, \"used\": %s}",
                   end_name(w->r.end_reason), w->r.t_end, w->r.objective, gs_used(&G[i], m) ? "true" : "false");
        }
        printf("]}");
    }
    printf("],\n \"measures\": [");
    for (k = 0; k < GS_NMEASURE; k++) {
        double v[GS_MAX_GAITS], lo[GS_MAX_GAITS], med[GS_MAX_GAITS], hi[GS_MAX_GAITS];
        double d[GS_MAX_GAITS], pct[GS_MAX_GAITS], nn[GS_MAX_GAITS];
        int beyond[GS_MAX_GAITS];
        gs_stat a = gs_stats(&G[0], k);
        for (i = 0; i < ng; i++) {
            gs_stat b = gs_stats(&G[i], k);
            v[i] = b.value;
            lo[i] = b.lo;
            med[i] = b.median;
            hi[i] = b.hi;
            nn[i] = b.n;
            gs_diff(&G[0], &a, &G[i], &b, &d[i], &pct[i], &beyond[i]);
            if (i == 0) d[0] = pct[0] = NAN, beyond[0] = -1;
        }
        gs_key(k, key, sizeof key, &unit);
        printf("%s\n  {\"key\": \"%s\", \"unit\": \"%s\"", k ? "," : "", key, unit);
        gs_json_nums(stdout, "value", v, ng);
        gs_json_nums(stdout, "min", lo, ng);
        gs_json_nums(stdout, "median", med, ng);
        gs_json_nums(stdout, "max", hi, ng);
        gs_json_nums(stdout, "n", nn, ng);
        gs_json_nums(stdout, "diff", d, ng);
        gs_json_nums(stdout, "diff_pct", pct, ng);
        printf(", \"beyond_spread\": [");
        for (i = 0; i < ng; i++)
            printf("%s%s", i ? ", " : "", beyond[i] < 0 ? "null" : beyond[i] ? "true" : "false");
        printf("]}");
    }
    printf("]}\n");
}

static void gs_print_csv(const gs_gait *G, int ng)
{
    char key[80];
    const char *unit;
    int i, k;
    printf("# gait %s compare: one row per measure and gait; value is the median over an ensemble's "
           "searches that walk; diff = value - A's value, diff_pct = 100 diff / |A's value|\n",
           gait_version());
    printf("key,unit,gait,label,kind,n,value,min,median,max,diff,diff_pct,beyond_spread\n");
    for (k = 0; k < GS_NMEASURE; k++) {
        gs_stat a = gs_stats(&G[0], k);
        gs_key(k, key, sizeof key, &unit);
        for (i = 0; i < ng; i++) {
            gs_stat b = gs_stats(&G[i], k);
            double d, pct;
            int beyond;
            gs_diff(&G[0], &a, &G[i], &b, &d, &pct, &beyond);
            printf("%s,%s,%c,", key, unit, 'A' + i);
            gs_csv_str(stdout, G[i].label);
            printf(",%s,%d,", G[i].kind == GS_PRESET ? "preset" : G[i].kind == GS_FILE ? "params" :
                   "ensemble", b.n);
            gs_csv_num(stdout, b.value);
            putchar(',');
            gs_csv_num(stdout, b.lo);
            putchar(',');
            gs_csv_num(stdout, b.median);
            putchar(',');
            gs_csv_num(stdout, b.hi);
            putchar(',');
            if (i > 0) gs_csv_num(stdout, d);
            putchar(',');
            if (i > 0) gs_csv_num(stdout, pct);
            printf(",%s\n", i == 0 || beyond < 0 ? "" : beyond ? "1" : "0");
        }
    }
}

/* ---------------------------------------------------- the cycle overlay */

static const char *const gs_color[8] = {"#000000", "#1f77b4", "#d62728", "#2ca02c",
                                        "#ff7f0e", "#9467bd", "#8c564b", "#e377c2"};
static const struct {
    const char *title, *unit;
} gs_panel[GS_NCYC] = {{"Hip flexion", "deg"}, {"Knee flexion", "deg"}, {"Ankle dorsiflexion", "deg"},
                       {"Hip extensor moment", "N m/kg"}, {"Knee extensor moment", "N m/kg"},
                       {"Ankle plantarflexor moment", "N m/kg"}, {"Vertical GRF", "body weights"},
                       {"Anterior-posterior GRF", "body weights"}};

static void gs_svg_text(FILE *f, double x, double y, const char *attr, const char *s)
{
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" %s>", x, y, attr);
    xml_text(f, s);
    fprintf(f, "</text>\n");
}

/* Frame, grid, ticks and labels of a gait-cycle panel (results.c's look). */
static void gs_svg_axes(FILE *f, const panel *p, const char *title, const char *unit)
{
    double y, x;
    gs_svg_text(f, p->x0, p->y0 - 10.0, "font-size=\"14\" font-weight=\"bold\"", title);
    for (y = p->ya.lo; y <= p->ya.hi + 0.5 * p->ya.step; y += p->ya.step) {
        double yy = py(p, y), shown = fabs(y) < 1e-9 * p->ya.step ? 0.0 : y;
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\"/>\n", p->x0, yy,
                p->x0 + p->w, yy, shown == 0.0 ? "#9a9a9a" : "#e6e6e6");
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\" font-size=\"11\">%.*f</text>\n",
                p->x0 - 6.0, yy + 4.0, p->ya.decimals, shown);
    }
    for (x = p->xa.lo; x <= p->xa.hi + 0.5 * p->xa.step; x += p->xa.step)
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\" font-size=\"11\">%.0f</text>\n",
                px(p, x), p->y0 + p->h + 16.0, x);
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
            "stroke=\"#333\"/>\n", p->x0, p->y0, p->w, p->h);
    gs_svg_text(f, p->x0 + p->w / 2.0, p->y0 + p->h + 31.0, "text-anchor=\"middle\" font-size=\"12\"",
                "% gait cycle");
    fprintf(f, "<text transform=\"translate(%.1f,%.1f) rotate(-90)\" text-anchor=\"middle\" "
            "font-size=\"12\">", p->x0 - 42.0, p->y0 + p->h / 2.0);
    xml_text(f, unit);
    fprintf(f, "</text>\n");
}

/* The mean over G's used runs with a cycle of variable v at each point, and
 * their range; returns how many runs. */
static int gs_cycle_band(const gs_gait *G, int v, double *mean, double *lo, double *hi)
{
    int m, i, n = 0;
    for (i = 0; i < GC_NPT; i++) mean[i] = 0.0, lo[i] = HUGE_VAL, hi[i] = -HUGE_VAL;
    for (m = 0; m < G->n; m++) {
        const gs_run *u = &G->run[m];
        if (!gs_used(G, m) || u->cyc_n == 0) continue;
        for (i = 0; i < GC_NPT; i++) {
            mean[i] += u->cyc[v][i];
            lo[i] = fmin(lo[i], u->cyc[v][i]);
            hi[i] = fmax(hi[i], u->cyc[v][i]);
        }
        n++;
    }
    for (i = 0; i < GC_NPT && n > 0; i++) mean[i] /= n;
    return n;
}

/* The overlay of the gaits' mean cycles over the Bovi 2011 band into an
 * open file. */
static void gs_write_svg(FILE *f, const gs_gait *G, int ng)
{
    char buf[256], e[96];
    int q, i, k;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
            "width=\"1200\" height=\"%d\" viewBox=\"0 0 1200 %d\" font-family=\"Helvetica, Arial, "
            "sans-serif\" fill=\"#222\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
            820 + 18 * ng, 820 + 18 * ng);
    gs_svg_text(f, 40, 32, "font-size=\"20\" font-weight=\"bold\"", "gait compare: mean gait cycles");
    gs_svg_text(f, 40, 54, "font-size=\"13\" fill=\"#444\"", "Right leg, strides 3 on, over the "
                "normal-walking band of Bovi et al. 2011 (adults, medium speed: mean \u00b1 1 SD, grey)");
    for (i = 0; i < ng; i++) {
        double y = 80.0 + 18.0 * i;
        int walks = 0, m;
        for (m = 0; m < G[i].n; m++) walks += walked(&G[i].run[m].r);
        fprintf(f, "<line x1=\"40\" y1=\"%.1f\" x2=\"64\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"/>\n",
                y - 4.0, y - 4.0, gs_color[i % 8]);
        if (G[i].kind == GS_ENSEMBLE)
            snprintf(buf, sizeof buf, "%c %s: ensemble of %d searches, %d walk (the band: their range, "
                     "the line: their mean)", 'A' + i, G[i].label, G[i].n, walks);
        else snprintf(buf, sizeof buf, "%c %s: %s", 'A' + i, G[i].label, gs_end_text(&G[i].run[0].r, e, sizeof e));
        gs_svg_text(f, 70.0, y, "font-size=\"12\"", buf);
    }
    for (q = 0; q < GS_NCYC; q++) {
        panel p;
        double em[GC_NPT], es[GC_NPT], lo = HUGE_VAL, hi = -HUGE_VAL;
        for (k = 0; k < GC_NPT; k++) {
            em[k] = bovi2011_medium[k][2 * q] + (q == GC_ANKLE ? BOVI_ANKLE_OFFSET_DEG : 0.0);
            es[k] = bovi2011_medium[k][2 * q + 1];
            lo = fmin(lo, em[k] - es[k]);
            hi = fmax(hi, em[k] + es[k]);
        }
        for (i = 0; i < ng; i++) {
            double mean[GC_NPT], blo[GC_NPT], bhi[GC_NPT];
            if (gs_cycle_band(&G[i], q, mean, blo, bhi) == 0) continue;
            for (k = 0; k < GC_NPT; k++) lo = fmin(lo, blo[k]), hi = fmax(hi, bhi[k]);
        }
        p.x0 = 80.0 + 285.0 * (q % 4);
        p.y0 = 150.0 + 18.0 * ng + 318.0 * (q / 4);
        p.w = p.h = 220.0;
        set_cycle_xaxis(&p);
        axis_fit(&p.ya, lo, hi);
        gs_svg_axes(f, &p, gs_panel[q].title, gs_panel[q].unit);
        svg_band(f, &p, GC_NPT, em, es, "#8c8c8c", 0.35);
        for (i = 0; i < ng; i++) {
            double mean[GC_NPT], blo[GC_NPT], bhi[GC_NPT], half[GC_NPT];
            int n = gs_cycle_band(&G[i], q, mean, blo, bhi);
            if (n == 0) continue;
            if (n > 1) { /* the range as a band: svg_band takes a centre and a half-width */
                for (k = 0; k < GC_NPT; k++) {
                    half[k] = 0.5 * (bhi[k] - blo[k]);
                    blo[k] = 0.5 * (bhi[k] + blo[k]);
                }
                svg_band(f, &p, GC_NPT, blo, half, gs_color[i % 8], 0.2);
            }
            svg_curve(f, &p, GC_NPT, mean, gs_color[i % 8], 1.6, walked(&G[i].run[0].r) || n > 1 ?
                      NULL : "5,3");
        }
    }
    snprintf(buf, sizeof buf, "Moments: net internal (muscles and joint limits), per kg of the body of "
             "each gait's model; GRF in its body weights. A dashed line: a gait that fell (its "
             "strides before the fall).");
    gs_svg_text(f, 40.0, 790.0 + 18.0 * ng, "font-size=\"11\" fill=\"#555\"", buf);
    gs_svg_text(f, 40.0, 806.0 + 18.0 * ng, "font-size=\"11\" fill=\"#555\"", "Experimental ankle angle "
                "shifted +20\u00b0 (the offset of this data set). Data: Bovi G, Rabuffetti M, Mazzoleni P, "
                "Ferrarin M, Gait & Posture 33 (2011) 6-13.");
    fprintf(f, "</svg>\n");
}

static const char compare_help[] =
"usage: gait compare [options] GAIT [GAIT...]\n"
"  The measures of gait eval --json for each GAIT side by side, each against\n"
"  the first (A): the difference X - A and 100 (X - A) / |A| (docs/fair_study.md).\n"
"  A GAIT is [LABEL=] and one of:\n"
"    NAME               a preset, with its environment and its model\n"
"    NAME:MODEL         a preset with the model file MODEL over its model\n"
"    FILE               a parameter file over the default gait (model.md's model)\n"
"    FILE:MODEL         a parameter file with a model file (over model.md's)\n"
"    DIR/RECIPE         an ensemble: every DIR/RECIPE_sSEED.verified.txt of the\n"
"                       ensemble runner (examples/ensemble.sh), each evaluated\n"
"                       with the model, incline, load, speed and duration of\n"
"                       DIR/RECIPE.recipe (if there is one); its figures are the\n"
"                       median and the range over its searches that walk\n"
"  The environment options below go over every gait's own environment.\n"
"  Fallers are marked (the end row: FELL at T s); their figures are means up\n"
"  to the fall. Rows: objective and terms, speed, strides, cadence, metabolic\n"
"  power with and without basal, cost of transport, per-muscle metabolic power,\n"
"  each joint's work per stride and peak powers, and the mean cycle's %% within\n"
"  1 SD of Bovi 2011 (hip, knee, ankle angles and moments, as gait report).\n"
"  Windows: a row named strides_... (and stride_, cadence, joint work, the\n"
"  cycle) is over the analysed strides (strides 3 on, the paper's window);\n"
"  the others (objective, speed, metabolic, cost of transport) the whole run.\n"
"  --json             one JSON object: the gaits and one line per measure\n"
"  --csv              CSV instead of text: one row per measure and gait\n"
"  --svg FILE         the mean gait cycles overlaid (an ensemble: its range as\n"
"                     a band) over Bovi 2011's band; checked before the runs\n"
"%s"
"  (--preset, --params and --model are not options here: each gait is an\n"
"  argument.)\n"
"exit: 0 every gait walked the whole duration, 1 one fell (the table is still\n"
"      printed), 2 bad option, gait or environment, 3 a file unreadable or\n"
"      invalid (or the --svg file not written), 4 a budget stopped one (and\n"
"      none fell), 5 out of memory\n";

static int cmd_compare(int argc, char **argv)
{
    gaitspec common;
    gs_gait *G = calloc(GS_MAX_GAITS, sizeof *G);
    const char *svg = NULL, *args[GS_MAX_GAITS];
    int i, k, m, st = 0, ng = 0, nargs = 0, json = 0, csv = 0, rc = 0;
    memset(&common, 0, sizeof common);
    if (!G) {
        errmsg("compare", "%s", "out of memory");
        return EXIT_NOMEM;
    }
    for (i = 1; i < argc && st == 0; i++) {
        const char *a = argv[i];
        int c;
        if (is_help(a)) {
            printf(compare_help, common_help);
            free(G);
            return 0;
        }
        if (!strcmp(a, "--json")) json = 1;
        else if (!strcmp(a, "--csv")) csv = 1;
        else if (!strcmp(a, "--svg")) {
            if (i + 1 >= argc) {
                errmsg("compare", "option %s needs a value", a);
                st = EXIT_USAGE;
            } else svg = argv[++i];
        } else if ((c = common_option("compare", argc, argv, &i, &common)) != 0) {
            if (c < 0) st = EXIT_USAGE;
        } else if (a[0] == '-' && a[1] != '\0') {
            errmsg("compare", "unknown option '%s' (see gait compare --help)", a);
            st = EXIT_USAGE;
        } else if (nargs == GS_MAX_GAITS) {
            fprintf(stderr, "%s compare: more than %d gaits\n", prog, GS_MAX_GAITS);
            st = EXIT_USAGE;
        } else args[nargs++] = a;
    }
    if (st == 0 && (common.preset || common.params_file || common.model_file)) {
        errmsg("compare", "%s", "--preset, --params and --model are not options of compare: each "
               "gait is an argument (NAME, FILE, FILE:MODEL, DIR/RECIPE; see gait compare --help)");
        st = EXIT_USAGE;
    }
    if (st == 0 && json && csv) {
        errmsg("compare", "%s", "--json or --csv, not both");
        st = EXIT_USAGE;
    }
    if (st == 0 && nargs == 0) {
        errmsg("compare", "%s", "no gait to compare (see gait compare --help)");
        st = EXIT_USAGE;
    }
    for (k = 0; k < nargs && st == 0; k++) {
        st = gs_parse_gait("compare", args[k], &G[k]);
        ng = k + 1;
    }
    if (st == 0 && svg) {
        char why[320];
        if (outfile_check(svg, OUTFILE_DASH, why, sizeof why) != 0) {
            fprintf(stderr, "%s compare: cannot write %s: %s (nothing was run)\n", prog, svg, why);
            st = EXIT_FILE;
        }
    }
    for (k = 0; k < ng && st == 0; k++) st = gs_eval_gait("compare", &G[k], &common);
    if (st == 0) {
        for (k = 0; k < ng; k++)
            for (m = 0; m < G[k].n; m++) rc = gs_fold_exit(rc, &G[k].run[m].r);
        if (json) gs_print_json(G, ng);
        else if (csv) gs_print_csv(G, ng);
        else gs_print_text(G, ng);
        fflush(stdout);
    }
    if (st == 0 && svg) {
        outfile of;
        if (outfile_open(&of, svg, OUTFILE_DASH) != 0) {
            fprintf(stderr, "%s compare: cannot write %s: %s\n", prog, svg, of.why);
            st = EXIT_FILE;
        } else {
            gs_write_svg(of.f, G, ng);
            if (outfile_close(&of, 1) != 0) {
                fprintf(stderr, "%s compare: writing %s failed: %s\n", prog, svg, of.why);
                st = EXIT_FILE;
            } else if (strcmp(svg, "-")) fprintf(stderr, "wrote %s (the mean gait cycles)\n", svg);
        }
    }
    for (k = 0; k < GS_MAX_GAITS; k++) gs_gait_free(&G[k]);
    free(G);
    return st ? st : rc;
}

/* ================================================================== sweep */

enum { GS_MODEL_SCALE, GS_MODEL_VALUE, GS_ENV_FIELD };

/* A sweep: a field and its points LO:HI:N. */
typedef struct gs_sweep {
    int kind;
    const char *field;   /* as given */
    char key[64];        /* the gait_env field (env sweeps: "target_speed" for speed) */
    double lo, hi;
    int n;
    double base;         /* model sweeps: the field's value in the gait's model */
} gs_sweep;

/* The point k of n from lo to hi, exact at both ends (a multiplier 1 in the
 * middle of 0.95:1.05:21 is 1, so that point is the gait itself). */
static double gs_point(const gs_sweep *w, int k)
{
    if (w->n == 1) return w->lo;
    return (w->lo * (double)(w->n - 1 - k) + w->hi * (double)k) / (double)(w->n - 1);
}

/* LO:HI:N into w. Returns 0 or EXIT_USAGE (message printed). */
static int gs_range(const char *verb, const char *opt, const char *field, const char *s, gs_sweep *w)
{
    char a[128], b[128], c[128];
    const char *p1 = strchr(s, ':'), *p2 = p1 ? strchr(p1 + 1, ':') : NULL;
    double n = 0.0;
    if (p1 && p2 && !strchr(p2 + 1, ':') && (size_t)(p1 - s) < sizeof a &&
        (size_t)(p2 - p1 - 1) < sizeof b && strlen(p2 + 1) < sizeof c) {
        snprintf(a, sizeof a, "%.*s", (int)(p1 - s), s);
        snprintf(b, sizeof b, "%.*s", (int)(p2 - p1 - 1), p1 + 1);
        snprintf(c, sizeof c, "%s", p2 + 1);
        if (!parse_double(a, &w->lo) && !parse_double(b, &w->hi) && !parse_double(c, &n) &&
            n >= 1 && n <= GS_MAX_POINTS && n == floor(n) && (n > 1 || w->lo == w->hi)) {
            w->n = (int)n;
            w->field = field;
            return 0;
        }
    }
    fprintf(stderr, "%s %s: %s %s %s: the points are LO:HI:N (decimal numbers; N points from LO to "
            "HI, 1 to %d; N = 1 needs LO = HI)\n", prog, verb, opt, field, s, GS_MAX_POINTS);
    return EXIT_USAGE;
}

/* The value of a model field ("name value" line of gait_spec_format) in
 * *v. Returns 0, 1 no such field, -1 out of memory. */
static int gs_model_get(const gait_spec *sp, const char *field, double *v)
{
    size_t n = gait_spec_format(sp, NULL, 0), fl = strlen(field);
    char *buf = malloc(n + 1), *s;
    int found = 1;
    if (!buf) return -1;
    gait_spec_format(sp, buf, n + 1);
    for (s = buf; *s; s += strcspn(s, "\n"), s += *s != '\0')
        if (!strncmp(s, field, fl) && s[fl] == ' ') {
            *v = strtod(s + fl + 1, NULL);
            found = 0;
            break;
        }
    free(buf);
    return found;
}

/* The model of point k: base with the field set (a multiplier of w->base,
 * or the value), checked. Returns 0 or EXIT_USAGE (message printed). */
static int gs_model_point(const char *verb, const gs_sweep *w, const gait_spec *base, int k,
                          gait_spec *sp, double *value)
{
    char line[200];
    int ln = 0;
    const char *why = NULL, *field, *range = NULL;
    double x = gs_point(w, k);
    *value = w->kind == GS_MODEL_SCALE ? x * w->base : x;
    *sp = *base;
    snprintf(line, sizeof line, "%s %.17g\n", w->field, *value);
    if (gait_spec_parse(line, strlen(line), sp, &ln, &why) != GAIT_OK) {
        fprintf(stderr, "%s %s: point %d of the sweep: %s %.17g: %s\n", prog, verb, k, w->field, *value,
                why ? why : "not a value of this field");
        return EXIT_USAGE;
    }
    if ((field = gait_spec_invalid(sp, &range)) != NULL) {
        fprintf(stderr, "%s %s: point %d of the sweep: model field %s = %.17g out of range (allowed: %s)\n",
                prog, verb, k, field, *value, range);
        return EXIT_USAGE;
    }
    return 0;
}

/* The environment of point k: base with the field set (the incline in
 * degrees, as --incline; other fields in gait_env's SI units), checked as
 * every verb checks its environment. Returns 0 or EXIT_USAGE. */
static int gs_env_point(const char *verb, const gs_sweep *w, const gait_env *base, int k, gait_env *e,
                        double *value)
{
    char val[200], prefix[64];
    int st;
    *value = gs_point(w, k);
    *e = *base;
    if (!strcmp(w->key, "incline")) {
        snprintf(val, sizeof val, "%.17g", *value);
        st = apply_env(verb, "--incline", val, e);
    } else {
        snprintf(val, sizeof val, "%s=%.17g", w->key, *value);
        st = apply_env(verb, "--env", val, e);
    }
    snprintf(prefix, sizeof prefix, "%s %s", prog, verb);
    if (st == 0 && (check_env(verb, e) ||
                    budget_error(stderr, prefix, e, e->duration, "--max-calls, --env max_evals")))
        st = EXIT_USAGE;
    if (st)
        fprintf(stderr, "%s %s: (at point %d of the sweep: %s = %.17g)\n", prog, verb, k, w->field, *value);
    return st;
}

/* The fewest significant digits (6 to 17) at which the n values x(k) all
 * print differently from their neighbours: a sweep of 1 ulp shows it. */
static int gs_digits(const gs_sweep *w, int scale)
{
    int d, k;
    for (d = 6; d < 17; d++) {
        char a[64], b[64];
        for (k = 1; k < w->n; k++) {
            double x0 = gs_point(w, k - 1), x1 = gs_point(w, k);
            if (!scale && w->kind == GS_MODEL_SCALE) x0 *= w->base, x1 *= w->base;
            snprintf(a, sizeof a, "%.*g", d, x0);
            snprintf(b, sizeof b, "%.*g", d, x1);
            if (x0 != x1 && !strcmp(a, b)) break;
        }
        if (k == w->n) return d;
    }
    return 17;
}

/* Writes text to path by examples/outfile.h's rule (whole or not at all).
 * Returns 0 or EXIT_FILE (message printed). */
static int gs_write_text(const char *verb, const char *path, const char *text)
{
    outfile of;
    if (outfile_open(&of, path, 0) != 0) {
        fprintf(stderr, "%s %s: cannot write %s: %s\n", prog, verb, path, of.why);
        return EXIT_FILE;
    }
    fputs(text, of.f);
    if (outfile_close(&of, 1) != 0) {
        fprintf(stderr, "%s %s: writing %s failed: %s\n", prog, verb, path, of.why);
        return EXIT_FILE;
    }
    return 0;
}

/* The text form of a design vector or a model (malloc'd; NULL out of
 * memory). */
static char *gs_params_text(const double *p)
{
    size_t len = gait_params_format(p, NULL, 0);
    char *t = malloc(len + 1);
    if (t) gait_params_format(p, t, len + 1);
    return t;
}

static char *gs_spec_text(const gait_spec *sp)
{
    size_t len = gait_spec_format(sp, NULL, 0);
    char *t = malloc(len + 1);
    if (t) gait_spec_format(sp, t, len + 1);
    return t;
}

/* Runs the optimiser (linked into gait, as gait optimize runs it) for
 * gens generations from start (the file start_file if not NULL, else a
 * temporary file of the vector) under env and the model spec (NULL:
 * model.md's; written to model_file if not NULL, else to a temporary file),
 * its best into best and the file out. Its progress goes to stderr, so that
 * stdout holds the sweep's table. Returns 0 or an exit code. */
static int gs_optimize(const char *verb, const char *argv0, const double *start, const char *start_file,
                       const gait_env *env, const gait_spec *spec, const char *model_file, long gens,
                       const char *const opt[3], const char *out, double *best)
{
    static const char *const optname[3] = {"--pop", "--seed", "--threads"};
    char tstart[4096] = "", tmodel[4096] = "", tterr[4096] = "", envs[13][96], gensb[32];
    char terr[4200], *args[64], *text;
    int n = 1, k, st = 0, saved;
    if (!start_file) {
        if (!(text = gs_params_text(start))) return EXIT_NOMEM;
        st = write_temp(verb, text, tstart, sizeof tstart);
        free(text);
        start_file = tstart;
    }
    if (st == 0 && spec) {
        if (!(text = gs_spec_text(spec))) st = EXIT_NOMEM;
        else if (model_file) st = gs_write_text(verb, model_file, text);
        else st = write_temp(verb, text, tmodel, sizeof tmodel);
        free(text);
        if (!model_file) model_file = tmodel;
    }
    /* the terrain, so that the search walks the sweep's ground: a profile of
     * points as a file of its vertices (%.17g: the same bits back), rough
     * ground as its text form */
    if (st == 0 && env->terrain.kind == GAIT_TERRAIN_POINTS) {
        size_t cap = (size_t)env->terrain.count * 52 + 1, m = 0;
        long i;
        if (!(text = malloc(cap))) st = EXIT_NOMEM;
        for (i = 0; st == 0 && i < env->terrain.count; i++)
            m += (size_t)snprintf(text + m, cap - m, "%.17g %.17g\n", env->terrain.x[i], env->terrain.h[i]);
        if (st == 0) st = write_temp(verb, text, tterr, sizeof tterr);
        free(text);
        snprintf(terr, sizeof terr, "file:%s", tterr);
    } else if (env->terrain.kind == GAIT_TERRAIN_ROUGH)
        snprintf(terr, sizeof terr, "rough:%.17g:%.17g:%lu:%.17g", env->terrain.amplitude, env->terrain.cell,
                 env->terrain.seed, env->terrain.start);
    if (st) {
        if (tstart[0]) remove(tstart);
        if (tmodel[0]) remove(tmodel);
        if (tterr[0]) remove(tterr);
        return st;
    }
    snprintf(gensb, sizeof gensb, "%ld", gens);
    args[n++] = "--from", args[n++] = "default", args[n++] = "--start", args[n++] = (char *)start_file;
    if (spec) args[n++] = "--model", args[n++] = (char *)model_file;
    args[n++] = "--gens", args[n++] = gensb;
    for (k = 0; k < 3; k++)
        if (opt[k]) args[n++] = (char *)optname[k], args[n++] = (char *)opt[k];
    args[n++] = "--out", args[n++] = (char *)out;
    /* the whole environment, so that the search scores as the sweep does */
    snprintf(envs[0], sizeof envs[0], "incline=%.17g", env->incline);
    snprintf(envs[1], sizeof envs[1], "load=%.17g", env->load);
    snprintf(envs[2], sizeof envs[2], "duration=%.17g", env->duration);
    snprintf(envs[3], sizeof envs[3], "target_speed=%.17g", env->target_speed);
    snprintf(envs[4], sizeof envs[4], "rtol=%.17g", env->rtol);
    snprintf(envs[5], sizeof envs[5], "atol=%.17g", env->atol);
    snprintf(envs[6], sizeof envs[6], "h_max=%.17g", env->h_max);
    snprintf(envs[7], sizeof envs[7], "h_init=%.17g", env->h_init);
    snprintf(envs[8], sizeof envs[8], "h_min=%.17g", env->h_min);
    snprintf(envs[9], sizeof envs[9], "max_steps=%ld", env->max_steps);
    snprintf(envs[10], sizeof envs[10], "max_evals=%ld", env->max_evals);
    snprintf(envs[11], sizeof envs[11], "integrator=%ld", env->integrator);
    snprintf(envs[12], sizeof envs[12], "locate_events=%ld", env->locate_events);
    for (k = 0; k < 13; k++) args[n++] = "--env", args[n++] = envs[k];
    if (env->terrain.kind != GAIT_TERRAIN_FLAT) args[n++] = "--terrain", args[n++] = terr;
    args[n] = NULL;
    fflush(stdout);
    saved = dup(STDOUT_FILENO);
    if (saved >= 0) dup2(STDERR_FILENO, STDOUT_FILENO);
    st = run_helper(argv0, "GAIT_OPTIMIZE", "gait-optimize", "optimize", "gait sweep --reoptimise",
                    args);
    fflush(stdout);
    if (saved >= 0) {
        dup2(saved, STDOUT_FILENO);
        close(saved);
    }
    if (tstart[0]) remove(tstart);
    if (tmodel[0]) remove(tmodel);
    if (tterr[0]) remove(tterr);
    if (st != 0) {
        fprintf(stderr, "%s %s: the optimiser exited with %d\n", prog, verb, st);
        return st;
    }
    gait_params_default(best);
    return load_params(verb, out, best);
}

static void gs_sweep_row_text(const gs_sweep *w, int k, double value, int dscale, int dvalue,
                              const gs_run *u, const gait_result *r0)
{
    char e[96];
    double met = gs_value(u, 19), cotb = gs_value(u, 24), len = gs_value(u, 11), cad = gs_value(u, 13);
    printf("%4d", k);
    if (w->kind == GS_MODEL_SCALE) printf(" %14.*g", dscale, gs_point(w, k));
    printf(" %18.*g", dvalue, value);
    if (r0) printf(" %12.6g", r0->objective);
    printf("  %-26s %12.6g %7.4f %9.3f", gs_end_text(&u->r, e, sizeof e), u->r.objective, u->r.speed, met);
    if (isfinite(cotb)) printf(" %9.3f", cotb);
    else printf(" %9s", "-");
    if (isfinite(len)) printf(" %7.3f %8.1f\n", len, cad);
    else printf(" %7s %8s\n", "-", "-");
}

static void gs_sweep_row_json(const gs_sweep *w, int k, double value, const gs_run *u,
                              const gait_result *r0, const char *saved)
{
    char key[80];
    const char *unit;
    int m;
    printf("{\"k\": %d, \"field\": ", k);
    json_str(stdout, w->field);
    printf(", \"kind\": \"%s\", \"scale\": ", w->kind == GS_MODEL_SCALE ? "model-scale" :
           w->kind == GS_MODEL_VALUE ? "model-value" : "env");
    if (w->kind == GS_MODEL_SCALE) json_num(stdout, gs_point(w, k));
    else printf("null");
    printf(", \"value\": %.17g, \"end\": \"%s\", \"walked\": %s", value, end_name(u->r.end_reason),
           walked(&u->r) ? "true" : "false");
    for (m = 0; m < GS_NMEASURE_RUN; m++) {
        printf(", \"%s\": ", gs_key(m, key, sizeof key, &unit));
        json_num(stdout, gs_value(u, m));
    }
    if (r0) {
        printf(", \"objective_start\": %.17g, \"end_start\": \"%s\", \"t_end_start\": %.17g, \"saved\": ",
               r0->objective, end_name(r0->end_reason), r0->t_end);
        if (saved) json_str(stdout, saved);
        else printf("null");
    }
    printf("}\n");
}

static void gs_sweep_row_csv(const gs_sweep *w, int k, double value, const gs_run *u,
                             const gait_result *r0)
{
    int m;
    printf("%d,", k);
    if (w->kind == GS_MODEL_SCALE) gs_csv_num(stdout, gs_point(w, k));
    printf(",%.17g,%s,%d", value, end_name(u->r.end_reason), walked(&u->r));
    for (m = 0; m < GS_NMEASURE_RUN; m++) {
        putchar(',');
        gs_csv_num(stdout, gs_value(u, m));
    }
    if (r0) printf(",%.17g,%s,%.17g", r0->objective, end_name(r0->end_reason), r0->t_end);
    putchar('\n');
}

static const char sweep_help[] =
"usage: gait sweep [options] FIELD-OPTION [--reoptimise GENS ...] [--json | --csv]\n"
"  One gait (the default, --preset NAME, --params FILE, --model FILE) over a\n"
"  range of one field, evaluated at each point as it is (docs/fair_study.md):\n"
"  --model-field FIELD LO:HI:N   the model field FIELD (gait model --show names\n"
"                     them: mtu.GAS.fmax is both legs' gastrocnemius) times\n"
"                     LO ... HI, N points: multipliers of its value in the\n"
"                     gait's model (the preset's, or --model FILE's)\n"
"  --model-value FIELD LO:HI:N   the same with absolute values (the field's units)\n"
"  --env-field FIELD LO:HI:N     an environment field: incline (degrees, as\n"
"                     --incline), load (kg), speed (the target, m/s), duration\n"
"                     (s), or any gait_env field in its SI units\n"
"  The points are LO + (HI - LO) k / (N - 1), k = 0 ... N - 1, both ends exact.\n"
"  A point that falls is marked (FELL at T s); its figures are means up to the\n"
"  fall, not of walking: do not average them with the others.\n"
"  --reoptimise GENS  re-optimise each point from the previous point's best\n"
"                     (the first from the gait), GENS generations of CMA-ES by\n"
"                     the linked optimiser (its progress on stderr), and\n"
"                     evaluate that best; the table gives the start's R at the\n"
"                     point too. With it (passed to the optimiser):\n"
"  --pop N, --seed S, --threads T   population (default 4 + 3 ln 74 = 16), seed\n"
"                     (default 1, the same at every point), threads (default 2)\n"
"  --save PREFIX      each point's best vector as PREFIX_K.txt and its model as\n"
"                     PREFIX_K.model.txt, the first start as PREFIX_start.txt\n"
"                     (checked first; the optimiser's reproduce lines name them)\n"
"  --json             JSON lines: one object per point, every measure of eval\n"
"  --csv              CSV: a comment line, column names, units, one row a point\n"
"%s"
"exit: 0 every point walked the whole duration, 1 a point fell (the table is\n"
"      still printed), 2 bad option, field, point or environment (every point\n"
"      is checked before anything runs), 3 a file unreadable or invalid, 4 a\n"
"      budget stopped a point (and none fell), 5 out of memory; with\n"
"      --reoptimise the optimiser's code if it failed (127: not found)\n";

/* A sweep: its gait, field, options and outputs (cmd_sweep). */
typedef struct gs_sweeper {
    gaitspec g;                 /* the gait (make_gait: its model in g.spec) */
    gs_sweep w;
    double p[GAIT_NPARAM];
    gait_env env;
    char source[512];
    int json, csv, dscale, dvalue;
    long gens;                  /* --reoptimise (0: none) */
    const char *save, *opt[3];  /* --save; --pop, --seed, --threads */
    const char *argv0;
    char tmp_out[4096];         /* the optimiser's --out without --save */
} gs_sweeper;

/* The options of cmd_sweep into S. Returns 0, an exit code, or -1 for
 * --help (printed). */
static int gs_sweep_args(int argc, char **argv, gs_sweeper *S)
{
    int i, st = 0, have = 0;
    for (i = 1; i < argc && st == 0; i++) {
        const char *a = argv[i];
        int c;
        if (is_help(a)) {
            printf(sweep_help, common_help);
            return -1;
        }
        if (!strcmp(a, "--json")) S->json = 1;
        else if (!strcmp(a, "--csv")) S->csv = 1;
        else if (!strcmp(a, "--model-field") || !strcmp(a, "--model-value") || !strcmp(a, "--env-field")) {
            if (i + 2 >= argc) {
                fprintf(stderr, "%s sweep: %s needs FIELD LO:HI:N\n", prog, a);
                st = EXIT_USAGE;
            } else if (have) {
                errmsg("sweep", "%s", "one field per sweep (--model-field, --model-value or --env-field)");
                st = EXIT_USAGE;
            } else {
                S->w.kind = a[2] == 'e' ? GS_ENV_FIELD : a[8] == 'f' ? GS_MODEL_SCALE : GS_MODEL_VALUE;
                st = gs_range("sweep", a, argv[i + 1], argv[i + 2], &S->w);
                have = 1;
                i += 2;
            }
        } else if (!strcmp(a, "--reoptimise") || !strcmp(a, "--reoptimize") || !strcmp(a, "--pop") ||
                   !strcmp(a, "--seed") || !strcmp(a, "--threads") || !strcmp(a, "--save")) {
            /* --reoptimise 1-1000, --seed >= 0, --pop and --threads >= 1 (the
             * optimiser checks them further) */
            int reopt = a[2] == 'r', seed = !strcmp(a, "--seed");
            double d;
            if (i + 1 >= argc) {
                errmsg("sweep", "option %s needs a value", a);
                st = EXIT_USAGE;
            } else if (!strcmp(a, "--save")) S->save = argv[++i];
            else if (parse_double(argv[i + 1], &d) || d != floor(d) || d < (seed ? 0 : 1) ||
                     d > (reopt ? 1000 : seed ? 1e15 : 10000)) {
                fprintf(stderr, "%s sweep: %s needs a whole number%s, not '%s'\n", prog, a,
                        reopt ? " of generations, 1 to 1000" : seed ? " >= 0" : " >= 1", argv[i + 1]);
                st = EXIT_USAGE;
            } else if (reopt) S->gens = (long)d, i++;
            else S->opt[a[2] == 'p' ? 0 : seed ? 1 : 2] = argv[++i];
        } else if ((c = common_option("sweep", argc, argv, &i, &S->g)) != 0) {
            if (c < 0) st = EXIT_USAGE;
        } else {
            errmsg("sweep", "unknown option '%s' (see gait sweep --help)", a);
            st = EXIT_USAGE;
        }
    }
    if (st == 0 && !have) {
        errmsg("sweep", "%s", "no field to sweep: give --model-field, --model-value or --env-field "
               "(see gait sweep --help)");
        st = EXIT_USAGE;
    }
    if (st == 0 && S->json && S->csv) {
        errmsg("sweep", "%s", "--json or --csv, not both");
        st = EXIT_USAGE;
    }
    if (st == 0 && !S->gens && (S->save || S->opt[0] || S->opt[1] || S->opt[2])) {
        errmsg("sweep", "%s", "--pop, --seed, --threads and --save go with --reoptimise GENS");
        st = EXIT_USAGE;
    }
    return st;
}

/* The gait, the field's base value, and every point's model or environment
 * and every --save output checked, before anything runs (sp: scratch).
 * Returns 0 or an exit code (message printed). */
static int gs_sweep_prepare(gs_sweeper *S, gait_spec *sp)
{
    gs_sweep *w = &S->w;
    gait_env e;
    double value;
    int k, st = make_gait("sweep", &S->g, S->p, &S->env, S->source, sizeof S->source);
    if (st == 0 && w->kind != GS_ENV_FIELD) {
        int f = gs_model_get(&S->g.spec, w->field, &w->base);
        if (f > 0) fprintf(stderr, "%s sweep: no model field '%s' (gait model --show lists them; "
                           "mtu.GAS.fmax is both legs' gastrocnemius)\n", prog, w->field);
        else if (f < 0) errmsg("sweep", "%s", "out of memory");
        if (f) st = f > 0 ? EXIT_USAGE : EXIT_NOMEM;
    } else if (st == 0)
        snprintf(w->key, sizeof w->key, "%s", !strcmp(w->field, "speed") ? "target_speed" : w->field);
    for (k = 0; k < w->n && st == 0; k++)
        st = w->kind == GS_ENV_FIELD ? gs_env_point("sweep", w, &S->env, k, &e, &value)
                                     : gs_model_point("sweep", w, &S->g.spec, k, sp, &value);
    if (st == 0 && S->gens &&
        (has_push(&S->env) || (w->kind == GS_ENV_FIELD && !strncmp(w->key, "push_", 5)))) {
        errmsg("sweep", "%s", "--reoptimise with a push: a search scores runs without a push (gait "
               "optimize refuses it)");
        st = EXIT_USAGE;
    }
    for (k = -1; k < 2 * w->n && st == 0 && S->save; k++) {
        char path[4096], why[320];
        if (k < 0) snprintf(path, sizeof path, "%s_start.txt", S->save);
        else snprintf(path, sizeof path, "%s_%d.%s", S->save, k / 2, k % 2 ? "model.txt" : "txt");
        if (outfile_check(path, 0, why, sizeof why) != 0) {
            fprintf(stderr, "%s sweep: cannot write %s: %s (nothing was run)\n", prog, path, why);
            st = EXIT_FILE;
        }
    }
    if (st == 0 && S->gens && !S->save) st = write_temp("sweep", "", S->tmp_out, sizeof S->tmp_out);
    S->dscale = gs_digits(w, 1);
    S->dvalue = gs_digits(w, 0);
    return st;
}

/* The text or CSV header (JSON lines have none). */
static void gs_sweep_header(const gs_sweeper *S)
{
    const gs_sweep *w = &S->w;
    char key[80];
    const char *unit;
    int k, pass;
    if (S->csv) {
        printf("# gait %s sweep: %s; %s over %.17g:%.17g:%d%s; a point that fell is measured up to its "
               "fall\n", gait_version(), S->source, w->field, w->lo, w->hi, w->n,
               w->kind == GS_MODEL_SCALE ? " (multipliers of the model's value)" : "");
        printf("k,scale,value,end,walked");
        for (k = 0; k < GS_NMEASURE_RUN; k++) printf(",%s", gs_key(k, key, sizeof key, &unit));
        printf("%s\n-,-,-,-,-", S->gens ? ",objective_start,end_start,t_end_start" : "");
        for (k = 0; k < GS_NMEASURE_RUN; k++) {
            gs_key(k, key, sizeof key, &unit);
            printf(",%s", unit);
        }
        printf("%s\n", S->gens ? ",-,-,s" : "");
        return;
    }
    if (S->json) return;
    printf("gait %s sweep: %s; ", gait_version(), S->source);
    print_env(stdout, &S->env);
    if (S->g.has_model)
        printf("; model %s%s%s", S->g.preset_model ? "of the preset" : "",
               S->g.preset_model && S->g.model_file ? " + " : "", S->g.model_file ? S->g.model_file : "");
    printf("\n  %s", w->field);
    if (w->kind == GS_MODEL_SCALE)
        printf(" x %.*g ... %.*g of the model's %.17g", S->dscale, w->lo, S->dscale, w->hi, w->base);
    else printf(" = %.*g ... %.*g%s", S->dvalue, w->lo, S->dvalue, w->hi,
                w->kind == GS_ENV_FIELD && !strcmp(w->key, "incline") ? " deg" : "");
    printf(", %d point%s%s\n", w->n, w->n == 1 ? "" : "s", S->gens ? ", each re-optimised from the "
           "previous point's best" : ", each evaluated as it is (not re-optimised)");
    for (pass = 0; pass < 2; pass++) { /* the names, then the units */
        printf("%4s", pass ? "" : "k");
        if (w->kind == GS_MODEL_SCALE) printf(" %14s", pass ? "" : "scale");
        printf(" %18s", pass ? "" : "value");
        if (S->gens) printf(" %12s", pass ? "" : "R of start");
        if (pass) printf("  %-26s %12s %7s %9s %9s %7s %8s\n", "", "-", "m/s", "W/kg", "J/(kg m)", "m", "steps/min");
        else printf("  %-26s %12s %7s %9s %9s %7s %8s\n", "end", "R", "speed", "met+basal", "CoT+basal",
                    "stride", "cadence");
    }
}

/* Point k: its model sp or environment, then (--reoptimise) the search
 * from cur, whose best replaces cur, with the start's result in *r0; then
 * cur evaluated into u. Returns 0 or an exit code (message printed). */
static int gs_sweep_point(gs_sweeper *S, int k, double *cur, gait_spec *sp, gs_run *u, double *value,
                          gait_result *r0)
{
    const gs_sweep *w = &S->w;
    int has_spec = w->kind != GS_ENV_FIELD || S->g.has_model, st;
    double wall;
    *sp = S->g.spec;
    u->env = S->env;
    st = w->kind == GS_ENV_FIELD ? gs_env_point("sweep", w, &S->env, k, &u->env, value)
                                 : gs_model_point("sweep", w, &S->g.spec, k, sp, value);
    if (st) return st;
    if (S->gens) {
        char out[4096], prev[4096], mfile[4096];
        strides sd;
        if (run_gait(cur, &u->env, has_spec ? sp : NULL, r0, &sd, &u->ms, &wall, 0) < 0) {
            errmsg("sweep", "%s", "out of memory");
            return EXIT_NOMEM;
        }
        /* with --save, the files the optimiser's reproduce line names stay:
         * the start is the previous point's PREFIX_K.txt (the first point's
         * PREFIX_start.txt), the model PREFIX_K.model.txt */
        if (S->save) {
            snprintf(out, sizeof out, "%s_%d.txt", S->save, k);
            if (k > 0) snprintf(prev, sizeof prev, "%s_%d.txt", S->save, k - 1);
            else {
                char *t = gs_params_text(cur);
                snprintf(prev, sizeof prev, "%s_start.txt", S->save);
                st = t ? gs_write_text("sweep", prev, t) : EXIT_NOMEM;
                free(t);
                if (st) return st;
            }
            snprintf(mfile, sizeof mfile, "%s_%d.model.txt", S->save, k);
        } else snprintf(out, sizeof out, "%s", S->tmp_out);
        fprintf(stderr, "%s sweep: point %d of %d, %s = %.10g: re-optimising (%ld generation%s)\n", prog,
                k, w->n, w->field, *value, S->gens, S->gens == 1 ? "" : "s");
        if ((st = gs_optimize("sweep", S->argv0, cur, S->save ? prev : NULL, &u->env, has_spec ? sp : NULL,
                              S->save ? mfile : NULL, S->gens, S->opt, out, cur)) != 0)
            return st;
    }
    st = run_gait(cur, &u->env, has_spec ? sp : NULL, &u->r, &u->sd, &u->ms, &wall, 1);
    if (st < 0) {
        errmsg("sweep", "%s", "out of memory");
        return EXIT_NOMEM;
    }
    if (st != GAIT_OK) {
        errmsg("sweep", "the simulation could not start: %s", gait_status_string(st));
        return EXIT_USAGE;
    }
    u->body = body_mass(sp);
    for (k = 0; k < GS_NPCT; k++) u->pct[k] = NAN;
    return 0;
}

static int cmd_sweep(int argc, char **argv, const char *argv0)
{
    gs_sweeper *S = calloc(1, sizeof *S);
    gs_run *u = calloc(1, sizeof *u);
    gait_spec *sp = malloc(sizeof *sp);
    double cur[GAIT_NPARAM], value = 0.0, fall_value = 0.0;
    gait_result r0;
    char fall_e[96] = "";
    int k, st, rc = 0, nwalk = 0, nfall = 0;
    if (!S || !u || !sp) {
        errmsg("sweep", "%s", "out of memory");
        st = EXIT_NOMEM;
    } else {
        S->argv0 = argv0;
        st = gs_sweep_args(argc, argv, S);
        if (st == 0) st = gs_sweep_prepare(S, sp);
    }
    if (st == 0) {
        gs_sweep_header(S);
        fflush(stdout);
        memcpy(cur, S->p, sizeof cur);
    }
    for (k = 0; st == 0 && k < S->w.n; k++) {
        if ((st = gs_sweep_point(S, k, cur, sp, u, &value, &r0)) != 0) break;
        rc = gs_fold_exit(rc, &u->r);
        if (walked(&u->r)) nwalk++;
        else if (nfall++ == 0) {
            fall_value = value;
            gs_end_text(&u->r, fall_e, sizeof fall_e);
        }
        if (S->json) {
            char saved[4096];
            if (S->save) snprintf(saved, sizeof saved, "%s_%d.txt", S->save, k);
            gs_sweep_row_json(&S->w, k, value, u, S->gens ? &r0 : NULL, S->save ? saved : NULL);
        }
        else if (S->csv) gs_sweep_row_csv(&S->w, k, value, u, S->gens ? &r0 : NULL);
        else gs_sweep_row_text(&S->w, k, value, S->dscale, S->dvalue, u, S->gens ? &r0 : NULL);
        fflush(stdout);
    }
    if (st == 0 && !S->json && !S->csv) {
        if (S->w.kind == GS_ENV_FIELD && !strcmp(S->w.key, "duration"))
            printf("%d of %d points walk their duration", nwalk, S->w.n);
        else printf("%d of %d points walk the %g s", nwalk, S->w.n, S->env.duration);
        if (nfall)
            printf("; %d do%s not (the first at %s = %.*g: %s)", nfall, nfall == 1 ? "es" : "", S->w.field,
                   S->dvalue, fall_value, fall_e);
        printf(".\n");
        if (nfall)
            printf("A point that fell is measured up to its fall: its figures are not those of walking, "
                   "so leave\nit out of any average or trend (docs/fair_study.md).\n");
    }
    if (S && S->tmp_out[0]) remove(S->tmp_out);
    free(S);
    free(u);
    free(sp);
    return st < 0 ? 0 : st ? st : rc;
}

#endif /* GAIT_STUDY_H */
