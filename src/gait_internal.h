/*
 * gait_internal.h - declarations shared by the library's source files.
 *
 * Internal prefixes, one per file of src/: gaitF_ elementary functions and
 * the finite test (elementary.c), gaitN_ numbers as text (text.c), gaitK_
 * kinematics and dynamics (dynamics.c), gaitC_ contact (contact.c), gaitT_
 * terrain (terrain.c), gaitM_ muscles (muscle.c), gaitD_ sensor delays and
 * gaitR_ reflex controller (reflex.c), gaitX_ devices (device.c), gaitS_
 * the model description (spec.c), gaitP_ parameter table (params.c), gaitE_
 * the walker's evaluation: right-hand side, events, objective (sim.c).
 * Nothing here is part of the public API.
 *
 * The files call each other in layers, with no circle (tests/check_layers.sh,
 * make check-layers; docs/embedding.md, "The files of src/"): a service has
 * one home (every finite test is gaitF_isfinite, every number read from text
 * is gaitN_number), and a file never calls one that calls it back.
 */
#ifndef GAIT_INTERNAL_H
#define GAIT_INTERNAL_H

/* Found on the include path (-I), not by a relative path, so that gait.h may
 * live in an include/ directory apart from src/ (docs/embedding.md). */
#include "gait.h"

/* Nothing declared here leaves the library: hidden even when the sources are
 * built without -fvisibility=hidden (the amalgamation in a host's shared
 * object), so that only gait.h's functions are exported. */
#if defined(__GNUC__)
#pragma GCC visibility push(hidden)
#endif

/* Same bits on every IEEE-754 double machine (docs/determinism.md): no fused
 * multiply-add contraction in any library source, whatever flags the host
 * compiles it with. clang honours the C99 pragma (not under an explicit
 * -ffp-contract=fast); gcc ignores it but honours its optimize pragma, also
 * over -ffp-contract=fast and in the GNU modes whose default is to contract.
 * This pragma lasts to the end of the translation unit. */
#if defined(__FAST_MATH__)
#error "gait must not be compiled with -ffast-math (it breaks NaN checks and determinism)"
#endif
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#if defined(__FP_FAST_FMA)
/* gcc 12's SLP vectoriser fuses a*b-c*d, a*b+c*d pairs into fmaddsub even
 * under -ffp-contract=off (measured, docs/determinism.md); on targets with
 * FMA it is turned off for the library's code. */
#pragma GCC optimize("no-tree-slp-vectorize")
#endif
#elif defined(_MSC_VER)
#pragma fp_contract(off)
#else
#pragma STDC FP_CONTRACT OFF
#endif

#define GAIT_PI 3.14159265358979323846

/* ------------------------------------------------- elementary functions */

/* The library's own exp, log, pow, sin, cos, tan (src/elementary.c): IEEE
 * basic arithmetic only, so the results do not depend on the host's libm.
 * Accuracy and special values are documented there. */
double gaitF_exp(double x);
double gaitF_log(double x);
double gaitF_pow(double x, double y);
double gaitF_sin(double x);
double gaitF_cos(double x);
double gaitF_tan(double x);
void gaitF_sincos(double x, double *sinx, double *cosx);
/* y[i] = gaitF_exp(x[i]) for i < n (the same bits), cheaper than n calls;
 * x and y must not overlap. */
void gaitF_exp_n(const double *x, double *y, int n);
/* sn[i], cs[i] = gaitF_sincos(x[i]) for i < n (the same bits), the arguments
 * that need no reduction (|x| <= pi/4) eight at a time in one vectorisable
 * loop; x, sn and cs must not overlap. */
void gaitF_sincos_n(const double *x, double *sn, double *cs, int n);
/* 1 if x is finite, from its bits alone: no floating-point operation, so it
 * raises no exception even for a signalling NaN (hosts may trap FE_INVALID).
 * The library's one finite test. */
int gaitF_isfinite(double x);
/* a * b + c as written; a test calls it to see that this translation unit
 * was compiled without contraction (a fused result differs). */
double gaitF_contract_probe(double a, double b, double c);
#define GAIT_DEG (GAIT_PI / 180.0)

