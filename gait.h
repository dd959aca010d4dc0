/*
 * gait.h - predictive simulation of human walking (the whole public API).
 *
 * A planar 9-DOF, 7-body, 80 kg musculoskeletal model with 16 Hill-type
 * muscle-tendon units driven by reflex controllers, touching the ground through
 * Hunt-Crossley contact spheres, simulated forward and scored by the objective
 * of Dorn, Wang, Hicks & Delp (2015), "Predictive Simulation Generates Human
 * Adaptations during Loaded and Inclined Walking", PLoS ONE 10(4): e0121407.
 * The model is specified in docs/model.md.
 *
 * Conventions
 *   - SI units and radians everywhere; world frame x forward, y up, angles
 *     counter-clockwise positive unless a field says otherwise.
 *   - Functions that can fail return an int status: GAIT_OK (0) or a negative
 *     GAIT_E... code; gait_status_string() describes it. "The walker fell" is a
 *     result, not an error.
 *   - The library never allocates, prints, aborts or keeps global state. Every
 *     object is a plain struct owned by the caller (stack, static or heap) and
 *     contains no pointers, so it may be copied by assignment.
 *   - Re-entrant and thread-safe: functions touch only the objects passed to
 *     them. A const object may be shared between threads.
 *   - Deterministic: the same inputs give bit-identical outputs.
 *   - A pointer argument may be NULL only where its comment says what a NULL
 *     does; the pure functions (dynamics, contact) do not check pointers.
 *   - Floating-point environment: the library expects the C default (round
 *     to nearest, no exception traps); results are bit-identical only
 *     there. With FE_INVALID traps on, input checks never trap (NaN and Inf
 *     are recognised from their bits before any arithmetic), and the
 *     shipped gaits raise no FE_INVALID; a finite but absurd vector may
 *     (docs/hardening.md, "Floating-point environment").
 */
#ifndef GAIT_H
#define GAIT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Every function declared in this header, and nothing else, is exported by
 * libgait.so: the library is built with -fvisibility=hidden and these
 * declarations carry default visibility (GCC and clang; docs/embedding.md). */
#if defined(__GNUC__)
#pragma GCC visibility push(default)
#endif

/* ---------------------------------------------------------------- version */

#define GAIT_VERSION_MAJOR 0
#define GAIT_VERSION_MINOR 1
#define GAIT_VERSION_PATCH 0
#define GAIT_VERSION_STRING "0.1.0"
/* MAJOR*10000 + MINOR*100 + PATCH */
#define GAIT_VERSION_NUMBER \
    (GAIT_VERSION_MAJOR * 10000 + GAIT_VERSION_MINOR * 100 + GAIT_VERSION_PATCH)

/* The library's version string, e.g. "0.1.0"; compare with GAIT_VERSION_STRING
 * to check that header and library match. */
const char *gait_version(void);
/* The library's GAIT_VERSION_NUMBER. */
int gait_version_number(void);

/* ----------------------------------------------------------------- status */

enum gait_status {
    GAIT_OK = 0,
    GAIT_EINVAL = -1,      /* an argument is NULL, non-finite or out of range */
    GAIT_EMAXSTEPS = -2,   /* integrator: maximum number of steps reached */
    GAIT_EMAXEVALS = -3,   /* integrator: maximum number of derivative calls */
    GAIT_EHMIN = -4,       /* integrator: step size fell below the minimum */
    GAIT_ENONFINITE = -5,  /* a derivative or state was not finite */
    GAIT_EDONE = -6,       /* simulation already finished; nothing to advance */
    GAIT_EPARSE = -7,      /* text could not be parsed (see the line number) */
    GAIT_ETIME = -8        /* a time out of reach: before the time a simulation
                              has already been advanced to, or outside its
                              last step (gait_sim_advance, gait_sim_frame_at) */
};

/* A static, human-readable description of a status code (never NULL; unknown
 * codes give "unknown status"). */
const char *gait_status_string(int status);

/* ------------------------------------------------------------------ sizes */

#define GAIT_NQ 9          /* generalized coordinates */
#define GAIT_NBODY 7       /* rigid bodies */
#define GAIT_NMUSCLE 16    /* muscle-tendon units, 8 per leg */
#define GAIT_NSTATE (2 * GAIT_NQ + 2 * GAIT_NMUSCLE) /* q, qdot, a, l_CE */
#define GAIT_NPARAM 74     /* design variables */
#define GAIT_NSPHERE 4     /* contact spheres */

/* Generalized coordinates (model.md section 1). */
enum gait_coord {
    GAIT_Q_X = 0,       /* m, world x of the hip joint centre, forward + */
    GAIT_Q_Y,           /* m, world y of the hip joint centre, up + */
    GAIT_Q_LEAN,        /* rad, trunk lean from vertical, forward (cw) + */
    GAIT_Q_HIP_R,       /* rad, hip flexion + */
    GAIT_Q_KNEE_R,      /* rad, knee flexion + */
    GAIT_Q_ANKLE_R,     /* rad, ankle dorsiflexion + */
    GAIT_Q_HIP_L,
    GAIT_Q_KNEE_L,
    GAIT_Q_ANKLE_L
};

/* Bodies, parents before children. */
enum gait_body {
    GAIT_BODY_TRUNK = 0,
    GAIT_BODY_THIGH_R,
    GAIT_BODY_SHANK_R,
    GAIT_BODY_FOOT_R,
    GAIT_BODY_THIGH_L,
    GAIT_BODY_SHANK_L,
    GAIT_BODY_FOOT_L
};

/* Named points for gait_point(). */
enum gait_point_id {
    GAIT_PT_HIP = 0,    /* hip joint centre (both hips) */
    GAIT_PT_KNEE_R,
    GAIT_PT_ANKLE_R,
    GAIT_PT_KNEE_L,
    GAIT_PT_ANKLE_L,
    GAIT_PT_HEAD,       /* top of the trunk */
    GAIT_PT_HEEL_R,     /* contact sphere centres */
    GAIT_PT_BALL_R,
    GAIT_PT_HEEL_L,
    GAIT_PT_BALL_L,
    GAIT_PT_COM_TRUNK,  /* body centres of mass (trunk includes the load) */
    GAIT_PT_COM_THIGH_R,
    GAIT_PT_COM_SHANK_R,
    GAIT_PT_COM_FOOT_R,
    GAIT_PT_COM_THIGH_L,
    GAIT_PT_COM_SHANK_L,
    GAIT_PT_COM_FOOT_L,
    GAIT_NPOINT
};

/* Muscle-tendon units: leg offset (0 right, 8 left) + one of these. */
enum gait_muscle {
    GAIT_M_ILPSO = 0, GAIT_M_GMAX, GAIT_M_HAMS, GAIT_M_RF,
    GAIT_M_VAS, GAIT_M_GAS, GAIT_M_SOL, GAIT_M_TA
};
#define GAIT_MUSCLE_LEFT 8

/* Gait modes of one leg (model.md section 9). */
enum gait_mode { GAIT_MODE_STANCE = 0, GAIT_MODE_EARLY_SWING, GAIT_MODE_LATE_SWING };

/* ---------------------------------------------------- the model as data */

/* Every constant of the model (docs/model.md; docs/spec.md), as plain data:
 * no pointers, copyable. gait_spec_default fills model.md's values, which
 * give today's results to the bit; edit a copy, check it with
 * gait_spec_invalid, and run it with gait_eval_spec / gait_sim_init_spec.
 * Angles in degrees (as model.md's tables), everything else SI. Both legs
 * share the muscle and joint-limit constants. */

/* One moment arm of an MTU at a leg joint (model.md sec. 7). */
typedef struct gait_lever {
    int joint;          /* 0 hip, 1 knee, 2 ankle; -1 no lever */
    int variable;       /* 0: r = r0; 1: r = r0 cos(phi - phi_max) */
    double r0;          /* m, (largest) moment arm, in (0, 1] */
    double phi_max;     /* deg, interior angle of the largest arm (variable) */
    double phi_ref;     /* deg, interior angle where l_MTU = l_opt + l_slack */
    double rho;         /* pennation factor of the length change, in (0, 1] */
    double s;           /* +1 / -1: sign of dl_MTU / dphi */
    double sign;        /* +1 / -1: sign of the torque on increasing phi */
} gait_lever;

/* One muscle-tendon unit (model.md sec. 6-7, 9, 10). */
typedef struct gait_mtu_spec {
    double fmax;        /* N, maximum isometric force, in (0, 1e5] */
    double lopt;        /* m, optimal fibre length, in (0, 1] */
    double vmax;        /* l_opt/s, maximum shortening velocity, in (0, 100] */
    double lslack;      /* m, tendon slack length, in (0, 2] */
    double slow;        /* slow-twitch fraction, in [0, 1] */
    double delay;       /* s, sensor delay of its force and length, in [0.0005, 0.03] */
    gait_lever lever[2];/* joint -1 for none (lever[0] must exist) */
} gait_mtu_spec;

