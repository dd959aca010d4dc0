/*
 * text.c - numbers as text, the library's one reader and writer of them (as
 * Lua's luaO_str2num and SQLite's sqlite3AtoF are theirs): a C-locale number
 * read exactly as strtod reads it in the C locale, whatever the host's
 * LC_NUMERIC, with the reason when the text is not a finite number; and the
 * locale's decimal point in a formatted line put back to '.'.
 *
 * Every text form of the library goes through here: the parameter files
 * (params.c), the model files (spec.c), the environment's setters (env.c)
 * and the terrain's forms (terrain.c). Reads only the caller's text and the
 * locale's decimal point; writes only the caller's buffers.
 */
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "gait_internal.h"

/* The host's decimal point (LC_NUMERIC), "." in the C locale. */
static const char *locale_point(void)
{
    const struct lconv *lc = localeconv();
    return lc && lc->decimal_point && lc->decimal_point[0] ? lc->decimal_point : ".";
}

/* What a number's text gave: a finite double, not a number (the syntax), or
 * a number beyond the doubles (it overflows to infinity). */
enum { NUM_BAD = 0, NUM_OK = 1, NUM_RANGE = 2 };

/* strtod with the C conventions whatever the host's locale, for [s, e)
 * shorter than 128 bytes, which must be one finite number written with '.'.
 * It is rewritten into the locale's form for strtod; text containing the
 * locale's own decimal point (e.g. ',') is rejected, as in the C locale.
 * NUM_OK = parsed (NUM_BAD, NUM_RANGE otherwise). Used for what c_number
 * does not take apart (hexadecimal). */
static int c_strtod(const char *s, const char *e, double *v)
{
    char buf[128 + 8], *end;
    const char *dp = locale_point();
    size_t dl = strlen(dp), n = 0;
    for (; s < e; s++) {
        if (dp[0] != '.' && (size_t)(e - s) >= dl && strncmp(s, dp, dl) == 0) return 0;
        if (*s == '.') {
            if (n + dl >= 128) return 0;
            memcpy(buf + n, dp, dl);
            n += dl;
        } else {
            if (n + 1 >= 128) return 0;
            buf[n++] = *s;
        }
    }
    buf[n] = '\0';
    if (n == 0) return 0;
    *v = strtod(buf, &end);
    if (*end != '\0') return NUM_BAD;
    return gaitF_isfinite(*v) ? NUM_OK : NUM_RANGE;
}

static int is_c_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

static int is_digit(char c) { return c >= '0' && c <= '9'; }

/* Significant digits kept of a decimal number: more than the 767 that can
 * decide the rounding of a double; later digits only matter as "some were
 * not zero", which one extra digit 1 records. */
#define NUM_DIGITS 800
/* Beyond this decimal exponent every kept mantissa over- or underflows. */
#define NUM_EXP_LIMIT 100000LL

/* One number, [s, e), exactly as strtod reads it in the C locale: leading
 * white space skipped, then a decimal floating constant of any length (or a
 * hexadecimal one, through c_strtod), and nothing after it. The decimal form
 * is rewritten as [-]digits e exponent, without a decimal point, which
 * strtod reads alike in every locale and which rounds as the original (the
 * dropped digits leave the same side of every rounding boundary). NUM_OK =
 * a finite number, NUM_RANGE = a number that overflows, NUM_BAD = not a
 * number. */
