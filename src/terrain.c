/*
 * terrain.c - ground that is not a plane (docs/terrain.md): the height
 * profile h(u) of a gait_terrain on the incline's line, the nearest point of
 * that profile to a sphere centre (the signed distance to the polyline and
 * the normal there, which contact.c turns into the contact law of model.md
 * section 5), and the terrain's forms: a step, seeded rough ground and
 * "x h" text, each checked with a named reason.
 *
 * Frame: u along the incline's tangent, w along its normal (m), origin at
 * the world origin; the surface is w = h(u), linear between the vertices,
 * flat beyond the first and the last. Rough ground keeps no table: vertex k
 * has a height from a counter-based hash of (seed, k) (splitmix64's
 * finaliser; Steele, Lea & Flood 2014, OOPSLA), so any distance walked is
 * covered and the same seed gives the same ground on every host.
 * Reads a gait_terrain; writes only its outputs.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "gait_internal.h"

/* Ranges (gait.h); double objects, not literals, for x87 hosts (env.c). */
static const double x_lim = 1e6, h_lim = 10.0, amp_lim = 1.0, cell_lo = 0.01, cell_hi = 1000.0;
static const double step_x_hi = 1e6 - GAIT_TERRAIN_STEP_WIDTH;
static const unsigned long seed_max = 4294967295UL;
/* Pieces looked at on either side of the one under a point: a bound on the
 * work of one distance, reached only deep inside the ground (more than
 * SCAN_MAX cells below the surface). */
#define SCAN_MAX 512

/* ------------------------------------------------------------ vertices */

