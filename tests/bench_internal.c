/*
 * bench_internal.c - sections 4 and 5 of `make bench`: the stiffness of the
 * right-hand side and where its time goes, piece by piece. These time the
 * library's internal functions (src/gait_internal.h), so they live in tests/
 * (only src/ and tests/ include that header) and must be linked with a
 * libgait.a built from the same sources; examples/bench.c prints the other
 * sections through gait.h. docs/performance.md explains every figure.
 *
 *   4. stiffness: eigenvalues of a finite-difference Jacobian of the
 *      right-hand side at states sampled over one stride, and the step-size
 *      bound they impose on Dormand-Prince 5(4);
 *   5. where the time goes: ns per call of each piece of the right-hand side,
 *      and the evaluation's split into derivative calls and bookkeeping.
 *
 * Options: --quick (smoke run: 1 s simulated, no stiffness analysis),
 * --runs N (timed evaluations for the split, default 7).
 */
#define _POSIX_C_SOURCE 200809L

#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/gait_internal.h"
#include "../examples/benchkit.h"

#define MAX_SNAP 64             /* sampled states */
#define SNAP_DT 0.05            /* s, sampling interval along the stride */
#define STRIDE_AFTER 2.0        /* s, first right heel strike looked for */
#define STRIDE_FALLBACK 5.0     /* s, sample by time if no heel strike by then */

/* A recorded state: the simulation there (for the controller's history) and
 * the inputs of each right-hand-side piece, for the stiffness analysis and
 * the timing loops. */
typedef struct snap {
    gait_sim *sim;
    double t, y[NS];
    double h_last;               /* s, the accepted step that ended here */
    int touch[2];
    gaitK_kin kin;
    gaitM_joints jnt;
    double tau[GAIT_NQ], fext[GAIT_NBODY][3];
} snap;

/* The states sampled along one stride of the recorded run. */
typedef struct snap_record {
    snap snaps[MAX_SNAP];
    int nsnap;
    double stride_t0, stride_t1; /* s, sampled window; t1 < 0 if not closed */
    int by_time;                 /* no heel strike found: sampled by time */
    int quick;
    double next;                 /* s, time of the next sample */
} snap_record;

/* Generalized forces and external loads exactly as gaitE_rhs_eval builds them. */
static void fill_inputs(snap *s)
{
    const gait_model *m = &s->sim->model;
    gaitE_eval_out o;
    int i, L, a;
    gaitE_rhs_eval(s->sim, s->t, s->y, &o);
    s->kin = o.kin;
    s->jnt = o.jnt;
    memset(s->fext, 0, sizeof s->fext);
    {
        double f[GAIT_NSPHERE][2], pt[GAIT_NSPHERE][2], fw[GAIT_NSPHERE][2];
        gaitC_contact(m, &s->kin, f, pt, fw);
        for (i = 0; i < GAIT_NSPHERE; i++) {
            int b = m->point_body[m->sphere_point[i]];
            double com[2];
            if (f[i][1] <= 0.0) continue;
            gaitK_point(&s->kin, b, m->body_com[b], com, NULL);
            s->fext[b][0] += fw[i][0];
            s->fext[b][1] += fw[i][1];
            s->fext[b][2] += (pt[i][0] - com[0]) * fw[i][1] - (pt[i][1] - com[1]) * fw[i][0];
        }
    }
    for (i = 0; i < 3; i++) s->tau[i] = 0.0;
    for (L = 0; L < 2; L++)
        for (a = 0; a < GAIT_NJ; a++)
            s->tau[GAIT_Q_HIP_R + 3 * L + a] = -(o.mus.torque[L][a] + o.limit[L][a]);
}

static void take_snap(snap_record *rec, const gait_sim *sim)
{
    snap *s = &rec->snaps[rec->nsnap++];
    gait_frame f;
    s->sim = xmalloc(sizeof *s->sim);
    *s->sim = *sim;
    s->t = sim->ode.t;
    memcpy(s->y, sim->ode.y, sizeof s->y);
    s->h_last = sim->ode.t - sim->ode.t_prev;
    gait_sim_frame(sim, &f);
    s->touch[0] = f.touch[0];
    s->touch[1] = f.touch[1];
    fill_inputs(s);
}

/* Decides after each step whether to record it: in full mode every SNAP_DT
 * over the first stride (right heel strike to right heel strike) after
 * STRIDE_AFTER, in quick mode every SNAP_DT from the start. */
