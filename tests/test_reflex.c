/* test_reflex.c - sensor delays and the reflex controller (src/reflex.c)
 * against docs/model.md sections 8 and 9: the fixed-rate history read back
 * against analytic signals (linear-interpolation error bounded by
 * dt^2/8 max|f''|), the delay of every signal class, an end-to-end delay
 * check in a running simulation, and every controller law on hand-computed
 * cases with non-default parameters (indices typed from model.md sec. 9.1). */
#include <math.h>
#include <string.h>
#include "../gait.h"
#include "../src/gait_internal.h"
#include "harness.h"
#include "model0.h"

/* ---------------------------------------------------------------- delays */

/* A smooth analytic test signal per slot and its curvature bound. */
static double sig_f(int k, double t)
{
    double w = 20.0 + 3.1 * k, A = 0.5 + 0.013 * k;
    return A * sin(w * t + 0.37 * k) + 0.21 * k * t - 0.1 * k;
}

static double sig_f2max(int k)
{
    double w = 20.0 + 3.1 * k, A = 0.5 + 0.013 * k;
    return A * w * w;
}

/* Writes samples 0..n-1 of sig_f (ring) and the head value at head_t. */
static void fill_history(gait_sim *s, long n, double head_t)
{
    long i;
    int k;
    for (i = 0; i < n; i++)
        for (k = 0; k < GAIT_NSIGNAL; k++)
            s->hist[i % GAIT_DELAY_CAP][k] = sig_f(k, (double)i * GAIT_DELAY_DT);
    s->hist_count = n;
    s->head_t = head_t;
    for (k = 0; k < GAIT_NSIGNAL; k++) s->head_sig[k] = sig_f(k, head_t);
    for (k = 0; k < GAIT_NSIGNAL; k++) s->sig0[k] = sig_f(k, 0.0);
}

static void test_delay_table(void)
{
    int i;
    /* model.md sec. 8: 5 ms hip muscles, 10 ms VAS and knee, 20 ms ankle
     * muscles, 5 ms trunk, hip and COM velocity */
    static const double per_muscle[8] = {0.005, 0.005, 0.005, 0.005, 0.010, 0.020, 0.020, 0.020};
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        CHECK(gaitD_delay(TM, GAIT_SIG_F + i) == per_muscle[i % 8]);
        CHECK(gaitD_delay(TM, GAIT_SIG_L + i) == per_muscle[i % 8]);
    }
    for (i = 0; i < 2; i++) {
        CHECK(gaitD_delay(TM, GAIT_SIG_KNEE + i) == 0.010);
        CHECK(gaitD_delay(TM, GAIT_SIG_KNEED + i) == 0.010);
        CHECK(gaitD_delay(TM, GAIT_SIG_HIP + i) == 0.005);
        CHECK(gaitD_delay(TM, GAIT_SIG_HIPD + i) == 0.005);
    }
    CHECK(gaitD_delay(TM, GAIT_SIG_LEAN) == 0.005);
    CHECK(gaitD_delay(TM, GAIT_SIG_LEAND) == 0.005);
    CHECK(gaitD_delay(TM, GAIT_SIG_VCOM) == 0.005);
    /* the SOL activations of the myoelectric device: its own delay */
    CHECK(gaitD_delay(TM, GAIT_SIG_ACT_SOL) == 0.01 && gaitD_delay(TM, GAIT_SIG_ACT_SOL + 1) == 0.01);
    CHECK(GAIT_SIG_ACT_SOL + 1 == GAIT_NSIGNAL - 1);
    /* the ring holds more than the longest delay plus the longest step */
    CHECK((GAIT_DELAY_CAP - 2) * GAIT_DELAY_DT >= 0.020 + 0.005);
}

