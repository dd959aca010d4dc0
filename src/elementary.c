/*
 * elementary.c - the library's own exp, log, pow, sin, cos and tan, built from
 * IEEE-754 basic arithmetic only, so that results do not depend on the host's
 * C library (docs/determinism.md), and its finite test (gaitF_isfinite).
 *
 * Every function here is a fixed sequence of +, -, *, / and exactly defined
 * operations (floor, fmod, fabs: C99 Annex F defines their results exactly;
 * conversions of integral values in range, and operations on the bits of a
 * double), so any IEEE-754 double machine that rounds each operation to
 * double (SSE2, ARM, ...; not x87 with excess precision) gives the same bits.
 * FP contraction is forbidden by gait_internal.h. The batch versions
 * (gaitF_exp_n, gaitF_sincos_n) give each element the bits of the scalar
 * function, by the same operations in loops a compiler can vectorise.
 *
 * Methods: Cody & Waite argument reduction (Cody & Waite, Software Manual for
 * the Elementary Functions, 1980) with constants split into pieces whose
 * products with the reduction integer are exact (the splits of Sun's fdlibm),
 * then Taylor polynomials on the reduced interval, carried far enough that
 * their truncation error is below 2^-60 relative; log uses the series of
 * 2 atanh(s), s = f / (2 + f), arranged as in fdlibm's e_log.c.
 *
 * Accuracy, measured by tests/test_elementary.c against the host's libm
 * (glibc, itself within about 0.5 ulp): exp and log within 1 ulp; sin and cos
 * within 1 ulp for |x| <= 2^19 pi/2; tan within 3 ulp (the quotient of sin and
 * cos, each within 1 ulp: of 2e7 random arguments in (-pi/4, pi/4), 66.7 %
 * agree with glibc's tan to the bit, 33.0 % are 1 ulp off, 0.32 % 2 ulp and 4
 * arguments 3 ulp, e.g. x = -0.78406908217038895; the same over (-pi/2, pi/2)
 * and [-10, 10], at most 2 ulp for +-[2^-60, 2^19] log-uniform; none 4 ulp or
 * more); pow(x, y) within about (2 + |y log x|) ulp. For |x| > 2^19 pi/2, sin and cos first reduce x exactly
 * modulo the double nearest 2 pi, so they are deterministic, in [-1, 1], but no
 * longer close to sin(x) (the library never needs such angles). Special
 * values: exp(+Inf) = +Inf, exp(-Inf) = 0, exp overflows to +Inf and
 * underflows to (sub)normals and 0 like libm; log(0) = -Inf, log(x < 0) = NaN;
 * sin, cos, tan of +-Inf or NaN give NaN.
 *
 * Units: none (pure functions of doubles). Reads and writes nothing else.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "gait_internal.h"

/* ------------------------------------------------------------------ exp */

/* ln 2 split as in fdlibm: LN2_HI has 32 significant bits, so k * LN2_HI is
 * exact for |k| < 2^21; LN2_LO carries the rest. */
static const double LN2_HI = 6.93147180369123816490e-01;
static const double LN2_LO = 1.90821492927058770002e-10;
static const double INV_LN2 = 1.44269504088896338700e+00;
static const double EXP_OVER = 7.09782712893383973096e+02;  /* ln(DBL_MAX) */
static const double EXP_UNDER = -7.45133219101941108420e+02; /* ln(2^-1075) */

/* 2^k for integer k in [-1022, 1023], built from its bit pattern. */
static double pow2i(int k)
{
    uint64_t bits = (uint64_t)(k + 1023) << 52;
    double r;
    memcpy(&r, &bits, sizeof r);
    return r;
}

/* e^r - 1 for |r| <= 0.35 (a little over ln(2) / 2): Taylor to r^13, whose
 * remainder is below 5e-18, as r + r^2 P(r), P evaluated by Estrin's scheme
 * (short dependency chains; the leading terms still dominate the rounding). */
static double expm1_kernel(double r)
{
    double r2 = r * r, r4 = r2 * r2, q0, q1, q2, q3, q4, q5, p;
    q0 = 1.0 / 2.0 + r * (1.0 / 6.0);
    q1 = 1.0 / 24.0 + r * (1.0 / 120.0);
    q2 = 1.0 / 720.0 + r * (1.0 / 5040.0);
    q3 = 1.0 / 40320.0 + r * (1.0 / 362880.0);
    q4 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0);
    q5 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
    p = (q0 + r2 * q1) + r4 * ((q2 + r2 * q3) + r4 * (q4 + r2 * q5));
    return r + r2 * p;
}

/* floor(v) for |v| < 2^31, also as an int in *ki: the conversion truncates
 * toward zero (exact), and one is taken off below a negative v. Equal to
 * floor(v) for every such v; callers never pass -0 (an x c + 0.5 is +0, not
 * -0, when it is 0), where floor would keep the sign. */