static void maybe_snap(void *user, const gait_sim *sim, int right_hs)
{
    snap_record *rec = user;
    int quick = rec->quick;
    double *next = &rec->next;
    double t = sim->ode.t;
    if (rec->nsnap >= MAX_SNAP || rec->stride_t1 >= 0.0) return;
    if (rec->stride_t0 < 0.0) {
        if (quick || (t >= STRIDE_AFTER && right_hs) || t >= STRIDE_FALLBACK) {
            rec->stride_t0 = t;
            rec->by_time = !quick && !right_hs;
            *next = quick ? SNAP_DT : t;
        }
        if (rec->stride_t0 < 0.0) return;
    } else if (!quick && (right_hs || (rec->by_time && t - rec->stride_t0 > 1.2))) {
        rec->stride_t1 = t;
        return;
    }
    if (t >= *next) {
        take_snap(rec, sim);
        *next += SNAP_DT;
    }
}

/* ===================================================== 4. stiffness */

/* DOPRI5 stability polynomial R(z) (Hairer & Wanner II, sec. IV.2). */
static double complex dopri_R(double complex z)
{
    return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6 + z * (1.0 / 24 + z * (1.0 / 120 + z / 600)))));
}

/* First r > 0 with |R(r e^{i theta})| > 1 (scan, then bisection). */
static double stability_radius(double theta)
{
    double complex d = cexp(I * theta);
    double lo = 0.0, hi = 0.0, r;
    int k;
    for (r = 1e-3; r < 10.0; r += 1e-3)
        if (cabs(dopri_R(r * d)) > 1.0) {
            hi = r;
            lo = r - 1e-3;
            break;
        }
    if (hi == 0.0) return 10.0;
    for (k = 0; k < 60; k++) {
        double mid = 0.5 * (lo + hi);
        if (cabs(dopri_R(mid * d)) > 1.0) hi = mid;
        else lo = mid;
    }
    return lo;
}

/* Balancing (Parlett & Reinsch 1969; EISPACK balanc), 1-based a[1..n][1..n]. */
static void balance(double a[][NS + 1], int n)
{
    int done = 0, i, j;
    while (!done) {
        done = 1;
        for (i = 1; i <= n; i++) {
            double r = 0.0, c = 0.0, f = 1.0, g, s;
            for (j = 1; j <= n; j++)
                if (j != i) {
                    c += fabs(a[j][i]);
                    r += fabs(a[i][j]);
                }
            if (c == 0.0 || r == 0.0) continue;
            s = c + r;
            for (g = r / 2.0; c < g; c *= 4.0) f *= 2.0;
            for (g = r * 2.0; c > g; c /= 4.0) f /= 2.0;
            if ((c + r) / f < 0.95 * s) {
                done = 0;
                for (j = 1; j <= n; j++) a[i][j] /= f;
                for (j = 1; j <= n; j++) a[j][i] *= f;
            }
        }
    }
}

/* Reduction to upper Hessenberg form by stabilised elementary similarity
 * transformations (EISPACK elmhes); the multipliers are then cleared. */
static void hessenberg(double a[][NS + 1], int n)
{
    int m, i, j;
    for (m = 2; m < n; m++) {
        double x = 0.0, y;
        int piv = m;
        for (j = m; j <= n; j++)
            if (fabs(a[j][m - 1]) > fabs(x)) {
                x = a[j][m - 1];
                piv = j;
            }
        if (piv != m) {
            for (j = m - 1; j <= n; j++) { y = a[piv][j]; a[piv][j] = a[m][j]; a[m][j] = y; }
            for (j = 1; j <= n; j++) { y = a[j][piv]; a[j][piv] = a[j][m]; a[j][m] = y; }
        }
        if (x == 0.0) continue;
        for (i = m + 1; i <= n; i++) {
            y = a[i][m - 1];
            if (y == 0.0) continue;
            y /= x;
            a[i][m - 1] = 0.0;
            for (j = m; j <= n; j++) a[i][j] -= y * a[m][j];
            for (j = 1; j <= n; j++) a[j][m] += y * a[j][i];
        }
    }
}

/* One Francis double-shift QR sweep on rows/columns l..nn (EISPACK hqr).
 * x, y, w define the shifts. */
