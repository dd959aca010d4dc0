/* suites.h - every test suite, in the order tests/run.c runs them.
 * SUITE(name) declares and runs `void test_name(void)`. */
SUITE(api)
SUITE(elementary)
SUITE(env)
SUITE(dynamics)
SUITE(integrator)
SUITE(contact)
SUITE(muscle)
SUITE(reflex)
SUITE(sim)
SUITE(hostile)
SUITE(walk)
SUITE(presets)
