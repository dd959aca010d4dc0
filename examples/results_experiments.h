/*
 * results_experiments.h - docs/experiments.md for examples/results.c: the
 * method of the optimisation chains and their record.
 *
 * The record is a small text file the lead keeps in the repository (e.g.
 * docs/experiments.txt), written by `results --summarise-runs DIR` from an
 * examples/reproduce.sh output directory and passed back with --runs. Lines:
 *
 *   # comment
 *   run NAME START GENERATIONS EVALUATIONS BEST BEST_GEN BEST_WINDOW WALL_S STOP...
 *   log NAME TEXT...                        (the optimiser's header line)
 *
 * BEST is the best objective, reached at generation BEST_GEN; BEST_WINDOW the
 * best WINDOW_GENS generations before the last (how flat the end was); WALL_S
 * the wall time in seconds (NAME.time, else the log's elapsed_s; "-" if
 * unknown); STOP the optimiser's stop reason.
 * Included once, by results.c (uses its condition type and helpers).
 */
#ifndef GAIT_EXAMPLES_RESULTS_EXPERIMENTS_H
#define GAIT_EXAMPLES_RESULTS_EXPERIMENTS_H

#define WINDOW_GENS 100
#define MAX_RUNS 32

/* The chains of examples/reproduce.sh, in order: each starts from the one before. */
static const struct {
    const char *name, *start;
} chain[] = {
    {"load8", "level"}, {"load16", "load8"}, {"load24", "load16"}, {"load32", "load24"},
    {"incline5", "level"}, {"incline10", "incline5"}, {"incline15", "incline10"},
    {"incline20", "incline15"},
};
#define NCHAIN ((int)(sizeof chain / sizeof chain[0]))

typedef struct run_record {
    char name[NAME_CAP], start[NAME_CAP];
    long gens, evals, best_gen;
    double best, best_window, wall;   /* wall < 0: unknown */
    char stop[200];
    char log[300];
} run_record;

/* ------------------------------------------ --summarise-runs DIR */

static int summarise_one(const char *dir, const char *name, const char *start)
{
    char path[PATH_CAP], *text, *line, *save = NULL, stop[200] = "", head[300] = "";
    double best = NAN, wall = 0.0, elapsed = -1.0;
    double *bests = NULL;
    long gens = 0, evals = 0, best_gen = 0, nb = 0, cap = 0, k;
    int have_wall = 0;
    size_t len;
    if (out_path(path, sizeof path, dir, name) ||
        strlen(path) + 5 >= sizeof path) return -1;
    strcat(path, ".csv");
    text = read_file(path, &len);
    if (!text) return 1; /* condition not run */
    for (line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        long g, e;
        double b;
        const char *q = line;
        int field;
        if (sscanf(line, "%ld,%ld,%lf", &g, &e, &b) != 3) continue;
        /* elapsed_s, the 15th field: the optimiser's own clock, kept across resumes */
        for (field = 1; field < 15 && q; field++) {
            q = strchr(q, ',');
            if (q) q++;
        }
        if (q) elapsed = strtod(q, NULL);
        if (nb == cap) {
            double *nbuf;
            cap = cap ? 2 * cap : 1024;
            nbuf = realloc(bests, (size_t)cap * sizeof *nbuf);
            if (!nbuf) break;
            bests = nbuf;
        }
        bests[nb++] = b;
        if (!(b >= best)) best_gen = g; /* new best (or first) */
        best = b;
        gens = g;
        evals = e;
    }
    free(text);
    if (nb == 0) {
        free(bests);
        return 1;
    }
    /* the .time file has one line per (resumed) run of the condition */
    if (!out_path(path, sizeof path, dir, name) && strlen(path) + 6 < sizeof path) {
        strcat(path, ".time");
        text = read_file(path, &len);
        if (text) {
            char *p = text;
            for (;;) {
                char *end;
                double v = strtod(p, &end);
                if (end == p) break;
                wall += v;
                have_wall = 1;
                p = end;
            }
            free(text);
        }
    }
    if (!out_path(path, sizeof path, dir, name) && strlen(path) + 5 < sizeof path) {
        strcat(path, ".out");
        text = read_file(path, &len);
        if (text) {
            char *first = text;
            save = NULL;
            for (line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
                if (line == first) snprintf(head, sizeof head, "%s", line);
                if (!strncmp(line, "start: ", 7) && strlen(head) + strlen(line) + 3 < sizeof head) {
                    strcat(head, "; ");
                    strcat(head, line);
                }
                if (!strncmp(line, "stop: ", 6)) {
                    char *paren = strstr(line, " (generation");
                    if (paren) *paren = '\0';
                    snprintf(stop, sizeof stop, "%s", line + 6);
                }
            }
            free(text);
        }
    }
    if (!stop[0]) snprintf(stop, sizeof stop, "not finished when summarised");
    k = nb > WINDOW_GENS ? nb - 1 - WINDOW_GENS : 0;
    printf("run %s %s %ld %ld %.10g %ld %.10g ", name, start, gens, evals, best, best_gen,
           bests[k]);
    if (have_wall) printf("%.0f", wall);
    else if (elapsed >= 0.0) printf("%.0f", elapsed); /* not finished: the log's clock */
    else printf("-");
    printf(" %s\n", stop);
    if (head[0]) printf("log %s %s\n", name, head);
    free(bests);
    return 0;
}