static void test_delay_read(void)
{
    static gait_sim s;
    const double dt = GAIT_DELAY_DT;
    const long n = 203; /* the ring has wrapped three times */
    const double t_last = (double)(n - 1) * dt, head_t = t_last + 0.000317;
    double t_old = (double)(n - GAIT_DELAY_CAP) * dt, worst = 0.0;
    int k, i;

    memset(&s, 0, sizeof s);
    fill_history(&s, n, head_t);
    for (k = 0; k < GAIT_NSIGNAL; k++) {
        double bound = dt * dt / 8.0 * sig_f2max(k) + 1e-13;
        double hb = (head_t - t_last) * (head_t - t_last) / 8.0 * sig_f2max(k) + 1e-13;
        /* exact at the grid points still in the ring, and at the head */
        for (i = 1; i < GAIT_DELAY_CAP; i++) {
            double tg = (double)(n - i) * dt;
            CHECK_NEAR(gaitD_read(&s, k, tg), sig_f(k, tg), 1e-13);
        }
        CHECK_NEAR(gaitD_read(&s, k, head_t), sig_f(k, head_t), 1e-15);
        /* at arbitrary times: within the interpolation error bound */
        for (i = 0; i < 97; i++) {
            double t = t_old + (t_last - t_old) * (i + 0.3183) / 97.0, e;
            e = fabs(gaitD_read(&s, k, t) - sig_f(k, t));
            CHECK(e <= bound);
            if (e / bound > worst) worst = e / bound;
        }
        /* between the last grid sample and the head (a shorter interval) */
        for (i = 0; i < 7; i++) {
            double t = t_last + (head_t - t_last) * (i + 0.5) / 7.0;
            CHECK(fabs(gaitD_read(&s, k, t) - sig_f(k, t)) <= hb);
        }
        /* after the head: held at the head value */
        CHECK(gaitD_read(&s, k, head_t + 0.0013) == s.head_sig[k]);
    }
    /* the bound is tight, so a read is really interpolated, not nearest */
    CHECK(worst > 0.3);
    printf("info: delay read worst error / (dt^2/8 max|f''|) = %.3f\n", worst);
    /* out-of-range signal index reads 0 */
    CHECK(gaitD_read(&s, -1, head_t) == 0.0);
    CHECK(gaitD_read(&s, GAIT_NSIGNAL, head_t) == 0.0);

    /* before t = 0 every signal holds its t = 0 value (early in a run, as in
     * the first 20 ms of a simulation) */
    fill_history(&s, 31, 30 * dt + 0.0001);
    for (k = 0; k < GAIT_NSIGNAL; k++) {
        CHECK(gaitD_read(&s, k, -0.0137) == sig_f(k, 0.0));
        CHECK(gaitD_read(&s, k, 0.0) == sig_f(k, 0.0));
        CHECK(gaitD_read(&s, k, -1e-9) == sig_f(k, 0.0));
        CHECK_NEAR(gaitD_read(&s, k, 0.25 * dt), 0.75 * sig_f(k, 0) + 0.25 * sig_f(k, dt), 1e-14);
    }
    /* ... also after the ring has wrapped (row 0 then holds a later sample) */
    fill_history(&s, 3 * GAIT_DELAY_CAP + 7, (3 * GAIT_DELAY_CAP + 6) * dt + 0.0001);
    for (k = 0; k < GAIT_NSIGNAL; k++) {
        CHECK(s.hist[0][k] != sig_f(k, 0.0));
        CHECK(gaitD_read(&s, k, -0.0137) == sig_f(k, 0.0));
    }
    /* a history of one sample (t = 0 only, head at 0) gives it everywhere */
    fill_history(&s, 1, 0.0);
    CHECK(gaitD_read(&s, GAIT_SIG_LEAN, 0.0123) == sig_f(GAIT_SIG_LEAN, 0.0));
}

/* The controller's inputs: each read at t minus its own delay, from the
 * slots of its leg. Linear signals make the interpolation exact. */
