/*
 * integrator.c - generic adaptive Dormand-Prince 5(4) ODE integrator.
 *
 * Integrates y' = f(t, y), y in R^n (n <= GAIT_ODE_MAXDIM), with the explicit
 * 7-stage FSAL Runge-Kutta pair of Dormand & Prince: the 5th-order solution is
 * propagated (local extrapolation), the embedded 4th-order one gives the error
 * estimate, and Hairer's 4th-order continuous extension gives dense output.
 *
 * References: J. R. Dormand & P. J. Prince (1980), "A family of embedded
 * Runge-Kutta formulae", J. Comp. Appl. Math. 6:19-26 (tableau, error
 * coefficients); E. Hairer, S. P. Norsett & G. Wanner, Solving Ordinary
 * Differential Equations I, 2nd ed., Springer 1993, sec. II.4 (step-size
 * control), II.5 (Table 5.2, DOPRI5) and II.6 (dense output), with the
 * published dense-output coefficients d1..d7 of Hairer's code dopri5.f.
 *
 * Units: t and every step size in seconds (the caller's time unit); y and the
 * tolerances in the caller's state units. Conventions (error norm, step
 * control, budgets, failures) are documented in docs/integrator.md.
 *
 * No allocation, no globals, no mutable static data, no recursion, no output.
 */
#include <math.h>
#include <string.h>
#include "gait_internal.h"

/* Butcher tableau (Hairer-Norsett-Wanner Table II.5.2). c6 = c7 = 1. */
static const double C2 = 1.0 / 5.0, C3 = 3.0 / 10.0, C4 = 4.0 / 5.0,
                    C5 = 8.0 / 9.0;
static const double A21 = 1.0 / 5.0;
static const double A31 = 3.0 / 40.0, A32 = 9.0 / 40.0;
static const double A41 = 44.0 / 45.0, A42 = -56.0 / 15.0, A43 = 32.0 / 9.0;
static const double A51 = 19372.0 / 6561.0, A52 = -25360.0 / 2187.0,
                    A53 = 64448.0 / 6561.0, A54 = -212.0 / 729.0;
static const double A61 = 9017.0 / 3168.0, A62 = -355.0 / 33.0,
                    A63 = 46732.0 / 5247.0, A64 = 49.0 / 176.0,
                    A65 = -5103.0 / 18656.0;
/* 5th-order weights b (= row 7 of A; b2 = b7 = 0). */
static const double A71 = 35.0 / 384.0, A73 = 500.0 / 1113.0,
                    A74 = 125.0 / 192.0, A75 = -2187.0 / 6784.0,
                    A76 = 11.0 / 84.0;
/* Error coefficients b - bhat (e2 = 0), as in dopri5.f. */
static const double E1 = 71.0 / 57600.0, E3 = -71.0 / 16695.0,
                    E4 = 71.0 / 1920.0, E5 = -17253.0 / 339200.0,
                    E6 = 22.0 / 525.0, E7 = -1.0 / 40.0;
/* Dense-output coefficients of dopri5.f (Hairer; d2 = 0). */
static const double D1 = -12715105075.0 / 11282082432.0,
                    D3 = 87487479700.0 / 32700410799.0,
                    D4 = -10690763975.0 / 1880347072.0,
                    D5 = 701980252875.0 / 199316789632.0,
                    D6 = -1453857185.0 / 822651844.0,
                    D7 = 69997945.0 / 29380423.0;

/* Derivative calls per attempted step (stage 1 is the previous stage 7). */
#define EVALS_PER_STEP 6

/* 1 if v[0..n-1] are all finite: x * 0 is +-0 for finite x, NaN otherwise. */
static int all_finite(const double *v, int n)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; i++)
        s += v[i] * 0.0;
    return s == 0.0;
}

static int finite_pos(double x)
{
    return isfinite(x) && x > 0.0;
}

/* One derivative call, counted; 0 on success, 1 on failure or non-finite. */
static int eval(gait_ode *ode, gait_ode_fn f, void *user, double t,
                const double *y, double *dydt)
{
    ode->evals++;
    if (f(t, y, dydt, user) != 0)
        return 1;
    return !all_finite(dydt, ode->n);
}

void gait_ode_options_default(gait_ode_options *opt)
{
    if (!opt)
        return;
    memset(opt, 0, sizeof *opt);
    opt->rtol = 1e-6;
    opt->atol = 1e-9;
    opt->h_init = 1e-3;
    opt->h_min = 1e-12;
    opt->h_max = 1e300;
    opt->safety = 0.9;
    opt->fac_min = 0.2;
    opt->fac_max = 5.0;
    opt->beta = 0.04;
    opt->max_steps = 10000000L;
    opt->max_evals = 100000000L;
}

