/* golden.h - golden objectives, to the bit (docs/determinism.md).
 *
 * gait_eval of the shipped default (gait_params_default) and of the initial
 * guess (gait_params_guess), both at gait_env_default() under model.md
 * version 2 (gait_spec_default). The library uses only
 * IEEE-754 basic arithmetic and its own elementary functions, so every
 * configuration listed in docs/determinism.md must give exactly these bits:
 * tests/test_walk.c, tests/test_sim.c and tests/bits.c (make check-bits)
 * compare with ==. A deliberate change of the model, of the default vector or
 * of the default integration settings changes them: update them then (print
 * with %a), and say why in the commit. Hexadecimal, so no decimal conversion
 * stands between the value and the bits. */
#ifndef GAIT_TEST_GOLDEN_H
#define GAIT_TEST_GOLDEN_H

#define GOLDEN_DEFAULT_OBJECTIVE 0x1.654d823d87934p+1 /* 2.791427879375215 */
#define GOLDEN_GUESS_OBJECTIVE 0x1.156d719b0c67p+3    /* 8.669609835461614 */
/* Model version 1 (docs/models/v1.txt) with its shipped default
 * (docs/runs/v1/level.txt): the default before model version 2 (issue 29) */
#define GOLDEN_V1_DEFAULT_OBJECTIVE 0x1.6ea3de6982647p+1 /* 2.8643758788282727 */
/* Off the plane (issue 32, docs/terrain.md): the shipped default on a 4.3 mm
 * step down at 5 m (it walks), and the guess at an incline of 0.0873 rad on
 * rough ground of 3 mm every 0.37 m from -0.5 m, seed 5, under its start
 * (it falls at 1.44 s): the terrain's contact, its hash and the start's
 * placement on it, on every configuration of make check-bits */
#define GOLDEN_STEP_OBJECTIVE 0x1.6734a38d266dcp+1   /* 2.8062939109048397 */
#define GOLDEN_ROUGH_OBJECTIVE 0x1.6b23ed7f6fa94p+21 /* 2974845.6872246955 */

#endif
