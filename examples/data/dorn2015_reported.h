/*
 * dorn2015_reported.h - the numbers Dorn et al. (2015) report in their text,
 * for comparing examples/results.c's predictions with the paper's.
 *
 * Source: T. W. Dorn, J. M. Wang, J. L. Hicks, S. L. Delp. Predictive
 * Simulation Generates Human Adaptations during Loaded and Inclined Walking.
 * PLoS ONE 10(4): e0121407, 2015. doi:10.1371/journal.pone.0121407.
 * Each value names the section of the paper it is taken from. The paper's
 * figures (e.g. Fig 4's bars per load) give more values, but only as plots;
 * only numbers stated in the text are copied here.
 */
#ifndef GAIT_EXAMPLES_DORN2015_REPORTED_H
#define GAIT_EXAMPLES_DORN2015_REPORTED_H

/* Results, "Simulations of Normal Walking": "Our simulated metabolic energy
 * expenditure (including basal rate) was 3.91 W/kg". */
#define DORN_MET_LEVEL_WITH_BASAL_W_PER_KG 3.91

/* Results, "Simulations of Normal Walking": "92% of the gait cycle of joint
 * angles ... and 78% of the joint moments ... were within 1 standard
 * deviation of experimental data". */
#define DORN_WITHIN_SD_ANGLES_PCT 92.0
#define DORN_WITHIN_SD_MOMENTS_PCT 78.0

/* Results, "Simulations of Inclined Walking": "At an incline of 5° and 10°,
 * the model adopted a strategy that was kinematically similar to normal
 * walking, with hip, knee, and ankle curves largely within 1 standard
 * deviation of normal gait." (no number) */

/* Results, "Simulations of Loaded Walking": "Walking simulations across all
 * loads predicted a constant stride length (1.45 m)". */
#define DORN_STRIDE_LENGTH_LOADED_M 1.45

/* Results, "Simulations of Loaded Walking": the percent increase in peak
 * vertical GRF in the 2nd half of stance "roughly corresponded to the added
 * load (with a rate of 9.8% for every load increase of 10% body weight)". */
#define DORN_GRF_LATE_PCT_PER_10PCT_BW 9.8

/* Results, "Simulations of Inclined Walking": at 15 and 20 deg, "peak
 * stance-phase hip flexion angles up to 33°, stance-phase knee flexion angles
 * up to 42° and stance-phase ankle dorsiflexion angles up to 19°". */
#define DORN_CROUCH_HIP_FLEX_DEG 33.0
#define DORN_CROUCH_KNEE_FLEX_DEG 42.0
#define DORN_CROUCH_ANKLE_DORSI_DEG 19.0

/* Results, "Simulations of Inclined Walking": "our simulations predicted an
 * increase of 34% at 5° and 71% at 10° incline above level walking", against
 * Silder et al.'s "mean increase (excluding basal rate) of 113% above level
 * walking at 5.71° incline" (people). */
#define DORN_MET_INCREASE_5DEG_PCT 34.0
#define DORN_MET_INCREASE_10DEG_PCT 71.0
#define SILDER_MET_INCREASE_PCT 113.0
#define SILDER_MET_INCREASE_DEG 5.71

/* Results, first paragraph: "All optimization scenarios found stable
 * solutions with walking speeds of 1.45 ± 0.03 m/s", and the stop rule: "we
 * terminated the optimization when the objective values stopped improving for
 * approximately 300 consecutive iterations". */
#define DORN_SPEED_M_S 1.45
#define DORN_SPEED_SD_M_S 0.03
#define DORN_PATIENCE_GENERATIONS 300

#endif /* GAIT_EXAMPLES_DORN2015_REPORTED_H */
