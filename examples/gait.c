/*
 * gait.c - the command-line tool: `gait VERB [options]`.
 *
 *   gait eval       objective, its terms and the gait summary of a gait
 *   gait simulate   a trajectory: CSV, OpenSim .mot / .sto, animated SVG
 *   gait presets    list the shipped gaits, show or evaluate them
 *   gait robustness the largest step, rough ground, strength change and push
 *                   a gait walks through (examples/robustness.h)
 *   gait optimize   CMA-ES (examples/optimize.c, linked in)
 *   gait report     gait-cycle comparison and figures (examples/walk.c, linked in)
 *   gait compare    gaits side by side, ensembles with their spread (gait_study.h)
 *   gait sweep      a gait over a range of a model or environment field (gait_study.h)
 *   gait version    library version and struct sizes
 *
 * Units on the command line: degrees for the incline, kg for the load, m/s
 * for the target speed, seconds for times; files are in SI units except
 * where a format says otherwise (docs/cli.md). Exit codes (one table for
 * every verb, docs/cli.md): 0 walked the whole duration, 1 the walker fell
 * (or stopped at a joint range or the integrator gave up), 2 bad command
 * line or environment, 3 a file could not be read, parsed or written, 4 a
 * budget (--max-calls, max_steps, h_min) stopped the run before its end, 5
 * out of memory, 6 (stability) walks but a converged multiplier is not
 * shown, 127 a program named by $GAIT_OPTIMIZE or $GAIT_WALK cannot be run;
 * `optimize` and `report` otherwise pass on the linked program's exit code.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "gait.h"
#include "env_error.h"
#include "budget.h"
#include "gait_export.h"
#include "gait_osim.h"
#include "measures.h"
#include "outfile.h"
#include "terrain_opt.h"
#include "toolkit.h"
#include "robustness.h"

#define EXIT_FELL 1
#define EXIT_USAGE 2
#define EXIT_FILE 3
#define EXIT_BUDGET 4
#define EXIT_NOMEM 5
#define EXIT_NOTFOUND 127
#define SKIP_STRIDES 2     /* transient strides left out of the stride figures */
#define BASAL_W_PER_KG 1.51

/* ================================================================ helpers */

static const char *prog = "gait";

static void errmsg(const char *verb, const char *fmt, const char *arg)
{
    fprintf(stderr, "%s %s: ", prog, verb);
    fprintf(stderr, fmt, arg);
    fputc('\n', stderr);
}

/* A hexadecimal number as the value of option opt: says so and returns 1.
 * (--env KEY=VALUE: the value.) */
static int hex_refused(const char *verb, const char *opt, const char *val)
{
    const char *num = !strcmp(opt, "--env") && strchr(val, '=') ? strchr(val, '=') + 1 : val;
    if (!tk_has_hex(num)) return 0;
    fprintf(stderr, "%s %s: %s %s: a hexadecimal number; numbers on the command line are decimal", prog,
            verb, opt, val);
    if (strcmp(opt, "--push")) fprintf(stderr, " (write %.17g)", strtod(num, NULL));
    fputc('\n', stderr);
    return 1;
}

/* A number of the command line: decimal only (toolkit.h). */
static int parse_double(const char *s, double *v)
{
    return tk_has_hex(s) ? -1 : tk_number(s, v);
}

/* Progress of a long run on a terminal: "t = 4.0 of 10 s" on stderr, from
 * one second of wall time on, five times a second, only when stderr is a
 * terminal (never in a pipe or a file), erased when the run ends. */
typedef struct progress {
    int on, shown;
    long calls;
    double t0, last;
} progress;

static void progress_start(progress *pg, int enabled)
{
    memset(pg, 0, sizeof *pg);
    pg->on = enabled && isatty(STDERR_FILENO);
    pg->t0 = pg->last = tk_now();
}

static void progress_update(progress *pg, double t, double duration)
{
    double w;
    if (!pg->on || (++pg->calls & 63) != 0) return;
    w = tk_now();
    if (w - pg->t0 < 1.0 || w - pg->last < 0.2) return;
    pg->last = w;
    pg->shown = 1;
    fprintf(stderr, "\r%s: simulated %.1f of %g s (%.0f %%), %.1f s wall ", prog, t, duration,
            duration > 0 ? 100.0 * t / duration : 0.0, w - pg->t0);
    fflush(stderr);
}

static void progress_end(progress *pg)
{
    if (pg->shown) fprintf(stderr, "\r%72s\r", "");
    pg->shown = 0;
}

/* gx_record's progress callback. */
static void progress_cb(void *ctx, double t, double duration)
{
    progress_update((progress *)ctx, t, duration);
}

/* Reads and parses a parameter file over p (- = stdin). Returns 0 or
 * EXIT_FILE (message printed: unreadable, or the line, the reason and the
 * word of a parse error). */
static int load_params(const char *verb, const char *path, double *p)
{
    char prefix[64];
    snprintf(prefix, sizeof prefix, "%s %s", prog, verb);
    return tk_load_params(prefix, path, TK_DASH_STDIN, p);
}

static const char *end_name(int reason)
{
    switch (reason) {
    case GAIT_END_TIME: return "time";
    case GAIT_END_FALL: return "fall";
    case GAIT_END_RANGE: return "range";
    case GAIT_END_INTEGRATOR: return "integrator";
    case GAIT_END_BUDGET: return "budget";
    default: return "running";
    }
}

static const char *end_text(const gait_result *r)
{
    switch (r->end_reason) {
    case GAIT_END_TIME: return "reached the duration";
    case GAIT_END_FALL: return "FELL: COM height below 0.7 m";
    case GAIT_END_RANGE: return "FELL: a joint left its range (range stop)";
    case GAIT_END_INTEGRATOR: return "FELL: the integrator gave up";
    case GAIT_END_BUDGET:
        switch (r->end_status) {
        case GAIT_EMAXEVALS: return "STOPPED, not a fall: out of derivative calls (raise --max-calls)";
        case GAIT_EMAXSTEPS: return "STOPPED, not a fall: out of steps (raise --env max_steps)";
        default: return "STOPPED, not a fall: the step fell below h_min (lower --env h_min)";
        }
    default: return "still running";
    }
}

static int walked(const gait_result *r) { return r->end_reason == GAIT_END_TIME; }

/* The exit code of a run: 0 walked, EXIT_BUDGET stopped by a budget (an
 * incomplete run, scored as a fall), EXIT_FELL otherwise. */
static int run_exit(const gait_result *r)
{
    if (walked(r)) return 0;
    return r->end_reason == GAIT_END_BUDGET ? EXIT_BUDGET : EXIT_FELL;
}

/* ===================================================== the common options */

/* What gait to run and where: a preset or the default, a parameter file over
 * it, then environment options in command-line order. */
typedef struct gaitspec {
    const char *preset;      /* NULL: gait_params_default at gait_env_default */
    const char *params_file; /* "name value" lines over the preset / default */
    const char *env_args[64][2]; /* (option, value) pairs, in order */
    int nenv;
    const char *model_file;  /* --model: "name value" lines over the preset's model */
    gait_spec spec;          /* the model: filled by make_gait */
    int has_model;           /* spec is not model.md's: --model, or a preset's model */
    int preset_model;        /* the preset carries a model of its own */
} gaitspec;

static const char common_help[] =
"gait and environment (later options override earlier ones; the preset's\n"
"environment is the base that the other options change):\n"
"  --preset NAME      a shipped gait with its environment (gait presets)\n"
"  --params FILE      \"name value\" lines over the preset or the default gait\n"
"                     (gait presets --show NAME writes one); - = stdin;\n"
"                     an empty one (no \"name value\" line) is refused\n"
"  --incline DEG      ground slope in degrees, uphill + (default 0)\n"
"  --load KG          backpack mass in kg (default 0)\n"
"  --speed M/S        target speed of J_vel in m/s (default 1.5)\n"
"  --duration S       simulated time in s (default 10)\n"
"  --rtol X           integrator relative tolerance (default 1e-5)\n"
"  --atol X           integrator absolute tolerance\n"
"  --h-max S          largest integrator step in s (<= 0.005); below h_init\n"
"                     (the first step, 1e-4 s) it lowers h_init to S too,\n"
"                     unless --env h_init=... is given (a reference run)\n"
"  --max-calls N      the run's budget of derivative calls (default 0: 400000\n"
"                     per simulated second; one too small to reach the\n"
"                     duration is refused); --max-evals N is its old name\n"
"  --integrator NAME  dopri5 (default) or rkc (docs/integrator.md)\n"
"  --model FILE       the model's constants: \"name value\" lines over model.md's\n"
"                     (gait model --show writes them all; docs/spec.md); - = stdin;\n"
"                     an empty one is refused\n"
"  --push F:T[:D]     push the trunk with F N forward (negative: backward)\n"
"                     from T s for D s (default 0.1); --env push_fx=...; the\n"
"                     header records it; a push with no effect is named\n"
"  --terrain T        the ground's profile on the incline (docs/terrain.md):\n"
"                     flat, step:H@X (H m, negative down, at X m),\n"
"                     rough:A:L:SEED[:X0] (heights uniform in [-A, A] every\n"
"                     L m from X0 m, seeded) or file:PATH (\"x h\" lines, m)\n"
"  --env KEY=VALUE    any gait_env field in SI units (radians for incline)\n";

/* Takes a common option at argv[*i] (advancing *i past its value). Returns
 * 1 if taken, 0 if not a common option, -1 on a missing value. */
static int common_option(const char *verb, int argc, char **argv, int *i, gaitspec *g)
{
    static const char *const envopt[] = {"--incline", "--load", "--speed", "--duration", "--rtol",
                                         "--atol", "--h-max", "--max-evals", "--max-calls",
                                         "--integrator", "--env", "--push", "--terrain"};
    const char *a = argv[*i];
    size_t k;
    int is_env = 0;
    for (k = 0; k < sizeof envopt / sizeof envopt[0]; k++)
        if (!strcmp(a, envopt[k])) is_env = 1;
    if (!is_env && strcmp(a, "--preset") && strcmp(a, "--params") && strcmp(a, "--model")) return 0;
    if (*i + 1 >= argc) {
        errmsg(verb, "option %s needs a value", a);
        return -1;
    }
    (*i)++;
    if (!strcmp(a, "--preset")) g->preset = argv[*i];
    else if (!strcmp(a, "--model")) g->model_file = argv[*i];
    else if (!strcmp(a, "--params")) g->params_file = argv[*i];
    else {
        if (g->nenv == 64) {
            errmsg(verb, "%s", "too many environment options");
            return -1;
        }
        g->env_args[g->nenv][0] = a;
        g->env_args[g->nenv][1] = argv[*i];
        g->nenv++;
    }
    return 1;
}

/* Sets the gait_env field key from the text val; on an error prints
 * "gait VERB: WHAT: reason" (WHAT is the option as given), with the field's
 * range when the value is a number out of it. Returns 0 or EXIT_USAGE. */
static int set_field(const char *verb, const char *what, const char *key, const char *val,
                     gait_env *env)
{
    const char *why = NULL, *range;
    int st = gait_env_set_why(env, key, val, &why);
    if (st == GAIT_OK) return 0;
    if (st == GAIT_EINVAL) {
        fprintf(stderr, "%s %s: --env: no gait_env field '%s' (see gait.h)\n", prog, verb, key);
        return EXIT_USAGE;
    }
    if (!why) why = "not a valid value";
    range = gait_env_range(key);
    fprintf(stderr, "%s %s: %s: %s", prog, verb, what, why);
    if (range && (!strncmp(why, "out of range", 12) || !strncmp(why, "not a whole", 11))) {
        if (!strcmp(key, "incline")) fprintf(stderr, "; the incline is in (-45, 45) deg");
        else fprintf(stderr, "; %s is %s", key, range);
    }
    fputc('\n', stderr);
    return EXIT_USAGE;
}

/* One environment option into env. Returns 0 or EXIT_USAGE. */
static int apply_env(const char *verb, const char *opt, const char *val, gait_env *env)
{
    static const char *const key[][2] = {{"--speed", "target_speed"}, {"--duration", "duration"},
                                         {"--rtol", "rtol"}, {"--atol", "atol"},
                                         {"--h-max", "h_max"}, {"--max-calls", "max_evals"},
                                         {"--max-evals", "max_evals"},
                                         {"--integrator", "integrator"}, {"--load", "load"},
                                         {"--incline", "incline"}};
    char what[256];
    size_t k;
    if (!strcmp(opt, "--terrain")) {
        snprintf(what, sizeof what, "%s %s", prog, verb);
        return terrain_option(stderr, what, val, &env->terrain);
    }
    if (hex_refused(verb, opt, val)) return EXIT_USAGE;
    if (!strcmp(opt, "--env")) {
        char name[64];
        const char *eq = strchr(val, '=');
        if (!eq || eq == val || (size_t)(eq - val) >= sizeof name) {
            errmsg(verb, "--env needs KEY=VALUE, not '%s'", val);
            return EXIT_USAGE;
        }
        memcpy(name, val, (size_t)(eq - val));
        name[eq - val] = '\0';
        snprintf(what, sizeof what, "--env %s", val);
        return set_field(verb, what, name, eq + 1, env);
    }
    if (!strcmp(opt, "--push")) {
        double f, t, dur = 0.1;
        char *e1, *e2;
        f = strtod(val, &e1);
        if (e1 == val || *e1 != ':' || (t = strtod(e1 + 1, &e2), e2 == e1 + 1) ||
            (*e2 == ':' ? (dur = strtod(e2 + 1, &e1), e1 == e2 + 1 || *e1) : *e2 != '\0') ||
            !isfinite(f) || !isfinite(t) || !isfinite(dur)) {
            errmsg(verb, "--push needs F:T or F:T:D (N, s, s), not '%s'", val);
            return EXIT_USAGE;
        }
        env->push_fx = f;
        env->push_start = t;
        env->push_duration = dur;
        return 0;
    }
    if (!strcmp(opt, "--max-evals")) {
        /* the old name: it limits the run's derivative calls, which gait
         * optimize's --max-evals (the search's evaluations) does not */
        static int noted;
        if (!noted++)
            fprintf(stderr, "%s %s: note: --max-evals is the old name of --max-calls (the run's "
                    "budget of derivative calls; in gait optimize, --max-evals is the search's "
                    "budget of evaluations)\n", prog, verb);
    }
    snprintf(what, sizeof what, "%s %s", opt, val);
    for (k = 0; k < sizeof key / sizeof key[0]; k++)
        if (!strcmp(opt, key[k][0])) {
            int st = set_field(verb, what, key[k][1], val, env);
            if (st == 0 && !strcmp(opt, "--incline")) env->incline /= GX_DEG; /* degrees */
            return st;
        }
    errmsg(verb, "unknown option %s", opt);
    return EXIT_USAGE;
}

