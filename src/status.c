/*
 * status.c - library version and status-code descriptions.
 *
 * gait_version() and gait_version_number() report the version the library was
 * built with, so a program can check that header and library match (the
 * SQLite convention). gait_status_string() maps each enum gait_status code to
 * a static description. No state: only const string tables.
 */
#include "gait_internal.h"

const char *gait_version(void)
{
    return GAIT_VERSION_STRING;
}

int gait_version_number(void)
{
    return GAIT_VERSION_NUMBER;
}

/* Indexed by -status, so GAIT_OK (0) first; must follow enum gait_status. */
static const char *const status_text[] = {
    "ok",
    "invalid argument (NULL, non-finite or out of range)",
    "integrator: maximum number of steps reached",
    "integrator: maximum number of derivative calls reached",
    "integrator: step size fell below the minimum",
    "non-finite derivative or state",
    "simulation already finished",
    "parse error",
    "time out of reach (before the time already reached, or outside the last step)"
};

const char *gait_status_string(int status)
{
    int n = (int)(sizeof status_text / sizeof status_text[0]);

    if (status > 0 || status <= -n)
        return "unknown status";
    return status_text[-status];
}