typedef struct gait_spec {
    /* bodies (sec. 2): trunk, thigh_r, shank_r, foot_r, thigh_l, shank_l, foot_l */
    double body_mass[GAIT_NBODY];     /* kg, in (0, 1000] */
    double body_inertia[GAIT_NBODY];  /* kg m^2 about the COM, in (0, 100] */
    double body_com[GAIT_NBODY][2];   /* m, COM in the body frame (|x| <= 2) */
    double body_joint[GAIT_NBODY][2]; /* m, proximal joint in the parent frame (|x| <= 2) */
    double head[2];                   /* m, head point in the trunk frame */
    double heel[2], ball[2];          /* m, contact sphere centres in the foot frame */
    double sphere_radius;             /* m, in (0, 0.2] */
    double gravity;                   /* m/s^2, in [0, 100] */
    double load_pos[2];               /* m, backpack position in the trunk frame (sec. 3) */
    double load_inertia;              /* kg m^2 per kg of load, in [0, 10] */
    /* contact (sec. 5) */
    double contact_k;                 /* N m^-1.5, Hunt-Crossley stiffness, in (0, 1e9] */
    double contact_c;                 /* s/m, dissipation, in [0, 100] */
    double mu_static, mu_dynamic;     /* in [0, 10] */
    double mu_viscous;                /* s/m, in [0, 10] */
    double v_transition;              /* m/s, in (0, 10] */
    /* soft joint limits (sec. 4), interior angles hip, knee, ankle; -1 none */
    double limit_lo[3], limit_hi[3];  /* deg, in [0, 360] or -1 */
    double limit_k[3];                /* N m/rad, per joint (hip, knee, ankle), in [0, 1e5] */
    double limit_c[3];                /* N m s/rad, per joint, in [0, 1e4] */
    /* range stops (sec. 4): the run ends past these interior angles */
    double range_ankle_lo, range_ankle_hi, range_knee_hi, range_hip_hi; /* deg, [0, 360] */
    /* muscles (sec. 6-7) and sensors (sec. 9) */
    gait_mtu_spec mtu[8];             /* ILPSO GMAX HAMS RF VAS GAS SOL TA */
    double tau_act;                   /* s, activation time constant, in [0.001, 1] */
    double delay_knee;                /* s, knee angle and rate delay, in [0.0005, 0.03] */
    double delay_trunk;               /* s, lean, hip and COM velocity delay, in [0.0005, 0.03] */
    /* metabolics (sec. 10, Wang et al. 2012 / Umberger) */
    double muscle_density;            /* kg/m^3, in (0, 1e4] */
    double specific_tension;          /* Pa, in (0, 1e8] */
    double met_act_slow, met_act_fast;     /* W/kg, activation heat */
    double met_maint_slow, met_maint_fast; /* W/kg, maintenance heat */
    double met_shorten;               /* shortening heat per unit F v, in [0, 10] */
    /* objective (sec. 11) and gait events (sec. 8) */
    double w_fail, w_vel, w_head;     /* weights of J_fail, J_vel, J_head, in [0, 1e9] */
    double w_hpe;                     /* J_effort's weight of the hyperextension penalty */
    double vel_tol;                   /* m/s, J_vel dead band, in [0, 10] */
    double head_tol;                  /* m/s, J_head dead band, in [0, 10] */
    double fall_height;               /* m, COM height that ends a run, in [0, 2] */
    double toe_off_debounce;          /* s, in [0, 0.1] */
    /* devices (not in model.md; all 0 by default: none), on both ankles; their
       torque adds to the joint's, their power is in gait_result.device_power
       and is not charged to J_effort (docs/spec.md, "Devices") */
    double exo_peak;                  /* N m, peak plantarflexion torque of an ideal
                                         powered assist in the leg's stance, in [0, 1000] */
    double exo_onset, exo_peak_time, exo_offset; /* s after the leg's heel strike:
                                         0 at onset, rising linearly to exo_peak at
                                         exo_peak_time, back to 0 at exo_offset;
                                         0 <= onset <= peak_time <= offset <= 3 */
    double afo_k;                     /* N m/rad, passive ankle-foot orthosis: a
                                         spring on the ankle angle, in [0, 5000] */
    double afo_neutral;               /* deg, ankle dorsiflexion (q_ankle) where the
                                         spring is slack, in [-60, 60] */
    /* three device kinds of issue 31, each off at 0 (its first field), on
       both ankles; docs/spec.md, "Devices", has their events and shapes.
       N m/kg is per kg of the body (the spec's seven body masses, 80 kg;
       not the load). */
    double exo_phase_peak;            /* N m/kg, peak plantarflexion torque of a
                                         profile timed in % of each leg's stride
                                         (Zhang et al. 2017), in [0, 3] */
    double exo_phase_peak_time;       /* % of the stride after the leg's heel
                                         strike, in (0, 100); 50 */
    double exo_phase_rise;            /* % of the stride from the onset to the
                                         peak, in (0, 100), onset = peak_time -
                                         rise >= 0; 25 */
    double exo_phase_fall;            /* % of the stride from the peak to the
                                         offset, in (0, 100), offset = peak_time
                                         + fall <= 100; 10 */
    double exo_phase_stride0;         /* s, the stride time of each leg's first
                                         stride (no previous one measured), in
                                         (0, 5]; 0.9 (the shipped gait's) */
    double exo_emg_gain;              /* N m/kg per unit of the leg's delayed SOL
                                         activation (proportional myoelectric),
                                         in [0, 100] */
    double exo_emg_max;               /* N m/kg, its cap, in (0, 3]; 1 */
    double exo_emg_delay;             /* s, the activation's delay, in [0.0005,
                                         0.03]; 0.01 */
    double clutch_k;                  /* N m/rad, passive clutch-spring (Collins,
                                         Wiggin & Sawicki 2015): engaged at foot
                                         flat, resists dorsiflexion beyond the
                                         engagement angle, released after toe-off
                                         once slack; in [0, 5000] */
} gait_spec;

/* model.md's model (today's results to the bit). A NULL spec does nothing. */
void gait_spec_default(gait_spec *spec);

/* Names the first invalid field of spec (as gait_spec_format names it, e.g.
 * "mtu.SOL.fmax"; "spec" for NULL) with its allowed range in *range, or
 * returns NULL if valid. Static strings; thread-safe. */
const char *gait_spec_invalid(const gait_spec *spec, const char **range);
int gait_spec_check(const gait_spec *spec); /* GAIT_OK or GAIT_EINVAL */

/* Text form: one "name value" line per field ('#' comments, blank lines;
 * any subset of the fields, over what *spec holds). Unknown names, bad or
 * non-finite values and trailing text are GAIT_EPARSE with *line (1-based)
 * set and *why (if not NULL) a static text of the reason; the spec is then
 * left untouched. Numbers use '.' whatever the locale. */
int gait_spec_parse(const char *text, size_t len, gait_spec *spec, int *line,
                    const char **why);
/* Writes every field as "name value" lines (17 significant digits: parsing
 * them back gives the same bits); returns the length it needs, as snprintf
 * does. A NULL buf only measures. */
size_t gait_spec_format(const gait_spec *spec, char *buf, size_t cap);

/* -------------------------------------------------------------- the model */

/* The rigid-body model: bodies, geometry, ground. Immutable once built. */
typedef struct gait_model {
    int body_parent[GAIT_NBODY];      /* parent body index, -1 for the trunk */
    int body_coord[GAIT_NBODY];       /* coordinate of the joint to the parent */
    double body_mass[GAIT_NBODY];     /* kg (trunk includes the load) */
    double body_inertia[GAIT_NBODY];  /* kg m^2, about the body COM */
    double body_com[GAIT_NBODY][2];   /* m, COM in body frame (from proximal joint) */
    double body_joint[GAIT_NBODY][2]; /* m, proximal joint in the parent frame */
    double coord_axis[GAIT_NQ];       /* axis sign of each revolute coordinate
                                         w.r.t. counter-clockwise (0 for x, y) */
    double point_local[GAIT_NPOINT][2]; /* m, named points in their body frame */
    int point_body[GAIT_NPOINT];        /* body of each named point */
    int sphere_point[GAIT_NSPHERE];     /* named point of each contact sphere:
                                           heel_r, ball_r, heel_l, ball_l */
    double sphere_radius;             /* m */
    double gravity;                   /* m/s^2, magnitude, acts along -y */
    double incline;                   /* rad, ground slope, uphill + */
    double ground_t[2], ground_n[2];  /* ground tangent and normal (unit) */
    double load;                      /* kg, backpack mass merged into trunk */
    double total_mass;                /* kg, bodies + load */
    double body_mass_noload;          /* kg, bodies only (80) */
    gait_spec spec;                   /* the constants it was built from */
    double lever_trig[8][2][3];       /* cos, sin of phi_max, sin(phi_ref - phi_max) */
} gait_model;

/* Builds the model of model.md sections 2-3 for a ground slope `incline`
 * (rad, in (-pi/4, pi/4)) and a backpack `load` (kg, in [0, 1000]).
 * Returns GAIT_OK, or GAIT_EINVAL (model untouched) for a NULL pointer or an
 * argument out of range. */
