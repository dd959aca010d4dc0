/*
 * spec.c - the model as data (gait_spec, gait.h): model.md's constants, their
 * ranges, and their text form ("name value" lines, as the parameter files).
 *
 * The field table (spec_fields.def) lists every field once, in declaration
 * order: the checker, the parser and the formatter all walk it, so a new
 * field is one more row. No allocation, no globals.
 */
#include <limits.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include "gait_internal.h"

enum { SF_D, SF_A, SF_I, SF_S, SF_O };

static const struct spec_field {
    const char *name;
    size_t offset;
    int kind;
    double lo, hi;
    int lo_open;
    const char *range;
} spec_fields[] = {
#define F(name, member, kind, lo, hi, lo_open, range) \
    {name, offsetof(gait_spec, member), kind, lo, hi, lo_open, range},
#include "spec_fields.def"
#undef F
};
#define NSPEC_FIELD ((int)(sizeof spec_fields / sizeof spec_fields[0]))

/* ------------------------------------------------------------- default */

/* model.md's model (sections 2-11), in gait_spec's declaration order. */
#define LEV(j, var, r0, pmax, pref, rho, s, sign) {j, var, r0, pmax, pref, rho, s, sign}
#define NOLEV {-1, 0, 0.05, 0, 0, 1, 1, 1}
static const gait_spec default_spec = {
    /* bodies: trunk, thigh_r, shank_r, foot_r, thigh_l, shank_l, foot_l */
    {53.5, 8.5, 3.5, 1.25, 8.5, 3.5, 1.25},
    {3.0, 0.15, 0.05, 0.005, 0.15, 0.05, 0.005},
    {{0.0, 0.35}, {0.0, -0.20}, {0.0, -0.20}, {0.02, -0.01}, {0.0, -0.20}, {0.0, -0.20},
     {0.02, -0.01}},
    {{0.0, 0.0}, {0.0, 0.0}, {0.0, -0.50}, {0.0, -0.50}, {0.0, 0.0}, {0.0, -0.50}, {0.0, -0.50}},
    {0.0, 0.80},                 /* head */
    {-0.034, -0.06}, {0.136, -0.06}, /* heel, ball (model.md version 2; version 1: docs/models/v1.txt) */
    0.03,                        /* sphere radius */
    9.81,                        /* gravity */
    {-0.10, 0.35}, 0.15,         /* backpack position, inertia per kg */
    /* contact: the paper's stiffness, dissipation, friction */
    9.4281e5, 2.0, 0.8, 0.8, 0.5, 0.1,
    /* joint limits (interior angles) and their 2 N m/deg, 0.2 N m s/deg */
    {-1, -1, 70}, {230, 175, 130}, {360.0 / GAIT_PI, 360.0 / GAIT_PI, 360.0 / GAIT_PI},
    {36.0 / GAIT_PI, 36.0 / GAIT_PI, 36.0 / GAIT_PI},
    /* range stops */
    30.0, 170.0, 185.0, 260.0,
    /* MTUs: F_max, l_opt, v_max, l_slack, slow fraction, delay, levers */
    {
        /* ILPSO */ {2000, 0.11, 12, 0.10, 0.50, 0.005, {LEV(0, 0, 0.10, 0, 180, 0.5, 1, -1), NOLEV}},
        /* GMAX */ {1500, 0.11, 12, 0.13, 0.50, 0.005, {LEV(0, 0, 0.10, 0, 150, 0.5, -1, 1), NOLEV}},
        /* HAMS */ {3000, 0.10, 12, 0.31, 0.44, 0.005,
                    {LEV(0, 0, 0.08, 0, 155, 0.7, -1, 1), LEV(1, 1, 0.05, 180, 180, 0.7, 1, -1)}},
        /* RF */ {1200, 0.08, 12, 0.35, 0.45, 0.005,
                  {LEV(0, 0, 0.08, 0, 170, 0.3, 1, -1), LEV(1, 1, 0.06, 165, 125, 0.5, -1, 1)}},
        /* VAS */ {6000, 0.08, 12, 0.23, 0.50, 0.010, {LEV(1, 1, 0.06, 165, 125, 0.7, -1, 1), NOLEV}},
        /* GAS */ {1500, 0.05, 12, 0.40, 0.54, 0.020,
                   {LEV(2, 1, 0.05, 110, 80, 0.7, -1, 1), LEV(1, 1, 0.05, 140, 165, 0.7, 1, -1)}},
        /* SOL */ {4000, 0.04, 6, 0.26, 0.81, 0.020, {LEV(2, 1, 0.05, 110, 80, 0.5, -1, 1), NOLEV}},
        /* TA */ {800, 0.06, 12, 0.24, 0.70, 0.020, {LEV(2, 1, 0.04, 80, 110, 0.7, 1, -1), NOLEV}},
    },
    0.01,          /* activation time constant */
    0.010, 0.005,  /* knee and trunk (lean, hip, COM velocity) delays */
    /* metabolics: density, specific tension, activation, maintenance, shortening */
    1059.7, 0.25e6, 40.0, 133.0, 74.0, 111.0, 0.25,
    /* objective weights, dead bands, fall height, toe-off debounce */
    500000.0, 50.0, 25.0, 0.005, 0.05, 0.2, 0.7, 0.010,
    /* no devices: the fixed-time exo and the AFO off, */
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    /* the phase profile off (its timing a mid-range one, the first stride
     * the shipped gait's 0.900 s), the myoelectric one off (its cap 1 N m/kg,
     * its delay 10 ms), the clutch-spring off */
    0.0, 50.0, 25.0, 10.0, 0.9, 0.0, 1.0, 0.01, 0.0,
};