static void francis_sweep(double a[][NS + 1], int l, int nn, double x, double y, double w)
{
    double p = 0.0, q = 0.0, r = 0.0, s, z, u, v;
    int m, i, j, k;
    for (m = nn - 2; m >= l; m--) { /* look for two small subdiagonals */
        z = a[m][m];
        r = x - z;
        s = y - z;
        p = (r * s - w) / a[m + 1][m] + a[m][m + 1];
        q = a[m + 1][m + 1] - z - r - s;
        r = a[m + 2][m + 1];
        s = fabs(p) + fabs(q) + fabs(r);
        p /= s;
        q /= s;
        r /= s;
        if (m == l) break;
        u = fabs(a[m][m - 1]) * (fabs(q) + fabs(r));
        v = fabs(p) * (fabs(a[m - 1][m - 1]) + fabs(z) + fabs(a[m + 1][m + 1]));
        if (u <= DBL_EPSILON * v) break;
    }
    for (i = m + 2; i <= nn; i++) {
        a[i][i - 2] = 0.0;
        if (i != m + 2) a[i][i - 3] = 0.0;
    }
    for (k = m; k <= nn - 1; k++) { /* chase the bulge with 3x3 reflectors */
        if (k != m) {
            p = a[k][k - 1];
            q = a[k + 1][k - 1];
            r = k != nn - 1 ? a[k + 2][k - 1] : 0.0;
            x = fabs(p) + fabs(q) + fabs(r);
            if (x != 0.0) {
                p /= x;
                q /= x;
                r /= x;
            }
        }
        s = sqrt(p * p + q * q + r * r);
        if (p < 0.0) s = -s;
        if (s == 0.0) continue;
        if (k == m) {
            if (l != m) a[k][k - 1] = -a[k][k - 1];
        } else {
            a[k][k - 1] = -s * x;
        }
        p += s;
        x = p / s;
        y = q / s;
        z = r / s;
        q /= p;
        r /= p;
        for (j = k; j <= nn; j++) {
            p = a[k][j] + q * a[k + 1][j];
            if (k != nn - 1) {
                p += r * a[k + 2][j];
                a[k + 2][j] -= p * z;
            }
            a[k + 1][j] -= p * y;
            a[k][j] -= p * x;
        }
        for (i = l; i <= (nn < k + 3 ? nn : k + 3); i++) {
            p = x * a[i][k] + y * a[i][k + 1];
            if (k != nn - 1) {
                p += z * a[i][k + 2];
                a[i][k + 2] -= p * r;
            }
            a[i][k + 1] -= p * q;
            a[i][k] -= p;
        }
    }
}

/* All eigenvalues of an upper Hessenberg matrix (EISPACK hqr: Francis double
 * shift QR with deflation and exceptional shifts). Returns 0, or -1 if an
 * eigenvalue did not converge in 60 iterations. a is destroyed. */
static int hqr(double a[][NS + 1], int n, double complex *lam)
{
    double anorm = 0.0, t = 0.0;
    int nn = n, i, j, l, its;
    for (i = 1; i <= n; i++)
        for (j = i > 1 ? i - 1 : 1; j <= n; j++) anorm += fabs(a[i][j]);
    while (nn >= 1) {
        its = 0;
        do {
            double x, y, w;
            for (l = nn; l >= 2; l--) { /* a small subdiagonal splits the matrix */
                double s = fabs(a[l - 1][l - 1]) + fabs(a[l][l]);
                if (s == 0.0) s = anorm;
                if (fabs(a[l][l - 1]) <= DBL_EPSILON * s) {
                    a[l][l - 1] = 0.0;
                    break;
                }
            }
            x = a[nn][nn];
            if (l == nn) { /* one root */
                lam[--nn] = x + t;
                continue;
            }
            y = a[nn - 1][nn - 1];
            w = a[nn][nn - 1] * a[nn - 1][nn];
            if (l == nn - 1) { /* two roots of the trailing 2x2 block */
                double p = 0.5 * (y - x), q = p * p + w, z = sqrt(fabs(q));
                x += t;
                if (q >= 0.0) {
                    z = p + (p >= 0.0 ? z : -z);
                    lam[nn - 2] = x + z;
                    lam[nn - 1] = z != 0.0 ? x - w / z : x + z;
                } else {
                    lam[nn - 2] = (x + p) + I * z;
                    lam[nn - 1] = (x + p) - I * z;
                }
                nn -= 2;
                continue;
            }
            if (its == 60) return -1;
            if (its > 0 && its % 10 == 0) { /* exceptional shift */
                double s;
                t += x;
                for (i = 1; i <= nn; i++) a[i][i] -= x;
                s = fabs(a[nn][nn - 1]) + fabs(a[nn - 1][nn - 2]);
                x = y = 0.75 * s;
                w = -0.4375 * s * s;
            }
            its++;
            francis_sweep(a, l, nn, x, y, w);
        } while (l < nn - 1);
    }
    return 0;
}

/* Eigenvector of J for eigenvalue lam by inverse iteration (complex LU with
 * partial pivoting). Returns the relative residual |Jv - lam v| / |J|_F. */