/* Builds the design vector and environment of a spec; *source describes it.
 * Returns 0, EXIT_USAGE or EXIT_FILE (message printed). */
/* Reads a model file (- = stdin) over gait_spec_default into *sp. Returns
 * 0, EXIT_FILE (unreadable or a parse error, with its line and reason) or
 * EXIT_USAGE (a field out of range, named). */
static int load_model_over(const char *verb, const char *path, gait_spec *sp);

static int load_model(const char *verb, const char *path, gait_spec *sp)
{
    gait_spec_default(sp);
    return load_model_over(verb, path, sp);
}

/* load_model over the model already in *sp (a preset's). */
static int load_model_over(const char *verb, const char *path, gait_spec *sp)
{
    char prefix[64];
    if (!path) return 0;
    snprintf(prefix, sizeof prefix, "%s %s", prog, verb);
    return tk_load_model(prefix, path, TK_DASH_STDIN, sp);
}

/* 1 if the options of g set the gait_env field key through --env KEY=... */
static int env_given(const gaitspec *g, const char *key)
{
    size_t n = strlen(key);
    int k;
    for (k = 0; k < g->nenv; k++)
        if (!strcmp(g->env_args[k][0], "--env") && !strncmp(g->env_args[k][1], key, n) &&
            g->env_args[k][1][n] == '=')
            return 1;
    return 0;
}

/* Refuses an invalid environment: exit 2 with the first invalid field, its
 * value and its range (env_error.h), and for a first or smallest step above
 * a lowered h_max which one to lower too. Returns 0 or EXIT_USAGE. */
static int check_env(const char *verb, const gait_env *env)
{
    char prefix[64];
    const char *field = gait_env_invalid(env, NULL);
    snprintf(prefix, sizeof prefix, "%s %s", prog, verb);
    if (!field) return 0;
    /* h_init and h_min come before h_max and are bounded by it: an invalid
     * h_max is named, not the step it makes look wrong */
    if ((!strcmp(field, "h_init") || !strcmp(field, "h_min")) &&
        !(env->h_max > 0.0 && env->h_max <= 0.005)) {
        fprintf(stderr, "%s: invalid environment: h_max = %.10g is outside %s\n", prefix, env->h_max,
                gait_env_range("h_max"));
        return EXIT_USAGE;
    }
    if ((!strcmp(field, "h_init") || !strcmp(field, "h_min")) && env->h_max > 0.0 &&
        (!strcmp(field, "h_init") ? env->h_init : env->h_min) > env->h_max) {
        fprintf(stderr, "%s: invalid environment: %s = %.10g is above h_max = %.10g (it must be in "
                "(0, h_max] s): lower it too, --env %s=%.10g\n", prefix, field,
                !strcmp(field, "h_init") ? env->h_init : env->h_min, env->h_max, field, env->h_max);
        return EXIT_USAGE;
    }
    return env_error(stderr, prefix, env) ? EXIT_USAGE : 0;
}

static int make_gait(const char *verb, gaitspec *g, double *p, gait_env *env,
                     char *source, size_t cap)
{
    int k, st;
    gait_spec_default(&g->spec);
    g->preset_model = 0;
    if (g->preset) {
        int i = gait_preset_index(g->preset);
        if (i < 0) {
            errmsg(verb, "no preset '%s' (gait presets lists them)", g->preset);
            return EXIT_USAGE;
        }
        gait_preset(i, p, env);
        gait_preset_spec(i, &g->spec); /* a model file goes over the preset's model */
        g->preset_model = gait_preset_model(i) != NULL;
        snprintf(source, cap, "preset %s", g->preset);
    } else {
        gait_params_default(p);
        gait_env_default(env);
        snprintf(source, cap, "the default gait");
    }
    g->has_model = g->preset_model || g->model_file;
    if ((st = load_model_over(verb, g->model_file, &g->spec)) != 0) return st;
    if (g->preset_model && g->model_file &&
        !strncmp(g->model_file, TK_PRESET_FORM, sizeof TK_PRESET_FORM - 1)) {
        /* preset:NAME is a whole model (toolkit.h): not layered */
        fprintf(stderr, "%s %s: note: --model %s replaces preset %s's own model whole\n", prog, verb,
                g->model_file, g->preset);
    } else if (g->preset_model && g->model_file) {
        /* layered: FILE over the preset's model, not over model.md's */
        const char *t = gait_preset_model(gait_preset_index(g->preset));
        fprintf(stderr, "%s %s: note: preset %s has a model of its own (it sets", prog, verb, g->preset);
        while (t && *t) { /* the field names of its "name value" lines */
            size_t n = strcspn(t, " \t\n");
            if (n > 0 && *t != '#') fprintf(stderr, " %.*s", (int)n, t);
            t += strcspn(t, "\n");
            if (*t) t++;
        }
        fprintf(stderr, "); --model %s is read over it, not over model.md's, so the fields it does not "
                "set keep the preset's values (gait model --show --preset %s --model %s prints the "
                "result)\n", g->model_file, g->preset, g->model_file);
    }
    if (g->params_file) {
        if ((st = load_params(verb, g->params_file, p)) != 0) return st;
        snprintf(source, cap, "%s", g->params_file);
        if (!g->model_file && !g->preset_model) {
            /* a preset's vector without the model it was optimised with
             * (gait presets --show NAME > FILE): another gait under
             * model.md's (Python refuses it: PresetModelError) */
            int k;
            for (k = 0; k < gait_preset_count(); k++) {
                double q[GAIT_NPARAM];
                gait_preset(k, q, NULL);
                if (gait_preset_model(k) && !memcmp(q, p, sizeof q)) {
                    fprintf(stderr, "%s %s: note: %s is preset %s's design vector, optimised with a "
                            "model of its own; without --model it runs under model.md's, another "
                            "gait: give --preset %s, or --model FILE (gait model --show --preset %s "
                            "> FILE)\n", prog, verb, g->params_file, gait_preset_name(k),
                            gait_preset_name(k), gait_preset_name(k));
                    break;
                }
            }
        }
    }
    for (k = 0; k < g->nenv; k++)
        if ((st = apply_env(verb, g->env_args[k][0], g->env_args[k][1], env)) != 0) return st;
    /* a reference run with small steps: an h_max below the first step
     * (h_init, 1e-4 s by default) takes the first step down with it, unless
     * h_init was given too */
    if (env->h_max > 0.0 && env->h_max <= 0.005 && env->h_init > env->h_max &&
        !env_given(g, "h_init"))
        env->h_init = env->h_max;
    if ((st = check_env(verb, env)) != 0) return st;
    {   /* a per-run budget that cannot reach the duration: refused, not a
         * run that stops (exit 4) however the gait walks */
        char prefix[64];
        snprintf(prefix, sizeof prefix, "%s %s", prog, verb);
        if (budget_error(stderr, prefix, env, env->duration, "--max-calls, --env max_evals"))
            return EXIT_USAGE;
    }
    return 0;
}

/* 1 if env has a push (any of its fields set: --push, --env push_...). */
static int has_push(const gait_env *env)
{
    return env->push_fx != 0.0 || env->push_fy != 0.0 || env->push_start != 0.0 ||
           env->push_duration != 0.0;
}

/* "push F N forward[, F N up] from T s for D s" into buf. */
static const char *push_text(const gait_env *env, char *buf, size_t cap)
{
    char up[64] = "";
    if (env->push_fy != 0.0) snprintf(up, sizeof up, ", %g N up", env->push_fy);
    snprintf(buf, cap, "push %g N forward%s from %g s for %g s", env->push_fx, up, env->push_start,
             env->push_duration);
    return buf;
}

static void print_push(FILE *f, const gait_env *env)
{
    char buf[160];
    fputs(push_text(env, buf, sizeof buf), f);
}

static void print_env(FILE *f, const gait_env *env)
{
    char tb[160];
    fprintf(f, "incline %g deg, load %g kg, duration %g s, target %g m/s", env->incline * GX_DEG,
            env->load, env->duration, env->target_speed);
    if (env->terrain.kind != GAIT_TERRAIN_FLAT)
        fprintf(f, "; terrain %s", terrain_describe(&env->terrain, tb, sizeof tb));
    if (has_push(env)) {
        fprintf(f, "; ");
        print_push(f, env);
    }
    if (env->device_off_t > 0.0) /* the devices fail (docs/spec.md, "Devices") */
        fprintf(f, "; devices off from %g s", env->device_off_t);
}

/* A push that cannot change the run is named, on stderr (the run goes on):
 * no force, no duration, or a start at or after the end of the run at
 * run_end s. */
static void push_note(const char *verb, const gait_env *env, double run_end)
{
    const char *why;
    char end[64] = "";
    if (!has_push(env)) return;
    if (env->push_fx == 0.0 && env->push_fy == 0.0) why = "has no effect: its force is 0";
    else if (env->push_duration == 0.0) why = "has no effect: it lasts 0 s";
    else if (env->push_start >= run_end) why = "has no effect: it starts at or after the end of the run";
    else if (env->push_start + env->push_duration > run_end) why = "is cut short by the end of the run";
    else return;
    if (env->push_start >= run_end || env->push_start + env->push_duration > run_end)
        snprintf(end, sizeof end, " at %g s", run_end);
    fprintf(stderr, "%s %s: note: the ", prog, verb);
    print_push(stderr, env);
    fprintf(stderr, " %s%s\n", why, end);
}

/* Help asked for? */
static int is_help(const char *a) { return !strcmp(a, "--help") || !strcmp(a, "-h"); }

/* =================================================================== eval */

/* Stride figures from right heel strike to right heel strike, the first
 * SKIP_STRIDES strides left out. */
typedef struct strides {
    int n;
    double length, time;   /* means: m, s */
} strides;

/* The measures of a run that papers report (examples/measures.h): each
 * muscle's metabolic power at the library's own 100 Hz objective samples
 * (so that they sum to gait_result.metabolic), the muscles' metabolic power
 * over the analysed strides, and the joints' work per analysed stride. */
typedef struct measures {
    double met[GAIT_NMUSCLE];  /* W, per muscle, summed over the samples */
    long nsample;              /* 100 Hz samples taken (k / 100 s, k = 0, 1, ...) */
    double stride_met, strides_met; /* W summed: the open stride's samples, the analysed */
    long stride_n, strides_n;  /* their samples */
    gm_joints joints;          /* joint work per stride */
} measures;

/* Takes the 100 Hz samples inside the step just taken (up to its end), as
 * the library takes its objective samples, into m. */
static void measure_samples(const gait_sim *sim, measures *m)
{
    for (;;) {
        double ts = (double)m->nsample / 100.0, met[GAIT_NMUSCLE];
        gait_frame f;
        int i;
        if (ts > sim->ode.t || gait_sim_frame_at(sim, ts, &f) != GAIT_OK) break;
        gm_muscle_metabolic(&sim->model.spec, &f, met);
        for (i = 0; i < GAIT_NMUSCLE; i++) m->met[i] += met[i];
        m->stride_met += f.metabolic;
        m->stride_n++;
        m->nsample++;
    }
}

/* Runs a gait through the step API (the same result as gait_eval) and
 * measures its strides and, if m is not NULL, the measures; progress on a
 * terminal if show_progress. Returns GAIT_OK, gait_sim_init's status, or -1
 * for out of memory. */
static int run_gait(const double *p, const gait_env *env, const gait_spec *spec, gait_result *r,
                    strides *sd, measures *m, double *wall, int show_progress)
{
    gait_sim *sim = malloc(sizeof *sim);
    double t_prev = 0.0, x_prev = 0.0, t0 = tk_now();
    int n_hs = 0, seen = 0, st;
    progress pg;
    if (!sim) return -1;
    memset(sd, 0, sizeof *sd);
    if (m) memset(m, 0, sizeof *m);
    progress_start(&pg, show_progress);
    st = gait_sim_init_spec(sim, p, env, spec);
    while (st == GAIT_OK && gait_sim_step(sim) == GAIT_OK) {
        progress_update(&pg, sim->ode.t, env->duration);
        if (m) {
            gait_frame f;
            double pw[GM_NJOINT];
            measure_samples(sim, m);
            gait_sim_frame(sim, &f);
            gm_joint_power(&f, pw);
            gm_joints_add(&m->joints, f.t, pw);
        }
        if (sim->heel_strikes[0] != seen) {
            if (m) { /* the stride that ends here, analysed as sd's */
                gm_joints_stride(&m->joints, n_hs > SKIP_STRIDES);
                if (n_hs > SKIP_STRIDES) {
                    m->strides_met += m->stride_met;
                    m->strides_n += m->stride_n;
                }
                m->stride_met = 0.0;
                m->stride_n = 0;
            }
            /* right heel strike n_hs: the stride from the previous one is
             * counted once SKIP_STRIDES strides are past (running sums: no
             * limit on the number of strides of a long run) */
            double c[2], x;
            gait_com(&sim->model, sim->ode.y, NULL, c, NULL);
            x = c[0] * sim->model.ground_t[0] + c[1] * sim->model.ground_t[1];
            if (n_hs > SKIP_STRIDES) {
                sd->length += x - x_prev;
                sd->time += sim->ode.t - t_prev;
                sd->n++;
            }
            t_prev = sim->ode.t;
            x_prev = x;
            n_hs++;
        }
        seen = sim->heel_strikes[0];
    }
    /* the step that ended the run: its samples (the library takes them
     * before it ends a run) */
    if (m && st == GAIT_OK) measure_samples(sim, m);
    progress_end(&pg);
    gait_sim_result(sim, r);
    free(sim);
    *wall = tk_now() - t0;
    if (sd->n) {
        sd->length /= sd->n;
        sd->time /= sd->n;
    }
    return st;
}

/* A JSON string (quotes, backslashes and control characters escaped). */
static void json_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
        else if (c < 0x20) fprintf(f, "\\u%04x", c);
        else fputc(c, f);
    }
    fputc('"', f);
}

/* The body mass (kg, no load) of a model: the sum of its bodies' masses, in
 * the library's order (80 kg for model.md's). What "per kg of the body" and
 * the basal power divide and multiply by. */
static double body_mass(const gait_spec *sp)
{
    double m = 0.0;
    int b;
    for (b = 0; b < GAIT_NBODY; b++) m += sp->body_mass[b];
    return m;
}

/* A JSON number, or null where it is not defined (not finite). */
static void json_num(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.17g", v);
    else fputs("null", f);
}

/* Cost of transport (J/(kg m)): power W over body mass kg and speed m/s;
 * NAN where the speed is not positive. */
static double cot(double power, double body, double speed)
{
    return speed > 0.0 && body > 0.0 ? power / (body * speed) : NAN;
}

/* The speed over the analysed strides (m/s; NAN without one). */
static double strides_speed(const strides *sd)
{
    return sd->n > 0 && sd->time > 0.0 ? sd->length / sd->time : NAN;
}

/* The muscles' mean metabolic power over the analysed strides (W; NAN
 * without a sample in one). */