int gait_model_init(gait_model *model, double incline, double load);
/* The same with the constants of spec (NULL: gait_spec_default); also
 * GAIT_EINVAL for an invalid spec. */
int gait_model_init_spec(gait_model *model, const gait_spec *spec, double incline,
                         double load);

/* --------------------------------------------------------------- dynamics */

/* Forward dynamics by the articulated-body algorithm.
 *   q, qd:  coordinates and rates (GAIT_NQ each)
 *   tau:    generalized forces (N for x, y; N m for angles, along each
 *           coordinate's positive sense); NULL means zero
 *   fext:   external load on each body, NULL means none: fext[b] = {fx, fy, mz}
 *           in world axes, force (N) through the body COM plus couple (N m, ccw)
 *   gravity_on: 1 for gravity, 0 for a weightless system
 *   qdd:    output, coordinate accelerations
 * Pure function; no status (inputs are not checked, NaN in gives NaN out). */
void gait_forward_dynamics(const gait_model *model, const double *q, const double *qd,
                           const double *tau, const double (*fext)[3], int gravity_on,
                           double *qdd);

/* The joint-space mass matrix M (GAIT_NQ x GAIT_NQ, row-major) computed from
 * body Jacobians, independently of the articulated-body algorithm. */
void gait_mass_matrix(const gait_model *model, const double *q, double *M);

/* World position and velocity (either may be NULL) of a named point; qd may
 * be NULL (zero rates). An out-of-range point id gives the hip. */
void gait_point(const gait_model *model, const double *q, const double *qd,
                int point, double pos[2], double vel[2]);

/* World position and velocity of a point given in a body's frame; qd may be
 * NULL. body must be a valid gait_body. */
void gait_body_point(const gait_model *model, const double *q, const double *qd,
                     int body, const double local[2], double pos[2], double vel[2]);

/* Whole-body COM (including the load) and its velocity; either may be NULL,
 * and so may qd. */
void gait_com(const gait_model *model, const double *q, const double *qd,
              double pos[2], double vel[2]);

/* Kinetic and potential energy (J); potential is m g y summed over bodies.
 * Either output may be NULL (not written). */
void gait_energy(const gait_model *model, const double *q, const double *qd,
                 double *kinetic, double *potential);

/* ---------------------------------------------------------------- contact */

/* Ground contact of model.md section 5. For each sphere s (heel_r, ball_r,
 * heel_l, ball_l): force[s] = {forward (along the ground tangent) N, normal N},
 * point[s] = world contact point (valid where normal > 0). Returns the number
 * of spheres with a nonzero force. point may be NULL. */
int gait_contact(const gait_model *model, const double *q, const double *qd,
                 double force[GAIT_NSPHERE][2], double point[GAIT_NSPHERE][2]);

/* Hunt-Crossley normal force (N) of one sphere: penetration h (m), its rate
 * hdot (m/s, + = penetrating). Zero when h <= 0 or the force would pull. */
double gait_contact_normal(double h, double hdot);

/* Friction coefficient mu(s) for slip speed s (m/s); friction is -mu F_n sign(s). */
double gait_contact_mu(double slip);

/* ------------------------------------------------------------- integrator */

#define GAIT_ODE_MAXDIM 64

/* Derivative callback: write dy/dt at (t, y) into dydt; return 0 on success,
 * nonzero to report failure (the step is rejected and retried smaller). */
typedef int (*gait_ode_fn)(double t, const double *y, double *dydt, void *user);

/* Integrator options; fill with gait_ode_options_default() then edit. */
typedef struct gait_ode_options {
    double rtol;         /* relative tolerance (> 0) */
    double atol;         /* absolute tolerance (> 0), used where atol_scale is 0 */
    double atol_scale[GAIT_ODE_MAXDIM]; /* per-component absolute tolerance;
                                           0 = use atol */
    double h_init;       /* s, first step (> 0) */
    double h_min;        /* s, smallest step before GAIT_EHMIN (> 0) */
    double h_max;        /* s, largest step (>= h_min) */
    double safety;       /* step-size safety factor, in (0, 1) */
    double fac_min;      /* smallest shrink factor per step, in (0, 1) */
    double fac_max;      /* largest growth factor per step, > 1 */
    double beta;         /* PI-control exponent on the previous error, in
                            [0, 0.2]; 0 = the classic controller */
    long max_steps;      /* accepted + rejected steps before GAIT_EMAXSTEPS */
    long max_evals;      /* derivative calls before GAIT_EMAXEVALS */
    int method;          /* GAIT_ODE_DOPRI5 (0, default) or GAIT_ODE_RKC */
    int rkc_max_stages;  /* RKC: most stages per step, in [2, 1000]; 0 = 200 */
} gait_ode_options;

/* Integration methods (gait_ode_options.method, gait_env.integrator). */
#define GAIT_ODE_DOPRI5 0 /* Dormand-Prince 5(4), explicit, FSAL */
#define GAIT_ODE_RKC 1    /* Runge-Kutta-Chebyshev, 2nd order, extended real
                             stability interval (Sommeijer, Shampine & Verwer
                             1997); for moderately stiff problems whose
                             stiff eigenvalues are real and negative */

/* Defaults: rtol 1e-6, atol 1e-9, h_init 1e-3, h_min 1e-12, h_max 1e300,
 * safety 0.9, fac_min 0.2, fac_max 5, beta 0.04, max_steps 1e7, max_evals 1e8,
 * method GAIT_ODE_DOPRI5, rkc_max_stages 0 (200). A NULL opt does nothing. */
void gait_ode_options_default(gait_ode_options *opt);

/* Integrator state: Dormand-Prince 5(4) (Dormand & Prince 1980; Hairer,
 * Norsett & Wanner, Solving ODEs I, sec. II.5-6) or RKC (opt.method; docs/
 * integrator.md). Pointer-free. */
typedef struct gait_ode {
    int n;                      /* dimension */
    double t;                   /* s, current time */
    double h;                   /* s, next step to try */
    double y[GAIT_ODE_MAXDIM];  /* current state */
    double f[GAIT_ODE_MAXDIM];  /* derivative at (t, y) (FSAL) */
    double t_prev;              /* start of the last accepted step */
    double dense[5][GAIT_ODE_MAXDIM]; /* dense-output coefficients of it */
    long steps, rejected, evals;/* counters: accepted, rejected, calls */
    int rejected_last;          /* the previous attempt was rejected */
    double err_last;            /* error norm of the last accepted step */
    int err_index;              /* component dominating the last error norm */
    /* RKC only (zero for DOPRI5) */
    int stages;                 /* stages of the last attempted step */
    int rho_age;                /* accepted steps since the last estimate */
    double rho;                 /* 1/s, spectral-radius estimate; 0 = none */
    double h_last;              /* s, last accepted step */
    long rho_evals;             /* derivative calls spent on estimates */
    double v[GAIT_ODE_MAXDIM];  /* power-iteration direction */
    gait_ode_options opt;
} gait_ode;

/* Starts an integration at (t0, y0) of dimension n (1..GAIT_ODE_MAXDIM);
 * calls f once. Returns GAIT_OK, GAIT_EINVAL (bad options or non-finite y0;
 * *ode untouched) or GAIT_ENONFINITE (f failed at t0: y0 is kept and every
 * later step ends in GAIT_ENONFINITE at t0). */
int gait_ode_init(gait_ode *ode, const gait_ode_options *opt, int n, double t0,
                  const double *y0, gait_ode_fn f, void *user);

/* Takes one accepted step, never past t_end (the step is clipped to land on
 * it; a clipped last step may be shorter than h_min). Returns GAIT_OK, or
 * GAIT_EMAXSTEPS / GAIT_EMAXEVALS / GAIT_EHMIN / GAIT_ENONFINITE with ode->t,
 * ode->y left at the last accepted state, GAIT_EDONE if ode->t >= t_end
 * already, or GAIT_EINVAL (nothing done, f not called) for a NULL ode or f,
 * a non-finite t_end (NaN or +-Inf), or a span t_end - ode->t that
 * overflows, so that no stage time can be infinite. */
int gait_ode_step(gait_ode *ode, gait_ode_fn f, void *user, double t_end);

/* Dense output: the state at t in [ode->t_prev, ode->t] (DOPRI5: 4th-order
 * accurate; RKC: cubic Hermite from the step's end values and slopes, 3rd
 * order; both continuous), written to y[0..n-1]; returns GAIT_OK. Nothing
 * is written, and the return is GAIT_ETIME for a t outside that interval
 * (the interpolant is not extrapolated) or GAIT_EINVAL for a NULL ode or y,
 * an ode whose n is out of range, or a t that is NaN or infinite. */
int gait_ode_dense(const gait_ode *ode, double t, double *y);

/* ------------------------------------------------------- the engine alone */

/* The skeleton with its ground contact and soft joint limits, integrated
 * under generalized forces the caller supplies, without the walker's
 * muscles, reflexes, gait events or objective: for a program with its own
 * controller (torque-driven, reinforcement learning). Generalized forces
 * are those of gait_forward_dynamics: tau[i] along coordinate i's positive
 * sense, N for x and y, N m for the angles. docs/embedding.md and
 * examples/stand.c (standing under a PD controller) show the use. */