/* ------------------------------------------------------------ kinematics */

/* Positions and velocities of every body, computed once per state. */
typedef struct gaitK_kin {
    double th[GAIT_NBODY], w[GAIT_NBODY];   /* absolute angle (ccw) and rate */
    double c[GAIT_NBODY], s[GAIT_NBODY];    /* cos, sin of th */
    double org[GAIT_NBODY][2];              /* proximal joint position */
    double org_v[GAIT_NBODY][2];            /* and its velocity */
} gaitK_kin;

void gaitK_kinematics(const gait_model *m, const double *q, const double *qd,
                      gaitK_kin *k);
/* Point given in body frame -> world position and velocity (may be NULL). */
void gaitK_point(const gaitK_kin *k, int body, const double local[2], double pos[2],
                 double vel[2]);
/* Its position alone, inline for the per-derivative callers (gaitK_point's
 * position is this). */
static inline void gaitK_point_pos(const gaitK_kin *k, int b, const double local[2],
                                   double pos[2])
{
    pos[0] = k->org[b][0] + (k->c[b] * local[0] - k->s[b] * local[1]);
    pos[1] = k->org[b][1] + (k->s[b] * local[0] + k->c[b] * local[1]);
}
/* Whole-body COM and velocity from a kinematics record. */
void gaitK_com(const gait_model *m, const gaitK_kin *k, double pos[2], double vel[2]);
/* ABA with the kinematics already computed. fext as in gait_forward_dynamics. */
void gaitK_aba(const gait_model *m, const gaitK_kin *k, const double *qd,
               const double *tau, const double (*fext)[3], int gravity_on,
               double *qdd);

/* --------------------------------------------------------------- contact */

/* Contact forces from kinematics: per sphere {tangential, normal} (N), world
 * contact point, and the world force vector. Returns the touching count.
 * Spheres not touching have zero force. */
int gaitC_contact(const gait_model *m, const gaitK_kin *k, double force[GAIT_NSPHERE][2],
                  double point[GAIT_NSPHERE][2], double fworld[GAIT_NSPHERE][2]);
/* The same on a terrain (NULL or flat: the plane, the same bits): force in
 * the frame of the piece under each sphere, fground the force in the
 * incline's axes {along t, along n}, normal the local unit normal (world;
 * NULL: not wanted). */
int gaitC_contact_terrain(const gait_model *m, const gait_terrain *tr, const gaitK_kin *k,
                          double force[GAIT_NSPHERE][2], double point[GAIT_NSPHERE][2],
                          double fworld[GAIT_NSPHERE][2], double fground[GAIT_NSPHERE][2],
                          double normal[GAIT_NSPHERE][2]);

/* --------------------------------------------------------------- terrain */

/* The nearest point of a valid, non-flat terrain's profile to (u, w) in the
 * ground frame (terrain.c): *d the signed distance (m, + above the ground),
 * exact where |d| < reach (above the ground, a d >= reach only says that
 * nothing is nearer than reach), nrm the unit normal there in the ground
 * frame. Returns 1 if the nearest point lies inside a flat piece (nrm then
 * exactly (0, 1) and *d exactly w - its height). u, w finite. */
int gaitT_nearest(const gait_terrain *t, double u, double w, double reach, double *d, double nrm[2]);
/* h(u) of a valid terrain (NULL or flat: 0), slope in *slope (may be NULL). */
double gaitT_height(const gait_terrain *t, double u, double *slope);
/* The range text of a "terrain.*" field name, or NULL. */
const char *gaitT_range(const char *field);

/* ------------------------------------------------------- numbers as text */

/* One C-locale number [s, e) (the reader of every text form: parameter and
 * model files, gait_env_set, the terrain's forms); 1 = finite, else 0 with
 * *why (if why is not NULL) the reason: not a number (a comma: use '.'), not
 * finite (nan, inf), out of range. */
int gaitN_number(const char *s, const char *e, double *v, const char **why);
/* The locale's decimal point in the NUL-terminated formatted line back to
 * '.'; returns the new length (n, the old one, if the point is '.'). */