static double floor_small(double v, int *ki)
{
    long i = (long)v;
    double t = (double)i;
    if (t > v) {
        t -= 1.0;
        i--;
    }
    *ki = (int)i;
    return t;
}

double gaitF_exp(double x)
{
    double k, r, y;
    int ki;
    if (x != x) return x + x;
    if (x > EXP_OVER) return HUGE_VAL;
    if (x < EXP_UNDER) return 0.0;
    /* x = k ln2 + r, |r| <= ln2 / 2 (plus rounding); |k| <= 1075 */
    k = floor_small(x * INV_LN2 + 0.5, &ki);
    r = (x - k * LN2_HI) - k * LN2_LO;
    y = 1.0 + expm1_kernel(r);
    /* scale by 2^k in steps that stay normal until the last (one rounding
     * at most, in the final product, for a subnormal result) */
    if (ki > 1023) return y * 2.0 * pow2i(ki - 1);
    if (ki < -1021) return (y * pow2i(ki + 1000)) * pow2i(-1000);
    return y * pow2i(ki);
}

/* The bits of a double and back (exact; memcpy is the C99 way to pun). */
static uint64_t bits_of(double x)
{
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

static double of_bits(uint64_t b)
{
    double x;
    memcpy(&x, &b, sizeof x);
    return x;
}

#define EXPN_MAX_BITS UINT64_C(0x4085e00000000000) /* 700.0: |k| <= 1010 below */
#define ROUND_SHIFT 6755399441055744.0             /* 1.5 2^52 */
#define POW2_SHIFT 4503599627371519.0              /* 2^52 + 1023 */
#define ABS_MASK UINT64_C(0x7fffffffffffffff)

/* y[i] = gaitF_exp(x[i]), i < n, to the bit, as one loop without branches
 * that a compiler can vectorise (a batch, such as the 16 force-length
 * curves, costs less than n calls). For |x| <= 700 it is gaitF_exp's
 * arithmetic with k = floor(v) found without a conversion: t = (v + 1.5
 * 2^52) - 1.5 2^52 rounds v to an integer (exact for |v| < 2^51), and 1 is
 * taken off where t > v, read from the sign of v - t (exact, |v - t| <=
 * 1/2; +0 for t = v); 2^k is built from the bits of k + 2^52 + 1023, whose
 * low bits are k + 1023. Other arguments (larger, Inf, NaN) enter the loop
 * as 0, so that it raises no exception, and are redone by gaitF_exp. Where
 * double expressions carry excess precision (x87), the rounding shift does
 * not round, and every element is gaitF_exp's. */
void gaitF_exp_n(const double *restrict x, double *restrict y, int n)
{
    uint64_t any_out = 0;
    int i;
#if FLT_EVAL_METHOD == 0
    for (i = 0; i < n; i++) {
        uint64_t b = bits_of(x[i]);
        uint64_t out = ((b & ABS_MASK) + (ABS_MASK - EXPN_MAX_BITS)) >> 63; /* |x| > 700 */
        double xi = of_bits(b & (out - 1)), v, t, k, r;
        v = xi * INV_LN2 + 0.5;
        t = (v + ROUND_SHIFT) - ROUND_SHIFT;
        k = t - of_bits(bits_of(1.0) & (UINT64_C(0) - (bits_of(v - t) >> 63)));
        r = (xi - k * LN2_HI) - k * LN2_LO;
        y[i] = (1.0 + expm1_kernel(r)) * of_bits(bits_of(k + POW2_SHIFT) << 52);
        any_out |= out;
    }
#else
    for (i = 0; i < n; i++) y[i] = gaitF_exp(x[i]);
#endif
    if (any_out)
        for (i = 0; i < n; i++)
            if (!(fabs(x[i]) <= 700.0)) y[i] = gaitF_exp(x[i]);
}

/* ------------------------------------------------------------------ log */

static const double SQRT_HALF = 0.70710678118654752440;

/* Splits finite x > 0 into m 2^e with m in [sqrt(1/2), sqrt(2)), exactly
 * (frexp is exact by C99 Annex F). */
static double split_binary(double x, int *e)
{
    double m = frexp(x, e);
    if (m < SQRT_HALF) {
        m *= 2.0;
        (*e)--;
    }
    return m;
}

double gaitF_log(double x)
{
    double m, f, s, z, R, hfsq, dk;
    int e;
    if (x != x) return x + x;
    if (x < 0.0) return (x - x) / 0.0;   /* NaN */
    if (x == 0.0) return -HUGE_VAL;
    if (x > 1.7976931348623157e308) return x; /* +Inf */
    m = split_binary(x, &e);
    /* log(1 + f) = 2 atanh(s) = f - (hfsq - s (hfsq + R)), R = sum
     * 2 z^k / (2k + 1), z = s^2 <= 0.0295: to z^11, remainder < 1e-19 */
    f = m - 1.0;
    s = f / (2.0 + f);
    z = s * s;
    R = 2.0 / 23.0;
    R = 2.0 / 21.0 + z * R;
    R = 2.0 / 19.0 + z * R;
    R = 2.0 / 17.0 + z * R;
    R = 2.0 / 15.0 + z * R;
    R = 2.0 / 13.0 + z * R;
    R = 2.0 / 11.0 + z * R;
    R = 2.0 / 9.0 + z * R;
    R = 2.0 / 7.0 + z * R;
    R = 2.0 / 5.0 + z * R;
    R = 2.0 / 3.0 + z * R;
    R = z * R;
    hfsq = 0.5 * f * f;
    dk = (double)e;
    return dk * LN2_HI - ((hfsq - (s * (hfsq + R) + dk * LN2_LO)) - f);
}

/* x^y for x >= 0 (the library's only use: step-size factors). x < 0 or NaN
 * gives NaN; 0^y and Inf^y follow C99 for y != 0; x^0 = 1. */
double gaitF_pow(double x, double y)
{
    if (y == 0.0) return 1.0;
    if (x != x || y != y || x < 0.0) return (x - x) * y / 0.0 + (y - y);
    if (x == 0.0) return y > 0.0 ? 0.0 : HUGE_VAL;
    if (x > 1.7976931348623157e308) return y > 0.0 ? HUGE_VAL : 0.0;
    if (x == 1.0) return 1.0;
    return gaitF_exp(y * gaitF_log(x));
}

/* --------------------------------------------------------- sin, cos, tan */

/* pi/2 in three 33-bit pieces (fdlibm's pio2_1, pio2_2, pio2_3): n * piece is
 * exact for |n| < 2^20. */
static const double PIO2_1 = 1.57079632673412561417e+00;
static const double PIO2_2 = 6.07710050630396597660e-11;
static const double PIO2_3 = 2.02226624871116645580e-21;
static const double INV_PIO2 = 6.36619772367581382433e-01;
static const double PIO4 = 7.85398163397448278999e-01;
/* beyond this, first reduce modulo the double nearest 2 pi (fmod is exact) */
static const double REDUCE_MAX = 823549.6563405656; /* 2^19 pi / 2 */
static const double TWO_PI = 6.28318530717958647692;

/* a + b = *s + *e exactly (Knuth's TwoSum; no ordering of |a|, |b| needed). */
static void two_sum(double a, double b, double *s, double *e)
{
    double sum = a + b, bp = sum - a, ap = sum - bp;
    *s = sum;
    *e = (a - ap) + (b - bp);
}

/* The kernels' polynomials in z = r^2 (Estrin; z2 = z^2, z4 = z^4):
 * sin r = r + r^3 sin_poly, sin_poly = -1/3! + z/5! - ... + z^7/17!, and
 * cos r = 1 - (z/2 - z^2 cos_poly), cos_poly = 1/4! - z/6! + ... + z^6/16!. */
static inline double sin_poly(double z, double z2, double z4)
{
    return ((-1.0 / 6.0 + z * (1.0 / 120.0)) + z2 * (-1.0 / 5040.0 + z * (1.0 / 362880.0))) +
           z4 * ((-1.0 / 39916800.0 + z * (1.0 / 6227020800.0)) +
                 z2 * (-1.0 / 1307674368000.0 + z * (1.0 / 355687428096000.0)));
}

static inline double cos_poly(double z, double z2, double z4)
{
    return ((1.0 / 24.0 + z * (-1.0 / 720.0)) + z2 * (1.0 / 40320.0 + z * (-1.0 / 3628800.0))) +
           z4 * ((1.0 / 479001600.0 + z * (-1.0 / 87178291200.0)) + z2 * (1.0 / 20922789888000.0));
}

/* sin and cos of r + lo for |r| <= pi/4 (a little over), lo a tail below
 * ulp(r): Taylor to r^17 and r^16 (remainders below 1e-19 and 3e-18), the
 * tail entering to first order. */
static void sincos_kernel(double r, double lo, double *s, double *c)
{
    double z = r * r, z2 = z * z, z4 = z2 * z2;
    *s = r + ((z * r) * sin_poly(z, z2, z4) + lo * (1.0 - 0.5 * z));
    *c = 1.0 - (0.5 * z - ((z * z) * cos_poly(z, z2, z4) - r * lo));
}

/* sincos_kernel(r, 0, s, c), shorter: with lo = +0 the tail terms are
 * lo (1 - z/2) = +0 and r lo = +-0, and for r != 0 leaving them out changes
 * no bit (r + (A + 0) = r + A when A = -0 as well; 1 - (z/2 - (B - 0)) = 1 -
 * (z/2 - B) when B is a zero of either sign). */
static inline void sincos_kernel0(double r, double *s, double *c)
{
    double z = r * r, z2 = z * z, z4 = z2 * z2;
    *s = r + (z * r) * sin_poly(z, z2, z4);
    *c = 1.0 - (0.5 * z - (z * z) * cos_poly(z, z2, z4));
}

void gaitF_sincos(double x, double *sinx, double *cosx)
{
    double n, r = x, lo, s, c, t, r1, e1;
    int ni;
    if (!(fabs(x) <= 1.7976931348623157e308)) {  /* Inf or NaN */
        *sinx = *cosx = x - x;
        return;
    }
    if (x == 0.0) {                                /* keeps the sign of -0 */
        *sinx = x;
        *cosx = 1.0;
        return;
    }
    if (!(fabs(x) > PIO4)) {                       /* no reduction: n = 0 */
        sincos_kernel0(x, sinx, cosx);
        return;
    }
    if (fabs(x) > REDUCE_MAX) r = fmod(x, TWO_PI);
    /* r + lo = x - n pi/2, |r| <= pi/4 (plus rounding): t is exact, then
     * the next two pieces are subtracted with their rounding errors kept
     * (two_sum), so cancellation near a multiple of pi/2 loses nothing;
     * |n| <= 2^19 + 1 */
    n = floor_small(r * INV_PIO2 + 0.5, &ni);
    t = r - n * PIO2_1;
    two_sum(t, -(n * PIO2_2), &r1, &e1);
    two_sum(r1, e1 - n * PIO2_3, &r, &lo);
    sincos_kernel(r, lo, &s, &c);
    switch ((unsigned)ni & 3u) {   /* n mod 4, in 0..3 (as n - 4 floor(n / 4)) */
    case 0: *sinx = s; *cosx = c; break;
    case 1: *sinx = c; *cosx = -s; break;
    case 2: *sinx = -s; *cosx = -c; break;
    default: *sinx = -c; *cosx = s; break;
    }
}

#define PIO4_BITS UINT64_C(0x3fe921fb54442d18) /* PIO4 */

#define PIO4_BITS UINT64_C(0x3fe921fb54442d18) /* PIO4 */
#define SINCOS_BATCH 8

/* 1 if 0 < |x| <= pi/4 (gaitF_sincos's path without reduction), from the
 * bits: |x|'s bits minus 1 wrap around for 0 and exceed PIO4's above it. */
static int unreduced(double x)
{
    return (bits_of(x) & ABS_MASK) - 1u < PIO4_BITS;
}

/* sincos_kernel0 over r[0..m), as a loop a compiler can vectorise. */
static void sincos_kernel0_n(const double *restrict r, double *restrict s, double *restrict c,
                             int m)
{
    int l;
    for (l = 0; l < m; l++) sincos_kernel0(r[l], &s[l], &c[l]);
}

/* Up to SINCOS_BATCH elements: the kernel without reduction runs over all
 * SINCOS_BATCH lanes at once (a lane whose argument needs more takes 0.5
 * and is dropped), the others are gaitF_sincos's. */
static void sincos_batch(const double *x, double *sn, double *cs, int n)
{
    double r[SINCOS_BATCH], s[SINCOS_BATCH], c[SINCOS_BATCH];
    int i;
    for (i = 0; i < SINCOS_BATCH; i++) r[i] = i < n && unreduced(x[i]) ? x[i] : 0.5;
    sincos_kernel0_n(r, s, c, SINCOS_BATCH);
    for (i = 0; i < n; i++) {
        if (unreduced(x[i])) {
            sn[i] = s[i];
            cs[i] = c[i];
        } else {
            gaitF_sincos(x[i], &sn[i], &cs[i]);
        }
    }
}

void gaitF_sincos_n(const double *x, double *sn, double *cs, int n)
{
    int i;
    for (i = 0; i < n; i += SINCOS_BATCH)
        sincos_batch(x + i, sn + i, cs + i, n - i < SINCOS_BATCH ? n - i : SINCOS_BATCH);
}

double gaitF_sin(double x)
{
    double s, c;
    gaitF_sincos(x, &s, &c);
    return s;
}

double gaitF_cos(double x)
{
    double s, c;
    gaitF_sincos(x, &s, &c);
    return c;
}

double gaitF_tan(double x)
{
    double s, c;
    gaitF_sincos(x, &s, &c);
    return s / c;
}

/* ---------------------------------------------------------- finite test */

/* The library's one finite test (every check of an input, a state or a
 * result calls it): from the bits, so no floating-point operation is done. */
int gaitF_isfinite(double x)
{
    const uint64_t exponent = UINT64_C(0x7ff0000000000000);
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    return (bits & exponent) != exponent;
}

/* ---------------------------------------------------------------- probe */

double gaitF_contract_probe(double a, double b, double c)
{
    return a * b + c;
}