static int summarise_runs(const char *dir)
{
    int i, found = 0;
    printf("# experiments record: `results --summarise-runs %s` (docs/experiments.md)\n"
           "# run NAME START GENERATIONS EVALUATIONS BEST BEST_GEN BEST_%d_GENS_BEFORE_END "
           "WALL_S STOP\n", dir, WINDOW_GENS);
    for (i = 0; i < NCHAIN; i++) {
        int st = summarise_one(dir, chain[i].name, chain[i].start);
        if (st < 0) return -1;
        found += st == 0;
    }
    if (!found) {
        fprintf(stderr, "results: no NAME.csv of the chains in %s\n", dir);
        return -1;
    }
    return 0;
}

/* ------------------------------------------------ reading a record */

static int read_runs(const char *path, run_record *r, int *n)
{
    size_t len;
    char *text = read_file(path, &len), *line, *save = NULL;
    int lineno = 0;
    *n = 0;
    if (!text) return -1;
    for (line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        char name[NAME_CAP];
        int used = 0, i;
        lineno++;
        if (!strncmp(line, "log ", 4) && sscanf(line + 4, "%47s %n", name, &used) == 1) {
            for (i = 0; i < *n; i++)
                if (!strcmp(r[i].name, name))
                    snprintf(r[i].log, sizeof r[i].log, "%s", line + 4 + used);
            continue;
        }
        if (strncmp(line, "run ", 4)) continue;
        if (*n >= MAX_RUNS) break;
        {
            run_record *q = &r[*n];
            char wall[32];
            memset(q, 0, sizeof *q);
            if (sscanf(line + 4, "%47s %47s %ld %ld %lf %ld %lf %31s %n", q->name, q->start,
                       &q->gens, &q->evals, &q->best, &q->best_gen, &q->best_window, wall,
                       &used) < 8) {
                fprintf(stderr, "results: %s: line %d: bad run line\n", path, lineno);
                continue;
            }
            q->wall = -1.0;
            if (strcmp(wall, "-")) q->wall = strtod(wall, NULL);
            snprintf(q->stop, sizeof q->stop, "%s", used ? line + 4 + used : "");
            (*n)++;
        }
    }
    free(text);
    return 0;
}

/* ------------------------------------------------------ the page */

static void fmt_wall(double s, char *buf, size_t cap)
{
    if (s < 0.0) snprintf(buf, cap, "unknown");
    else if (s < 3600.0) snprintf(buf, cap, "%.0f min", s / 60.0);
    else snprintf(buf, cap, "%.0f h %02.0f min", floor(s / 3600.0), fmod(s, 3600.0) / 60.0);
}