size_t gaitN_point(char *line, size_t n);
/* Moves *s forward and *e back past C white space (isspace in the C
 * locale) at either end of [*s, *e). */
void gaitN_trim(const char **s, const char **e);

/* ------------------------------------------------------------------ spec */

/* The lever trigonometry of a spec: cos, sin of phi_max, sin(phi_ref -
 * phi_max) per MTU and lever. */
void gaitS_lever_trig(const gait_spec *sp, double trig[8][2][3]);
/* The i-th angle (deg) of the lever table whose sine and cosine are fixed
 * values rather than computed (spec.c): 1 and *deg set for i in range, else
 * 0. For the tests. */
int gaitS_exact_angle(int i, double *deg);
/* model.md's spec (constant data; gait_spec_default copies it). */
const gait_spec *gaitS_default(void);

/* ---------------------------------------------------------------- muscles */

/* Joint order inside a leg for muscle geometry and limits. */
enum { GAIT_J_HIP = 0, GAIT_J_KNEE, GAIT_J_ANKLE, GAIT_NJ };

/* Per-leg joint interior angles phi (rad), their rates and trig. */
typedef struct gaitM_joints {
    double phi[2][GAIT_NJ], phid[2][GAIT_NJ];
    double cphi[2][GAIT_NJ], sphi[2][GAIT_NJ];
} gaitM_joints;

/* Fills joint interior angles from q, qd. */
void gaitM_joints_from_q(const double *q, const double *qd, gaitM_joints *j);
/* The same, with the trigonometry taken from a kinematics record of q. */
void gaitM_joints_from_kin(const double *q, const double *qd, const gaitK_kin *k,
                           gaitM_joints *j);

/* Muscle-tendon unit evaluation for all 16 MTUs. */
typedef struct gaitM_out {
    double lmtu[GAIT_NMUSCLE];   /* m */
    double fse[GAIT_NMUSCLE];    /* F / F_max */
    double lnorm[GAIT_NMUSCLE];  /* l_CE / l_opt */
    double fl[GAIT_NMUSCLE], fv[GAIT_NMUSCLE];
    double vce[GAIT_NMUSCLE];    /* m/s, dl_CE/dt */
    double force[GAIT_NMUSCLE];  /* N */
    double torque[2][GAIT_NJ];   /* N m, increasing phi, per leg joint */
} gaitM_out;

/* Lengths only (for sensor samples and initialisation). */
void gaitM_lengths(const gait_model *m, const gaitM_joints *j, double lmtu[GAIT_NMUSCLE]);
/* Full MTU evaluation given activations and CE lengths. */
void gaitM_eval(const gait_model *m, const gaitM_joints *j, const double *act,
                const double *lce, gaitM_out *o);
/* Series-elastic normalised force for one MTU given lengths. */
double gaitM_fse(const gait_model *m, int muscle, double lmtu, double lce);
/* Muscle constants. */
double gaitM_fmax(const gait_model *m, int muscle);
double gaitM_lopt(const gait_model *m, int muscle);
double gaitM_lslack(const gait_model *m, int muscle);
double gaitM_vmax(const gait_model *m, int muscle);
double gaitM_slowfrac(const gait_model *m, int muscle);
/* Curves of model.md section 6 (exposed for tests). */
double gaitM_force_length(double lnorm);
double gaitM_fv_inverse(double fv);
double gaitM_fv_forward(double vnorm);
/* Activation rate da/dt (1/s) for excitation u and activation a. */
double gaitM_activation_rate(const gait_model *m, double u, double a);
/* The same for all 16 MTUs: dadt[i] from u[i], a[i] (dadt apart from both). */
void gaitM_activation_rates(const gait_model *m, const double *u, const double *a, double *dadt);
/* Joint-limit torques (increasing phi, N m) per leg joint, model.md sec. 4. */
void gaitM_limits(const gait_spec *sp, const gaitM_joints *j, double torque[2][GAIT_NJ]);
/* Moment arm r(phi) (m) of muscle at leg joint (0 if it does not cross). */
double gaitM_moment_arm(const gait_model *m, int muscle, int joint, double phi);
/* Metabolic power (W) of one MTU, model.md sec. 10. */
double gaitM_metabolic(const gait_model *m, int muscle, double u, double a, double lnorm, double vce,
                       double force, double fce);