static uint64_t mix64(uint64_t z)
{
    z += UINT64_C(0x9e3779b97f4a7c15);
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

/* Height of rough vertex k: uniform in [-A, A) (53 random bits), 0 at the
 * first vertex and from the last on. */
static double rough_h(const gait_terrain *t, long k)
{
    uint64_t z;
    if (k <= 0 || k >= GAIT_TERRAIN_ROUGH_CELLS) return 0.0;
    z = mix64(mix64((uint64_t)(t->seed & seed_max)) ^ (uint64_t)k);
    return t->amplitude * ((double)(z >> 11) * (1.0 / 4503599627370496.0) - 1.0);
}

/* The last vertex's index. */
static long last_vertex(const gait_terrain *t)
{
    return t->kind == GAIT_TERRAIN_POINTS ? t->count - 1 : GAIT_TERRAIN_ROUGH_CELLS;
}

static double vertex_u(const gait_terrain *t, long k)
{
    return t->kind == GAIT_TERRAIN_POINTS ? t->x[k] : t->start + (double)k * t->cell;
}

static double vertex_h(const gait_terrain *t, long k)
{
    return t->kind == GAIT_TERRAIN_POINTS ? t->h[k] : rough_h(t, k);
}

/* The piece under u: the largest vertex index k with u_k <= u, -1 before the
 * first vertex (pieces -1 and E = last_vertex are the flat half-lines).
 * u finite. */
static long piece_of(const gait_terrain *t, double u, long E)
{
    long k;
    if (t->kind == GAIT_TERRAIN_POINTS) {
        long lo = 0, hi = E;
        if (u < t->x[0]) return -1;
        while (lo < hi) { /* x[lo] <= u; find the last such */
            long mid = lo + (hi - lo + 1) / 2;
            if (t->x[mid] <= u) lo = mid;
            else hi = mid - 1;
        }
        return lo;
    } else {
        double s = (u - t->start) / t->cell;
        if (!(s >= -1.0)) return -1;
        k = s >= (double)E ? E : (long)floor(s);
        /* the vertices are start + k L as rounded: put u between two */
        while (k >= 0 && u < vertex_u(t, k)) k--;
        while (k < E && u >= vertex_u(t, k + 1)) k++;
        return k;
    }
}

/* Height and slope of piece j at u. */
static double piece_height(const gait_terrain *t, long j, long E, double u, double *slope)
{
    double ua, ub, ha, hb;
    *slope = 0.0;
    if (j < 0) return vertex_h(t, 0);
    if (j >= E) return vertex_h(t, E);
    ua = vertex_u(t, j), ub = vertex_u(t, j + 1);
    ha = vertex_h(t, j), hb = vertex_h(t, j + 1);
    *slope = (hb - ha) / (ub - ua);
    return ha + (hb - ha) * ((u - ua) / (ub - ua));
}

/* ---------------------------------------------------- nearest point */

/* Distance from p = (u, w) to piece j and, in nrm, the unit normal that
 * applies there: the piece's upward normal where the nearest point is
 * inside it (*kind 1, or 2 for a flat piece: nrm exactly (0, 1)), or the
 * direction from the nearest vertex to p (*kind 0). */
static double piece_dist(const gait_terrain *t, long j, long E, double u, double w, double nrm[2],
                         int *kind)
{
    double ua, ha, du, dh, pu, pw, lam, len, dist;
    if (j < 0 || j >= E) { /* a half-line: flat at the end vertex's height */
        long v = j < 0 ? 0 : E;
        ua = vertex_u(t, v), ha = vertex_h(t, v);
        if (j < 0 ? u <= ua : u >= ua) {
            nrm[0] = 0.0, nrm[1] = 1.0;
            *kind = 2;
            return fabs(w - ha);
        }
        du = dh = 0.0;
    } else {
        ua = vertex_u(t, j), ha = vertex_h(t, j);
        du = vertex_u(t, j + 1) - ua;
        dh = vertex_h(t, j + 1) - ha;
        pu = u - ua, pw = w - ha;
        lam = pu * du + pw * dh;
        if (lam >= du * du + dh * dh) { /* past the far end: its vertex */
            ua += du, ha += dh;
        } else if (lam > 0.0) {
            if (dh == 0.0) {
                nrm[0] = 0.0, nrm[1] = 1.0;
                *kind = 2;
                return fabs(pw);
            }
            len = sqrt(du * du + dh * dh);
            nrm[0] = -dh / len, nrm[1] = du / len;
            *kind = 1;
            return fabs(du * pw - dh * pu) / len;
        }
    }
    /* a vertex (ua, ha) */
    pu = u - ua, pw = w - ha;
    dist = sqrt(pu * pu + pw * pw);
    *kind = 0;
    if (dist > 0.0) {
        nrm[0] = pu / dist, nrm[1] = pw / dist;
    } else if (du > 0.0) { /* on the vertex: the piece's own normal */
        len = sqrt(du * du + dh * dh);
        nrm[0] = -dh / len, nrm[1] = du / len;
    } else {
        nrm[0] = 0.0, nrm[1] = 1.0;
    }
    return dist;
}

int gaitT_nearest(const gait_terrain *t, double u, double w, double reach, double *d, double nrm[2])
{
    long E = last_vertex(t), j = piece_of(t, u, E), k;
    double slope, g = w - piece_height(t, j, E, u, &slope), best, R, cand[2];
    int kind, ck, n;
    best = piece_dist(t, j, E, u, w, nrm, &kind);
    /* no piece nearer than best (the vertical gap bounds it), and above the
     * ground none beyond reach matters */
    R = g > 0.0 && reach < best ? reach : best;
    for (k = j - 1, n = 0; k >= -1 && n < SCAN_MAX; k--, n++) {
        double dist;
        if (vertex_u(t, k + 1) <= u - R) break;
        dist = piece_dist(t, k, E, u, w, cand, &ck);
        if (dist < best) {
            best = dist, kind = ck, nrm[0] = cand[0], nrm[1] = cand[1];
            if (best < R) R = best;
        }
    }
    for (k = j + 1, n = 0; k <= E && n < SCAN_MAX; k++, n++) {
        double dist;
        if (vertex_u(t, k) >= u + R) break;
        dist = piece_dist(t, k, E, u, w, cand, &ck);
        if (dist < best) {
            best = dist, kind = ck, nrm[0] = cand[0], nrm[1] = cand[1];
            if (best < R) R = best;
        }
    }
    /* inside the ground: the distance is negative and a vertex's normal
     * points from the centre out to it */
    if (g < 0.0) {
        best = -best;
        if (kind == 0) nrm[0] = -nrm[0], nrm[1] = -nrm[1];
    }
    *d = best;
    return kind == 2;
}

double gaitT_height(const gait_terrain *t, double u, double *slope)
{
    double s = 0.0, h = 0.0;
    if (t && t->kind != GAIT_TERRAIN_FLAT && gaitF_isfinite(u)) {
        long E = last_vertex(t);
        h = piece_height(t, piece_of(t, u, E), E, u, &s);
    }
    if (slope) *slope = s;
    return h;
}

double gait_terrain_height(const gait_terrain *t, double x, double *slope)
{
    if (t && gait_terrain_invalid(t, NULL, NULL)) t = NULL;
    return gaitT_height(t, x, slope);
}

/* ----------------------------------------------------------- checking */

static const char R_KIND[] = "0 (flat), 1 (points) or 2 (rough)";
static const char R_COUNT[] = "[1, 128] points";
static const char R_X[] = "[-1e6, 1e6] m, finite, strictly increasing";
static const char R_H[] = "[-10, 10] m, finite";
static const char R_AMP[] = "[0, 1] m";
static const char R_CELL[] = "[0.01, 1000] m";
static const char R_START[] = "[-1e6, 1e6] m";
static const char R_SEED[] = "[0, 4294967295]";

/* 1 if v is finite and in [lo, hi] (finite first: no NaN is compared). */
static int terrain_in_range(double v, double lo, double hi)
{
    GAIT_STRICT_FP
    if (!gaitF_isfinite(v)) return 0;
    return v >= lo && v <= hi;
}

const char *gait_terrain_invalid(const gait_terrain *t, int *index, const char **range)
{
    GAIT_STRICT_FP
    const char *name = NULL, *r = NULL;
    long i;
    if (index) *index = -1;
    if (!t) {
        name = "terrain", r = "a gait_terrain (not NULL)";
    } else if (t->kind == GAIT_TERRAIN_POINTS) {
        if (t->count < 1 || t->count > GAIT_TERRAIN_MAXPOINT) {
            name = "terrain.count", r = R_COUNT;
        } else {
            for (i = 0; i < t->count && !name; i++) {
                if (!terrain_in_range(t->x[i], -x_lim, x_lim) || (i > 0 && !(t->x[i] > t->x[i - 1])))
                    name = "terrain.x", r = R_X;
                else if (!terrain_in_range(t->h[i], -h_lim, h_lim))
                    name = "terrain.h", r = R_H;
                if (name && index) *index = (int)i;
            }
        }
    } else if (t->kind == GAIT_TERRAIN_ROUGH) {
        if (!terrain_in_range(t->amplitude, 0.0, amp_lim)) name = "terrain.amplitude", r = R_AMP;
        else if (!terrain_in_range(t->cell, cell_lo, cell_hi)) name = "terrain.cell", r = R_CELL;
        else if (!terrain_in_range(t->start, -x_lim, x_lim)) name = "terrain.start", r = R_START;
        else if (t->seed > seed_max) name = "terrain.seed", r = R_SEED;
    } else if (t->kind != GAIT_TERRAIN_FLAT) {
        name = "terrain.kind", r = R_KIND;
    }
    if (range) *range = r;
    return name;
}

const char *gaitT_range(const char *field)
{
    static const struct { const char *name, *range; } rows[] = {
        {"terrain.kind", R_KIND}, {"terrain.count", R_COUNT}, {"terrain.x", R_X},
        {"terrain.h", R_H}, {"terrain.amplitude", R_AMP}, {"terrain.cell", R_CELL},
        {"terrain.start", R_START}, {"terrain.seed", R_SEED}};
    size_t i;
    for (i = 0; i < sizeof rows / sizeof rows[0]; i++)
        if (!strcmp(field, rows[i].name)) return rows[i].range;
    return NULL;
}

/* -------------------------------------------------------------- forms */

int gait_terrain_step(gait_terrain *t, double height, double x)
{
    if (!t || !terrain_in_range(height, -h_lim, h_lim) || !terrain_in_range(x, -x_lim, step_x_hi)) return GAIT_EINVAL;
    memset(t, 0, sizeof *t);
    t->kind = GAIT_TERRAIN_POINTS;
    t->count = 2;
    t->x[0] = x;
    t->h[0] = 0.0;
    t->x[1] = x + GAIT_TERRAIN_STEP_WIDTH;
    t->h[1] = height;
    return GAIT_OK;
}

int gait_terrain_rough(gait_terrain *t, double amplitude, double cell, unsigned long seed,
                       double start)
{
    if (!t || !terrain_in_range(amplitude, 0.0, amp_lim) || !terrain_in_range(cell, cell_lo, cell_hi) ||
        seed > seed_max || !terrain_in_range(start, -x_lim, x_lim))
        return GAIT_EINVAL;
    memset(t, 0, sizeof *t);
    t->kind = GAIT_TERRAIN_ROUGH;
    t->amplitude = amplitude;
    t->cell = cell;
    t->seed = seed;
    t->start = start;
    return GAIT_OK;
}

/* One number [s, e) of a terrain text: 1, or 0 with *why. */
static int number(const char *s, const char *e, double *v, const char **why)
{
    if (s == e) {
        *why = "a number is missing";
        return 0;
    }
    return gaitN_number(s, e, v, why);
}

/* A decimal seed [s, e) in [0, 4294967295]. */
static int seed_of(const char *s, const char *e, unsigned long *seed, const char **why)
{
    unsigned long v = 0;
    *why = "the seed is not a whole number in [0, 4294967295]";
    if (s == e) return 0;
    for (; s < e; s++) {
        if (*s < '0' || *s > '9') return 0;
        if (v > (seed_max - (unsigned long)(*s - '0')) / 10) return 0;
        v = 10 * v + (unsigned long)(*s - '0');
    }
    *seed = v;
    return 1;
}

int gait_terrain_set(gait_terrain *t, const char *spec, const char **why)
{
    const char *w = NULL, *e, *p;
    int st = GAIT_EPARSE;
    if (!t || !spec) {
        if (why) *why = "NULL argument";
        return GAIT_EINVAL;
    }
    e = spec + strlen(spec);
    if (!strcmp(spec, "flat")) {
        memset(t, 0, sizeof *t);
        st = GAIT_OK;
    } else if (!strncmp(spec, "step:", 5)) {
        double hgt, x;
        p = strchr(spec + 5, '@');
        if (!p) w = "a step is step:H@X (H m, negative down, at X m)";
        else if (number(spec + 5, p, &hgt, &w) && number(p + 1, e, &x, &w)) {
            if (!terrain_in_range(hgt, -h_lim, h_lim)) w = "step height out of range ([-10, 10] m)";
            else if (!terrain_in_range(x, -x_lim, step_x_hi)) w = "step position out of range ([-1e6, 1e6 - 0.001] m)";
            else st = gait_terrain_step(t, hgt, x);
        }
    } else if (!strncmp(spec, "rough:", 6)) {
        const char *f[5];
        double a, l, x0 = 0.0;
        unsigned long seed = 0;
        int n = 1;
        f[0] = spec + 6;
        for (p = f[0]; *p && n < 5; p++)
            if (*p == ':') f[n++] = p + 1;
        if (n < 3 || n > 4 || strchr(f[n - 1], ':'))
            w = "rough ground is rough:A:L:SEED or rough:A:L:SEED:X0 (m, m, a whole number, m)";
        else if (number(f[0], f[1] - 1, &a, &w) && number(f[1], f[2] - 1, &l, &w) &&
                 seed_of(f[2], n == 4 ? f[3] - 1 : e, &seed, &w) &&
                 (n < 4 || number(f[3], e, &x0, &w))) {
            if (!terrain_in_range(a, 0.0, amp_lim)) w = "rough amplitude out of range ([0, 1] m)";
            else if (!terrain_in_range(l, cell_lo, cell_hi)) w = "rough cell length out of range ([0.01, 1000] m)";
            else if (!terrain_in_range(x0, -x_lim, x_lim)) w = "rough start out of range ([-1e6, 1e6] m)";
            else st = gait_terrain_rough(t, a, l, seed, x0);
        }
    } else {
        w = "unknown terrain (flat, step:H@X, rough:A:L:SEED[:X0]; file:PATH in the tools)";
    }
    if (why) *why = st == GAIT_OK ? NULL : w;
    return st;
}

static int blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* One line [s, e) of "x h" text: 1 a point, 0 blank or a comment, -1 an
 * error (*why). */
static int point_line(const char *s, const char *e, double *x, double *h, const char **why)
{
    const char *q;
    size_t i;
    for (i = 0; s + i < e; i++) {
        unsigned char c = (unsigned char)s[i];
        if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
            *why = "a NUL or control byte (binary data, not a text file)";
            return -1;
        }
    }
    while (s < e && blank(*s)) s++;
    if (s == e || *s == '#') return 0;
    for (q = s; q < e && !blank(*q) && *q != '#'; q++) {}
    if (!gaitN_number(s, q, x, why)) return -1;
    for (s = q; s < e && blank(*s); s++) {}
    for (q = s; q < e && !blank(*q) && *q != '#'; q++) {}
    if (q == s) {
        *why = "one number on the line (need x h)";
        return -1;
    }
    if (!gaitN_number(s, q, h, why)) return -1;
    for (s = q; s < e && blank(*s); s++) {}
    if (s < e && *s != '#') {
        *why = "trailing text after the height";
        return -1;
    }
    return 1;
}

