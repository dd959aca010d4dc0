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
#include <stdint.h>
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

/* 1 if v[0..n-1] are all finite, from the bits (as gaitF_isfinite): no
 * floating-point operation, so no FE_INVALID for an infinite or NaN stage
 * (a host may trap it). The exponent field plus one carries into the sign
 * bit only when it is all ones; an OR over the components, which the
 * compiler can vectorise, keeps that bit. */
static int all_finite(const double *v, int n)
{
    const uint64_t exponent = UINT64_C(0x7ff0000000000000), one = UINT64_C(0x0010000000000000);
    uint64_t bits, acc = 0;
    int i;
    for (i = 0; i < n; i++) {
        memcpy(&bits, &v[i], sizeof bits);
        acc |= (bits & exponent) + one;
    }
    return !(acc >> 63);
}

/* Range checks test finiteness first, so a NaN is never compared (an
 * ordered comparison with NaN raises FE_INVALID). */
static int finite_pos(double x)
{
    GAIT_STRICT_FP
    return gaitF_isfinite(x) && x > 0.0;
}

static int finite_in(double x, double lo, double hi)
{
    GAIT_STRICT_FP
    return gaitF_isfinite(x) && x > lo && x < hi;
}

/* 1 if gait_ode_init's arguments are valid (docs/integrator.md). */
static int init_args_ok(const gait_ode *ode, const gait_ode_options *opt, int n, double t0,
                        const double *y0, gait_ode_fn f)
{
    GAIT_STRICT_FP
    int i;
    if (!ode || !opt || !y0 || !f || n < 1 || n > GAIT_ODE_MAXDIM || !gaitF_isfinite(t0))
        return 0;
    if (!finite_pos(opt->rtol) || !finite_pos(opt->atol) ||
        !finite_pos(opt->h_init) || !finite_pos(opt->h_min) ||
        !finite_pos(opt->h_max) || !(opt->h_min <= opt->h_max) ||
        !finite_in(opt->safety, 0.0, 1.0) || !finite_in(opt->fac_min, 0.0, 1.0) ||
        !finite_pos(opt->fac_max) || !(opt->fac_max > 1.0) ||
        !gaitF_isfinite(opt->beta) || !(opt->beta >= 0.0 && opt->beta <= 0.2) ||
        opt->max_steps < 1 || opt->max_evals < 1 ||
        (opt->method != GAIT_ODE_DOPRI5 && opt->method != GAIT_ODE_RKC) ||
        opt->rkc_max_stages < 0 || opt->rkc_max_stages == 1 ||
        opt->rkc_max_stages > 1000)
        return 0;
    for (i = 0; i < n; i++)
        if (!gaitF_isfinite(opt->atol_scale[i]) || !(opt->atol_scale[i] >= 0.0) ||
            !gaitF_isfinite(y0[i]))
            return 0;
    return 1;
}

/* gait_ode_step's argument check: GAIT_OK to step, else its status. A
 * non-finite t_end, or a span that overflows, would make a stage time or
 * the step infinite: refused before f is called. */