static double strides_metabolic(const measures *m)
{
    return m->strides_n > 0 ? m->strides_met / (double)m->strides_n : NAN;
}

/* The measures of eval --json (docs/cli.md, "gait eval"), after the
 * object's other keys. */
static void print_measures_json(FILE *f, const gait_result *r, const strides *sd, const measures *m,
                                double body)
{
    double basal = BASAL_W_PER_KG * body, v = strides_speed(sd), ms = strides_metabolic(m);
    int i, j;
    fprintf(f, " \"basal_w\": %.17g, \"cot_j_per_kg_m\": ", basal);
    json_num(f, cot(r->metabolic, body, r->speed));
    fprintf(f, ", \"cot_basal_j_per_kg_m\": ");
    json_num(f, cot(r->metabolic + basal, body, r->speed));
    fprintf(f, ",\n \"strides_speed\": ");
    json_num(f, v);
    fprintf(f, ", \"strides_metabolic_w\": ");
    json_num(f, ms);
    fprintf(f, ", \"cot_strides_j_per_kg_m\": ");
    json_num(f, cot(ms, body, v));
    fprintf(f, ", \"cot_basal_strides_j_per_kg_m\": ");
    json_num(f, cot(ms + basal, body, v));
    fprintf(f, ",\n \"muscle_samples\": %ld, \"muscle_metabolic_w\": {", m->nsample);
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        fprintf(f, "%s\"%s\": ", i ? ", " : "", gm_muscle_name[i]);
        json_num(f, m->nsample > 0 ? m->met[i] / (double)m->nsample : NAN);
    }
    fprintf(f, "},\n \"joint_strides\": %d, \"joints\": {", m->joints.n);
    for (j = 0; j < GM_NJOINT; j++) {
        const gm_joints *g = &m->joints;
        double n = g->n > 0 ? (double)g->n : NAN;
        fprintf(f, "%s\n  \"%s\": {\"work_pos_j\": ", j ? "," : "", gm_joint_name[j]);
        json_num(f, g->sum_pos[j] / n);
        fprintf(f, ", \"work_neg_j\": ");
        json_num(f, g->sum_neg[j] / n);
        fprintf(f, ", \"work_net_j\": ");
        json_num(f, (g->sum_pos[j] + g->sum_neg[j]) / n);
        fprintf(f, ", \"power_max_w\": ");
        json_num(f, g->sum_max[j] / n);
        fprintf(f, ", \"power_min_w\": ");
        json_num(f, g->sum_min[j] / n);
        fputc('}', f);
    }
    fprintf(f, "}");
}

static void print_result_json(FILE *f, const char *source, const gait_env *env, const gait_result *r,
                              const strides *sd, const measures *m, double body)
{
    fprintf(f, "{\"source\": ");
    json_str(f, source);
    fprintf(f, ", \"incline_deg\": %.17g, \"load_kg\": %.17g, \"duration\": %.17g, "
               "\"target_speed\": %.17g,\n", env->incline * GX_DEG, env->load, env->duration,
            env->target_speed);
    fprintf(f, " \"push_fx\": %.17g, \"push_fy\": %.17g, \"push_start\": %.17g, \"push_duration\": %.17g,\n",
            env->push_fx, env->push_fy, env->push_start, env->push_duration);
    {
        char tb[160];
        fprintf(f, " \"terrain\": ");
        json_str(f, terrain_describe(&env->terrain, tb, sizeof tb));
        fprintf(f, ",\n");
    }
    fprintf(f, " \"objective\": %.17g, \"j_fail\": %.17g, \"j_vel\": %.17g, \"j_head\": %.17g, "
               "\"j_effort\": %.17g,\n", r->objective, r->j_fail, r->j_vel, r->j_head, r->j_effort);
    fprintf(f, " \"end\": \"%s\", \"t_end\": %.17g, \"t_fall\": %.17g, \"distance\": %.17g, "
               "\"speed\": %.17g,\n", end_name(r->end_reason), r->t_end, r->t_fall, r->distance, r->speed);
    fprintf(f, " \"heel_strikes_right\": %d, \"heel_strikes_left\": %d, \"strides\": %d, "
               "\"stride_length\": %.17g, \"stride_time\": %.17g,\n", r->heel_strikes_leg[0],
            r->heel_strikes_leg[1], sd->n, sd->length, sd->time);
    fprintf(f, " \"metabolic_w\": %.17g, \"metabolic_w_per_kg\": %.17g, \"steps\": %ld, "
               "\"rejected\": %ld, \"evals\": %ld,\n \"body_mass_kg\": %.17g,", r->metabolic,
            r->metabolic / body, r->steps, r->rejected, r->evals, body);
    fprintf(f, " \"device_power_w\": %.17g, \"device_power_pos_w\": %.17g,", r->device_power,
            r->device_power_pos);
    print_measures_json(f, r, sd, m, body);
    fprintf(f, "}\n");
}

static void print_result_text(FILE *f, const gait_env *env, const gait_result *r, const strides *sd,
                              const measures *m, double wall, double body)
{
    double basal = BASAL_W_PER_KG * body, v = strides_speed(sd), ms = strides_metabolic(m);
    int i, j;
    double mass = body + env->load;
    fprintf(f, "end               %s at t = %.4f s\n", end_text(r), r->t_end);
    fprintf(f, "objective         %.17g = 500000 J_fail + 50 J_vel + 25 J_head + J_effort\n",
            r->objective);
    fprintf(f, "  J_fail          %-12.6g (x 500000 = %.6g)\n", r->j_fail, 500000.0 * r->j_fail);
    fprintf(f, "  J_vel           %-12.6g (x 50 = %.6g) (m/s)^2\n", r->j_vel, 50.0 * r->j_vel);
    fprintf(f, "  J_head          %-12.6g (x 25 = %.6g) (m/s)^2\n", r->j_head, 25.0 * r->j_head);
    fprintf(f, "  J_effort        %-12.6g W/kg (muscle metabolic power + 0.005 HPE, per kg of body "
               "+ load: %g kg)\n", r->j_effort, mass);
    fprintf(f, "speed             %.4f m/s (%.3f m in %.3f s, whole run)", r->speed, r->distance,
            r->t_end);
    if (isfinite(v) && v > 0.0) fprintf(f, "; strides: %.4f m/s", v);
    fputc('\n', f);
    fprintf(f, "heel strikes      right %d, left %d\n", r->heel_strikes_leg[0], r->heel_strikes_leg[1]);
    if (sd->n)
        fprintf(f, "strides           %d (from stride %d): length %.3f m, time %.3f s, cadence %.1f steps/min\n",
                sd->n, SKIP_STRIDES + 1, sd->length, sd->time, 120.0 / sd->time);
    else fprintf(f, "strides           none past the first %d\n", SKIP_STRIDES);
    fprintf(f, "metabolic         %.3f W/kg muscles, %.3f W/kg with basal %.2f (per kg of the %g kg "
               "body, not the load; whole run)",
            r->metabolic / body, r->metabolic / body + BASAL_W_PER_KG, BASAL_W_PER_KG, body);
    if (isfinite(ms)) fprintf(f, "; strides: %.3f, %.3f", ms / body, ms / body + BASAL_W_PER_KG);
    fputc('\n', f);
    if (m->nsample > 0) {
        fprintf(f, "  per muscle      W, right + left:");
        for (i = 0; i < 8; i++)
            fprintf(f, " %.*s %.1f", (int)strlen(gm_muscle_name[i]) - 2, gm_muscle_name[i],
                    (m->met[i] + m->met[i + 8]) / (double)m->nsample);
        fputc('\n', f);
    }
    if (r->speed > 0.0)
        fprintf(f, "cost of transport %.3f J/(kg m) muscles, %.3f with basal (whole run)", r->metabolic /
                (body * r->speed), (r->metabolic + basal) / (body * r->speed));
    if (r->speed > 0.0 && isfinite(v) && isfinite(ms) && v > 0.0)
        fprintf(f, "; strides: %.3f, %.3f", ms / (body * v), (ms + basal) / (body * v));
    if (r->speed > 0.0) fputc('\n', f);
    if (m->joints.n > 0) {
        fprintf(f, "joint work        J per stride, + / - (mean of %d strides; peak power W):\n",
                m->joints.n);
        for (j = 0; j < GM_NJOINT; j++)
            fprintf(f, "  %-7s         %+8.2f %+8.2f  (%+.0f)\n", gm_joint_name[j],
                    m->joints.sum_pos[j] / m->joints.n, m->joints.sum_neg[j] / m->joints.n,
                    m->joints.sum_max[j] / m->joints.n);
    }
    if (r->device_power != 0.0 || r->device_power_pos != 0.0) /* a device of the model (docs/spec.md) */
        fprintf(f, "device            %+.2f W mean, %.2f W positive (about %.1f J of positive work), into "
                   "the joints; not charged to J_effort\n", r->device_power, r->device_power_pos,
                r->device_power_pos * r->t_end);
    fprintf(f, "integrator        %ld steps (+%ld rejected), %ld derivative calls\n", r->steps,
            r->rejected, r->evals);
    fprintf(f, "wall time         %.3f s (%.3g x real time: simulated s per wall s)\n", wall,
            wall > 0.0 ? r->t_end / wall : 0.0);
}

static const char eval_help[] =
"usage: gait eval [options]\n"
"  Simulates one gait and prints its objective R = 500000 J_fail + 50 J_vel +\n"
"  25 J_head + J_effort (to 17 digits, the same bits as gait_eval), its terms,\n"
"  speed, heel strikes, stride length and cadence, metabolic power (per muscle\n"
"  too), the cost of transport with and without basal, and each joint's\n"
"  positive and negative work per stride (docs/cli.md: the JSON keys, units).\n"
"  Windows: R and its terms are of the whole run; speed, metabolic power and\n"
"  cost of transport are given for the whole run and, after \"strides:\", over\n"
"  the analysed strides (strides 3 on, the paper's window, as gait report and\n"
"  the README); stride figures and joint work are over the analysed strides.\n"
"  --json             print one JSON object instead of text\n"
"%s"
"  On a terminal, a run of over a second shows its progress on stderr.\n"
"exit: 0 walked the whole duration, 1 fell, 2 bad option or environment,\n"
"      3 parameter file unreadable or invalid, 4 stopped by a budget, 5 out\n"
"      of memory (gait --help: the table of every verb)\n";

static int cmd_eval(int argc, char **argv)
{
    gaitspec g;
    double p[GAIT_NPARAM], wall;
    gait_env env;
    gait_result r;
    strides sd;
    measures ms;
    char source[512];
    int i, json = 0, st;
    memset(&g, 0, sizeof g);
    for (i = 1; i < argc; i++) {
        if (is_help(argv[i])) {
            printf(eval_help, common_help);
            return 0;
        }
        if (!strcmp(argv[i], "--json")) {
            json = 1;
            continue;
        }
        st = common_option("eval", argc, argv, &i, &g);
        if (st < 0) return EXIT_USAGE;
        if (st == 0) {
            errmsg("eval", "unknown option '%s' (see gait eval --help)", argv[i]);
            return EXIT_USAGE;
        }
    }
    if ((st = make_gait("eval", &g, p, &env, source, sizeof source)) != 0) return st;
    push_note("eval", &env, env.duration);
    st = run_gait(p, &env, g.has_model ? &g.spec : NULL, &r, &sd, &ms, &wall, 1);
    if (st < 0) {
        errmsg("eval", "%s", "out of memory");
        return EXIT_NOMEM;
    }
    if (st != GAIT_OK) {
        errmsg("eval", "the simulation could not start: %s", gait_status_string(st));
        return EXIT_USAGE;
    }
    if (json) print_result_json(stdout, source, &env, &r, &sd, &ms, body_mass(&g.spec));
    else {
        printf("gait %s eval: %s; ", gait_version(), source);
        print_env(stdout, &env);
        if (g.has_model)
            printf("; model %s%s%s", g.preset_model ? "of the preset" : "",
                   g.preset_model && g.model_file ? " + " : "", g.model_file ? g.model_file : "");
        printf("\n");
        print_result_text(stdout, &env, &r, &sd, &ms, wall, body_mass(&g.spec));
    }
    return run_exit(&r);
}

/* ============================================================== stability */

static const char stability_help[] =
"usage: gait stability [options]\n"
"  How stable a gait is (docs/stability.md): how long it walks, up to a cap,\n"
"  under DOPRI5 at rtol 1e-5 and 1e-7 and RKC at 1e-4; the stride-to-stride\n"
"  decay of a small push (an estimate of the largest Floquet multiplier, for\n"
"  two push sizes and two tolerances as a convergence check); and the largest\n"
"  forward and backward push (0.1 s on the trunk at right mid-stance) after\n"
"  which it still walks 20 s. The environment's integrator settings are used\n"
"  for the multiplier and the pushes; its duration is ignored.\n"
"  --cap S            walk-time cap in s (default 120)\n"
"  --settle S         walking before the multiplier and the pushes (default 20)\n"
"  --strides N        sections compared after the push (default 8)\n"
"  --quick            the walk times only\n"
"  --tsv              one tab-separated line: the figures of the text output\n"
"%s"
"The verdict says what holds and what is not shown:\n"
"  stable             walks the cap under all three, and the three multiplier\n"
"                     estimates agree (within 0.1) below 0.95: exit 0\n"
"  walks ...; not shown: a converged multiplier (the estimates differ, or\n"
"                     a push of the estimate fell), a multiplier below 0.95,\n"
"                     or push recovery (the reference run fell): exit 6\n"
"  falls              under one of the three settings: exit 1\n"
"exit: 0 stable (with --quick: walks the cap under all three), 1 falls under\n"
"      one of them, 2 bad option or environment, 3 file unreadable or\n"
"      invalid, 5 out of memory, 6 walks the cap under all three but a\n"
"      converged multiplier below 0.95 (or push recovery) is not shown\n";

/* The verdict "stable" (docs/stability.md): walks the cap under all three
 * settings, and the three multiplier estimates are below 1 with a margin and
 * agree with each other (the estimate has converged). */
#define STABLE_MULT 0.95
#define STABLE_SPREAD 0.10
#define EXIT_NOT_SHOWN 6 /* walks the cap, but the multiplier is not shown converged below STABLE_MULT */

/* ============================================================= robustness */

