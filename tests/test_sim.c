/* test_sim.c - the simulation loop, the objective and gait_eval (src/sim.c),
 * and the design-vector table and environment (src/params.c, src/env.c), against
 * docs/model.md sections 8, 9.1 and 11:
 *   - the initial state and start-up rules;
 *   - the objective assembled from hand-made accumulators;
 *   - the gait state machine replayed by an independent implementation of
 *     the rules (heel strike, scuff, toe-off debounce, late swing) on the
 *     observables of a stepped 10 s run of the initial guess, with J_vel and
 *     J_head recomputed from the same observables;
 *   - gait_eval on the guess: no fall, alternating steps, speed, a golden
 *     objective, bit-identical results (twice, from two threads, after other
 *     vectors);
 *   - bad input and extreme parameter vectors;
 *   - the parameter table, its text form and the environment setters. */
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include "../gait.h"
#include "../src/gait_internal.h"
#include "harness.h"
#include "golden.h"
#include "model0.h"

#define Y_ACT (2 * GAIT_NQ)
#define Y_LCE (2 * GAIT_NQ + GAIT_NMUSCLE)

/* Golden figures of gait_eval(guess, default env), to the bit (golden.h); a
 * deliberate change of the model or of the default integration settings
 * changes them: update them then, and say why. */
static const double golden_objective = GOLDEN_GUESS_OBJECTIVE;
static const double golden_t_fall = 10.0;

static double fwd(const gait_model *m, const double v[2])
{
    return v[0] * m->ground_t[0] + v[1] * m->ground_t[1];
}

static double Qpen(double d, double e) { return fabs(d) > e ? d * d : 0.0; }

/* ------------------------------------------------------ initial state */

/* Lowest point of the lowest contact sphere above the ground (m). */
static double clearance(const gait_model *m, const double *q)
{
    double low = 1e300, c[2];
    int i;
    for (i = 0; i < GAIT_NSPHERE; i++) {
        gait_point(m, q, NULL, m->sphere_point[i], c, NULL);
        if (c[0] * m->ground_n[0] + c[1] * m->ground_n[1] < low)
            low = c[0] * m->ground_n[0] + c[1] * m->ground_n[1];
    }
    return low - m->sphere_radius;
}

static void test_initial_state(void)
{
    static gait_sim s;
    double p[GAIT_NPARAM], lmtu[GAIT_NMUSCLE];
    gait_env env;
    gaitM_joints j;
    gait_frame f;
    int i;

    /* the guess on level ground: y(0) = 1.0861 (model.md sec. 9.1), left
     * foot in stance, right leg in early swing, th_TO = lean(0). The left
     * foot is flat (thigh vertical, shank back 0.0873, ankle 0.0873), so its
     * sole, r below the sphere centres and 0.09 m below the ankle in either
     * model version, is 2 mm deep at y = 0.5 + 0.5 cos(0.0873) + 0.09 - 0.002
     * = 1.0861; the clearance counts from the sphere's bottom, r = 0.03 m
     * below its centre (version 2) */
    CHECK(TM->sphere_radius == 0.03);
    gait_params_guess(p);
    CHECK(gait_sim_init(&s, p, NULL) == GAIT_OK);
    CHECK_NEAR(s.ode.y[GAIT_Q_Y], 1.0861, 5e-5);
    CHECK_NEAR(s.ode.y[GAIT_Q_Y], 0.5 + 0.5 * cos(0.0873) + 0.09 - 0.002, 1e-12);
    CHECK_NEAR(clearance(&s.model, s.ode.y), -0.002, 1e-14);
    CHECK(s.ode.y[GAIT_Q_X] == 0.0 && s.ode.y[GAIT_Q_LEAN] == 0.0873);
    CHECK(s.ode.y[GAIT_NQ + GAIT_Q_X] == 1.3);
    CHECK(s.mode[0] == GAIT_MODE_EARLY_SWING && s.mode[1] == GAIT_MODE_STANCE);
    CHECK(s.th_to[0] == 0.0873 && s.th_to[1] == 0.0873);
    CHECK(s.heel_strikes[0] == 0 && s.heel_strikes[1] == 0);
    CHECK(s.hist_count == 1 && s.head_t == 0.0 && s.nsample == 1);
    gait_sim_frame(&s, &f);
    CHECK(f.touch[0] == 0 && f.touch[1] == 1);
    CHECK(f.mode[0] == GAIT_MODE_EARLY_SWING && f.mode[1] == GAIT_MODE_STANCE);
    /* muscles: a = 0.01, tendon at slack length */
    gaitM_joints_from_q(s.ode.y, s.ode.y + GAIT_NQ, &j);
    gaitM_lengths(TM, &j, lmtu);
    for (i = 0; i < GAIT_NMUSCLE; i++) {
        CHECK(s.ode.y[Y_ACT + i] == 0.01);
        CHECK_NEAR(s.ode.y[Y_LCE + i], lmtu[i] - gaitM_lslack(TM, i), 1e-15);
        CHECK(f.muscle_force[i] < 1e-9);
    }

    /* clearance on an incline, for another pose; x(0) has no effect */
    gait_env_default(&env);
    env.incline = 0.1137;
    p[57] = 0.0137;
    p[58] = -0.0513, p[59] = 0.4417, p[61] = -0.1931;
    CHECK(gait_sim_init(&s, p, &env) == GAIT_OK);
    CHECK_NEAR(clearance(&s.model, s.ode.y), 0.0137, 1e-13);
    CHECK(s.mode[0] == GAIT_MODE_EARLY_SWING && s.mode[1] == GAIT_MODE_EARLY_SWING);
    CHECK(s.th_to[0] == -0.0513 && s.th_to[1] == -0.0513);

    /* both feet flat on the ground, right ankle ahead: both in stance, the
     * left (further back) has the older heel strike, so it trails */
    gait_params_guess(p);
    p[58] = 0.0731;                        /* lean */
    p[59] = 0.0731 + 0.2137, p[60] = 0.0;  /* right thigh 0.2137 forward */
    p[61] = -0.2137;                       /* right foot flat */
    p[62] = 0.0731 - 0.2137, p[63] = 0.0;  /* left thigh 0.2137 back */
    p[64] = 0.2137;                        /* left foot flat */
    CHECK(gait_sim_init(&s, p, NULL) == GAIT_OK);
    CHECK(s.mode[0] == GAIT_MODE_STANCE && s.mode[1] == GAIT_MODE_STANCE);
    CHECK(s.last_hs[1] < s.last_hs[0]);
    CHECK(s.last_hs[0] < 0.0); /* neither start counts as a heel strike */
    CHECK(s.heel_strikes[0] == 0 && s.heel_strikes[1] == 0);
    /* mirrored: right further back is older */
    p[59] = 0.0731 - 0.2137, p[61] = 0.2137;
    p[62] = 0.0731 + 0.2137, p[64] = -0.2137;
    CHECK(gait_sim_init(&s, p, NULL) == GAIT_OK);
    CHECK(s.mode[0] == GAIT_MODE_STANCE && s.mode[1] == GAIT_MODE_STANCE);
    CHECK(s.last_hs[0] < s.last_hs[1]);

    /* an extreme hip flexion floors ILPSO_l's CE length at 0.1 l_opt */
    gait_params_guess(p);
    p[62] = 2.1;
    CHECK(gait_sim_init(&s, p, NULL) == GAIT_OK);
    CHECK(s.ode.y[Y_LCE + 8 + GAIT_M_ILPSO] == 0.1 * 0.11);
    gaitM_joints_from_q(s.ode.y, s.ode.y + GAIT_NQ, &j);
    gaitM_lengths(TM, &j, lmtu);
    CHECK(lmtu[8 + GAIT_M_ILPSO] - 0.10 < 0.011);
    CHECK_NEAR(s.ode.y[Y_LCE + GAIT_M_ILPSO], lmtu[GAIT_M_ILPSO] - 0.10, 1e-15);
}