static int step_args(const gait_ode *ode, gait_ode_fn f, double t_end)
{
    GAIT_STRICT_FP
    if (!ode || !f || !gaitF_isfinite(t_end) || ode->n < 1 || ode->n > GAIT_ODE_MAXDIM)
        return GAIT_EINVAL;
    if (!(t_end > ode->t))
        return GAIT_EDONE;
    if (!gaitF_isfinite(t_end - ode->t))
        return GAIT_EINVAL;
    return GAIT_OK;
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

    if (!init_args_ok(ode, opt, n, t0, y0, f))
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

static int rkc_step(gait_ode *ode, gait_ode_fn f, void *user, double t_end);

/* Weight of component i in the mixed error norm: atol_i + rtol max(|y|, |yn|). */
static double err_weight(const gait_ode_options *o, int i, double y, double yn)
{
    double atol = o->atol_scale[i] != 0.0 ? o->atol_scale[i] : o->atol;
    return atol + o->rtol * fmax(fabs(y), fabs(yn));
}

/* The step after an accepted step h with growth factor fac (already clamped
 * to [fac_min, fac_max]): no growth right after a rejection; a step shortened
 * to land on t_end says nothing against the unclipped proposal h_prop, so
 * keep that unless even the short step asks to shrink (fac < 1). */
static double next_step(const gait_ode *ode, double h, double fac, int clipped, double h_prop)
{
    const gait_ode_options *o = &ode->opt;
    double h_new;
    if (ode->rejected_last)
        fac = fmin(fac, 1.0);
    h_new = h * fac;
    if (clipped && fac >= 1.0 && h_new < h_prop)
        h_new = h_prop;
    return fmin(fmax(h_new, o->h_min), o->h_max);
}

/* Accepts the step (t, ode->y) -> (t_new, yn) with end slope f1: the cubic
 * Hermite dense coefficients dense[0..3] (DOPRI5's form; dense[4] is the
 * method's own, zero here), then the new state and counters. */
static void accept_step(gait_ode *ode, double t, double t_new, double h, const double *yn,
                        const double *f1, double h_new, double err, int imax)
{
    int n = ode->n, i;
    for (i = 0; i < n; i++) {
        double yd = yn[i] - ode->y[i];
        double bs = h * ode->f[i] - yd;
        ode->dense[0][i] = ode->y[i];
        ode->dense[1][i] = yd;
        ode->dense[2][i] = bs;
        ode->dense[3][i] = yd - h * f1[i] - bs;
        ode->dense[4][i] = 0.0;
    }
    memcpy(ode->y, yn, (size_t)n * sizeof yn[0]);
    memcpy(ode->f, f1, (size_t)n * sizeof f1[0]);
    ode->t_prev = t;
    ode->t = t_new;
    ode->h = h_new;
    ode->steps++;
    ode->rejected_last = 0;
    ode->err_last = err;
    ode->err_index = imax;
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

    if ((i = step_args(ode, f, t_end)) != GAIT_OK)
        return i;
    if (ode->opt.method == GAIT_ODE_RKC)
        return rkc_step(ode, f, user, t_end);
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
            double sc = err_weight(o, i, y[i], yn[i]);
            double e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] +
                            E5 * k5[i] + E6 * k6[i] + E7 * k7[i]) / sc;
            sum += e * e;
            if (fabs(e) > emax) {
                emax = fabs(e);
                imax = i;
            }
        }
        err = sqrt(sum / n);
        if (!gaitF_isfinite(err))
            goto failed;
        /* PI step-size control (Hairer & Wanner's dopri5, "Lund stabilisation"):
         * fac = safety err^-(1/5 - 3/4 beta) err_old^beta, with err_old the
         * norm of the last accepted step (floored at 1e-4, as dopri5). */
        fac_raw = err > 0.0 ? o->safety * gaitF_pow(err, -(0.2 - 0.75 * o->beta)) : HUGE_VAL;

        if (err <= 1.0) {
            double fac = fmin(o->fac_max,
                              fmax(o->fac_min, fac_raw * gaitF_pow(fmax(ode->err_last, 1e-4), o->beta)));
            double h_new = next_step(ode, h, fac, clipped, h_prop);
            /* Accept: dense coefficients (dopri5 rcont1..5: the Hermite
             * part, then its fifth coefficient), then state. */
            for (i = 0; i < n; i++)
                yt[i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] +
                             D7 * k7[i]);
            accept_step(ode, t, t_new, h, yn, k7, h_new, err, imax);
            memcpy(ode->dense[4], yt, (size_t)n * sizeof yt[0]);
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

int gait_ode_dense(const gait_ode *ode, double t, double *y)
{
    double span, theta, theta1;
    int n, i;

    if (!ode || !y || ode->n < 1 || ode->n > GAIT_ODE_MAXDIM || !gaitF_isfinite(t))
        return GAIT_EINVAL;
    if (t < ode->t_prev || t > ode->t)
        return GAIT_ETIME;
    n = ode->n;
    span = ode->t - ode->t_prev;
    if (t == ode->t || span == 0.0) {
        memcpy(y, ode->y, (size_t)n * sizeof y[0]);
        return GAIT_OK;
    }
    if (t == ode->t_prev) {
        memcpy(y, ode->dense[0], (size_t)n * sizeof y[0]);
        return GAIT_OK;
    }
    theta = (t - ode->t_prev) / span;
    theta1 = 1.0 - theta;
    for (i = 0; i < n; i++)
        y[i] = ode->dense[0][i] +
               theta * (ode->dense[1][i] +
                        theta1 * (ode->dense[2][i] +
                                  theta * (ode->dense[3][i] +
                                           theta1 * ode->dense[4][i])));
    return GAIT_OK;
}

