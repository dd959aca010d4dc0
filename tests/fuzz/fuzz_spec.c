/* fuzz_spec.c - libFuzzer target: the input bytes are model text for
 * gait_spec_parse; a model that parses must format back to itself, and one
 * that gait_spec_check accepts must run (a short gait_eval_spec with no
 * crash and no non-finite result) (check_spec.h). Any violation aborts, so
 * libFuzzer keeps the input.
 *
 *   make fuzz-build && build/fuzz/fuzz_spec build/fuzz/corpus_spec tests/fuzz/corpus/spec
 */
#include <stdio.h>
#include <stdlib.h>
#include "check_spec.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *why = check_spec_input(data, size);
    if (why) {
        fprintf(stderr, "fuzz_spec: %s\n", why);
        abort();
    }
    return 0;
}