static const char robustness_help[] =
"usage: gait robustness [options]\n"
"  How much a gait takes off the plane before it falls (docs/terrain.md,\n"
"  examples/robustness.h), each by doubling the size until a run falls, then\n"
"  bisection: the largest step down and up it walks --past s beyond, met by\n"
"  one leg and by the other (its edge just before where the level run's next\n"
"  heel lands, 3/4 of the way from the stance foot's ball, for the first step\n"
"  after --settle s and the one after it); the largest rough-ground amplitude\n"
"  A (heights in [-A, A] every --cell m\n"
"  from that heel strike) walked --rough-walk s, for --seeds seeds (smallest,\n"
"  median); the largest change of every F_max by one factor, down and up,\n"
"  walked --settle + --past s; and the largest 0.1 s forward and backward push\n"
"  at mid-stance (as gait stability). Walking is not monotone in a\n"
"  perturbation's size: each figure is one boundary, with the smallest size\n"
"  found to fail beside it. About a minute for a shipped gait.\n"
"  --settle S         level walking first (default 5)\n"
"  --past S           walked after a step or with a strength change (30)\n"
"  --rough-walk S     walked on rough ground (60)\n"
"  --cell M           rough ground's vertex spacing (0.25)\n"
"  --seeds N          rough ground's seeds 1..N, N <= 16 (5)\n"
"  --tol-step M       step bisection (0.005); --tol-rough M (0.0005);\n"
"  --tol-fmax X       F_max scale bisection (0.0025); --tol-push N (2)\n"
"  --no-push          leave the pushes out\n"
"  --quick            coarse and short: tolerances 1 cm, 2 mm, 1 %%, 10 N,\n"
"                     2 seeds, 10 s past, 20 s on rough ground, no pushes\n"
"  --json             one JSON object\n"
"%s"
"  (--terrain is refused: the measures put their own terrain down)\n"
"exit: 0 measured, 1 the level run falls before the measures' end, 2 bad\n"
"      option or environment, 3 file unreadable or invalid, 5 out of memory\n";

static void rb_print_bound(FILE *f, const char *what, const rb_bound *b, double scale, const char *unit)
{
    fprintf(f, "  %-34s %9.4g %-3s", what, b->walked * scale, unit);
    if (b->failed > 0.0) fprintf(f, "  (fails at %.4g %s)", b->failed * scale, unit);
    else fprintf(f, "  (none failed)");
    fprintf(f, "  %d runs\n", b->runs);
}

static void rb_json_bound(FILE *f, const char *key, const rb_bound *b, int comma)
{
    fprintf(f, "\"%s\": {\"walked\": %.17g, \"failed\": %.17g, \"runs\": %d}%s", key, b->walked,
            b->failed, b->runs, comma ? ", " : "");
}

static int cmd_robustness(int argc, char **argv)
{
    gaitspec g;
    rb_options o;
    rb_result res;
    gait_env env;
    gait_sim *work;
    double p[GAIT_NPARAM], t0;
    char source[512];
    int i, k, st, json = 0;
    memset(&g, 0, sizeof g);
    rb_options_default(&o);
    for (i = 1; i < argc; i++) {
        static const char *const num_opt[] = {"--settle", "--past", "--rough-walk", "--cell", "--seeds",
                                              "--tol-step", "--tol-rough", "--tol-fmax", "--tol-push"};
        size_t n;
        if (is_help(argv[i])) {
            printf(robustness_help, common_help);
            return 0;
        }
        if (!strcmp(argv[i], "--json")) { json = 1; continue; }
        if (!strcmp(argv[i], "--no-push")) { o.pushes = 0; continue; }
        if (!strcmp(argv[i], "--quick")) {
            o.tol_step = 0.01, o.tol_rough = 0.002, o.tol_fmax = 0.01, o.tol_push = 10.0;
            o.seeds = 2, o.past = 10.0, o.rough_walk = 20.0, o.pushes = 0;
            continue;
        }
        if (!strcmp(argv[i], "--terrain")) {
            errmsg("robustness", "%s", "--terrain is not an option of robustness: its measures put their "
                   "own terrain down (gait eval --terrain runs one)");
            return EXIT_USAGE;
        }
        for (n = 0; n < sizeof num_opt / sizeof num_opt[0]; n++)
            if (!strcmp(argv[i], num_opt[n])) break;
        if (n < sizeof num_opt / sizeof num_opt[0]) {
            double d;
            const char *a = argv[i];
            if (i + 1 >= argc || parse_double(argv[i + 1], &d)) {
                errmsg("robustness", "option %s needs a number", a);
                return EXIT_USAGE;
            }
            i++;
            if (!strcmp(a, "--seeds")) {
                if (!(d >= 1 && d <= RB_MAXSEED && d == (double)(int)d)) {
                    errmsg("robustness", "--seeds must be an integer in [1, 16], not %s", argv[i]);
                    return EXIT_USAGE;
                }
                o.seeds = (int)d;
            } else if (!(d > 0.0 && d <= 3000.0) && strcmp(a, "--settle")) {
                errmsg("robustness", "%s must be in (0, 3000]", a);
                return EXIT_USAGE;
            } else if (!strcmp(a, "--settle")) {
                if (!(d >= 0.0 && d <= 3000.0)) {
                    errmsg("robustness", "%s must be in [0, 3000]", a);
                    return EXIT_USAGE;
                }
                o.settle = d;
            } else if (!strcmp(a, "--past")) o.past = d;
            else if (!strcmp(a, "--rough-walk")) o.rough_walk = d;
            else if (!strcmp(a, "--cell")) {
                if (!(d >= 0.01 && d <= 1000.0)) {
                    errmsg("robustness", "%s", "--cell must be in [0.01, 1000] m");
                    return EXIT_USAGE;
                }
                o.cell = d;
            } else if (!strcmp(a, "--tol-step")) o.tol_step = d;
            else if (!strcmp(a, "--tol-rough")) o.tol_rough = d;
            else if (!strcmp(a, "--tol-fmax")) o.tol_fmax = d;
            else o.tol_push = d;
            continue;
        }
        st = common_option("robustness", argc, argv, &i, &g);
        if (st < 0) return EXIT_USAGE;
        if (st == 0) {
            errmsg("robustness", "unknown option '%s' (see gait robustness --help)", argv[i]);
            return EXIT_USAGE;
        }
    }
    if ((st = make_gait("robustness", &g, p, &env, source, sizeof source)) != 0) return st;
    if (o.settle + (o.past > o.rough_walk ? o.past : o.rough_walk) + 10.0 > 3600.0) {
        errmsg("robustness", "%s", "--settle plus --past or --rough-walk must stay below 3590 s");
        return EXIT_USAGE;
    }
    if (o.pushes && !(o.tol_push >= 2000.0 * 2.220446049250313e-16)) {
        errmsg("robustness", "%s", "--tol-push is too fine");
        return EXIT_USAGE;
    }
    work = malloc(2 * sizeof *work);
    if (!work) {
        errmsg("robustness", "%s", "out of memory");
        return EXIT_NOMEM;
    }
    t0 = tk_now();
    rb_measure(p, &env, &g.spec, &o, work, &res);
    free(work);
    if (json) {
        printf("{\"source\": ");
        json_str(stdout, source);
        printf(", \"incline_deg\": %.17g, \"load_kg\": %.17g, \"ok\": %s, \"settle\": %.17g, \"past\": %.17g, "
               "\"rough_walk\": %.17g, \"cell\": %.17g, \"t_edge\": %.17g, \"edge\": [%.17g, %.17g], "
               "\"edge_leg\": [\"%s\", \"%s\"],\n ",
               env.incline * GX_DEG, env.load, res.ok ? "true" : "false", o.settle, o.past, o.rough_walk,
               o.cell, res.t_edge, res.edge[0], res.edge[1], res.edge_leg[0] ? "left" : "right",
               res.edge_leg[1] ? "left" : "right");
        rb_json_bound(stdout, "step_down_0", &res.down[0], 1);
        rb_json_bound(stdout, "step_down_1", &res.down[1], 1);
        rb_json_bound(stdout, "step_up_0", &res.up[0], 1);
        rb_json_bound(stdout, "step_up_1", &res.up[1], 0);
        printf(",\n \"rough_start\": %.17g, \"rough\": [", res.rough_start);
        for (k = 0; k < o.seeds; k++) {
            printf("%s{\"seed\": %d, ", k ? ", " : "", k + 1);
            rb_json_bound(stdout, "amplitude", &res.rough[k], 0);
            printf("}");
        }
        printf("], \"rough_min\": %.17g, \"rough_median\": %.17g,\n ", res.rough_min, res.rough_median);
        rb_json_bound(stdout, "fmax_weaker", &res.weaker, 1);
        rb_json_bound(stdout, "fmax_stronger", &res.stronger, 0);
        printf(",\n \"push_forward\": %.17g, \"push_forward_fail\": %.17g, \"push_backward\": %.17g, "
               "\"push_backward_fail\": %.17g, \"runs\": %d, \"wall_s\": %.3f}\n", res.push.forward,
               res.push.forward_fail, res.push.backward, res.push.backward_fail, res.runs, tk_now() - t0);
        return res.ok ? 0 : EXIT_FELL;
    }
    printf("gait %s robustness: %s; incline %g deg, load %g kg\n", gait_version(), source,
           env.incline * GX_DEG, env.load);
    if (!res.ok) {
        printf("the level run falls before %g s: nothing measured\n",
               o.settle + (o.past > o.rough_walk ? o.past : o.rough_walk));
        return EXIT_FELL;
    }
    printf("level run: walks %g s; the step measured begins with the heel strike at %.3f s\n",
           res.level_walked, res.t_edge);
    printf("steps (walked %g s past that heel strike), edge at %.3f m (met by the %s leg) and %.3f m "
           "(the %s):\n", o.past, res.edge[0], res.edge_leg[0] ? "left" : "right", res.edge[1],
           res.edge_leg[1] ? "left" : "right");
    {
        char w[4][64];
        for (k = 0; k < 2; k++) {
            snprintf(w[k], sizeof w[k], "step down, met by the %s leg", res.edge_leg[k] ? "left" : "right");
            snprintf(w[2 + k], sizeof w[2 + k], "step up, met by the %s leg", res.edge_leg[k] ? "left" : "right");
        }
        rb_print_bound(stdout, w[0], &res.down[0], 100.0, "cm");
        rb_print_bound(stdout, w[1], &res.down[1], 100.0, "cm");
        rb_print_bound(stdout, w[2], &res.up[0], 100.0, "cm");
        rb_print_bound(stdout, w[3], &res.up[1], 100.0, "cm");
    }
    printf("rough ground (heights in [-A, A] every %g m from %.3f m, walked %g s):\n", o.cell,
           res.rough_start, o.rough_walk);
    for (k = 0; k < o.seeds; k++) {
        char what[64];
        snprintf(what, sizeof what, "amplitude A, seed %d", k + 1);
        rb_print_bound(stdout, what, &res.rough[k], 1000.0, "mm");
    }
    printf("  %-34s %9.4g mm, median %.4g mm (peak to peak 2A: %.4g, %.4g mm)\n", "smallest over the seeds",
           1000.0 * res.rough_min, 1000.0 * res.rough_median, 2000.0 * res.rough_min,
           2000.0 * res.rough_median);
    printf("muscle strength (every F_max by one factor, walked %g s):\n", o.settle + o.past);
    rb_print_bound(stdout, "weaker by", &res.weaker, 100.0, "%");
    rb_print_bound(stdout, "stronger by", &res.stronger, 100.0, "%");
    if (o.pushes && res.push.forward >= 0.0) {
        printf("pushes (0.1 s on the trunk at right mid-stance, %.3f s; recovered within 20 s):\n",
               res.push.t_push);
        printf("  %-34s %9.4g N    (fails at %.4g N)\n", "forward", res.push.forward, res.push.forward_fail);
        printf("  %-34s %9.4g N    (fails at %.4g N)\n", "backward", res.push.backward, res.push.backward_fail);
    } else if (o.pushes) {
        printf("pushes: the reference run fell before the push\n");
    }
    printf("%d runs, %.1f s wall\n", res.runs, tk_now() - t0);
    return 0;
}

/* The three integrator settings of the walk-time check. */
static void walk_env(const gait_env *base, int k, double cap, gait_env *e)
{
    *e = *base;
    e->duration = cap;
    e->rtol = k == 1 ? 1e-7 : k == 2 ? 1e-4 : 1e-5;
    e->integrator = k == 2 ? GAIT_ODE_RKC : GAIT_ODE_DOPRI5;
    e->max_steps = e->max_evals = 0;
}