/* ------------------------------------------------------------------ RKC */

/*
 * Runge-Kutta-Chebyshev, second order: B. P. Sommeijer, L. F. Shampine &
 * J. G. Verwer (1997), "RKC: an explicit solver for parabolic PDEs",
 * J. Comp. Appl. Math. 88:315-326, and its Fortran code rkc.f (stage
 * recursion, damping eps = 2/13, error estimate, step control, the
 * nonlinear power iteration for the spectral radius). An s-stage step is
 * stable for h rho <= 0.65 s^2 (about), so s grows with sqrt(h rho): for a few
 * large real negative eigenvalues on top of a smooth motion the step is set by
 * accuracy, not stability. Dense output is the cubic Hermite interpolant of the
 * step's end values and slopes (the slope at the new point is computed anyway,
 * for the error estimate, and reused as the next step's first stage).
 */

#define RKC_DEFAULT_MAX_STAGES 200
#define RKC_RHO_EVERY 25      /* accepted steps between spectral-radius estimates */
#define RKC_RHO_MAXITER 50    /* power-iteration limit */

/* Euclidean norm. */
static double norm2(const double *v, int n)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; i++)
        s += v[i] * v[i];
    return sqrt(s);
}

/* Spectral radius of df/dy at (t, y) by the nonlinear power iteration of
 * rkc.f (rkcrho): v <- y + dy (f(y+dv) - f(y)) / |...|, with |dv| = sqrt(eps)
 * |y|. Starts from ode->v (the previous direction) and stores the new one.
 * Returns 0 on success (ode->rho set), 1 if an evaluation failed. A non-
 * converged iteration still gives its last (1.2 x) estimate. */
static int rkc_rho(gait_ode *ode, gait_ode_fn f, void *user)
{
    const double uround = 2.220446049250313e-16, sqrtu = 1.4901161193847656e-08;
    double v[GAIT_ODE_MAXDIM], fv[GAIT_ODE_MAXDIM], fn[GAIT_ODE_MAXDIM];
    double ynrm, vnrm, dynrm, sigma = 0.0, sigmal;
    int n = ode->n, i, iter;
    const double *y = ode->y;

    /* f at (t, y) afresh, not the stored ode->f: a caller whose f has
     * discrete state (the walker's gait phases) may have changed it since
     * the step ended, and a stale slope would look like a huge eigenvalue */
    ode->rho_evals++;
    if (eval(ode, f, user, ode->t, y, fn))
        return 1;

    ynrm = norm2(y, n);
    vnrm = norm2(ode->v, n);
    if (ynrm != 0.0 && vnrm != 0.0) {
        dynrm = ynrm * sqrtu;
        for (i = 0; i < n; i++) v[i] = y[i] + ode->v[i] * (dynrm / vnrm);
    } else if (ynrm != 0.0) {
        dynrm = ynrm * sqrtu;
        /* no direction yet: y's own direction plus a fixed alternating
         * pattern, so that no component is missed */
        for (i = 0; i < n; i++) v[i] = y[i] + (y[i] + (i % 2 ? -ynrm : ynrm) / n) * sqrtu;
        dynrm = 0.0;
        for (i = 0; i < n; i++) dynrm += (v[i] - y[i]) * (v[i] - y[i]);
        dynrm = sqrt(dynrm);
    } else {
        dynrm = uround;
        for (i = 0; i < n; i++) v[i] = dynrm / sqrt((double)n);
    }
    for (iter = 1; iter <= RKC_RHO_MAXITER; iter++) {
        double dfnrm;
        ode->rho_evals++;
        if (eval(ode, f, user, ode->t, v, fv))
            return 1;
        for (i = 0; i < n; i++) fv[i] -= fn[i];
        dfnrm = norm2(fv, n);
        sigmal = sigma;
        sigma = dfnrm / dynrm;
        ode->rho = 1.2 * sigma;
        if (iter >= 2 && fabs(sigma - sigmal) <= fmax(sigma, 1e-300) * 0.01)
            break;
        if (dfnrm != 0.0) {
            for (i = 0; i < n; i++) v[i] = y[i] + fv[i] * (dynrm / dfnrm);
        } else { /* f did not change: nudge one component */
            i = iter % n;
            v[i] = y[i] + (v[i] - y[i] != 0.0 ? -(v[i] - y[i]) : dynrm);
        }
    }
    for (i = 0; i < n; i++) ode->v[i] = v[i] - y[i];
    if (!gaitF_isfinite(ode->rho))
        return 1;
    ode->rho_age = 0;
    return 0;
}