/* ---------------------------------------------------------- objective */

/* A hand-made simulation record: accumulators only. */
static void crafted(gait_sim *s, double load)
{
    memset(s, 0, sizeof *s);
    s->magic = GAIT_SIM_MAGIC;
    gait_env_default(&s->env);
    s->env.load = load;
    CHECK(gait_model_init(&s->model, 0.0, load) == GAIT_OK);
}

static void test_objective_terms(void)
{
    static gait_sim s;
    gait_result r;

    /* a fall at 2.385 s with no J_vel sample */
    crafted(&s, 0.0);
    s.end_reason = GAIT_END_FALL;
    s.t_end = 2.385;
    s.jhead_sum = 0.3713, s.nsample = 239;
    s.effort_sum = 80.0 * 3.17 * 239;
    gait_sim_result(&s, &r);
    CHECK_REL(r.j_fail, (10.0 - 2.385) / 2.385, 1e-15, 0);
    CHECK(r.t_fall == 2.385 && r.t_end == 2.385);
    CHECK(r.j_vel == 1.5 * 1.5);
    CHECK_REL(r.j_head, 0.3713 / 239, 1e-15, 0);
    CHECK_REL(r.j_effort, 3.17, 1e-14, 0);
    CHECK_REL(r.objective, 500000 * r.j_fail + 50 * 2.25 + 25 * r.j_head + 3.17, 1e-15, 0);
    CHECK(r.end_reason == GAIT_END_FALL);

    /* the range stop and an integrator failure count as falls too; a fall
     * at once is charged with T_fall = 1e-3 */
    s.end_reason = GAIT_END_RANGE;
    s.t_end = 0.0;
    gait_sim_result(&s, &r);
    CHECK_REL(r.j_fail, 10.0 / 1e-3, 1e-15, 0);
    s.end_reason = GAIT_END_INTEGRATOR;
    s.t_end = 0.0004;
    gait_sim_result(&s, &r);
    CHECK_REL(r.j_fail, (10.0 - 0.0004) / 1e-3, 1e-15, 0);
    s.t_end = 0.0123;
    gait_sim_result(&s, &r);
    CHECK_REL(r.j_fail, (10.0 - 0.0123) / 0.0123, 1e-15, 0);
    /* a budget stop is no fall, but it is charged as one at t_end, with
     * its reason and status passed on (model.md sec. 11) */
    s.end_reason = GAIT_END_BUDGET;
    s.end_status = GAIT_EMAXEVALS;
    s.t_end = 7.385;
    gait_sim_result(&s, &r);
    CHECK_REL(r.j_fail, (10.0 - 7.385) / 7.385, 1e-15, 0);
    CHECK(r.t_fall == 7.385 && r.t_end == 7.385);
    CHECK(r.end_reason == GAIT_END_BUDGET && r.end_status == GAIT_EMAXEVALS);
    CHECK(r.objective > 500000.0 * 0.35);
    s.end_status = GAIT_OK;

    /* reaching the duration: no failure term; J_vel is the mean sample;
     * the effort is per kg of body plus load */
    crafted(&s, 16.0);
    s.end_reason = GAIT_END_TIME;
    s.t_end = 10.0;
    s.jvel_sum = 0.4137, s.jvel_n = 7;
    s.jhead_sum = 1.25, s.nsample = 1001;
    s.effort_sum = 4.2 * 96.0 * 1001;
    s.met_sum = 3.9 * 1001, s.hpe_sum = 17.3 * 1001;
    s.heel_strikes[0] = 4, s.heel_strikes[1] = 3;
    s.env.target_speed = 1.37; /* not used when there are samples */
    gait_sim_result(&s, &r);
    CHECK(r.j_fail == 0.0 && r.t_fall == 10.0);
    CHECK_REL(r.j_vel, 0.4137 / 7, 1e-15, 0);
    CHECK_REL(r.j_head, 1.25 / 1001, 1e-15, 0);
    CHECK_REL(r.j_effort, 4.2, 1e-14, 0);
    CHECK_REL(r.objective, 50 * 0.4137 / 7 + 25 * 1.25 / 1001 + 4.2, 1e-14, 0);
    CHECK_REL(r.metabolic, 3.9, 1e-14, 0);
    CHECK_REL(r.hpe, 17.3, 1e-14, 0);
    CHECK(r.heel_strikes == 7 && r.heel_strikes_leg[0] == 4 && r.heel_strikes_leg[1] == 3);
    /* no sample at all: J_vel = v_target^2 of the environment */
    s.jvel_n = 0, s.jvel_sum = 0.0;
    gait_sim_result(&s, &r);
    CHECK_REL(r.j_vel, 1.37 * 1.37, 1e-15, 0);
    /* the weights, one term at a time */
    s.nsample = 0, s.jvel_n = 1, s.jvel_sum = 0.0;
    gait_sim_result(&s, &r);
    CHECK(r.objective == 0.0);
    s.jvel_sum = 0.3;
    gait_sim_result(&s, &r);
    CHECK_REL(r.objective, 50 * 0.3, 1e-15, 0);
    s.jvel_sum = 0.0, s.jhead_sum = 0.3, s.nsample = 1, s.effort_sum = 0.0;
    gait_sim_result(&s, &r);
    CHECK_REL(r.objective, 25 * 0.3, 1e-15, 0);
    s.jhead_sum = 0.0, s.effort_sum = 96.0 * 0.3;
    gait_sim_result(&s, &r);
    CHECK_REL(r.objective, 0.3, 1e-15, 0);
    s.effort_sum = 0.0, s.end_reason = GAIT_END_FALL, s.t_end = 5.0;
    gait_sim_result(&s, &r);
    CHECK_REL(r.objective, 500000 * 1.0, 1e-15, 0);
    /* NULL-safe; a NULL or never-initialised sim is not a perfect score */
    gait_sim_result(&s, NULL);
    gait_sim_result(NULL, &r);
    CHECK(r.objective == GAIT_OBJECTIVE_INVALID && r.end_status == GAIT_EINVAL);
    s.magic = 0;
    gait_sim_result(&s, &r);
    CHECK(r.objective == GAIT_OBJECTIVE_INVALID && r.end_status == GAIT_EINVAL);
}

/* J_vel's step rules through real short runs of the guess (its first heel
 * strike, right, at about 0.18 s): the final step is charged, a final step
 * shorter than 1 ms is not. */