static int cmd_stability(int argc, char **argv)
{
    static const char *const walk_name[3] = {"DOPRI5 rtol 1e-5", "DOPRI5 rtol 1e-7",
                                             "RKC rtol 1e-4"};
    gaitspec g;
    double p[GAIT_NPARAM], cap = 120.0, settle = 20.0, walked_s[3], mult[3], t0;
    gait_env env;
    gait_sim *work;
    gait_multiplier m[3];
    gait_push push;
    char source[512];
    int i, k, st, tsv = 0, quick = 0, nstrides = 8, walks = 1, fell_mult = 0, conv = 1, below = 1;
    int push_ok = 1, rc;
    char why[256] = "";
    long v;
    memset(&g, 0, sizeof g);
    for (i = 1; i < argc; i++) {
        if (is_help(argv[i])) {
            printf(stability_help, common_help);
            return 0;
        }
        if (!strcmp(argv[i], "--tsv")) { tsv = 1; continue; }
        if (!strcmp(argv[i], "--quick")) { quick = 1; continue; }
        if (!strcmp(argv[i], "--cap") || !strcmp(argv[i], "--settle") ||
            !strcmp(argv[i], "--strides")) {
            double d;
            if (i + 1 >= argc || parse_double(argv[i + 1], &d)) {
                errmsg("stability", "option %s needs a number", argv[i]);
                return EXIT_USAGE;
            }
            if (!strcmp(argv[i], "--cap")) {
                if (!(d > 0 && d <= 3600)) { errmsg("stability", "--cap must be in (0, 3600], not %s", argv[i + 1]); return EXIT_USAGE; }
                cap = d;
            } else if (!strcmp(argv[i], "--settle")) {
                if (!(d >= 0 && d <= 3000)) { errmsg("stability", "--settle must be in [0, 3000], not %s", argv[i + 1]); return EXIT_USAGE; }
                settle = d;
            } else {
                /* the range before the conversion (1e300 does not fit a long) */
                v = d >= 3 && d <= GAIT_MULT_MAXSTRIDE ? (long)d : 0;
                if (v == 0 || d != (double)v) {
                    errmsg("stability", "--strides must be an integer in [3, 32], not %s", argv[i + 1]);
                    return EXIT_USAGE;
                }
                nstrides = (int)v;
            }
            i++;
            continue;
        }
        st = common_option("stability", argc, argv, &i, &g);
        if (st < 0) return EXIT_USAGE;
        if (st == 0) {
            errmsg("stability", "unknown option '%s' (see gait stability --help)", argv[i]);
            return EXIT_USAGE;
        }
    }
    if ((st = make_gait("stability", &g, p, &env, source, sizeof source)) != 0) return st;
    push_note("stability", &env, cap);
    work = malloc(2 * sizeof *work);
    if (!work) {
        errmsg("stability", "%s", "out of memory");
        return EXIT_NOMEM;
    }
    t0 = tk_now();
    if (!tsv) {
        printf("gait %s stability: %s; incline %g deg, load %g kg", gait_version(), source,
               env.incline * GX_DEG, env.load);
        if (has_push(&env)) {
            printf("; ");
            print_push(stdout, &env);
        }
        printf("\n");
        printf("walks (cap %g s):\n", cap);
    }
    for (k = 0; k < 3; k++) {
        gait_env e;
        gait_result r;
        walk_env(&env, k, cap, &e);
        gait_sim_init_spec(&work[0], p, &e, &g.spec);
        gait_sim_run(&work[0]);
        gait_sim_result(&work[0], &r);
        walked_s[k] = r.end_reason == GAIT_END_TIME ? cap : r.t_end;
        if (walked_s[k] < cap) walks = 0;
        if (!tsv)
            printf("  %-18s %s at %.2f s, %.4f m/s\n", walk_name[k],
                   r.end_reason == GAIT_END_TIME ? "walked" : end_text(&r), walked_s[k], r.speed);
    }
    memset(m, 0, sizeof m);
    memset(&push, 0, sizeof push);
    for (k = 0; k < 3; k++) mult[k] = -1.0;
    if (!quick) {
        static const double mpush[3] = {10.0, 20.0, 10.0};
        /* the third estimate: 10 N again at rtol / 100 (the convergence check) */
        const double mrtol[3] = {env.rtol, env.rtol,
                                 env.rtol / 100.0 >= 1e-12 ? env.rtol / 100.0 : 1e-12};
        for (k = 0; k < 3; k++) {
            gait_env e = env;
            e.rtol = mrtol[k];
            st = gait_stability_multiplier(p, &e, &g.spec, settle, mpush[k], nstrides, work, &m[k]);
            mult[k] = st == GAIT_OK ? m[k].multiplier : -1.0;
            if (mult[k] < 0) fell_mult = 1;
            else if (!(mult[k] < STABLE_MULT)) below = 0;
        }
        /* converged: the three estimates agree */
        if (fell_mult || fabs(mult[0] - mult[1]) > STABLE_SPREAD ||
            fabs(mult[0] - mult[2]) > STABLE_SPREAD || fabs(mult[1] - mult[2]) > STABLE_SPREAD)
            conv = 0;
        st = gait_stability_push(p, &env, &g.spec, settle, 20.0, 2000.0, 5.0, work, &push);
        if (st != GAIT_OK) {
            push.forward = push.backward = -1.0;
            push_ok = 0;
        }
        if (!tsv) {
            printf("largest Floquet multiplier (decay of a 0.1 s push at right mid-swing after "
                   "%g s, %d strides):\n", settle, nstrides);
            for (k = 0; k < 3; k++) {
                int j;
                printf("  push %3g N, rtol %-6g %s", mpush[k], mrtol[k], mult[k] >= 0 ? "" : "FELL ");
                if (mult[k] >= 0) printf("%.3f  (stride ratios", mult[k]);
                for (j = 0; j + 1 < m[k].strides; j++) printf(" %.2f", m[k].ratio[j]);
                printf("%s\n", mult[k] >= 0 ? ")" : "");
            }
            printf("push recovery (0.1 s on the trunk at %.2f s, right mid-stance; walks 20 s "
                   "after):\n", push.t_push);
            if (push.forward < 0) printf("  the reference run fell before the push\n");
            else {
                printf("  forward  %6.0f N (%.1f N s)", push.forward, 0.1 * push.forward);
                if (push.forward_fail > 0) printf(", falls at %.0f N\n", push.forward_fail);
                else printf(", none up to 2000 N falls\n");
                printf("  backward %6.0f N (%.1f N s)", push.backward, 0.1 * push.backward);
                if (push.backward_fail > 0) printf(", falls at %.0f N\n", push.backward_fail);
                else printf(", none up to 2000 N falls\n");
            }
        }
    }
    free(work);
    if (tsv) {
        printf("%s", source);
        for (k = 0; k < 3; k++) printf("\t%.2f", walked_s[k]);
        for (k = 0; k < 3; k++) printf("\t%.3f", mult[k]);
        printf("\t%.0f\t%.0f\n", push.forward, push.backward);
    }
    /* the verdict: what holds, and what is not shown */
    if (!walks) {
        size_t n = 0;
        rc = EXIT_FELL;
        for (k = 0; k < 3; k++)
            if (walked_s[k] < cap && n < sizeof why)
                n += (size_t)snprintf(why + n, sizeof why - n, "%s%s at %.2f s", n ? ", " : "",
                                      walk_name[k], walked_s[k]);
    } else if (quick || (conv && below && push_ok)) {
        rc = 0;
    } else {
        double lo = mult[0], hi = mult[0];
        for (k = 1; k < 3; k++) {
            if (mult[k] < lo) lo = mult[k];
            if (mult[k] > hi) hi = mult[k];
        }
        rc = EXIT_NOT_SHOWN;
        if (fell_mult)
            snprintf(why, sizeof why, "a converged multiplier (the run of an estimate fell after its push)");
        else if (!conv)
            snprintf(why, sizeof why, "a converged multiplier (the three estimates %.3f, %.3f, %.3f differ "
                     "by %.3f, more than %.2f)", mult[0], mult[1], mult[2], hi - lo, STABLE_SPREAD);
        else if (!below)
            snprintf(why, sizeof why, "a multiplier below %.2f (the three estimates agree at %.3f, %.3f, "
                     "%.3f)", STABLE_MULT, mult[0], mult[1], mult[2]);
        else snprintf(why, sizeof why, "push recovery (the reference run fell before the push)");
    }
    if (!tsv) {
        if (rc == EXIT_FELL)
            printf("verdict: falls: %s (the cap is %g s)", why, cap);
        else if (quick)
            printf("verdict: walks %g s under all three settings (--quick: the multiplier and the pushes "
                   "are not measured)", cap);
        else if (rc == 0)
            printf("verdict: stable: walks %g s under all three settings, and the three multiplier "
                   "estimates agree below %.2f (%.3f, %.3f, %.3f)", cap, STABLE_MULT, mult[0], mult[1],
                   mult[2]);
        else printf("verdict: walks %g s under all three settings; not shown: %s", cap, why);
        printf(" (%.1f s wall)\n", tk_now() - t0);
    }
    return rc;
}

/* ================================================================== model */

static const char model_help[] =
"usage: gait model [--show | --check] [--preset NAME] [--model FILE]\n"
"  The model's constants as data (docs/spec.md): --show prints every field\n"
"  of gait_spec as \"name value\" lines (model.md's model, or FILE over it),\n"
"  which --model FILE reads back to the same bits; --preset NAME starts from\n"
"  that preset's model (the deficit presets' SOL and GAS); --check only reads and\n"
"  checks FILE (a parse error names its line and reason, a field out of\n"
"  range is named with its range).\n"
"exit: 0, 2 bad option or a field out of range, 3 file unreadable or invalid,\n"
"      5 out of memory\n";

static int cmd_model(int argc, char **argv)
{
    const char *file = NULL, *preset = NULL;
    int i, show = 1, st, k = -1;
    gait_spec sp;
    char *buf;
    size_t n;
    for (i = 1; i < argc; i++) {
        if (is_help(argv[i])) {
            fputs(model_help, stdout);
            return 0;
        }
        if (!strcmp(argv[i], "--show")) show = 1;
        else if (!strcmp(argv[i], "--check")) show = 0;
        else if (!strcmp(argv[i], "--model") && i + 1 < argc) file = argv[++i];
        else if (!strcmp(argv[i], "--preset") && i + 1 < argc) preset = argv[++i];
        else {
            errmsg("model", "unknown option '%s' (see gait model --help)", argv[i]);
            return EXIT_USAGE;
        }
    }
    if (preset && (k = gait_preset_index(preset)) < 0) {
        errmsg("model", "no preset '%s' (gait presets lists them)", preset);
        return EXIT_USAGE;
    }
    if (k >= 0) gait_preset_spec(k, &sp);
    else gait_spec_default(&sp);
    if ((st = load_model_over("model", file, &sp)) != 0) return st;
    if (!show) {
        printf("gait model: %s is a valid model\n", file ? file : preset ? preset : "the default");
        return 0;
    }
    n = gait_spec_format(&sp, NULL, 0);
    buf = malloc(n + 1);
    if (!buf) {
        errmsg("model", "%s", "out of memory");
        return EXIT_NOMEM;
    }
    gait_spec_format(&sp, buf, n + 1);
    printf("# gait %s model (gait_spec, docs/spec.md): %s%s%s%s\n", gait_version(),
           preset ? "preset " : "", preset ? preset : "", preset && file ? " + " : "",
           file ? file : preset ? "" : "model.md's");
    fputs(buf, stdout);
    free(buf);
    return 0;
}

/* =============================================================== converge */

static const char converge_help[] =
"usage: gait converge [options]\n"
"  How the objective, the speed and the heel strike times of a gait move\n"
"  with the integration (docs/stability.md): DOPRI5 at rtol 1e-5 ... 1e-10\n"
"  and RKC at 1e-4, each with the gait events at step ends (the default) and\n"
"  located inside the step (gait_env.locate_events = 1). Columns: R, its\n"
"  relative difference from the located DOPRI5 1e-10 run, speed, the time of\n"
"  the last right heel strike and its difference from that run, heel strikes\n"
"  and derivative calls per simulated second.\n"
"%s"
"exit: 0, 2 bad option or environment, 3 parameter file, 5 out of memory\n";

static int cmd_converge(int argc, char **argv)
{
    static const double rtols[6] = {1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};
    gaitspec g;
    double p[GAIT_NPARAM], R[2][7], v[2][7], hs[2][7], cps[2][7];
    int nhs[2][7], i, k, loc, st;
    gait_env env;
    gait_sim *sim;
    char source[512];
    memset(&g, 0, sizeof g);
    for (i = 1; i < argc; i++) {
        if (is_help(argv[i])) {
            printf(converge_help, common_help);
            return 0;
        }
        st = common_option("converge", argc, argv, &i, &g);
        if (st < 0) return EXIT_USAGE;
        if (st == 0) {
            errmsg("converge", "unknown option '%s' (see gait converge --help)", argv[i]);
            return EXIT_USAGE;
        }
    }
    if ((st = make_gait("converge", &g, p, &env, source, sizeof source)) != 0) return st;
    push_note("converge", &env, env.duration);
    sim = malloc(sizeof *sim);
    if (!sim) {
        errmsg("converge", "%s", "out of memory");
        return EXIT_NOMEM;
    }
    for (loc = 0; loc < 2; loc++)
        for (k = 0; k < 7; k++) {
            gait_env e = env;
            gait_result r;
            int h = 0;
            e.locate_events = loc;
            if (k < 6) {
                e.integrator = GAIT_ODE_DOPRI5;
                e.rtol = rtols[k];
            } else {
                e.integrator = GAIT_ODE_RKC;
                e.rtol = 1e-4;
            }
            hs[loc][k] = 0.0;
            gait_sim_init_spec(sim, p, &e, &g.spec);
            while (!gait_sim_done(sim)) {
                gait_sim_step(sim);
                if (sim->heel_strikes[0] != h) {
                    h = sim->heel_strikes[0];
                    hs[loc][k] = sim->last_hs[0];
                }
            }
            gait_sim_result(sim, &r);
            R[loc][k] = r.objective;
            v[loc][k] = r.speed;
            nhs[loc][k] = r.heel_strikes;
            cps[loc][k] = r.t_end > 0 ? (double)r.evals / r.t_end : 0.0;
        }
    free(sim);
    printf("gait %s converge: %s; ", gait_version(), source);
    print_env(stdout, &env);
    printf("\n| integrator | events | R | R / R_ref - 1 | speed (m/s) | last right heel strike (s) "
           "| minus ref (ms) | heel strikes | calls / s |\n|---|---|---|---|---|---|---|---|---|\n");
    for (loc = 0; loc < 2; loc++)
        for (k = 0; k < 7; k++) {
            char name[32];
            if (k < 6) snprintf(name, sizeof name, "DOPRI5 %g", rtols[k]);
            else snprintf(name, sizeof name, "RKC 1e-4");
            printf("| %s | %s | %.10f | %+.2e | %.4f | %.4f | %+.2f | %d | %.0f |\n", name,
                   loc ? "located" : "step ends", R[loc][k], R[loc][k] / R[1][5] - 1.0, v[loc][k],
                   hs[loc][k], 1000.0 * (hs[loc][k] - hs[1][5]), nhs[loc][k], cps[loc][k]);
        }
    return 0;
}

/* =============================================================== simulate */

static const char simulate_help[] =
"usage: gait simulate [options] [--csv FILE] [--mot FILE] [--sto FILE] [--svg FILE]\n"
"                     [--grf FILE [--external-loads FILE]] [--osim FILE]\n"
"  Simulates one gait and writes its trajectory, sampled at a fixed rate\n"
"  (exactly, from the integrator's dense output). FILE - is standard output.\n"
"  --csv FILE         every variable: a comment line (# ..., the start\n"
"                     transient: the first 2 strides), a row of column names,\n"
"                     a row of units, then one row per sample (SI units; see\n"
"                     docs/cli.md)\n"
"  --degrees          CSV angles in deg and deg/s instead of rad and rad/s\n"
"  --mot FILE         OpenSim motion: time and the coordinates pelvis_tilt,\n"
"                     pelvis_tx, pelvis_ty, hip_flexion_r/l, knee_angle_r/l,\n"
"                     ankle_angle_r/l in degrees and m (inDegrees=yes)\n"
"  --sto FILE         OpenSim storage: per muscle /forceset/NAME/activation,\n"
"                     /fiber_length (m), |excitation, |tendon_force (N),\n"
"                     |fiber_velocity (m/s)\n"
"  --grf FILE         OpenSim ground reaction forces (.mot): per foot\n"
"                     ground_force_S_vx/vy/vz (N), ground_force_S_px/py/pz\n"
"                     (m, the centre of pressure), ground_torque_S_x/y/z\n"
"                     (N m), S = r, l; in ground, x forward, y up, z lateral\n"
"  --external-loads FILE  with --grf: OpenSim ExternalLoads (.xml) applying\n"
"                     them to calcn_r and calcn_l, expressed in ground\n"
"  --osim FILE        OpenSim 4 model (.osim) of the walker in use (--model,\n"
"                     a preset's model; --load merged into the trunk):\n"
"                     bodies, joints, coordinates, the 16 muscles, joint\n"
"                     limits, contact (docs/opensim.md: what carries over)\n"
"  --svg FILE         animated SVG of the walk (plays in any browser)\n"
"  --rate HZ          samples per second (default 100)\n"
"  --from S, --to S   the time window written (default: the whole run)\n"
"  --fps N            animation frames per second (default 25)\n"
"  --svg-frame K      draw only frame K, not animated (for SVG renderers\n"
"                     without animation, such as rsvg-convert)\n"
"  --quiet            no messages on stderr (and no progress on a terminal)\n"
"%s"
"  The window, the frame and the output files are checked before the run:\n"
"  a window that holds no sample, an --svg-frame past the last frame or an\n"
"  output that cannot be written is an error, not an empty file.\n"
"exit: 0 walked the whole duration, 1 fell (the files are still written,\n"
"      unless the fall came before --from: then there is nothing to write,\n"
"      and it says so), 2 bad option or environment, a window or frame\n"
"      outside the run, 3 a file could not be read or written, 4 stopped by\n"
"      a budget (the files are still written), 5 out of memory\n";

