/*
 * svgplot.h - the pieces of SVG plotting that examples/walk.c and
 * examples/results.c share: tick spacing and XML text escaping.
 *
 * Header-only, static functions; include it from one program.
 */
#ifndef GAIT_EXAMPLES_SVGPLOT_H
#define GAIT_EXAMPLES_SVGPLOT_H

#include <math.h>
#include <stdio.h>

typedef struct axis {
    double lo, hi, step; /* data range of the plot and tick spacing */
    int decimals;        /* for tick labels */
} axis;

/* A tick spacing of 1, 2 or 5 times a power of ten, about span / 5. */
static void axis_fit(axis *a, double lo, double hi)
{
    double span, raw, p, step;
    if (!(hi > lo)) {
        lo -= 1.0;
        hi += 1.0;
    }
    span = hi - lo;
    raw = span / 5.0;
    p = pow(10.0, floor(log10(raw)));
    step = raw / p < 1.5 ? p : raw / p < 3.5 ? 2.0 * p : raw / p < 7.5 ? 5.0 * p : 10.0 * p;
    a->step = step;
    a->lo = floor(lo / step + 1e-9) * step;
    a->hi = ceil(hi / step - 1e-9) * step;
    a->decimals = step >= 1.0 ? 0 : (int)ceil(-log10(step) - 1e-9);
}

/* Writes s with &, < and > escaped. */
static void xml_text(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '&') fputs("&amp;", f);
        else if (*s == '<') fputs("&lt;", f);
        else if (*s == '>') fputs("&gt;", f);
        else fputc(*s, f);
    }
}

#endif /* GAIT_EXAMPLES_SVGPLOT_H */