const gait_spec *gaitS_default(void) { return &default_spec; }

void gait_spec_default(gait_spec *sp)
{
    if (sp) memcpy(sp, &default_spec, sizeof *sp);
}

/* ------------------------------------------------------ lever geometry */

/* Angles (deg) whose sine and cosine come from this table rather than from
 * gaitF_sincos: model.md's lever angles, with the values the library has
 * always used for them (so that the default model keeps its bits). The
 * table serves both uses of gaitS_lever_trig: phi_max, whose sine and
 * cosine are both used, and phi_ref - phi_max, whose sine alone is. Every
 * row therefore holds the sine and the cosine of its angle, each within
 * 3e-16 of the exact value (tests/test_spec.c checks every row in both
 * uses). The cosines of -40, -30, 25 and 30 were once 0 (the default model
 * reads only their sines), which gave a lever with phi_max at exactly one of
 * those angles a moment arm of 0. */
static const struct exact_angle {
    double deg, s, c;
} exact_angles[] = {
    {180, 1.2246467991473532e-16, -1.0},
    {165, 0.25881904510252102, -0.9659258262890682},
    {110, 0.93969262078590843, -0.34202014332566871},
    {140, 0.64278760968653947, -0.7660444431189779},
    {80, 0.98480775301220802, 0.17364817766693041},
    {0, 0.0, 1.0},
    {-40, -0.64278760968653903, 0.76604444311897801},
    {-30, -0.5, 0.8660254037844386},
    {25, 0.42261826174069939, 0.90630778703664994},
    {30, 0.5, 0.8660254037844386},
};
#define NEXACT_ANGLE ((int)(sizeof exact_angles / sizeof exact_angles[0]))

int gaitS_exact_angle(int i, double *deg)
{
    if (i < 0 || i >= NEXACT_ANGLE) return 0;
    if (deg) *deg = exact_angles[i].deg;
    return 1;
}

/* sin and cos of an angle in degrees: the table's values for its angles,
 * else gaitF_sincos of the angle in radians. */
static void deg_sincos(double deg, double *s, double *c)
{
    int i;
    for (i = 0; i < NEXACT_ANGLE; i++)
        if (deg == exact_angles[i].deg) {
            *s = exact_angles[i].s;
            *c = exact_angles[i].c;
            return;
        }
    gaitF_sincos(deg * GAIT_DEG, s, c);
}

void gaitS_lever_trig(const gait_spec *sp, double trig[8][2][3])
{
    int i, k;
    for (i = 0; i < 8; i++)
        for (k = 0; k < 2; k++) {
            const gait_lever *lv = &sp->mtu[i].lever[k];
            double s, c, so, co;
            deg_sincos(lv->phi_max, &s, &c);
            deg_sincos(lv->phi_ref - lv->phi_max, &so, &co);
            trig[i][k][0] = c;
            trig[i][k][1] = s;
            trig[i][k][2] = so;
        }
}

/* --------------------------------------------------------------- checks */

/* The phase profile's onset and offset inside the stride (the fields' own
 * ranges are spec_fields.def's; the device kinds: device.c). */
static const char *phase_invalid(const gait_spec *sp, const char **range)
{
    if (!(sp->exo_phase_peak_time - sp->exo_phase_rise >= 0.0)) {
        if (range) *range = "(0, exo_phase_peak_time] % of the stride (the onset, peak time - rise, >= 0)";
        return "exo_phase_rise";
    }
    if (!(sp->exo_phase_peak_time + sp->exo_phase_fall <= 100.0)) {
        if (range) *range = "(0, 100 - exo_phase_peak_time] % of the stride (the offset, peak time + fall, <= 100)";
        return "exo_phase_fall";
    }
    return NULL;
}

static int field_ok(const gait_spec *sp, const struct spec_field *f)
{
    GAIT_STRICT_FP
    const char *base = (const char *)sp + f->offset;
    double v;
    if (f->kind == SF_I) {
        int n;
        memcpy(&n, base, sizeof n);
        return (double)n >= f->lo && (double)n <= f->hi;
    }
    memcpy(&v, base, sizeof v);
    if (!gaitF_isfinite(v)) return 0;
    if (f->kind == SF_S) return v == 1.0 || v == -1.0;
    if (f->kind == SF_A && v == -1.0) return 1;
    if (f->lo_open ? !(v > f->lo) : !(v >= f->lo)) return 0;
    return f->kind == SF_O ? v < f->hi : v <= f->hi;
}