static double eigvec(const double J[NS][NS], double complex lam, double complex *v)
{
    static double complex B[NS][NS];
    double complex w[NS];
    int piv[NS], i, j, k, it;
    double norm = 0.0, res = 0.0, vn;
    for (i = 0; i < NS; i++)
        for (j = 0; j < NS; j++) norm += J[i][j] * J[i][j];
    norm = sqrt(norm);
    for (i = 0; i < NS; i++) {
        for (j = 0; j < NS; j++) B[i][j] = J[i][j];
        B[i][i] -= lam * (1.0 + 1e-12);
    }
    for (k = 0; k < NS; k++) { /* LU, B = P L U in place */
        int p = k;
        for (i = k + 1; i < NS; i++)
            if (cabs(B[i][k]) > cabs(B[p][k])) p = i;
        piv[k] = p;
        for (j = 0; j < NS; j++) { double complex s = B[k][j]; B[k][j] = B[p][j]; B[p][j] = s; }
        if (cabs(B[k][k]) < DBL_EPSILON * norm) B[k][k] = DBL_EPSILON * norm;
        for (i = k + 1; i < NS; i++) {
            B[i][k] /= B[k][k];
            for (j = k + 1; j < NS; j++) B[i][j] -= B[i][k] * B[k][j];
        }
    }
    for (i = 0; i < NS; i++) v[i] = 1.0;
    for (it = 0; it < 4; it++) {
        for (k = 0; k < NS; k++) { double complex s = v[k]; v[k] = v[piv[k]]; v[piv[k]] = s; }
        for (i = 0; i < NS; i++)
            for (j = 0; j < i; j++) v[i] -= B[i][j] * v[j];
        for (i = NS - 1; i >= 0; i--) {
            for (j = i + 1; j < NS; j++) v[i] -= B[i][j] * v[j];
            v[i] /= B[i][i];
        }
        for (vn = 0.0, i = 0; i < NS; i++) vn += creal(v[i] * conj(v[i]));
        for (vn = sqrt(vn), i = 0; i < NS; i++) v[i] /= vn;
    }
    for (i = 0; i < NS; i++) {
        w[i] = -lam * v[i];
        for (j = 0; j < NS; j++) w[i] += J[i][j] * v[j];
        res += creal(w[i] * conj(w[i]));
    }
    return sqrt(res) / norm;
}

/* Central-difference Jacobian of the right-hand side at a recorded state. */
static void jacobian(const snap *s, double J[NS][NS])
{
    gaitE_eval_out op, om;
    double y[NS];
    int i, j;
    memcpy(y, s->y, sizeof y);
    for (j = 0; j < NS; j++) {
        double typ = j < Y_ACT ? 0.1 : 0.01, d = 1e-6 * fmax(fabs(y[j]), typ);
        y[j] = s->y[j] + d;
        gaitE_rhs_eval(s->sim, s->t, y, &op);
        y[j] = s->y[j] - d;
        gaitE_rhs_eval(s->sim, s->t, y, &om);
        y[j] = s->y[j];
        for (i = 0; i < NS; i++) J[i][j] = (op.dy[i] - om.dy[i]) / (2.0 * d);
    }
}

typedef struct spectrum {
    int ok;
    double rho;                  /* 1/s, max |lambda| */
    double complex most_neg;     /* eigenvalue with the most negative real part */
    double complex limiting;     /* eigenvalue giving the smallest stable h */
    double h_real;               /* s, x_R / rho (real-axis bound) */
    double h_ray;                /* s, min over Re < 0 of r(arg lambda) / |lambda| */
    double max_re;               /* 1/s, largest real part (growth rate) */
    int n_growing;               /* eigenvalues with Re > 0.01 1/s */
    double trace_err;            /* |sum lambda - trace J| / sum |J_ii| */
} spectrum;

static spectrum analyse(const double J[NS][NS], double x_real)
{
    static double a[NS + 1][NS + 1];
    double complex lam[NS];
    double tr = 0.0, tra = 0.0;
    double complex sum = 0.0;
    spectrum sp;
    int i, j;
    memset(&sp, 0, sizeof sp);
    for (i = 0; i < NS; i++) {
        for (j = 0; j < NS; j++) a[i + 1][j + 1] = J[i][j];
        tr += J[i][i];
        tra += fabs(J[i][i]);
    }
    balance(a, NS);
    hessenberg(a, NS);
    if (hqr(a, NS, lam) != 0) return sp;
    sp.ok = 1;
    sp.h_ray = HUGE_VAL;
    sp.max_re = -HUGE_VAL;
    sp.most_neg = lam[0];
    for (i = 0; i < NS; i++) {
        double m = cabs(lam[i]), re = creal(lam[i]);
        sum += lam[i];
        if (m > sp.rho) sp.rho = m;
        if (re < creal(sp.most_neg)) sp.most_neg = lam[i];
        if (re > sp.max_re) sp.max_re = re;
        if (re > 0.01) sp.n_growing++;
        if (re < 0.0 && m > 0.0) {
            double h = stability_radius(carg(lam[i])) / m;
            if (h < sp.h_ray) {
                sp.h_ray = h;
                sp.limiting = lam[i];
            }
        }
    }
    sp.h_real = sp.rho > 0.0 ? x_real / sp.rho : HUGE_VAL;
    sp.trace_err = cabs(sum - tr) / (tra > 0.0 ? tra : 1.0);
    return sp;
}