static void test_final_step(void)
{
    static gait_sim s;
    double p[GAIT_NPARAM], t_hs = 0.0, x_hs = 0.0, x0, v1, c[2];
    gait_env env;
    gait_result r;
    int k;
    gait_params_guess(p);
    gait_env_default(&env);
    env.duration = 0.5;
    CHECK(gait_sim_init(&s, p, &env) == GAIT_OK);
    gait_com(&s.model, s.ode.y, NULL, c, NULL);
    x0 = c[0];
    while (gait_sim_step(&s) == GAIT_OK)
        if (s.heel_strikes[0] + s.heel_strikes[1] == 1 && t_hs == 0.0) {
            t_hs = s.ode.t;
            gait_com(&s.model, s.ode.y, NULL, c, NULL);
            x_hs = c[0];
        }
    gait_sim_result(&s, &r);
    CHECK(r.heel_strikes == 1 && r.heel_strikes_leg[0] == 1);
    CHECK(t_hs > 0.1 && t_hs < 0.3);
    gait_com(&s.model, s.ode.y, NULL, c, NULL);
    v1 = (x_hs - x0) / t_hs;
    CHECK(s.jvel_n == 2);
    CHECK_REL(r.j_vel, 0.5 * (Qpen(v1 - 1.5, 0.05) + Qpen((c[0] - x_hs) / (0.5 - t_hs) - 1.5, 0.05)),
              1e-12, 0);

    /* the run ends 0.6 ms after that heel strike: no final sample; ending
     * 1.6 ms after it: a final sample; ending at it: none */
    for (k = 0; k < 3; k++) {
        double extra = k == 0 ? 0.0006 : k == 1 ? 0.0016 : 0.0;
        env.duration = t_hs + extra;
        CHECK(gait_sim_init(&s, p, &env) == GAIT_OK);
        gait_sim_run(&s);
        gait_sim_result(&s, &r);
        CHECK(r.heel_strikes == 1 && r.end_reason == GAIT_END_TIME);
        CHECK(s.jvel_n == (k == 1 ? 2 : 1));
        if (k != 1) CHECK_REL(r.j_vel, Qpen(v1 - 1.5, 0.05), 1e-12, 0);
    }

    /* standing still is charged: start at rest, 0.8 s; whatever it does, the
     * final step from t = 0 counts at its own (low) speed */
    p[65] = 0.0;
    env.duration = 0.8;
    CHECK(gait_sim_init(&s, p, &env) == GAIT_OK);
    gait_sim_run(&s);
    gait_sim_result(&s, &r);
    printf("info: start at rest: %d heel strikes, end %d at %.3f s, distance %.3f m, J_vel %.4f\n",
           r.heel_strikes, r.end_reason, r.t_end, r.distance, r.j_vel);
    if (r.heel_strikes == 0) {
        CHECK(s.jvel_n == 1);
        CHECK_REL(r.j_vel, Qpen(r.distance / r.t_end - 1.5, 0.05), 1e-12, 0);
    }
    CHECK(r.j_vel > 1.0);
}

/* ------------------------------------------- the stepped run and oracle */

#define LEAN_RING 4096 /* recent (t, lean) pairs kept for th_TO checks */
#define MAXHS 64

/* The state machine of model.md sec. 8-9, implemented here independently. */
typedef struct oracle {
    int mode[2], hs[2];
    double off[2];
} oracle;

/* Everything the stepped guess run records for the later checks. */
typedef struct run_record {
    long n; /* accepted steps recorded, + 1 for t = 0 */
    double t[LEAN_RING], lean[LEAN_RING];
    int nhs, hs_leg[MAXHS];
    double hs_t[MAXHS], hs_x[MAXHS];
    double x0, x_end, jhead_sum;
    long nsample;
    int mismatches, toe_offs, th_to_bad, rebounds, scuffs, late;
    int hs_early, hs_late; /* heel strikes ending an early / a late swing */
    double first_to[2]; /* s, each leg's first toe-off, -1 if none */
    double min_gap, first_gap; /* s, the shortest and the first stance rebound */
    gait_result result;
} run_record;

static run_record rec;

/* The recorded lean at tq (linear between step ends), searching back from
 * the newest entry of the ring. */
static double lean_at(const run_record *R, double tq)
{
    long k = R->n - 1, lo = R->n > LEAN_RING ? R->n - LEAN_RING : 0;
    while (k > lo && R->t[k % LEAN_RING] > tq) k--;
    if (k == R->n - 1 || R->t[k % LEAN_RING] > tq) return R->lean[k % LEAN_RING];
    {
        double t0 = R->t[k % LEAN_RING], t1 = R->t[(k + 1) % LEAN_RING];
        double l0 = R->lean[k % LEAN_RING], l1 = R->lean[(k + 1) % LEAN_RING];
        return l0 + (l1 - l0) * (tq - t0) / (t1 - t0);
    }
}

/* J_head samples at 100 Hz inside the last accepted step (t_prev, t]. */
static void head_samples(const gait_sim *s, run_record *R)
{
    for (;;) {
        double ts = (double)R->nsample / 100.0, y[GAIT_NSTATE], vh[2], vc[2];
        if (ts > s->ode.t) break;
        gait_ode_dense(&s->ode, ts, y);
        gait_point(&s->model, y, y + GAIT_NQ, GAIT_PT_HEAD, NULL, vh);
        gait_com(&s->model, y, y + GAIT_NQ, NULL, vc);
        R->jhead_sum += Qpen(fwd(&s->model, vh) - fwd(&s->model, vc), 0.2);
        R->nsample++;
    }
}

static void oracle_step(const gait_sim *s, const gait_frame *f, oracle *o, run_record *R)
{
    const gait_model *m = &s->model;
    double ank[2], pos[2], com = fwd(m, f->com), t = f->t;
    int L;
    gait_point(m, f->q, NULL, GAIT_PT_ANKLE_R, pos, NULL);
    ank[0] = fwd(m, pos);
    gait_point(m, f->q, NULL, GAIT_PT_ANKLE_L, pos, NULL);
    ank[1] = fwd(m, pos);
    for (L = 0; L < 2; L++) {
        if (o->mode[L] != GAIT_MODE_STANCE) {
            if (f->touch[L] && ank[L] > ank[1 - L]) {
                if (o->mode[L] == GAIT_MODE_EARLY_SWING) R->hs_early++;
                else R->hs_late++;
                o->mode[L] = GAIT_MODE_STANCE;
                o->hs[L]++;
                o->off[L] = -1.0;
                if (R->nhs < MAXHS) {
                    R->hs_leg[R->nhs] = L;
                    R->hs_t[R->nhs] = t;
                    R->hs_x[R->nhs] = com;
                    R->nhs++;
                }
                continue;
            }
            if (f->touch[L]) R->scuffs++;
            if (o->mode[L] == GAIT_MODE_EARLY_SWING && ank[L] - com > s->param[55]) {
                o->mode[L] = GAIT_MODE_LATE_SWING;
                R->late++;
            }
        } else if (f->touch[L]) {
            if (o->off[L] >= 0.0) {
                if (!R->rebounds) R->first_gap = t - o->off[L];
                R->rebounds++;
                if (t - o->off[L] < R->min_gap) R->min_gap = t - o->off[L];
            }
            o->off[L] = -1.0;
        } else {
            if (o->off[L] < 0.0) o->off[L] = t;
            if (t - o->off[L] >= 0.010) {
                o->mode[L] = GAIT_MODE_EARLY_SWING;
                o->off[L] = -1.0;
                R->toe_offs++;
                if (R->first_to[L] < 0.0) R->first_to[L] = t;
                /* th_TO: the sensed lean, i.e. 5 ms old */
                if (fabs(s->th_to[L] - lean_at(R, t - 0.005)) > 2e-5) R->th_to_bad++;
            }
        }
    }
}

