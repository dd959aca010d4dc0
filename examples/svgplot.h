/*
 * svgplot.h - the pieces of SVG plotting that examples/walk.c and
 * examples/results.c share: tick spacing, XML text escaping, a plot panel
 * and its data-to-SVG mapping, and the band and curve of a gait cycle.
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

/* A plot area (SVG units; y grows down) and its data axes. */
typedef struct panel {
    double x0, y0, w, h; /* top-left corner and size of the plot area */
    axis xa, ya;
} panel;

static double px(const panel *p, double x)
{
    return p->x0 + p->w * (x - p->xa.lo) / (p->xa.hi - p->xa.lo);
}

static double py(const panel *p, double y)
{
    return p->y0 + p->h * (p->ya.hi - y) / (p->ya.hi - p->ya.lo);
}

/* The x axis of a gait-cycle panel: 0-100 % in steps of 20. */
static void set_cycle_xaxis(panel *p)
{
    p->xa.lo = 0.0;
    p->xa.hi = 100.0;
    p->xa.step = 20.0;
    p->xa.decimals = 0;
}

/* A filled band between mean - sd and mean + sd, at x = 0, 1, ..., n - 1
 * (the percent of a gait cycle for n = 101). */
static void svg_band(FILE *f, const panel *p, int n, const double *mean, const double *sd,
                     const char *color, double opacity)
{
    int i;
    fprintf(f, "<polygon fill=\"%s\" fill-opacity=\"%.2f\" stroke=\"none\" points=\"", color,
            opacity);
    for (i = 0; i < n; i++) fprintf(f, "%.1f,%.1f ", px(p, i), py(p, mean[i] + sd[i]));
    for (i = n - 1; i >= 0; i--) fprintf(f, "%.1f,%.1f ", px(p, i), py(p, mean[i] - sd[i]));
    fprintf(f, "\"/>\n");
}

/* A curve y at x = 0, 1, ..., n - 1; dash NULL for a solid line. */
static void svg_curve(FILE *f, const panel *p, int n, const double *y, const char *color, double width,
                      const char *dash)
{
    int i;
    fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%.1f\"%s%s%s points=\"",
            color, width, dash ? " stroke-dasharray=\"" : "", dash ? dash : "", dash ? "\"" : "");
    for (i = 0; i < n; i++) fprintf(f, "%.1f,%.1f ", px(p, i), py(p, y[i]));
    fprintf(f, "\"/>\n");
}

#endif /* GAIT_EXAMPLES_SVGPLOT_H */