static const char *phase_name(const snap *s)
{
    return s->touch[0] && s->touch[1] ? "double" : s->touch[0] ? "R stance"
         : s->touch[1] ? "L stance" : "flight";
}

static void print_lambda(const char *label, double complex l)
{
    printf("%s%.4g %c %.4gi 1/s", label, creal(l), cimag(l) < 0 ? '-' : '+', fabs(cimag(l)));
}

/* The three largest components of the eigenvector of lam: state index and
 * share of |v|^2. Returns the inverse-iteration residual. */
static double dominant(const double J[NS][NS], double complex lam, int idx[3], double pct[3])
{
    double complex v[NS];
    double share[NS], tot = 0.0, res = eigvec(J, lam, v);
    int k, i;
    for (i = 0; i < NS; i++) tot += share[i] = creal(v[i] * conj(v[i]));
    for (k = 0; k < 3; k++) {
        int b = 0;
        for (i = 1; i < NS; i++)
            if (share[i] > share[b]) b = i;
        idx[k] = b;
        pct[k] = 100.0 * share[b] / tot;
        share[b] = -1.0;
    }
    return res;
}

static void print_dominant(const char *label, const double J[NS][NS], double complex lam)
{
    int idx[3], k;
    double pct[3], res = dominant(J, lam, idx, pct);
    print_lambda(label, lam);
    printf("; eigenvector (residual %.1e):", res);
    for (k = 0; k < 3; k++) printf(" %s %.0f%%", state_name[idx[k]], pct[k]);
    printf("\n");
}

static void bench_stiffness(const snap_record *rec, double h_mean)
{
    static double J[NS][NS], Jw[NS][NS];
    double x_real = stability_radius(GAIT_PI), rho_max = 0.0, h_min = HUGE_VAL, h_sum = 0.0,
           tr_max = 0.0;
    int i, worst = -1, nok = 0, idx[3];
    double pct[3];
    if (rec->nsnap == 0) {
        printf("\n4. Stiffness: no states recorded (the run ended before %g s)\n", STRIDE_AFTER);
        return;
    }
    printf("\n4. Stiffness along one stride (%s, t = %.3f..%.3f s, every %g s)\n",
           rec->by_time ? "no right heel strike found: by time"
                        : "right heel strike to right heel strike",
           rec->stride_t0, rec->stride_t1 >= 0.0 ? rec->stride_t1 : rec->snaps[rec->nsnap - 1].t,
           SNAP_DT);
    printf("  DOPRI5 real stability boundary: |R(x)| = 1 at x = %.4f, so h_stable = %.4f"
           " / |lambda|\n", -x_real, x_real);
    printf("  %7s %-9s %10s %11s %8s %8s %8s %4s  %s\n", "t (s)", "contact", "max|l| 1/s",
           "minRe l 1/s", "h_real", "h_ray", "h_taken", "grow", "stiffest mode (|v|^2 share)");
    printf("  %7s %-9s %10s %11s %8s %8s %8s %4s\n", "", "", "", "", "us", "us", "us", "");
    for (i = 0; i < rec->nsnap; i++) {
        const snap *s = &rec->snaps[i];
        spectrum sp;
        jacobian(s, J);
        sp = analyse((const double(*)[NS])J, x_real);
        if (!sp.ok) {
            printf("  %7.3f %-9s QR did not converge\n", s->t, phase_name(s));
            continue;
        }
        nok++;
        dominant((const double(*)[NS])J, sp.most_neg, idx, pct);
        printf("  %7.3f %-9s %10.4g %11.4g %8.1f %8.1f %8.1f %4d  %s %.0f%%, %s %.0f%%\n", s->t,
               phase_name(s), sp.rho, creal(sp.most_neg), 1e6 * sp.h_real, 1e6 * sp.h_ray,
               1e6 * s->h_last, sp.n_growing, state_name[idx[0]], pct[0], state_name[idx[1]],
               pct[1]);
        if (sp.rho > rho_max) {
            rho_max = sp.rho;
            worst = i;
            memcpy(Jw, J, sizeof J);
        }
        if (sp.h_ray < h_min) h_min = sp.h_ray;
        h_sum += sp.h_real;
        if (sp.trace_err > tr_max) tr_max = sp.trace_err;
    }
    if (worst < 0) return;
    {
        spectrum sp = analyse((const double(*)[NS])Jw, x_real);
        printf("  summary            : max |lambda| %.4g 1/s at t = %.3f s (%s); "
               "min h_stable (real axis) %.1f us, (ray) %.1f us\n", sp.rho, rec->snaps[worst].t,
               phase_name(&rec->snaps[worst]), 1e6 * sp.h_real, 1e6 * h_min);
        printf("  mean h_stable      : %.1f us (real axis, over %d states); measured mean step"
               " %.1f us = %.2f x h_stable(mean)\n", 1e6 * h_sum / nok, nok, 1e6 * h_mean,
               h_mean / (h_sum / nok));
        print_dominant("  most negative      : ", (const double(*)[NS])Jw, sp.most_neg);
        if (cabs(sp.limiting - sp.most_neg) > 1e-9 * sp.rho)
            print_dominant("  limiting (ray)     : ", (const double(*)[NS])Jw, sp.limiting);
        printf("  growing modes      : %d with Re > 0.01 1/s, largest Re %.3g 1/s "
               "(physical instability, not a step limit)\n", sp.n_growing, sp.max_re);
        printf("  eigen check        : max |sum(lambda) - trace(J)| / sum|J_ii| = %.1e\n", tr_max);
    }
}