/* Steps params in env to the end, replaying the oracle after every step and
 * recording into R. If inject_leg >= 0, the first step ending at or after
 * inject_t puts that leg into inject_mode (in the simulation and in the
 * oracle alike): stance for an airborne foot, as if it had just lost contact
 * in stance; swing for a foot on the ground, as if it had just scuffed. */
static void replay(const double *p, const gait_env *env, double inject_t, int inject_leg,
                   int inject_mode, run_record *R)
{
    static gait_sim s;
    double c[2];
    gait_frame f;
    oracle o;
    int L, injected = inject_leg < 0;
    memset(R, 0, sizeof *R);
    R->min_gap = R->first_gap = 1.0;
    R->first_to[0] = R->first_to[1] = -1.0;
    CHECK(gait_sim_init(&s, p, env) == GAIT_OK);
    gait_sim_frame(&s, &f);
    for (L = 0; L < 2; L++) {
        o.mode[L] = f.touch[L] ? GAIT_MODE_STANCE : GAIT_MODE_EARLY_SWING;
        o.hs[L] = 0;
        o.off[L] = -1.0;
    }
    R->x0 = fwd(&s.model, f.com);
    R->t[0] = 0.0, R->lean[0] = f.q[GAIT_Q_LEAN], R->n = 1;
    head_samples(&s, R);
    for (;;) {
        int st = gait_sim_step(&s);
        if (s.ode.t == R->t[(R->n - 1) % LEAN_RING]) break; /* no step taken */
        gait_sim_frame(&s, &f);
        R->t[R->n % LEAN_RING] = f.t, R->lean[R->n % LEAN_RING] = f.q[GAIT_Q_LEAN];
        R->n++;
        head_samples(&s, R);
        if (s.end_reason == GAIT_END_NONE || s.end_reason == GAIT_END_TIME) {
            oracle_step(&s, &f, &o, R);
            for (L = 0; L < 2; L++)
                if (s.mode[L] != o.mode[L] || s.heel_strikes[L] != o.hs[L]) R->mismatches++;
        }
        if (st != GAIT_OK) break;
        if (!injected && s.ode.t >= inject_t) {
            if (inject_mode == GAIT_MODE_STANCE)
                CHECK(s.mode[inject_leg] != GAIT_MODE_STANCE && !f.touch[inject_leg]);
            else
                CHECK(s.mode[inject_leg] == GAIT_MODE_STANCE && f.touch[inject_leg]);
            s.mode[inject_leg] = o.mode[inject_leg] = inject_mode;
            s.off_since[inject_leg] = o.off[inject_leg] = -1.0;
            injected = 1;
        }
    }
    gait_com(&s.model, s.ode.y, NULL, c, NULL);
    R->x_end = fwd(&s.model, c);
    gait_sim_result(&s, &R->result);
    CHECK(gait_sim_done(&s));
    CHECK(gait_sim_step(&s) == GAIT_EDONE);
    CHECK(gait_sim_time(&s) == env->duration || R->result.end_reason != GAIT_END_TIME);
}

static void stepped_run(void)
{
    double p[GAIT_NPARAM];
    gait_env env;
    gait_params_guess(p);
    gait_env_default(&env);
    replay(p, &env, 0.0, -1, 0, &rec);
}

/* The toe-off debounce on a crafted rebound: the guess's right foot lands at
 * about 0.18 s; declaring the right leg in stance 6 ms before the landing
 * makes a stance foot that is off the ground for less than 10 ms (no
 * toe-off, no step), 25 ms before it one that is off for longer (a toe-off
 * 10 ms after the debounce starts, then a heel strike at the landing). Each
 * run ends 30 ms after the landing. */
static run_record rec2;
static void test_debounce(void)
{
    double p[GAIT_NPARAM], t_land;
    gait_env env;
    int i;
    gait_params_guess(p);
    gait_env_default(&env);
    t_land = rec.nhs > 0 && rec.hs_leg[0] == 0 ? rec.hs_t[0] : 0.178;

    /* this run goes on to the right foot's next lift-off, which must again
     * wait for the full debounce */
    env.duration = t_land + 0.4;
    replay(p, &env, t_land - 0.006, 0, GAIT_MODE_STANCE, &rec2);
    printf("info: rebound 6 ms before landing: %d rebounds (first gap %.2f ms, shortest %.2f "
           "ms), right toe-off at %.3f s, %d mismatches\n", rec2.rebounds, 1e3 * rec2.first_gap,
           1e3 * rec2.min_gap, rec2.first_to[0], rec2.mismatches);
    CHECK(rec2.mismatches == 0 && rec2.th_to_bad == 0);
    /* the crafted one is the first rebound: off from the step after the
     * injection to the landing, a little under 6 ms (the changed control may
     * move the landing by a fraction of a ms). (Under model version 2
     * the landing heel then bounces once more, for under 2 ms; any rebound is
     * shorter than the debounce, or it would have been a toe-off) */
    CHECK(rec2.rebounds >= 1 && rec2.first_gap < 0.007 && rec2.first_gap > 0.002);
    CHECK(rec2.min_gap < 0.010);
    CHECK(rec2.first_to[0] > t_land + 0.03); /* none in the rebound, one later */
    for (i = 0; i < rec2.nhs; i++) CHECK(rec2.hs_leg[i] == 1 || rec2.hs_t[i] > rec2.first_to[0]);
    env.duration = t_land + 0.03;

    replay(p, &env, t_land - 0.025, 0, GAIT_MODE_STANCE, &rec2);
    printf("info: rebound 25 ms before landing: %d rebounds, %d toe-offs, %d heel strikes, "
           "%d mismatches\n", rec2.rebounds, rec2.toe_offs, rec2.result.heel_strikes,
           rec2.mismatches);
    CHECK(rec2.mismatches == 0 && rec2.th_to_bad == 0);
    CHECK(rec2.rebounds == 0 && rec2.toe_offs == 1);
    CHECK(rec2.result.heel_strikes_leg[0] == 1);
    for (i = 0; i < rec2.nhs; i++) CHECK(rec2.hs_leg[i] == 0 && rec2.hs_t[i] > t_land - 0.01);

    /* a scuff: 40 ms after the right landing, put the left leg (in stance,
     * foot down, behind the right ankle) into early swing: its touch is not a
     * heel strike while its ankle is behind */
    env.duration = t_land + 0.07;
    replay(p, &env, t_land + 0.04, 1, GAIT_MODE_EARLY_SWING, &rec2);
    printf("info: scuff: %d scuff steps, %d heel strikes, %d mismatches\n", rec2.scuffs,
           rec2.result.heel_strikes, rec2.mismatches);
    CHECK(rec2.mismatches == 0);
    CHECK(rec2.scuffs >= 5);
    CHECK(rec2.result.heel_strikes_leg[1] == 0);
}