/* The CSV file's first line: a comment that marks the start transient
 * (pandas.read_csv(f, header=[0, 1], comment='#') skips it). */
static void csv_comment(FILE *f, const gx_meta *meta, const gait_result *r, double t_steady)
{
    fprintf(f, "# gait %s simulate: %s; the run starts from rest (zero tendon force at t = 0, a hard "
               "first heel strike): ", gait_version(), meta->source);
    if (t_steady >= 0.0)
        fprintf(f, "the first %d strides, t < %.3f s (the %s right heel strike), are the start "
                   "transient; gait eval and gait report analyse the strides after it\n",
                GX_SKIP_STRIDES, t_steady, GX_SKIP_STRIDES == 2 ? "3rd" : "next");
    else
        fprintf(f, "the run ended at t = %.3f s, within its first %d strides: all of it is the start "
                   "transient\n", r->t_end, GX_SKIP_STRIDES);
}

/* The ExternalLoads file's name for the GRF file grf, written at xml: its
 * base name when both are in one directory, else grf as given. */
static const char *grf_datafile(const char *grf, const char *xml)
{
    const char *a = strrchr(grf, '/'), *b = strrchr(xml, '/');
    size_t na = a ? (size_t)(a - grf) : 0, nb = b ? (size_t)(b - xml) : 0;
    if (!strcmp(xml, "-") || (na == nb && !strncmp(grf, xml, na))) return a ? a + 1 : grf;
    return grf;
}

/* What the OpenSim writers need beyond the samples. */
typedef struct osim_ctx {
    const gait_spec *spec;   /* the model in use */
    const gait_env *env;     /* its incline and load */
    const char *grf;         /* the --grf path (for --external-loads) */
} osim_ctx;

static int write_one(const char *path, const char *what, int kind, const gx_track *tr,
                     const gx_meta *meta, int degrees, const gx_svg_opts *so, int quiet,
                     const gait_result *r, double t_steady, const osim_ctx *oc)
{
    outfile of;
    int bad;
    const char *base;
    if (outfile_open(&of, path, OUTFILE_DASH) != 0) {
        fprintf(stderr, "%s simulate: cannot write %s: %s\n", prog, path, of.why);
        return EXIT_FILE;
    }
    base = strrchr(path, '/');
    base = base ? base + 1 : path;
    switch (kind) {
    case 0:
        csv_comment(of.f, meta, r, t_steady);
        bad = gx_write_csv(of.f, tr, degrees);
        break;
    case 1: bad = gx_write_mot(of.f, tr, base); break;
    case 2: bad = gx_write_sto(of.f, tr, base); break;
    case 3: bad = gx_write_svg(of.f, tr, meta, so); break;
    case 4: bad = gx_write_grf(of.f, tr, base); break;
    case 5: bad = gx_write_external_loads(of.f, grf_datafile(oc->grf, path)); break;
    default: bad = gx_write_osim(of.f, oc->spec, oc->env->incline, oc->env->load, meta->source); break;
    }
    if (bad) { /* discarded: a file keeps its old text */
        outfile_close(&of, 0);
        fprintf(stderr, "%s simulate: writing %s failed%s%s%s\n", prog, path,
                kind == 3 && tr->n < 2 ? " (fewer than two samples)" : "", of.why[0] ? ": " : "",
                of.why);
        return EXIT_FILE;
    }
    if (outfile_close(&of, 1) != 0) {
        fprintf(stderr, "%s simulate: writing %s failed: %s\n", prog, path, of.why);
        return EXIT_FILE;
    }
    if (quiet) return 0;
    if (kind == 3 && so->static_frame >= 0) /* one picture, not an animation */
        fprintf(stderr, "wrote %s (SVG picture of frame %d, t = %.3f s; not animated)\n", path,
                so->static_frame, tr->s[0].f.t + so->static_frame / so->fps);
    else if (kind < 5) fprintf(stderr, "wrote %s (%s, %ld samples)\n", path, what, tr->n);
    else fprintf(stderr, "wrote %s (%s)\n", path, what);
    return 0;
}

/* Can path be written (examples/outfile.h)? Returns 0 or EXIT_FILE (message
 * printed). */
static int check_writable(const char *path)
{
    char why[320];
    if (outfile_check(path, OUTFILE_DASH, why, sizeof why) == 0) return 0;
    fprintf(stderr, "%s simulate: cannot write %s: %s (nothing was simulated)\n", prog, path, why);
    return EXIT_FILE;
}

/* The animation's frame count for samples from t0 to t1 (gx_write_svg). */
static long svg_frames(double t0, double t1, double fps)
{
    long nf = (long)floor((t1 - t0) * fps + 1e-9) + 1;
    return nf < 2 ? 2 : nf;
}

/* simulate's output files: CSV, .mot, .sto, SVG, GRF .mot, ExternalLoads,
 * .osim */
#define NOUT 7

static int cmd_simulate(int argc, char **argv)
{
    static const char *const what[NOUT] = {"CSV", "OpenSim motion", "OpenSim storage", "animated SVG",
                                           "OpenSim ground reaction forces",
                                           "OpenSim external loads", "OpenSim model"};
    gaitspec g;
    const char *out[NOUT] = {NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    osim_ctx oc;
    double p[GAIT_NPARAM], rate = 100.0, t_from = 0.0, t_to = 1e300, wall, t_steady = -1.0;
    double t_last;
    gait_env env;
    gait_result r;
    gx_track tr = {NULL, 0, 0};
    gx_meta meta;
    gx_svg_opts so;
    progress pg;
    char source[512];
    int i, k, st, degrees = 0, quiet = 0, any = 0, rc = 0, to_given = 0;
    long k0, k1;

    memset(&g, 0, sizeof g);
    gx_svg_opts_default(&so);
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        static const char *const fileopt[NOUT] = {"--csv", "--mot", "--sto", "--svg", "--grf",
                                                  "--external-loads", "--osim"};
        double *num = NULL, d;
        if (is_help(a)) {
            printf(simulate_help, common_help);
            return 0;
        }
        if (!strcmp(a, "--degrees")) {
            degrees = 1;
            continue;
        }
        if (!strcmp(a, "--quiet")) {
            quiet = 1;
            continue;
        }
        st = common_option("simulate", argc, argv, &i, &g);
        if (st < 0) return EXIT_USAGE;
        if (st > 0) continue;
        for (k = 0; k < NOUT; k++)
            if (!strcmp(a, fileopt[k])) break;
        if (k == NOUT && strcmp(a, "--rate") && strcmp(a, "--from") && strcmp(a, "--to") &&
            strcmp(a, "--fps") && strcmp(a, "--svg-frame")) {
            errmsg("simulate", "unknown option '%s' (see gait simulate --help)", a);
            return EXIT_USAGE;
        }
        if (i + 1 >= argc) {
            errmsg("simulate", "option %s needs a value", a);
            return EXIT_USAGE;
        }
        i++;
        if (k < NOUT) {
            out[k] = argv[i];
            any = 1;
            continue;
        }
        if (!strcmp(a, "--rate")) num = &rate;
        else if (!strcmp(a, "--from")) num = &t_from;
        else if (!strcmp(a, "--to")) num = &t_to, to_given = 1;
        else if (!strcmp(a, "--fps")) num = &so.fps;
        if (parse_double(argv[i], num ? num : &d)) {
            fprintf(stderr, "%s simulate: %s: not a finite number: '%s'\n", prog, a, argv[i]);
            return EXIT_USAGE;
        }
        if (!num) {
            if (d < 0 || d != floor(d) || d > 1e7) {
                errmsg("simulate", "--svg-frame needs a frame number >= 0, not '%s'", argv[i]);
                return EXIT_USAGE;
            }
            so.static_frame = (int)d;
        }
    }
    if (!(rate > 0.0 && rate <= 1e5) || !(so.fps > 0.0 && so.fps <= 1000.0)) {
        errmsg("simulate", "%s", "need 0 < --rate <= 1e5 and 0 < --fps <= 1000");
        return EXIT_USAGE;
    }
    if (!(t_from >= 0.0) || !(t_from <= t_to)) {
        fprintf(stderr, "%s simulate: need 0 <= --from <= --to (from %g s, to %g s)\n", prog, t_from,
                t_to);
        return EXIT_USAGE;
    }
    if (!any) {
        errmsg("simulate", "%s", "nothing to write: give --csv, --mot, --sto, --svg, --grf or --osim "
                                 "(see --help)");
        return EXIT_USAGE;
    }
    if (out[5] && !out[4]) {
        errmsg("simulate", "%s", "--external-loads names the --grf file: give --grf FILE too");
        return EXIT_USAGE;
    }
    if ((st = make_gait("simulate", &g, p, &env, source, sizeof source)) != 0) return st;

    /* the window against the run, before anything runs: the samples are at
     * k / rate, from k0 to k1 (as gx_record takes them) */
    if (t_from > env.duration) {
        fprintf(stderr, "%s simulate: --from %g s is after the end of the run (duration %g s): "
                "nothing to record\n", prog, t_from, env.duration);
        return EXIT_USAGE;
    }
    t_last = t_to < env.duration ? t_to : env.duration;
    k0 = t_from > 0.0 ? (long)ceil(t_from * rate - 1e-9) : 0;
    k1 = (long)floor(t_last * rate + 1e-9);
    if (k1 < k0) {
        fprintf(stderr, "%s simulate: the window %g-%g s holds no sample at --rate %g\n", prog, t_from,
                t_last, rate);
        return EXIT_USAGE;
    }
    if (out[3] && k1 == k0) {
        fprintf(stderr, "%s simulate: --svg needs two samples or more; the window %g-%g s holds one at "
                "--rate %g\n", prog, t_from, t_last, rate);
        return EXIT_USAGE;
    }
    if (out[3] && so.static_frame >= 0) {
        long nf = svg_frames((double)k0 / rate, (double)k1 / rate, so.fps);
        if (so.static_frame >= nf) {
            fprintf(stderr, "%s simulate: --svg-frame %d is past the last frame: the window %g-%g s "
                    "has %ld frames at --fps %g (0 to %ld)\n", prog, so.static_frame,
                    (double)k0 / rate, (double)k1 / rate, nf, so.fps, nf - 1);
            return EXIT_USAGE;
        }
    }
    if (!quiet) push_note("simulate", &env, env.duration);
    if (has_push(&env)) { /* the files' headers and the summary name it */
        char buf[160];
        size_t n = strlen(source);
        snprintf(source + n, sizeof source - n, "; %s", push_text(&env, buf, sizeof buf));
    }
    if (to_given && t_to > env.duration && !quiet)
        fprintf(stderr, "%s simulate: note: --to %g s is after the end of the run: the window ends "
                "at %g s\n", prog, t_to, env.duration);
    for (k = 0; k < NOUT; k++)
        if (out[k] && (rc = check_writable(out[k])) != 0) return rc;
    if (out[4] && has_push(&env) && !quiet)
        fprintf(stderr, "%s simulate: note: the push is an external force on the trunk that --grf does "
                "not hold: inverse dynamics of these files shows it as a residual force on the pelvis\n",
                prog);

    wall = tk_now();
    progress_start(&pg, !quiet);
    st = gx_record_ex(p, &env, g.has_model ? &g.spec : NULL, rate, t_from, t_to, &tr, &r, &t_steady,
                      progress_cb, &pg);
    progress_end(&pg);
    if (st != GAIT_OK) {
        gx_track_free(&tr);
        if (st == GAIT_ENONFINITE) {
            errmsg("simulate", "%s", "out of memory (the samples are held in memory: lower --rate "
                                     "or the window)");
            return EXIT_NOMEM;
        }
        errmsg("simulate", "the simulation could not start: %s", gait_status_string(st));
        return EXIT_USAGE;
    }
    if (!quiet)
        fprintf(stderr, "%s: %s at t = %.3f s, objective %.10g, speed %.3f m/s (%.2f s wall)\n", source,
                end_text(&r), r.t_end, r.objective, r.speed, tk_now() - wall);
    meta.source = source;
    meta.incline = env.incline;
    meta.load = env.load;
    meta.rate = rate;
    meta.terrain = &env.terrain;
    /* a fall before the window (or too early for the frame asked for):
     * nothing, not an empty file */
    if (tr.n == 0) {
        fprintf(stderr, "%s simulate: the run ended at t = %.3f s (%s), before --from %g s: no "
                "sample, no file written\n", prog, r.t_end, end_name(r.end_reason), t_from);
        gx_track_free(&tr);
        return walked(&r) ? EXIT_FILE : run_exit(&r);
    }
    oc.spec = &g.spec;
    oc.env = &env;
    oc.grf = out[4];
    for (k = 0; k < NOUT; k++) {
        if (!out[k] || rc) continue;
        if (k == 3 && (tr.n < 2 || (so.static_frame >= 0 &&
                                    so.static_frame >= svg_frames(tr.s[0].f.t, tr.s[tr.n - 1].f.t,
                                                                  so.fps)))) {
            fprintf(stderr, "%s simulate: the run ended at t = %.3f s (%s): %s, so %s was not "
                    "written\n", prog, r.t_end, end_name(r.end_reason),
                    tr.n < 2 ? "one sample, an animation needs two"
                             : "the recording is shorter than --svg-frame needs", out[k]);
            if (walked(&r)) rc = EXIT_FILE;
            continue;
        }
        rc = write_one(out[k], what[k], k, &tr, &meta, degrees, &so, quiet, &r, t_steady, &oc);
    }
    gx_track_free(&tr);
    if (rc) return rc;
    return run_exit(&r);
}

/* ================================================================ presets */

static const char presets_help[] =
"usage: gait presets [--eval [NAME...]] [--model FILE] [--show NAME] [--json]\n"
"  Lists the shipped gaits (gait_preset_*): name, incline, load, description.\n"
"  --eval [NAME...]   evaluate every preset (or the named ones) in its own\n"
"                     environment and with its own model: objective, speed\n"
"                     (of the whole run: gait eval gives the strides' too),\n"
"                     heel strikes, end\n"
"  --model FILE       with --eval: every preset's gait under this model\n"
"                     instead (FILE over model.md's, not over the presets'\n"
"                     own models), ranked by how long it walks, then by R:\n"
"                     where to start a search for a new model; - = stdin\n"
"  --show NAME        print the preset's design vector as a parameter file\n"
"                     (\"name value\" lines, 17 digits: the same bits back)\n"
"  --duration S       simulated time of --eval (default 10)\n"
"  --json             JSON lines instead of a table\n"
"exit: 0, 1 if an evaluated preset fell, 2 unknown preset or option, or an\n"
"      environment out of range (--duration; named with its range), 4 a\n"
"      budget stopped one (and none fell)\n";