/* ============================================== 5. where the time goes */

typedef void (*piece_fn)(const snap *s, volatile double *sink);

static void piece_kin(const snap *s, volatile double *sink)
{
    gaitK_kin k;
    gaitK_kinematics(&s->sim->model, s->y, s->y + Y_QD, &k);
    *sink += k.org[GAIT_BODY_FOOT_R][1];
}

static void piece_contact(const snap *s, volatile double *sink)
{
    double f[GAIT_NSPHERE][2], p[GAIT_NSPHERE][2], fw[GAIT_NSPHERE][2];
    *sink += gaitC_contact(&s->sim->model, &s->kin, f, p, fw) + f[0][1];
}

static void piece_muscles(const snap *s, volatile double *sink)
{
    gaitM_joints j;
    gaitM_out o;
    double lim[2][GAIT_NJ];
    gaitM_joints_from_kin(s->y, s->y + Y_QD, &s->kin, &j);
    gaitM_limits(&s->sim->model.spec, &j, lim);
    gaitM_eval(&s->sim->model, &j, s->y + Y_ACT, s->y + Y_LCE, &o);
    *sink += o.vce[0] + lim[0][0];
}

static void piece_reflex(const snap *s, volatile double *sink)
{
    double u[GAIT_NMUSCLE];
    gaitR_excitations(s->sim, s->t, u);
    *sink += u[0];
}

static void piece_activation(const snap *s, volatile double *sink)
{
    double acc = 0.0;
    int i;
    for (i = 0; i < GAIT_NMUSCLE; i++)
        acc += gaitM_activation_rate(&s->sim->model, 0.5, s->y[Y_ACT + i]);
    *sink += acc;
}

static void piece_aba(const snap *s, volatile double *sink)
{
    double qdd[GAIT_NQ];
    gaitK_aba(&s->sim->model, &s->kin, s->y + Y_QD, s->tau, (const double(*)[3])s->fext, 1, qdd);
    *sink += qdd[0];
}

static void piece_fd(const snap *s, volatile double *sink)
{
    double qdd[GAIT_NQ];
    gait_forward_dynamics(&s->sim->model, s->y, s->y + Y_QD, s->tau,
                          (const double(*)[3])s->fext, 1, qdd);
    *sink += qdd[0];
}

static void piece_rhs(const snap *s, volatile double *sink)
{
    gaitE_eval_out o;
    gaitE_rhs_eval(s->sim, s->t, s->y, &o);
    *sink += o.dy[0];
}

static void piece_signals(const snap *s, volatile double *sink)
{
    double sig[GAIT_NSIGNAL];
    gaitD_signals(&s->sim->model, s->y, sig);
    *sink += sig[0];
}

/* CPU ns per call: median over blocks, each block about block_s of CPU. */
static double time_piece(piece_fn f, const snap_record *rec, int blocks, double block_s)
{
    volatile double sink = 0.0;
    double t[16], t0;
    long reps = 1, calls, r;
    int b, i;
    for (;;) { /* calibrate the repetitions of one block */
        t0 = cpu_s();
        for (r = 0; r < reps; r++)
            for (i = 0; i < rec->nsnap; i++) f(&rec->snaps[i], &sink);
        if (cpu_s() - t0 > 0.1 * block_s || reps > (1L << 30)) break;
        reps *= 2;
    }
    reps = (long)ceil((double)reps * block_s / fmax(cpu_s() - t0, 1e-9));
    calls = reps * rec->nsnap;
    for (b = 0; b < blocks; b++) {
        t0 = cpu_s();
        for (r = 0; r < reps; r++)
            for (i = 0; i < rec->nsnap; i++) f(&rec->snaps[i], &sink);
        t[b] = 1e9 * (cpu_s() - t0) / (double)calls;
    }
    return summarize(t, blocks).med;
}