static void test_sense_read(void)
{
    static gait_sim s;
    const long n = 150;
    const double head_t = (double)(n - 1) * GAIT_DELAY_DT + 0.00021;
    double c[GAIT_NSIGNAL], b[GAIT_NSIGNAL];
    int k, L, i;
    long j;
    memset(&s, 0, sizeof s);
    gait_model_init(&s.model, 0.0, 0.0); /* the delays are the model's */
    for (k = 0; k < GAIT_NSIGNAL; k++) {
        c[k] = 0.1 + 0.0173 * k;
        b[k] = -0.7 + 0.0419 * k;
    }
    for (j = 0; j < n; j++)
        for (k = 0; k < GAIT_NSIGNAL; k++)
            s.hist[j % GAIT_DELAY_CAP][k] = c[k] + b[k] * (double)j * GAIT_DELAY_DT;
    for (k = 0; k < GAIT_NSIGNAL; k++) s.head_sig[k] = c[k] + b[k] * head_t;
    for (k = 0; k < GAIT_NSIGNAL; k++) s.sig0[k] = c[k];
    s.hist_count = n;
    s.head_t = head_t;
    for (L = 0; L < 2; L++) {
        gaitR_sense in;
        double t = head_t, th, thd, hip, hipd;
#define LIN(k, D) (c[k] + b[k] * (t - (D)))
        gaitR_sense_read(&s, L, t, &in);
        for (i = 0; i < 8; i++) {
            double D = i < 4 ? 0.005 : i == 4 ? 0.010 : 0.020;
            CHECK_NEAR(in.F[i], LIN(8 * L + i, D), 1e-12);
            CHECK_NEAR(in.l[i], LIN(16 + 8 * L + i, D), 1e-12);
        }
        th = LIN(36, 0.005), thd = LIN(37, 0.005);
        hip = LIN(38 + L, 0.005), hipd = LIN(40 + L, 0.005);
        CHECK_NEAR(in.th, th, 1e-12);
        CHECK_NEAR(in.thd, thd, 1e-12);
        CHECK_NEAR(in.kn, LIN(32 + L, 0.010), 1e-12);
        CHECK_NEAR(in.knd, LIN(34 + L, 0.010), 1e-12);
        CHECK_NEAR(in.thigh, hip - th, 1e-12);
        CHECK_NEAR(in.thighd, hipd - thd, 1e-12);
        CHECK_NEAR(in.v, LIN(42, 0.005), 1e-12);
#undef LIN
    }
}

/* End to end: in a running simulation, the history read at a time tau is
 * (a) exactly the linear interpolation of the true signals at the 0.5 ms
 * grid times around tau, and (b) close to the true signal at tau itself
 * (within the interpolation error), checked when the simulation has reached
 * tau + D, the moment the controller reads it. True signals come from the
 * integrator's dense output over the step that contained each time, kept
 * here in a plain array (no ring). Query times are off the grid; a history
 * shifted by one grid interval would fail (a) by dt |f'|. */
#define E2E_NQ 520
#define E2E_NG 1400
static void test_delay_end_to_end(void)
{
    static gait_sim s;
    static const int sig[4] = {GAIT_SIG_LEAN, GAIT_SIG_KNEE + 1, GAIT_SIG_F + 8 + GAIT_M_SOL,
                               GAIT_SIG_VCOM};
    static const double tol[4] = {2e-5, 1e-4, 2e-3, 2e-3};
    static double truth[E2E_NQ][4], grid[E2E_NG][4];
    const double dt = GAIT_DELAY_DT;
    double p[GAIT_NPARAM], err[4] = {0, 0, 0, 0}, gerr = 0.0, hmin = 1.0, hmax = 0.0;
    int have = 0, ng = 0, done[4] = {0, 0, 0, 0}, c;
    gait_params_guess(p);
    CHECK(gait_sim_init(&s, p, NULL) == GAIT_OK);
    while (done[3] < E2E_NQ && gait_sim_step(&s) == GAIT_OK) {
        double t = s.ode.t, h = t - s.ode.t_prev, y[GAIT_NSTATE], sg[GAIT_NSIGNAL];
        if (h < hmin) hmin = h;
        if (h > hmax) hmax = h;
        /* true signals at the query and grid times inside this step
         * (grid time 0 is in no step: it is the initial state) */
        for (; have < E2E_NQ; have++) {
            double tau = 0.0003171 + 0.00113 * have;
            if (tau > t) break;
            gait_ode_dense(&s.ode, tau, y);
            gaitD_signals(&s.model, y, sg);
            for (c = 0; c < 4; c++) truth[have][c] = sg[sig[c]];
        }
        for (; ng < E2E_NG; ng++) {
            double tg = ng * dt;
            if (tg > t) break;
            if (ng == 0) memcpy(y, s.ode.dense[0], sizeof y);
            else gait_ode_dense(&s.ode, tg, y);
            gaitD_signals(&s.model, y, sg);
            for (c = 0; c < 4; c++) grid[ng][c] = sg[sig[c]];
        }
        /* delayed reads of the queries that are now D in the past */
        for (c = 0; c < 4; c++) {
            double D = gaitD_delay(TM, sig[c]);
            for (; done[c] < have; done[c]++) {
                double tau = 0.0003171 + 0.00113 * done[c], r, w, lin;
                int k = (int)(tau / dt);
                if (tau > t - D) break;
                r = gaitD_read(&s, sig[c], tau);
                w = (tau - k * dt) / dt;
                lin = grid[k][c] + w * (grid[k + 1][c] - grid[k][c]);
                if (fabs(r - lin) > gerr) gerr = fabs(r - lin);
                if (fabs(r - truth[done[c]][c]) > err[c]) err[c] = fabs(r - truth[done[c]][c]);
            }
        }
        /* the head is the exact current signal */
        CHECK(gaitD_read(&s, GAIT_SIG_LEAN, t) == s.ode.y[GAIT_Q_LEAN]);
    }
    printf("info: end-to-end delay over %.2f s, steps %.2g..%.2g s: read vs grid "
           "interpolation %.2g; vs true signal: lean %.2g rad, knee %.2g rad, F_SOL %.2g, "
           "v_COM %.2g m/s\n", s.ode.t, hmin, hmax, gerr, err[0], err[1], err[2], err[3]);
    CHECK(done[3] == E2E_NQ);
    CHECK(hmax > 1.3 * hmin); /* the integrator did vary its steps */
    CHECK(gerr < 1e-12);
    for (c = 0; c < 4; c++) CHECK(err[c] < tol[c]);
}

