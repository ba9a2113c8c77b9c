/* A C program with no C library at all, as on bare metal: it brings its own entry point
 * (_start, exiting through a raw Linux system call) and the four memory routines every
 * freestanding C runtime has, and is linked with
 *   -static -nostdlib -nostartfiles -Wl,--gc-sections  libsunsafepoint.a -lgcc
 * so the link fails if the library needs anything else. It calls every exported function
 * and checks the results against the memo's equations, with the expected values worked
 * out by hand (no libm here). Its link map is measured by library_size.py.
 * Exit status 0 when every check passes; the failing checks are written to stderr.
 *
 * Verifies: SSP-FS-1
 */
#include <stddef.h>

#include "sunsafepoint.h"

/* The C runtime pieces a flight image has. Byte loops through volatile pointers, so the
 * compiler cannot turn them back into calls to themselves. */
void *memcpy(void *dst, const void *src, size_t n) {
    volatile unsigned char *d = dst;
    const volatile unsigned char *s = src;
    while (n--) *d++ = *s++;
    return dst;
}
void *memmove(void *dst, const void *src, size_t n) {
    volatile unsigned char *d = dst;
    const volatile unsigned char *s = src;
    if (d < s) {
        while (n--) *d++ = *s++;
    } else {
        while (n--) d[n] = s[n];
    }
    return dst;
}
void *memset(void *dst, int c, size_t n) {
    volatile unsigned char *d = dst;
    while (n--) *d++ = (unsigned char)c;
    return dst;
}
int memcmp(const void *a, const void *b, size_t n) {
    const volatile unsigned char *x = a, *y = b;
    for (; n--; x++, y++) {
        if (*x != *y) return *x - *y;
    }
    return 0;
}
int bcmp(const void *a, const void *b, size_t n) { return memcmp(a, b, n); }

static long sys_write(int fd, const char *text, size_t length) {
    long result;
    __asm__ volatile("syscall" : "=a"(result) : "a"(1), "D"(fd), "S"(text), "d"(length) : "rcx", "r11", "memory");
    return result;
}

/* The entry point: aligns the stack as a call would, runs bare_main and passes its result
 * to exit_group. */
int bare_main(void);
__asm__(".text\n"
        ".globl _start\n"
        "_start:\n"
        "  xor %ebp, %ebp\n"
        "  and $-16, %rsp\n"
        "  call bare_main\n"
        "  mov %eax, %edi\n"
        "  mov $231, %eax\n"
        "  syscall\n"
        "  hlt\n");

static int failures;

static void check(int ok, const char *what) {
    if (!ok) {
        size_t n = 0;
        while (what[n]) n++;
        sys_write(2, "FAIL ", 5);
        sys_write(2, what, n);
        sys_write(2, "\n", 1);
        failures++;
    }
}

static int near(double got, double want, double tolerance) {
    double d = got - want;
    return d <= tolerance && -d <= tolerance;
}

static int vector_near(const double got[3], double x, double y, double z, double tolerance) {
    return near(got[0], x, tolerance) && near(got[1], y, tolerance) && near(got[2], z, tolerance);
}

/* Two NUL-terminated strings are equal (no strcmp here). */
static int same_text(const char *a, const char *b) {
    size_t i = 0;
    while (a[i] != '\0' && a[i] == b[i]) i++;
    return a[i] == b[i];
}

static const double TOLERANCE = 1e-15;
/* tan(pi/8) = sqrt(2) - 1 and tan(3 pi/16), 3 pi/4, to 21 digits. */
static const double TAN_PI_8 = 0.414213562373095048802;
static const double TAN_3PI_16 = 0.668178637919298919998;
static const double THREE_PI_4 = 2.35619449019234492885;