/* One evaluated preset of a ranking (presets --eval --model). */
typedef struct ranked {
    int k;          /* preset index */
    gait_env env;
    gait_result r;
} ranked;

/* Longest walk first, then the lowest objective, then the preset order. */
static int ranked_cmp(const void *a, const void *b)
{
    const ranked *x = a, *y = b;
    if (x->r.t_fall != y->r.t_fall) return x->r.t_fall > y->r.t_fall ? -1 : 1;
    if (x->r.objective != y->r.objective) return x->r.objective < y->r.objective ? -1 : 1;
    return x->k - y->k;
}

static int cmd_presets(int argc, char **argv)
{
    const char *show = NULL, *names[64], *duration = NULL, *model_file = NULL;
    int i, k, n = gait_preset_count(), eval = 0, json = 0, nnames = 0, fell = 0;
    gait_spec user;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (is_help(a)) {
            printf("%s", presets_help);
            return 0;
        } else if (!strcmp(a, "--eval")) eval = 1;
        else if (!strcmp(a, "--json")) json = 1;
        else if ((!strcmp(a, "--show") || !strcmp(a, "--duration") || !strcmp(a, "--model")) &&
                 i + 1 < argc) {
            if (a[2] == 's') show = argv[++i];
            else if (a[2] == 'm') model_file = argv[++i];
            else duration = argv[++i];
        } else if (eval && a[0] != '-' && nnames < 64) names[nnames++] = a;
        else {
            errmsg("presets", "unknown option or missing value '%s' (see gait presets --help)", a);
            return EXIT_USAGE;
        }
    }
    for (k = 0; k < nnames; k++)
        if (gait_preset_index(names[k]) < 0) {
            errmsg("presets", "no preset '%s'", names[k]);
            return EXIT_USAGE;
        }
    if (model_file && (!eval || show)) {
        errmsg("presets", "%s", "--model ranks the presets' gaits under a model: it goes with --eval "
               "(and not --show; gait model --show --preset NAME prints a preset's model)");
        return EXIT_USAGE;
    }
    /* every environment is checked before anything runs, as every verb
     * checks its own: an invalid one is exit 2 with its field and range,
     * not a run scored as a fall */
    for (k = 0; k < n; k++) {
        gait_env env;
        char what[256];
        gait_preset(k, NULL, &env);
        if (!duration) continue;
        snprintf(what, sizeof what, "--duration %s", duration);
        if (hex_refused("presets", "--duration", duration) ||
            set_field("presets", what, "duration", duration, &env) || check_env("presets", &env))
            return EXIT_USAGE;
    }
    if (show) {
        double p[GAIT_NPARAM];
        char *buf;
        size_t len;
        k = gait_preset_index(show);
        if (k < 0) {
            errmsg("presets", "no preset '%s'", show);
            return EXIT_USAGE;
        }
        gait_preset(k, p, NULL);
        len = gait_params_format(p, NULL, 0);
        buf = malloc(len + 1);
        if (!buf) {
            errmsg("presets", "%s", "out of memory");
            return EXIT_NOMEM;
        }
        gait_params_format(p, buf, len + 1);
        printf("# gait preset %s: %s\n", show, gait_preset_description(k));
        if (gait_preset_model(k))
            printf("# optimised with a model of its own (not model.md's): gait model --show "
                   "--preset %s > FILE gives it, --model FILE reads it\n", show);
        fputs(buf, stdout);
        free(buf);
        return 0;
    }
    if (model_file) {
        /* the presets' gaits under the user's model, ranked */
        ranked *rk = malloc((size_t)n * sizeof *rk);
        int m = 0, st;
        if (!rk) {
            errmsg("presets", "%s", "out of memory");
            return EXIT_NOMEM;
        }
        if ((st = load_model("presets", model_file, &user)) != 0) {
            free(rk);
            return st;
        }
        for (k = 0; k < n; k++) {
            double p[GAIT_NPARAM];
            int j, want = nnames == 0;
            for (j = 0; j < nnames; j++)
                if (gait_preset_index(names[j]) == k) want = 1;
            if (!want) continue;
            rk[m].k = k;
            gait_preset(k, p, &rk[m].env);
            if (duration) gait_env_set(&rk[m].env, "duration", duration); /* checked above */
            gait_eval_spec(p, &rk[m].env, &user, &rk[m].r);
            if (!walked(&rk[m].r)) fell = fell == EXIT_FELL ? EXIT_FELL : run_exit(&rk[m].r);
            m++;
        }
        qsort(rk, (size_t)m, sizeof *rk, ranked_cmp);
        if (!json)
            printf("# the presets' gaits under %s (over model.md's; not their own models), in their "
                   "environments, ranked by how long they walk, then by R\n%4s %-13s %9s %8s %10s "
                   "%14s %9s  %s\n", model_file, "rank", "name", "incline", "load", "walks (s)",
                   "objective", "speed", "end");
        for (i = 0; i < m; i++) {
            const ranked *q = &rk[i];
            if (json) {
                printf("{\"rank\": %d, \"name\": \"%s\", \"model\": ", i + 1, gait_preset_name(q->k));
                json_str(stdout, model_file);
                printf(", \"incline_deg\": %.17g, \"load_kg\": %.17g, \"walks_s\": %.17g, "
                       "\"objective\": %.17g, \"speed\": %.17g, \"end\": \"%s\", \"t_end\": %.17g}\n",
                       q->env.incline * GX_DEG, q->env.load, q->r.t_fall, q->r.objective, q->r.speed,
                       end_name(q->r.end_reason), q->r.t_end);
            } else
                printf("%4d %-13s %5.1f deg %5.1f kg %10.2f %14.10g %5.3f m/s  %s\n", i + 1,
                       gait_preset_name(q->k), q->env.incline * GX_DEG, q->env.load, q->r.t_fall,
                       q->r.objective, q->r.speed, end_text(&q->r));
        }
        free(rk);
        return fell;
    }
    if (!json && !eval) printf("%-13s %9s %8s  %s\n", "name", "incline", "load", "description");
    if (!json && eval)
        printf("%-13s %9s %8s %14s %9s %11s  %s\n", "name", "incline", "load", "objective", "speed",
               "heel str.", "end");
    for (k = 0; k < n; k++) {
        double p[GAIT_NPARAM];
        gait_env env;
        gait_result r;
        int j, want = nnames == 0;
        for (j = 0; j < nnames; j++)
            if (gait_preset_index(names[j]) == k) want = 1;
        if (!want) continue;
        gait_preset(k, p, &env);
        if (duration) gait_env_set(&env, "duration", duration); /* checked above */
        if (!eval) {
            if (json)
                printf("{\"name\": \"%s\", \"incline_deg\": %.17g, \"load_kg\": %.17g, \"description\": \"%s\"}\n",
                       gait_preset_name(k), env.incline * GX_DEG, env.load, gait_preset_description(k));
            else
                printf("%-13s %5.1f deg %5.1f kg  %s\n", gait_preset_name(k), env.incline * GX_DEG, env.load,
                       gait_preset_description(k));
            continue;
        }
        {
            gait_spec sp;
            gait_preset_spec(k, &sp);
            gait_eval_spec(p, &env, &sp, &r);
        }
        if (!walked(&r)) fell = fell == EXIT_FELL ? EXIT_FELL : run_exit(&r);
        if (json)
            printf("{\"name\": \"%s\", \"incline_deg\": %.17g, \"load_kg\": %.17g, \"objective\": %.17g, "
                   "\"speed\": %.17g, \"heel_strikes\": %d, \"end\": \"%s\", \"t_end\": %.17g}\n",
                   gait_preset_name(k), env.incline * GX_DEG, env.load, r.objective, r.speed, r.heel_strikes,
                   end_name(r.end_reason), r.t_end);
        else
            printf("%-13s %5.1f deg %5.1f kg %14.10g %5.3f m/s %5d + %-3d  %s\n", gait_preset_name(k),
                   env.incline * GX_DEG, env.load, r.objective, r.speed, r.heel_strikes_leg[0],
                   r.heel_strikes_leg[1], end_text(&r));
        fflush(stdout);
    }
    return fell;
}

/* ===================================================== optimize and report */

/* The programs linked into gait (examples/optimize.c and walk.c, built with
 * -DGAIT_LINKED): gait optimize and gait sweep --reoptimise run the
 * optimiser, gait report the gait-cycle report. */
int gait_optimize_main(int argc, char **argv);
int gait_walk_main(int argc, char **argv);

/* Runs the program installed as `installed` (gait-optimize or gait-walk) on
 * args (args[0] is replaced): the copy linked into this binary, in a child
 * process (its exit() and state stay its own, as a separate program's
 * would), or, if $envvar names one, that program (another build of it, e.g.
 * gait-optimize-mpi) by exec. The child gets $GAIT_PROGNAME = as (e.g. "gait
 * optimize"), the name its messages start with, so that they name the verb
 * the user typed. Returns its exit code (128 + signal if killed), or
 * EXIT_NOTFOUND if $envvar's program cannot be run. argv0 and built are
 * unused since the programs are linked in (kept for the callers' one form). */
static int run_helper(const char *argv0, const char *envvar, const char *installed,
                      const char *built, const char *as, char **args)
{
    const char *over = getenv(envvar);
    int (*linked)(int, char **) = !strcmp(installed, "gait-optimize") ? gait_optimize_main
                                                                       : gait_walk_main;
    int status, n;
    pid_t pid;
    (void)argv0;
    (void)built;
    /* a program named by the environment is the one meant: not the linked one */
    if (over && *over && access(over, X_OK) != 0) {
        fprintf(stderr, "%s: $%s is '%s', which cannot be run: %s (unset it to run the %s linked "
                "into %s)\n", prog, envvar, over, strerror(errno), installed, prog);
        return EXIT_NOTFOUND;
    }
    fflush(stdout);
    fflush(stderr);
    pid = fork();
    if (pid < 0) {
        perror("gait: fork");
        return EXIT_NOMEM;
    }
    if (pid == 0) {
        if (setenv("GAIT_PROGNAME", as, 1) != 0) _exit(EXIT_NOMEM);
        if (over && *over) {
            args[0] = (char *)over;
            execv(over, args);
            fprintf(stderr, "%s: cannot run $%s (%s): %s\n", prog, envvar, over, strerror(errno));
            _exit(EXIT_NOTFOUND);
        }
        /* the name a search's "reproduce" line gives: gait optimize passes
           the optimiser's own options through */
        args[0] = linked == gait_optimize_main ? "gait optimize" : "gait report";
        for (n = 0; args[n]; n++) {}
        exit(linked(n, args)); /* exit, not _exit: the child's stdio is flushed */
    }
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return EXIT_NOTFOUND;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : EXIT_NOTFOUND;
}

/* Writes text into a new temporary file (in $TMPDIR, else /tmp) whose path
 * goes into path (of size cap; "" on failure). Returns 0 or EXIT_FILE
 * (message printed). */
static int write_temp(const char *verb, const char *text, char *path, size_t cap)
{
    const char *dir = getenv("TMPDIR");
    FILE *f;
    int fd, bad;
    snprintf(path, cap, "%s/gait-preset-XXXXXX", dir && *dir ? dir : "/tmp");
    fd = mkstemp(path);
    if (fd < 0 || !(f = fdopen(fd, "w"))) {
        errmsg(verb, "cannot create a temporary file: %s", strerror(errno));
        if (fd >= 0) close(fd), remove(path);
        path[0] = '\0';
        return EXIT_FILE;
    }
    bad = fputs(text, f) < 0;
    bad |= fclose(f) != 0;
    if (bad) {
        errmsg(verb, "cannot write a temporary file %s", path);
        remove(path);
        path[0] = '\0';
        return EXIT_FILE;
    }
    return 0;
}

/* The files a helper will read, checked first, so that a missing or broken
 * one is exit 3 with its reason as in every verb (the helpers have their own
 * codes): --params (parsed), --model (parsed and checked; exit 2 for a field
 * out of range), and gait-optimize's --start and --resume (readable). */
static int check_helper_file(const char *verb, const char *opt, const char *path)
{
    if (!strcmp(opt, "--params")) {
        double p[GAIT_NPARAM];
        gait_params_default(p);
        return load_params(verb, path, p);
    }
    if (!strcmp(opt, "--model")) {
        gait_spec sp;
        return load_model(verb, path, &sp);
    }
    if (!strcmp(opt, "--start") && !strncmp(path, TK_PRESET_FORM, sizeof TK_PRESET_FORM - 1)) {
        /* preset:NAME (toolkit.h) */
        char prefix[64];
        snprintf(prefix, sizeof prefix, "%s %s", prog, verb);
        return tk_preset_form(prefix, path) >= 0 ? 0 : EXIT_FILE;
    }
    if (strcmp(path, "-")) {
        FILE *f = fopen(path, "rb");
        if (!f) {
            fprintf(stderr, "%s %s: cannot read %s: %s\n", prog, verb, path, strerror(errno));
            return EXIT_FILE;
        }
        fclose(f);
    }
    return 0;
}

/* The argument list for a helper: the common options translated, the rest
 * passed on unchanged. to_optimize selects gait-optimize's spelling. For
 * gait-optimize, an h_max below gait_env_default's h_init (from --h-max or
 * --env h_max=) brings h_init down with it unless --env h_init= is given,
 * as in eval. Returns 0 or an exit code (message printed). */