/* ------------------------------------------------------------ controller */

static double pos(double x) { return x > 0.0 ? x : 0.0; }
static double clampu(double u) { return u < 0.01 ? 0.01 : u > 1.0 ? 1.0 : u; }

/* Non-default parameters, each distinct (model.md sec. 9.1 indices). */
static void test_params(double *p)
{
    int i;
    gait_params_guess(p);
    for (i = 0; i < 56; i++) p[i] = p[i] * (1.0 + 0.0113 * (i + 1)) + 0.0007 * (i + 1);
    /* late-swing gains are 0 in the guess: give them distinct values */
    p[44] = 0.713, p[45] = 0.0917, p[47] = 0.517, p[48] = 0.0613;
    p[49] = 0.391, p[50] = 0.0731, p[51] = 0.457, p[52] = 0.0839;
    p[54] = 0.2173; /* C_V */
}

static void sense_case(gaitR_sense *in)
{
    static const double F[8] = {0.2385, 0.3117, 0.4271, 0.1533, 0.5629, 0.3371, 0.6143, 0.0917};
    static const double l[8] = {0.9137, 1.0712, 1.1093, 0.8731, 0.9517, 1.0233, 0.9871, 1.0617};
    memcpy(in->F, F, sizeof F);
    memcpy(in->l, l, sizeof l);
    in->th = 0.1937, in->thd = -0.2271;
    in->kn = 0.1011, in->knd = -0.8123;
    in->thigh = 0.5213, in->thighd = 1.337;
    in->v = 1.2319;
}

enum { IL, GM, HA, RF, VA, GA, SO, TA }; /* leg MTU order, model.md sec. 6 */

/* Stance laws typed from model.md sec. 9, literal indices. */
static void stance_expect(const double *p, int trailing, const gaitR_sense *in, double u[8])
{
    double e = in->th - p[30];
    u[SO] = p[6] + p[16] * in->F[SO];
    u[TA] = p[7] + p[17] * pos(in->l[TA] - p[18]) - p[19] * in->F[SO];
    u[GA] = p[5] + p[20] * in->F[GA];
    u[VA] = p[4] + p[21] * in->F[VA] - (in->knd < 0 ? p[22] * pos(p[23] - in->kn) : 0.0);
    u[RF] = p[3];
    if (!trailing) {
        u[HA] = p[2] + pos(p[24] * e + p[25] * in->thd);
        u[GM] = p[1] + pos(p[26] * e + p[27] * in->thd);
        u[IL] = p[0] + pos(-p[28] * e - p[29] * in->thd);
    } else {
        u[HA] = p[2];
        u[GM] = p[1] - p[33];
        u[IL] = p[0] + p[34];
        u[VA] -= p[31];
        u[RF] += p[32];
    }
}

