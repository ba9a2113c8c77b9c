/* The one argument of every memo check program: "imu" (SunSafePoint_update, body rate from
 * IMUSensorBodyMsgPayload) or "nav" (SunSafePoint_updateNav, from NavAttMsgPayload). */
#ifndef SUNSAFEPOINT_TEST_WIRING_H
#define SUNSAFEPOINT_TEST_WIRING_H

#include <stdio.h>
#include <string.h>

/* 1 for "nav", 0 for "imu"; for anything else (NULL included) -1, after the usage line. */
static inline int wiring_of(const char *arg) {
    int nav = -1;
    if (arg != NULL && strcmp(arg, "nav") == 0) {
        nav = 1;
    } else if (arg != NULL && strcmp(arg, "imu") == 0) {
        nav = 0;
    } else {
        fprintf(stderr, "usage: <check> imu|nav\n");
    }
    return nav;
}

#endif /* SUNSAFEPOINT_TEST_WIRING_H */