/* ---------------------------------------------------------------- delays */

/* Sensor signal slots in the history. */
enum {
    GAIT_SIG_F = 0,          /* 16: F / F_max per muscle */
    GAIT_SIG_L = 16,         /* 16: l_CE / l_opt per muscle */
    GAIT_SIG_KNEE = 32,      /* 2: knee flexion r, l */
    GAIT_SIG_KNEED = 34,     /* 2: knee rates */
    GAIT_SIG_LEAN = 36,
    GAIT_SIG_LEAND = 37,
    GAIT_SIG_HIP = 38,       /* 2: hip flexion r, l */
    GAIT_SIG_HIPD = 40,      /* 2 */
    GAIT_SIG_VCOM = 42,      /* forward COM velocity */
    GAIT_SIG_ACT_SOL = 43    /* 2: SOL activation r, l (the myoelectric device) */
};

/* Computes every sensor signal of a state y (GAIT_NSTATE). */
void gaitD_signals(const gait_model *m, const double *y, double sig[GAIT_NSIGNAL]);
/* Value of signal `sig` at time t (held at its t = 0 value before 0). */
double gaitD_read(const gait_sim *s, int sig, double t);
/* Transport delay (s) of a signal. */
double gaitD_delay(const gait_model *m, int sig);

/* ------------------------------------------------------------ controller */

/* Sensed (delayed) inputs of the reflex laws for one leg. */
typedef struct gaitR_sense {
    double F[8], l[8];       /* F / F_max and l_CE / l_opt of this leg's MTUs */
    double th, thd;          /* trunk lean and rate */
    double kn, knd;          /* knee flexion and rate */
    double thigh, thighd;    /* hip - lean and its rate */
    double v;                /* forward COM velocity */
} gaitR_sense;

/* Reads the delayed inputs of leg `leg` at time t. */
void gaitR_sense_read(const gait_sim *s, int leg, double t, gaitR_sense *in);
/* Excitations of one leg's 8 MTUs (clamped to [0.01, 1]) for gait mode
 * `mode`; `trailing` = swing-initiation rule active; th_to = lean at toe-off. */
void gaitR_laws(const double *p, int mode, int trailing, double th_to,
                const gaitR_sense *in, double u[8]);
/* All 16 excitations at time t from the simulation's modes and history. */
void gaitR_excitations(const gait_sim *s, double t, double u[GAIT_NMUSCLE]);
/* The same with the gait state given (modes, last heel strikes, lean at
 * toe-off): the one that held during the last step, for frames inside it. */
void gaitR_excitations_in(const gait_sim *s, const int mode[2], const double last_hs[2],
                          const double th_to[2], double t, double u[GAIT_NMUSCLE]);

/* --------------------------------------------------------------- devices */

/* gait_spec's device kinds (device.c; docs/spec.md, "Devices"). The shapes,
 * pure functions of the spec (N m of plantarflexion, >= 0; mass in kg): */
double gaitX_phase_shape(const gait_spec *sp, double phase_pct);
double gaitX_phase_torque(const gait_spec *sp, double mass, double since_hs, double stride);
double gaitX_emg_torque(const gait_spec *sp, double mass, double act);
double gaitX_clutch_torque(const gait_spec *sp, int clutch, double q0, double q);
/* 1 if any kind is on. */
int gaitX_any(const gait_spec *sp);
/* Adds every kind's generalized forces at (t, q) with the gait state given
 * (modes, last heel strikes, the devices' state) to dev[GAIT_NQ]. */
void gaitX_forces(const gait_sim *s, const int mode[2], const double last_hs[2],
                  const gait_devstate *ds, double t, const double *q, double dev[GAIT_NQ]);
/* The devices' state: at the start (after the initial modes), at a heel
 * strike of leg L at t1 (before the sim records it), and at a step end after
 * the gait events (cforce: the contact of the end state). */