static void swing_expect(const double *p, int late, double th_to, const gaitR_sense *in,
                         double u[8])
{
    int i;
    for (i = 0; i < 8; i++) u[i] = p[8 + i];
    u[TA] += p[35] * pos(in->l[TA] - p[36]);
    u[HA] += p[37] * in->F[HA];
    u[GM] += p[38] * in->F[GM];
    u[IL] += p[39] * (th_to - p[30]) + p[40] * pos(in->l[IL] - p[41]) -
             p[42] * pos(in->l[HA] - p[43]);
    if (late) {
        double T = p[53] + p[54] * in->v;
        u[VA] += pos(p[44] * (in->kn - p[46]) + p[45] * in->knd);
        u[HA] += pos(-p[47] * (in->kn - p[46]) - p[48] * in->knd);
        u[GM] += pos(p[49] * (in->thigh - T) + p[50] * in->thighd);
        u[IL] += pos(-p[51] * (in->thigh - T) - p[52] * in->thighd);
    }
}

/* Compares gaitR_laws with the expectation; counts unclamped entries. */
static int compare_laws(const double *p, int mode, int trailing, double th_to,
                        const gaitR_sense *in, const double *expect)
{
    double u[8];
    int i, inside = 0;
    gaitR_laws(p, mode, trailing, th_to, in, u);
    for (i = 0; i < 8; i++) {
        CHECK_NEAR(u[i], clampu(expect[i]), 1e-14);
        if (expect[i] > 0.01 && expect[i] < 1.0) inside++;
    }
    return inside;
}

