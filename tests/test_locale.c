/* test_locale.c - the text formats ignore the host's locale: under a
 * comma-decimal locale (de_DE.UTF-8 or another found on the machine),
 * gait_params_format writes '.', gait_params_parse and gait_env_set read '.'
 * and reject ',', and format -> parse round-trips bit for bit. Skipped, with
 * the reason on the suite's line ("suite locale skipped: ..."), if the
 * machine has no comma-decimal locale (.ci/run generates de_DE.UTF-8). */
#include <locale.h>
#include <string.h>
#include "harness.h"
#include "../gait.h"

static int comma_locale(void)
{
    static const char *const names[] = {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "fr_FR.UTF-8",
                                        "fr_FR.utf8", "nl_NL.UTF-8", "ru_RU.UTF-8"};
    size_t i;
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        const struct lconv *lc;
        if (!setlocale(LC_ALL, names[i])) continue;
        lc = localeconv();
        if (lc && strcmp(lc->decimal_point, ",") == 0) return 1;
    }
    setlocale(LC_ALL, "C");
    return 0;
}

void test_locale(void)
{
    static char text[8192];
    double p[GAIT_NPARAM], q[GAIT_NPARAM];
    gait_env e;
    int line = -1, i;
    size_t n;

    if (!comma_locale()) {
        SKIP_SUITE("no comma-decimal locale installed (tried de_DE, fr_FR, nl_NL, ru_RU; "
                   "`locale -a` lists them; on Debian: locale-gen de_DE.UTF-8)");
        return;
    }
    /* format: C conventions, whole text */
    gait_params_default(p);
    p[0] = 0.0300000000000000023851; /* not a round number, 17 digits matter */
    n = gait_params_format(p, text, sizeof text);
    CHECK(n > 0 && n < sizeof text);
    CHECK(strchr(text, ',') == NULL);
    CHECK(strchr(text, '.') != NULL);
    /* round trip, bit for bit */
    memset(q, 0, sizeof q);
    CHECK(gait_params_parse(text, n, q, &line) == GAIT_OK && line == 0);
    CHECK(memcmp(p, q, sizeof p) == 0);
    for (i = 0; i < GAIT_NPARAM; i++) CHECK(p[i] == q[i]);
    /* the examples */
    CHECK(gait_params_parse("G_SOL 1.2", 9, q, &line) == GAIT_OK);
    CHECK(q[gait_param_index("G_SOL")] == 1.2);
    CHECK(gait_params_parse("G_SOL 1,2", 9, q, &line) == GAIT_EPARSE && line == 1);
    CHECK(q[gait_param_index("G_SOL")] == 1.2);
    gait_env_default(&e);
    CHECK(gait_env_set(&e, "incline", "0.1") == GAIT_OK && e.incline == 0.1);
    CHECK(gait_env_set(&e, "load", "8,5") == GAIT_EPARSE && e.load == 0.0);
    CHECK(gait_env_set(&e, "rtol", "2.385e-7") == GAIT_OK && e.rtol == 2.385e-7);
    setlocale(LC_ALL, "C");
}