/* Generalized forces of the soft joint limits of model.md section 4 at
 * (q, qd): zero for x, y and the lean; at each hip, knee and ankle the
 * spring-damper past a limit (2 N m/deg, 0.2 N m s/deg), pushing the joint
 * back and never pulling it in. These are the walker's own limit torques:
 * gait_frame.limit_torque[k] (increasing interior angle) equals
 * -tau[GAIT_Q_HIP_R + k]. qd may be NULL (zero rates). Pure function, no
 * status (inputs are not checked, NaN in gives NaN out). */
void gait_joint_limit_torque(const double *q, const double *qd, double tau[GAIT_NQ]);

/* Generalized contact force: the ground forces of gait_contact mapped to the
 * coordinates, tau = sum over the spheres of J_s^T F_s, with F_s the world
 * force on sphere s and J_s = d p / d q the Jacobian of the foot's material
 * point at the sphere's contact point. The walker's dynamics applies the same
 * forces (as body loads). Returns the number of spheres in contact. Pure
 * function, no status (inputs are not checked). */
int gait_contact_generalized(const gait_model *model, const double *q, const double *qd,
                             double tau[GAIT_NQ]);

/* What acts on the skeleton besides the caller's forces (bit flags). */
#define GAIT_SKEL_GRAVITY 1 /* gravity, model->gravity along -y */
#define GAIT_SKEL_CONTACT 2 /* ground contact (gait_contact_generalized) */
#define GAIT_SKEL_LIMITS 4  /* soft joint limits (gait_joint_limit_torque) */
#define GAIT_SKEL_ALL 7
#define GAIT_SKEL_NSTATE (2 * GAIT_NQ) /* the state {q, qd} */

/* The skeleton's state derivative: y = {q, qd} (GAIT_SKEL_NSTATE), dydt =
 * {qd, qdd}, qdd the forward dynamics under tau (GAIT_NQ; NULL = zero) plus
 * the forces that `forces` selects. A gait_ode_fn that calls it with
 * forces computed from (t, y) integrates a controller that acts within the
 * integrator's steps (gait_ode_init / gait_ode_step). Pure function, no
 * status (inputs are not checked). */
void gait_skeleton_deriv(const gait_model *model, const double *y, const double *tau, int forces,
                         double *dydt);

/* A skeleton run: its own copy of the model, the integrator and the forces
 * held over the current interval. Pointer-free (<!--gen:sizeof.gait_skeleton-->8,328<!--/gen--> B on x86-64;
 * make stack-sizes fills in this figure); copy it to branch a run. Read the state from ode: q = ode.y, qd = ode.y + GAIT_NQ at
 * time ode.t. */
typedef struct gait_skeleton {
    gait_model model;
    gait_ode ode;        /* y = {q, qd}; t in s from 0 at init */
    double tau[GAIT_NQ]; /* generalized forces held by the last advance;
                            set them through gait_skeleton_advance */
    int forces;          /* GAIT_SKEL_* flags */
} gait_skeleton;

/* Starts a skeleton run of model at (q, qd) (qd NULL = at rest), time 0,
 * under `forces` (GAIT_SKEL_* flags, typically GAIT_SKEL_ALL), integrated
 * with opt (NULL = gait_ode_options_default(); its budgets count from here).
 * Returns GAIT_OK; GAIT_EINVAL for a NULL skel, model or q, a model not made
 * by gait_model_init (changed tree, non-finite or non-positive masses), a
 * non-finite q or qd, an unknown flag or invalid options (then skel is not
 * usable: gait_skeleton_advance refuses it); GAIT_ENONFINITE if the
 * derivative at the start is not finite. */
int gait_skeleton_init(gait_skeleton *skel, const gait_model *model, const double *q,
                       const double *qd, int forces, const gait_ode_options *opt);

/* Integrates to time t_end (s) with the generalized forces tau (GAIT_NQ; NULL
 * = zero) held constant over the interval (a zero-order hold, as a controller
 * running at a fixed rate applies them: advance to k / rate at tick k).
 * Adaptive steps; the last lands exactly on t_end. Returns GAIT_OK (also
 * when t_end is the current time: nothing to do); GAIT_EINVAL for a NULL or
 * uninitialised skel, non-finite tau or t_end, or t_end before the current
 * time (nothing changed); or the integrator's GAIT_EMAXSTEPS, GAIT_EMAXEVALS,
 * GAIT_EHMIN or GAIT_ENONFINITE, with the state at the last accepted step
 * (ode.t < t_end). Re-entrant; touches only skel. Needs GAIT_SKEL_STACK_SIZE
 * of stack (with skel in static or heap storage). */
int gait_skeleton_advance(gait_skeleton *skel, const double *tau, double t_end);

/* ---------------------------------------------------------- design vector */

/* Number of design variables (GAIT_NPARAM). */
int gait_param_count(void);
/* Name, unit ("" if none), initial guess, search-range bounds of variable i;
 * NULL / 0 for i out of range. */
const char *gait_param_name(int i);
const char *gait_param_unit(int i);
double gait_param_guess(int i);
double gait_param_lower(int i);
double gait_param_upper(int i);
/* Index of a named variable, or -1 (also for NULL). */
int gait_param_index(const char *name);
/* Copies the initial guess of model.md section 9.1 into p[GAIT_NPARAM]; a
 * NULL p does nothing. */
void gait_params_guess(double *p);
/* Copies the shipped walking gait (the optimised default) into p; a NULL p
 * does nothing. */
void gait_params_default(double *p);


/* Parses text of "name value" lines ('#' starts a comment; blank lines
 * ignored) into p, which should hold a starting vector: variables not named
 * keep their value. On error returns GAIT_EPARSE (unknown name, bad number,
 * trailing garbage) and, if line is not NULL, the 1-based line (INT_MAX for
 * any line beyond INT_MAX); p is then unchanged. len is the text's length
 * (the text need not be NUL-terminated); (NULL, 0) is the empty text.
 * GAIT_EINVAL for a NULL p, or a NULL text with len > 0. Numbers are C
 * floating constants as strtod reads them, of any length (hexadecimal ones
 * up to 127 characters), using the C conventions ('.' as the decimal point)
 * whatever the host's locale; a ',' is a parse error. Not safe against a
 * concurrent setlocale in another thread (localeconv is read). */
int gait_params_parse(const char *text, size_t len, double *p, int *line);
/* gait_params_parse, and if why is not NULL the reason of an error: a
 * static text (thread-safe; NULL on success), one of
 *   "unknown design variable"          the line's first word is no name of
 *                                      gait_param_name
 *   "no value after the name"
 *   "not a number (use '.' as the decimal point)"   the value has a ','
 *   "not a number"
 *   "not finite (nan and inf are not values)"
 *   "out of range (beyond the largest double, about 1.8e308)"   e.g. 1e400
 *   "trailing text after the value"
 *   "a NUL or control byte (binary data, not a text file)"
 * or, with GAIT_EINVAL, "no vector (p is NULL)" / "no text (NULL with a
 * length)". The same status, line and p as gait_params_parse. The text is
 * the caller's, so the reason does not quote it: a tool shows the line's
 * word itself (the name is the first word, the value the second). */
int gait_params_parse_why(const char *text, size_t len, double *p, int *line,
                          const char **why);

/* Writes p as "name value" lines (values to 17 significant digits, so parsing
 * gives the same bits) into buf of capacity cap, NUL-terminated. Returns the
 * length the full text needs (excluding the NUL), as snprintf does; a text
 * that does not fit is cut at the end of a line. A NULL buf (any cap) only
 * measures; a NULL p writes "" (if cap > 0) and returns 0. The decimal point
 * is '.' whatever the host's locale. */
size_t gait_params_format(const double *p, char *buf, size_t cap);

/* ---------------------------------------------------------------- terrain */

/* Ground that is not a plane (docs/terrain.md): a piecewise-linear height
 * profile drawn on the incline's line. In the ground frame (u along the
 * incline's tangent t = (cos a, sin a), w along its normal n = (-sin a,
 * cos a), a = gait_env.incline, origin at the world origin) the surface is
 * w = h(u); at incline 0, u is world x and w world y. The profile is
 * linear between its vertices and continues flat beyond the first and the
 * last (the end heights). Kinds:
 *   GAIT_TERRAIN_FLAT    h = 0: the plane, today's runs bit for bit (a
 *                        zero-filled terrain, as gait_env_default gives)
 *   GAIT_TERRAIN_POINTS  vertices (x[i], h[i]), i < count, x strictly
 *                        increasing (a step and a file of "x h" lines)
 *   GAIT_TERRAIN_ROUGH   vertices at u_k = start + k cell, h(u_0) = 0 and
 *                        for 0 < k < GAIT_TERRAIN_ROUGH_CELLS a height
 *                        uniform in [-amplitude, amplitude) from a hash
 *                        of (seed, k) (splitmix64; no table, the same on
 *                        every host); flat h = 0 before u_0 and from
 *                        u_{GAIT_TERRAIN_ROUGH_CELLS} on
 * Contact (docs/terrain.md): each sphere meets the nearest point of the
 * profile to its centre (the signed distance to the polyline, + above),
 * so the penetration is continuous everywhere, also at kinks and steps;
 * the normal and the friction direction are those of the nearest segment
 * (at a convex kink the direction from the kink to the centre). Pointer-
 * free; fields not used by the kind are ignored. */