static void test_laws(void)
{
    double p[GAIT_NPARAM], ex[8], u[8];
    gaitR_sense in;
    const double th_to = 0.1571;
    int i;
    test_params(p);
    sense_case(&in);

    /* stance, leading leg, knee extending below KNEE_OFF: knee term on */
    stance_expect(p, 0, &in, ex);
    CHECK(compare_laws(p, GAIT_MODE_STANCE, 0, th_to, &in, ex) == 8);
    CHECK(p[22] * pos(p[23] - in.kn) > 0.05); /* the knee term matters here */
    /* hip PD terms with the trunk behind TH_REF and rotating back */
    in.th = 0.0417, in.thd = -0.0313;
    stance_expect(p, 0, &in, ex);
    CHECK(compare_laws(p, GAIT_MODE_STANCE, 0, th_to, &in, ex) == 8);
    CHECK(ex[IL] > p[0] + 0.05 && ex[HA] == p[2] && ex[GM] == p[1]);
    /* knee flexing (knd > 0): no knee term */
    in.knd = 0.6173;
    stance_expect(p, 0, &in, ex);
    CHECK(compare_laws(p, GAIT_MODE_STANCE, 0, th_to, &in, ex) == 8);
    gaitR_laws(p, GAIT_MODE_STANCE, 0, th_to, &in, u);
    CHECK_NEAR(u[VA], p[4] + p[21] * in.F[VA], 1e-14);
    /* knee beyond KNEE_OFF while extending: [.]+ is 0 */
    in.knd = -0.7, in.kn = 0.4123;
    gaitR_laws(p, GAIT_MODE_STANCE, 0, th_to, &in, u);
    CHECK_NEAR(u[VA], p[4] + p[21] * in.F[VA], 1e-14);
    /* TA below its length threshold: only S - G_SOL_TA F_SOL */
    sense_case(&in);
    in.l[TA] = 0.7731 * p[18];
    in.F[SO] = 0.1031;
    gaitR_laws(p, GAIT_MODE_STANCE, 0, th_to, &in, u);
    CHECK_NEAR(u[TA], clampu(p[7] - p[19] * in.F[SO]), 1e-14);

    /* stance, trailing leg: hip PD dropped, DSI terms added (make S_ST_GMAX
     * larger than DSI_GMAX so the subtraction shows) */
    sense_case(&in);
    p[1] = 0.4137, p[33] = 0.1721;
    stance_expect(p, 1, &in, ex);
    CHECK(compare_laws(p, GAIT_MODE_STANCE, 1, th_to, &in, ex) == 8);
    CHECK_NEAR(ex[GM], 0.4137 - 0.1721, 1e-15);

    /* early swing */
    test_params(p);
    sense_case(&in);
    swing_expect(p, 0, th_to, &in, ex);
    CHECK(compare_laws(p, GAIT_MODE_EARLY_SWING, 0, th_to, &in, ex) >= 7);
    /* the trailing flag has no effect in swing */
    CHECK(compare_laws(p, GAIT_MODE_EARLY_SWING, 1, th_to, &in, ex) >= 7);
    /* th_to enters through K_LEAN (lean 0.2 rad ahead of TH_REF at toe-off) */
    swing_expect(p, 0, p[30] + 0.2, &in, ex);
    compare_laws(p, GAIT_MODE_EARLY_SWING, 0, p[30] + 0.2, &in, ex);
    CHECK(ex[IL] > 0.2 * p[39]);
    /* ILPSO and HAMS length terms both active */
    in.l[IL] = p[41] + 0.1371, in.l[HA] = p[43] + 0.0213;
    swing_expect(p, 0, th_to, &in, ex);
    CHECK(compare_laws(p, GAIT_MODE_EARLY_SWING, 0, th_to, &in, ex) >= 7);

    /* late swing: the PD terms, with the thigh target THIGH_REF + C_V v */
    sense_case(&in);
    in.kn = 0.6917, in.knd = 0.8137; /* knee flexed past KNEE_REF -> VAS */
    in.thigh = 0.3107, in.thighd = -0.4173; /* behind the target -> ILPSO */
    swing_expect(p, 1, th_to, &in, ex);
    CHECK(compare_laws(p, GAIT_MODE_LATE_SWING, 0, th_to, &in, ex) >= 7);
    CHECK(ex[VA] > p[12] + 0.1);
    CHECK(ex[IL] > 0.2);
    /* the other sides: knee extended, thigh ahead of the target */
    in.kn = 0.0517, in.knd = -0.4417;
    in.thigh = p[53] + p[54] * in.v + 0.2317, in.thighd = 0.3791;
    swing_expect(p, 1, th_to, &in, ex);
    CHECK(compare_laws(p, GAIT_MODE_LATE_SWING, 0, th_to, &in, ex) >= 7);
    CHECK(ex[HA] > p[10] + p[37] * in.F[HA] + 0.02);
    CHECK(ex[GM] > p[9] + p[38] * in.F[GM] + 0.05);
    /* C_V really shifts the target: with v = 0 the GMAX term changes */
    {
        double u0[8], u1[8];
        gaitR_laws(p, GAIT_MODE_LATE_SWING, 0, th_to, &in, u0);
        in.v = 0.0;
        gaitR_laws(p, GAIT_MODE_LATE_SWING, 0, th_to, &in, u1);
        swing_expect(p, 1, th_to, &in, ex);
        CHECK_NEAR(u1[GM], clampu(ex[GM]), 1e-14);
        CHECK(fabs(u1[GM] - u0[GM]) > 0.05);
    }

    /* clamping to [0.01, 1] */
    sense_case(&in);
    for (i = 0; i < 8; i++) in.F[i] = 7.31;
    gaitR_laws(p, GAIT_MODE_STANCE, 0, th_to, &in, u);
    CHECK(u[SO] == 1.0 && u[GA] == 1.0 && u[VA] == 1.0);
    CHECK(u[TA] == 0.01); /* S + ... - G_SOL_TA * 7.31 < 0 */
    for (i = 0; i < 16; i++) p[i] = -0.5;
    sense_case(&in);
    gaitR_laws(p, GAIT_MODE_EARLY_SWING, 0, th_to, &in, u);
    CHECK(u[SO] == 0.01 && u[GA] == 0.01 && u[VA] == 0.01 && u[RF] == 0.01);
    for (i = 0; i < 16; i++) p[i] = 3.0;
    for (i = 0; i < 3; i++) {
        gaitR_laws(p, i, 0, th_to, &in, u);
        CHECK(u[0] == 1.0 && u[1] == 1.0 && u[5] == 1.0 && u[6] == 1.0);
    }
    /* a NaN input gives the floor, never NaN */
    test_params(p);
    in.F[SO] = NAN;
    gaitR_laws(p, GAIT_MODE_STANCE, 0, th_to, &in, u);
    CHECK(u[SO] == 0.01 && u[TA] == 0.01);
    for (i = 0; i < 8; i++) CHECK(u[i] >= 0.01 && u[i] <= 1.0);
}