static int translate(const char *verb, int argc, char **argv, int to_optimize, char **out,
                     char (*store)[128])
{
    int i, j, n = 1, ns = 0, st, h_init_given = 0, model_given = 0;
    double h_max = 0.0;
    for (i = 1; i + 1 < argc; i++)
        if (!strcmp(argv[i], "--model")) model_given = 1;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--push") ||
            (to_optimize && i + 1 < argc && !strcmp(a, "--env") && !strncmp(argv[i + 1], "push_", 5))) {
            fprintf(stderr, "%s %s: %s is not an option of %s: %s (gait eval, simulate, stability and "
                    "converge take it)\n", prog, verb, a[2] == 'p' ? "--push" : "--env push_...", verb,
                    to_optimize ? "a search scores runs without a push, and its checkpoint would not "
                                  "record one"
                                : "the report compares strides with unperturbed walking");
            return EXIT_USAGE;
        }
        if (i + 1 < argc &&
            (!strcmp(a, "--incline") || !strcmp(a, "--load") || !strcmp(a, "--speed") ||
             !strcmp(a, "--duration") || !strcmp(a, "--rtol") || !strcmp(a, "--atol") ||
             !strcmp(a, "--h-max") || !strcmp(a, "--max-evals") || !strcmp(a, "--env")) &&
            hex_refused(verb, a, argv[i + 1]))
            return EXIT_USAGE;
        if (i + 1 < argc && !strcmp(a, "--terrain")) { /* checked here, as a file is */
            gait_terrain t;
            char prefix[64];
            snprintf(prefix, sizeof prefix, "%s %s", prog, verb);
            if (!strcmp(argv[i + 1], "file:-")) {
                errmsg(verb, "%s", "--terrain file:- (standard input) is not passed on to the linked "
                       "program: give a file");
                return EXIT_USAGE;
            }
            if ((st = terrain_option(stderr, prefix, argv[i + 1], &t)) != 0) return st;
        }
        if (i + 1 < argc && !strcmp(a, "--model") && !strcmp(argv[i + 1], "-")) {
            errmsg(verb, "%s", "--model - (standard input) is not passed on to the linked "
                   "program: give a file");
            return EXIT_USAGE;
        }
        if (i + 1 < argc && (!strcmp(a, "--params") || !strcmp(a, "--model") ||
                             (to_optimize && (!strcmp(a, "--start") || !strcmp(a, "--resume")))) &&
            (st = check_helper_file(verb, a, argv[i + 1])) != 0)
            return st;
        if (i + 1 < argc && !strcmp(a, "--preset")) {
            gait_env env;
            double pv[GAIT_NPARAM];
            int k = gait_preset_index(argv[++i]);
            /* the preset's model goes on as --model preset:NAME (a search
             * records it in its checkpoint and reads it again on --resume);
             * with a --model of the user's too the layering would be unclear */
            if (k >= 0 && gait_preset_model(k) && model_given) {
                fprintf(stderr, "%s %s: preset %s has a model of its own: give it as a file "
                        "(gait model --show --preset %s > FILE, edit it if you like, --model "
                        "FILE)\n", prog, verb, argv[i], argv[i]);
                return EXIT_USAGE;
            }
            if (k < 0) {
                errmsg(verb, "no preset '%s' (gait presets lists them)", argv[i]);
                return EXIT_USAGE;
            }
            gait_preset(k, pv, &env);
            /* the preset by name, no temporary file: the linked program reads
               preset:NAME as the preset's vector and model (toolkit.h) */
            snprintf(store[ns], 128, "preset:%s", argv[i]);
            /* a later --preset replaces an earlier one whole: its model too */
            for (j = 1; j + 1 < n; j++)
                if (!strcmp(out[j], "--model") && !strncmp(out[j + 1], TK_PRESET_FORM,
                                                         sizeof TK_PRESET_FORM - 1)) {
                    memmove(&out[j], &out[j + 2], (size_t)(n - j - 2) * sizeof *out);
                    n -= 2;
                    j--;
                }
            if (to_optimize) out[n++] = "--from", out[n++] = "default", out[n++] = "--start";
            else out[n++] = "--params";
            out[n++] = store[ns];
            if (gait_preset_model(k)) out[n++] = "--model", out[n++] = store[ns];
            ns++;
            snprintf(store[ns], 128, "%.17g", env.incline * GX_DEG);
            out[n++] = "--incline", out[n++] = store[ns++];
            snprintf(store[ns], 128, "%.17g", env.load);
            out[n++] = "--load", out[n++] = store[ns++];
        } else if (to_optimize && i + 1 < argc && !strcmp(a, "--params")) {
            out[n++] = "--from", out[n++] = "default", out[n++] = "--start", out[n++] = argv[++i];
        } else if (to_optimize && i + 1 < argc &&
                   (!strcmp(a, "--rtol") || !strcmp(a, "--atol") || !strcmp(a, "--h-max") ||
                    !strcmp(a, "--integrator"))) {
            /* (--max-evals, the search's evaluation budget, and --max-calls,
             * each run's derivative calls, are gait-optimize's own names:
             * passed on unchanged; --max-evals was once turned into each
             * run's budget here, so that every candidate stopped early) */
            const char *key = a[2] == 'r' ? "rtol" : a[2] == 'a' ? "atol" : a[2] == 'h' ? "h_max"
                              : "integrator";
            if (a[2] == 'h') h_max = strtod(argv[i + 1], NULL);
            snprintf(store[ns], 128, "%s=%s", key, argv[++i]);
            out[n++] = "--env", out[n++] = store[ns++];
        } else {
            if (to_optimize && i + 1 < argc && !strcmp(a, "--env")) {
                if (!strncmp(argv[i + 1], "h_max=", 6)) h_max = strtod(argv[i + 1] + 6, NULL);
                if (!strncmp(argv[i + 1], "h_init=", 7)) h_init_given = 1;
            }
            out[n++] = argv[i];
        }
        if (ns > 60) {
            errmsg(verb, "%s", "too many options");
            return EXIT_USAGE;
        }
    }
    if (to_optimize && !h_init_given && h_max > 0.0) {
        gait_env d;
        gait_env_default(&d);
        if (h_max < d.h_init) {
            snprintf(store[ns], 128, "h_init=%.17g", h_max);
            out[n++] = "--env", out[n++] = store[ns++];
        }
    }
    out[n] = NULL;
    return 0;
}

static const char optimize_help[] =
"usage: gait optimize [options]   (the optimiser, gait-optimize, linked in)\n"
"  CMA-ES over the free design variables, minimising the objective, with one\n"
"  progress line per generation. The gait options are translated:\n"
"  --preset NAME      start from the preset, in its environment\n"
"                     (--from default --start FILE --incline DEG --load KG);\n"
"                     a deficit preset's model must be given as --model FILE\n"
"                     (gait model --show --preset NAME > FILE)\n"
"  --params FILE      start from the default gait with FILE over it\n"
"                     (--from default --start FILE)\n"
"  --rtol, --atol, --h-max, --integrator X   become --env rtol=X, ...\n"
"                     (--env integrator=X); an h_max below h_init (1e-4 s)\n"
"                     adds --env h_init=h_max, unless given\n"
"  budgets, each named for what it limits (passed on):\n"
"  --gens G           generations of each run of the search (default 1000;\n"
"                     with --restarts, of each restart)\n"
"  --max-evals N      evaluations of the search (candidate runs; 0: none)\n"
"  --max-time S       wall-clock seconds of this session of the search,\n"
"                     checked between generations (--resume continues it)\n"
"  --max-calls N      derivative calls of each candidate's run (0, the\n"
"                     default: 400000 per simulated second); one too small\n"
"                     to reach the duration is refused, and so is one that\n"
"                     stops the start vector before the duration\n"
"  --incline DEG, --load KG, --speed M/S, --duration S, --terrain T are\n"
"  passed on (a --terrain file is checked here, and its profile is stored in\n"
"  the checkpoint); so is\n"
"  every other option (--pop, --seed, --gens, --threads, --out, --checkpoint,\n"
"  --resume, --log, ...: gait-optimize --help lists them; --push and --env\n"
"  push_... are refused: a search scores runs without a push). Without --gens a\n"
"  search runs until a stop rule, up to 1000 generations (about an hour);\n"
"  --gens 3 is a quick look (about 10-20 s).\n"
"  The files named by --params, --preset, --model, --start and --resume are\n"
"  checked here first (exit 3 with the reason, as in gait eval).\n"
"  The optimiser is linked into gait and runs in a child process; a\n"
"  $GAIT_OPTIMIZE naming another build of it (gait-optimize-mpi) runs that\n"
"  instead, and one that cannot be run is exit 127.\n"
"  Outputs (--out, --checkpoint, --verify, --log) are checked by the optimiser\n"
"  before the search (docs/cli.md, \"Output files\").\n"
"exit: the optimiser's exit code (0 done, 2 bad option or environment, 3 an\n"
"      output not writable or its last write failed), 3 a file above\n"
"      unreadable or invalid, 5 out of memory, 127 $GAIT_OPTIMIZE cannot be run\n";

static const char report_help[] =
"usage: gait report [options]   (the gait-cycle report, gait-walk, linked in)\n"
"  Simulates one gait and compares its mean gait cycle with Bovi et al. 2011:\n"
"  spatio-temporal table, % within 1 SD, a CSV table and an SVG figure (what\n"
"  `make run` prints).\n"
"  --preset NAME      the preset in its environment (--params FILE\n"
"                     --incline DEG --load KG, and a deficit preset's\n"
"                     --model FILE)\n"
"  --params FILE, --model FILE, --incline DEG, --load KG, --duration S,\n"
"  --terrain T,\n"
"  --csv FILE, --svg FILE, --quiet and any other option are passed on to gait-walk\n"
"  (gait-walk --help lists what it accepts; --push is refused: the report\n"
"  compares unperturbed strides). The --params, --model and\n"
"  --preset files are checked here first (exit 3 with the reason, as in\n"
"  gait eval).\n"
"  The report is linked into gait and runs in a child process; a $GAIT_WALK\n"
"  naming another build of it runs that instead, and one that cannot be run\n"
"  is exit 127.\n"
"exit: the report's exit code, the same table as gait eval: 0 walked, 1 fell,\n"
"      2 bad option or environment, 3 file unreadable, invalid or not\n"
"      written, 4 stopped by a budget, 5 out of memory; 127 $GAIT_WALK cannot\n"
"      be run\n";

static int cmd_helper(int argc, char **argv, const char *argv0, int to_optimize)
{
    const char *verb = to_optimize ? "optimize" : "report";
    char store[64][128];
    char **args;
    int i, rc;
    for (i = 1; i < argc; i++)
        if (is_help(argv[i])) {
            printf("%s", to_optimize ? optimize_help : report_help);
            return 0;
        }
    args = calloc((size_t)argc * 4 + 8, sizeof *args);
    if (!args) {
        errmsg(verb, "%s", "out of memory");
        return EXIT_NOMEM;
    }
    if ((rc = translate(verb, argc, argv, to_optimize, args, store)) != 0) {
        free(args);
        return rc;
    }
    rc = to_optimize ? run_helper(argv0, "GAIT_OPTIMIZE", "gait-optimize", "optimize", "gait optimize", args)
                     : run_helper(argv0, "GAIT_WALK", "gait-walk", "walk", "gait report", args);
    free(args);
    return rc;
}

/* ================================================================ version */

static int cmd_version(void)
{
    printf("gait %s (library %s, header %s)\n", GAIT_VERSION_STRING, gait_version(), GAIT_VERSION_STRING);
    printf("sizeof gait_env %lu, gait_result %lu, gait_frame %lu, gait_sim %lu, gait_model %lu\n",
           (unsigned long)sizeof(gait_env), (unsigned long)sizeof(gait_result),
           (unsigned long)sizeof(gait_frame), (unsigned long)sizeof(gait_sim),
           (unsigned long)sizeof(gait_model));
    return gait_version_number() == GAIT_VERSION_NUMBER ? 0 : 1;
}

/* ============================================= compare, sweep (issue 34) */

#include "gait_study.h"

/* =================================================================== main */

static const char main_help[] =
"usage: gait VERB [options]    (gait VERB --help for each)\n"
"  eval        objective, its terms and the gait summary of a gait\n"
"  simulate    trajectory: CSV, OpenSim .mot and .sto, animated SVG\n"
"  presets     list, show or evaluate the shipped gaits\n"
"  stability   how long a gait walks, its Floquet multiplier, push recovery\n"
"  robustness  the largest step, rough ground, strength change and push it walks\n"
"  converge    how R and the events move with the tolerance and integrator\n"
"  compare     the measures of gaits side by side, ensembles with their spread\n"
"  sweep       a gait over a range of one model or environment field\n"
"  model       the model's constants as data: show, check (docs/spec.md)\n"
"  optimize    CMA-ES optimisation (gait-optimize, linked in)\n"
"  report      gait-cycle comparison with experimental data (gait-walk, linked in)\n"
"  version     library version and struct sizes\n"
"Units on the command line: degrees (incline), kg (load), m/s, s.\n"
"Exit codes (every verb; docs/cli.md, man gait):\n"
"  0    ok / walked the whole duration\n"
"  1    the walker fell (COM below 0.7 m, a joint range stop, or the\n"
"       integrator gave up)\n"
"  2    bad command line: unknown option, missing or non-numeric value,\n"
"       unknown preset, environment out of range (the field is named)\n"
"  3    a file could not be read, parsed or written\n"
"  4    a budget (--max-calls, max_steps, h_min) stopped the run: not a fall\n"
"  5    out of memory\n"
"  6    stability: walks the cap under all three settings, but a converged\n"
"       multiplier below 0.95 (or push recovery) is not shown\n"
"  127  optimize / report / sweep --reoptimise: the program named by\n"
"       $GAIT_OPTIMIZE or $GAIT_WALK cannot be run\n"
"compare and sweep: 1 if a gait or point fell, 4 if a budget stopped one and\n"
"  none fell (the table is printed either way); docs/fair_study.md is how to\n"
"  run a fair study with them.\n";

int main(int argc, char **argv)
{
    static char help_opt[] = "--help";
    const char *verb = argc > 1 ? argv[1] : NULL;
    char *h[4];
    if (!verb || is_help(verb) || !strcmp(verb, "help")) {
        if (verb && !strcmp(verb, "help") && argc > 2) {
            h[0] = argv[0];
            h[1] = argv[2];
            h[2] = help_opt;
            h[3] = NULL;
            argv = h;
            argc = 3;
            verb = argv[1];
        } else {
            fputs(main_help, verb ? stdout : stderr);
            return verb ? 0 : EXIT_USAGE;
        }
    }
    if (!strcmp(verb, "--version")) return cmd_version();
    if (!strcmp(verb, "eval")) return cmd_eval(argc - 1, argv + 1);
    if (!strcmp(verb, "simulate")) return cmd_simulate(argc - 1, argv + 1);
    if (!strcmp(verb, "presets")) return cmd_presets(argc - 1, argv + 1);
    if (!strcmp(verb, "stability")) return cmd_stability(argc - 1, argv + 1);
    if (!strcmp(verb, "robustness")) return cmd_robustness(argc - 1, argv + 1);
    if (!strcmp(verb, "converge")) return cmd_converge(argc - 1, argv + 1);
    if (!strcmp(verb, "model")) return cmd_model(argc - 1, argv + 1);
    if (!strcmp(verb, "compare")) return cmd_compare(argc - 1, argv + 1);
    if (!strcmp(verb, "sweep")) return cmd_sweep(argc - 1, argv + 1, argv[0]);
    if (!strcmp(verb, "optimize")) return cmd_helper(argc - 1, argv + 1, argv[0], 1);
    if (!strcmp(verb, "report")) return cmd_helper(argc - 1, argv + 1, argv[0], 0);
    if (!strcmp(verb, "version")) return cmd_version();
    fprintf(stderr, "gait: unknown verb '%s'\n%s", verb, main_help);
    return EXIT_USAGE;
}