static int c_number_kind(const char *s, const char *e, double *v)
{
    char buf[1 + NUM_DIGITS + 1 + 24], *end;
    long long exp10 = 0, written = 0;
    size_t nd = 0;
    int any = 0, sticky = 0, frac = 0, neg = 0;
    const char *num;
    while (s < e && is_c_space(*s)) s++;
    num = s;
    if (s < e && (*s == '+' || *s == '-')) neg = *s++ == '-';
    if (e - s >= 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) return c_strtod(num, e, v);
    for (; s < e; s++) {
        if (*s == '.' && !frac) {
            frac = 1;
            continue;
        }
        if (!is_digit(*s)) break;
        any = 1;
        if (nd == 0 && *s == '0') {
            exp10 -= frac; /* a leading zero: only its place counts */
        } else if (nd < NUM_DIGITS) {
            buf[1 + nd++] = *s;
            exp10 -= frac;
        } else {
            exp10 += !frac; /* a dropped digit of the integer part */
            sticky |= *s != '0';
        }
    }
    if (!any) return 0;
    if (s < e && (*s == 'e' || *s == 'E')) {
        int eneg = 0, edigits = 0;
        s++;
        if (s < e && (*s == '+' || *s == '-')) eneg = *s++ == '-';
        for (; s < e && is_digit(*s); s++, edigits++)
            if (written < 1000000000000000LL) written = 10 * written + (*s - '0');
        if (!edigits) return 0;
        if (eneg) written = -written;
    }
    if (s != e) return 0;
    if (sticky) {
        buf[1 + nd++] = '1';
        exp10--;
    }
    buf[0] = neg ? '-' : '+';
    if (nd == 0) {
        buf[1] = '0';
        buf[2] = '\0';
    } else {
        long long x = written + exp10;
        if (x > NUM_EXP_LIMIT) x = NUM_EXP_LIMIT;
        if (x < -NUM_EXP_LIMIT) x = -NUM_EXP_LIMIT;
        snprintf(buf + 1 + nd, sizeof buf - 1 - nd, "e%ld", (long)x);
    }
    *v = strtod(buf, &end);
    if (*end != '\0') return NUM_BAD;
    return gaitF_isfinite(*v) ? NUM_OK : NUM_RANGE;
}

size_t gaitN_point(char *line, size_t n)
{
    const char *dp = locale_point();
    size_t dl = strlen(dp), i, o = 0;
    if (dp[0] == '.' && dl == 1) return n;
    for (i = 0; i < n;) {
        if (strncmp(line + i, dp, dl) == 0) {
            line[o++] = '.';
            i += dl;
        } else {
            line[o++] = line[i++];
        }
    }
    line[o] = '\0';
    return o;
}

/* The reasons a text is not a finite number (static, so they cannot name
 * the token: the caller has the text and shows it). */
static const char WHY_COMMA[] = "not a number (use '.' as the decimal point)";
static const char WHY_NOTNUM[] = "not a number";
static const char WHY_INF[] = "not finite (nan and inf are not values)";
static const char WHY_RANGE[] = "out of range (beyond the largest double, about 1.8e308)";

/* 1 if [s, e) is a non-finite word strtod would take: [+-]nan, nan(...),
 * inf or infinity, in any case. */
static int is_nonfinite_word(const char *s, const char *e)
{
    static const char *const words[3] = {"nan", "inf", "infinity"};
    size_t n, k, i;
    if (s < e && (*s == '+' || *s == '-')) s++;
    n = (size_t)(e - s);
    for (k = 0; k < 3; k++) {
        size_t wl = strlen(words[k]);
        if (n < wl || (n > wl && !(k == 0 && s[wl] == '('))) continue;
        for (i = 0; i < wl; i++)
            if ((s[i] | 0x20) != words[k][i]) break;
        if (i == wl) return 1;
    }
    return 0;
}

/* Why [s, e), which is not a finite number, is not: kind from
 * c_number_kind. */
static const char *number_why(const char *s, const char *e, int kind)
{
    if (kind == NUM_RANGE) return WHY_RANGE;
    if (is_nonfinite_word(s, e)) return WHY_INF;
    return memchr(s, ',', (size_t)(e - s)) ? WHY_COMMA : WHY_NOTNUM;
}

int gaitN_number(const char *s, const char *e, double *v, const char **why)
{
    int kind = c_number_kind(s, e, v);
    if (why) *why = kind == NUM_OK ? NULL : number_why(s, e, kind);
    return kind == NUM_OK;
}

void gaitN_trim(const char **s, const char **e)
{
    while (*e > *s && is_c_space((*e)[-1])) (*e)--;
    while (*s < *e && is_c_space(**s)) (*s)++;
}