static void test_state_machine(void)
{
    const gait_result *r = &rec.result;
    double jv = 0.0, tprev = 0.0, xprev = rec.x0;
    int i, repeats = 0, first_alt = -1;
    printf("info: guess run: %ld steps, %d heel strikes (%d from early swing, %d from late), "
           "%d toe-offs, %d late-swing entries, %d stance rebounds (shortest %.2f ms), %d scuff "
           "steps, %d mode mismatches\n",
           rec.n - 1, rec.nhs, rec.hs_early, rec.hs_late, rec.toe_offs, rec.late, rec.rebounds,
           1e3 * rec.min_gap, rec.scuffs, rec.mismatches);
    CHECK(rec.mismatches == 0);
    CHECK(rec.th_to_bad == 0);
    CHECK(rec.toe_offs >= 10);
    /* the replay exercises every transition of the swing, several times:
     * early -> late, late -> stance and early -> stance (a foot that lands
     * before its ankle is p[55] ahead of the COM). Under model version 1 this
     * run entered late swing at least 10 times (the test asked for that);
     * under version 2 it does in 5 of its 18 steps and lands from early swing
     * in the others. Each swing enters late swing at most once, and a late
     * swing ends in a heel strike or at the end of the run. */
    CHECK(rec.late >= 3 && rec.hs_late >= 3 && rec.hs_early >= 3);
    CHECK(rec.hs_early + rec.hs_late == rec.nhs);
    CHECK(rec.late <= rec.toe_offs + 1 && rec.hs_late <= rec.late && rec.late <= rec.hs_late + 2);

    /* J_vel from the heel strikes and the final step, recomputed */
    CHECK(rec.nhs == r->heel_strikes && rec.nhs < MAXHS);
    for (i = 0; i < rec.nhs; i++) {
        if (rec.hs_t[i] - tprev >= 1e-3) jv += Qpen((rec.hs_x[i] - xprev) / (rec.hs_t[i] - tprev) - 1.5, 0.05);
        tprev = rec.hs_t[i], xprev = rec.hs_x[i];
    }
    jv += Qpen((rec.x_end - xprev) / (10.0 - tprev) - 1.5, 0.05);
    CHECK_REL(r->j_vel, jv / (rec.nhs + 1), 1e-12, 0);
    /* J_head from the 100 Hz samples, recomputed from the dense output */
    CHECK(rec.nsample == 1001);
    CHECK_REL(r->j_head, rec.jhead_sum / (double)rec.nsample, 1e-12, 0);
    /* J_effort is the metabolic power plus 0.005 HPE, per kg */
    CHECK_REL(r->j_effort, (r->metabolic + 0.005 * r->hpe) / 80.0, 1e-12, 0);
    CHECK_REL(r->objective, 50 * r->j_vel + 25 * r->j_head + r->j_effort, 1e-15, 0);
    CHECK_REL(r->distance, rec.x_end - rec.x0, 1e-15, 0);

    /* heel strikes alternate once the start-up is over. (Under model
     * version 1, at about 1 s the landing left foot of the guess rebounded
     * for 14.8 ms, longer than the debounce, so it toed off and struck again:
     * by the rules of model.md sec. 8 a second left step. Under version 2
     * the guess's 18 strikes alternate from the first; one repeat in the
     * start-up stays allowed.) */
    for (i = 1; i < rec.nhs; i++)
        if (rec.hs_leg[i] == rec.hs_leg[i - 1]) {
            repeats++;
            first_alt = i;
        }
    printf("info: heel strikes:");
    for (i = 0; i < rec.nhs; i++) printf(" %c%.3f", rec.hs_leg[i] ? 'L' : 'R', rec.hs_t[i]);
    printf("\n");
    CHECK(repeats <= 1);
    CHECK(first_alt < 0 || rec.hs_t[first_alt] < 1.5);
    for (i = 1; i < rec.nhs; i++)
        if (rec.hs_t[i] > 1.5) CHECK(rec.hs_leg[i] != rec.hs_leg[i - 1]);
}

/* ------------------------------------------------------ gait_eval */

typedef struct job {
    const double *p;
    const gait_env *env;
    gait_result r;
    int status;
} job;

static void *eval_job(void *arg)
{
    job *j = (job *)arg;
    j->status = gait_eval(j->p, j->env, &j->r);
    return NULL;
}

static void test_eval_guess(void)
{
    double p[GAIT_NPARAM], q[GAIT_NPARAM];
    gait_result r, r2;
    pthread_t th[2];
    job jobs[2];
    gait_env env;
    int i;
    gait_params_guess(p);
    CHECK(gait_eval(p, NULL, &r) == GAIT_OK);
    printf("info: guess: objective %.17g, T_fall %.17g, speed %.4f m/s, heel strikes %d + %d, "
           "J_vel %.5g, J_head %.5g, J_effort %.5g, steps %ld, evals %ld\n",
           r.objective, r.t_fall, r.speed, r.heel_strikes_leg[0], r.heel_strikes_leg[1],
           r.j_vel, r.j_head, r.j_effort, r.steps, r.evals);
    CHECK(r.end_reason == GAIT_END_TIME && r.t_fall == 10.0 && r.t_end == 10.0);
    CHECK(r.j_fail == 0.0);
    CHECK(r.heel_strikes_leg[0] >= 5 && r.heel_strikes_leg[1] >= 5);
    CHECK(r.speed > 1.0 && r.speed < 1.5);
    CHECK(gaitF_isfinite(r.objective) && r.objective > 0.0);
    if (r.objective != golden_objective)
        printf("FAIL   guess objective %a, golden %a\n", r.objective, golden_objective);
    CHECK(r.objective == golden_objective);
    CHECK_REL(r.t_fall, golden_t_fall, 1e-6, 0);
    /* the same bits as the stepped run (gait_eval is gait_sim_run) */
    CHECK(memcmp(&r, &rec.result, sizeof r) == 0);
    /* two threads at once, one with the default env given explicitly */
    gait_env_default(&env);
    for (i = 0; i < 2; i++) {
        jobs[i].p = p;
        jobs[i].env = i ? &env : NULL;
        jobs[i].status = -99;
        CHECK(pthread_create(&th[i], NULL, eval_job, &jobs[i]) == 0);
    }
    for (i = 0; i < 2; i++) {
        CHECK(pthread_join(th[i], NULL) == 0);
        CHECK(jobs[i].status == GAIT_OK);
        CHECK(memcmp(&jobs[i].r, &r, sizeof r) == 0);
    }
    /* after other vectors (and a failing one) in between */
    memcpy(q, p, sizeof q);
    q[16] = 1.7317, q[65] = 1.1;
    env.duration = 1.5;
    CHECK(gait_eval(q, &env, &r2) == GAIT_OK);
    q[3] = NAN;
    CHECK(gait_eval(q, &env, &r2) == GAIT_EINVAL);
    CHECK(gait_eval(p, NULL, &r2) == GAIT_OK);
    CHECK(memcmp(&r, &r2, sizeof r) == 0);
    /* the shipped default evaluates too */
    gait_params_default(q);
    for (i = 0; i < GAIT_NPARAM; i++) CHECK(gaitF_isfinite(q[i]));
}

