/* test_envmsg.c - the tools' messages of examples/env_error.h against the
 * library's own tables: every gait_env field (src/env_fields.def) has its
 * value in the invalid-environment line (a field missing from the tools'
 * table printed "push_fx = ?"), a model or parameter input without a
 * "name value" line is refused as empty, and model_error's codes. */
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include "../gait.h"
#include "../examples/env_error.h"
#include "harness.h"

#define ENVMSG_ENV_DOUBLE 0
#define ENVMSG_ENV_LONG 1
static const struct {
    const char *name;
    int is_long;
    size_t offset;
} fields[] = {
#define E(name, type, lo, hi, lo_open, hi_open, upper, range) \
    {#name, ENVMSG_##type, offsetof(gait_env, name)},
#include "../src/env_fields.def"
#undef E
};

/* What fn printed to a temporary file, in buf. */
static const char *printed(FILE *f, char *buf, size_t cap)
{
    size_t n;
    rewind(f);
    n = fread(buf, 1, cap - 1, f);
    buf[n] = '\0';
    rewind(f);
    return buf;
}

void test_envmsg(void)
{
    char buf[512], value[64];
    size_t i;
    gait_env env;
    gait_spec sp;
    FILE *f = tmpfile();
    if (!f) {
        printf("FAIL envmsg: tmpfile failed\n");
        harness_fail++;
        return;
    }
    /* every field: its value, as set (2.385 or 7) */
    for (i = 0; i < sizeof fields / sizeof fields[0]; i++) {
        double d = 2.385;
        long l = 7;
        gait_env_default(&env);
        if (fields[i].is_long) memcpy((char *)&env + fields[i].offset, &l, sizeof l);
        else memcpy((char *)&env + fields[i].offset, &d, sizeof d);
        env_error_value(&env, fields[i].name, value, sizeof value);
        if (strcmp(value, fields[i].is_long ? "7" : "2.385"))
            printf("FAIL envmsg: %s shown as '%s'\n", fields[i].name, value);
        CHECK(!strcmp(value, fields[i].is_long ? "7" : "2.385"));
    }

    /* the line of an out-of-range push */
    gait_env_default(&env);
    env.push_fx = 200000.0;
    CHECK(env_error(f, "gait eval", &env) == 1);
    CHECK(strstr(printed(f, buf, sizeof buf),
                 "gait eval: invalid environment: push_fx = 200000 is outside [-1e5, 1e5] N") != NULL);
    gait_env_default(&env);
    CHECK(env_error(f, "gait eval", &env) == 0);

    /* empty inputs: nothing, blank lines and comments; not a line with a word */
    CHECK(input_empty(f, "t", "-", "", 0, 0) == 1);
    CHECK(strstr(printed(f, buf, sizeof buf), "t: standard input: empty parameter file: no \"name value\" "
                                              "line (no text)") != NULL);
    CHECK(input_empty(f, "t", "m.txt", "# c\n\n  \t\r\n#x", 12, 1) == 1);
    CHECK(strstr(printed(f, buf, sizeof buf), "t: m.txt: empty model file") != NULL);
    CHECK(input_empty(f, "t", "p.txt", "# c\n G_SOL 1\n", 12, 0) == 0);
    CHECK(input_empty(f, "t", "p.txt", "x", 1, 0) == 0);

    /* model_error: 3 empty or a parse error, 2 out of range, 0 good */
    gait_spec_default(&sp);
    CHECK(model_error(f, "t", "m", "", 0, &sp) == 3);
    CHECK(model_error(f, "t", "m", "mtu.SOL.fmx 1\n", 14, &sp) == 3);
    CHECK(model_error(f, "t", "m", "mtu.SOL.fmax -1\n", 16, &sp) == 2);
    gait_spec_default(&sp);
    CHECK(model_error(f, "t", "m", "mtu.SOL.fmax 2385\n", 18, &sp) == 0);
    fclose(f);
}