/* Swing initiation: with both legs in stance the leg with the older heel
 * strike is trailing; otherwise neither. */
static void test_excitations(void)
{
    static gait_sim s;
    double p[GAIT_NPARAM], u[GAIT_NMUSCLE], ex[8];
    gaitR_sense in[2];
    int k, L, i;
    memset(&s, 0, sizeof s);
    test_params(p);
    p[1] = 0.4137, p[33] = 0.1721;
    memcpy(s.param, p, sizeof p);
    for (k = 0; k < GAIT_NSIGNAL; k++) s.hist[0][k] = 0.0;
    for (i = 0; i < 16; i++) {
        s.hist[0][GAIT_SIG_F + i] = 0.1137 + 0.0291 * i;
        s.hist[0][GAIT_SIG_L + i] = 0.8713 + 0.0173 * i;
    }
    s.hist[0][GAIT_SIG_LEAN] = 0.1931, s.hist[0][GAIT_SIG_LEAND] = 0.1173;
    s.hist[0][GAIT_SIG_KNEE] = 0.0713, s.hist[0][GAIT_SIG_KNEE + 1] = 0.2917;
    s.hist[0][GAIT_SIG_KNEED] = -0.3137, s.hist[0][GAIT_SIG_KNEED + 1] = 0.4411;
    s.hist[0][GAIT_SIG_HIP] = 0.4713, s.hist[0][GAIT_SIG_HIP + 1] = -0.1317;
    s.hist[0][GAIT_SIG_VCOM] = 1.1731;
    memcpy(s.head_sig, s.hist[0], sizeof s.head_sig);
    memcpy(s.sig0, s.hist[0], sizeof s.sig0);
    s.hist_count = 1;
    s.head_t = 0.0;
    s.th_to[0] = 0.0913, s.th_to[1] = 0.1377;
    gaitR_sense_read(&s, 0, 0.3, &in[0]);
    gaitR_sense_read(&s, 1, 0.3, &in[1]);
    CHECK_NEAR(in[1].kn, 0.2917, 1e-15);
    CHECK_NEAR(in[0].thigh, 0.4713 - 0.1931, 1e-15);

    /* both in stance, left struck earlier: left trails */
    s.mode[0] = s.mode[1] = GAIT_MODE_STANCE;
    s.last_hs[0] = 1.2317, s.last_hs[1] = 0.7131;
    gaitR_excitations(&s, 0.3, u);
    for (L = 0; L < 2; L++) {
        stance_expect(p, L == 1, &in[L], ex);
        for (i = 0; i < 8; i++) CHECK_NEAR(u[8 * L + i], clampu(ex[i]), 1e-14);
    }
    /* right struck earlier: right trails */
    s.last_hs[0] = 0.5, s.last_hs[1] = 0.9;
    gaitR_excitations(&s, 0.3, u);
    for (L = 0; L < 2; L++) {
        stance_expect(p, L == 0, &in[L], ex);
        for (i = 0; i < 8; i++) CHECK_NEAR(u[8 * L + i], clampu(ex[i]), 1e-14);
    }
    /* right in late swing: left is in single stance, not trailing */
    s.mode[0] = GAIT_MODE_LATE_SWING;
    gaitR_excitations(&s, 0.3, u);
    swing_expect(p, 1, s.th_to[0], &in[0], ex);
    for (i = 0; i < 8; i++) CHECK_NEAR(u[i], clampu(ex[i]), 1e-14);
    stance_expect(p, 0, &in[1], ex);
    for (i = 0; i < 8; i++) CHECK_NEAR(u[8 + i], clampu(ex[i]), 1e-14);
    /* left in early swing uses its own th_to */
    s.mode[0] = GAIT_MODE_STANCE, s.mode[1] = GAIT_MODE_EARLY_SWING;
    gaitR_excitations(&s, 0.3, u);
    swing_expect(p, 0, 0.1377, &in[1], ex);
    for (i = 0; i < 8; i++) CHECK_NEAR(u[8 + i], clampu(ex[i]), 1e-14);
}

void test_reflex(void)
{
    test_delay_table();
    test_delay_read();
    test_sense_read();
    test_delay_end_to_end();
    test_laws();
    test_excitations();
}