static int write_experiments(const char *path, const char *runs, const condition *c, int n)
{
    FILE *f = fopen(path, "w");
    run_record *r = calloc(MAX_RUNS, sizeof *r);
    int nr = 0, i, j, have = 0;
    double total = 0.0;
    if (!f || !r) {
        if (f) fclose(f);
        free(r);
        return -1;
    }
    if (runs && read_runs(runs, r, &nr) == 0) have = 1;
    else if (runs) fprintf(stderr, "results: cannot read %s: %s\n", runs, strerror(errno));
    fprintf(f, "# Experiments: how the load and incline gaits were found\n\n"
            "<!-- GENERATED by examples/results.c (make results); do not edit: the numbers come "
            "from the record %s. -->\n\n"
            "> **Generated** by `make results` (`examples/results.c`). The method below is fixed "
            "text; the table is %s.\n\n", have ? runs : "(none given)",
            have ? "read from the lead's record of the runs" : "**a placeholder: no record of "
            "the runs was given** (see \"Filling in the record\")");
    fprintf(f, "## Method\n\n"
            "- **Conditions** (Dorn et al. 2015, Methods): level walking with backpack loads of "
            "8, 16, 24 and 32 kg (10-40 %% of the 80 kg body; model.md sec. 3) and unloaded "
            "walking up inclines of 5, 10, 15 and 20\u00b0, all with the 1.5 m/s target, plus "
            "the level unloaded gait they start from (`gait_params_default`, docs/walking.md).\n"
            "- **Chains.** As in the paper, each condition is optimised from the previous one's "
            "solution: level -> load8 -> load16 -> load24 -> load32 and level -> incline5 -> "
            "incline10 -> incline15 -> incline20 (`examples/reproduce.sh`, `make reproduce`; "
            "the two chains run at once, one core each).\n"
            "- **Search.** CMA-ES (`examples/optimize.c`, docs/optimize.md) over the design "
            "variables, one thread per chain. The defaults of examples/reproduce.sh are a "
            "population of 16, an initial step of 0.03 of each variable's range (`--sigma-rel`) "
            "and at most 600 generations; the optimiser's header line per run (below) says what "
            "was used.\n"
            "- **Stop rule.** With the defaults of examples/reproduce.sh, a condition stops once "
            "its best objective has not improved by more than a relative 1e-4 for 100 "
            "generations (`--patience 100 --patience-tol 1e-4`), or at the generation cap; the "
            "column \"stop\" gives the rule that ended each run. The paper stopped "
            "after about %d generations without improvement; the shorter patience is a choice "
            "for this machine. The column \"last %d gens\" shows how flat the end was: the "
            "relative improvement of the best over the last %d generations.\n"
            "- **Same objective everywhere.** Every condition is scored by the same objective "
            "with the same weights, R = 500000 J_fail + 50 J_vel + 25 J_head + J_effort "
            "(model.md sec. 11; J_effort per kg of body + load), 10 s simulated, target speed "
            "1.5 m/s, default integrator settings. Only the environment (incline, load) and the "
            "starting vector change between conditions; nothing else is tuned per condition.\n"
            "- **Presets.** The best vector of each condition is shipped as a library preset "
            "(`gait_preset`, src/presets.c); docs/results.md evaluates them.\n\n",
            DORN_PATIENCE_GENERATIONS, WINDOW_GENS, WINDOW_GENS);

    fprintf(f, "## The runs\n\n<!-- table: runs -->\n"
            "| condition | started from | generations | evaluations | best objective (generation) "
            "| last %d gens | wall time | stop | preset objective now |\n"
            "|---|---|---|---|---|---|---|---|---|\n", WINDOW_GENS);
    for (i = 0; i < NCHAIN; i++) {
        const run_record *q = NULL;
        const condition *p = NULL;
        char w[48], po[64];
        double rel;
        for (j = 0; j < nr; j++)
            if (!strcmp(r[j].name, chain[i].name)) q = &r[j];
        for (j = 0; j < n; j++)
            if (!strcmp(c[j].name, chain[i].name) && c[j].evaluated) p = &c[j];
        if (p) {
            int same = q && fabs(p->res.objective - q->best) <= 1e-9 * fabs(q->best);
            snprintf(po, sizeof po, "%.6g%s", p->res.objective,
                     q ? (same ? " (= best)" : " (differs from best)") : "");
        } else snprintf(po, sizeof po, "no such preset");
        if (!q) {
            fprintf(f, "| %s | %s | **TO FILL** | **TO FILL** | **TO FILL** | **TO FILL** | "
                    "**TO FILL** | **TO FILL** | %s |\n", chain[i].name, chain[i].start, po);
            continue;
        }
        fmt_wall(q->wall, w, sizeof w);
        if (q->wall > 0.0) total += q->wall;
        rel = q->best_window != 0.0 ? 100.0 * (q->best_window - q->best) / fabs(q->best_window)
                                    : 0.0;
        fprintf(f, "| %s | %s | %ld | %ld | %.6g (%ld) | %.*g %% | %s | %s | %s |\n", q->name,
                q->start, q->gens, q->evals, q->best, q->best_gen, rel >= 1.0 ? 3 : 2, rel, w,
                q->stop, po);
    }
    fprintf(f, "\n");
    if (have) {
        char w[48];
        fmt_wall(total, w, sizeof w);
        fprintf(f, "Total wall time of the runs with a known time: %s (the two chains ran at "
                "the same time, so the elapsed time is about the longer chain's). \"Preset "
                "objective now\": the shipped preset evaluated by this program at its own "
                "environment%s; \"= best\" if it is the run's best to 9 digits.\n\n", w,
                n && c[0].env.duration != 10.0 ? " (at a shortened duration, so not comparable)"
                : "");
        fprintf(f, "Optimiser header lines:\n\n");
        for (j = 0; j < nr; j++)
            if (r[j].log[0]) fprintf(f, "- %s: `%s`\n", r[j].name, r[j].log);
        fprintf(f, "\n");
    }
    fprintf(f, "## Filling in the record\n\n"
            "After `make reproduce` (or `examples/reproduce.sh` with OUT=DIR):\n\n"
            "```sh\nbuild/results --summarise-runs build/reproduce > docs/experiments.txt\n"
            "make results     # reads docs/experiments.txt if it exists\n```\n\n"
            "`--summarise-runs` reads NAME.csv (the optimiser's log), NAME.time (wall seconds, "
            "one line per resumed run) and NAME.out (the stop reason) of each condition. The "
            "wall times are this machine's; see docs/performance.md for its speed.\n");
    free(r);
    return fclose(f) ? -1 : 0;
}

#endif /* GAIT_EXAMPLES_RESULTS_EXPERIMENTS_H */
