/* harness.h - the test suite's tiny harness: CHECK macros and counters.
 *
 * Each tests/test_<component>.c defines one or more `void test_<name>(void)`
 * suites and lists them in tests/suites.h; tests/run.c calls every suite and
 * ends with the line "N passed, N failed". A failing check prints one line:
 * file:line: the expression and, for tolerance checks, both values. A suite
 * that cannot run here calls SKIP_SUITE("why") and returns: the runner
 * prints "suite NAME skipped: why" instead of its counts, and the skipped
 * suites are counted on the last line. */
#ifndef GAIT_TEST_HARNESS_H
#define GAIT_TEST_HARNESS_H

#include <math.h>
#include <stdio.h>

extern long harness_pass, harness_fail;
extern const char *harness_skip_why; /* set by SKIP_SUITE, cleared per suite */

#define SKIP_SUITE(why) (harness_skip_why = (why))

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (cond) harness_pass++;                                          \
        else {                                                             \
            harness_fail++;                                                \
            printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);         \
        }                                                                  \
    } while (0)

/* |a - b| <= tol (false for NaN). */
#define CHECK_NEAR(a, b, tol)                                              \
    do {                                                                   \
        double ha_ = (a), hb_ = (b), ht_ = (tol);                          \
        if (fabs(ha_ - hb_) <= ht_) harness_pass++;                        \
        else {                                                             \
            harness_fail++;                                                \
            printf("FAIL %s:%d: %s = %.17g, %s = %.17g, tol %.3g\n",      \
                   __FILE__, __LINE__, #a, ha_, #b, hb_, ht_);             \
        }                                                                  \
    } while (0)

/* |a - b| <= rel * max(|a|, |b|) + abs_tol. */
#define CHECK_REL(a, b, rel, abs_tol)                                      \
    CHECK_NEAR(a, b, (rel) * fmax(fabs(a), fabs(b)) + (abs_tol))

#endif