void gaitX_init(gait_sim *s);
void gaitX_heel_strike(gait_sim *s, int L, double t1);
void gaitX_step_end(gait_sim *s, const double cforce[GAIT_NSPHERE][2]);

/* -------------------------------------------------------------- the sim */

/* Everything the right-hand side computes, for the derivative and frames. */
typedef struct gaitE_eval_out {
    gaitK_kin kin;
    gaitM_joints jnt;
    gaitM_out mus;
    double limit[2][GAIT_NJ];
    double cforce[GAIT_NSPHERE][2], cpoint[GAIT_NSPHERE][2];
    double cground[GAIT_NSPHERE][2]; /* cforce in the incline's axes (the
                                        same on the plane and flat pieces) */
    double u[GAIT_NMUSCLE];
    double dy[GAIT_NSTATE];
    double dev[GAIT_NQ];    /* generalized forces of the devices (0 without) */
    int ntouch;
} gaitE_eval_out;

/* Evaluates the full right-hand side at (t, y). */
void gaitE_rhs_eval(const gait_sim *s, double t, const double *y, gaitE_eval_out *o);
/* The same with the gait state of the last step (gait_sim.step_mode, ...):
 * what the integrator evaluated inside that step. */
void gaitE_rhs_eval_step(const gait_sim *s, double t, const double *y, gaitE_eval_out *o);
/* Sets a sim's duration and, for budgets of 0, the integrator's budgets
 * scaled to it (as gait_sim_init does); nothing else. */
void gaitE_set_duration(gait_sim *s, double duration);

/* gait_params_parse with the line count starting after line0 (the public
 * function passes 0), so that a test can reach the lines past INT_MAX
 * without a text of 2 GB. */
int gaitP_params_parse(const char *text, size_t len, double *p, int *line, size_t line0);

/* Parameter indices used by the controller (model.md section 9.1). */
enum {
    P_S_ST = 0, P_S_SW = 8, P_G_SOL = 16, P_G_TA_ST, P_H_TA_ST, P_G_SOL_TA,
    P_G_GAS, P_G_VAS, P_K_KNEE, P_KNEE_OFF, P_KP_HAMS, P_KD_HAMS, P_KP_GMAX,
    P_KD_GMAX, P_KP_ILPSO, P_KD_ILPSO, P_TH_REF, P_DSI_VAS, P_DSI_RF,
    P_DSI_GMAX, P_DSI_ILPSO, P_G_TA_SW, P_H_TA_SW, P_G_HAMS, P_G_GMAX,
    P_K_LEAN, P_G_ILPSO, P_H_ILPSO, P_G_HAMS_ILPSO, P_H_HAMS, P_KP_VAS_LS,
    P_KD_VAS_LS, P_KNEE_REF, P_KP_HAMS_LS, P_KD_HAMS_LS, P_KP_GMAX_LS,
    P_KD_GMAX_LS, P_KP_ILPSO_LS, P_KD_ILPSO_LS, P_THIGH_REF, P_C_V,
    P_D_SWING, P_Q0 = 56, P_QD0 = 65
};

/* At the start of an input-checking function's body: keeps its floating-
 * point operations in program order, so that a comparison of a value that
 * may be NaN is not evaluated ahead of the test that rejects it (an ordered
 * comparison with NaN raises FE_INVALID, which a host may trap). clang
 * otherwise assumes no traps and may speculate it; scoped to the checks, it
 * leaves the rest of the code as fast as before. On x86 only: clang 14
 * ignores the pragma on ARM and fails on wasm32, where traps are rare.
 * gcc keeps possibly trapping operations in order by default
 * (-ftrapping-math) and would warn about the pragma. */
#if defined(__clang__) && __clang_major__ >= 12 && (defined(__x86_64__) || defined(__i386__))
#define GAIT_STRICT_FP _Pragma("STDC FENV_ACCESS ON")
#else
#define GAIT_STRICT_FP
#endif

/* gait_sim.magic of a sim that gait_sim_init has set up ("gait"). */
#define GAIT_SIM_MAGIC 0x67616974u

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif
#endif
