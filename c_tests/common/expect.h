/* EXPECT(cond, format, ...): a check that does not stop the test. A failed one prints its
 * line and message and counts itself in `failures`, a static int of the including test. */
#ifndef SUNSAFEPOINT_TESTS_EXPECT_H
#define SUNSAFEPOINT_TESTS_EXPECT_H

#include <stdio.h>

#define EXPECT(cond, ...)                                \
    do {                                                 \
        if (!(cond)) {                                   \
            fprintf(stderr, "FAIL line %d: ", __LINE__); \
            fprintf(stderr, __VA_ARGS__);                \
            fprintf(stderr, "\n");                       \
            failures++;                                  \
        }                                                \
    } while (0)

#endif