/* Number of stages for step h: the smallest s >= 2 with stability interval
 * covering h rho (rkc.f: s = 1 + sqrt(1 + 1.54 h rho)). */
static int rkc_stages(double h, double rho, int smax)
{
    double s = 1.0 + sqrt(1.0 + 1.54 * h * rho);
    if (!(s < (double)smax)) return smax;
    return s < 2.0 ? 2 : (int)s;
}

/* One RKC attempt of s stages from (t, y) with slope fn: writes the new
 * state into yn. Returns 1 if a stage failed. */
static int rkc_attempt(gait_ode *ode, gait_ode_fn f, void *user, double h, int s,
                       double *yn)
{
    double yjm1[GAIT_ODE_MAXDIM], yjm2[GAIT_ODE_MAXDIM], fj[GAIT_ODE_MAXDIM];
    const double *y = ode->y, *fn = ode->f;
    double w0, w1, temp1, temp2, arg, bjm1, bjm2, mus, thjm1, thjm2, zjm1, zjm2,
        dzjm1, dzjm2, d2zjm1, d2zjm2;
    double t = ode->t;
    int n = ode->n, i, j;

    w0 = 1.0 + 2.0 / (13.0 * (double)s * (double)s);
    temp1 = w0 * w0 - 1.0;
    temp2 = sqrt(temp1);
    /* the library's own exp and log (same bits on every platform) */
    arg = (double)s * gaitF_log(w0 + temp2);
    {
        double ea = gaitF_exp(arg), sh = 0.5 * (ea - 1.0 / ea), ch = 0.5 * (ea + 1.0 / ea);
        w1 = sh * temp1 / (ch * (double)s * temp2 - w0 * sh);
    }
    bjm1 = 1.0 / ((2.0 * w0) * (2.0 * w0));
    bjm2 = bjm1;
    /* stage 1 */
    mus = w1 * bjm1;
    for (i = 0; i < n; i++) {
        yjm2[i] = y[i];
        yjm1[i] = y[i] + h * mus * fn[i];
    }
    thjm2 = 0.0;
    thjm1 = mus;
    zjm1 = w0;
    zjm2 = 1.0;
    dzjm1 = 1.0;
    dzjm2 = 0.0;
    d2zjm1 = 0.0;
    d2zjm2 = 0.0;
    /* stages 2..s: three-term Chebyshev recursion */
    for (j = 2; j <= s; j++) {
        double zj = 2.0 * w0 * zjm1 - zjm2;
        double dzj = 2.0 * w0 * dzjm1 - dzjm2 + 2.0 * zjm1;
        double d2zj = 2.0 * w0 * d2zjm1 - d2zjm2 + 4.0 * dzjm1;
        double bj = d2zj / (dzj * dzj);
        double ajm1 = 1.0 - zjm1 * bjm1;
        double mu = 2.0 * w0 * bj / bjm1;
        double nu = -bj / bjm2;
        double thj;
        mus = mu * w1 / w0;
        if (eval(ode, f, user, t + h * thjm1, yjm1, fj))
            return 1;
        for (i = 0; i < n; i++) {
            double yj = mu * yjm1[i] + nu * yjm2[i] + (1.0 - mu - nu) * y[i] +
                        h * mus * (fj[i] - ajm1 * fn[i]);
            yjm2[i] = yjm1[i];
            yjm1[i] = yj;
        }
        thj = mu * thjm1 + nu * thjm2 + mus * (1.0 - ajm1);
        thjm2 = thjm1;
        thjm1 = thj;
        bjm2 = bjm1;
        bjm1 = bj;
        zjm2 = zjm1;
        zjm1 = zj;
        dzjm2 = dzjm1;
        dzjm1 = dzj;
        d2zjm2 = d2zjm1;
        d2zjm1 = d2zj;
    }
    memcpy(yn, yjm1, (size_t)n * sizeof yn[0]);
    return !all_finite(yn, n);
}