/* Reads the points of text into t (NULL: only checks). */
static int parse_points(const char *text, size_t len, gait_terrain *t, int *line, const char **why)
{
    const char *s = text, *end = text + len;
    long n = 0, ln = 0;
    double prev = 0.0;
    while (s < end) {
        const char *e = memchr(s, '\n', (size_t)(end - s));
        double x = 0.0, h = 0.0;
        int r;
        if (!e) e = end;
        if (ln < INT32_MAX) ln++;
        r = point_line(s, e, &x, &h, why);
        if (r > 0) {
            if (n == GAIT_TERRAIN_MAXPOINT) *why = "more than GAIT_TERRAIN_MAXPOINT (128) points", r = -1;
            else if (n > 0 && !(x > prev))
                *why = "x not above the previous point's (the points must be sorted by x, strictly increasing)", r = -1;
            else if (!terrain_in_range(x, -x_lim, x_lim)) *why = "x out of range ([-1e6, 1e6] m)", r = -1;
            else if (!terrain_in_range(h, -h_lim, h_lim)) *why = "height out of range ([-10, 10] m)", r = -1;
        }
        if (r < 0) {
            *line = (int)ln;
            return GAIT_EPARSE;
        }
        if (r > 0) {
            if (t) t->x[n] = x, t->h[n] = h;
            prev = x;
            n++;
        }
        if (e == end) break;
        s = e + 1;
    }
    if (n == 0) {
        *why = "no points (no \"x h\" line)";
        *line = 0;
        return GAIT_EPARSE;
    }
    if (t) t->count = n;
    return GAIT_OK;
}

int gait_terrain_parse(const char *text, size_t len, gait_terrain *t, int *line, const char **why)
{
    const char *w = NULL;
    int ln = 0, st;
    if (!t || (!text && len)) {
        st = GAIT_EINVAL;
        w = !t ? "no terrain (t is NULL)" : "no text (NULL with a length)";
    } else if ((st = parse_points(text ? text : "", len, NULL, &ln, &w)) == GAIT_OK) {
        memset(t, 0, sizeof *t);
        t->kind = GAIT_TERRAIN_POINTS;
        parse_points(text ? text : "", len, t, &ln, &w);
        w = NULL;
    }
    if (line) *line = ln;
    if (why) *why = w;
    return st;
}
