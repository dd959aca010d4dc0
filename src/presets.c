/* presets.c - the shipped gaits: named design vectors with their environments.
 *
 * "level" is the shipped default (gait_params_default) at gait_env_default().
 * The experiment conditions of Dorn et al. (2015), loads on the level and
 * unloaded inclines, are optimised from it and from earlier gaits (docs/results.md);
 * each table is generated from an optimiser output file. */

#include <string.h>

#include "gait_internal.h"

/* incline15 and incline20 under model version 2: the model's predictions, not
 * the paper's condition (their speeds are below the paper's 1.45-1.55 m/s;
 * docs/results.md). The description gives the speed over the analysed strides
 * (the paper's window, gait report); the range is what the preset test
 * checks, around the whole run's speed under gait_env_default (1.432 and
 * 1.098 m/s). */
#define INCLINE15_DESCRIPTION \
    "15 deg uphill, unloaded: the model's prediction, 1.37 m/s over the analysed strides (below the paper's 1.45)"
#define INCLINE15_SPEED_LO 1.40
#define INCLINE15_SPEED_HI 1.46
#define INCLINE20_DESCRIPTION \
    "20 deg uphill, unloaded: the model's prediction, 1.02 m/s over the analysed strides (below the paper's 1.45)"
#define INCLINE20_SPEED_LO 1.07
#define INCLINE20_SPEED_HI 1.13

/* Two level gaits beside the default (issues 30 and 32), each under model
 * version 2 with model.md's model: level_robust, searched for the mean R over
 * the plane and seven disturbed scenarios (below the band: the model's
 * prediction; range around the whole run's 1.429 m/s), and level_tracked, the
 * paper's objective from a start that tracked Bovi 2011's angles (so its
 * Bovi figures are not a prediction). */
#define LEVEL_ROBUST_DESCRIPTION \
    "level ground, unloaded, searched robust to steps, rough ground, pushes and strength (issue 32): " \
    "the model's prediction, 1.43 m/s over the analysed strides (below the paper's 1.45), R 3.086 " \
    "(the default's 2.791)"
#define LEVEL_ROBUST_SPEED_LO 1.40
#define LEVEL_ROBUST_SPEED_HI 1.46
#define LEVEL_TRACKED_DESCRIPTION \
    "level ground, unloaded, the paper's objective from a start tracking Bovi 2011's angles (issue 30; " \
    "its fit to Bovi is not a prediction): R 3.413 (the default's 2.791)"

typedef struct {
    const char *name;
    const char *description;
    double incline_deg; /* uphill + */
    double load;        /* kg */
    const double *params;
    double speed_lo, speed_hi; /* m/s, the speed it ships for (gait_preset_speed) */
    const char *model;         /* "name value" lines over gait_spec_default, NULL: model.md's */
} preset;

static const double level_params[GAIT_NPARAM] = {
#include "default_params.def"
};

static const double load8_params[GAIT_NPARAM] = {
#include "preset_load8.def"
};
static const double load16_params[GAIT_NPARAM] = {
#include "preset_load16.def"
};
static const double load24_params[GAIT_NPARAM] = {
#include "preset_load24.def"
};
static const double load32_params[GAIT_NPARAM] = {
#include "preset_load32.def"
};
static const double incline5_params[GAIT_NPARAM] = {
#include "preset_incline5.def"
};
static const double incline10_params[GAIT_NPARAM] = {
#include "preset_incline10.def"
};
static const double incline15_params[GAIT_NPARAM] = {
#include "preset_incline15.def"
};
static const double incline20_params[GAIT_NPARAM] = {
#include "preset_incline20.def"
};

/* The plantarflexor deficits (docs/deficits.md): each a gait re-optimised
 * with a model of its own, given as model-file text over model.md's (the
 * same lines as docs/models/NAME.txt; tests/test_cli.sh compares them). */
static const double weak40_params[GAIT_NPARAM] = {
#include "preset_weak40.def"
};
static const double weak60_params[GAIT_NPARAM] = {
#include "preset_weak60.def"
};
static const double weak80_params[GAIT_NPARAM] = {
#include "preset_weak80.def"
};
static const double contract20_params[GAIT_NPARAM] = {
#include "preset_contract20.def"
};
static const double contract40_params[GAIT_NPARAM] = {
#include "preset_contract40.def"
};
static const double contract60_params[GAIT_NPARAM] = {
#include "preset_contract60.def"
};
static const double level_robust_params[GAIT_NPARAM] = {
#include "preset_level_robust.def"
};
static const double level_tracked_params[GAIT_NPARAM] = {
#include "preset_level_tracked.def"
};
/* The deficit presets' models: the deficit over model.md's (version 2;
 * docs/models/weak40.txt ...). */
#define WEAK(sol, gas) "mtu.SOL.fmax " sol "\nmtu.GAS.fmax " gas "\n"
#define CONTRACT(sol, gas) "mtu.SOL.lopt " sol "\nmtu.GAS.lopt " gas "\n"

/* Chain order (docs/experiments.md): level -> load8 -> load16 -> load24 ->
 * load32 under model version 2; the inclines under version 2 each from
 * version 1's gait of that incline (version 1's chain level -> incline5 ->
 * 7.5 -> 8.75 -> 10 -> 12.5 -> ... -> 20 deg; docs/runs/ensemble/README.md);
 * the deficits under version 2 each from version 1's gait of that deficit
 * (docs/deficits.md); the loads are 10, 20, 30, 40 % of the 80 kg body. */
