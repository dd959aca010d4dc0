/*
 * optimize.c - tune the 74 design variables of gait with CMA-ES.
 *
 * The engine is a (mu/mu_w, lambda)-CMA-ES with full covariance matrix,
 * rank-one and rank-mu updates (with the negative "active" weights),
 * cumulative step-size adaptation and the default strategy parameters of
 * Table 1 of
 *
 *   N. Hansen, "The CMA Evolution Strategy: A Tutorial", 2016,
 *   arXiv:1604.00772,
 *
 * in examples/cmaes.h (its ask / tell interface, the bound penalty, the
 * Jacobi eigensolver, the stop tests and the random numbers; reusable on any
 * objective, tested by tests/test_cmaes.c). This file is the problem around
 * it: the scaled design vector, the objective and its ranking key, the
 * evaluation back-ends, restarts, checkpoints, logs, --verify and the
 * command line. Candidates are sampled in the main thread and
 * evaluated by gait_eval() on T POSIX threads; since every gait_eval is
 * deterministic and results are stored by candidate index, a run depends on
 * the seed only, never on the thread count. A checkpoint (hex floats) written
 * every generation resumes a run bit for bit.
 *
 * Compiled with -DGAIT_MPI (and mpicc) the same program is build/optimize-mpi:
 * rank 0 runs everything above and every rank evaluates part of each
 * population (the "MPI back-end" below, docs/cluster.md); results are
 * stored by candidate index as with threads, so the run is bit-identical to
 * the threaded one for any number of ranks.
 *
 * With --restarts it is IPOP-CMA-ES (A. Auger, N. Hansen, "A Restart CMA
 * Evolution Strategy With Increasing Population Size", CEC 2005): when a run
 * ends by one of its stop rules (--gens, step-size collapse, condition
 * number, --patience, flat fitness), a new run starts from the initial
 * distribution (around the start, or the best so far with --restart-from
 * best) with the population multiplied by --ipop-factor. The stop rules are
 * evaluated from the checkpointed state at the top of each generation, so a
 * resumed search restarts exactly where an uninterrupted one does.
 *
 * With --co-opt FIELD:LO:HI (or --device-vars KIND for a device's fields)
 * numeric fields of the model are searched with the design variables
 * (issue 31): a candidate is the design vector followed by those fields,
 * each candidate's model the search's with them set; the best's model is
 * written beside --out (and --verify) as FILE.model, and the checkpoint
 * (version 11) keeps the fields and bounds.
 *
 * See docs/optimize.md for the options, the scaling of the variables, the
 * bound handling and example commands.
 *
 * Build (once the library exists), e.g.:
 *   cc -std=c99 -O2 -pthread -I. examples/optimize.c <library objects> -lm
 * and for MPI (make mpi):
 *   mpicc -std=c99 -O2 -pthread -DGAIT_MPI -I. examples/optimize.c <library objects> -lm
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "gait.h"
#include "env_error.h"
#include "budget.h"
#include "cmaes.h" /* the CMA-ES engine: ask, tell, stop tests, the RNG */
#include "gaitcycle.h"       /* --track: the mean gait cycle of a candidate */
#include "data/bovi2011_medium.h" /* --track: the experimental means and SDs it tracks */
#include "outfile.h"
#include "terrain_opt.h"     /* --terrain */
#include "toolkit.h"

#ifdef GAIT_MPI
#include <mpi.h>
#define DEFAULT_THREADS 1 /* per rank: one rank per core is the usual layout */
#define THREADS_HELP "evaluation threads per MPI rank (default 1)"
#else
#define DEFAULT_THREADS 2
#define THREADS_HELP "evaluation threads (default 2)"
#endif

/* The name messages start with: "optimize" run by itself, or what the gait front
 * end passes in $GAIT_PROGNAME (the verb as the user typed it, e.g. "gait
 * optimize"), so that a message names the command the user ran. */
static const char *prog = "optimize";
static void set_prog(void)
{
    const char *p = getenv("GAIT_PROGNAME");
    if (p && *p) prog = p;
}

#define OPT_PI 3.14159265358979323846
/* The initial joint rates qdot(0) (9 variables: x, y, lean, hip/knee/ankle
 * right and left) occupy these indices of the design vector. */
#define QD0_FIRST 65
#define QD0_LAST 73
#define CKPT_MAGIC "gait-optimize-checkpoint"
#define CKPT_VERSION 14 /* 14: the count of generations whose active update may differ; 13: a robust search verifies by its key; 12: --robust; 11: --co-opt; 10: --track; 9: early rejection; 8: --verify-horizon by fresh runs; 7: --model;
                          6: --horizon; 3: the integrator; 4: restarts (IPOP), the speed band; 5: --verify;
                          1-13 are still read */
#define COND_MAX 1e14  /* stop a run when the condition number of C exceeds this */

/* ================================================================== options */

enum { TRACK_ANGLES = 1, TRACK_ALL = 2 }; /* --track */

/* Robust search (--robust K; docs/optimize.md, "Robust gaits"): each
 * candidate is scored by the mean of the paper's objective over K scenarios
 * of a fixed set drawn from --robust-seed: scenario 0 is the condition itself
 * (the plane, with --horizon as usual), scenario k >= 1 adds one disturbance,
 * of kind (k - 1) mod 7: rough ground of amplitude `rough` (cells of 0.25 m
 * from 1 m), a step down and a step up of `step` at 3-9 m, a 0.1 s push of
 * `push` N forward and backward at 2-8 s, every F_max x (1 - fmax) and
 * x (1 + fmax). Positions, times and rough seeds are drawn per scenario from
 * the seed, the same for every candidate and generation. */
#define ROBUST_MAX 32
typedef struct robust {
    int k;                       /* 0: off */
    unsigned long seed;
    double rough, step, push, fmax;
} robust;

/* Co-optimisation (--co-opt, --device-vars; docs/optimize.md,
 * "Co-optimisation"): numeric fields of the model (gait_spec, by their text
 * names) appended to the design vector, each searched in [lo, hi]. A
 * candidate is NX doubles: the GAIT_NPARAM design variables, then the
 * co.n model fields (the rest unused). Plain data, so that it goes to the
 * MPI ranks as bytes. */
#define COOPT_MAX 8
#define COOPT_NAME 48
#define NX (GAIT_NPARAM + COOPT_MAX)
typedef struct coopt {
    int n;
    char name[COOPT_MAX][COOPT_NAME];
    double lo[COOPT_MAX], hi[COOPT_MAX];
} coopt;

/* --device-vars KIND: each kind's fields with the documented bounds. */
static const struct device_var {
    const char *kind, *name;
    double lo, hi;
} device_vars[] = {
    {"phase", "exo_phase_peak", 0.0, 0.8},        /* N m/kg */
    {"phase", "exo_phase_peak_time", 40.0, 60.0}, /* % of the stride */
    {"phase", "exo_phase_rise", 10.0, 40.0},      /* % */
    {"phase", "exo_phase_fall", 5.0, 20.0},       /* % */
    {"emg", "exo_emg_gain", 0.0, 3.0},            /* N m/kg per unit activation */
    {"emg", "exo_emg_max", 0.1, 1.0},             /* N m/kg */
    {"clutch", "clutch_k", 0.0, 400.0},           /* N m/rad */
};

typedef struct options {
    /* the search (fixed for a run; taken from the checkpoint on --resume) */
    int from_default;        /* 1: --from default, 0: --from guess */
    char *start_file;        /* NULL: none */
    char *model_file;        /* --model: NULL for model.md's (gait_spec_default) */
    gait_spec spec;          /* the model, read from model_file */
    coopt co;                /* --co-opt / --device-vars: model fields searched too */
    int lambda;              /* 0: default 4 + floor(3 ln n) */
    double sigma_rel;
    uint64_t seed;
    int have_incline_deg;
    double incline_deg;      /* as given by --incline */
    gait_env env;
    char *terrain_arg;       /* --terrain as given (NULL: flat); its profile is
                                env.terrain, stored whole in the checkpoint */
    /* stopping and I/O (may be changed on --resume) */
    long gens;
    int have_target;
    double target;
    double tolx;
    long patience;               /* 0: off */
    double speed_lo, speed_hi;   /* --speed-band (m/s); both 0: off */
    double horizon;              /* --horizon (s): walkers must walk this long; 0: off */
    double verify_horizon;       /* --verify-horizon (s): the same for --verify (0: --horizon) */
    double verify_mult;          /* --verify-multiplier: the estimates must be below it (0: off) */
    int verify_each;             /* --verify-each: verify generation bests too (not stored) */
    int no_reject;               /* --no-reject: no early rejection (stored in the checkpoint) */
    int track;                   /* --track: 0 off, TRACK_ANGLES, TRACK_ALL (checkpointed) */
    robust rb;                   /* --robust (checkpointed) */
    double patience_tol;         /* relative improvement that counts */
    int tol_flat;                /* end a run after this many flat generations in a row (0: off) */
    int restarts;                /* IPOP restarts after the first run */
    long max_evals;              /* evaluation budget of the whole search (0: none) */
    double max_time;             /* --max-time: wall-clock s of this session (0: none; not in
                                    the checkpoint, as --threads) */
    double ipop_factor;          /* population growth per restart */
    int restart_from_best;       /* restart at the best so far (1) or at the start (0) */
    int threads;
    const char *out, *checkpoint, *resume, *log;
    const char *trace;       /* --trace FILE: the best so far every trace_every generations */
    long trace_every;
    const char *verify;          /* --verify FILE: the best that walks under gait_env_default's integrator */
    char *out_model, *verify_model; /* with --co-opt: the models of --out and --verify (FILE.model) */
    char *saved_out, *saved_log, *saved_verify; /* paths taken from a checkpoint (owned) */
    /* which search options were given (to warn about them on --resume) */
    int search_given;
    int gens_given, target_given, tolx_given;
    int horizon_given, verify_horizon_given, verify_mult_given;
    int patience_given, patience_tol_given, tol_flat_given, restarts_given, max_evals_given;
    int speed_band_given;
} options;

static void usage(FILE *f)
{
    fprintf(f,
"usage: optimize [options]\n"
"  CMA-ES over the free gait design variables (docs/optimize.md).\n"
"search (stored in the checkpoint):\n"
"  --from guess|default  base vector: gait_params_guess (default) or\n"
"                        gait_params_default\n"
"  --model FILE          the model's constants (gait model --show; docs/spec.md):\n"
"                        \"name value\" lines over model.md's; stored in the\n"
"                        checkpoint by name (re-read on --resume)\n"
"  --start FILE          parameter file (\"name value\" lines) applied on top\n"
"                        of the base vector; it is the start of the search\n"
"  --co-opt FIELD:LO:HI  search the model field FIELD (gait model --show) in\n"
"                        [LO, HI] with the design variables, from the model's\n"
"                        value (repeatable, up to 8 fields); --out FILE then\n"
"                        also writes FILE.model, --verify FILE FILE.model:\n"
"                        gait eval --model FILE.model --params FILE repeats it\n"
"  --device-vars KIND    --co-opt for a device kind's fields with the bounds of\n"
"                        docs/optimize.md: phase (exo_phase_peak 0-0.8 N m/kg,\n"
"                        _peak_time 40-60 %%, _rise 10-40 %%, _fall 5-20 %%), emg\n"
"                        (exo_emg_gain 0-3 N m/kg, exo_emg_max 0.1-1 N m/kg),\n"
"                        clutch (clutch_k 0-400 N m/rad)\n"
"  --pop N               population size lambda (default 4 + floor(3 ln n))\n"
"  --sigma-rel S         initial step, relative to each variable's typical\n"
"                        magnitude (default 0.05)\n"
"  --seed N              64-bit seed of the PRNG (default 1)\n"
"  --duration S          simulated time per evaluation, s (env default 10)\n"
"  --incline DEG         ground slope, degrees, uphill + (default 0)\n"
"  --load KG             backpack mass, kg (default 0)\n"
"  --speed V             target speed of J_vel, m/s (default 1.5)\n"
"  --env KEY=VALUE       set any gait_env field (gait_env_set; SI units)\n"
"  --terrain T           the ground's profile: flat, step:H@X, rough:A:L:SEED[:X0]\n"
"                        or file:PATH (docs/terrain.md); the profile itself is\n"
"                        stored in the checkpoint (a file is not read again)\n"
"stopping and output:\n"
"  --gens G              maximum generation number (default 1000)\n"
"  --target-objective X  stop once the best objective is <= X\n"
"  --tol-x X             stop once sigma*sqrt(max C_ii) < X (default 1e-9,\n"
"                        in normalised units)\n"
"  --patience P          stop once the best has not improved by more than\n"
"                        --patience-tol (relative) for P generations (0: off)\n"
"  --patience-tol T      relative improvement that resets --patience (1e-4)\n"
"  --tol-flat N          end a run after N flat-fitness generations in a row\n"
"                        (default 5; 0: off)\n"
""); /* two strings: C99 guarantees 4095 characters of a literal */
    fprintf(f,
"restarts (IPOP-CMA-ES, Auger & Hansen 2005):\n"
"  --restarts R          after a run ends by a stop rule (--gens, --tol-x,\n"
"                        condition, --patience, --tol-flat), start a new\n"
"                        one, up to R times (default 0: no restarts)\n"
"  --ipop-factor K       population of restart r: lambda * K^r (default 2)\n"
"  --restart-from start|best  mean of a new run: the start vector (default,\n"
"                        as in IPOP) or the best vector so far\n"
"  --max-evals N         evaluation budget of the whole search (0: none)\n"
"  --max-time S          wall-clock limit of this session, s (0: none): checked\n"
"                        between generations, so the search stops at the first\n"
"                        generation's end past S, its checkpoint consistent\n"
"                        (--resume continues it bit for bit); not stored\n"
"  --max-calls N         derivative calls of each candidate's run, the same as\n"
"                        --env max_evals=N (0, the default: 400000 per simulated\n"
"                        second); one too small to reach the duration, or that\n"
"                        stops the start vector, is refused\n"
"  --speed-band LO:HI    rank walkers whose mean speed is outside [LO, HI] m/s\n"
"                        behind those inside (a search constraint; the\n"
"                        objective itself is unchanged)\n"
"  --horizon S           continue every candidate that walks the duration to\n"
"                        S s (gait_sim_extend) and rank those that fall\n"
"                        before S behind those that walk it, the sooner the\n"
"                        further (a search constraint, as --speed-band; the\n"
"                        objective is the duration's; --verify checks it too)\n"
"  --verify-horizon S    --verify requires S s of walking instead: the run\n"
"                        continued to S s, then fresh runs of S s under DOPRI5\n"
"                        at rtol 1e-5 and 1e-7 and RKC at 1e-4 (the shortest)\n"
"  --verify-each         verify every generation's best that ranks ahead of the\n"
"                        verified best, not only new overall bests (takes no\n"
"                        value; give it again on --resume)\n"
"  --verify-multiplier X and then multiplier estimates below X (10 and 20 N\n"
"                        at rtol 1e-5, 10 N at 1e-7, within 0.1 of each other)\n"
"  --track angles|all    a tracking pre-search (docs/optimize.md, \"Tracking\"):\n"
"                        rank by the squared distance of the mean cycle's hip,\n"
"                        knee and ankle angles (all: and moments, GRF) from\n"
"                        Bovi 2011's medium-speed means in SDs, plus the\n"
"                        paper's fall and speed terms; only a start for a\n"
"                        search of the paper's objective\n"
"  --robust K            score each candidate by the mean objective over K\n"
"                        scenarios (2..32): the condition itself and K - 1\n"
"                        disturbed copies (rough ground, steps down and up,\n"
"                        pushes forward and back, F_max down and up), a fixed\n"
"                        set drawn from --robust-seed N (default 1); sizes\n"
"                        --robust-rough M (0.003), --robust-step M (0.015),\n"
"                        --robust-push N (100), --robust-fmax X (0.05); no\n"
"                        early rejection (docs/optimize.md, \"Robust gaits\")\n"
"  --no-reject           evaluate every candidate to its end (default: stop a\n"
"                        candidate once a proven lower bound of its rank key\n"
"                        exceeds the mu-th best key of the previous\n"
"                        generation; docs/optimize.md, \"Early rejection\")\n"
"  --threads T           " THREADS_HELP "\n"
);
    fprintf(f,
"  --out FILE            best vector (gait_params_format), rewritten\n"
"                        atomically whenever the best improves\n"
"  --verify FILE         re-evaluate every new best under gait_env_default's\n"
"                        integrator and tolerances (same condition) and keep\n"
"                        the best of those in FILE: the vector to ship when\n"
"                        the search runs with a faster integrator (e.g. RKC)\n"
"  --checkpoint FILE     state written atomically every generation\n"
"  --resume FILE         continue a run from its checkpoint\n"
"  --log FILE            CSV line per generation (appended on --resume)\n"
"  --trace FILE          append the best vector so far every --trace-every\n"
"                        generations (default 10) and at the stop, each under a\n"
"                        '# trace generation G' line (not stored in the\n"
"                        checkpoint: give it again with --resume)\n"
"  --trace-every N       generations between --trace entries\n"
"  --help                this text\n"
"Outputs are checked before the search (a link, a directory or a fifo is\n"
"refused; docs/cli.md, \"Output files\").\n"
"exit: 0 done, 2 bad option, environment or checkpoint, 3 a --start or\n"
"      --model file unreadable or invalid, an output that cannot be written\n"
"      or whose last write failed\n");
}

static int parse_long(const char *s, long *v)
{
    char *end;
    errno = 0;
    *v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE) return -1;
    return 0;
}

static int parse_u64(const char *s, uint64_t *v)
{
    char *end;
    unsigned long long u;
    if (*s == '-') return -1;
    errno = 0;
    u = strtoull(s, &end, 0);
    if (end == s || *end != '\0' || errno == ERANGE) return -1;
    *v = (uint64_t)u;
    return 0;
}

static void die(const char *fmt, const char *arg)
{
    fprintf(stderr, "%s: ", prog);
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n");
    exit(2);
}

static char *xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (!d) die("%s", "out of memory");
    memcpy(d, s, n);
    return d;
}

static void *xcalloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size);
    if (!p) die("%s", "out of memory");
    return p;
}

/* Appends a model field to the co-optimised ones (checked against the model
 * later, coopt_check). */
static void coopt_add(coopt *co, const char *name, double lo, double hi)
{
    int k;
    if (strlen(name) >= COOPT_NAME || !name[0]) die("--co-opt: bad field name '%s'", name);
    for (k = 0; k < co->n; k++)
        if (!strcmp(co->name[k], name)) die("--co-opt: field %s given twice", name);
    if (co->n >= COOPT_MAX) die("--co-opt: more than 8 fields (at %s)", name);
    if (!(lo < hi)) die("--co-opt: %s needs LO < HI", name);
    strcpy(co->name[co->n], name);
    co->lo[co->n] = lo;
    co->hi[co->n] = hi;
    co->n++;
}

