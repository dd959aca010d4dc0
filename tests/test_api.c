/* test_api.c - the version functions and the status strings (src/status.c).
 * The library's version must match the header it is compiled against, and
 * every status code must have its own non-empty description. */
#include <string.h>
#include "../gait.h"
#include "harness.h"

static void test_version(void)
{
    CHECK(gait_version() != NULL);
    CHECK(strcmp(gait_version(), GAIT_VERSION_STRING) == 0);
    CHECK(gait_version_number() == GAIT_VERSION_NUMBER);
    CHECK(GAIT_VERSION_NUMBER == GAIT_VERSION_MAJOR * 10000
                                 + GAIT_VERSION_MINOR * 100 + GAIT_VERSION_PATCH);
}

static void test_status_strings(void)
{
    static const int codes[] = {
        GAIT_OK, GAIT_EINVAL, GAIT_EMAXSTEPS, GAIT_EMAXEVALS,
        GAIT_EHMIN, GAIT_ENONFINITE, GAIT_EDONE, GAIT_EPARSE, GAIT_ETIME
    };
    const int n = (int)(sizeof codes / sizeof codes[0]);
    const char *unknown = gait_status_string(12345);
    int i, j;

    CHECK(unknown != NULL && unknown[0] != '\0');
    CHECK(gait_status_string(-12345) != NULL);
    CHECK(gait_status_string(1) != NULL);
    for (i = 0; i < n; i++) {
        const char *s = gait_status_string(codes[i]);
        CHECK(s != NULL && s[0] != '\0');
        if (!s) continue;
        /* a known code must not fall through to the unknown text */
        CHECK(!unknown || strcmp(s, unknown) != 0);
        for (j = 0; j < i; j++) {
            const char *t = gait_status_string(codes[j]);
            CHECK(t != NULL && strcmp(s, t) != 0);
        }
    }
    /* the code just past the last one is unknown too */
    CHECK(unknown && strcmp(gait_status_string(GAIT_ETIME - 1), unknown) == 0);
}

void test_api(void)
{
    test_version();
    test_status_strings();
}