int gait_ode_init(gait_ode *ode, const gait_ode_options *opt, int n, double t0,
                  const double *y0, gait_ode_fn f, void *user)
{
    gait_ode_options o;
    double y[GAIT_ODE_MAXDIM];
    int i;

    if (!ode || !opt || !y0 || !f || n < 1 || n > GAIT_ODE_MAXDIM ||
        !isfinite(t0))
        return GAIT_EINVAL;
    if (!finite_pos(opt->rtol) || !finite_pos(opt->atol) ||
        !finite_pos(opt->h_init) || !finite_pos(opt->h_min) ||
        !finite_pos(opt->h_max) || !(opt->h_min <= opt->h_max) ||
        !(opt->safety > 0.0 && opt->safety < 1.0) ||
        !(opt->fac_min > 0.0 && opt->fac_min < 1.0) ||
        !(opt->fac_max > 1.0) || !isfinite(opt->fac_max) ||
        !(opt->beta >= 0.0 && opt->beta <= 0.2) ||
        opt->max_steps < 1 || opt->max_evals < 1)
        return GAIT_EINVAL;
    for (i = 0; i < n; i++)
        if (!(opt->atol_scale[i] >= 0.0) || !isfinite(opt->atol_scale[i]) ||
            !isfinite(y0[i]))
            return GAIT_EINVAL;

    /* Copy first: opt or y0 may point into *ode (re-initialisation). */
    o = *opt;
    memcpy(y, y0, (size_t)n * sizeof y[0]);
    memset(ode, 0, sizeof *ode);
    ode->opt = o;
    ode->n = n;
    ode->t = t0;
    ode->t_prev = t0;
    ode->h = fmin(fmax(o.h_init, o.h_min), o.h_max);
    memcpy(ode->y, y, (size_t)n * sizeof y[0]);
    memcpy(ode->dense[0], y, (size_t)n * sizeof y[0]);
    if (eval(ode, f, user, t0, ode->y, ode->f)) {
        /* No valid f(t0, y0): poison it so that a later gait_ode_step
         * cannot succeed (it ends in GAIT_ENONFINITE at t0). */
        for (i = 0; i < n; i++)
            ode->f[i] = NAN;
        return GAIT_ENONFINITE;
    }
    return GAIT_OK;
}