/* ---------------------------------------------------------- bad input */

static void expect_invalid(const double *p, const gait_env *env)
{
    gait_result r;
    memset(&r, 0, sizeof r);
    CHECK(gait_eval(p, env, &r) == GAIT_EINVAL);
    CHECK(r.objective == GAIT_OBJECTIVE_INVALID);
}

static void test_bad_input(void)
{
    static gait_sim s;
    double p[GAIT_NPARAM], bad[3];
    gait_env env, e;
    gait_result r;
    int i, k;
    gait_params_guess(p);
    gait_env_default(&env);
    bad[0] = NAN, bad[1] = HUGE_VAL, bad[2] = -HUGE_VAL;

    expect_invalid(NULL, NULL);
    expect_invalid(NULL, &env);
    CHECK(gait_eval(p, NULL, NULL) == GAIT_EINVAL);
    for (i = 0; i < GAIT_NPARAM; i++)
        for (k = 0; k < 3; k++) {
            double keep = p[i];
            if (k > 0 && i % 5) continue; /* NaN everywhere, Inf at a fifth */
            p[i] = bad[k];
            expect_invalid(p, NULL);
            p[i] = keep;
        }
    e = env, e.load = -0.001, expect_invalid(p, &e);
    e = env, e.load = 1000.5, expect_invalid(p, &e);
    e = env, e.incline = nextafter(GAIT_PI / 4, 1.0), expect_invalid(p, &e);
    e = env, e.incline = -0.8, expect_invalid(p, &e);
    e = env, e.incline = NAN, expect_invalid(p, &e);
    e = env, e.duration = 0.0, expect_invalid(p, &e);
    e = env, e.duration = -2.0, expect_invalid(p, &e);
    e = env, e.duration = NAN, expect_invalid(p, &e);
    e = env, e.rtol = NAN, expect_invalid(p, &e);
    e = env, e.atol = NAN, expect_invalid(p, &e);
    e = env, e.rtol = 0.0, expect_invalid(p, &e);
    e = env, e.h_max = 0.0051, expect_invalid(p, &e);
    e = env, e.h_init = 2 * env.h_max, expect_invalid(p, &e);
    e = env, e.h_min = 0.0, expect_invalid(p, &e);
    e = env, e.max_evals = 6, expect_invalid(p, &e);
    e = env, e.max_evals = -1, expect_invalid(p, &e);
    e = env, e.max_steps = -1, expect_invalid(p, &e);
    e = env, e.target_speed = -0.1, expect_invalid(p, &e);
    CHECK(gait_env_check(&env) == GAIT_OK);
    CHECK(gait_env_check(NULL) == GAIT_EINVAL);

    /* max_evals = 7 is valid: one start call, one step, then the budget
     * stops the run (a budget end, its status returned), with a finite
     * objective charged as a fall */
    e = env, e.max_evals = 7;
    CHECK(gait_eval(p, &e, &r) == GAIT_EMAXEVALS);
    CHECK(r.evals <= 7 && r.end_reason == GAIT_END_BUDGET);
    CHECK(r.end_status == GAIT_EMAXEVALS);
    CHECK(gaitF_isfinite(r.objective) && r.objective > 500000.0 * 1000);

    /* the step API */
    CHECK(gait_sim_init(NULL, p, NULL) == GAIT_EINVAL);
    CHECK(gait_sim_init(&s, NULL, NULL) == GAIT_EINVAL);
    CHECK(gait_sim_done(&s));
    CHECK(gait_sim_step(&s) == GAIT_EDONE);
    CHECK(gait_sim_step(NULL) == GAIT_EINVAL);
    CHECK(gait_sim_run(NULL) == GAIT_EINVAL);
    CHECK(gait_sim_done(NULL));
}

/* Extreme but finite vectors: a finite objective within max_evals. */
static void test_extreme(void)
{
    double p[GAIT_NPARAM];
    unsigned long seed = 2385u;
    gait_env env;
    gait_result r;
    int c, i, st;
    gait_env_default(&env);
    env.duration = 1.0;
    env.max_evals = 30000;
    for (c = 0; c < 6; c++) {
        for (i = 0; i < GAIT_NPARAM; i++) {
            seed = seed * 6364136223846793005ul + 1442695040888963407ul;
            if (c == 0) p[i] = 1e6;
            else if (c == 1) p[i] = -1e6;
            else if (c == 2) p[i] = (seed >> 40 & 1 ? 1 : -1) * pow(10.0, (double)((seed >> 20) % 601) / 2.0);
            else if (c == 3) p[i] = (seed >> 40 & 1 ? 1 : -1) * 1e300 * (double)(seed >> 33 & 1023) / 1023.0;
            else if (c == 4) p[i] = gait_param_guess(i) + (double)((long)(seed >> 44) - 524288) * 1e-4;
            else p[i] = (i % 2 ? 1.79e308 : -1.79e308);
        }
        st = gait_eval(p, &env, &r);
        CHECK(st == (r.end_reason == GAIT_END_BUDGET ? r.end_status : GAIT_OK));
        CHECK(gaitF_isfinite(r.objective) && r.objective >= 0.0);
        CHECK(gaitF_isfinite(r.j_vel) && gaitF_isfinite(r.j_head) && gaitF_isfinite(r.j_effort));
        CHECK(gaitF_isfinite(r.distance) && gaitF_isfinite(r.speed));
        CHECK(r.evals <= env.max_evals);
        CHECK(r.end_reason != GAIT_END_NONE);
        printf("info: extreme vector %d: objective %.6g, end %d (status %d) at %.4g s, %ld evals\n",
               c, r.objective, r.end_reason, r.end_status, r.t_end, r.evals);
    }
}

/* ---------------------------------------------------------- parameters */