static const preset presets[] = {
    {"level", "level ground, unloaded (the shipped default)", 0.0, 0.0, level_params, 1.45, 1.55, NULL},
    {"load8", "level ground, 8 kg backpack (10 % of body mass)", 0.0, 8.0, load8_params, 1.45, 1.55,
     NULL},
    {"load16", "level ground, 16 kg backpack (20 % of body mass)", 0.0, 16.0, load16_params, 1.45, 1.55,
     NULL},
    {"load24", "level ground, 24 kg backpack (30 % of body mass)", 0.0, 24.0, load24_params, 1.45, 1.55,
     NULL},
    {"load32", "level ground, 32 kg backpack (40 % of body mass)", 0.0, 32.0, load32_params, 1.45, 1.55,
     NULL},
    {"incline5", "5 deg uphill, unloaded", 5.0, 0.0, incline5_params, 1.45, 1.55, NULL},
    {"incline10", "10 deg uphill, unloaded", 10.0, 0.0, incline10_params, 1.45, 1.55, NULL},
    /* below the paper's band (issue 29): the fastest 15 deg climb found under version 2 */
    {"incline15", INCLINE15_DESCRIPTION, 15.0, 0.0, incline15_params, INCLINE15_SPEED_LO, INCLINE15_SPEED_HI,
     NULL},
    /* below the paper's band: the fastest climb the model sustains (issue 21) */
    {"incline20", INCLINE20_DESCRIPTION, 20.0, 0.0, incline20_params, INCLINE20_SPEED_LO, INCLINE20_SPEED_HI,
     NULL},
    /* plantarflexor deficits, each from version 1's gait of the deficit (docs/deficits.md) */
    {"weak40", "level, SOL and GAS F_max -40 % (plantarflexor weakness)", 0.0, 0.0, weak40_params,
     1.45, 1.55, WEAK("2400", "900")},
    {"weak60", "level, SOL and GAS F_max -60 % (plantarflexor weakness)", 0.0, 0.0, weak60_params,
     1.45, 1.55, WEAK("1600", "600")},
    {"weak80", "level, SOL and GAS F_max -80 % (plantarflexor weakness)", 0.0, 0.0, weak80_params,
     1.45, 1.55, WEAK("800", "300")},
    {"contract20", "level, SOL and GAS l_opt -20 % (plantarflexor contracture)", 0.0, 0.0,
     contract20_params, 1.45, 1.55, CONTRACT("0.032", "0.04")},
    {"contract40", "level, SOL and GAS l_opt -40 % (plantarflexor contracture)", 0.0, 0.0,
     contract40_params, 1.45, 1.55, CONTRACT("0.024", "0.03")},
    {"contract60", "level, SOL and GAS l_opt -60 % (plantarflexor contracture)", 0.0, 0.0,
     contract60_params, 1.45, 1.55, CONTRACT("0.016", "0.02")},
    /* level gaits of other searches (issues 30, 32), after the chains' */
    {"level_robust", LEVEL_ROBUST_DESCRIPTION, 0.0, 0.0, level_robust_params, LEVEL_ROBUST_SPEED_LO,
     LEVEL_ROBUST_SPEED_HI, NULL},
    {"level_tracked", LEVEL_TRACKED_DESCRIPTION, 0.0, 0.0, level_tracked_params, 1.45, 1.55, NULL},
};

#define NPRESET ((int)(sizeof presets / sizeof presets[0]))

int gait_preset_count(void) { return NPRESET; }

const char *gait_preset_name(int i)
{
    return i >= 0 && i < NPRESET ? presets[i].name : NULL;
}

const char *gait_preset_description(int i)
{
    return i >= 0 && i < NPRESET ? presets[i].description : NULL;
}

int gait_preset_index(const char *name)
{
    int i;
    if (!name) return -1;
    for (i = 0; i < NPRESET; i++)
        if (strcmp(name, presets[i].name) == 0) return i;
    return -1;
}

int gait_preset_speed(int i, double *lo, double *hi)
{
    if (i < 0 || i >= NPRESET) return GAIT_EINVAL;
    if (lo) *lo = presets[i].speed_lo;
    if (hi) *hi = presets[i].speed_hi;
    return GAIT_OK;
}

const char *gait_preset_model(int i)
{
    return i >= 0 && i < NPRESET ? presets[i].model : NULL;
}

int gait_preset_spec(int i, gait_spec *spec)
{
    gait_spec s;
    const char *m;
    if (i < 0 || i >= NPRESET || !spec) return GAIT_EINVAL;
    gait_spec_default(&s);
    m = presets[i].model;
    /* the texts are part of the library and checked by tests/test_presets.c */
    if (m && gait_spec_parse(m, strlen(m), &s, NULL, NULL) != GAIT_OK) return GAIT_EINVAL;
    *spec = s;
    return GAIT_OK;
}

int gait_preset(int i, double *params, gait_env *env)
{
    if (i < 0 || i >= NPRESET) return GAIT_EINVAL;
    if (params) memcpy(params, presets[i].params, sizeof(double) * GAIT_NPARAM);
    if (env) {
        gait_env_default(env);
        env->incline = presets[i].incline_deg * (GAIT_PI / 180.0);
        env->load = presets[i].load;
    }
    return GAIT_OK;
}
