/* Overlapping buffers are defined behaviour: the entry points read every input and the
 * config by value before writing anything, then write the output message, then the config's
 * telemetry (sunAngleErr, sunMnvrVec). So a call on buffers that overlap (the output message
 * over an input message, one message passed as both inputs, the config inside a message
 * buffer, everything at one address) gives exactly what the same call gives on separate
 * copies of the inputs as they were at the call, with those writes applied in that order.
 * Each case is compared byte for byte with that prediction; run under SUNSAFEPOINT_SANITIZE,
 * AddressSanitizer and UndefinedBehaviorSanitizer watch every call. Run with "imu" or "nav"
 * to choose the update entry point.
 * Verifies: SSP-ABI-12
 */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "../common/update_inputs.h"
#include "wiring.h"
#include "sunsafepoint.h"

static int through_nav = 0;

/* Byte offsets into one 8-byte-aligned buffer (multiples of 8). */
typedef struct {
    const char *name;
    size_t config_at, sun_at, rate_at, out_at;
} Layout;

static union {
    double align;
    unsigned char bytes[512];
} buffer, expected;

/* The rate message at `rate` read as the one the chosen entry point takes. */
static int32_t call(SunSafePointConfig *config, const NavAttMsgPayload *sun, const void *rate, AttGuidMsgPayload *out) {
    return update_call(config, through_nav, sun, (const NavAttMsgPayload *)rate, (const IMUSensorBodyMsgPayload *)rate,
                       out);
}

static size_t rate_offset(void) {
    return through_nav ? offsetof(NavAttMsgPayload, omega_BN_B) : offsetof(IMUSensorBodyMsgPayload, AngVelBody);
}

static size_t rate_size(void) { return through_nav ? sizeof(NavAttMsgPayload) : sizeof(IMUSensorBodyMsgPayload); }

static int run(Layout l) {
    static const double sun_heading[3] = {1.0, 0.0, 0.0}, rate[3] = {0.01, 0.5, -0.2}, sentinel = -7.0;
    unsigned char *b = buffer.bytes;
    SunSafePointConfig config, config_copy;
    NavAttMsgPayload sun_copy;
    union {
        NavAttMsgPayload nav;
        IMUSensorBodyMsgPayload imu;
    } rate_copy;
    AttGuidMsgPayload out_copy;
    double telemetry_before[4];
    int32_t status, status_copy;

    /* The buffer: a reset config, then the sun heading and the body rate written into their
     * messages' fields (over the config's bytes where they overlap). */
    memset(&buffer, 0, sizeof buffer);
    memset(&config, 0, sizeof config);
    config.sHatBdyCmd[2] = 1.0;
    config.omega_RN_B[2] = 0.1;
    if (SunSafePoint_reset(&config, 0) != SUNSAFEPOINT_STATUS_OK) {
        fprintf(stderr, "FAIL %s: reset\n", l.name);
        return 1;
    }
    config.sunAngleErr = sentinel;
    config.sunMnvrVec[0] = config.sunMnvrVec[1] = config.sunMnvrVec[2] = sentinel;
    memcpy(b + l.config_at, &config, sizeof config);
    memcpy(b + l.sun_at + offsetof(NavAttMsgPayload, vehSunPntBdy), sun_heading, sizeof sun_heading);
    memcpy(b + l.rate_at + rate_offset(), rate, sizeof rate);

    /* The prediction: the same call on separate copies of what the buffer holds. */
    memcpy(&config_copy, b + l.config_at, sizeof config_copy);
    memcpy(&sun_copy, b + l.sun_at, sizeof sun_copy);
    memcpy(&rate_copy, b + l.rate_at, rate_size());
    memcpy(&out_copy, b + l.out_at, sizeof out_copy);
    telemetry_before[0] = config_copy.sunAngleErr;
    memcpy(&telemetry_before[1], config_copy.sunMnvrVec, sizeof config_copy.sunMnvrVec);
    status_copy = call(&config_copy, &sun_copy, &rate_copy, &out_copy);
    memcpy(expected.bytes, b, sizeof expected.bytes);
    if (status_copy == SUNSAFEPOINT_STATUS_OK || status_copy == SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR) {
        memcpy(expected.bytes + l.out_at, &out_copy, sizeof out_copy);
        if (memcmp(&telemetry_before[0], &config_copy.sunAngleErr, sizeof(double)) != 0) {
            memcpy(expected.bytes + l.config_at + offsetof(SunSafePointConfig, sunAngleErr), &config_copy.sunAngleErr,
                   sizeof(double));
        }
        if (memcmp(&telemetry_before[1], config_copy.sunMnvrVec, sizeof config_copy.sunMnvrVec) != 0) {
            memcpy(expected.bytes + l.config_at + offsetof(SunSafePointConfig, sunMnvrVec), config_copy.sunMnvrVec,
                   sizeof config_copy.sunMnvrVec);
        }
    }

    status = call((SunSafePointConfig *)(void *)(b + l.config_at), (const NavAttMsgPayload *)(void *)(b + l.sun_at),
                  b + l.rate_at, (AttGuidMsgPayload *)(void *)(b + l.out_at));
    if (status != status_copy || memcmp(buffer.bytes, expected.bytes, sizeof expected.bytes) != 0) {
        fprintf(stderr, "FAIL %s: status %d (separate copies: %d), buffer %s the prediction\n", l.name, (int)status,
                (int)status_copy, memcmp(buffer.bytes, expected.bytes, sizeof expected.bytes) ? "differs from" : "equals");
        return 1;
    }
    printf("  %-44s status %d\n", l.name, (int)status);
    return 0;
}

int main(int argc, char **argv) {
    static const Layout layouts[] = {
        {"output over the sun message", 0, 200, 304, 200},
        {"output over the rate message", 0, 200, 304, 304},
        {"one message as sun and rate", 0, 200, 200, 304},
        {"output over the config's parameters", 0, 200, 304, 0},
        {"output over the config's telemetry", 0, 200, 304, 48},
        {"config inside the sun message buffer", 0, 0, 304, 200},
        {"config inside the rate message buffer", 0, 200, 0, 304},
        {"everything at one address", 0, 0, 0, 0},
    };
    int failures = 0;
    size_t i;
    through_nav = wiring_of(argc == 2 ? argv[1] : NULL);
    if (through_nav < 0) {
        return 1;
    }
    for (i = 0; i < sizeof layouts / sizeof layouts[0]; i++) {
        failures += run(layouts[i]);
    }
    printf("%s: %s\n", argv[1], failures == 0 ? "PASSED" : "FAILED");
    return failures == 0 ? 0 : 1;
}
