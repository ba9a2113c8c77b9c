/* The worst paths of the cross test, their stack painted: each export called on the inputs
 * that reach its deepest code (near-opposition with smallAngle = 0, headings that need
 * scaling, each refusal), with the stack below the caller painted first. Prints, for each
 * export, "stack EXPORT BYTES CASE": the most bytes a call wrote below its caller's stack
 * pointer and the case that wrote them. tests/cross/run.sh compares them with the bound
 * tests/cross/stack_bound.py computes from the image; cross.bit_identity leaves these lines
 * out (their values are the processor's). */
#include <stdint.h>

#include "paint.h"
#include "platform.h"
#include "stack.h"
#include "sunsafepoint.h"

enum call { RESET, UPDATE, UPDATE_NAV, STATUS_NAME, VERSION, CALLS };
static const char *const CALL_NAMES[CALLS] = {"SunSafePoint_reset", "SunSafePoint_update", "SunSafePoint_updateNav",
                                              "SunSafePoint_statusName", "SunSafePoint_version"};

/* The arguments of the call painted_call makes. */
static SunSafePointConfig config;
static NavAttMsgPayload sun, nav;
static IMUSensorBodyMsgPayload imu;
static AttGuidMsgPayload out;
static SunSafePointConfig *config_argument;
static volatile int32_t sink;

/* One call with the stack below this frame painted first; the bytes it wrote below this
 * function's stack pointer. */
__attribute__((noinline)) static uint32_t painted_call(enum call which) {
    uintptr_t top = stack_pointer();
    paint_below(top);
    switch (which) {
    case RESET: sink = SunSafePoint_reset(config_argument, 0); break;
    case UPDATE: sink = SunSafePoint_update(config_argument, 0, &sun, &imu, &out); break;
    case UPDATE_NAV: sink = SunSafePoint_updateNav(config_argument, 0, &sun, &nav, &out); break;
    case STATUS_NAME: sink = SunSafePoint_statusName(sink) != 0; break;
    default: sink = (int32_t)SunSafePoint_version(); break;
    }
    return written_below(top);
}

static uint32_t most[CALLS];
static const char *worst[CALLS];

static void measure(enum call which, const char *name) {
    uint32_t used = painted_call(which);
    if (used > most[which] || worst[which] == 0) {
        most[which] = used;
        worst[which] = name;
    }
}

static void vec(double v[3], double x, double y, double z) {
    v[0] = x;
    v[1] = y;
    v[2] = z;
}

/* A config reset for ŝc = b3, the given smallAngle, a search rate and no spin. */
static void reset_config(double smallAngle) {
    static const SunSafePointConfig zero;
    config = zero;
    vec(config.sHatBdyCmd, 0.0, 0.0, 1.0);
    vec(config.omega_RN_B, 0.01, -0.02, 0.1);
    config.minUnitMag = 0.1;
    config.smallAngle = smallAngle;
    config_argument = &config;
    (void)SunSafePoint_reset(&config, 0);
}

static void both_updates(const char *name) {
    measure(UPDATE, name);
    measure(UPDATE_NAV, name);
}

static void put_decimal(uint32_t value) {
    char digits[11];
    int n = 10;
    digits[n] = '\0';
    do digits[--n] = (char)('0' + value % 10u);
    while ((value /= 10u) != 0u);
    platform_write(&digits[n]);
}

void stack_checks(void) {
    /* Headings: near and exactly opposite ŝc, aligned, perpendicular; each at ordinary size,
     * with subnormal components and near overflow (both scaled before use). */
    static const double scales[3] = {1.0, 1e-310, 1e300};
    static const char *const scale_names[3] = {"", " subnormal", " huge"};
    static const double headings[4][3] = {{1e-9, 2e-9, -1.0}, {0.0, 0.0, -1.0}, {1e-9, 0.0, 1.0}, {1.0, 0.0, 0.0}};
    static const char *const heading_names[4] = {"near-opposite", "opposite", "aligned", "perpendicular"};
    static const char *names[3][4];
    static char text[3][4][40];
    const double huge = 1.0e308;
    const double nan = 0.0 / 0.0;
    int s, h, i;
    char *dst;
    const char *src;
    int32_t k;

    for (s = 0; s < 3; s++) {
        for (h = 0; h < 4; h++) {
            dst = text[s][h];
            for (src = heading_names[h]; *src; src++) *dst++ = *src;
            for (src = scale_names[s]; *src; src++) *dst++ = *src;
            *dst = '\0';
            names[s][h] = text[s][h];
        }
    }
    for (i = 0; i < 2; i++) {
        /* smallAngle = 0: no heading counts as aligned or opposed but an exact one. */
        reset_config(i == 0 ? 0.0 : 0.01);
        for (s = 0; s < 3; s++) {
            for (h = 0; h < 4; h++) {
                vec(sun.vehSunPntBdy, headings[h][0] * scales[s], headings[h][1] * scales[s], headings[h][2] * scales[s]);
                vec(imu.AngVelBody, 0.01, 0.02, -0.03);
                vec(nav.omega_BN_B, 0.01, 0.02, -0.03);
                both_updates(names[s][h]);
            }
        }
    }
    /* No sun: too short, not finite. */
    reset_config(0.0);
    vec(sun.vehSunPntBdy, 0.01, 0.0, 0.0);
    both_updates("no sun");
    vec(sun.vehSunPntBdy, nan, 0.0, 1.0);
    both_updates("sun not finite");
    /* Each refusal of an update. */
    vec(sun.vehSunPntBdy, 1e-9, 0.0, -1.0);
    vec(imu.AngVelBody, nan, 0.0, 0.0);
    vec(nav.omega_BN_B, nan, 0.0, 0.0);
    both_updates("rate not finite");
    vec(imu.AngVelBody, huge, -huge, huge);
    vec(nav.omega_BN_B, huge, -huge, huge);
    config.omega_RN_B[0] = -huge;
    both_updates("output not finite");
    reset_config(0.0);
    config.sHatBdyCmd[2] = 2.0;
    both_updates("axis edited");
    reset_config(0.0);
    config.minUnitMag = -1.0;
    both_updates("threshold edited");
    reset_config(0.0);
    config.resetState = 0;
    both_updates("not reset");
    config_argument = 0;
    both_updates("config NULL");
    config_argument = (SunSafePointConfig *)((uintptr_t)&config + 1u);
    both_updates("config misaligned");
    /* Reset: an axis of ordinary size, one near overflow (scaled), each refusal. */
    reset_config(0.0);
    measure(RESET, "axis b3");
    vec(config.sHatBdyCmd, 1e300, -1e300, 1e300);
    measure(RESET, "axis huge");
    vec(config.sHatBdyCmd, nan, 0.0, 1.0);
    measure(RESET, "axis not finite");
    reset_config(0.0);
    config.smallAngle = nan;
    measure(RESET, "threshold not finite");
    config_argument = 0;
    measure(RESET, "config NULL");
    for (k = -1; k <= 9; k++) {
        sink = k;
        measure(STATUS_NAME, "every status");
    }
    measure(VERSION, "version");

    for (i = 0; i < CALLS; i++) {
        platform_write("stack ");
        platform_write(CALL_NAMES[i]);
        platform_write(" ");
        put_decimal(most[i]);
        platform_write(" ");
        platform_write(worst[i]);
        platform_write("\n");
    }
}