/* The integrator alone: y' = -y, n = 50, steps capped at 0.1 ms. */
static int lin_rhs(double t, const double *y, double *dydt, void *user)
{
    int i;
    (void)t;
    (void)user;
    for (i = 0; i < NS; i++) dydt[i] = -y[i];
    return 0;
}

/* CPU ns per attempted step of gait_ode_step without its 6 derivative calls,
 * and per gait_ode_dense call; medians over blocks. */
static void time_dopri(int blocks, double *ns_attempt, double *ns_dense)
{
    int (*volatile f)(double, const double *, double *, void *) = lin_rhs;
    volatile double sink = 0.0;
    double ta[16], td[16], y0[NS], y[NS], dy[NS];
    gait_ode_options opt;
    gait_ode ode;
    int b, i;
    long k, attempts;
    gait_ode_options_default(&opt);
    opt.h_init = opt.h_max = 1e-4;
    for (i = 0; i < NS; i++) y0[i] = 1.0 + 0.01 * i;
    for (b = 0; b < blocks; b++) {
        double c0 = cpu_s(), tf;
        gait_ode_init(&ode, &opt, NS, 0.0, y0, lin_rhs, NULL);
        while (gait_ode_step(&ode, lin_rhs, NULL, 1.0) == GAIT_OK) {}
        attempts = ode.steps + ode.rejected;
        ta[b] = cpu_s() - c0;
        c0 = cpu_s();
        for (k = 0; k < ode.evals; k++) f(0.0, y0, dy, NULL);
        tf = cpu_s() - c0;
        ta[b] = 1e9 * (ta[b] - tf) / (double)attempts;
        c0 = cpu_s();
        for (k = 0; k < 100000; k++) {
            gait_ode_dense(&ode, ode.t_prev + 1e-5 * (double)(k % 10), y);
            sink += y[k % NS];
        }
        (void)sink; /* read: the stores must happen (clang: set but not used) */
        td[b] = 1e9 * (cpu_s() - c0) / 100000.0;
    }
    *ns_attempt = summarize(ta, blocks).med;
    *ns_dense = summarize(td, blocks).med;
}