/* --co-opt FIELD:LO:HI */
static void coopt_add_arg(coopt *co, const char *val)
{
    char name[COOPT_NAME], *e;
    const char *c1 = strchr(val, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    double lo, hi = 0.0;
    if (!c1 || !c2 || (size_t)(c1 - val) >= sizeof name) die("bad --co-opt '%s' (need FIELD:LO:HI)", val);
    memcpy(name, val, (size_t)(c1 - val));
    name[c1 - val] = '\0';
    lo = strtod(c1 + 1, &e);
    if (e != c2 || !isfinite(lo) || tk_number(c2 + 1, &hi)) die("bad --co-opt '%s' (need FIELD:LO:HI)", val);
    coopt_add(co, name, lo, hi);
}

static void parse_args(int argc, char **argv, options *o)
{
    int i;
    memset(o, 0, sizeof *o);
    o->sigma_rel = 0.05;
    o->seed = 1;
    o->gens = 1000;
    o->trace_every = 10;
    o->tolx = 1e-9;
    o->patience_tol = 1e-4;
    o->tol_flat = 5;
    o->ipop_factor = 2.0;
    o->rb.seed = 1;
    o->rb.rough = 0.003;
    o->rb.step = 0.015;
    o->rb.push = 100.0;
    o->rb.fmax = 0.05;
    o->threads = DEFAULT_THREADS;
    gait_env_default(&o->env);

    for (i = 1; i < argc; i++) {
        char namebuf[64];
        const char *name = argv[i], *val = NULL, *eq;
        double d;
        long l;
        if (!strcmp(name, "--help") || !strcmp(name, "-h")) {
            usage(stdout);
            exit(0);
        }
        if (!strcmp(name, "--verify-each")) { /* a flag: no value */
            o->verify_each = 1;
            continue;
        }
        if (!strcmp(name, "--no-reject")) { /* a flag: a search option (checkpointed) */
            o->no_reject = 1;
            o->search_given = 1;
            continue;
        }
        if (strncmp(name, "--", 2) != 0) die("unexpected argument '%s' (see --help)", name);
        eq = strchr(name, '=');
        if (eq && (size_t)(eq - name) < sizeof namebuf && strncmp(name, "--env", 5) != 0) {
            memcpy(namebuf, name, (size_t)(eq - name));
            namebuf[eq - name] = '\0';
            val = eq + 1;
            name = namebuf;
        } else if (eq && !strncmp(name, "--env=", 6)) {
            val = name + 6;
            name = "--env";
        } else {
            static const char *const known[] = {
                "--checkpoint", "--co-opt", "--device-vars", "--duration", "--env", "--from", "--gens",
                "--horizon", "--incline",
                "--ipop-factor", "--load", "--log", "--max-calls", "--max-evals", "--max-time",
                "--model", "--out", "--patience",
                "--patience-tol", "--pop", "--restart-from", "--restarts", "--resume", "--seed",
                "--sigma-rel", "--speed", "--speed-band", "--start", "--target-objective", "--terrain", "--threads",
                "--robust", "--robust-fmax", "--robust-push", "--robust-rough", "--robust-seed", "--robust-step",
                "--tol-flat", "--tol-x", "--trace", "--trace-every", "--track", "--verify", "--verify-horizon",
                "--verify-multiplier"};
            size_t kk;
            for (kk = 0; kk < sizeof known / sizeof known[0]; kk++)
                if (!strcmp(name, known[kk])) break;
            if (kk == sizeof known / sizeof known[0]) die("unknown option '%s' (see --help)", name);
            if (i + 1 >= argc) die("option %s needs a value", name);
            val = argv[++i];
        }

        if (!strcmp(name, "--from")) {
            if (!strcmp(val, "guess")) o->from_default = 0;
            else if (!strcmp(val, "default")) o->from_default = 1;
            else die("--from must be 'guess' or 'default', not '%s'", val);
            o->search_given = 1;
        } else if (!strcmp(name, "--model")) {
            free(o->model_file);
            o->model_file = xstrdup(val);
            o->search_given = 1;
        } else if (!strcmp(name, "--co-opt")) {
            coopt_add_arg(&o->co, val);
            o->search_given = 1;
        } else if (!strcmp(name, "--device-vars")) {
            size_t k;
            int found = 0;
            for (k = 0; k < sizeof device_vars / sizeof device_vars[0]; k++)
                if (!strcmp(device_vars[k].kind, val)) {
                    coopt_add(&o->co, device_vars[k].name, device_vars[k].lo, device_vars[k].hi);
                    found = 1;
                }
            if (!found) die("--device-vars must be phase, emg or clutch, not '%s'", val);
            o->search_given = 1;
        } else if (!strcmp(name, "--start")) {
            free(o->start_file);
            o->start_file = xstrdup(val);
            o->search_given = 1;
        } else if (!strcmp(name, "--pop")) {
            if (parse_long(val, &l) || l < 2 || l > 100000) die("bad --pop '%s' (need 2..100000)", val);
            o->lambda = (int)l;
            o->search_given = 1;
        } else if (!strcmp(name, "--sigma-rel")) {
            if (tk_number(val, &d) || !(d > 0)) die("bad --sigma-rel '%s'", val);
            o->sigma_rel = d;
            o->search_given = 1;
        } else if (!strcmp(name, "--seed")) {
            if (parse_u64(val, &o->seed)) die("bad --seed '%s'", val);
            o->search_given = 1;
        } else if (!strcmp(name, "--duration")) {
            if (tk_number(val, &d)) die("bad --duration '%s'", val);
            o->env.duration = d;
            o->search_given = 1;
        } else if (!strcmp(name, "--incline")) {
            if (tk_number(val, &d)) die("bad --incline '%s'", val);
            o->incline_deg = d;
            o->have_incline_deg = 1;
            o->env.incline = d * (OPT_PI / 180.0);
            o->search_given = 1;
        } else if (!strcmp(name, "--load")) {
            if (tk_number(val, &d)) die("bad --load '%s'", val);
            o->env.load = d;
            o->search_given = 1;
        } else if (!strcmp(name, "--speed")) {
            if (tk_number(val, &d)) die("bad --speed '%s'", val);
            o->env.target_speed = d;
            o->search_given = 1;
        } else if (!strcmp(name, "--env")) {
            char key[64];
            const char *e = strchr(val, '=');
            int st;
            if (!e || e == val || (size_t)(e - val) >= sizeof key) die("--env needs KEY=VALUE, not '%s'", val);
            memcpy(key, val, (size_t)(e - val));
            key[e - val] = '\0';
            st = gait_env_set(&o->env, key, e + 1);
            if (st != GAIT_OK) die("--env: cannot set '%s'", val);
            /* a device that fails is a test of a gait (gait eval), not a
             * search condition: the checkpoint and --verify do not carry it */
            if (!strcmp(key, "device_off_t") && o->env.device_off_t != 0.0)
                die("--env %s: the devices switched off mid-run is a test of a gait (gait eval --env "
                    "device_off_t=T), not a search condition", val);
            if (!strcmp(key, "incline")) o->have_incline_deg = 0;
            o->search_given = 1;
        } else if (!strcmp(name, "--terrain")) {
            int st = terrain_option(stderr, prog, val, &o->env.terrain);
            if (st != 0) exit(st);
            free(o->terrain_arg);
            o->terrain_arg = o->env.terrain.kind != GAIT_TERRAIN_FLAT ? xstrdup(val) : NULL;
            o->search_given = 1;
        } else if (!strcmp(name, "--gens")) {
            if (parse_long(val, &l) || l < 0) die("bad --gens '%s'", val);
            o->gens = l;
            o->gens_given = 1;
        } else if (!strcmp(name, "--target-objective")) {
            if (tk_number(val, &d)) die("bad --target-objective '%s'", val);
            o->target = d;
            o->have_target = 1;
            o->target_given = 1;
        } else if (!strcmp(name, "--tol-x")) {
            if (tk_number(val, &d) || d < 0) die("bad --tol-x '%s'", val);
            o->tolx = d;
            o->tolx_given = 1;
        } else if (!strcmp(name, "--patience")) {
            if (parse_long(val, &l) || l < 0) die("bad --patience '%s'", val);
            o->patience = l;
            o->patience_given = 1;
        } else if (!strcmp(name, "--verify-multiplier")) {
            if (tk_number(val, &d) || !(d >= 0 && d <= 10)) die("bad --verify-multiplier '%s' (need 0 <= X <= 10)", val);
            o->verify_mult = d;
            o->verify_mult_given = 1;
        } else if (!strcmp(name, "--verify-horizon")) {
            if (tk_number(val, &d) || !(d >= 0 && d <= 3600)) die("bad --verify-horizon '%s' (need 0 <= S <= 3600)", val);
            o->verify_horizon = d;
            o->verify_horizon_given = 1;
        } else if (!strcmp(name, "--horizon")) {
            if (tk_number(val, &d) || !(d >= 0 && d <= 3600)) die("bad --horizon '%s' (need 0 <= S <= 3600)", val);
            o->horizon = d;
            o->horizon_given = 1;
        } else if (!strcmp(name, "--speed-band")) {
            char *e2;
            o->speed_lo = strtod(val, &e2);
            if (e2 == val || *e2 != ':') die("bad --speed-band '%s' (need LO:HI)", val);
            if (tk_number(e2 + 1, &o->speed_hi) || !(o->speed_lo >= 0 && o->speed_hi > o->speed_lo))
                die("bad --speed-band '%s' (need 0 <= LO < HI)", val);
            o->speed_band_given = 1;
        } else if (!strcmp(name, "--patience-tol")) {
            if (tk_number(val, &d) || !(d >= 0 && d < 1)) die("bad --patience-tol '%s' (need 0 <= T < 1)", val);
            o->patience_tol = d;
            o->patience_tol_given = 1;
        } else if (!strcmp(name, "--tol-flat")) {
            if (parse_long(val, &l) || l < 0 || l > 1000000) die("bad --tol-flat '%s'", val);
            o->tol_flat = (int)l;
            o->tol_flat_given = 1;
        } else if (!strcmp(name, "--restarts")) {
            if (parse_long(val, &l) || l < 0 || l > 60) die("bad --restarts '%s' (need 0..60)", val);
            o->restarts = (int)l;
            o->restarts_given = 1;
        } else if (!strcmp(name, "--max-evals")) {
            if (parse_long(val, &l) || l < 0) die("bad --max-evals '%s'", val);
            o->max_evals = l;
            o->max_evals_given = 1;
        } else if (!strcmp(name, "--max-time")) {
            if (tk_number(val, &d) || !(d >= 0)) die("bad --max-time '%s' (need S >= 0 s)", val);
            o->max_time = d;
        } else if (!strcmp(name, "--max-calls")) {
            /* each candidate's budget: gait_env.max_evals, stored with the env */
            if (gait_env_set(&o->env, "max_evals", val) != GAIT_OK) die("bad --max-calls '%s'", val);
            o->search_given = 1;
        } else if (!strcmp(name, "--ipop-factor")) {
            if (tk_number(val, &d) || !(d >= 1 && d <= 10)) die("bad --ipop-factor '%s' (need 1..10)", val);
            o->ipop_factor = d;
            o->search_given = 1;
        } else if (!strcmp(name, "--restart-from")) {
            if (!strcmp(val, "start")) o->restart_from_best = 0;
            else if (!strcmp(val, "best")) o->restart_from_best = 1;
            else die("--restart-from must be 'start' or 'best', not '%s'", val);
            o->search_given = 1;
        } else if (!strcmp(name, "--threads")) {
            if (parse_long(val, &l) || l < 1 || l > 1024) die("bad --threads '%s' (need 1..1024)", val);
            o->threads = (int)l;
        } else if (!strcmp(name, "--track")) {
            if (!strcmp(val, "angles")) o->track = TRACK_ANGLES;
            else if (!strcmp(val, "all")) o->track = TRACK_ALL;
            else die("--track must be 'angles' or 'all', not '%s'", val);
            o->search_given = 1;
        } else if (!strcmp(name, "--robust")) {
            if (parse_long(val, &l) || l < 2 || l > ROBUST_MAX) die("bad --robust '%s' (need 2..32)", val);
            o->rb.k = (int)l;
            o->search_given = 1;
        } else if (!strcmp(name, "--robust-seed")) {
            if (parse_long(val, &l) || l < 0 || l > 2147483647L) die("bad --robust-seed '%s'", val);
            o->rb.seed = (unsigned long)l;
            o->search_given = 1;
        } else if (!strcmp(name, "--robust-rough") || !strcmp(name, "--robust-step") ||
                   !strcmp(name, "--robust-push") || !strcmp(name, "--robust-fmax")) {
            double *dst = name[9] == 'r' ? &o->rb.rough : name[9] == 's' ? &o->rb.step
                        : name[9] == 'p' ? &o->rb.push : &o->rb.fmax;
            double hi = name[9] == 'r' ? 0.1 : name[9] == 's' ? 0.2 : name[9] == 'p' ? 2000.0 : 0.5;
            if (tk_number(val, &d) || !(d >= 0 && d <= hi)) {
                char msg[96];
                snprintf(msg, sizeof msg, "bad %s '%s' (need 0..%g)", name, val, hi);
                die("%s", msg);
            }
            *dst = d;
            o->search_given = 1;
        } else if (!strcmp(name, "--out")) {
            o->out = val;
        } else if (!strcmp(name, "--checkpoint")) {
            o->checkpoint = val;
        } else if (!strcmp(name, "--verify")) {
            o->verify = val;
        } else if (!strcmp(name, "--resume")) {
            o->resume = val;
        } else if (!strcmp(name, "--log")) {
            o->log = val;
        } else if (!strcmp(name, "--trace")) {
            o->trace = val;
        } else if (!strcmp(name, "--trace-every")) {
            if (parse_long(val, &l) || l < 1 || l > 1000000) die("bad --trace-every '%s' (need 1..1000000)", val);
            o->trace_every = l;
        } else {
            die("unknown option '%s' (see --help)", name);
        }
    }
}

/* ================================================================ the state */

typedef struct state {
    /* problem: the design vector and its normalisation */
    double lower[NX], upper[NX]; /* the design variables, then the co-optimised */
    double start[NX], scale[NX]; /* model fields (options.co; the rest unused) */
    int n;                       /* free variables */
    int free_idx[NX];            /* their indices in the candidate vector */

    /* the CMA-ES engine (examples/cmaes.h): strategy parameters, the box in
     * normalised coordinates, and its dynamic state (in the checkpoint) */
    cmaes es;

    /* dynamic state (all in the checkpoint) */
    long gen;                    /* generations completed */
    long nevals, ninvalid;       /* all evaluations (incl. the start) */
    double elapsed;              /* s, wall time of all sessions */
    double best_f;
    long best_gen, best_eval;
    double ref_f;                /* run best at its last improvement by more than --patience-tol */
    long ref_gen;                /* generation of that improvement */
    /* restarts (checkpoint version 3) */
    int restart;                 /* index of the current run, 0 = the first */
    int lambda0;                 /* population of the first run */
    long run_gen0;               /* generations completed before this run started */
    long run_eval0;              /* evaluations before this run started */
    double run_best_f;           /* best objective of this run */
    gait_result best_res;
    double best_walked;          /* s it walked with --horizon (version 6) */
    double best_x[NX];
    /* --verify (checkpoint version 5): the best of the verified bests */
    int ver_have;                /* 1 once a best has been verified */
    long ver_gen, ver_eval;      /* where the search found it */
    long ver_count;              /* verifications made */
    gait_result ver_res;         /* its result under the verifying env */
    double ver_walked;           /* s it walked there with --horizon */
    int ver_recheck;             /* read from a checkpoint before version 8: verified by the old
                                    --verify-horizon rule (runs continued, not fresh); not saved */
    double ver_x[NX];
    /* early rejection (checkpoint version 9; docs/optimize.md) */
    double rej_thr;              /* threshold of the next generation (HUGE_VAL: none) */
    long rej_stopped;            /* candidates stopped early, all generations */
    long rej_gens;               /* generations with at least one stopped candidate */
    long rej_inexact;            /* generations whose selection may differ from a full one */
    long rej_cdiff;              /* generations with a candidate left stopped: the active
                                    update (cmaes.h's negative weights) ranks it by its
                                    bound, so C may differ from a full one's (version 14) */
    long rej_completed;          /* stopped candidates run on to their ends for the selection */
    double sim_spent;            /* simulated seconds of all candidate runs */
    double sim_saved;            /* simulated seconds not run (an upper bound: a stopped run might have fallen) */
    double calls_spent;          /* derivative calls of all candidate runs */
} state;

/* Sets up the engine for s->n variables and lambda candidates (the box and
 * the dynamic state are filled in after). */
static void engine_init(state *s, int lambda, uint64_t seed)
{
    if (cmaes_init(&s->es, s->n, lambda, 1.0, seed, NULL, NULL, NULL) != 0) die("%s", "out of memory");
}

/* ============================================== co-optimised model fields */

/* The model of candidate x: the search's, with x's co-optimised fields
 * (x[GAIT_NPARAM + k]) set through the text form, so that any numeric field
 * is reachable by name and gets x's bits (%.17g reads back exactly, as the
 * model file written for the best does). 0, or -1 if a value is refused
 * (then *out is the search's model). */
static int coopt_spec(const gait_spec *base, const coopt *co, const double *x, gait_spec *out)
{
    char line[COOPT_NAME + 40];
    gait_spec sp = *base;
    int k, n;
    *out = *base;
    for (k = 0; co && k < co->n; k++) {
        n = snprintf(line, sizeof line, "%s %.17g\n", co->name[k], x[GAIT_NPARAM + k]);
        if (n < 0 || (size_t)n >= sizeof line || gait_spec_parse(line, (size_t)n, &sp, NULL, NULL) != GAIT_OK)
            return -1;
    }
    *out = sp;
    return 0;
}

/* The value of the model field `name` in sp (from its text form); 0 if
 * there is no such field. */
static int spec_field_value(const gait_spec *sp, const char *name, double *v)
{
    size_t n = gait_spec_format(sp, NULL, 0), len = strlen(name);
    char *buf = xcalloc(n + 1, 1), *p;
    int found = 0;
    gait_spec_format(sp, buf, n + 1);
    for (p = buf; p && *p && !found; p = strchr(p, '\n'), p = p ? p + 1 : NULL)
        if (!strncmp(p, name, len) && p[len] == ' ') {
            *v = strtod(p + len + 1, NULL);
            found = 1;
        }
    free(buf);
    return found;
}

/* Each co-optimised field against the model: a numeric field of it (not an
 * integer one), whose bounds are both values the model accepts (exit 2
 * naming the field and its range otherwise). A combination of values inside
 * the bounds that breaks a relation between fields (e.g. exo_phase_rise
 * beyond exo_phase_peak_time) makes that candidate invalid, as a design
 * vector that does not simulate is. */
static void coopt_check(const coopt *co, const gait_spec *model)
{
    int k, b;
    char line[COOPT_NAME + 40];
    for (k = 0; k < co->n; k++) {
        double v;
        gait_spec sp = *model;
        const char *why = NULL;
        if (!spec_field_value(model, co->name[k], &v))
            die("--co-opt: no model field '%s' (gait model --show lists them)", co->name[k]);
        snprintf(line, sizeof line, "%s 0.5\n", co->name[k]);
        if (gait_spec_parse(line, strlen(line), &sp, NULL, &why) != GAIT_OK)
            die("--co-opt: %s is an integer field; only numeric fields can be searched", co->name[k]);
        for (b = 0; b < 2; b++) {
            const char *range = NULL, *bad;
            double x = b ? co->hi[k] : co->lo[k];
            sp = *model;
            snprintf(line, sizeof line, "%s %.17g\n", co->name[k], x);
            gait_spec_parse(line, strlen(line), &sp, NULL, NULL);
            bad = gait_spec_invalid(&sp, &range);
            if (bad) {
                fprintf(stderr, "%s: --co-opt %s:%.17g:%.17g: the model refuses %s = %.17g (%s: allowed %s)\n", prog,
                        co->name[k], co->lo[k], co->hi[k], co->name[k], x, bad, range ? range : "?");
                exit(2);
            }
        }
    }
}

/* The outputs written during a search (--out, --verify, --checkpoint, and
 * with --co-opt their models), each with the outcome of its last write: a
 * search whose last write of one failed says so and exits 3, not 0
 * (note_write, write_failed). */
#define MAX_WRITTEN 6
static struct { const char *path; int failed; } written[MAX_WRITTEN];

static void note_write(const char *path, int failed)
{
    int k;
    for (k = 0; k < MAX_WRITTEN && written[k].path && strcmp(written[k].path, path); k++) {}
    if (k == MAX_WRITTEN) return;
    written[k].path = path;
    written[k].failed = failed;
}

static int write_failed(const char *path)
{
    int k;
    for (k = 0; k < MAX_WRITTEN && written[k].path; k++)
        if (!strcmp(written[k].path, path)) return written[k].failed;
    return 0;
}

/* Opens an output for writing (examples/outfile.h: a temporary file in the
 * same directory; a link, a directory or a fifo refused); finish_atomic()
 * syncs it and renames it over the path. NULL on failure (message printed). */
static FILE *open_atomic(const char *path, outfile *of)
{
    if (outfile_open(of, path, 0) == 0) return of->f;
    fprintf(stderr, "%s: cannot write %s: %s\n", prog, path, of->why);
    note_write(path, 1);
    return NULL;
}

static int finish_atomic(outfile *of, const char *path)
{
    int bad = outfile_close(of, 1) != 0;
    if (bad) fprintf(stderr, "%s: writing %s failed: %s\n", prog, path, of->why);
    note_write(path, bad);
    return bad ? -1 : 0;
}

/* Every output can be written, before the search: exit 3 naming it
 * otherwise (nothing is searched). */
static void check_outputs(const char *const *opt, const char *const *path, int n)
{
    char why[320];
    int k;
    for (k = 0; k < n; k++)
        if (path[k] && outfile_check(path[k], 0, why, sizeof why) != 0) {
            fprintf(stderr, "%s: cannot write %s %s: %s (nothing was searched)\n", prog, opt[k], path[k],
                    why);
            exit(3);
        }
}

/* A parameter file with a header of comments: what the search scored it
 * (--out), or what gait_env_default's integrator scored it (--verify). */
static void write_params(const char *path, const char *what, const double *x, const gait_result *r,
                         long gen, long eval, const gait_env *env, const char *model_path)
{
    char stackbuf[16384], *buf = stackbuf;
    size_t need;
    outfile of;
    FILE *f;
    need = gait_params_format(x, stackbuf, sizeof stackbuf);
    if (need >= sizeof stackbuf) {
        buf = xcalloc(need + 1, 1);
        gait_params_format(x, buf, need + 1);
    }
    f = open_atomic(path, &of);
    if (f) {
        fprintf(f, "# gait optimize: %s %.17g (generation %ld, evaluation %ld)\n", what, r->objective, gen,
                eval);
        fprintf(f, "# j_fail %.17g j_vel %.17g j_head %.17g j_effort %.17g\n", r->j_fail, r->j_vel, r->j_head,
                r->j_effort);
        fprintf(f, "# speed %.17g m/s, t_fall %.17g s, distance %.17g m, heel strikes %d\n", r->speed,
                r->t_fall, r->distance, r->heel_strikes);
        fprintf(f, "# env: incline %.17g rad, load %.17g kg, duration %.17g s, target_speed %.17g m/s\n",
                env->incline, env->load, env->duration, env->target_speed);
        if (env->terrain.kind != GAIT_TERRAIN_FLAT) {
            char tb[160];
            fprintf(f, "# terrain: %s\n", terrain_describe(&env->terrain, tb, sizeof tb));
        }
        if (model_path) /* its name is this file's + ".model", not written: files of two runs compare */
            fputs("# model (--co-opt): this file's name + .model, beside it; gait eval --model FILE.model "
                  "--params FILE repeats the run\n", f);
        fputs(buf, f);
        finish_atomic(&of, path);
    }
    if (buf != stackbuf) free(buf);
}

/* With --co-opt, the model of vector x (every field, gait_spec_format) with
 * a header naming the co-optimised fields. */
static void write_model(const char *path, const char *what, const options *o, const double *x, long gen,
                        long eval)
{
    gait_spec sp;
    outfile of;
    FILE *f;
    char *buf;
    size_t n;
    int k;
    if (!path) return;
    coopt_spec(&o->spec, &o->co, x, &sp);
    n = gait_spec_format(&sp, NULL, 0);
    buf = xcalloc(n + 1, 1);
    gait_spec_format(&sp, buf, n + 1);
    f = open_atomic(path, &of);
    if (f) {
        fprintf(f, "# gait optimize: the model of the %s (generation %ld, evaluation %ld): %s with the\n"
                   "# co-optimised fields\n", what, gen, eval, o->model_file ? o->model_file : "model.md's");
        for (k = 0; k < o->co.n; k++)
            fprintf(f, "#   %s %.17g (searched in [%.17g, %.17g])\n", o->co.name[k], x[GAIT_NPARAM + k],
                    o->co.lo[k], o->co.hi[k]);
        fputs(buf, f);
        finish_atomic(&of, path);
    }
    free(buf);
}

static void write_best(const state *s, const options *o)
{
    if (!o->out) return;
    write_params(o->out, "best objective", s->best_x, &s->best_res, s->best_gen, s->best_eval, &o->env,
                 o->out_model);
    write_model(o->out_model, "best vector", o, s->best_x, s->best_gen, s->best_eval);
}

/* --trace: the best so far at generation gen, appended (issue 30: fidelity
 * along the search, by evaluating each entry afterwards). */
static void write_trace(const state *s, const options *o, long gen)
{
    char buf[16384];
    FILE *f;
    const gait_result *r = &s->best_res;
    if (!o->trace) return;
    if (gait_params_format(s->best_x, buf, sizeof buf) >= sizeof buf) die("%s: vector too long", "--trace");
    /* with --co-opt the model fields are part of the vector: as '#' lines, not read back */
    f = fopen(o->trace, "a");
    if (!f) die("cannot open --trace file '%s'", o->trace);
    fprintf(f, "# trace generation %ld: best objective %.17g (generation %ld, evaluation %ld)\n", gen,
            r->objective, s->best_gen, s->best_eval);
    fprintf(f, "# j_fail %.17g j_vel %.17g j_head %.17g j_effort %.17g speed %.17g t_fall %.17g\n", r->j_fail,
            r->j_vel, r->j_head, r->j_effort, r->speed, r->t_fall);
    {
        int k;
        for (k = 0; k < o->co.n; k++)
            fprintf(f, "# co-opt %s %.17g\n", o->co.name[k], s->best_x[GAIT_NPARAM + k]);
    }
    fputs(buf, f);
    if (fclose(f) != 0) die("writing --trace file '%s' failed", o->trace);
}

/* ============================================================== checkpoint */

static void put_vec(FILE *f, const char *key, const double *v, int n)
{
    int i;
    fputs(key, f);
    for (i = 0; i < n; i++) fprintf(f, "%s%a", (i && i % 8 == 0) ? "\n " : " ", v[i]);
    fputc('\n', f);
}

static void put_result(FILE *f, const char *key, const gait_result *r)
{
    fprintf(f, "%s %a %a %a %a %a %a %a %d %d %a %a %d %d %d %a %a %ld %ld %ld\n", key,
            r->objective, r->j_fail, r->j_vel, r->j_head, r->j_effort, r->t_fall, r->t_end,
            r->end_reason, r->end_status, r->distance, r->speed, r->heel_strikes,
            r->heel_strikes_leg[0], r->heel_strikes_leg[1], r->metabolic, r->hpe, r->steps,
            r->rejected, r->evals);
}

/* The terrain, when not flat: its --terrain text and the profile itself, so
 * that --resume needs no file (a reader before terrain refuses these lines
 * where it expects "end"). */
static void put_terrain(FILE *f, const options *o)
{
    const gait_terrain *t = &o->env.terrain;
    if (t->kind == GAIT_TERRAIN_FLAT) return;
    fprintf(f, "terrain_arg %s\n", o->terrain_arg ? o->terrain_arg : "-");
    fprintf(f, "terrain %ld %ld %a %a %a %lu\n", t->kind, t->count, t->amplitude, t->cell, t->start,
            t->seed);
    if (t->kind == GAIT_TERRAIN_POINTS) {
        put_vec(f, "terrain_x", t->x, (int)t->count);
        put_vec(f, "terrain_h", t->h, (int)t->count);
    }
}

static void write_checkpoint(const state *s, const options *o)
{
    outfile of;
    FILE *f;
    int i, n = s->n, nx = GAIT_NPARAM + o->co.n;
    const gait_env *e = &o->env;
    if (!o->checkpoint) return;
    f = open_atomic(o->checkpoint, &of);
    if (!f) return;
    fprintf(f, "%s %d\n", CKPT_MAGIC, CKPT_VERSION);
    fprintf(f, "library %s\n", gait_version());
    fprintf(f, "nparam %d\n", GAIT_NPARAM);
    fprintf(f, "nfree %d\n", n);
    fprintf(f, "free");
    for (i = 0; i < n; i++) fprintf(f, " %d", s->free_idx[i]);
    fprintf(f, "\n");
    fprintf(f, "lambda %d\n", s->es.lambda);
    fprintf(f, "sigma_rel %a\n", o->sigma_rel);
    fprintf(f, "seed %" PRIu64 "\n", o->seed);
    fprintf(f, "from %s\n", o->from_default ? "default" : "guess");
    fprintf(f, "start_file %s\n", o->start_file ? o->start_file : "-");
    fprintf(f, "incline_deg %d %a\n", o->have_incline_deg, o->incline_deg);
    fprintf(f, "env %a %a %a %a %a %a %a %a %a %ld %ld\n", e->incline, e->load, e->duration,
            e->target_speed, e->rtol, e->atol, e->h_init, e->h_min, e->h_max, e->max_steps,
            e->max_evals);
    fprintf(f, "integrator %ld\n", e->integrator);
    fprintf(f, "gens %ld\n", o->gens);
    fprintf(f, "target %d %a\n", o->have_target, o->target);
    fprintf(f, "tolx %a\n", o->tolx);
    fprintf(f, "stopping %ld %a %d %d %ld\n", o->patience, o->patience_tol, o->tol_flat, o->restarts,
            o->max_evals);
    fprintf(f, "ipop %a %d\n", o->ipop_factor, o->restart_from_best);
    fprintf(f, "speed_band %a %a\n", o->speed_lo, o->speed_hi);
    fprintf(f, "horizon %a %a %a\n", o->horizon, o->verify_horizon, o->verify_mult);
    fprintf(f, "model_file %s\n", o->model_file ? o->model_file : "-");
    fprintf(f, "coopt %d", o->co.n);
    for (i = 0; i < o->co.n; i++) fprintf(f, " %s %a %a", o->co.name[i], o->co.lo[i], o->co.hi[i]);
    fprintf(f, "\n");
    fprintf(f, "out_file %s\n", o->out ? o->out : "-");
    fprintf(f, "log_file %s\n", o->log ? o->log : "-");
    put_vec(f, "lower", s->lower, nx);
    put_vec(f, "upper", s->upper, nx);
    put_vec(f, "start", s->start, nx);
    put_vec(f, "scale", s->scale, nx);
    fprintf(f, "gen %ld\n", s->gen);
    fprintf(f, "counteval %ld\n", s->es.counteval);
    fprintf(f, "eigeneval %ld\n", s->es.eigeneval);
    fprintf(f, "nevals %ld\n", s->nevals);
    fprintf(f, "ninvalid %ld\n", s->ninvalid);
    fprintf(f, "elapsed %a\n", s->elapsed);
    fprintf(f, "rng %016" PRIx64 " %016" PRIx64 " %016" PRIx64 " %016" PRIx64 " %d %a\n",
            s->es.rng.s[0], s->es.rng.s[1], s->es.rng.s[2], s->es.rng.s[3], s->es.rng.have_spare, s->es.rng.spare);
    fprintf(f, "sigma %a\n", s->es.sigma);
    fprintf(f, "pen_base %a\n", s->es.pen_base);
    put_vec(f, "mean", s->es.m, n);
    put_vec(f, "pc", s->es.pc, n);
    put_vec(f, "ps", s->es.ps, n);
    put_vec(f, "bmult", s->es.bmult, n);
    put_vec(f, "C", s->es.C, n * n);
    put_vec(f, "B", s->es.B, n * n);
    put_vec(f, "D", s->es.D, n);
    fprintf(f, "best %a %ld %ld\n", s->best_f, s->best_gen, s->best_eval);
    fprintf(f, "stall %a %ld\n", s->ref_f, s->ref_gen);
    fprintf(f, "restart %d %d %ld %ld %a %d %a\n", s->restart, s->lambda0, s->run_gen0, s->run_eval0,
            s->run_best_f, s->es.flat_count, s->es.cond);
    put_result(f, "best_result", &s->best_res);
    put_vec(f, "best_x", s->best_x, nx);
    fprintf(f, "best_walked %a\n", s->best_walked);
    fprintf(f, "verify_file %s\n", o->verify ? o->verify : "-");
    fprintf(f, "verified %d %ld %ld %ld\n", s->ver_have, s->ver_gen, s->ver_eval, s->ver_count);
    put_result(f, "verified_result", &s->ver_res);
    put_vec(f, "verified_x", s->ver_x, nx);
    fprintf(f, "verified_walked %a\n", s->ver_walked);
    fprintf(f, "track %d\n", o->track);
    fprintf(f, "robust %d %lu %a %a %a %a\n", o->rb.k, o->rb.seed, o->rb.rough, o->rb.step, o->rb.push,
            o->rb.fmax);
    fprintf(f, "reject %d %a %ld %ld %ld %ld %a %a %a %ld\n", o->no_reject, s->rej_thr, s->rej_stopped,
            s->rej_gens, s->rej_inexact, s->rej_completed, s->sim_spent, s->sim_saved, s->calls_spent,
            s->rej_cdiff);
    put_terrain(f, o);
    fprintf(f, "end\n");
    finish_atomic(&of, o->checkpoint);
}

typedef struct reader {
    const char *p;
    const char *path;
    int bad;
} reader;

static void rd_fail(reader *r, const char *what)
{
    if (!r->bad) fprintf(stderr, "%s: %s: bad checkpoint near '%s'\n", prog, r->path, what);
    r->bad = 1;
}

static void rd_key(reader *r, const char *key)
{
    size_t n = strlen(key);
    if (r->bad) return;
    while (*r->p == ' ' || *r->p == '\n' || *r->p == '\t' || *r->p == '\r') r->p++;
    if (strncmp(r->p, key, n) != 0 || (r->p[n] != ' ' && r->p[n] != '\n')) {
        rd_fail(r, key);
        return;
    }
    r->p += n;
}

static double rd_d(reader *r)
{
    char *end;
    double v;
    if (r->bad) return 0;
    v = strtod(r->p, &end);
    if (end == r->p) { rd_fail(r, "number"); return 0; }
    r->p = end;
    return v;
}

static long rd_l(reader *r)
{
    char *end;
    long v;
    if (r->bad) return 0;
    v = strtol(r->p, &end, 10);
    if (end == r->p) { rd_fail(r, "integer"); return 0; }
    r->p = end;
    return v;
}

static uint64_t rd_x64(reader *r)
{
    char *end;
    unsigned long long v;
    if (r->bad) return 0;
    v = strtoull(r->p, &end, 16);
    if (end == r->p) { rd_fail(r, "hex integer"); return 0; }
    r->p = end;
    return (uint64_t)v;
}

static uint64_t rd_u64(reader *r)
{
    char *end;
    unsigned long long v;
    if (r->bad) return 0;
    v = strtoull(r->p, &end, 10);
    if (end == r->p) { rd_fail(r, "integer"); return 0; }
    r->p = end;
    return (uint64_t)v;
}

/* one word (no white space) into buf of size cap */
static void rd_word(reader *r, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = '\0';
    if (r->bad) return;
    while (*r->p == ' ' || *r->p == '\t') r->p++;
    while (r->p[n] && r->p[n] != ' ' && r->p[n] != '\t' && r->p[n] != '\n' && r->p[n] != '\r') n++;
    if (n == 0 || n >= cap) {
        rd_fail(r, "word");
        return;
    }
    memcpy(buf, r->p, n);
    buf[n] = '\0';
    r->p += n;
}

/* the rest of the line after one space, as a new string */
static char *rd_rest(reader *r)
{
    const char *e;
    char *s;
    if (r->bad) return xstrdup("");
    if (*r->p == ' ') r->p++;
    e = strchr(r->p, '\n');
    if (!e) e = r->p + strlen(r->p);
    s = xcalloc((size_t)(e - r->p) + 1, 1);
    memcpy(s, r->p, (size_t)(e - r->p));
    r->p = e;
    return s;
}

static void rd_vec(reader *r, const char *key, double *v, int n)
{
    int i;
    rd_key(r, key);
    for (i = 0; i < n; i++) v[i] = rd_d(r);
}

static void rd_result(reader *r, const char *key, gait_result *b)
{
    rd_key(r, key);
    b->objective = rd_d(r);
    b->j_fail = rd_d(r);
    b->j_vel = rd_d(r);
    b->j_head = rd_d(r);
    b->j_effort = rd_d(r);
    b->t_fall = rd_d(r);
    b->t_end = rd_d(r);
    b->end_reason = (int)rd_l(r);
    b->end_status = (int)rd_l(r);
    b->distance = rd_d(r);
    b->speed = rd_d(r);
    b->heel_strikes = (int)rd_l(r);
    b->heel_strikes_leg[0] = (int)rd_l(r);
    b->heel_strikes_leg[1] = (int)rd_l(r);
    b->metabolic = rd_d(r);
    b->hpe = rd_d(r);
    b->steps = rd_l(r);
    b->rejected = rd_l(r);
    b->evals = rd_l(r);
}

/* The terrain lines of put_terrain, if there (else the terrain is flat: the
 * checkpoint's, not the command line's, as for every search option). */
static void rd_terrain(reader *r, options *o)
{
    gait_terrain *t = &o->env.terrain;
    char *str;
    memset(t, 0, sizeof *t);
    free(o->terrain_arg);
    o->terrain_arg = NULL;
    while (*r->p == ' ' || *r->p == '\n' || *r->p == '\t' || *r->p == '\r') r->p++;
    if (r->bad || strncmp(r->p, "terrain_arg ", 12) != 0) return;
    rd_key(r, "terrain_arg");
    str = rd_rest(r);
    if (strcmp(str, "-")) o->terrain_arg = str;
    else free(str);
    rd_key(r, "terrain");
    t->kind = rd_l(r);
    t->count = rd_l(r);
    t->amplitude = rd_d(r);
    t->cell = rd_d(r);
    t->start = rd_d(r);
    t->seed = (unsigned long)rd_u64(r);
    if (!r->bad && t->kind == GAIT_TERRAIN_POINTS && (t->count < 1 || t->count > GAIT_TERRAIN_MAXPOINT))
        rd_fail(r, "terrain");
    if (!r->bad && t->kind == GAIT_TERRAIN_POINTS) {
        rd_vec(r, "terrain_x", t->x, (int)t->count);
        rd_vec(r, "terrain_h", t->h, (int)t->count);
    }
    if (!r->bad && gait_terrain_invalid(t, NULL, NULL)) rd_fail(r, "terrain");
}

/* Loads a checkpoint into o (search options) and s (everything else). */
static int load_checkpoint(const char *path, options *o, state *s)
{
    size_t len;
    char *buf = tk_read_file(path, 0, &len), *str;
    reader r;
    int i, n, nx;
    long version;
    gait_env *e = &o->env;
    gait_result *b = &s->best_res;
    if (!buf) {
        fprintf(stderr, "%s: cannot read checkpoint %s: %s\n", prog, path, strerror(errno));
        return -1;
    }
    r.p = buf;
    r.path = path;
    r.bad = 0;
    rd_key(&r, CKPT_MAGIC);
    version = rd_l(&r);
    if (version < 1 || version > CKPT_VERSION) rd_fail(&r, "version");
    rd_key(&r, "library");
    str = rd_rest(&r);
    if (!r.bad && strcmp(str, gait_version()) != 0)
        fprintf(stderr, "%s: warning: checkpoint written by library %s, this is %s\n", prog, str,
                gait_version());
    free(str);
    rd_key(&r, "nparam");
    if (rd_l(&r) != GAIT_NPARAM) rd_fail(&r, "nparam");
    rd_key(&r, "nfree");
    n = (int)rd_l(&r);
    if (!r.bad && (n < 1 || n > NX)) rd_fail(&r, "nfree");
    if (r.bad) { free(buf); return -1; }
    s->n = n;
    rd_key(&r, "free");
    for (i = 0; i < n; i++) {
        long k = rd_l(&r);
        if (k < 0 || k >= NX || (i > 0 && k <= s->free_idx[i - 1])) rd_fail(&r, "free");
        s->free_idx[i] = (int)k;
    }
    rd_key(&r, "lambda");
    s->es.lambda = (int)rd_l(&r);
    if (!r.bad && s->es.lambda < 2) rd_fail(&r, "lambda");
    o->lambda = s->es.lambda;
    rd_key(&r, "sigma_rel");
    o->sigma_rel = rd_d(&r);
    rd_key(&r, "seed");
    o->seed = rd_u64(&r);
    rd_key(&r, "from");
    str = rd_rest(&r);
    o->from_default = !strcmp(str, "default");
    free(str);
    rd_key(&r, "start_file");
    str = rd_rest(&r);
    free(o->start_file);
    if (!strcmp(str, "-")) { free(str); o->start_file = NULL; }
    else o->start_file = str;
    rd_key(&r, "incline_deg");
    o->have_incline_deg = (int)rd_l(&r);
    o->incline_deg = rd_d(&r);
    rd_key(&r, "env");
    e->incline = rd_d(&r);
    e->load = rd_d(&r);
    e->duration = rd_d(&r);
    e->target_speed = rd_d(&r);
    e->rtol = rd_d(&r);
    e->atol = rd_d(&r);
    e->h_init = rd_d(&r);
    e->h_min = rd_d(&r);
    e->h_max = rd_d(&r);
    e->max_steps = rd_l(&r);
    e->max_evals = rd_l(&r);
    memset(&o->co, 0, sizeof o->co); /* the checkpoint's (version 11), else none */
    if (version >= 3) {
        rd_key(&r, "integrator");
        e->integrator = rd_l(&r);
    } else {
        e->integrator = GAIT_ODE_DOPRI5;
    }
    {
        long gens;
        int have_target;
        double target, tolx;
        rd_key(&r, "gens");
        gens = rd_l(&r);
        rd_key(&r, "target");
        have_target = (int)rd_l(&r);
        target = rd_d(&r);
        rd_key(&r, "tolx");
        tolx = rd_d(&r);
        /* stopping criteria: the command line wins */
        if (!o->gens_given) o->gens = gens;
        if (!o->target_given) { o->have_target = have_target; o->target = target; }
        if (!o->tolx_given) o->tolx = tolx;
    }
    if (version >= 4) {
        long patience, max_evals;
        double speed_lo, speed_hi;
        double patience_tol;
        int tol_flat, restarts;
        rd_key(&r, "stopping");
        patience = rd_l(&r);
        patience_tol = rd_d(&r);
        tol_flat = (int)rd_l(&r);
        restarts = (int)rd_l(&r);
        max_evals = rd_l(&r);
        if (!o->patience_given) o->patience = patience;
        if (!o->patience_tol_given) o->patience_tol = patience_tol;
        if (!o->tol_flat_given) o->tol_flat = tol_flat;
        if (!o->restarts_given) o->restarts = restarts;
        if (!o->max_evals_given) o->max_evals = max_evals;
        rd_key(&r, "ipop");
        o->ipop_factor = rd_d(&r);
        o->restart_from_best = (int)rd_l(&r);
        rd_key(&r, "speed_band");
        speed_lo = rd_d(&r);
        speed_hi = rd_d(&r);
        if (!o->speed_band_given) {
            o->speed_lo = speed_lo;
            o->speed_hi = speed_hi;
        }
        if (version >= 6) {
            double horizon, verify_horizon, verify_mult;
            rd_key(&r, "horizon");
            horizon = rd_d(&r);
            verify_horizon = rd_d(&r);
            verify_mult = version >= 7 ? rd_d(&r) : 0.0;
            /* each kept from the checkpoint unless given again */
            if (!o->horizon_given) o->horizon = horizon;
            if (!o->verify_horizon_given) o->verify_horizon = verify_horizon;
            if (!o->verify_mult_given) o->verify_mult = verify_mult;
        }
        if (version >= 7) {
            rd_key(&r, "model_file");
            str = rd_rest(&r);
            free(o->model_file);
            if (!strcmp(str, "-")) { free(str); o->model_file = NULL; }
            else o->model_file = str;
        }
        if (version >= 11) {
            long nc;
            rd_key(&r, "coopt");
            nc = rd_l(&r);
            if (!r.bad && (nc < 0 || nc > COOPT_MAX)) rd_fail(&r, "coopt");
            for (i = 0; i < nc && !r.bad; i++) {
                rd_word(&r, o->co.name[i], COOPT_NAME);
                o->co.lo[i] = rd_d(&r);
                o->co.hi[i] = rd_d(&r);
            }
            if (!r.bad) o->co.n = (int)nc;
        }
    } else {
        o->ipop_factor = 2.0;
        o->restart_from_best = 0;
    }
    /* output files: the command line wins, else the previous session's */
    rd_key(&r, "out_file");
    str = rd_rest(&r);
    if (!o->out && strcmp(str, "-") != 0) o->out = o->saved_out = str;
    else free(str);
    rd_key(&r, "log_file");
    str = rd_rest(&r);
    if (!o->log && strcmp(str, "-") != 0) o->log = o->saved_log = str;
    else free(str);
    nx = GAIT_NPARAM + o->co.n;
    if (!r.bad && s->free_idx[n - 1] >= nx) rd_fail(&r, "free");
    rd_vec(&r, "lower", s->lower, nx);
    rd_vec(&r, "upper", s->upper, nx);
    rd_vec(&r, "start", s->start, nx);
    rd_vec(&r, "scale", s->scale, nx);
    if (r.bad) { free(buf); return -1; }

    engine_init(s, s->es.lambda, 0); /* its random state is read below */
    rd_key(&r, "gen");
    s->gen = rd_l(&r);
    rd_key(&r, "counteval");
    s->es.counteval = rd_l(&r);
    rd_key(&r, "eigeneval");
    s->es.eigeneval = rd_l(&r);
    rd_key(&r, "nevals");
    s->nevals = rd_l(&r);
    rd_key(&r, "ninvalid");
    s->ninvalid = rd_l(&r);
    rd_key(&r, "elapsed");
    s->elapsed = rd_d(&r);
    rd_key(&r, "rng");
    for (i = 0; i < 4; i++) s->es.rng.s[i] = rd_x64(&r);
    s->es.rng.have_spare = (int)rd_l(&r);
    s->es.rng.spare = rd_d(&r);
    rd_key(&r, "sigma");
    s->es.sigma = rd_d(&r);
    rd_key(&r, "pen_base");
    s->es.pen_base = rd_d(&r);
    rd_vec(&r, "mean", s->es.m, n);
    rd_vec(&r, "pc", s->es.pc, n);
    rd_vec(&r, "ps", s->es.ps, n);
    rd_vec(&r, "bmult", s->es.bmult, n);
    rd_vec(&r, "C", s->es.C, n * n);
    rd_vec(&r, "B", s->es.B, n * n);
    rd_vec(&r, "D", s->es.D, n);
    rd_key(&r, "best");
    s->best_f = rd_d(&r);
    s->best_gen = rd_l(&r);
    s->best_eval = rd_l(&r);
    if (version >= 2) {
        rd_key(&r, "stall");
        s->ref_f = rd_d(&r);
        s->ref_gen = rd_l(&r);
    } else {
        s->ref_f = s->best_f;
        s->ref_gen = s->best_gen;
    }
    if (version >= 4) {
        rd_key(&r, "restart");
        s->restart = (int)rd_l(&r);
        s->lambda0 = (int)rd_l(&r);
        s->run_gen0 = rd_l(&r);
        s->run_eval0 = rd_l(&r);
        s->run_best_f = rd_d(&r);
        s->es.flat_count = (int)rd_l(&r);
        s->es.cond = rd_d(&r);
        if (!r.bad && (s->restart < 0 || s->lambda0 < 2)) rd_fail(&r, "restart");
    } else { /* one run, as version 2 ran it */
        s->restart = 0;
        s->lambda0 = s->es.lambda;
        s->run_gen0 = 0;
        s->run_eval0 = 0;
        s->run_best_f = s->best_f;
        s->es.flat_count = 0;
        s->es.cond = 1.0;
    }
    s->es.gen = s->gen - s->run_gen0; /* the engine's generations of this run */
    rd_result(&r, "best_result", b);
    rd_vec(&r, "best_x", s->best_x, nx);
    if (version >= 6) {
        rd_key(&r, "best_walked");
        s->best_walked = rd_d(&r);
    } else
        s->best_walked = b->t_fall; /* no horizon before version 6 */
    if (version >= 5) {
        rd_key(&r, "verify_file");
        str = rd_rest(&r);
        if (!o->verify && strcmp(str, "-") != 0) o->verify = o->saved_verify = str;
        else free(str);
        rd_key(&r, "verified");
        s->ver_have = (int)rd_l(&r);
        s->ver_gen = rd_l(&r);
        s->ver_eval = rd_l(&r);
        s->ver_count = rd_l(&r);
        rd_result(&r, "verified_result", &s->ver_res);
        rd_vec(&r, "verified_x", s->ver_x, nx);
        if (version >= 6) {
            rd_key(&r, "verified_walked");
            s->ver_walked = rd_d(&r);
        } else
            s->ver_walked = s->ver_res.t_fall;
        s->ver_recheck = version < 8 && s->ver_have;
    } else
        s->ver_have = 0; /* no verification before version 5 */
    o->track = 0;
    if (version >= 10) {
        rd_key(&r, "track");
        o->track = (int)rd_l(&r);
        if (!r.bad && (o->track < 0 || o->track > TRACK_ALL)) rd_fail(&r, "track");
    }
    o->rb.k = 0; /* a search begun before --robust goes on without it */
    if (version >= 12) {
        rd_key(&r, "robust");
        o->rb.k = (int)rd_l(&r);
        o->rb.seed = (unsigned long)rd_l(&r);
        o->rb.rough = rd_d(&r);
        o->rb.step = rd_d(&r);
        o->rb.push = rd_d(&r);
        o->rb.fmax = rd_d(&r);
        if (!r.bad && (o->rb.k < 0 || o->rb.k > ROBUST_MAX || o->rb.k == 1)) rd_fail(&r, "robust");
        /* version 12 ranked a robust search's verified bests by the
           condition's objective alone: verified again by its key */
        if (version == 12 && o->rb.k > 1 && s->ver_have) s->ver_recheck = 1;
    }
    if (version >= 9) {
        rd_key(&r, "reject");
        o->no_reject = (int)rd_l(&r);
        s->rej_thr = rd_d(&r);
        s->rej_stopped = rd_l(&r);
        s->rej_gens = rd_l(&r);
        s->rej_inexact = rd_l(&r);
        s->rej_completed = rd_l(&r);
        s->sim_spent = rd_d(&r);
        s->sim_saved = rd_d(&r);
        s->calls_spent = rd_d(&r);
        /* before version 14 not counted: the count starts at the resume */
        s->rej_cdiff = version >= 14 ? rd_l(&r) : 0;
    } else { /* a search begun without early rejection goes on without it */
        o->no_reject = 1;
        s->rej_thr = HUGE_VAL;
    }
    rd_terrain(&r, o);
    rd_key(&r, "end");
    free(buf);
    return r.bad ? -1 : 0;
}

/* ============================================================ evaluation */

/* Early rejection (docs/optimize.md): a candidate is stopped as soon as a
 * proven lower bound of its rank key exceeds thr, a threshold fixed before
 * its generation (HUGE_VAL: never). The band is the search's --speed-band
 * (the key's lower bound at the duration's end is its band key). */
typedef struct reject {
    double thr;
    double speed_lo, speed_hi;
} reject;

enum { REJ_NONE = 0, REJ_RUN = 1, REJ_HORIZON = 2 }; /* how a candidate was stopped */

/* What one evaluation gives the search: the result, how long it walked,
 * whether and how it was stopped early, and the lower bound of its key
 * reached then (its key is above it). */
typedef struct outcome {
    double walked;          /* s walked (up to the horizon; for a stopped run, when stopped) */
    double lb;              /* REJ_RUN: bound on R; REJ_HORIZON: the band key; else unused */
    int stopped;            /* REJ_* */
    double sim_t;           /* s simulated (the duration's run and its continuation) */
    double calls;           /* derivative calls made */
    int kept;               /* its sim is kept in this process (a stopped one can be run on) */
    double track;           /* --track: the tracking objective (0 otherwise) */
} outcome;

static double band_key_lh(double lo, double hi, const gait_result *r, double f);

typedef struct pool {
    const double *X;        /* count x NX candidates */
    const gait_env *env;
    const gait_spec *spec;  /* the model */
    const coopt *co;        /* its fields each candidate sets (NULL: none) */
    double horizon;         /* --horizon, s (0: off) */
    const reject *rj;       /* NULL: no rejection */
    gait_sim *sims;         /* per candidate, kept for completing a stopped one (NULL: none) */
    const int *idx;         /* the candidates to run (NULL: 0 .. count-1) */
    int complete;           /* 1: run stopped candidates on to their ends */
    int track;              /* --track's mode (0: the paper's objective) */
    const robust *rb;       /* --robust (NULL: off) */
    gait_result *res;
    outcome *out;
    int *status;
    int count;
    int next;               /* next candidate to take */
    pthread_mutex_t lock;
} pool;

/* A run a budget stopped: gait_eval's objective charges it as a fall at the
 * time reached (model.md sec. 11), which the search uses as it is. */
static int budget_stop(int st)
{
    return st == GAIT_EMAXEVALS || st == GAIT_EMAXSTEPS || st == GAIT_EHMIN;
}

/* Runs sim (just started, stopped by rejection in its duration, or stopped
 * at the duration's end before its continuation) on to its end: with a
 * horizon longer than env's duration (--horizon) a run that walks the
 * duration is continued to the horizon (gait_sim_extend), and out->walked is
 * how long it walked, up to the horizon. The result and the status are the
 * duration's, bit for bit gait_eval's (stepping a sim in any pieces gives the
 * same bits). With rj (early rejection) the run stops after the first step at
 * which gait_sim_bound exceeds rj->thr (REJ_RUN; r is then the partial
 * result), and a run that walks the duration is not continued when its band
 * key, which the continuation can only raise, exceeds it (REJ_HORIZON).
 * Which candidates stop, and when, depends on the candidate and rj->thr
 * alone; a stopped sim can be passed here again (rj NULL) to complete it. */
static int run_on(gait_sim *sim, const gait_env *env, double horizon, const reject *rj, gait_result *r,
                  outcome *out)
{
    double thr = rj ? rj->thr : HUGE_VAL;
    int st = GAIT_OK;
    out->stopped = REJ_NONE;
    out->lb = 0.0;
    if (thr < HUGE_VAL)
        while (gait_sim_step(sim) == GAIT_OK)
            if (gait_sim_bound(sim) > thr) {
                out->stopped = REJ_RUN;
                break;
            }
    if (out->stopped == REJ_NONE) st = gait_sim_run(sim);
    gait_sim_result(sim, r);
    out->walked = r->t_fall;
    out->sim_t = gait_sim_time(sim);
    out->calls = (double)r->evals;
    if (out->stopped == REJ_RUN) {
        out->lb = gait_sim_bound(sim);
        out->walked = gait_sim_time(sim);
        return st;
    }
    if (st == GAIT_OK && r->end_reason == GAIT_END_TIME && horizon > env->duration) {
        double bk = rj ? band_key_lh(rj->speed_lo, rj->speed_hi, r, r->objective) : 0.0;
        if (thr < HUGE_VAL && bk > thr) {
            out->stopped = REJ_HORIZON;
            out->lb = bk;
        } else if (gait_sim_extend(sim, horizon) == GAIT_OK) {
            gait_result h;
            gait_sim_run(sim);
            gait_sim_result(sim, &h);
            out->walked = h.end_reason == GAIT_END_TIME ? horizon : h.t_end;
            out->sim_t = gait_sim_time(sim);
            out->calls = (double)h.evals;
        }
    }
    return st;
}

/* run_on for a fresh run of x, in sim (caller's storage, kept for a later
 * completion) or, for a NULL sim, on the stack. */
static int eval_horizon(const double *x, const gait_env *env, const gait_spec *spec,
                        double horizon, const reject *rj, gait_sim *sim, gait_result *r, outcome *out)
{
    gait_sim local;
    int st;
    if (!sim) sim = &local;
    st = gait_sim_init_spec(sim, x, env, spec);
    if (st != GAIT_OK) {
        gait_sim_result(sim, r);
        memset(out, 0, sizeof *out);
        return st;
    }
    return run_on(sim, env, horizon, rj, r, out);
}

/* A uniform number in [0, 1) from (seed, k, what): splitmix64's finaliser
 * of their combination (--robust's draws; the same on every platform). */
static double robust_u(unsigned long seed, int k, int what)
{
    uint64_t z = (uint64_t)seed * 0x9E3779B97F4A7C15u + (uint64_t)(k * 8 + what + 1) * 0xBF58476D1CE4E5B9u;
    z ^= z >> 30;
    z *= 0xBF58476D1CE4E5B9u;
    z ^= z >> 27;
    z *= 0x94D049BB133111EBu;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

/* The kinds of scenario, in the order scenarios 1, 2, ... cycle through them
 * (the comment at struct robust), and their names in robust_print. */
enum { RB_ROUGH, RB_STEP_DOWN, RB_STEP_UP, RB_PUSH_FORWARD, RB_PUSH_BACKWARD, RB_FMAX_DOWN,
       RB_FMAX_UP, RB_NKIND };
static const char *const robust_kind_name[RB_NKIND] = {
    "rough ground", "step down", "step up", "push forward", "push backward", "F_max down",
    "F_max up"};

/* Scenario k >= 1 of rb over env and spec, into e and sp, and, if desc is
 * not NULL, the scenario exactly (its terrain form, push or F_max factor, to
 * 17 digits; tests/check_robust.sh reads it) into desc. Returns 0, or -1 if
 * the library refuses it. */
static int robust_scenario(const robust *rb, int k, const gait_env *env, const gait_spec *spec,
                           gait_env *e, gait_spec *sp, char *desc, size_t cap)
{
    int kind = (k - 1) % RB_NKIND, m, st;
    double u = robust_u(rb->seed, k, 0), f;
    char unused[160];
    if (!desc) desc = unused, cap = sizeof unused;
    *e = *env;
    *sp = *spec;
    switch (kind) {
    case RB_ROUGH:
        st = gait_terrain_rough(&e->terrain, rb->rough, 0.25,
                                1u + (unsigned long)(robust_u(rb->seed, k, 1) * 2147483647.0), 1.0);
        snprintf(desc, cap, "rough:%.17g:%.17g:%lu:%.17g", rb->rough, e->terrain.cell,
                 e->terrain.seed, e->terrain.start);
        return st == GAIT_OK ? 0 : -1;
    case RB_STEP_DOWN: case RB_STEP_UP:
        f = kind == RB_STEP_DOWN ? -rb->step : rb->step;
        st = gait_terrain_step(&e->terrain, f, 3.0 + 6.0 * u);
        snprintf(desc, cap, "step:%.17g@%.17g", f, e->terrain.x[0]);
        return st == GAIT_OK ? 0 : -1;
    case RB_PUSH_FORWARD: case RB_PUSH_BACKWARD:
        e->push_fx = kind == RB_PUSH_FORWARD ? rb->push : -rb->push;
        e->push_fy = 0.0;
        e->push_start = 2.0 + 6.0 * u;
        e->push_duration = 0.1;
        snprintf(desc, cap, "push %.17g:%.17g:%.17g", e->push_fx, e->push_start, e->push_duration);
        return gait_env_invalid(e, NULL) ? -1 : 0;
    default:
        f = kind == RB_FMAX_DOWN ? 1.0 - rb->fmax : 1.0 + rb->fmax;
        for (m = 0; m < 8; m++) sp->mtu[m].fmax *= f;
        snprintf(desc, cap, "F_max x %.17g", f);
        return gait_spec_check(sp) == GAIT_OK ? 0 : -1;
    }
}

/* Prints each scenario of rb for x: its objective and how long it walked. */
static void robust_print(const double *x, const gait_env *env, const gait_spec *spec,
                         const robust *rb)
{
    int k;
    for (k = 0; k < rb->k; k++) {
        gait_env e = *env;
        gait_spec sp = *spec;
        gait_result r;
        char desc[160] = "";
        int st = k == 0 ? 0 : robust_scenario(rb, k, env, spec, &e, &sp, desc, sizeof desc);
        if (st == 0) st = gait_eval_spec(x, &e, &sp, &r);
        printf("  robust scenario %2d %-13s", k,
               k == 0 ? "the condition" : robust_kind_name[(k - 1) % RB_NKIND]);
        if (st != GAIT_OK && !budget_stop(st)) {
            printf("  refused (%s)\n", gait_status_string(st));
            continue;
        }
        printf("  objective %-12.6g walked %6.3f s", r.objective,
               r.end_reason == GAIT_END_TIME ? e.duration : r.t_end);
        printf("%s%s\n", desc[0] ? "  " : "", desc);
    }
}

/* A candidate of a robust search: scenario 0 as eval_horizon (no
 * rejection), then scenarios 1 .. k - 1 as fresh gait_eval runs; r is
 * scenario 0's result with r->objective the mean objective of the k
 * scenarios (a refused scenario or a failed run makes the candidate invalid),
 * out scenario 0's with the simulated time and calls of all. */
static int eval_robust(const double *x, const gait_env *env, const gait_spec *spec, double horizon,
                       const robust *rb, gait_result *r, outcome *out)
{
    double sum;
    int k, st = eval_horizon(x, env, spec, horizon, NULL, NULL, r, out);
    if ((st != GAIT_OK && !budget_stop(st)) || !isfinite(r->objective)) return st;
    sum = r->objective;
    for (k = 1; k < rb->k; k++) {
        gait_env e;
        gait_spec sp;
        gait_result rk;
        int sk;
        if (robust_scenario(rb, k, env, spec, &e, &sp, NULL, 0) != 0) return GAIT_EINVAL;
        sk = gait_eval_spec(x, &e, &sp, &rk);
        if ((sk != GAIT_OK && !budget_stop(sk)) || !isfinite(rk.objective)) return sk != GAIT_OK ? sk : GAIT_EINVAL;
        sum += rk.objective;
        out->sim_t += rk.t_end;
        out->calls += (double)rk.evals;
    }
    r->objective = sum / (double)rb->k;
    return st;
}

/* --track (docs/optimize.md, "Tracking"): the tracking objective of a mean
 * gait cycle against Bovi 2011's medium speed, the mean over the tracked
 * variables and the 101 points of ((simulated mean - experimental mean) /
 * SD)^2, with the SD floored at a quarter of the variable's mean SD over the
 * cycle (the GRF's SD is 0 in swing, where both are 0); the ankle data +20
 * deg as everywhere (docs/validation.md). TRACK_ANGLES: hip, knee, ankle;
 * TRACK_ALL: and the three moments and the two GRF components. A run with no
 * analysed stride scores TRACK_NO_STRIDE. */
#define TRACK_NO_STRIDE 100.0
static double track_score(const gc_recorder *rec, int mode)
{
    int v, i, nv = mode == TRACK_ALL ? 8 : 3;
    double sum = 0.0;
    if (rec->cyc[0][0].n < 1) return TRACK_NO_STRIDE;
    for (v = 0; v < nv; v++) {
        double sdmean = 0.0, off = v == BOVI_ANKLE_DORSI_DEG ? BOVI_ANKLE_OFFSET_DEG : 0.0;
        for (i = 0; i < BOVI_NPOINT; i++) sdmean += bovi2011_medium[i][2 * v + 1];
        sdmean /= BOVI_NPOINT;
        for (i = 0; i < BOVI_NPOINT; i++) {
            double sd = bovi2011_medium[i][2 * v + 1], d;
            if (sd < 0.25 * sdmean) sd = 0.25 * sdmean;
            d = (rec->cyc[v][i].mean - (bovi2011_medium[i][2 * v] + off)) / sd;
            sum += d * d;
        }
    }
    return sum / (double)(nv * BOVI_NPOINT);
}

/* A candidate of a tracking search: its run (gaitcycle.h's, the same bits as
 * gait_eval's), with r->objective replaced by the tracking key: the tracking
 * objective plus the paper's fall and speed terms (500000 J_fail + 50 J_vel),
 * so that the pre-search walks at the target speed; r's terms stay the run's.
 * No rejection and no horizon (refused with --track). */
static int eval_track(const double *x, const gait_env *env, const gait_spec *spec, int mode,
                      gait_result *r, outcome *out)
{
    gc_recorder *rec = calloc(1, sizeof *rec);
    int st = GAIT_OK;
    (void)gc_stat_sd; /* gaitcycle.h's, not needed here */
    (void)gc_body_mass;
    memset(out, 0, sizeof *out);
    if (!rec) die("%s", "out of memory");
    gc_init(rec, env->incline);
    if (gc_simulate(x, env, spec, rec, r, &st) != 0 || rec->out_of_memory) {
        if (st == 0) die("%s", "out of memory");
        free(rec->buf);
        free(rec);
        return st;
    }
    st = r->end_reason == GAIT_END_BUDGET ? r->end_status : GAIT_OK;
    out->walked = r->t_fall;
    out->sim_t = r->t_end;
    out->calls = (double)r->evals;
    out->track = track_score(rec, mode);
    r->objective = 500000.0 * r->j_fail + 50.0 * r->j_vel + out->track;
    free(rec->buf);
    free(rec);
    return st;
}

/* How long x walks in a fresh run of env with its duration set to horizon
 * (s, at most horizon; 0 if the run cannot be set up). */
static double walk_fresh(const double *x, const gait_env *env, const gait_spec *spec,
                         double horizon)
{
    gait_sim sim;
    gait_result r;
    gait_env e = *env;
    e.duration = horizon;
    if (gait_sim_init_spec(&sim, x, &e, spec) != GAIT_OK) return 0.0;
    gait_sim_run(&sim);
    gait_sim_result(&sim, &r);
    return r.end_reason == GAIT_END_TIME ? horizon : r.t_end;
}

/* Candidate j of the pool (index idx[j] with an index list): evaluated, or
 * with p->complete, a stopped one run on to its end, from its kept sim if
 * there is one, else from the start (the same bits). */
static void eval_one(pool *p, int j)
{
    int i = p->idx ? p->idx[j] : j, st;
    gait_sim *sim = p->sims ? &p->sims[i] : NULL;
    const double *x = p->X + (size_t)i * NX;
    const gait_spec *spec = p->spec;
    gait_spec cs; /* with --co-opt: the candidate's model */
    if (p->co && p->co->n > 0 && !(p->complete && sim)) {
        if (coopt_spec(p->spec, p->co, x, &cs) != 0) { /* refused: an invalid candidate */
            memset(&p->res[i], 0, sizeof p->res[i]);
            memset(&p->out[i], 0, sizeof p->out[i]);
            p->res[i].objective = GAIT_OBJECTIVE_INVALID;
            p->status[i] = GAIT_EINVAL;
            return;
        }
        spec = &cs;
    }
    if (p->track)
        st = eval_track(x, p->env, spec, p->track, &p->res[i], &p->out[i]);
    else if (p->rb && p->rb->k > 1)
        st = eval_robust(x, p->env, spec, p->horizon, p->rb, &p->res[i], &p->out[i]);
    else if (p->complete && sim)
        st = run_on(sim, p->env, p->horizon, NULL, &p->res[i], &p->out[i]);
    else
        st = eval_horizon(x, p->env, spec, p->horizon, p->complete ? NULL : p->rj, sim, &p->res[i],
                          &p->out[i]);
    p->out[i].kept = sim != NULL;
    if ((st != GAIT_OK && !budget_stop(st)) || !isfinite(p->res[i].objective))
        p->res[i].objective = GAIT_OBJECTIVE_INVALID;
    p->status[i] = st;
}

static void *worker(void *arg)
{
    pool *p = arg;
    for (;;) {
        int i;
        pthread_mutex_lock(&p->lock);
        i = p->next++;
        pthread_mutex_unlock(&p->lock);
        if (i >= p->count) break;
        eval_one(p, i);
    }
    return NULL;
}

/* Evaluates the count candidates on up to nthreads threads (the calling
 * thread is one of them). Result i belongs to candidate i whatever thread ran
 * it, so the outcome does not depend on nthreads or on scheduling. */
static void run_pool(pool *pp, int nthreads)
{
    pool p = *pp;
    pthread_t *tid;
    int *ok, t, count = p.count, nt = nthreads < count ? nthreads : count;
    p.next = 0;
    if (nt <= 1) {
        int i;
        for (i = 0; i < count; i++) eval_one(&p, i);
        return;
    }
    pthread_mutex_init(&p.lock, NULL);
    tid = xcalloc((size_t)nt, sizeof *tid);
    ok = xcalloc((size_t)nt, sizeof *ok);
    {
        pthread_attr_t attr;
        int have_attr = pthread_attr_init(&attr) == 0;
        if (have_attr) pthread_attr_setstacksize(&attr, (size_t)4 << 20); /* gait_eval: ~45 kB */
        for (t = 1; t < nt; t++) ok[t] = pthread_create(&tid[t], have_attr ? &attr : NULL, worker, &p) == 0;
        if (have_attr) pthread_attr_destroy(&attr);
    }
    worker(&p); /* the main thread works too; failed creations just mean fewer workers */
    for (t = 1; t < nt; t++)
        if (ok[t]) pthread_join(tid[t], NULL);
    pthread_mutex_destroy(&p.lock);
    free(tid);
    free(ok);
}

/* Evaluates the count candidates X (sims: storage to keep each one's sim
 * in, or NULL) on up to nthreads threads; see run_pool. */
static void eval_all(const double *X, int count, const gait_env *env, const gait_spec *spec,
                     const coopt *co, double horizon, int track, const robust *rb, const reject *rj,
                     gait_sim *sims, gait_result *res, outcome *out, int *status, int nthreads)
{
    pool p;
    memset(&p, 0, sizeof p);
    p.track = track;
    p.rb = rb;
    p.X = X;
    p.env = env;
    p.spec = spec;
    p.co = co;
    p.horizon = horizon;
    p.rj = rj;
    p.sims = sims;
    p.res = res;
    p.out = out;
    p.status = status;
    p.count = count;
    run_pool(&p, nthreads);
}

/* Runs the stopped candidates idx[0..n-1] of a population on to their ends
 * without rejection, from their kept sims (out[i].kept) or else from the
 * start, on this process's nthreads threads: each result is then exactly
 * that of an evaluation without rejection. */
static void complete_stopped(const double *X, const int *idx, int n, const gait_env *env,
                             const gait_spec *spec, const coopt *co, double horizon, gait_sim *sims,
                             gait_result *res, outcome *out, int *status, int nthreads)
{
    pool p;
    int j, have = sims != NULL;
    for (j = 0; j < n; j++) have &= out[idx[j]].kept;
    memset(&p, 0, sizeof p);
    p.X = X;
    p.env = env;
    p.spec = spec;
    p.co = co;
    p.horizon = horizon;
    p.sims = have ? sims : NULL;
    p.idx = idx;
    p.complete = 1;
    p.res = res;
    p.out = out;
    p.status = status;
    p.count = n;
    run_pool(&p, nthreads);
}

/* ======================================================== the MPI back-end */

/* Built with -DGAIT_MPI (build/optimize-mpi, docs/cluster.md). Rank 0 runs
 * main() as in the threaded program: parsing, sampling, the CMA-ES update,
 * the log, --out and the checkpoints are its alone. The other ranks only
 * evaluate: for every population rank 0 broadcasts a job (the count, the
 * batch size and the environment) and the candidates, then hands out batches
 * of --threads consecutive candidate indices on demand, each rank evaluating a
 * batch with eval_all() on its own --threads threads; rank 0 evaluates
 * batches too between serving requests. Every rank holds MPI_DEPTH batches,
 * so it goes on with the next while rank 0 is busy with one of its own.
 * Results come back with their indices and are stored under them: as with
 * threads, which rank ran a candidate does not matter, and the run is
 * bit-identical to the threaded one for any number of ranks. Structures go
 * as bytes, so all ranks must run the same binary on the same architecture
 * (the library gives the same bits on every CPU; docs/determinism.md).
 * Only the calling thread of a rank calls MPI (MPI_THREAD_FUNNELED). */
#ifdef GAIT_MPI
#define MPI_DEPTH 2
#define TAG_WORK 1   /* rank 0 -> rank: int {first, count}; count 0 ends the population */
#define TAG_RESULT 2 /* rank -> rank 0: mpi_item[count] */

typedef struct mpi_job {
    int count;      /* candidates in the population; 0: quit */
    int batch;      /* candidates per batch (= threads per rank) */
    gait_env env;
    gait_spec spec; /* --model */
    coopt co;       /* --co-opt */
    double horizon; /* --horizon */
    int track;      /* --track */
    robust rb;      /* --robust */
    int have_rj;    /* early rejection with rj */
    reject rj;
} mpi_job;

typedef struct mpi_item {
    int index, status;
    gait_result res;
    outcome out;
} mpi_item;

static int mpi_rank, mpi_size;
static int mpi_busy; /* rank 0 is handing out a population: exiting now must abort the job */

/* Completes a request without spinning a core (MPI's blocking calls poll,
 * which costs a shared or oversubscribed node a core per waiting rank): tests
 * it, sleeping 10 us doubling to 1 ms in between; an evaluation takes 10 ms
 * to 1 s, so the delay is negligible. */
static void mpi_wait(MPI_Request *req, MPI_Status *st)
{
    long ns = 10000;
    int flag;
    for (;;) {
        struct timespec ts;
        MPI_Test(req, &flag, st ? st : MPI_STATUS_IGNORE);
        if (flag) return;
        ts.tv_sec = 0;
        ts.tv_nsec = ns;
        nanosleep(&ts, NULL);
        if (ns < 1000000) ns *= 2;
    }
}

/* MPI_Bcast from rank 0, waiting as mpi_wait() does (every rank uses this,
 * as blocking and non-blocking collectives do not match) */
static void mpi_bcast(void *buf, int count, MPI_Datatype type)
{
    MPI_Request req;
    MPI_Ibcast(buf, count, type, 0, MPI_COMM_WORLD, &req);
    mpi_wait(&req, NULL);
}

/* Rank 0 hands out a population. */
typedef struct mpi_dispatch {
    int count, batch, next, nmsg;
    int *work;         /* 2 ints per message sent */
    MPI_Request *req;  /* one per message sent */
    char *ended;       /* per rank: the end of the population was sent */
} mpi_dispatch;

/* Sends rank w its next batch, or the end of the population once (non-blocking,
 * so that rank 0 never waits on a rank that is itself sending results). */
static void mpi_send_work(mpi_dispatch *d, int w)
{
    int *msg = d->work + 2 * d->nmsg;
    if (d->next < d->count) {
        msg[0] = d->next;
        msg[1] = d->count - d->next < d->batch ? d->count - d->next : d->batch;
        d->next += msg[1];
    } else if (!d->ended[w]) {
        msg[0] = msg[1] = 0;
        d->ended[w] = 1;
    } else
        return;
    MPI_Isend(msg, 2, MPI_INT, w, TAG_WORK, MPI_COMM_WORLD, &d->req[d->nmsg++]);
}

/* Receives one batch of results (from any rank if src < 0) into res/status;
 * returns the sender. */
static int mpi_take_results(mpi_item *items, int batch, int src, gait_result *res, outcome *out,
                            int *status, int count, int *done)
{
    MPI_Status st;
    MPI_Request req;
    int bytes, k, n;
    MPI_Irecv(items, (int)(batch * sizeof *items), MPI_BYTE, src < 0 ? MPI_ANY_SOURCE : src, TAG_RESULT,
              MPI_COMM_WORLD, &req);
    mpi_wait(&req, &st);
    MPI_Get_count(&st, MPI_BYTE, &bytes);
    n = bytes / (int)sizeof *items;
    for (k = 0; k < n; k++) {
        int i = items[k].index;
        if (i < 0 || i >= count) {
            fprintf(stderr, "%s: rank %d sent a result for candidate %d of %d\n", prog, st.MPI_SOURCE, i, count);
            MPI_Abort(MPI_COMM_WORLD, 2);
        }
        res[i] = items[k].res;
        out[i] = items[k].out;
        status[i] = items[k].status;
    }
    *done += n;
    return st.MPI_SOURCE;
}

/* Rank 0: evaluates the count candidates X on all ranks, nthreads threads
 * each; the same contract as eval_all(). */
static void mpi_eval_all(const double *X, int count, const gait_env *env, const gait_spec *spec,
                         const coopt *co, double horizon, int track, const robust *rb, const reject *rj,
                         gait_sim *sims, gait_result *res, outcome *out, int *status, int nthreads)
{
    mpi_job job;
    mpi_dispatch d;
    mpi_item *items;
    int w, k, done = 0, flag, nbatch = (count + nthreads - 1) / nthreads;
    if (mpi_size <= 1) {
        eval_all(X, count, env, spec, co, horizon, track, rb, rj, sims, res, out, status, nthreads);
        return;
    }
    memset(&job, 0, sizeof job);
    job.count = count;
    job.batch = nthreads;
    job.env = *env;
    job.horizon = horizon;
    job.track = track;
    if (rb) job.rb = *rb;
    job.have_rj = rj != NULL;
    if (rj) job.rj = *rj;
    job.spec = *spec;
    job.co = *co;
    mpi_busy = 1;
    mpi_bcast(&job, (int)sizeof job, MPI_BYTE);
    mpi_bcast((void *)X, count * NX, MPI_DOUBLE);
    d.count = count;
    d.batch = nthreads;
    d.next = d.nmsg = 0;
    d.work = xcalloc((size_t)(nbatch + mpi_size) * 2, sizeof *d.work);
    d.req = xcalloc((size_t)(nbatch + mpi_size), sizeof *d.req);
    d.ended = xcalloc((size_t)mpi_size, 1);
    items = xcalloc((size_t)nthreads, sizeof *items);
    for (k = 0; k < MPI_DEPTH; k++)
        for (w = 1; w < mpi_size; w++) mpi_send_work(&d, w);
    while (done < count) {
        if (d.next < d.count) { /* a batch of rank 0's own, then serve who has finished */
            int first = d.next, len = d.count - d.next < d.batch ? d.count - d.next : d.batch;
            d.next += len;
            eval_all(X + (size_t)first * NX, len, env, spec, co, horizon, track, rb, rj, sims ? sims + first : NULL,
                     res + first, out + first, status + first, nthreads);
            done += len;
            for (;;) {
                MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
                if (!flag) break;
                mpi_send_work(&d, mpi_take_results(items, nthreads, -1, res, out, status, count, &done));
            }
        } else {
            mpi_send_work(&d, mpi_take_results(items, nthreads, -1, res, out, status, count, &done));
        }
    }
    for (w = 1; w < mpi_size; w++) mpi_send_work(&d, w); /* the end, where not yet sent */
    for (k = 0; k < d.nmsg; k++) mpi_wait(&d.req[k], NULL);
    mpi_busy = 0;
    free(d.work);
    free(d.req);
    free(d.ended);
    free(items);
}

/* Ranks other than 0: evaluate what rank 0 hands out until it says quit. */
static void mpi_worker(void)
{
    mpi_job job;
    double *X = NULL;
    gait_result *res = NULL;
    outcome *out = NULL;
    int *status = NULL, cap = 0, k;
    mpi_item *items = NULL;
    for (;;) {
        MPI_Request req;
        mpi_bcast(&job, (int)sizeof job, MPI_BYTE);
        if (job.count <= 0) break;
        if (job.count > cap) {
            free(X); free(res); free(out); free(status); free(items);
            cap = job.count;
            out = xcalloc((size_t)cap, sizeof *out);
            X = xcalloc((size_t)cap * NX, sizeof *X);
            res = xcalloc((size_t)cap, sizeof *res);
            status = xcalloc((size_t)cap, sizeof *status);
            items = xcalloc((size_t)cap, sizeof *items);
        }
        mpi_bcast(X, job.count * NX, MPI_DOUBLE);
        for (;;) {
            int msg[2];
            MPI_Irecv(msg, 2, MPI_INT, 0, TAG_WORK, MPI_COMM_WORLD, &req);
            mpi_wait(&req, NULL);
            if (msg[1] <= 0) break;
            if (msg[0] < 0 || msg[1] > job.count - msg[0]) MPI_Abort(MPI_COMM_WORLD, 2);
            eval_all(X + (size_t)msg[0] * NX, msg[1], &job.env, &job.spec, &job.co, job.horizon, job.track,
                     &job.rb, job.have_rj ? &job.rj : NULL, NULL, res + msg[0], out + msg[0], status + msg[0], job.batch);
            for (k = 0; k < msg[1]; k++) {
                memset(&items[k], 0, sizeof items[k]);
                items[k].index = msg[0] + k;
                items[k].status = status[msg[0] + k];
                items[k].res = res[msg[0] + k];
                items[k].out = out[msg[0] + k];
            }
            MPI_Isend(items, (int)(msg[1] * sizeof *items), MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD, &req);
            mpi_wait(&req, NULL);
        }
    }
    free(X); free(res); free(out); free(status); free(items);
}

/* Rank 0 at exit (a return from main, --help, or an error's exit(2)): tell the
 * other ranks to quit, then finalise; in the middle of a population, abort. */
static void mpi_stop(void)
{
    mpi_job job;
    fflush(stdout);
    if (mpi_busy) MPI_Abort(MPI_COMM_WORLD, 2);
    memset(&job, 0, sizeof job);
    mpi_bcast(&job, (int)sizeof job, MPI_BYTE);
    MPI_Finalize();
}

/* Called first in main: ranks other than 0 serve evaluations and exit here. */
static void backend_start(int *argc, char ***argv)
{
    int provided;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &mpi_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &mpi_size);
    if (mpi_rank != 0) {
        mpi_worker();
        MPI_Finalize();
        exit(0);
    }
    if (provided < MPI_THREAD_FUNNELED)
        fprintf(stderr, "%s: note: the MPI library gives no thread support; use --threads 1\n", prog);
    atexit(mpi_stop);
}
#define eval_population mpi_eval_all
#else
static const int mpi_size = 0; /* not an MPI build */
static void backend_start(int *argc, char ***argv) { (void)argc; (void)argv; }
#define eval_population eval_all
#endif

/* ================================================================ helpers */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* linear-interpolation quantile of sorted v[0..n-1] */
static double quantile(const double *v, int n, double q)
{
    double pos = q * (n - 1);
    int k = (int)floor(pos);
    if (k >= n - 1) return v[n - 1];
    return v[k] + (pos - k) * (v[k + 1] - v[k]);
}

/* Maps normalised free coordinates z (a candidate of cmaes_ask, unclipped)
 * to the design vector x, clipped to the box. */
static void to_params(const state *s, const double *z, double *x)
{
    int j;
    memcpy(x, s->start, sizeof s->start);
    for (j = 0; j < s->n; j++) {
        int i = s->free_idx[j];
        double zc = z[j] < s->es.zlo[j] ? s->es.zlo[j] : (z[j] > s->es.zhi[j] ? s->es.zhi[j] : z[j]);
        double xi = s->start[i] + s->scale[i] * zc;
        /* guard against rounding just outside the box */
        if (xi < s->lower[i]) xi = s->lower[i];
        if (xi > s->upper[i]) xi = s->upper[i];
        x[i] = xi;
    }
}

/* shortest %g text that reads back as exactly x */
static const char *fmt_exact(char *buf, size_t cap, double x)
{
    int prec;
    for (prec = 6; prec <= 17; prec++) {
        snprintf(buf, cap, "%.*g", prec, x);
        if (strtod(buf, NULL) == x) break;
    }
    return buf;
}

static void shell_quote(FILE *f, const char *a)
{
    const char *c;
    int plain = *a != '\0';
    for (c = a; *c; c++)
        if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:+,%@", *c))
            plain = 0;
    if (plain) { fputs(a, f); return; }
    fputc('\'', f);
    for (c = a; *c; c++) {
        if (*c == '\'') fputs("'\\''", f);
        else fputc(*c, f);
    }
    fputc('\'', f);
}

/* The command that repeats this run from scratch (bit for bit, any thread
 * count), with every search option explicit. */
static void print_command(FILE *f, const char *argv0, const options *o, const state *s)
{
    gait_env def;
    const gait_env *e = &o->env;
    char b1[40], b2[40], b3[40];
    gait_env_default(&def);
    if (mpi_size > 0) fprintf(f, "mpirun -np %d ", mpi_size);
    /* run as `gait optimize` (examples/gait.c links this program in), the
       command is that verb, two words */
    if (!strcmp(argv0, "gait optimize")) fputs(argv0, f);
    else shell_quote(f, argv0);
    fprintf(f, " --from %s", o->from_default ? "default" : "guess");
    if (o->start_file) { fputs(" --start ", f); shell_quote(f, o->start_file); }
    if (o->model_file) { fputs(" --model ", f); shell_quote(f, o->model_file); }
    if (o->terrain_arg) { fputs(" --terrain ", f); shell_quote(f, o->terrain_arg); }
    {
        int k;
        for (k = 0; k < o->co.n; k++)
            fprintf(f, " --co-opt %s:%s:%s", o->co.name[k], fmt_exact(b1, sizeof b1, o->co.lo[k]),
                    fmt_exact(b2, sizeof b2, o->co.hi[k]));
    }
    fprintf(f, " --seed %" PRIu64 " --pop %d --sigma-rel %s --gens %ld", o->seed, s->lambda0,
            fmt_exact(b1, sizeof b1, o->sigma_rel), o->gens);
    if (o->restarts > 0)
        fprintf(f, " --restarts %d --ipop-factor %s --restart-from %s", o->restarts,
                fmt_exact(b1, sizeof b1, o->ipop_factor), o->restart_from_best ? "best" : "start");
    if (o->max_evals > 0) fprintf(f, " --max-evals %ld", o->max_evals);
    if (o->patience > 0)
        fprintf(f, " --patience %ld --patience-tol %s", o->patience, fmt_exact(b1, sizeof b1, o->patience_tol));
    fprintf(f, " --tol-flat %d", o->tol_flat);
    fprintf(f, " --duration %s --load %s --speed %s", fmt_exact(b1, sizeof b1, e->duration),
            fmt_exact(b2, sizeof b2, e->load), fmt_exact(b3, sizeof b3, e->target_speed));
    if (o->have_incline_deg && e->incline == o->incline_deg * (OPT_PI / 180.0))
        fprintf(f, " --incline %s", fmt_exact(b1, sizeof b1, o->incline_deg));
    else if (e->incline != def.incline)
        fprintf(f, " --env incline=%s", fmt_exact(b1, sizeof b1, e->incline));
    if (e->rtol != def.rtol) fprintf(f, " --env rtol=%s", fmt_exact(b1, sizeof b1, e->rtol));
    if (e->atol != def.atol) fprintf(f, " --env atol=%s", fmt_exact(b1, sizeof b1, e->atol));
    if (e->h_init != def.h_init) fprintf(f, " --env h_init=%s", fmt_exact(b1, sizeof b1, e->h_init));
    if (e->h_min != def.h_min) fprintf(f, " --env h_min=%s", fmt_exact(b1, sizeof b1, e->h_min));
    if (e->h_max != def.h_max) fprintf(f, " --env h_max=%s", fmt_exact(b1, sizeof b1, e->h_max));
    if (e->max_steps != def.max_steps) fprintf(f, " --env max_steps=%ld", e->max_steps);
    if (e->max_evals != def.max_evals) fprintf(f, " --env max_evals=%ld", e->max_evals);
    if (e->integrator != def.integrator)
        fprintf(f, " --env integrator=%s", e->integrator == GAIT_ODE_RKC ? "rkc" : "dopri5");
    if (o->speed_lo > 0 || o->speed_hi > 0)
        fprintf(f, " --speed-band %s:%s", fmt_exact(b1, sizeof b1, o->speed_lo),
                fmt_exact(b2, sizeof b2, o->speed_hi));
    if (o->horizon > 0) fprintf(f, " --horizon %s", fmt_exact(b1, sizeof b1, o->horizon));
    if (o->verify_horizon > 0)
        fprintf(f, " --verify-horizon %s", fmt_exact(b1, sizeof b1, o->verify_horizon));
    if (o->verify_mult > 0)
        fprintf(f, " --verify-multiplier %s", fmt_exact(b1, sizeof b1, o->verify_mult));
    if (o->have_target) fprintf(f, " --target-objective %s", fmt_exact(b1, sizeof b1, o->target));
    if (o->tolx != 1e-9) fprintf(f, " --tol-x %s", fmt_exact(b1, sizeof b1, o->tolx));
    if (o->no_reject && !o->track && o->rb.k < 2) fputs(" --no-reject", f);
    if (o->track) fprintf(f, " --track %s", o->track == TRACK_ALL ? "all" : "angles");
    if (o->rb.k > 1) {
        fprintf(f, " --robust %d --robust-seed %lu", o->rb.k, o->rb.seed);
        fprintf(f, " --robust-rough %s", fmt_exact(b1, sizeof b1, o->rb.rough));
        fprintf(f, " --robust-step %s", fmt_exact(b1, sizeof b1, o->rb.step));
        fprintf(f, " --robust-push %s", fmt_exact(b1, sizeof b1, o->rb.push));
        fprintf(f, " --robust-fmax %s", fmt_exact(b1, sizeof b1, o->rb.fmax));
    }
    fprintf(f, " --threads %d", o->threads);
    fputc('\n', f);
}

/* Speed-band constraint (--speed-band): a walker (no fall) whose mean speed
 * lies outside [lo, hi] ranks behind every walker inside, by its distance
 * from the band, and a faller behind both (a fall just before the end costs
 * little J_fail, and must not beat a slow walker). The key is what CMA-ES
 * ranks by and what "best" means; the objective that is reported is the
 * raw one. */
#define SPEED_BAND_WEIGHT 1000.0 /* objective units per m/s outside the band */
static double band_key_lh(double lo, double hi, const gait_result *r, double f)
{
    double v;
    if (!(hi > 0) || !(f < GAIT_OBJECTIVE_INVALID)) return f;
    if (r->j_fail > 0) return f + SPEED_BAND_WEIGHT * (0.01 + lo + hi);
    v = r->speed < lo ? lo - r->speed : r->speed > hi ? r->speed - hi : 0.0;
    return v > 0 ? f + SPEED_BAND_WEIGHT * (0.01 + v) : f;
}

static double band_key(const options *o, const gait_result *r, double f)
{
    return band_key_lh(o->speed_lo, o->speed_hi, r, f);
}

/* Horizon constraint (--horizon H): a candidate that did not walk H s (it
 * fell within the duration, or after it when continued to H), or whose heel
 * strikes do not alternate, ranks behind every one that did, and the sooner
 * it fell the further behind, on top of its band key. The weight exceeds any band key of a walker of the
 * duration (at most 1000 (0.01 + speed error) above its objective), so
 * walking the horizon comes first, then the band, then the objective. A
 * search without --horizon ranks by the band key alone, as before. */
#define HORIZON_WEIGHT 1e4 /* objective units */
static double rank_key(const options *o, const gait_result *r, double f, double walked)
{
    double k = band_key(o, r, f);
    if (!(o->horizon > o->env.duration) || !(f < GAIT_OBJECTIVE_INVALID)) return k;
    /* a walker whose heel strikes do not alternate (the legs' counts differ
     * by more than one: a shuffle or a limp) ranks as one that fell just
     * before the horizon */
    if (walked >= o->horizon &&
        abs(r->heel_strikes_leg[0] - r->heel_strikes_leg[1]) > 1)
        walked = o->horizon - 1e-3;
    if (walked >= o->horizon) return k;
    return k + HORIZON_WEIGHT * (1.0 + (o->horizon - walked) / o->horizon);
}

static void print_terms(const gait_result *r)
{
    printf("j_fail %.4g j_vel %.4g j_head %.4g j_effort %.4g speed %.4g m/s t_fall %.4g s",
           r->j_fail, r->j_vel, r->j_head, r->j_effort, r->speed, r->t_fall);
}

/* ======================================================== problem set-up */

/* Builds the start vector, the box, the scales and the free set (new runs). */
static void setup_problem(const options *o, state *s)
{
    int i, j, n = 0, pk;
    if (o->from_default) gait_params_default(s->start);
    else gait_params_guess(s->start);
    pk = o->start_file ? tk_preset_form(prog, o->start_file) : -1;
    if (pk == -2) exit(3); /* preset:NAME with no such preset (message printed) */
    if (pk >= 0) {         /* --start preset:NAME (toolkit.h): the preset's vector */
        gait_env pe;
        if (gait_preset(pk, s->start, &pe) != GAIT_OK) exit(3);
    } else if (o->start_file) {
        size_t len;
        int line = 0, st;
        char *text = tk_read_file(o->start_file, 0, &len);
        if (!text) { /* a file error: exit 3, as the gait tool's (docs/cli.md) */
            fprintf(stderr, "%s: cannot read --start file '%s'\n", prog, o->start_file);
            exit(3);
        }
        st = gait_params_parse(text, len, s->start, &line);
        free(text);
        if (st != GAIT_OK) {
            fprintf(stderr, "%s: %s:%d: %s\n", prog, o->start_file, line, gait_status_string(st));
            exit(2);
        }
    }
    for (i = 0; i < GAIT_NPARAM; i++) {
        double lo = gait_param_lower(i), hi = gait_param_upper(i), x = s->start[i], typ;
        s->lower[i] = lo;
        s->upper[i] = hi;
        if (!isfinite(x)) die("start value of %s is not finite", gait_param_name(i));
        if (!(lo < hi)) { /* fixed variable: held at its start value */
            if (x != lo)
                fprintf(stderr, "%s: note: fixed variable %s held at %.17g (range [%g, %g])\n", prog,
                        gait_param_name(i), x, lo, hi);
            s->scale[i] = 0.0;
            continue;
        }
        if (x < lo || x > hi) {
            fprintf(stderr, "%s: warning: start value %.17g of %s outside [%g, %g]; clipped\n", prog, x,
                    gait_param_name(i), lo, hi);
            s->start[i] = x = x < lo ? lo : hi;
        }
        if (i >= QD0_FIRST && i <= QD0_LAST) typ = fmax(fabs(x), 0.1);
        else {
            typ = fmax(fabs(x), 1e-3);
            if (isfinite(hi - lo)) typ = fmax(typ, 0.05 * (hi - lo));
        }
        s->scale[i] = o->sigma_rel * typ;
        s->free_idx[n++] = i;
    }
    /* the co-optimised model fields: from the model's values, the scale a
     * quarter of the range (a device often starts off, at its bound 0) */
    for (j = 0; j < o->co.n; j++) {
        double lo = o->co.lo[j], hi = o->co.hi[j], x = 0.0;
        i = GAIT_NPARAM + j;
        spec_field_value(&o->spec, o->co.name[j], &x);
        if (x < lo || x > hi) {
            fprintf(stderr, "%s: note: the model's %s = %.17g is outside the --co-opt range [%g, %g]; "
                            "the search starts at %g\n", prog, o->co.name[j], x, lo, hi, x < lo ? lo : hi);
            x = x < lo ? lo : hi;
        }
        s->start[i] = x;
        s->lower[i] = lo;
        s->upper[i] = hi;
        s->scale[i] = o->sigma_rel * fmax(fabs(x), 0.25 * (hi - lo));
        s->free_idx[n++] = i;
    }
    if (n == 0) die("%s", "no free variables");
    s->n = n;
}

static void derive_box(state *s)
{
    int j;
    for (j = 0; j < s->n; j++) {
        int i = s->free_idx[j];
        s->es.zlo[j] = (s->lower[i] - s->start[i]) / s->scale[i];
        s->es.zhi[j] = (s->upper[i] - s->start[i]) / s->scale[i];
    }
}

static void init_search(const options *o, state *s)
{
    /* the scales already contain --sigma-rel: sigma 1, mean 0 = the start */
    engine_init(s, o->lambda, o->seed);
    s->gen = 0;
    s->nevals = s->ninvalid = 0;
    s->elapsed = 0;
    s->best_f = HUGE_VAL;
    s->best_gen = s->best_eval = 0;
    s->restart = 0;
    s->lambda0 = s->es.lambda;
    s->run_gen0 = s->run_eval0 = 0;
    s->run_best_f = HUGE_VAL;
    s->rej_thr = HUGE_VAL;
}

/* ================================================================ restarts */

/* Population of run r: round(lambda0 K^r), at most 100000. */
static int restart_lambda(int lambda0, double factor, int r)
{
    double l = floor(lambda0 * pow(factor, (double)r) + 0.5);
    return l > 100000.0 ? 100000 : (int)l;
}

/* Starts run s->restart + 1 (IPOP-CMA-ES, Auger & Hansen 2005): a larger
 * population, and the initial distribution of the first run (sigma = 1,
 * C = I, fresh paths and bound-penalty weights) around the start vector or,
 * with --restart-from best, around the best vector so far. Draws no random
 * numbers (cmaes_restart re-derives the strategy parameters); the caller
 * re-allocates its buffers. */
static void start_new_run(const options *o, state *s)
{
    int j;
    double *m0 = xcalloc((size_t)s->n, sizeof(double));
    s->restart++;
    s->run_gen0 = s->gen;
    s->run_eval0 = s->es.counteval;
    for (j = 0; j < s->n; j++) {
        int i = s->free_idx[j];
        m0[j] = o->restart_from_best ? (s->best_x[i] - s->start[i]) / s->scale[i] : 0.0;
    }
    if (cmaes_restart(&s->es, restart_lambda(s->lambda0, o->ipop_factor, s->restart), m0) != 0)
        die("%s", "out of memory");
    free(m0);
    s->run_best_f = HUGE_VAL;
    s->rej_thr = HUGE_VAL; /* a new population: no previous generation of this run */
    s->ref_f = HUGE_VAL;
    s->ref_gen = s->gen;
}

/* Why the current run should end (a stop rule of this run), or NULL.
 * Evaluated from the state alone, so a resumed checkpoint decides exactly
 * as the uninterrupted run did; stopping options may differ on resume. */
static const char *run_stop_reason(const options *o, const state *s, char *buf, size_t cap)
{
    double v;
    switch (cmaes_stop(&s->es, o->tolx, COND_MAX, &v)) {
    case CMAES_STOP_NONFINITE: return "non-finite step size";
    case CMAES_STOP_TOLX:
        snprintf(buf, cap, "step size collapsed (sigma*sqrt(max C_ii) = %.3g < --tol-x %.3g)", v, o->tolx);
        return buf;
    case CMAES_STOP_COND:
        snprintf(buf, cap, "covariance matrix ill-conditioned (condition %.3g > %.0e)", v, COND_MAX);
        return buf;
    default: break;
    }
    if (o->patience > 0 && s->gen - s->ref_gen >= o->patience) {
        snprintf(buf, cap, "no improvement by more than %g (relative) in %ld generations", o->patience_tol,
                 o->patience);
        return buf;
    }
    if (o->tol_flat > 0 && s->es.flat_count >= o->tol_flat) {
        snprintf(buf, cap, "flat fitness in %d generations in a row", s->es.flat_count);
        return buf;
    }
    if (s->gen - s->run_gen0 >= o->gens) return "maximum generation reached";
    return NULL;
}

/* The per-population work arrays (the engine has its own). */
typedef struct buffers {
    double *X, *fraw, *fsel, *sorted;
    gait_result *res;
    outcome *out;
    gait_sim *sims;             /* each candidate's sim, kept for completing a stopped one */
    int *idx;
    double *walked;
    int *status;
} buffers;

static void buffers_alloc(buffers *b, int lambda)
{
    b->X = xcalloc((size_t)lambda * NX, sizeof(double));
    b->fraw = xcalloc((size_t)lambda, sizeof(double));
    b->fsel = xcalloc((size_t)lambda, sizeof(double));
    b->sorted = xcalloc((size_t)lambda, sizeof(double));
    b->res = xcalloc((size_t)lambda, sizeof *b->res);
    b->walked = xcalloc((size_t)lambda, sizeof *b->walked);
    b->out = xcalloc((size_t)lambda, sizeof *b->out);
    b->sims = xcalloc((size_t)lambda, sizeof *b->sims);
    b->idx = xcalloc((size_t)lambda, sizeof *b->idx);
    b->status = xcalloc((size_t)lambda, sizeof *b->status);
}

static void buffers_free(buffers *b)
{
    free(b->X); free(b->fraw); free(b->fsel); free(b->sorted); free(b->res); free(b->walked);
    free(b->out); free(b->sims); free(b->idx); free(b->status);
}

/* --verify: gait_env_default (its integrator, tolerances and budgets) with
 * the search's condition (incline, load, duration, target speed). */
static void verify_env(const options *o, gait_env *v)
{
    gait_env_default(v);
    v->incline = o->env.incline;
    v->load = o->env.load;
    v->duration = o->env.duration;
    v->target_speed = o->env.target_speed;
    v->terrain = o->env.terrain;
}

/* Re-evaluates the new best under the verifying env; it becomes the verified
 * best if its band key there is lower (the key of each is derived from its
 * result, as the best's is, so a --speed-band changed on resume applies to
 * both). Runs on the main thread, after the CMA-ES update has used the
 * generation, so it never changes the search. */
static void verify_vec(const options *o, state *s, const double *x, long gen, long eval)
{
    gait_env v;
    gait_result r;
    gait_spec cs; /* the vector's model (with --co-opt, its fields) */
    int st;
    double key, walked, vh;
    verify_env(o, &v);
    coopt_spec(&o->spec, &o->co, x, &cs);
    vh = o->verify_horizon > 0 ? o->verify_horizon : o->horizon;
    {
        outcome out;
        /* a robust search ranks its verified bests by its own key: the mean
         * objective over its scenarios, here under the verifying integrator;
         * the walk it must show is the condition's (scenario 0's) */
        st = o->rb.k > 1 ? eval_robust(x, &v, &cs, vh, &o->rb, &r, &out)
                         : eval_horizon(x, &v, &cs, vh, NULL, NULL, &r, &out);
        walked = out.walked;
    }
    s->ver_count++;
    if ((st != GAIT_OK && !budget_stop(st)) || !isfinite(r.objective)) return;
    /* with --verify-horizon: once the run continued to vh walks it, fresh
     * runs of vh s must walk it under DOPRI5 at rtol 1e-5 and 1e-7 and RKC
     * at 1e-4 (the shipping criteria of docs/stability.md, measured as gait
     * stability and make check-stability measure them); walked is the
     * shortest. A fresh run is not the continued one: its steps do not stop
     * at the duration, and a gait near the edge can walk one and not the
     * other. */
    if (o->verify_horizon > v.duration && walked >= vh) {
        int k;
        for (k = 0; k < 3; k++) {
            gait_env w = v;
            double wk;
            if (k == 1) w.rtol = 1e-7;
            if (k == 2) {
                w.integrator = GAIT_ODE_RKC;
                w.rtol = 1e-4;
            }
            wk = walk_fresh(x, &w, &cs, vh);
            if (wk < walked) walked = wk;
        }
    }
    /* with --verify-multiplier: the stride-to-stride decay of a push
     * (gait_stability_multiplier, docs/stability.md) for 10 and 20 N at
     * rtol 1e-5 and 10 N at 1e-7 must be below the bound and agree within
     * 0.1; a gait that fails ranks as one that fell just before the
     * horizon */
    if (o->verify_mult > 0 && vh > v.duration && walked >= vh) {
        static const double push[3] = {10.0, 20.0, 10.0};
        gait_sim *work = xcalloc(2, sizeof *work);
        double m[3], lo = HUGE_VAL, hi = -HUGE_VAL;
        int k, ok = 1;
        for (k = 0; k < 3; k++) {
            gait_env w = v;
            gait_multiplier gm;
            if (k == 2) w.rtol = 1e-7;
            if (gait_stability_multiplier(x, &w, &cs, 20.0, push[k], 8, work, &gm) != GAIT_OK)
                ok = 0;
            m[k] = gm.multiplier;
            if (m[k] < lo) lo = m[k];
            if (m[k] > hi) hi = m[k];
        }
        free(work);
        if (!ok || !(hi < o->verify_mult) || hi - lo > 0.1) walked = vh - 1e-3;
        printf("verify: multiplier estimates %.3f %.3f %.3f: %s\n", m[0], m[1], m[2],
               walked >= vh ? "pass" : "fail");
    }
    {
        options ov = *o; /* ranked against the verifying horizon */
        ov.horizon = vh;
        key = rank_key(&ov, &r, r.objective, walked);
        if (s->ver_have && !(key < rank_key(&ov, &s->ver_res, s->ver_res.objective, s->ver_walked)))
            return;
    }
    s->ver_have = 1;
    s->ver_gen = gen;
    s->ver_eval = eval;
    s->ver_res = r;
    s->ver_walked = walked;
    memcpy(s->ver_x, x, sizeof s->ver_x);
    write_params(o->verify, "verified objective", s->ver_x, &s->ver_res, s->ver_gen, s->ver_eval, &v,
                 o->verify_model);
    write_model(o->verify_model, "verified vector", o, s->ver_x, s->ver_gen, s->ver_eval);
    printf("verified: the best of generation %ld under DOPRI5 (gait_env_default): objective %.10g, "
           "speed %.4g m/s, t_fall %.4g s", s->ver_gen, r.objective, r.speed, r.t_fall);
    if (vh > v.duration) printf(", walked %.6g of %.6g s", walked, vh);
    printf("\n");
}

static void verify_best(const options *o, state *s)
{
    verify_vec(o, s, s->best_x, s->best_gen, s->best_eval);
}

/* h:mm:ss */
static const char *fmt_hms(char *buf, size_t cap, double sec)
{
    long t = sec > 0 && sec < 1e9 ? (long)(sec + 0.5) : 0;
    snprintf(buf, cap, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    return buf;
}

/* =================================================================== main */

/* The program: build/optimize runs it as main; examples/gait.c links it in
 * (built with -DGAIT_LINKED, no main) and runs it in a child process. */
int gait_optimize_main(int argc, char **argv)
{
    options o;
    state s;
    buffers b;
    int n, lambda, i, j, k, resumed = 0, rc = 0;
    double *X, *fraw, *fsel, *sorted, *walked;
    outcome *out;
    gait_result *res;
    int *status;
    FILE *logf = NULL;
    const char *stop = NULL;
    char stopbuf[256], runbuf[256];
    double t_session0 = tk_now(), elapsed0, t_start = t_session0;
    long nevals_session0;
    set_prog();

    backend_start(&argc, &argv); /* MPI: ranks other than 0 evaluate, and end there */
    parse_args(argc, argv, &o);
    memset(&s, 0, sizeof s);

    if (strcmp(gait_version(), GAIT_VERSION_STRING) != 0)
        fprintf(stderr, "%s: warning: header %s but library %s\n", prog, GAIT_VERSION_STRING, gait_version());

    if (o.resume) {
        if (o.search_given)
            fprintf(stderr, "%s: note: --resume: search options of the command line are "
                            "ignored; the checkpoint's are used\n", prog);
        if (load_checkpoint(o.resume, &o, &s) != 0) return 2;
        if (!o.checkpoint) o.checkpoint = o.resume;
        resumed = 1;
    }
    if (env_error(stderr, prog, &o.env)) exit(2);
    if (o.track) { /* a pre-search: its key is not the objective (docs/optimize.md, "Tracking") */
        if (o.horizon > 0 || o.verify || o.verify_horizon > 0 || o.verify_mult > 0)
            die("%s", "--track takes no --horizon, --verify, --verify-horizon or --verify-multiplier: its "
                      "result is a start for a search of the paper's objective, which verifies");
        o.no_reject = 1; /* the bound is the paper's objective's */
    }
    if (o.rb.k > 1) { /* a robust search (docs/optimize.md, "Robust gaits") */
        if (o.track) die("%s", "--robust and --track exclude each other");
        o.no_reject = 1; /* the bound is of one run's objective, not of the scenarios' mean */
    }
    /* a candidate's budget that no run can reach its end with (through
     * --horizon, if longer) */
    if (budget_error(stderr, prog, &o.env, o.horizon > o.env.duration ? o.horizon : o.env.duration,
                     "--max-calls, --env max_evals"))
        exit(2);
    gait_spec_default(&o.spec);
    if (o.model_file && !strncmp(o.model_file, TK_PRESET_FORM, sizeof TK_PRESET_FORM - 1)) {
        /* --model preset:NAME (toolkit.h): the preset's model, by name */
        int bad = tk_load_model(prog, o.model_file, 0, &o.spec);
        if (bad) exit(bad);
    } else if (o.model_file) { /* the model (--model; re-read on --resume) */
        size_t len;
        int bad;
        char *text = tk_read_file(o.model_file, 0, &len);
        if (!text) {
            fprintf(stderr, "%s: cannot read --model file '%s'\n", prog, o.model_file);
            exit(3);
        }
        bad = model_error(stderr, prog, o.model_file, text, len, &o.spec);
        free(text);
        if (bad) exit(bad);
    }
    coopt_check(&o.co, &o.spec); /* the co-optimised fields and bounds, against the model */
    if (!resumed) { /* a new search: the start, its box and scales (after the model: --co-opt's start) */
        if (o.lambda == 0) {
            int nfree = o.co.n;
            for (i = 0; i < GAIT_NPARAM; i++)
                if (gait_param_lower(i) < gait_param_upper(i)) nfree++;
            o.lambda = 4 + (int)floor(3.0 * log((double)(nfree > 0 ? nfree : 1)));
        }
        setup_problem(&o, &s);
        init_search(&o, &s);
    }
    if (o.co.n > 0) { /* the models written beside --out and --verify */
        if (o.out) o.out_model = xcalloc(strlen(o.out) + 7, 1), sprintf(o.out_model, "%s.model", o.out);
        if (o.verify)
            o.verify_model = xcalloc(strlen(o.verify) + 7, 1), sprintf(o.verify_model, "%s.model", o.verify);
    }
    {
        const char *const opt[7] = {"--out", "--verify", "--checkpoint", "--log", "--out (its model)",
                                    "--verify (its model)", "--trace"};
        const char *const path[7] = {o.out, o.verify, o.checkpoint, o.log, o.out_model, o.verify_model,
                                     o.trace};
        check_outputs(opt, path, 7);
    }
    n = s.n;
    lambda = s.es.lambda;
    derive_box(&s);
    buffers_alloc(&b, lambda);
#define BIND_BUFFERS() (X = b.X, fraw = b.fraw, fsel = b.fsel, sorted = b.sorted, res = b.res, \
                        walked = b.walked, out = b.out, status = b.status)
    BIND_BUFFERS();

    printf("gait optimize: library %s, CMA-ES in %d of %d variables, lambda %d, mu %d, "
           "mu_eff %.3f, seed %" PRIu64 ", threads %d",
           gait_version(), n, GAIT_NPARAM + o.co.n, lambda, s.es.mu, s.es.mueff, o.seed, o.threads);
    if (mpi_size > 0) printf(" per rank, MPI ranks %d", mpi_size);
    printf("\n");
    printf("env: incline %.6g rad (%.6g deg), load %g kg, duration %g s, target speed %g m/s, "
           "integrator %s, rtol %g\n",
           o.env.incline, o.env.incline * 180.0 / OPT_PI, o.env.load, o.env.duration, o.env.target_speed,
           o.env.integrator == GAIT_ODE_RKC ? "RKC" : "DOPRI5", o.env.rtol);
    printf("start: %s%s%s, sigma-rel %g\n", o.from_default ? "default" : "guess",
           o.start_file ? " + " : "", o.start_file ? o.start_file : "", o.sigma_rel);
    if (o.model_file) printf("model: %s (gait_spec over model.md's)\n", o.model_file);
    for (k = 0; k < o.co.n; k++)
        printf("co-opt: model field %s in [%g, %g], from %.6g\n", o.co.name[k], o.co.lo[k], o.co.hi[k],
               s.start[GAIT_NPARAM + k]);
    if (o.env.terrain.kind != GAIT_TERRAIN_FLAT) {
        char tb[160];
        printf("terrain: %s (%s)\n", terrain_describe(&o.env.terrain, tb, sizeof tb),
               o.terrain_arg ? o.terrain_arg : "from the checkpoint");
    }
    if (o.track)
        printf("track: %s of Bovi 2011 medium: the objective below is the tracking objective + 500000 J_fail "
               "+ 50 J_vel (a start, not a prediction)\n", o.track == TRACK_ALL ? "angles, moments and GRF"
                                                                                 : "the joint angles");
    if (o.rb.k > 1)
        printf("robust: the objective below is the mean over %d scenarios (seed %lu: the condition, rough "
               "ground %g m, steps %g m down and up, pushes %g N, F_max x (1 -/+ %g)); docs/optimize.md\n",
               o.rb.k, o.rb.seed, o.rb.rough, o.rb.step, o.rb.push, o.rb.fmax);
    if (o.restarts > 0)
        printf("restarts: up to %d (IPOP: population lambda0 %d x %g per restart, each from the %s)%s\n",
               o.restarts, s.lambda0, o.ipop_factor, o.restart_from_best ? "best so far" : "start",
               o.max_evals > 0 ? "" : "; no --max-evals budget");
    if (o.max_evals > 0) printf("budget: %ld evaluations\n", o.max_evals);

    if (o.log) {
        long pos;
        logf = fopen(o.log, resumed ? "a" : "w");
        if (!logf) die("cannot open --log file '%s'", o.log);
        fseek(logf, 0, SEEK_END);
        pos = ftell(logf);
        if (pos <= 0)
            fprintf(logf, "generation,evaluations,best,gen_best,gen_median,sigma,axis_ratio,"
                          "j_fail,j_vel,j_head,j_effort,speed,t_fall,invalid,elapsed_s,evals_per_s,"
                          "run,lambda,stopped,inexact,sim_s,calls,saved_s\n");
        fflush(logf);
    }

    if (resumed) {
        printf("resumed from %s at generation %ld (run %d, lambda %d): best %.10g, sigma %.4g, "
               "%ld evaluations\n", o.resume, s.gen, s.restart, s.es.lambda, s.best_f, s.es.sigma, s.nevals);
        if (o.verify && s.ver_recheck && o.verify_horizon > o.env.duration) {
            /* verified by continued runs only (before version 8): verified
               again by this version's rule, then the current best too */
            double x[NX];
            memcpy(x, s.ver_x, sizeof x);
            s.ver_have = 0;
            printf("verify: the checkpoint's verified best (generation %ld) is verified again with "
                   "fresh runs of %g s\n", s.ver_gen, o.verify_horizon);
            verify_vec(&o, &s, x, s.ver_gen, s.ver_eval);
            verify_best(&o, &s);
        }
        if (o.verify && !s.ver_have) verify_best(&o, &s); /* a checkpoint from before --verify */
    } else {
        /* generation 0: the start vector itself (does not enter CMA-ES) */
        int st;
        double t0 = tk_now();
        outcome out0;
        gait_spec cs0; /* the start's model (with --co-opt, its fields) */
        coopt_spec(&o.spec, &o.co, s.start, &cs0);
        st = o.track      ? eval_track(s.start, &o.env, &cs0, o.track, &s.best_res, &out0)
             : o.rb.k > 1 ? eval_robust(s.start, &o.env, &cs0, o.horizon, &o.rb, &s.best_res, &out0)
                          : eval_horizon(s.start, &o.env, &cs0, o.horizon, NULL, NULL, &s.best_res, &out0);
        s.best_walked = out0.walked;
        if ((st == GAIT_EMAXEVALS && o.env.max_evals > 0) || (st == GAIT_EMAXSTEPS && o.env.max_steps > 0)) {
            /* the candidates' budget stops the start: it would stop every
             * candidate near it, and score each as a fall there */
            fprintf(stderr, "%s: the budget of each run (%s %ld) stopped the start vector at t "
                    "= %.3f s, before the end of its %g s run (%ld derivative calls, %ld steps): "
                    "every candidate near it would be stopped too and scored as a fall there; "
                    "raise it, or give 0 (scaled with the duration)\n", prog,
                    st == GAIT_EMAXEVALS ? "--max-calls / --env max_evals" : "--env max_steps",
                    st == GAIT_EMAXEVALS ? o.env.max_evals : o.env.max_steps, s.best_res.t_end,
                    o.horizon > o.env.duration ? o.horizon : o.env.duration, s.best_res.evals,
                    s.best_res.steps + s.best_res.rejected);
            exit(2);
        }
        if (budget_stop(st))
            fprintf(stderr, "%s: warning: the start vector was stopped by a budget: %s (scored "
                            "as a fall at %.3f s)\n", prog, gait_status_string(st), s.best_res.t_end);
        else if (st != GAIT_OK || !isfinite(s.best_res.objective)) {
            fprintf(stderr, "%s: warning: evaluating the start vector: %s\n", prog, gait_status_string(st));
            s.best_res.objective = GAIT_OBJECTIVE_INVALID;
            s.ninvalid++;
        }
        s.nevals = 1;
        s.best_f = s.best_res.objective;
        s.best_gen = 0;
        s.ref_f = rank_key(&o, &s.best_res, s.best_f, s.best_walked);
        s.run_best_f = s.ref_f;
        s.ref_gen = 0;
        s.best_eval = 1;
        memcpy(s.best_x, s.start, sizeof s.best_x);
        s.elapsed = tk_now() - t0;
        printf("gen %4d  start objective %.10g  (%.2f s)  ", 0, s.best_f, s.elapsed);
        print_terms(&s.best_res);
        printf("\n");
        if (o.rb.k > 1) robust_print(s.start, &o.env, &o.spec, &o.rb);
        fflush(stdout);
        write_best(&s, &o);
        if (o.verify) verify_best(&o, &s);
        write_checkpoint(&s, &o);
    }
    elapsed0 = s.elapsed;
    t_session0 = tk_now();
    nevals_session0 = s.nevals;

    for (;;) {
        double tg0, tg, rate, med, gbest_f, iqr, rej_used, pen_before;
        int nvalid, ninv, nbudget, nstop, inexact = 0, gbest, improved = 0, flags;
        const char *why;

        /* ---- the stop rules, from the (checkpointed) state: the whole
         * search, then this run (which may restart) */
        if (o.have_target && s.best_f <= o.target) {
            stop = "target objective reached";
            break;
        }
        if (o.max_evals > 0 && s.nevals >= o.max_evals) {
            snprintf(stopbuf, sizeof stopbuf, "evaluation budget used (%ld >= --max-evals %ld)", s.nevals,
                     o.max_evals);
            stop = stopbuf;
            break;
        }
        why = run_stop_reason(&o, &s, runbuf, sizeof runbuf);
        if (why && s.restart < o.restarts) {
            printf("run %d ended: %s (best of the run %.10g, %ld generations, %ld evaluations)\n", s.restart,
                   why, s.run_best_f, s.gen - s.run_gen0, s.es.counteval - s.run_eval0);
            start_new_run(&o, &s);
            buffers_free(&b);
            lambda = s.es.lambda;
            buffers_alloc(&b, lambda);
            BIND_BUFFERS();
            printf("restart %d of %d at generation %ld: lambda %d, mu %d, mu_eff %.3f, from the %s, "
                   "sigma 1 (best so far %.10g)\n", s.restart, o.restarts, s.gen, lambda, s.es.mu, s.es.mueff,
                   o.restart_from_best ? "best so far" : "start", s.best_f);
            fflush(stdout);
            write_checkpoint(&s, &o);
            continue;
        }
        if (why) {
            if (why == runbuf) {
                snprintf(stopbuf, sizeof stopbuf, "%s", runbuf);
                why = stopbuf;
            }
            stop = why;
            break;
        }
        /* the session's wall-clock limit, between generations: the state
         * (and the checkpoint written after the last generation) is that
         * of a generation's end */
        if (o.max_time > 0 && tk_now() - t_start >= o.max_time) {
            snprintf(stopbuf, sizeof stopbuf, "wall-clock limit reached (--max-time %g s: %.1f s in this "
                     "session)%s", o.max_time, tk_now() - t_start,
                     o.checkpoint ? "; --resume continues the search from its checkpoint, bit for bit"
                                  : "; no --checkpoint, so the search cannot be continued");
            stop = stopbuf;
            break;
        }

        tg0 = tk_now();
        s.gen++;

        /* ---- sample lambda candidates (main thread; fixed order): the
         * engine's X (normalised, unclipped) to design vectors; its dist
         * (weighted squared distance from the box) becomes the penalty below */
        cmaes_ask(&s.es);
        for (k = 0; k < lambda; k++) to_params(&s, s.es.X + (size_t)k * n, X + (size_t)k * NX);

        /* ---- evaluate in parallel, with early rejection against the
         * threshold fixed by the previous generation (docs/optimize.md) */
        rej_used = o.no_reject ? HUGE_VAL : s.rej_thr;
        {
            reject rj;
            rj.thr = rej_used;
            rj.speed_lo = o.speed_lo;
            rj.speed_hi = o.speed_hi;
            eval_population(X, lambda, &o.env, &o.spec, &o.co, o.horizon, o.track, &o.rb,
                            rj.thr < HUGE_VAL ? &rj : NULL,
                            b.sims, res, out, status, o.threads);
        }
        for (k = 0, nstop = 0; k < lambda; k++) nstop += out[k].stopped != REJ_NONE;
        s.rej_stopped += nstop;
        s.rej_gens += nstop > 0;
        /* ---- run on to their ends the stopped candidates that the
         * selection needs: until at least mu finished ones rank below every
         * stopped one's bound (with the penalty weight as it stands), the
         * stopped ones with the lowest bounds, ties by index */
        for (;;) {
            int nbelow = 0, nneed, m = 0;
            double lowest = HUGE_VAL;
            for (k = 0; k < lambda; k++) {
                fsel[k] = (out[k].stopped ? out[k].lb : rank_key(&o, &res[k], res[k].objective, out[k].walked)) +
                          s.es.pen_base * s.es.dist[k];
                if (out[k].stopped && fsel[k] < lowest) lowest = fsel[k];
            }
            if (!(lowest < HUGE_VAL)) break;
            for (k = 0; k < lambda; k++)
                if (!out[k].stopped && fsel[k] < lowest) nbelow++;
            if (nbelow >= s.es.mu) break;
            for (nneed = s.es.mu - nbelow; m < nneed; m++) {
                int pick = -1;
                for (k = 0; k < lambda; k++) {
                    int taken = 0, q;
                    for (q = 0; q < m; q++) taken |= b.idx[q] == k;
                    if (out[k].stopped && !taken && (pick < 0 || fsel[k] < fsel[pick])) pick = k;
                }
                if (pick < 0) break;
                b.idx[m] = pick;
            }
            complete_stopped(X, b.idx, m, &o.env, &o.spec, &o.co, o.horizon, b.sims, res, out, status, o.threads);
            s.rej_completed += m;
        }
        s.nevals += lambda; /* s.es.counteval: by cmaes_tell */

        /* ---- objective statistics; a stopped candidate counts with the
         * lower bound it had reached (its R and key are above it) */
        ninv = 0;
        nvalid = 0;
        nbudget = 0;
        nstop = 0;
        gbest = -1;
        for (k = 0; k < lambda; k++) {
            const outcome *ok_ = &out[k];
            walked[k] = ok_->walked;
            s.sim_spent += ok_->sim_t;
            s.calls_spent += ok_->calls;
            if (ok_->stopped) {
                nstop++;
                /* not run: the rest of the duration, and the continuation */
                s.sim_saved += (o.env.duration - ok_->sim_t) +
                               (o.horizon > o.env.duration ? o.horizon - o.env.duration : 0.0);
                fraw[k] = ok_->stopped == REJ_RUN ? ok_->lb : res[k].objective;
                sorted[nvalid++] = fraw[k];
                continue;
            }
            fraw[k] = res[k].objective;
            nbudget += budget_stop(status[k]);
            if ((status[k] != GAIT_OK && !budget_stop(status[k])) || fraw[k] >= GAIT_OBJECTIVE_INVALID)
                ninv++;
            else sorted[nvalid++] = fraw[k];
            if (gbest < 0 ||
                rank_key(&o, &res[k], fraw[k], walked[k]) < rank_key(&o, &res[gbest], fraw[gbest], walked[gbest]))
                gbest = k;
        }
        s.ninvalid += ninv;
        qsort(sorted, (size_t)nvalid, sizeof(double), cmp_double);
        /* Bound penalty (after the boundary handling of Hansen et al. 2009 /
         * cmaes.m, simplified; docs/optimize.md; cmaes_penalize): the base
         * weight is 2 IQR(f) / (n sigma^2 mean(diag C)), set in the first
         * generation with a candidate outside the box and afterwards only
         * lowered, when the objective's spread has collapsed (by more than
         * 1000x) - e.g. once the walker stops falling; per-variable factors
         * bmult grow where the mean drifts out of the box (cmaes_tell). */
        iqr = nvalid >= 2 ? quantile(sorted, nvalid, 0.75) - quantile(sorted, nvalid, 0.25) : 0.0;
        for (k = 0; k < lambda; k++)
            fsel[k] = out[k].stopped ? out[k].lb : rank_key(&o, &res[k], fraw[k], walked[k]);
        pen_before = s.es.pen_base;
        cmaes_penalize(&s.es, iqr, fsel);
        for (k = 0; k < lambda; k++) sorted[k] = fraw[k];
        qsort(sorted, (size_t)lambda, sizeof(double), cmp_double);
        med = lambda % 2 ? sorted[lambda / 2] : 0.5 * (sorted[lambda / 2 - 1] + sorted[lambda / 2]);
        if (gbest < 0) { /* every candidate stopped: the generation's best is unknown */
            gbest = 0;
            for (k = 1; k < lambda; k++)
                if (fsel[k] < fsel[gbest]) gbest = k;
        }
        gbest_f = fraw[gbest];
        /* ---- the rejection's bookkeeping: the selection is exactly that of
         * a full evaluation when at least mu finished candidates rank below
         * every stopped one's bound (so below its key; with the threshold
         * chosen so, that is the usual case) and the
         * penalty weight did not move with the stopped candidates' bounds in
         * the IQR; the next threshold is the mu-th best key of this
         * generation, and never below the best so far */
        if (nstop > 0) {
            int below = 0;
            double lowest = HUGE_VAL; /* the lowest key a stopped candidate can have */
            for (k = 0; k < lambda; k++)
                if (out[k].stopped && fsel[k] < lowest) lowest = fsel[k];
            for (k = 0; k < lambda; k++)
                if (!out[k].stopped && fsel[k] < lowest) below++;
            if (below < s.es.mu || s.es.pen_base != pen_before) {
                s.rej_inexact++;
                inexact = 1;
            }
            /* nstop counts those left stopped after the completion: each is
               ranked among the worst by its bound, so C may differ */
            s.rej_cdiff++;
        }
        /* ---- best so far (the evaluated, in-box vector; a stopped
         * candidate cannot be it: the threshold is never below it) */
        if (!out[gbest].stopped && rank_key(&o, &res[gbest], gbest_f, walked[gbest]) <
            rank_key(&o, &s.best_res, s.best_f, s.best_walked)) {
            s.best_f = gbest_f;
            s.best_res = res[gbest];
            s.best_walked = walked[gbest];
            s.best_gen = s.gen;
            s.best_eval = s.nevals - lambda + gbest + 1;
            memcpy(s.best_x, X + (size_t)gbest * NX, sizeof s.best_x);
            improved = 1;
        }
        if (!out[gbest].stopped) {
            double gkey = rank_key(&o, &res[gbest], gbest_f, walked[gbest]);
            if (gkey < s.run_best_f) s.run_best_f = gkey;
        }
        if (!o.no_reject) { /* the next generation's threshold */
            double bkey = rank_key(&o, &s.best_res, s.best_f, s.best_walked);
            for (k = 0; k < lambda; k++) sorted[k] = fsel[k];
            qsort(sorted, (size_t)lambda, sizeof(double), cmp_double);
            s.rej_thr = sorted[s.es.mu - 1] > bkey ? sorted[s.es.mu - 1] : bkey;
        }
        if (!(s.ref_f < HUGE_VAL) || s.run_best_f < s.ref_f - o.patience_tol * fabs(s.ref_f)) {
            s.ref_f = s.run_best_f;
            s.ref_gen = s.gen;
        }

        /* ---- CMA-ES update (tutorial eqs. 39-47, Table 1; cmaes_tell) */
        flags = cmaes_tell(&s.es, fsel);
        if (flags & CMAES_FLAT)
            fprintf(stderr, "%s: warning: flat fitness at generation %ld; sigma increased\n", prog, s.gen);
        if (flags & CMAES_NOCONV) fprintf(stderr, "%s: warning: Jacobi eigensolver did not converge\n", prog);

        /* ---- report */
        tg = tk_now();
        s.elapsed = elapsed0 + (tg - t_session0);
        rate = lambda / fmax(tg - tg0, 1e-9);
        {
            double dmax = 0, dmin = HUGE_VAL, per_eval, left, left_run;
            long done = s.nevals - nevals_session0;
            char eta[32];
            for (j = 0; j < n; j++) {
                if (s.es.D[j] > dmax) dmax = s.es.D[j];
                if (s.es.D[j] < dmin) dmin = s.es.D[j];
            }
            /* ETA: to the end of this run by --gens, or of the --max-evals
             * budget if that comes first (stop rules may end it sooner) */
            per_eval = done > 0 ? (tg - t_session0) / (double)done : 0.0;
            left_run = (double)(o.gens - (s.gen - s.run_gen0)) * lambda;
            left = left_run;
            if (o.max_evals > 0 && (double)(o.max_evals - s.nevals) < left) left = (double)(o.max_evals - s.nevals);
            if (left < 0) left = 0;
            /* the head of the line is as before (examples/reproduce.sh reads
             * its first 110 characters); the ETA comes after the terms */
            printf("gen %4ld  best %.6e  gen best %.6e  median %.6e  sigma %.3e  %.2f ev/s  %.1f s  | ",
                   s.gen, s.best_f, gbest_f, med, s.es.sigma, rate, s.elapsed);
            print_terms(&res[gbest]);
            printf("  eta %s%s", fmt_hms(eta, sizeof eta, left * per_eval),
                   left < left_run ? " (budget)" : o.restarts > 0 ? " (run)" : "");
            if (o.restarts > 0) printf("  [run %d, lambda %d]", s.restart, lambda);
            if (ninv) printf("  (%d invalid)", ninv);
            if (nstop)
                printf("  (%d stopped early%s)", nstop,
                       inexact ? ", selection not exact" : ", C may differ");
            if (nbudget) printf("  (%d stopped by a budget, scored as falls)", nbudget);
            if (improved) printf("  *");
            printf("\n");
            fflush(stdout);
            if (logf) {
                const gait_result *r = &res[gbest];
                fprintf(logf, "%ld,%ld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.3f,%.3f,%d,%d,"
                              "%d,%d,%.6f,%.0f,%.6f\n",
                        s.gen, s.nevals, s.best_f, gbest_f, med, s.es.sigma, dmax / dmin, r->j_fail, r->j_vel,
                        r->j_head, r->j_effort, r->speed, r->t_fall, ninv, s.elapsed, rate, s.restart, lambda,
                        nstop, inexact, s.sim_spent, s.calls_spent, s.sim_saved);
                fflush(logf);
            }
        }
        if (improved) write_best(&s, &o);
        if (o.trace && s.gen % o.trace_every == 0) write_trace(&s, &o, s.gen);
        if (improved && o.verify) verify_best(&o, &s);
        /* --verify-each: also the generation's best, when it ranks (by the
         * search's key) ahead of the verified best's key and is not the
         * best just verified */
        else if (o.verify && o.verify_each && !out[gbest].stopped &&
                 (!s.ver_have || rank_key(&o, &res[gbest], fraw[gbest], walked[gbest]) <
                                     rank_key(&o, &s.ver_res, s.ver_res.objective, s.ver_walked)))
            verify_vec(&o, &s, X + (size_t)gbest * NX, s.gen, s.nevals - lambda + gbest + 1);
        write_checkpoint(&s, &o);
    }

    if (o.trace && s.gen % o.trace_every != 0) write_trace(&s, &o, s.gen);
    printf("stop: %s (generation %ld, %ld evaluations, %ld invalid, %.1f s)\n", stop, s.gen, s.nevals,
           s.ninvalid, s.elapsed);
    if (o.restarts > 0)
        printf("runs: %d of at most %d (the last with lambda %d, %ld generations)\n", s.restart + 1,
               o.restarts + 1, s.es.lambda, s.gen - s.run_gen0);
    printf("final best objective %.17g (generation %ld, evaluation %ld)\n  ", s.best_f, s.best_gen,
           s.best_eval);
    print_terms(&s.best_res);
    printf("\n");
    if (o.rb.k > 1) {
        gait_spec cb;
        coopt_spec(&o.spec, &o.co, s.best_x, &cb);
        robust_print(s.best_x, &o.env, &cb, &o.rb);
    }
    if (o.out && write_failed(o.out)) printf("best vector: NOT written to %s (see the error above)\n", o.out);
    else if (o.out) printf("best vector: %s\n", o.out);
    if (o.out_model && write_failed(o.out_model))
        printf("its model: NOT written to %s (see the error above)\n", o.out_model);
    else if (o.out_model)
        printf("its model: %s (gait eval --model %s --params %s)\n", o.out_model, o.out_model, o.out);
    {   /* what the candidate runs cost, and what early rejection saved */
        double per_s = s.sim_spent > 0 ? s.calls_spent / s.sim_spent : 0.0;
        printf("simulated: %.1f s in %.0f derivative calls; early rejection %s: %ld candidates stopped in %ld "
               "generations, %ld of them run on for the selection, %ld generations with a selection that may "
               "differ from a full evaluation, %ld with an active covariance update that may (a candidate left "
               "stopped); %.1f s not simulated (at most; about %.0f derivative calls at %.0f per simulated "
               "second)\n",
               s.sim_spent, s.calls_spent, o.no_reject ? "off" : "on", s.rej_stopped, s.rej_gens, s.rej_completed,
               s.rej_inexact, s.rej_cdiff, s.sim_saved, s.sim_saved * per_s, per_s);
    }
    if (o.verify) {
        if (s.ver_have)
            printf("verified best (%ld verifications): generation %ld, objective %.17g under DOPRI5, "
                   "speed %.6g m/s, t_fall %.6g s: %s%s\n", s.ver_count, s.ver_gen, s.ver_res.objective,
                   s.ver_res.speed, s.ver_res.t_fall, write_failed(o.verify) ? "NOT written to " : "",
                   o.verify);
        else
            printf("verified best: none (%ld verifications)\n", s.ver_count);
    }
    if (o.checkpoint && write_failed(o.checkpoint))
        printf("checkpoint: NOT written to %s (see the error above)\n", o.checkpoint);
    else if (o.checkpoint)
        printf("checkpoint: %s (continue with --resume %s --gens N)\n", o.checkpoint, o.checkpoint);
    printf("reproduce (add --out/--log/--checkpoint as wanted): ");
    print_command(stdout, argv[0], &o, &s);
    fflush(stdout);
    if (logf) {
        int bad = fflush(logf) != 0 || ferror(logf);
        const char *why = bad ? strerror(errno) : "";
        if (fclose(logf) != 0 && !bad) bad = 1, why = strerror(errno);
        if (bad) {
            fprintf(stderr, "%s: writing --log %s failed: %s\n", prog, o.log, why);
            note_write(o.log, 1);
        }
    }

    for (k = 0; k < MAX_WRITTEN; k++)
        if (written[k].path && written[k].failed) rc = 3; /* an output is not what it should be */

    buffers_free(&b);
    cmaes_free(&s.es);
    free(o.start_file); free(o.model_file); free(o.terrain_arg); free(o.saved_out); free(o.saved_log);
    free(o.saved_verify); free(o.out_model); free(o.verify_model);
    return rc;
}

#ifndef GAIT_LINKED
int main(int argc, char **argv) { return gait_optimize_main(argc, argv); }
#endif
