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
 *   cmd NAME COMMAND...                     (the optimiser's reproduce line)
 *   polish NAME GENERATIONS EVALUATIONS BEST STOP...  (reproduce.sh's DOPRI5
 *                                           polish, when the search's best needed one)
 *
 * BEST is the best objective, reached at generation BEST_GEN; BEST_WINDOW the
 * best WINDOW_GENS generations before the last (how flat the end was); WALL_S
 * the wall time in seconds (NAME.time, else the log's elapsed_s; "-" if
 * unknown); STOP the optimiser's stop reason.
 * Included once, by results.c (uses its condition type and helpers).
 */
#ifndef GAIT_EXAMPLES_RESULTS_EXPERIMENTS_H
#define GAIT_EXAMPLES_RESULTS_EXPERIMENTS_H

#define WINDOW_GENS 60
#define MAX_RUNS 32

/* The stages of examples/reproduce.sh's chains, in order. Within one chain
 * (same id) each stage starts from the one before it that was run (the first
 * from the level gait); "paper" marks the paper's conditions, which the runs
 * table always lists (intermediate incline stages, the downhill chain and the
 * other speeds appear only once run). */
static const struct {
    const char *name;
    int id, paper;
} chain[] = {
    {"load8", 0, 1}, {"load16", 0, 1}, {"load24", 0, 1}, {"load32", 0, 1},
    {"incline5", 1, 1}, {"incline7.5", 1, 0}, {"incline8.75", 1, 0}, {"incline10", 1, 1},
    {"incline12.5", 1, 0}, {"incline13.75", 1, 0}, {"incline15", 1, 1}, {"incline16.25", 1, 0},
    {"incline17.5", 1, 0}, {"incline18.75", 1, 0}, {"incline20", 1, 1},
    {"decline5", 2, 0}, {"decline10", 2, 0},
    {"speed1.2", 3, 0}, {"speed0.85", 4, 0}, {"speed1.96", 5, 0},
};
#define NCHAIN ((int)(sizeof chain / sizeof chain[0]))

typedef struct run_record {
    char name[NAME_CAP], start[NAME_CAP];
    long gens, evals, best_gen;
    double best, best_window, wall;   /* wall < 0: unknown */
    char stop[200];
    char cmd[600];                    /* the optimiser's own reproduce line */
    long polish_gens;                 /* DOPRI5 polish: 0 none */
    double polish_best;
    char polish_stop[200];
} run_record;

/* ------------------------------------------ --summarise-runs DIR */

/* What one optimiser run left behind: its log (STEM.csv) and its terminal
 * output (STEM.out). */
typedef struct run_files {
    long gens, evals, best_gen;
    double best, best_window, elapsed; /* elapsed < 0: unknown */
    char stop[200], cmd[600];
} run_files;

/* Reads DIR/STEM.csv and DIR/STEM.out into rf. Returns 0, 1 (no log) or -1. */
static int read_run_files(const char *dir, const char *stem, run_files *rf)
{
    char path[PATH_CAP], *text, *line, *save = NULL;
    double *bests = NULL;
    long nb = 0, cap = 0;
    int have_out = 0;
    size_t len;
    memset(rf, 0, sizeof *rf);
    rf->best = NAN;
    rf->elapsed = -1.0;
    if (out_path(path, sizeof path, dir, stem) || strlen(path) + 5 >= sizeof path) return -1;
    strcat(path, ".csv");
    text = tk_read_file(path, 0, &len);
    if (!text) return 1;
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
        if (q) rf->elapsed = strtod(q, NULL);
        if (nb == cap) {
            double *nbuf;
            cap = cap ? 2 * cap : 1024;
            nbuf = realloc(bests, (size_t)cap * sizeof *nbuf);
            if (!nbuf) break;
            bests = nbuf;
        }
        bests[nb++] = b;
        /* a new best (or the first); with --speed-band the best's objective
         * may also rise (a walker in the band ranks ahead of one outside) */
        if (b != rf->best) rf->best_gen = g;
        rf->best = b;
        rf->gens = g;
        rf->evals = e;
    }
    free(text);
    if (nb == 0) {
        free(bests);
        return 1;
    }
    rf->best_window = bests[nb > WINDOW_GENS ? nb - 1 - WINDOW_GENS : 0];
    free(bests);
    /* the stop reason (the last one, after resumes) and the reproduce line */
    if (!out_path(path, sizeof path, dir, stem) && strlen(path) + 5 < sizeof path) {
        strcat(path, ".out");
        text = tk_read_file(path, 0, &len);
        have_out = text != NULL;
        if (text) {
            save = NULL;
            for (line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
                if (!strncmp(line, "stop: ", 6)) {
                    char *paren = strstr(line, " (generation");
                    if (paren) *paren = '\0';
                    snprintf(rf->stop, sizeof rf->stop, "%s", line + 6);
                }
                if (!strncmp(line, "reproduce", 9) && !rf->cmd[0] && strstr(line, ": "))
                    snprintf(rf->cmd, sizeof rf->cmd, "%s", strstr(line, ": ") + 2);
            }
            free(text);
        }
    }
    if (!rf->stop[0])
        snprintf(rf->stop, sizeof rf->stop, "%s", have_out ? "not finished when summarised"
                                                           : "unknown (no .out file)");
    return 0;
}

static int summarise_one(const char *dir, const char *name, const char *start)
{
    char path[PATH_CAP], stem[NAME_CAP + 8], *text;
    double wall = 0.0;
    int have_wall = 0, st;
    size_t len;
    run_files rf, pf;
    st = read_run_files(dir, name, &rf);
    if (st) return st;
    /* the .time file has one line per (resumed) run of the condition */
    if (!out_path(path, sizeof path, dir, name) && strlen(path) + 6 < sizeof path) {
        strcat(path, ".time");
        text = tk_read_file(path, 0, &len);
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
    printf("run %s %s %ld %ld %.10g %ld %.10g ", name, start, rf.gens, rf.evals, rf.best,
           rf.best_gen, rf.best_window);
    if (have_wall) printf("%.0f", wall);
    else if (rf.elapsed >= 0.0) printf("%.0f", rf.elapsed); /* not finished: the log's clock */
    else printf("-");
    printf(" %s\n", rf.stop);
    if (rf.cmd[0]) printf("cmd %s %s\n", name, rf.cmd);
    /* examples/reproduce.sh's DOPRI5 polish, if the search's best needed one */
    snprintf(stem, sizeof stem, "%s.polish", name);
    if (read_run_files(dir, stem, &pf) == 0)
        printf("polish %s %ld %ld %.10g %s\n", name, pf.gens, pf.evals, pf.best, pf.stop);
    return 0;
}

static int summarise_runs(const char *dir)
{
    int i, found = 0;
    const char *prev[8] = {NULL};
    printf("# experiments record: `results --summarise-runs %s` (docs/experiments.md)\n"
           "# run NAME START GENERATIONS EVALUATIONS BEST BEST_GEN BEST_%d_GENS_BEFORE_END "
           "WALL_S STOP\n", dir, WINDOW_GENS);
    for (i = 0; i < NCHAIN; i++) {
        int id = chain[i].id;
        int st = summarise_one(dir, chain[i].name, prev[id] ? prev[id] : "level");
        if (st < 0) return -1;
        if (st == 0) {
            found++;
            prev[id] = chain[i].name;
        }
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
    char *text = tk_read_file(path, 0, &len), *line, *save = NULL;
    int lineno = 0;
    *n = 0;
    if (!text) return -1;
    for (line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        char name[NAME_CAP];
        int used = 0, i;
        lineno++;
        if (!strncmp(line, "cmd ", 4) && sscanf(line + 4, "%47s %n", name, &used) == 1) {
            for (i = 0; i < *n; i++)
                if (!strcmp(r[i].name, name))
                    snprintf(r[i].cmd, sizeof r[i].cmd, "%s", line + 4 + used);
            continue;
        }
        if (!strncmp(line, "polish ", 7)) {
            long g, e;
            double b;
            if (sscanf(line + 7, "%47s %ld %ld %lf %n", name, &g, &e, &b, &used) < 4) {
                fprintf(stderr, "results: %s: line %d: bad polish line\n", path, lineno);
                continue;
            }
            for (i = 0; i < *n; i++)
                if (!strcmp(r[i].name, name)) {
                    r[i].polish_gens = g > 0 ? g : 1;
                    r[i].polish_best = b;
                    snprintf(r[i].polish_stop, sizeof r[i].polish_stop, "%s",
                             used ? line + 7 + used : "");
                }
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
    run_record *r = calloc(MAX_RUNS, sizeof *r);
    FILE *f = r ? out_open(path) : NULL; /* results.c's outputs */
    int nr = 0, i, j, have = 0;
    double total = 0.0;
    if (!f) {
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
            "the level unloaded gait they start from: the default of the time, "
            "`docs/runs/level/root.txt` (R 2.898; `START` of examples/reproduce.sh), not the "
            "current default that the issue-14 search found later (docs/walking.md).\n"
            "- **Chains.** As in the paper, each condition is optimised from the previous one's "
            "solution: level -> load8 -> load16 -> load24 -> load32 and level -> incline5 -> "
            "incline10 -> incline15 -> incline20 (`examples/reproduce.sh`, `make reproduce`; "
            "the two chains run at once, one core each). Where a 5\u00b0 step was too large "
            "for the search, intermediate stages were inserted, 5 -> 7.5 -> 8.75 -> 10 -> 12.5 "
            "-> 13.75 -> 15 -> ... (a homotopy in the incline; `INCLINES` of examples/reproduce.sh): they are "
            "ordinary conditions of the chain and are listed in the table below, but only the "
            "paper's conditions are presets.\n");
    fprintf(f, "- **Model version 2 (issue 29).** The loads of the table were found again under model "
            "version 2 (the anthropometric foot; model.md's opening note) as the same chain from "
            "the shipped version-2 level gait, by `docs/runs/ensemble/run_chains.sh loads`: two "
            "searches per load with the ensemble's level recipe (population 16, sigma-rel 0.02, "
            "at most 150 generations, patience 60, every candidate continued to 30 s, the best "
            "verified by fresh 120 s runs; each row's command below), the lowest verified R "
            "shipped (docs/ensemble.md has both searches of each load). The inclines, the "
            "descents and the speed runs are still version 1's, found as described here.\n"
            "- **Beyond the paper** (`make reproduce-beyond`): downhill walking at -5 and "
            "-10\u00b0, chained from the level gait, and the level gait at the target speeds "
            "of Bovi 2011's other tasks (1.2, 0.85 and 1.96 m/s), each from the level gait and "
            "ranked with its own speed band (target +/- 0.05 m/s); listed once run.\n"
            "- **Same objective everywhere.** Every condition is scored by the same objective "
            "with the same weights, R = 500000 J_fail + 50 J_vel + 25 J_head + J_effort "
            "(model.md sec. 11; J_effort per kg of body + load), 10 s simulated, target speed "
            "1.5 m/s. Only the environment (incline, load) and the starting vector change "
            "between conditions; nothing else is tuned per condition.\n"
            "- **Search** (the defaults of examples/reproduce.sh; each run's own command is "
            "listed below). CMA-ES (`examples/optimize.c`, docs/optimize.md), population 16, "
            "initial step 0.03 of each variable's range (`--sigma-rel`), one thread per chain. "
            "It simulates with the RKC integrator at rtol 1e-4 (`--env integrator=rkc --env "
            "rtol=1e-4`, about 4x fewer derivative calls than DOPRI5 at the same accuracy; "
            "docs/performance.md), and ranks with `--speed-band 1.45:1.55`: a walker outside "
            "the paper's speed band ranks behind every walker inside it, and a faller behind "
            "every walker. The band orders candidates; it does not change R.\n"
            "- **Stop rule.** A condition stops once its best has not improved by more than a "
            "relative 1e-4 for 60 generations (`--patience 60 --patience-tol 1e-4`), or at the "
            "generation cap (250 by default; each run's own cap is in its command); the column \"stop\" gives the rule that ended each run. The "
            "paper stopped after about %d generations without improvement; the shorter "
            "patience is a choice for this machine. The column \"last %d gens\" shows how flat "
            "the end was: the relative change of the best over the last %d generations (it "
            "can be negative when the speed band reorders the best).\n"
            "- **Verification.** Each condition's best is re-evaluated with gait_eval's "
            "default integrator (DOPRI5, rtol 1e-5), the one the presets and docs/results.md "
            "use. If it falls there or leaves the band, a short DOPRI5 polish (sigma-rel 0.01, "
            "at most 60 generations, patience 20) from it finds a nearby vector that walks "
            "under both; that vector is the condition's result (column \"DOPRI5 polish\").\n"
            "- **Presets.** The result of each condition is shipped as a library preset "
            "(`gait_preset`, src/presets.c); docs/results.md evaluates them.\n\n",
            DORN_PATIENCE_GENERATIONS, WINDOW_GENS, WINDOW_GENS);

    fprintf(f, "## The runs\n\n<!-- table: runs -->\n"
            "| condition | started from | generations | evaluations | best objective (generation) "
            "| last %d gens | stop | DOPRI5 polish | wall time | objective now (DOPRI5) |\n"
            "|---|---|---|---|---|---|---|---|---|---|\n", WINDOW_GENS);
    for (i = 0; i < NCHAIN; i++) {
        const run_record *q = NULL;
        const condition *p = NULL;
        char w[48], po[64], pol[260];
        double rel;
        for (j = 0; j < nr; j++)
            if (!strcmp(r[j].name, chain[i].name)) q = &r[j];
        if (!q && !chain[i].paper) continue;
        for (j = 0; j < n; j++)
            if (!strcmp(c[j].name, chain[i].name) && c[j].evaluated) p = &c[j];
        if (p) {
            double ref = q && q->polish_gens ? q->polish_best : q ? q->best : 0.0;
            int same = q && fabs(p->res.objective - ref) <= 1e-9 * fabs(ref);
            snprintf(po, sizeof po, "%.6g%s", p->res.objective, same ? " (= best)" : "");
        } else snprintf(po, sizeof po, "not evaluated");
        if (!q) {
            fprintf(f, "| %s | - | **TO FILL** | **TO FILL** | **TO FILL** | **TO FILL** | "
                    "**TO FILL** | **TO FILL** | **TO FILL** | %s |\n", chain[i].name, po);
            continue;
        }
        fmt_wall(q->wall, w, sizeof w);
        if (q->wall > 0.0) total += q->wall;
        rel = q->best_window != 0.0 ? 100.0 * (q->best_window - q->best) / fabs(q->best_window)
                                    : 0.0;
        if (q->polish_gens)
            snprintf(pol, sizeof pol, "%ld gens, best %.6g (%s)", q->polish_gens, q->polish_best,
                     q->polish_stop);
        else snprintf(pol, sizeof pol, "none");
        fprintf(f, "| %s | %s | %ld | %ld | %.6g (%ld) | %.*g %% | %s | %s | %s | %s |\n",
                q->name, q->start, q->gens, q->evals, q->best, q->best_gen,
                fabs(rel) >= 1.0 ? 3 : 2, rel, q->stop, pol, w, po);
    }
    fprintf(f, "\n");
    if (have) {
        char w[48];
        fmt_wall(total, w, sizeof w);
        fprintf(f, "Total wall time of the runs with a known time: %s (the two chains ran at "
                "the same time, so the elapsed time is about the longer chain's). \"Objective "
                "now\": the condition of that name evaluated by this program at its own "
                "environment (DOPRI5)%s; \"= best\" if it equals the run's result (the "
                "polish's best, else the search's) to 9 digits; the search's own objectives are "
                "under RKC, so they differ slightly.\n\n", w,
                n && c[0].env.duration != 10.0 ? " (at a shortened duration, so not comparable)"
                : "");
        fprintf(f, "The optimiser's command of each search (its \"reproduce\" line):\n\n");
        for (j = 0; j < nr; j++)
            if (r[j].cmd[0]) fprintf(f, "- %s: `%s`\n", r[j].name, r[j].cmd);
        fprintf(f, "\n");
    }
    fprintf(f, "## Filling in the record\n\n"
            "After `make reproduce` (or `examples/reproduce.sh` with OUT=DIR):\n\n"
            "```sh\nbuild/results --summarise-runs build/reproduce > docs/experiments.txt\n"
            "make results     # reads docs/experiments.txt if it exists\n```\n\n"
            "`--summarise-runs` reads NAME.csv (the optimiser's log), NAME.time (wall seconds, "
            "one line per resumed run; the polish included), NAME.out (the stop reason and "
            "the command) and NAME.polish.csv / .out of each condition. The "
            "wall times are this machine's; see docs/performance.md for its speed.\n");
    free(r);
    return out_close(f) ? -1 : 0;
}

#endif /* GAIT_EXAMPLES_RESULTS_EXPERIMENTS_H */