static void bench_breakdown(const bench_cfg *c, const snap_record *rec, const gait_sim *sim,
                            double t_eval)
{
    static const struct { const char *name; piece_fn f; } pieces[] = {
        {"gaitK_kinematics", piece_kin},
        {"gaitC_contact", piece_contact},
        {"gaitM_joints_from_kin+limits+eval", piece_muscles},
        {"gaitR_excitations", piece_reflex},
        {"16 x gaitM_activation_rate", piece_activation},
        {"gaitK_aba", piece_aba},
    };
    int np = (int)(sizeof pieces / sizeof pieces[0]), i, blocks = c->quick ? 3 : 5;
    double block_s = c->quick ? 0.02 : 0.1, sum = 0.0, t_rhs, t_sig, t_att, t_dense;
    double total_ns = 1e9 * t_eval, deriv_ns, extra_rhs, n_sig, n_att, n_dense, rest;
    if (rec->nsnap == 0) return;
    t_rhs = time_piece(piece_rhs, rec, blocks, block_s);
    {
        double t_fd = time_piece(piece_fd, rec, blocks, block_s);
        printf("\n  forward dynamics (gait_forward_dynamics: kinematics + ABA): %.0f ns,"
               " %.2f million calls/s\n", t_fd, 1e3 / t_fd);
    }
    t_sig = time_piece(piece_signals, rec, blocks, block_s);
    time_dopri(blocks, &t_att, &t_dense);
    printf("\n5. Where the time goes (CPU ns per call, median of %d block%s, %d recorded states"
           " in a loop)\n", blocks, blocks > 1 ? "s" : "", rec->nsnap);
    for (i = 0; i < np; i++) {
        double t = time_piece(pieces[i].f, rec, blocks, block_s);
        sum += t;
        printf("  %-34s: %7.0f ns  %5.1f %% of the rhs\n", pieces[i].name, t, 100.0 * t / t_rhs);
    }
    printf("  %-34s: %7.0f ns  %5.1f %% (assembly of tau, fext, dy)\n", "rest of gaitE_rhs_eval",
           t_rhs - sum, 100.0 * (t_rhs - sum) / t_rhs);
    printf("  %-34s: %7.0f ns\n", "gaitE_rhs_eval (whole)", t_rhs);
    printf("  %-34s: %7.0f ns  (delayed-signal sample)\n", "gaitD_signals", t_sig);
    printf("  %-34s: %7.0f ns  (without its 6 calls; y' = -y, n = 50)\n",
           "gait_ode_step, per attempt", t_att);
    printf("  %-34s: %7.0f ns\n", "gait_ode_dense", t_dense);
    /* The evaluation: integrator derivative calls, then the per-step work of
     * sim.c (one rhs per accepted step and per 100 Hz sample, signal samples
     * on the 0.5 ms grid and at each step end), then the remainder. */
    deriv_ns = (double)sim->ode.evals * t_rhs;
    extra_rhs = (double)sim->nsample; /* step ends use a cheaper partial evaluation */
    n_sig = (double)(sim->hist_count + sim->ode.steps);
    n_att = (double)(sim->ode.steps + sim->ode.rejected);
    n_dense = (double)(sim->hist_count + sim->nsample);
    rest = total_ns - deriv_ns - extra_rhs * t_rhs - n_sig * t_sig - n_att * t_att -
           n_dense * t_dense;
    printf("  evaluation (%.1f ms CPU, median) split:\n", 1e3 * t_eval);
    printf("    derivative calls of the integrator %9ld x rhs    = %7.1f ms %5.1f %%\n",
           sim->ode.evals, 1e-6 * deriv_ns, 100.0 * deriv_ns / total_ns);
    printf("    bookkeeping = eval - calls x rhs                      = %7.1f ms %5.1f %%,"
           " of which\n", 1e-6 * (total_ns - deriv_ns), 100.0 * (total_ns - deriv_ns) / total_ns);
    printf("      rhs at the 100 Hz samples           %9.0f x rhs = %7.1f ms %5.1f %%\n",
           extra_rhs, 1e-6 * extra_rhs * t_rhs, 100.0 * extra_rhs * t_rhs / total_ns);
    printf("      sensor signals                      %9.0f x sig = %7.1f ms %5.1f %%\n",
           n_sig, 1e-6 * n_sig * t_sig, 100.0 * n_sig * t_sig / total_ns);
    printf("      DOPRI5 arithmetic                   %9.0f x att = %7.1f ms %5.1f %%\n",
           n_att, 1e-6 * n_att * t_att, 100.0 * n_att * t_att / total_ns);
    printf("      dense output                        %9.0f x den = %7.1f ms %5.1f %%\n",
           n_dense, 1e-6 * n_dense * t_dense, 100.0 * n_dense * t_dense / total_ns);
    printf("      unaccounted (events, objective, cache misses in situ) = %7.1f ms %5.1f %%\n",
           1e-6 * rest, 100.0 * rest / total_ns);
    printf("  repeatable instruction counts: valgrind --tool=callgrind build/bench --one\n");
}

/* ========================================================== main */

int main(int argc, char **argv)
{
    static gait_sim sim;
    static step_record steps;
    static snap_record rec;
    bench_cfg c;
    gait_result r;
    double u[64], h_mean, t_eval;
    int i;

    memset(&c, 0, sizeof c);
    c.runs = 7;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--quick") == 0) c.quick = 1;
        else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc) c.runs = atoi(argv[++i]);
        else {
            int help = strcmp(argv[i], "--help") == 0;
            fprintf(help ? stdout : stderr,
                    "usage: %s [--quick] [--runs N (1..64)]\n"
                    "  --quick  smoke run: 1 s simulated, one timed run, no stiffness analysis\n"
                    "  --runs N timed evaluations of the default gait (default 7)\n",
                    argv[0]);
            return help ? 0 : 2;
        }
    }
    if (c.runs < 1 || c.runs > 64) {
        fprintf(stderr, "bench-internal: --runs must be in 1..64\n");
        return 2;
    }
    bench_cfg_finish(&c);
    print_machine(&c);
    printf("  internal sizes     : gaitE_eval_out %lu B (the outputs of one right-hand side)\n",
           (unsigned long)sizeof(gaitE_eval_out));

    time_eval(c.p, &c.env, &r, NULL); /* warm-up */
    for (i = 0; i < c.runs; i++) time_eval(c.p, &c.env, &r, &u[i]);
    t_eval = summarize(u, c.runs).med;

    rec.stride_t0 = rec.stride_t1 = -1.0;
    rec.quick = c.quick;
    run_recorded(&c, &sim, &steps, maybe_snap, &rec);
    h_mean = sim.ode.t / (double)(sim.ode.steps > 0 ? sim.ode.steps : 1);
    if (!c.quick) bench_stiffness(&rec, h_mean);
    bench_breakdown(&c, &rec, &sim, t_eval);
    for (i = 0; i < rec.nsnap; i++) free(rec.snaps[i].sim);
    free(steps.h);
    return 0;
}
