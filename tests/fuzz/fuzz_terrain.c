/* fuzz_terrain.c - libFuzzer target: the input bytes are terrain text, "x h"
 * lines for gait_terrain_parse and, its first line, a form for
 * gait_terrain_set; a terrain that parses must be valid, its heights bounded,
 * and it must run (a short gait_eval with no crash and no non-finite result)
 * (check_terrain.h). Any violation aborts, so libFuzzer keeps the input.
 *
 *   make fuzz-build && build/fuzz/fuzz_terrain build/fuzz/corpus_terrain tests/fuzz/corpus/terrain
 */
#include <stdio.h>
#include <stdlib.h>
#include "check_terrain.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *why = check_terrain_input(data, size);
    if (why) {
        fprintf(stderr, "fuzz_terrain: %s\n", why);
        abort();
    }
    return 0;
}
