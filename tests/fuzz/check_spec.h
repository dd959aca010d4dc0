/* check_spec.h - what fuzz_spec.c checks on one input, shared with the
 * replay of tests/fuzz/regress/spec-* and of the seed corpus
 * tests/fuzz/corpus/spec/ in tests/test_hostile.c. The input is model text
 * (what users trade as model files, docs/spec.md):
 *   1. gait_spec_parse of exactly `size` bytes (a buffer of that size, no NUL
 *      terminator) over gait_spec_default: status GAIT_OK or GAIT_EPARSE; on
 *      GAIT_EPARSE a line in 1..lines, a reason, and the spec unchanged;
 *   2. on GAIT_OK, gait_spec_check agrees with gait_spec_invalid, and the
 *      spec formats to text that parses back to the same text (the same
 *      bits);
 *   3. a model the check accepts runs: a short gait_eval_spec of the default
 *      gait (check_eval.h's fuzz_env_base: 0.1 s, at most 5000 derivative
 *      calls) must meet every property of check_eval_result (no crash, a
 *      valid status, a finite objective, terms and metrics within the
 *      budgets), and a model the check refuses must be GAIT_EINVAL with
 *      GAIT_OBJECTIVE_INVALID. */
#ifndef GAIT_CHECK_SPEC_H
#define GAIT_CHECK_SPEC_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "../../gait.h"
#include "check_eval.h"

/* Lines as the parser counts them: '\n'-separated, an empty rest after a
 * final '\n' not counted. */
static int check_spec_lines(const char *text, size_t len)
{
    size_t i;
    int n = 0;
    for (i = 0; i < len; i++)
        if (text[i] == '\n') n++;
    return n + (len > 0 && text[len - 1] != '\n');
}

/* gait_spec_format into a new heap buffer (NULL if out of memory). */
static char *check_spec_format(const gait_spec *sp, size_t *len)
{
    size_t n = gait_spec_format(sp, NULL, 0);
    char *buf = (char *)malloc(n + 1);
    if (buf) gait_spec_format(sp, buf, n + 1);
    *len = n;
    return buf;
}

/* Runs one fuzz input. NULL if it passes. */
static const char *check_spec_input(const uint8_t *data, size_t size)
{
    gait_spec sp, before, back;
    double params[GAIT_NPARAM];
    gait_env env;
    gait_result r;
    const char *why = NULL, *reason = NULL, *field, *range = NULL;
    char *text, *t1, *t2;
    size_t n1, n2;
    int line = -12345, st;
    text = (char *)malloc(size ? size : 1);
    if (!text) return NULL;
    memcpy(text, data, size);
    gait_spec_default(&sp);
    memcpy(&before, &sp, sizeof sp);
    st = gait_spec_parse(text, size, &sp, &line, &reason);
    free(text);
    if (st != GAIT_OK && st != GAIT_EPARSE) return "spec_parse: status neither OK nor EPARSE";
    if (st == GAIT_EPARSE) {
        if (line < 1 || line > check_spec_lines((const char *)data, size))
            return "spec_parse: error line out of range";
        if (!reason) return "spec_parse: an error without a reason";
        if (memcmp(&sp, &before, sizeof sp) != 0) return "spec_parse: spec changed on error";
        return NULL;
    }
    field = gait_spec_invalid(&sp, &range);
    if ((gait_spec_check(&sp) == GAIT_OK) != (field == NULL))
        return "spec_check disagrees with spec_invalid";
    if (field && !range) return "spec_invalid: a field without its range";
    /* format -> parse -> format: the same text */
    t1 = check_spec_format(&sp, &n1);
    if (!t1) return NULL;
    gait_spec_default(&back);
    line = 0;
    if (gait_spec_parse(t1, n1, &back, &line, NULL) != GAIT_OK) why = "format -> parse: does not parse";
    t2 = why ? NULL : check_spec_format(&back, &n2);
    if (!why && t2 && (n1 != n2 || memcmp(t1, t2, n1) != 0)) why = "format -> parse: not the same";
    free(t1);
    free(t2);
    if (why) return why;
    /* the model runs: a short evaluation of the default gait */
    gait_params_default(params);
    fuzz_env_base(&env);
    memset(&r, 0x5a, sizeof r);
    st = gait_eval_spec(params, &env, &sp, &r);
    if (field) {
        if (st != GAIT_EINVAL) return "a refused model: status is not GAIT_EINVAL";
        if (r.objective != GAIT_OBJECTIVE_INVALID) return "a refused model: objective not INVALID";
        return NULL;
    }
    return check_eval_result(params, &env, st, &r);
}

#endif