#define GAIT_TERRAIN_FLAT 0
#define GAIT_TERRAIN_POINTS 1
#define GAIT_TERRAIN_ROUGH 2
#define GAIT_TERRAIN_MAXPOINT 128       /* vertices of a POINTS profile */
#define GAIT_TERRAIN_STEP_WIDTH 0.001   /* m, the ramp of gait_terrain_step */
#define GAIT_TERRAIN_ROUGH_CELLS 1073741824L /* 2^30 random vertices at most */

typedef struct gait_terrain {
    long kind;          /* GAIT_TERRAIN_*; 0 (flat) */
    long count;         /* POINTS: vertices, in [1, GAIT_TERRAIN_MAXPOINT] */
    double amplitude;   /* ROUGH: m, in [0, 1] */
    double cell;        /* ROUGH: m, vertex spacing L, in [0.01, 1000] */
    double start;       /* ROUGH: m, u of the first vertex, in [-1e6, 1e6] */
    unsigned long seed; /* ROUGH: in [0, 4294967295] */
    double x[GAIT_TERRAIN_MAXPOINT]; /* POINTS: m along the incline, in
                                        [-1e6, 1e6], strictly increasing */
    double h[GAIT_TERRAIN_MAXPOINT]; /* POINTS: m normal to it, in [-10, 10] */
} gait_terrain;

/* A step of `height` m (negative: down) at x m along the incline: h = 0 up
 * to x, a ramp over GAIT_TERRAIN_STEP_WIDTH to `height`, flat after (two
 * vertices). height in [-10, 10] (0: a flat profile by another path, the
 * same bits as none), x in [-1e6, 1e6 - 0.001]. GAIT_OK, or GAIT_EINVAL for
 * a NULL t or an argument out of range (t untouched). */
int gait_terrain_step(gait_terrain *t, double height, double x);

/* Rough ground (GAIT_TERRAIN_ROUGH) with the given fields (ranges above).
 * GAIT_OK, or GAIT_EINVAL for a NULL t or a value out of range (t
 * untouched). */
int gait_terrain_rough(gait_terrain *t, double amplitude, double cell, unsigned long seed,
                       double start);

/* A terrain from text: "flat", "step:H@X" (gait_terrain_step) or
 * "rough:A:L:SEED[:X0]" (gait_terrain_rough; X0 = 0 if left out); numbers
 * as in gait_params_parse, SEED a decimal integer. GAIT_OK; GAIT_EPARSE
 * (t untouched) with *why (if why is not NULL) a static reason: "unknown
 * terrain (flat, step:H@X, rough:A:L:SEED[:X0]; file:PATH in the tools)",
 * a number's reason, "step height out of range ([-10, 10] m)", ...;
 * GAIT_EINVAL for a NULL t or spec. */
int gait_terrain_set(gait_terrain *t, const char *spec, const char **why);

/* A POINTS profile from "x h" lines ('#' comments, blank lines; m). Errors
 * are GAIT_EPARSE with *line (1-based) and *why (static) set, t untouched:
 * a number's reason (as gait_params_parse_why: not a number, not finite,
 * out of range), "one number on the line (need x h)", "trailing text
 * after the height", "x not above the previous point's (the points must
 * be sorted by x, strictly increasing)", "x out of range ([-1e6, 1e6] m)",
 * "height out of range ([-10, 10] m)", "more than GAIT_TERRAIN_MAXPOINT
 * (128) points", "no points (no \"x h\" line)" (line 0) and "a NUL or
 * control byte". GAIT_EINVAL for a NULL t, or a NULL text with len > 0. */
int gait_terrain_parse(const char *text, size_t len, gait_terrain *t, int *line,
                       const char **why);

/* Names the first invalid field of t ("terrain.kind", "terrain.count",
 * "terrain.x", "terrain.h", "terrain.amplitude", "terrain.cell",
 * "terrain.start", "terrain.seed"; "terrain" for NULL) with its allowed
 * range in *range and, for x and h, the vertex in *index (either may be
 * NULL); NULL if valid. Static strings; thread-safe. */
const char *gait_terrain_invalid(const gait_terrain *t, int *index, const char **range);

/* The height h(x) (m) of a valid terrain at x m along the incline, and its
 * slope dh/dx (the right-hand one at a vertex) in *slope if not NULL. NULL
 * t: 0. A NaN or infinite x gives 0 (slope 0). */
double gait_terrain_height(const gait_terrain *t, double x, double *slope);

/* gait_contact on a terrain (NULL: the plane, as gait_contact): force[s] =
 * {along the local surface's tangent, along its normal} N (the normal
 * force and friction), point[s] the world contact point, normal[s] the
 * local unit normal in world axes (either may be NULL); qd may be NULL
 * (zero rates). Pure function; an invalid terrain (gait_terrain_invalid)
 * is taken as the plane. */
int gait_contact_terrain(const gait_model *model, const gait_terrain *terrain, const double *q,
                         const double *qd, double force[GAIT_NSPHERE][2],
                         double point[GAIT_NSPHERE][2], double normal[GAIT_NSPHERE][2]);

/* ------------------------------------------------------------ environment */

/* What the simulation runs in and how it is integrated. */
typedef struct gait_env {
    double incline;      /* rad, ground slope, uphill +, in (-pi/4, pi/4); 0 */
    double load;         /* kg, backpack mass, in [0, 1000]; 0 */
    double duration;     /* s, simulated time, in (0, 3600]; 10 */
    double target_speed; /* m/s, forward target of J_vel, in [0, 10]; 1.5 */
    double rtol;         /* integrator relative tolerance, in [1e-12, 1] */
    double atol;         /* integrator absolute tolerance, in [1e-15, 1] */
    double h_init;       /* s, first step, in (0, h_max] */
    double h_min;        /* s, minimum step (the step-size floor, a budget),
                            in (0, h_max] */
    double h_max;        /* s, maximum step, in (0, 0.005] (the sensor delays
                            need h <= 5 ms) */
    long max_steps;      /* integrator steps (accepted + rejected), >= 1, or
                            0 (the default): scaled with the duration, see
                            GAIT_STEPS_PER_S */
    long max_evals;      /* derivative calls, >= 7, or 0 (the default):
                            scaled with the duration, see GAIT_EVALS_PER_S */
    long integrator;     /* GAIT_ODE_DOPRI5 (0, default) or GAIT_ODE_RKC;
                            with RKC the step is also capped at
                            GAIT_RKC_H_MAX, so that the gait events, found
                            at step ends, are timed to within it */
    /* a push (issue 21): an external force on the trunk, through its COM,
       in world axes, during [push_start, push_start + push_duration); all 0
       (the default) is no push and the run of today, bit for bit */
    double push_fx;      /* N, horizontal, + forward (world x), in [-1e5, 1e5]; 0 */
    double push_fy;      /* N, vertical, + up (world y), in [-1e5, 1e5]; 0 */
    double push_start;   /* s, in [0, 3600]; 0 */
    double push_duration;/* s, in [0, 3600]; 0 */
    long locate_events;  /* 0 (default): gait events at step ends (model.md
                            sec. 11); 1: located inside the step from the
                            dense output, the step cut there and the
                            derivative re-evaluated with the new modes
                            (docs/stability.md); with RKC its 1 ms step cap
                            then no longer applies */
    double device_off_t; /* s, in [0, 3600]; 0 (the default): never. From
                            this time on every device (gait_spec's kinds and
                            a gait_sim_set_device callback) puts no torque
                            into the joints: a device that fails mid-walk
                            (issue 31; docs/spec.md, "Devices"). 0 is the
                            run of today, bit for bit */
    gait_terrain terrain;/* the ground's profile on the incline (above);
                            flat (zero-filled, the default) is the plane of
                            today, bit for bit. Contact uses it, and the
                            fall test takes the COM's height above it */
} gait_env;

#define GAIT_RKC_H_MAX 0.001 /* s */

/* The budgets that max_steps = 0 and max_evals = 0 stand for, per simulated
 * second: GAIT_STEPS_PER_S steps, or 2 / h_max if more (twice the steps of
 * h_max), and GAIT_EVALS_PER_S derivative calls, or 12 / h_max if more (6 a
 * step); times max(duration, 0.01 s), rounded up, at most LONG_MAX. At the
 * default 10 s that is 1e6 steps and 4e6 calls; the shipped gaits need about
 * 6,000 steps and 36,000 calls a second, so a run that walks is not stopped
 * by them, at any duration. */
#define GAIT_STEPS_PER_S 100000L
#define GAIT_EVALS_PER_S 400000L

/* The default environment: level, unloaded, 10 s, 1.5 m/s, and the default
 * integration settings (docs/integrator.md); budgets 0 (scaled with the
 * duration). A NULL env does nothing. */