const char *gait_spec_invalid(const gait_spec *sp, const char **range)
{
    int i;
    if (range) *range = NULL;
    if (!sp) {
        if (range) *range = "a gait_spec (not NULL)";
        return "spec";
    }
    for (i = 0; i < NSPEC_FIELD; i++) {
        if (field_ok(sp, &spec_fields[i])) continue;
        if (range) *range = spec_fields[i].range;
        return spec_fields[i].name;
    }
    /* the exo profile's times in order */
    if (!(sp->exo_onset <= sp->exo_peak_time)) {
        if (range) *range = "[0, 3] s, <= exo_peak_time";
        return "exo_onset";
    }
    if (!(sp->exo_peak_time <= sp->exo_offset)) {
        if (range) *range = "[exo_peak_time, 3] s";
        return "exo_offset";
    }
    return phase_invalid(sp, range);
}

int gait_spec_check(const gait_spec *sp)
{
    return gait_spec_invalid(sp, NULL) ? GAIT_EINVAL : GAIT_OK;
}

/* ----------------------------------------------------------- text form */

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* One line [s, e): 1 = a field set, 0 = blank or comment, -1 = error (*why). */
static int spec_line(const char *s, const char *e, gait_spec *sp, const char **why)
{
    const char *t, *v0;
    double v;
    int i;
    while (s < e && is_blank(*s)) s++;
    if (s == e || *s == '#') return 0;
    for (t = s; t < e && !is_blank(*t) && *t != '#'; t++) {}
    for (i = 0; i < NSPEC_FIELD; i++)
        if (strlen(spec_fields[i].name) == (size_t)(t - s) &&
            memcmp(spec_fields[i].name, s, (size_t)(t - s)) == 0)
            break;
    if (i == NSPEC_FIELD) {
        *why = "unknown model field";
        return -1;
    }
    for (s = t; s < e && is_blank(*s); s++) {}
    for (t = s; t < e && !is_blank(*t) && *t != '#'; t++) {}
    v0 = s;
    if (t == s) {
        *why = "no value";
        return -1;
    }
    if (!gaitN_number(v0, t, &v, why)) return -1; /* why: as for a parameter file */
    for (s = t; s < e && is_blank(*s); s++) {}
    if (s != e && *s != '#') {
        *why = "trailing text after the value";
        return -1;
    }
    if (spec_fields[i].kind == SF_I) {
        int n;
        /* the range first: converting a double outside int's range is
         * undefined behaviour (gaitN_number has refused NaN and Inf).
         * INT_MIN is minus a power of two, so both bounds are exact
         * doubles whatever the width of int. */
        if (!(v >= (double)INT_MIN && v < -(double)INT_MIN)) {
            *why = "out of range (an integer field)";
            return -1;
        }
        n = (int)v;
        if ((double)n != v) {
            *why = "not an integer";
            return -1;
        }
        memcpy((char *)sp + spec_fields[i].offset, &n, sizeof n);
    } else {
        memcpy((char *)sp + spec_fields[i].offset, &v, sizeof v);
    }
    return 1;
}

int gait_spec_parse(const char *text, size_t len, gait_spec *sp, int *line, const char **why)
{
    gait_spec tmp;
    const char *s, *end, *reason = NULL;
    size_t ln = 0;
    if (line) *line = 0;
    if (why) *why = NULL;
    if (!sp || (!text && len)) return GAIT_EINVAL;
    if (len == 0) return GAIT_OK;
    tmp = *sp;
    s = text;
    end = text + len;
    while (s < end) {
        const char *e = memchr(s, '\n', (size_t)(end - s));
        int r;
        if (!e) e = end;
        ln++;
        if (memchr(s, '\0', (size_t)(e - s))) {
            reason = "a NUL byte (not a text file)";
            r = -1;
        } else {
            r = spec_line(s, e, &tmp, &reason);
        }
        if (r < 0) {
            if (line) *line = ln < (size_t)INT_MAX ? (int)ln : INT_MAX;
            if (why) *why = reason;
            return GAIT_EPARSE;
        }
        if (e == end) break;
        s = e + 1;
    }
    *sp = tmp;
    return GAIT_OK;
}

size_t gait_spec_format(const gait_spec *sp, char *buf, size_t cap)
{
    size_t total = 0;
    int i;
    char line[128];
    if (buf && cap) buf[0] = '\0';
    if (!sp) return 0;
    for (i = 0; i < NSPEC_FIELD; i++) {
        const struct spec_field *f = &spec_fields[i];
        const char *base = (const char *)sp + f->offset;
        int n;
        if (f->kind == SF_I) {
            int k;
            memcpy(&k, base, sizeof k);
            n = snprintf(line, sizeof line, "%s %d\n", f->name, k);
        } else {
            double v;
            memcpy(&v, base, sizeof v);
            n = snprintf(line, sizeof line, "%s %.17g\n", f->name, v);
        }
        if (n < 0 || (size_t)n >= sizeof line) return total;
        n = (int)gaitN_point(line, (size_t)n);
        if (buf && total + (size_t)n < cap) memcpy(buf + total, line, (size_t)n + 1);
        else if (buf && cap) buf[total < cap ? total : cap - 1] = '\0';
        total += (size_t)n;
    }
    return total;
}