int gait_ode_step(gait_ode *ode, gait_ode_fn f, void *user, double t_end)
{
    double k2[GAIT_ODE_MAXDIM], k3[GAIT_ODE_MAXDIM], k4[GAIT_ODE_MAXDIM],
        k5[GAIT_ODE_MAXDIM], k6[GAIT_ODE_MAXDIM], k7[GAIT_ODE_MAXDIM],
        yt[GAIT_ODE_MAXDIM], yn[GAIT_ODE_MAXDIM];
    const gait_ode_options *o;
    const double *k1, *y;
    double h_prop;
    int n, i;

    if (!ode || !f || isnan(t_end) || ode->n < 1 || ode->n > GAIT_ODE_MAXDIM)
        return GAIT_EINVAL;
    if (!(t_end > ode->t))
        return GAIT_EDONE;
    n = ode->n;
    o = &ode->opt;
    y = ode->y;
    k1 = ode->f;
    /* The unclipped proposal; re-clamped in case the caller edited ode->h. */
    h_prop = fmin(fmax(ode->h, o->h_min), o->h_max);

    for (;;) {
        double t = ode->t, h = h_prop, t_new, err, fac_raw, sum = 0.0,
               emax = -1.0;
        int clipped = 0, imax = 0;

        if (ode->steps + ode->rejected >= o->max_steps)
            return GAIT_EMAXSTEPS;
        if (ode->evals > o->max_evals - EVALS_PER_STEP)
            return GAIT_EMAXEVALS;

        t_new = t + h;
        if (t_new >= t_end) {
            h = t_end - t; /* land exactly on t_end */
            t_new = t_end;
            clipped = 1;
        } else if (t_new <= t) {
            return GAIT_EHMIN; /* h below the resolution of t */
        }

        for (i = 0; i < n; i++)
            yt[i] = y[i] + h * (A21 * k1[i]);
        if (eval(ode, f, user, t + C2 * h, yt, k2))
            goto failed;
        for (i = 0; i < n; i++)
            yt[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
        if (eval(ode, f, user, t + C3 * h, yt, k3))
            goto failed;
        for (i = 0; i < n; i++)
            yt[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
        if (eval(ode, f, user, t + C4 * h, yt, k4))
            goto failed;
        for (i = 0; i < n; i++)
            yt[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] +
                                A54 * k4[i]);
        if (eval(ode, f, user, t + C5 * h, yt, k5))
            goto failed;
        for (i = 0; i < n; i++)
            yt[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] +
                                A64 * k4[i] + A65 * k5[i]);
        if (eval(ode, f, user, t_new, yt, k6))
            goto failed;
        for (i = 0; i < n; i++)
            yn[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] +
                                A75 * k5[i] + A76 * k6[i]);
        if (!all_finite(yn, n))
            goto failed;
        if (eval(ode, f, user, t_new, yn, k7))
            goto failed;

        /* Mixed error norm: RMS of e_i / (atol_i + rtol max(|y_i|, |yn_i|)). */
        for (i = 0; i < n; i++) {
            double atol = o->atol_scale[i] != 0.0 ? o->atol_scale[i] : o->atol;
            double sc = atol + o->rtol * fmax(fabs(y[i]), fabs(yn[i]));
            double e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] +
                            E5 * k5[i] + E6 * k6[i] + E7 * k7[i]) / sc;
            sum += e * e;
            if (fabs(e) > emax) {
                emax = fabs(e);
                imax = i;
            }
        }
        err = sqrt(sum / n);
        if (!isfinite(err))
            goto failed;
        /* PI step-size control (Hairer & Wanner's dopri5, "Lund stabilisation"):
         * fac = safety err^-(1/5 - 3/4 beta) err_old^beta, with err_old the
         * norm of the last accepted step (floored at 1e-4, as dopri5). */
        fac_raw = err > 0.0 ? o->safety * gaitF_pow(err, -(0.2 - 0.75 * o->beta)) : HUGE_VAL;

        if (err <= 1.0) {
            double fac = fmin(o->fac_max,
                              fmax(o->fac_min, fac_raw * gaitF_pow(fmax(ode->err_last, 1e-4), o->beta)));
            double h_new;
            if (ode->rejected_last)
                fac = fmin(fac, 1.0); /* no growth right after a rejection */
            h_new = h * fac;
            /* A step shortened to land on t_end says nothing against the
             * unclipped proposal: keep that unless even the short step asks
             * to shrink (fac < 1). */
            if (clipped && fac >= 1.0 && h_new < h_prop)
                h_new = h_prop;
            h_new = fmin(fmax(h_new, o->h_min), o->h_max);

            /* Accept: dense coefficients (dopri5 rcont1..5), then state. */
            for (i = 0; i < n; i++) {
                double yd = yn[i] - y[i];
                double bs = h * k1[i] - yd;
                ode->dense[0][i] = y[i];
                ode->dense[1][i] = yd;
                ode->dense[2][i] = bs;
                ode->dense[3][i] = yd - h * k7[i] - bs;
                ode->dense[4][i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] +
                                        D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
            }
            memcpy(ode->y, yn, (size_t)n * sizeof yn[0]);
            memcpy(ode->f, k7, (size_t)n * sizeof k7[0]);
            ode->t_prev = t;
            ode->t = t_new;
            ode->h = h_new;
            ode->steps++;
            ode->rejected_last = 0;
            ode->err_last = err;
            ode->err_index = imax;
            return GAIT_OK;
        }

        /* Rejected on the error estimate: y, f, t untouched. */
        ode->rejected++;
        ode->rejected_last = 1;
        if (h <= o->h_min)
            return GAIT_EHMIN;
        h_prop = fmax(h * fmax(o->fac_min, fac_raw), o->h_min);
        ode->h = h_prop;
        continue;

    failed:
        /* A stage failed or was non-finite: rejected, shrink by fac_min. */
        ode->rejected++;
        ode->rejected_last = 1;
        if (h <= o->h_min)
            return GAIT_ENONFINITE;
        h_prop = fmax(h * o->fac_min, o->h_min);
        ode->h = h_prop;
    }
}

void gait_ode_dense(const gait_ode *ode, double t, double *y)
{
    double span, theta, theta1;
    int n, i;

    if (!ode || !y || ode->n < 1 || ode->n > GAIT_ODE_MAXDIM)
        return;
    n = ode->n;
    span = ode->t - ode->t_prev;
    if (t == ode->t || span == 0.0) {
        memcpy(y, ode->y, (size_t)n * sizeof y[0]);
        return;
    }
    if (t == ode->t_prev) {
        memcpy(y, ode->dense[0], (size_t)n * sizeof y[0]);
        return;
    }
    theta = (t - ode->t_prev) / span;
    theta1 = 1.0 - theta;
    for (i = 0; i < n; i++)
        y[i] = ode->dense[0][i] +
               theta * (ode->dense[1][i] +
                        theta1 * (ode->dense[2][i] +
                                  theta * (ode->dense[3][i] +
                                           theta1 * ode->dense[4][i])));
}