static void test_param_table(void)
{
    /* model.md sec. 9.1, typed in again: the guess of every variable */
    static const double guess[GAIT_NPARAM] = {
        0.05, 0.05, 0.05, 0.01, 0.09, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01,
        0.01, 0.01, 0.01, 1.2, 1.1, 0.71, 0.3, 1.1, 1.15, 2.0, 0.1745, 1.91, 0.25,
        1.91, 0.25, 1.91, 0.25, 0.105, 0.3, 0.05, 0.25, 0.25, 1.1, 0.71, 0.65, 0.4,
        1.15, 0.35, 0.6, 4.0, 0.85, 0, 0, 0.1, 0, 0, 0, 0, 0, 0, 0.35, 0, 0.3,
        0, -0.002, 0.0873, 0.698, 0.0873, 0, 0.0873, 0.0873, 0.0873,
        1.3, 0, 0, 0, 0, 0, 0, 0, 0};
    static const struct { int i; const char *name; double lo, hi; } spot[] = {
        {0, "S_ST_ILPSO", 0, 1},     {7, "S_ST_TA", 0, 1},       {8, "S_SW_ILPSO", 0, 1},
        {16, "G_SOL", 0, 5},         {17, "G_TA_ST", 0, 10},     {18, "H_TA_ST", 0.3, 1.5},
        {22, "K_KNEE", 0, 10},       {23, "KNEE_OFF", 0, 0.8},   {25, "KD_HAMS", 0, 2},
        {30, "TH_REF", -0.3, 0.5},   {34, "DSI_ILPSO", 0, 1},    {42, "G_HAMS_ILPSO", 0, 10},
        {46, "KNEE_REF", 0, 1.2},    {53, "THIGH_REF", -0.2, 0.8}, {54, "C_V", -0.5, 0.5},
        {55, "d_SWING", -0.3, 0.6},  {56, "q0_x", 0, 0},         {57, "q0_clearance", -0.01, 0.03},
        {59, "q0_hip_r", 0.198, 1.198}, {60, "q0_knee_r", 0, 1.2}, {65, "qd0_x", 0.5, 2.5},
        {66, "qd0_y", -1, 1},        {73, "qd0_ankle_l", -10, 10},
    };
    /* the controller's internal indices name the same variables */
    static const struct { int i; const char *name; } enums[] = {
        {P_S_ST, "S_ST_ILPSO"}, {P_S_SW, "S_SW_ILPSO"}, {P_G_SOL, "G_SOL"},
        {P_G_TA_ST, "G_TA_ST"}, {P_H_TA_ST, "H_TA_ST"}, {P_G_SOL_TA, "G_SOL_TA"},
        {P_G_GAS, "G_GAS"}, {P_G_VAS, "G_VAS"}, {P_K_KNEE, "K_KNEE"}, {P_KNEE_OFF, "KNEE_OFF"},
        {P_KP_HAMS, "KP_HAMS"}, {P_KD_HAMS, "KD_HAMS"}, {P_KP_GMAX, "KP_GMAX"},
        {P_KD_GMAX, "KD_GMAX"}, {P_KP_ILPSO, "KP_ILPSO"}, {P_KD_ILPSO, "KD_ILPSO"},
        {P_TH_REF, "TH_REF"}, {P_DSI_VAS, "DSI_VAS"}, {P_DSI_RF, "DSI_RF"},
        {P_DSI_GMAX, "DSI_GMAX"}, {P_DSI_ILPSO, "DSI_ILPSO"}, {P_G_TA_SW, "G_TA_SW"},
        {P_H_TA_SW, "H_TA_SW"}, {P_G_HAMS, "G_HAMS"}, {P_G_GMAX, "G_GMAX"},
        {P_K_LEAN, "K_LEAN"}, {P_G_ILPSO, "G_ILPSO"}, {P_H_ILPSO, "H_ILPSO"},
        {P_G_HAMS_ILPSO, "G_HAMS_ILPSO"}, {P_H_HAMS, "H_HAMS"}, {P_KP_VAS_LS, "KP_VAS_LS"},
        {P_KD_VAS_LS, "KD_VAS_LS"}, {P_KNEE_REF, "KNEE_REF"}, {P_KP_HAMS_LS, "KP_HAMS_LS"},
        {P_KD_HAMS_LS, "KD_HAMS_LS"}, {P_KP_GMAX_LS, "KP_GMAX_LS"},
        {P_KD_GMAX_LS, "KD_GMAX_LS"}, {P_KP_ILPSO_LS, "KP_ILPSO_LS"},
        {P_KD_ILPSO_LS, "KD_ILPSO_LS"}, {P_THIGH_REF, "THIGH_REF"}, {P_C_V, "C_V"},
        {P_D_SWING, "d_SWING"}, {P_Q0, "q0_x"}, {P_QD0, "qd0_x"},
    };
    double p[GAIT_NPARAM];
    int i, k;
    CHECK(gait_param_count() == 74 && GAIT_NPARAM == 74);
    gait_params_guess(p);
    for (i = 0; i < GAIT_NPARAM; i++) {
        const char *n = gait_param_name(i);
        CHECK(n != NULL && n[0] != '\0' && gait_param_unit(i) != NULL);
        if (!n) continue;
        CHECK(gait_param_index(n) == i);
        for (k = 0; k < i; k++) CHECK(strcmp(n, gait_param_name(k)) != 0);
        CHECK(gait_param_guess(i) == guess[i] && p[i] == guess[i]);
        CHECK(gait_param_lower(i) <= guess[i] && guess[i] <= gait_param_upper(i));
    }
    for (i = 0; i < (int)(sizeof spot / sizeof spot[0]); i++) {
        CHECK(gait_param_name(spot[i].i) && strcmp(gait_param_name(spot[i].i), spot[i].name) == 0);
        CHECK(gait_param_lower(spot[i].i) == spot[i].lo);
        CHECK(gait_param_upper(spot[i].i) == spot[i].hi);
    }
    for (i = 0; i < (int)(sizeof enums / sizeof enums[0]); i++)
        CHECK(gait_param_index(enums[i].name) == enums[i].i);
    CHECK(strcmp(gait_param_name(58), "q0_trunk_lean") == 0);
    CHECK(strcmp(gait_param_name(64), "q0_ankle_l") == 0);
    CHECK(gait_param_name(-1) == NULL && gait_param_name(74) == NULL);
    CHECK(gait_param_unit(74) == NULL && gait_param_guess(74) == 0.0);
    CHECK(gait_param_lower(-3) == 0.0 && gait_param_upper(99) == 0.0);
    CHECK(gait_param_index("K_knee") == -1 && gait_param_index(NULL) == -1);
    CHECK(gait_param_index("") == -1);
}