void gait_env_default(gait_env *env);

/* Checks an environment: GAIT_OK or GAIT_EINVAL (also for NULL). The ranges
 * are those of the field comments; comparisons do not depend on excess
 * precision (x87), and incline = M_PI/4, whose double lies below pi/4, is
 * accepted. */
int gait_env_check(const gait_env *env);

/* Names the first invalid field of env in declaration order ("incline",
 * "h_max", ...; "env" for a NULL env; for the terrain the name
 * gait_terrain_invalid gives, "terrain.x", ...), or returns NULL if env is
 * valid. If
 * range is not NULL, *range is set to a static text of that field's allowed
 * range (e.g. "(0, 0.005] s"), or NULL when valid. Both strings are static;
 * thread-safe. */
const char *gait_env_invalid(const gait_env *env, const char **range);
/* The allowed range of the gait_env field named field, the static text
 * gait_env_invalid gives for it (e.g. "(0, 0.005] s" for "h_max"), or NULL
 * for no such field (or NULL). Thread-safe. */
const char *gait_env_range(const char *field);

/* ---------------------------------------------------------------- presets */

/* The shipped gaits: each a design vector with the environment it was
 * optimised for ("level" = gait_params_default at gait_env_default; the
 * load and incline conditions of Dorn et al. 2015, docs/results.md). */
int gait_preset_count(void);
/* Short name ("level", "load8", "incline5", ...) and a one-line description
 * of preset i; NULL for i out of range. */
const char *gait_preset_name(int i);
const char *gait_preset_description(int i);
/* Index of a named preset, or -1 (also for NULL). */
int gait_preset_index(const char *name);
/* Copies preset i's design vector into params[GAIT_NPARAM] and its
 * environment (gait_env_default with the preset's incline and load) into
 * env; either may be NULL. GAIT_OK, or GAIT_EINVAL for i out of range (then
 * nothing is written). */
int gait_preset(int i, double *params, gait_env *env);
/* The mean forward speed (m/s) preset i walks at under gait_env_default's
 * integration, as [lo, hi]: the paper's band 1.45-1.55 for its conditions,
 * the model's own speed for incline20 (the model's prediction, below the
 * band). GAIT_OK, or GAIT_EINVAL for i out of range (nothing written). */
int gait_preset_speed(int i, double *lo, double *hi);
/* The model preset i was optimised with, as gait_spec_parse text over
 * gait_spec_default (a static string), or NULL when it is model.md's (the
 * paper's conditions). The plantarflexor weakness and contracture presets
 * carry one (docs/models/weak40.txt ...). NULL for i out of range. */
const char *gait_preset_model(int i);
/* Fills *spec with preset i's model: gait_spec_default, then
 * gait_preset_model(i) over it. A preset is evaluated as
 * gait_eval_spec(params, env, spec) with the three of gait_preset and this.
 * GAIT_OK, or GAIT_EINVAL for i out of range or a NULL spec (nothing
 * written). Thread-safe; no allocation. */
int gait_preset_spec(int i, gait_spec *spec);

/* Sets one environment field from text, e.g. ("incline", "0.0873"). Keys are
 * the names of the number fields (the terrain is set with gait_terrain_set,
 * _step, _rough or _parse; "terrain" is no key here). Returns GAIT_OK,
 * GAIT_EINVAL (NULL env, key or value, or an unknown key) or GAIT_EPARSE
 * (value not a number; env unchanged). The
 * value is one number as in gait_params_parse, with optional white space
 * before and after it; max_steps and max_evals take an integer in
 * [0, 2147483647], integrator also "dopri5" or "rkc". Otherwise values are
 * not range-checked here (gait_env_check does). Numbers use the C
 * conventions ('.') whatever the host's locale. */
int gait_env_set(gait_env *env, const char *key, const char *value);
/* gait_env_set, and if why is not NULL the reason of an error (a static
 * text, NULL on success): "no gait_env field of that name", "unknown
 * integrator (dopri5 or rkc, or 0 or 1)", "no value", the number reasons of
 * gait_params_parse_why, or for max_steps, max_evals and locate_events
 * "out of range (an integer field: 0 to 2147483647)" and "not a whole number
 * (an integer field)". The same status and env as gait_env_set. */
int gait_env_set_why(gait_env *env, const char *key, const char *value, const char **why);

/* ---------------------------------------------------------------- results */

/* Why a simulation ended. FALL, RANGE and INTEGRATOR are failures of the
 * gait; BUDGET is not: the run was stopped before its end by a limit of the
 * environment, so how it would have gone is unknown. All four are scored
 * as a fall at t_end (model.md sec. 11), so no stopped run looks like a
 * good walk; gait_eval and gait_sim_run also return the budget's status. */
enum gait_end {
    GAIT_END_NONE = 0,    /* still running */
    GAIT_END_TIME,        /* reached the duration */
    GAIT_END_FALL,        /* COM height above the ground under it fell
                             below 0.7 m (spec.fall_height) */
    GAIT_END_RANGE,       /* a joint left its range (range stop) */
    GAIT_END_INTEGRATOR,  /* the state, its derivative or a derived position
                             was not finite (end_status GAIT_ENONFINITE), or
                             gait_sim_init failed (GAIT_EINVAL) */
    GAIT_END_BUDGET       /* stopped by a budget, not a fall: max_steps,
                             max_evals or the step-size floor h_min
                             (end_status GAIT_EMAXSTEPS, GAIT_EMAXEVALS or
                             GAIT_EHMIN) */
};

/* The outcome of a simulation (model.md section 11). */
typedef struct gait_result {
    double objective;     /* R = 500000 J_fail + 50 J_vel + 25 J_head + J_effort */
    double j_fail;        /* (T - T_fall) / T_fall */
    double j_vel;         /* (m/s)^2 */
    double j_head;        /* (m/s)^2 */
    double j_effort;      /* W/kg (metabolic + 0.005 HPE per kg) */
    double t_fall;        /* s, time the run stopped early (any end but
                             GAIT_END_TIME, a budget too), else duration */
    double t_end;         /* s, simulated time reached */
    int end_reason;       /* enum gait_end */
    int end_status;       /* GAIT_OK, or the status of an INTEGRATOR or
                             BUDGET end */
    double distance;      /* m, forward COM displacement */
    double speed;         /* m/s, distance / t_end */
    int heel_strikes;     /* both legs */
    int heel_strikes_leg[2]; /* right, left */
    double metabolic;     /* W, mean muscle metabolic power over the samples */
    double hpe;           /* N^2 m^2, mean hyperextension penalty */
    long steps;           /* accepted integrator steps */
    long rejected;        /* rejected integrator steps */
    long evals;           /* derivative calls */
    double device_power;  /* W, mean mechanical power the devices (gait_spec's
                             kinds, a gait_sim_set_device callback) put into
                             the joints, both legs, over the 100 Hz samples;
                             0 without; not charged to J_effort */
    double device_power_pos; /* W, mean of its positive part (the positive
                             work per second; times t_end: the work, J) */
} gait_result;

/* Objective value reported with GAIT_EINVAL (larger than any valid one). */
#define GAIT_OBJECTIVE_INVALID 1e300

/* ------------------------------------------------------------- simulation */

/* Sensor delay history: fixed-rate samples (GAIT_DELAY_DT) of every delayed
 * signal, computed exactly from the integrator's dense output. */
#define GAIT_NSIGNAL 45
#define GAIT_DELAY_CAP 64
#define GAIT_DELAY_DT 0.0005

/* A caller's device (docs/spec.md, "Devices"): generalized forces added to
 * the joints' at every derivative call, from the state and the gait state.
 * tau[GAIT_NQ] is zero on entry; write N m along each coordinate's positive
 * sense (GAIT_Q_ANKLE_R: dorsiflexion +, so a plantarflexion assist is < 0).
 * It must be a pure function of its arguments (the integrator calls it at
 * trial states, and again inside steps). */
typedef struct gait_device_state {
    double t;                    /* s */
    const double *q, *qd;        /* GAIT_NQ each */
    int mode[2];                 /* enum gait_mode per leg */
    double last_hs[2];           /* s, time of each leg's last heel strike */
} gait_device_state;
typedef void (*gait_device_fn)(const gait_device_state *state, void *user, double *tau);

/* The discrete state of gait_spec's device kinds (docs/spec.md, "Devices"),
 * per leg; like the gait modes it changes at step ends only, and the
 * right-hand side reads it. Left at its start values by a kind that is off. */
typedef struct gait_devstate {
    double stride[2];          /* s, the stride the phase profile is timed by:
                                  0 before the leg's first heel strike (no
                                  profile), exo_phase_stride0 in its first
                                  stride, then the previous stride's duration */
    double clutch_q0[2];       /* rad, q_ankle at which the clutch engaged */
    int clutch[2];             /* GAIT_CLUTCH_* */
} gait_devstate;
enum gait_clutch {
    GAIT_CLUTCH_FREE = 0,      /* disengaged, waiting for a heel strike */
    GAIT_CLUTCH_ARMED,         /* heel strike seen, waiting for foot flat */
    GAIT_CLUTCH_ENGAGED        /* the spring acts */
};

