/* run.c - the test runner: runs every suite of suites.h, prints one line per
 * failure and one per suite ("suite NAME N passed, N failed", or "suite NAME
 * skipped: why" for a suite that could not run here) and ends with "N passed,
 * N failed" (", N suites skipped" if any); exit status 1 on any failure.
 * An optional argument runs only the suites whose name contains it. */
#include <stdio.h>
#include <string.h>
#include "harness.h"

long harness_pass, harness_fail;
const char *harness_skip_why;

#define SUITE(name) void test_##name(void);
#include "suites.h"
#undef SUITE

int main(int argc, char **argv)
{
    const char *only = argc > 1 ? argv[1] : NULL;
    long skipped = 0;
#define SUITE(name)                                                        \
    if (!only || strstr(#name, only)) {                                    \
        long f0 = harness_fail, p0 = harness_pass;                         \
        harness_skip_why = NULL;                                           \
        test_##name();                                                     \
        if (harness_skip_why && harness_pass == p0 && harness_fail == f0) {\
            printf("suite %-12s skipped: %s\n", #name, harness_skip_why);  \
            skipped++;                                                     \
        } else                                                             \
            printf("suite %-12s %ld passed, %ld failed\n", #name,          \
                   harness_pass - p0, harness_fail - f0);                  \
    }
#include "suites.h"
#undef SUITE
    if (skipped) printf("%ld passed, %ld failed, %ld suites skipped\n", harness_pass, harness_fail,
                        skipped);
    else printf("%ld passed, %ld failed\n", harness_pass, harness_fail);
    return harness_fail ? 1 : 0;
}