static void test_param_text(void)
{
    static char buf[8192];
    double p[GAIT_NPARAM], q[GAIT_NPARAM], keep[GAIT_NPARAM];
    unsigned long seed = 977u;
    size_t n;
    int i, line;

    /* round trip, bit for bit, of awkward values */
    for (i = 0; i < GAIT_NPARAM; i++) {
        seed = seed * 6364136223846793005ul + 1442695040888963407ul;
        p[i] = ((double)(seed >> 11) / 9007199254740992.0 - 0.5) *
               pow(10.0, (double)((int)(seed % 601) - 300));
    }
    p[0] = -0.0, p[1] = 4.9406564584124654e-324, p[2] = 1.7976931348623157e308;
    p[3] = 0.1 + 0.2, p[4] = -2.385e-7;
    n = gait_params_format(p, buf, sizeof buf);
    CHECK(n > 0 && n < sizeof buf && strlen(buf) == n);
    gait_params_guess(q);
    CHECK(gait_params_parse(buf, n, q, &line) == GAIT_OK && line == 0);
    CHECK(memcmp(p, q, sizeof p) == 0);
    /* a short buffer: the needed length, a NUL-terminated prefix */
    CHECK(gait_params_format(p, buf, 40) == n && strlen(buf) < 40);
    CHECK(gait_params_format(p, NULL, 0) == n);

    /* comments, blank lines, tabs, CRLF; others keep their values; the
     * text need not be NUL-terminated */
    {
        const char *t = "# a gait\n\n  G_SOL\t1.2385  # tuned\r\nd_SWING -0.0713\n\nTH_REF 0.2 xyz";
        gait_params_guess(p);
        memcpy(q, p, sizeof q);
        CHECK(gait_params_parse(t, strlen(t) - strlen("TH_REF 0.2 xyz"), q, &line) == GAIT_OK);
        CHECK(q[16] == 1.2385 && q[55] == -0.0713 && q[30] == p[30]);
        for (i = 0; i < GAIT_NPARAM; i++)
            if (i != 16 && i != 55) CHECK(q[i] == p[i]);
        CHECK(gait_params_parse("", 0, q, NULL) == GAIT_OK);
    }

    /* errors: the 1-based line and p unchanged */
    {
        static const struct { const char *text; int line; } bad[] = {
            {"G_SOL 1.5\nK_KNEE 2\nNOPE 1\n", 3},
            {"G_SOL 1.2.3\n", 1},
            {"# c\nG_SOL 1.5 2.5\n", 2},
            {"G_SOL 1.5x\n", 1},
            {"G_SOL\n", 1},
            {"\n\n\nG_SOL nan\n", 4},
            {"G_SOL inf\n", 1},
            {"G_SOL 1e999\n", 1},
            {"K_KNEE 2\ng_sol 1\n", 2},
        };
        gait_params_guess(p);
        p[16] = 0.777;
        memcpy(keep, p, sizeof keep);
        for (i = 0; i < (int)(sizeof bad / sizeof bad[0]); i++) {
            line = -1;
            CHECK(gait_params_parse(bad[i].text, strlen(bad[i].text), p, &line) == GAIT_EPARSE);
            CHECK(line == bad[i].line);
            CHECK(memcmp(p, keep, sizeof p) == 0);
            CHECK(gait_params_parse(bad[i].text, strlen(bad[i].text), p, NULL) == GAIT_EPARSE);
        }
        /* an embedded NUL is an error too */
        CHECK(gait_params_parse("G_SOL 1\0 2\n", 10, p, &line) == GAIT_EPARSE && line == 1);
        CHECK(memcmp(p, keep, sizeof p) == 0);
        CHECK(gait_params_parse("G_SOL 1\n", 8, NULL, &line) == GAIT_EINVAL);
    }

    /* the line count past INT_MAX (issue 11: an int counter overflowed, a
     * UBSan abort): counted in a size_t, reported as INT_MAX beyond it. The
     * internal entry starts the count at line0, so no 2 GB text is needed;
     * GAIT_TEST_BIG=1 runs the real one in the hostile suite. */
    {
        const char *t = "\nG_SOL 2\nG_SOL x\n";
        gait_params_guess(p);
        memcpy(keep, p, sizeof keep);
        line = 0;
        CHECK(gaitP_params_parse(t, strlen(t), p, &line, (size_t)INT_MAX - 3) == GAIT_EPARSE);
        CHECK(line == INT_MAX - 0); /* the third line is line INT_MAX */
        CHECK(gaitP_params_parse(t, strlen(t), p, &line, (size_t)INT_MAX - 2) == GAIT_EPARSE);
        CHECK(line == INT_MAX); /* line INT_MAX + 1, reported as INT_MAX */
        CHECK(gaitP_params_parse(t, strlen(t), p, &line, (size_t)INT_MAX + 1000) == GAIT_EPARSE);
        CHECK(line == INT_MAX);
        CHECK(gaitP_params_parse(t, strlen(t), p, &line, (size_t)INT_MAX - 4) == GAIT_EPARSE);
        CHECK(line == INT_MAX - 1);
        CHECK(memcmp(p, keep, sizeof p) == 0);
        CHECK(gaitP_params_parse(t, 9, p, &line, (size_t)INT_MAX) == GAIT_OK && p[16] == 2.0);
    }
}

static void test_env(void)
{
    static const char *keys[] = {"incline", "load", "duration", "target_speed", "rtol",
                                 "atol", "h_init", "h_min", "h_max"};
    gait_env e, d;
    int i;
    gait_env_default(&d);
    CHECK(d.incline == 0.0 && d.load == 0.0 && d.duration == 10.0 && d.target_speed == 1.5);
    CHECK(d.h_max <= 0.005 && d.h_min <= d.h_init && d.h_init <= d.h_max);
    CHECK(d.max_evals == 0 && d.max_steps == 0); /* scaled with the duration */
    CHECK(gait_env_check(&d) == GAIT_OK);
    for (i = 0; i < 9; i++) {
        double *f[9];
        e = d;
        f[0] = &e.incline, f[1] = &e.load, f[2] = &e.duration, f[3] = &e.target_speed;
        f[4] = &e.rtol, f[5] = &e.atol, f[6] = &e.h_init, f[7] = &e.h_min, f[8] = &e.h_max;
        CHECK(gait_env_set(&e, keys[i], "0.0023851") == GAIT_OK);
        CHECK(*f[i] == 0.0023851);
        e = d;
        CHECK(gait_env_set(&e, keys[i], "0.1x") == GAIT_EPARSE);
        CHECK(memcmp(&e, &d, sizeof e) == 0);
    }
    e = d;
    CHECK(gait_env_set(&e, "max_evals", "123457") == GAIT_OK && e.max_evals == 123457);
    CHECK(gait_env_set(&e, "max_steps", "98765") == GAIT_OK && e.max_steps == 98765);
    CHECK(gait_env_set(&e, "max_steps", "12.5") == GAIT_EPARSE && e.max_steps == 98765);
    CHECK(gait_env_set(&e, "max_evals", "0") == GAIT_OK && e.max_evals == 0);
    CHECK(gait_env_set(&e, "max_evals", "-1") == GAIT_EPARSE && e.max_evals == 0);
    CHECK(gait_env_set(&e, "max_steps", " 12 \n") == GAIT_OK && e.max_steps == 12);
    CHECK(gait_env_set(&e, "integrator", " rkc\t") == GAIT_OK && e.integrator == GAIT_ODE_RKC);
    CHECK(gait_env_set(&e, "integrator", "r kc") == GAIT_EPARSE);
    e.integrator = GAIT_ODE_DOPRI5;
    CHECK(gait_env_set(&e, "load", "") == GAIT_EPARSE);
    CHECK(gait_env_set(&e, "load", "nan") == GAIT_EPARSE);
    CHECK(gait_env_set(&e, "Load", "1") == GAIT_EINVAL);
    CHECK(gait_env_set(&e, "nothing", "1") == GAIT_EINVAL);
    CHECK(gait_env_set(NULL, "load", "1") == GAIT_EINVAL);
    CHECK(gait_env_set(&e, NULL, "1") == GAIT_EINVAL);
    CHECK(gait_env_set(&e, "load", NULL) == GAIT_EINVAL);
    /* not range-checked here, but by gait_env_check */
    CHECK(gait_env_set(&e, "incline", "0.9") == GAIT_OK && gait_env_check(&e) == GAIT_EINVAL);
}

void test_sim(void)
{
    test_param_table();
    test_param_text();
    test_env();
    test_initial_state();
    test_objective_terms();
    test_final_step();
    stepped_run();
    test_state_machine();
    test_debounce();
    test_eval_guess();
    test_bad_input();
    test_extreme();
}