/* A running simulation: everything that evolves, pointer-free (<!--gen:sizeof.gait_sim-->40,040<!--/gen--> B on
 * x86-64, filled in by make stack-sizes; copy it to branch a run). Fields are documented in src/gait_internal.h;
 * read them through the functions below. Only gait_sim_init makes a sim:
 * every other gait_sim_ function refuses one it did not initialise (a
 * zero-filled or never-initialised object), as for a NULL sim. */
typedef struct gait_sim {
    unsigned int magic;        /* set by gait_sim_init; a sim without it is
                                  refused */
    gait_model model;
    gait_env env;
    double param[GAIT_NPARAM];
    gait_ode ode;
    /* gait state machine */
    int mode[2];               /* enum gait_mode per leg (0 right, 1 left) */
    double last_hs[2];         /* s, time of the last heel strike per leg */
    double th_to[2];           /* rad, sensed lean at each leg's last toe-off */
    double off_since[2];       /* s, start of the toe-off debounce, <0 if none */
    /* sensor history */
    double hist[GAIT_DELAY_CAP][GAIT_NSIGNAL];
    double sig0[GAIT_NSIGNAL];  /* signals at t = 0 (held before 0) */
    long hist_count;           /* samples written, sample k at k*GAIT_DELAY_DT */
    double head_t;             /* s, time of head_sig */
    double head_sig[GAIT_NSIGNAL];
    /* objective accumulators */
    double step_t0, step_x0;   /* s, m: start of the current J_vel step */
    double jvel_sum; long jvel_n;
    double jhead_sum, effort_sum, met_sum, hpe_sum; long nsample;
    double x0;                 /* m, forward COM position at t = 0 */
    int heel_strikes[2];
    int end_reason, end_status;
    double t_end;
    /* the host's time and the gait state during the last step (frames) */
    double t_advance;          /* s, latest time gait_sim_advance was given */
    int step_mode[2];          /* mode, last_hs, th_to as they were while the */
    double step_last_hs[2];    /* last step was integrated (events change */
    double step_th_to[2];      /* them at its end) */
    gait_devstate dev;         /* gait_spec's devices' state, and as it was */
    gait_devstate step_dev;    /* while the last step was integrated */
    /* the J_vel step as it was before a GAIT_END_TIME end closed it, for
       gait_sim_extend */
    double end_step_t0, end_step_x0, end_jvel_sum;
    long end_jvel_n;
    /* env.locate_events: the integrator before the last step (to cut it at
       an event) and the events located at its end (bits of GAIT_EV_*) */
    gait_ode ode_prev;
    int ev_forced[2];
    /* devices: the power accumulators and the caller's device (the only
       pointers of a sim: a copy shares the callback and its user data) */
    double dev_sum, dev_pos_sum;
    gait_device_fn device;
    void *device_user;
} gait_sim;

/* Derived quantities at the current state of a simulation. */
typedef struct gait_frame {
    double t;                        /* s */
    double q[GAIT_NQ], qd[GAIT_NQ];  /* coordinates and rates */
    double moment[6];                /* N m, internal net joint moment from
                                        muscles and limits: hip extensor +,
                                        knee extensor +, ankle plantarflexor +;
                                        order hip_r, knee_r, ankle_r, hip_l,
                                        knee_l, ankle_l */
    double limit_torque[6];          /* N m, the limit part of moment */
    double muscle_force[GAIT_NMUSCLE]; /* N */
    double muscle_act[GAIT_NMUSCLE];   /* activation */
    double muscle_exc[GAIT_NMUSCLE];   /* excitation (controller output) */
    double muscle_len[GAIT_NMUSCLE];   /* l_CE / l_opt */
    double muscle_vel[GAIT_NMUSCLE];   /* m/s, contractile velocity */
    double grf[2][2];                /* N per foot (right, left): forward
                                        along the ground, normal (on a
                                        terrain: the force along the
                                        incline's t and n) */
    double com[2], com_vel[2];       /* m, m/s (world) */
    double head_vel[2];              /* m/s (world) */
    double metabolic;                /* W, muscles only */
    int mode[2];                     /* enum gait_mode per leg */
    int touch[2];                    /* foot in contact */
} gait_frame;

/* Starts a simulation of params (GAIT_NPARAM) in env (NULL = defaults).
 * Returns GAIT_OK or GAIT_EINVAL (NULL sim/params, non-finite parameter, bad
 * env; a non-NULL sim is then set to a finished state whose result is
 * gait_eval's GAIT_EINVAL result). */
int gait_sim_init(gait_sim *sim, const double *params, const gait_env *env);

/* Advances by one accepted integration step and updates the gait events and
 * the objective. Returns GAIT_OK while the run goes on, GAIT_EDONE once it has
 * ended (duration reached, fall, range stop, integrator failure or budget;
 * see gait_sim_result), GAIT_EINVAL for a NULL or uninitialised sim. */
int gait_sim_step(gait_sim *sim);

/* Runs until the end. Returns what gait_eval returns: GAIT_OK, or the
 * budget's status (GAIT_EMAXSTEPS, GAIT_EMAXEVALS, GAIT_EHMIN) if a budget
 * stopped the run; GAIT_EINVAL for a NULL or uninitialised sim, or one whose
 * init failed. */
int gait_sim_run(gait_sim *sim);

/* Advances the run in the host's time: takes accepted steps, exactly as
 * gait_sim_step does, until the simulation covers time t (s), that is
 * gait_sim_time(sim) >= t, so that gait_sim_frame_at(sim, t, ...) can give the
 * state at t from the integrator's dense output. No step is shortened to land
 * on t, so the run, its events and its result are bit-identical however it
 * is advanced (gait_sim_run, gait_sim_step, or gait_sim_advance in any
 * increments); the integrator time may be up to one step (h_max) ahead of t.
 * For a host loop at a fixed rate, call it with t_k = k / rate (computed, not
 * summed). Returns GAIT_OK (t covered, the run goes on), GAIT_EDONE (the run
 * ended at or before t; see gait_sim_result), GAIT_ETIME (t earlier than the
 * latest t already passed here; nothing done) or GAIT_EINVAL (NULL or
 * uninitialised sim, t NaN or infinite). */
int gait_sim_advance(gait_sim *sim, double t);

/* Current simulated time (s): the end of the last accepted step (0 for a
 * NULL or uninitialised sim); whether the run has ended (1 for a NULL or
 * uninitialised sim). */
double gait_sim_time(const gait_sim *sim);
int gait_sim_done(const gait_sim *sim);

/* Derived quantities at the current state, gait_sim_time(sim); the same as
 * gait_sim_frame_at(sim, gait_sim_time(sim), frame). A NULL frame does
 * nothing; a NULL or uninitialised sim gives a zero frame. */
void gait_sim_frame(const gait_sim *sim, gait_frame *frame);

/* The frame at time t (frame->t == t exactly) inside the last accepted step,
 * [start of the step, gait_sim_time(sim)]: q, qd, activations and fibre
 * lengths from the integrator's dense output (4th order; bit for bit the
 * states at the step's ends), the rest computed from them with the gait
 * modes that held during the step, as the integrator evaluated them; at
 * gait_sim_time(sim) itself, with those after the step's events, as
 * gait_sim_frame does (docs/step.md). Returns GAIT_OK; GAIT_EDONE with the
 * final frame (frame->t = the end time) if the run ended before t;
 * GAIT_ETIME if t is outside the last step and the run goes on (advance
 * first; frame not written); GAIT_ENONFINITE if a quantity of the frame is
 * not finite (frame written; a running sim never gives one: its run ends
 * first); GAIT_EINVAL for a NULL sim or frame, an uninitialised sim, or a
 * NaN or infinite t (frame not written). Thread-safe for a const sim. */
int gait_sim_frame_at(const gait_sim *sim, double t, gait_frame *frame);

/* Continues a run that ended by reaching its duration (end_reason
 * GAIT_END_TIME) up to a longer `duration` (s, > the old one, <= 3600), as if
 * it had been started with that duration: the objective is then scored over
 * the new duration, the J_vel step that the old end closed is reopened, and
 * budgets of 0 are rescaled to the new duration. The run is the one that a
 * longer duration gives except that one step was cut at the old end, so its
 * bits after that differ from a single run's. Lets a caller score the paper's
 * 10 s and then see whether the gait keeps walking, without a second run.
 * Returns GAIT_OK; GAIT_EDONE (sim untouched) if the run has not ended by
 * reaching its duration (still running, fell, budget); GAIT_EINVAL (sim
 * untouched) for a NULL or uninitialised sim or a duration not above the
 * current one, not finite or above 3600 s. */
int gait_sim_extend(gait_sim *sim, double duration);

/* Attaches a caller's device (NULL fn: none) to a sim that gait_sim_init
 * has just made, before its first step (the first slope and the t = 0
 * sample are computed again with it); gait_sim_init clears it. GAIT_OK, or
 * GAIT_EINVAL for a NULL or uninitialised sim or one that has stepped. */
