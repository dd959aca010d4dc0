/*
 * sanitized.h - SANITIZED is 1 in an AddressSanitizer build (make
 * check-asan; gcc's __SANITIZE_ADDRESS__ or clang's __has_feature), else 0.
 * Sanitizers grow every frame, so examples/stack.c reports its figures
 * without holding them against gait.h's stated sizes and tests/test_stack.c
 * skips its size checks.
 */
#ifndef GAIT_SANITIZED_H
#define GAIT_SANITIZED_H

#if defined(__SANITIZE_ADDRESS__)
#define SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SANITIZED 1
#endif
#endif
#ifndef SANITIZED
#define SANITIZED 0
#endif

#endif /* GAIT_SANITIZED_H */