int bare_main(void) {
    SunSafePointConfig config = {0};
    NavAttMsgPayload sun = {0}, nav = {0};
    IMUSensorBodyMsgPayload imu = {0};
    AttGuidMsgPayload out = {0};

    check(SunSafePoint_version() == SUNSAFEPOINT_VERSION, "version");
    check(SunSafePoint_reset(NULL, 0) == SUNSAFEPOINT_STATUS_NULL_POINTER, "reset NULL");

    /* The memo's nominal inputs (section 5): +b3 at the sun, search rate 0.1 rad/s about b3. */
    config.sHatBdyCmd[2] = 1.0;
    config.omega_RN_B[2] = 0.1;
    config.minUnitMag = 0.1;
    config.smallAngle = 0.01 * 3.14159265358979323846 / 180.0;
    check(SunSafePoint_update(&config, 0, &sun, &imu, &out) == SUNSAFEPOINT_STATUS_NOT_RESET, "update before reset");
    check(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "reset");
    imu.AngVelBody[0] = nav.omega_BN_B[0] = 0.01;
    imu.AngVelBody[1] = nav.omega_BN_B[1] = 0.50;
    imu.AngVelBody[2] = nav.omega_BN_B[2] = -0.20;

    /* Memo check 1: s = b1, Phi = 90 deg about -b2: sigma = tan(pi/8) (0, -1, 0), eqs. (1)-(3);
     * omega_BR = omega_BN with no spin, eqs. (4)-(7). */
    sun.vehSunPntBdy[0] = 1.0;
    check(SunSafePoint_update(&config, 0, &sun, &imu, &out) == SUNSAFEPOINT_STATUS_OK, "nominal update");
    check(vector_near(out.sigma_BR, 0.0, -TAN_PI_8, 0.0, TOLERANCE), "nominal sigma_BR");
    check(vector_near(out.omega_BR_B, 0.01, 0.50, -0.20, 0.0), "nominal omega_BR_B");
    check(vector_near(out.omega_RN_B, 0.0, 0.0, 0.0, 0.0) && vector_near(out.domega_RN_B, 0.0, 0.0, 0.0, 0.0),
          "nominal reference rates");
    check(near(config.sunAngleErr, 3.14159265358979323846 / 2.0, TOLERANCE), "nominal sunAngleErr");

    /* Phi = 135 deg (the accurate cross product's branch): s = (1, 0, -1), axis -b2. */
    sun.vehSunPntBdy[2] = -1.0;
    check(SunSafePoint_updateNav(&config, 0, &sun, &nav, &out) == SUNSAFEPOINT_STATUS_OK, "135 deg update");
    check(vector_near(out.sigma_BR, 0.0, -TAN_3PI_16, 0.0, TOLERANCE), "135 deg sigma_BR");
    check(near(config.sunAngleErr, THREE_PI_4, TOLERANCE), "135 deg sunAngleErr");
    check(vector_near(config.sunMnvrVec, 0.0, -1.0, 0.0, TOLERANCE), "135 deg sunMnvrVec");

    /* Memo check 4: s = -sc, the 180 deg axis of eqs. (8)-(9), sc x b1 = b2: sigma = b2. */
    sun.vehSunPntBdy[0] = 0.0;
    check(SunSafePoint_updateNav(&config, 0, &sun, &nav, &out) == SUNSAFEPOINT_STATUS_OK, "opposed update");
    check(vector_near(out.sigma_BR, 0.0, 1.0, 0.0, TOLERANCE), "opposed sigma_BR");

    /* Memo check 2: no sun (|s| = 0 <= minUnitMag): sigma = 0, omega_RN = the search rate. */
    sun.vehSunPntBdy[2] = 0.0;
    check(SunSafePoint_update(&config, 0, &sun, &imu, &out) == SUNSAFEPOINT_STATUS_OK, "no-sun update");
    check(vector_near(out.sigma_BR, 0.0, 0.0, 0.0, 0.0), "no-sun sigma_BR");
    check(vector_near(out.omega_RN_B, 0.0, 0.0, 0.1, 0.0), "no-sun omega_RN_B");
    check(vector_near(out.omega_BR_B, 0.01, 0.50, -0.20 - 0.1, 0.0), "no-sun omega_BR_B");

    /* A NaN sun heading gets the no-sun guidance, written, with its own status; a NULL
     * pointer is refused. */
    sun.vehSunPntBdy[0] = 1.0 / 0.0 * 0.0; /* NaN, without libm */
    out.omega_RN_B[2] = 0.0;
    check(SunSafePoint_update(&config, 0, &sun, &imu, &out) == SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR, "NaN sun");
    check(vector_near(out.omega_RN_B, 0.0, 0.0, 0.1, 0.0), "no-sun guidance after NaN sun");
    check(SunSafePoint_updateNav(&config, 0, &sun, NULL, &out) == SUNSAFEPOINT_STATUS_NULL_POINTER, "NULL rate");
    check(same_text(SunSafePoint_statusName(SUNSAFEPOINT_STATUS_NULL_POINTER), "SUNSAFEPOINT_STATUS_NULL_POINTER"),
          "status name");
    check(same_text(SunSafePoint_statusName(-1), "SUNSAFEPOINT_STATUS_UNKNOWN"), "unknown status name");

    if (failures == 0) sys_write(1, "all checks passed\n", 18);
    return failures == 0 ? 0 : 1;
}