int gait_sim_set_device(gait_sim *sim, gait_device_fn fn, void *user);

/* The objective and metrics so far (final once gait_sim_done()). A NULL
 * result does nothing; a NULL or uninitialised sim gives gait_eval's
 * GAIT_EINVAL result (objective GAIT_OBJECTIVE_INVALID). */
void gait_sim_result(const gait_sim *sim, gait_result *result);

/* A proven lower bound on the objective that gait_sim_result will report
 * once the run ends at its current duration, however it ends (the duration
 * reached, a fall, a range stop, a budget): the head and effort terms
 * accumulated so far, divided by the number of 100 Hz samples of the whole
 * duration (a run that ends sooner has fewer samples and adds J_fail; J_vel
 * and J_fail are never negative). Non-decreasing as the run goes on; the
 * final objective itself once the run has ended (gait_sim_done). Lets an
 * optimiser stop a candidate as soon as it cannot beat a threshold (examples/
 * optimize.c, docs/optimize.md "Early rejection"). GAIT_OBJECTIVE_INVALID for
 * a NULL or uninitialised sim. Thread-safe for a const sim. */
double gait_sim_bound(const gait_sim *sim);

/* ------------------------------------------------------------- evaluation */

/* Simulates params (GAIT_NPARAM design variables, in the order of the
 * gait_param_* table) in env (NULL = gait_env_default()) and writes the
 * objective and its terms into *result. Any finite parameter vector gives a
 * finite objective within the budget of derivative calls (env->max_evals,
 * or for 0 the budget scaled with the duration).
 * Returns GAIT_OK (the run reached the duration, fell, left its range or
 * diverged: a complete evaluation); GAIT_EMAXSTEPS, GAIT_EMAXEVALS or
 * GAIT_EHMIN if that budget stopped the run first (result filled:
 * end_reason GAIT_END_BUDGET, objective scored as a fall at t_end, an
 * incomplete evaluation; docs/step.md); or GAIT_EINVAL (NULL
 * params or result, non-finite parameter, invalid env) with
 * result->objective = GAIT_OBJECTIVE_INVALID.
 * Its gait_sim lives on the stack: needs GAIT_EVAL_STACK_SIZE of it (below).
 * Thread-safe. */
int gait_eval(const double *params, const gait_env *env, gait_result *result);

/* gait_eval and gait_sim_init with the model's constants from spec (NULL:
 * gait_spec_default, the same bits as gait_eval); an invalid spec is
 * GAIT_EINVAL as an invalid env is. */
int gait_eval_spec(const double *params, const gait_env *env, const gait_spec *spec,
                   gait_result *result);
int gait_sim_init_spec(gait_sim *sim, const double *params, const gait_env *env,
                       const gait_spec *spec);

/* gait_eval with the simulation in caller-owned storage (static, heap or a
 * pool) instead of on the stack, for small stacks (firmware, many threads):
 * the same result, to the bit, with GAIT_SIM_STACK_SIZE of stack. *sim is
 * overwritten by gait_sim_init and afterwards holds the finished run
 * (gait_sim_frame, gait_sim_result read it). Returns as gait_eval, and
 * GAIT_EINVAL also for a NULL sim (result as for invalid params). */
int gait_eval_sim(gait_sim *sim, const double *params, const gait_env *env,
                  gait_result *result);

/* -------------------------------------------------------------- stability */

/* How stable a gait is (docs/stability.md). Both measures run a reference
 * simulation of params in env with the model spec (NULL: gait_spec_default)
 * (its duration is ignored: the runs last as long as the measure needs,
 * budgets of 0 scaled to that as gait_sim_init scales them) in work[0] and
 * branches of it in work[1] (caller-owned, so no allocation and
 * GAIT_SIM_STACK_SIZE of stack); a push is a force along world x on the
 * trunk's COM for 0.1 s (gait_env.push_*), + forward. */
#define GAIT_MULT_MAXSTRIDE 32

/* The stride-to-stride decay of a small push: the Poincare section is the
 * right ankle passing the left one forward (mid-swing of the right leg),
 * located inside the integrator step by its dense output. dist[k] is the
 * distance of the pushed run's state from the reference's at the k-th
 * section after the push (k = 0..strides): coordinates but x (m, rad) and
 * 0.1 s x the rates, as a Euclidean norm. multiplier = exp(slope) of the
 * least-squares line through log dist[k], k = 1..strides: an estimate of the largest Floquet multiplier's modulus while the push is
 * small and above the integration noise (check both by varying push and
 * rtol). */
typedef struct gait_multiplier {
    double multiplier;                      /* estimate, < 1: pushes die out */
    double ratio[GAIT_MULT_MAXSTRIDE];      /* dist[k+1] / dist[k] */
    double dist[GAIT_MULT_MAXSTRIDE + 1];   /* m-equivalent distance */
    double t_section[GAIT_MULT_MAXSTRIDE + 1]; /* s, reference's section times */
    double t_push;                          /* s, start of the push */
    double push;                            /* N */
    int strides;                            /* sections compared after the push */
} gait_multiplier;

/* Walks settle s, pushes at the first section after it with `push` N
 * (nonzero, |push| <= 1e5) for 0.1 s, and compares `strides` (3 ..
 * GAIT_MULT_MAXSTRIDE) sections of both runs. Returns GAIT_OK; GAIT_EDONE if
 * a run fell first (out->strides says how many were compared); GAIT_EINVAL
 * for bad arguments (NULL, settle < 0, ...) or an invalid env or params. */
int gait_stability_multiplier(const double *params, const gait_env *env,
                              const gait_spec *spec, double settle, double push, int strides,
                              gait_sim work[2], gait_multiplier *out);

/* The largest push after which the walker still walks. */
typedef struct gait_push {
    double t_push;        /* s, start of the push: the first right heel strike
                             after settle + 30 % of the stride before it
                             (mid-stance of the right leg), at a step end */
    double stride;        /* s, that stride */
    double forward;       /* N, largest forward push found to be recovered */
    double forward_fail;  /* N, smallest forward push found to fail, or -1
                             if none up to f_max */
    double backward, backward_fail; /* the same backwards (magnitudes) */
} gait_push;

/* For each direction: pushes of 25, 50, 100 ... N up to f_max until one
 * fails (the walker falls or leaves its range within `recover` s after the
 * push ends), then bisection to f_tol N between the last that walked and the
 * first that failed (f_max in (0, 1e5] N; f_tol finite and at least
 * f_max x 2^-52 = f_max x 2.22e-16, about the spacing of doubles near f_max,
 * the finest bracket doubles can hold; the bisection also stops when the
 * bracket's ends are adjacent doubles, after at most 64 halvings). Returns
 * GAIT_OK, GAIT_EDONE if the reference run fell before the push, GAIT_EINVAL
 * for bad arguments (among them an f_tol that is not finite, not positive or
 * below f_max x 2^-52) or input. */
int gait_stability_push(const double *params, const gait_env *env, const gait_spec *spec,
                        double settle, double recover, double f_max, double f_tol,
                        gait_sim work[2], gait_push *out);

/* Stack the library needs, in bytes, with margin: enough for a thread made
 * with pthread_attr_setstacksize(attr, size) to run the call to its end
 * (glibc's thread descriptor and TLS at the top of the stack included).
 * Measured by examples/stack.c (`make stack-sizes` fills in these figures;
 * make check-docs measures again) with
 * <!--gen:compilers-->gcc 12.2.0 and clang 14.0.6<!--/gen-->
 * at <!--gen:levels-->-O0, -O2, -O3<!--/gen-->
 * on <!--gen:machine-->x86_64, glibc 2.36<!--/gen-->:
 * gait_eval needs at most <!--gen:max.thread.eval-->61,568<!--/gen--> B
 * (<!--gen:max.thread.eval.at-->clang -O2, clang -O3<!--/gen-->), at most
 * <!--gen:max.depth.eval.kB-->56.1<!--/gen--> kB below the caller's frame;
 * gait_eval_sim and the gait_sim_* calls at most
 * <!--gen:max.thread.sim-->21,504<!--/gen--> B
 * (<!--gen:max.depth.sim.kB-->16.1<!--/gen--> kB below the caller); the
 * skeleton at most <!--gen:max.thread.skel-->16,448<!--/gen--> B
 * (<!--gen:max.depth.skel.kB-->11.4<!--/gen--> kB below the caller). Sanitizer builds
 * need more and are not covered. docs/embedding.md has the table;
 * tests/test_stack.c runs each in a thread of exactly this size.
 *   GAIT_EVAL_STACK_SIZE  gait_eval (its gait_sim on the stack)
 *   GAIT_SIM_STACK_SIZE   gait_eval_sim, and each gait_sim_* call, with the
 *                         gait_sim in static or heap storage
 *   GAIT_SKEL_STACK_SIZE  gait_skeleton_init and gait_skeleton_advance */
#define GAIT_EVAL_STACK_SIZE 65536
#define GAIT_SIM_STACK_SIZE 24576
#define GAIT_SKEL_STACK_SIZE 20480

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif
#endif /* GAIT_H */