static int rkc_step(gait_ode *ode, gait_ode_fn f, void *user, double t_end)
{
    double yn[GAIT_ODE_MAXDIM], fnew[GAIT_ODE_MAXDIM];
    const gait_ode_options *o = &ode->opt;
    int smax = o->rkc_max_stages ? o->rkc_max_stages : RKC_DEFAULT_MAX_STAGES;
    int n = ode->n, i, estimated = 0;
    double h_prop = fmin(fmax(ode->h, o->h_min), o->h_max);

    for (;;) {
        double t = ode->t, h = h_prop, t_new, err, sum = 0.0, emax = -1.0, fac;
        int clipped = 0, imax = 0, s;

        if (ode->steps + ode->rejected >= o->max_steps)
            return GAIT_EMAXSTEPS;
        /* spectral radius: at the start, every RKC_RHO_EVERY steps, and once
         * per step after a rejection (rkc.f) */
        if (ode->rho == 0.0 || ode->rho_age >= RKC_RHO_EVERY || (ode->rejected_last && !estimated)) {
            estimated = 1;
            if (ode->evals > o->max_evals - RKC_RHO_MAXITER - 1)
                return GAIT_EMAXEVALS;
            if (rkc_rho(ode, f, user))
                return GAIT_ENONFINITE;
        }
        /* the step may not need more than smax stages */
        if (1.54 * h * ode->rho > (double)(smax - 1) * (double)(smax - 1) - 1.0)
            h = fmax(((double)(smax - 1) * (double)(smax - 1) - 1.0) / (1.54 * ode->rho), o->h_min);
        t_new = t + h;
        if (t_new >= t_end) {
            h = t_end - t;
            t_new = t_end;
            clipped = 1;
        } else if (t_new <= t) {
            return GAIT_EHMIN;
        }
        s = rkc_stages(h, ode->rho, smax);
        ode->stages = s;
        if (ode->evals > o->max_evals - s)
            return GAIT_EMAXEVALS;
        if (rkc_attempt(ode, f, user, h, s, yn) || eval(ode, f, user, t_new, yn, fnew))
            goto failed;

        /* error estimate of rkc.f: (12 (y - yn) + 6 h (f + fnew)) / 15, in the
         * mixed norm of DOPRI5 */
        for (i = 0; i < n; i++) {
            double sc = err_weight(o, i, ode->y[i], yn[i]);
            double e = (0.8 * (ode->y[i] - yn[i]) + 0.4 * h * (ode->f[i] + fnew[i])) / sc;
            sum += e * e;
            if (fabs(e) > emax) {
                emax = fabs(e);
                imax = i;
            }
        }
        err = sqrt(sum / n);
        if (!gaitF_isfinite(err))
            goto failed;

        if (err <= 1.0) {
            /* rkc.f's controller: the first step by err alone, later steps
             * with the previous step and error (a PI-type rule) */
            if (err == 0.0)
                fac = o->fac_max;
            else if (ode->h_last > 0.0 && ode->err_last > 0.0)
                fac = o->safety * (h / ode->h_last) * gaitF_pow(ode->err_last, 1.0 / 3.0) / gaitF_pow(err, 2.0 / 3.0);
            else
                fac = o->safety / gaitF_pow(err, 1.0 / 3.0);
            fac = fmin(o->fac_max, fmax(o->fac_min, fac));
            /* dense output: the cubic Hermite interpolant */
            accept_step(ode, t, t_new, h, yn, fnew, next_step(ode, h, fac, clipped, h_prop), err, imax);
            ode->h_last = h;
            ode->rho_age++;
            return GAIT_OK;
        }

        ode->rejected++;
        ode->rejected_last = 1;
        if (h <= o->h_min)
            return GAIT_EHMIN;
        h_prop = fmax(h * fmax(o->fac_min, o->safety / gaitF_pow(err, 1.0 / 3.0)), o->h_min);
        ode->h = h_prop;
        continue;

    failed:
        ode->rejected++;
        ode->rejected_last = 1;
        if (h <= o->h_min)
            return GAIT_ENONFINITE;
        h_prop = fmax(h * o->fac_min, o->h_min);
        ode->h = h_prop;
    }
}
