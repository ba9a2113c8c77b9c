/* SunSafePoint_statusName from C: every status constant of the header maps to its own
 * name (the constant's identifier, stringified here, so a renamed constant fails to
 * match), each name is a distinct static string returned again on every call, and values
 * that are no status (neighbours of the codes, negatives, INT32_MIN and INT32_MAX) map to
 * "SUNSAFEPOINT_STATUS_UNKNOWN".
 * Verifies: SSP-ABI-9 */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "sunsafepoint.h"

#define STATUS(name) { (name), #name }

struct named_status {
    int32_t value;
    const char *name;
};

static const struct named_status statuses[] = {
    STATUS(SUNSAFEPOINT_STATUS_OK),
    STATUS(SUNSAFEPOINT_STATUS_NULL_POINTER),
    STATUS(SUNSAFEPOINT_STATUS_NOT_RESET),
    STATUS(SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS),
    STATUS(SUNSAFEPOINT_STATUS_INVALID_PARAMETER),
    STATUS(SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR),
    STATUS(SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE),
    STATUS(SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT),
    STATUS(SUNSAFEPOINT_STATUS_MISALIGNED_POINTER),
};
#define STATUS_COUNT (sizeof statuses / sizeof statuses[0])

static const char unknown[] = "SUNSAFEPOINT_STATUS_UNKNOWN";

static int mismatches = 0;

static void expect_name(int32_t value, const char *want) {
    const char *got = SunSafePoint_statusName(value);
    if (got == NULL) {
        (void)fprintf(stderr, "FAIL: statusName(%ld) is NULL\n", (long)value);
        mismatches++;
    } else if (strcmp(got, want) != 0) {
        (void)fprintf(stderr, "FAIL: statusName(%ld) is \"%s\", want \"%s\"\n", (long)value, got, want);
        mismatches++;
    } else if (SunSafePoint_statusName(value) != got) {
        (void)fprintf(stderr, "FAIL: statusName(%ld) is not one static string\n", (long)value);
        mismatches++;
    } else {
        /* as wanted */
    }
}

static int is_status(int32_t value) {
    size_t i;
    for (i = 0; i < STATUS_COUNT; i++) {
        if (statuses[i].value == value) {
            return 1;
        }
    }
    return 0;
}

int main(void) {
    static const int32_t others[] = {INT32_MIN, INT32_MIN + 1, -1000, -2, -1, 9, 10, 100, 255, 256, 65536,
                                     INT32_MAX - 1, INT32_MAX};
    size_t i, j;
    int32_t value;

    for (i = 0; i < STATUS_COUNT; i++) {
        expect_name(statuses[i].value, statuses[i].name);
        for (j = 0; j < i; j++) {
            if (statuses[j].value == statuses[i].value ||
                SunSafePoint_statusName(statuses[j].value) == SunSafePoint_statusName(statuses[i].value)) {
                (void)fprintf(stderr, "FAIL: %s and %s share a value or a name\n", statuses[j].name, statuses[i].name);
                mismatches++;
            }
        }
    }
    for (i = 0; i < sizeof others / sizeof others[0]; i++) {
        if (is_status(others[i]) != 0) {
            (void)fprintf(stderr, "FAIL: %ld is listed as unknown but is a status\n", (long)others[i]);
            mismatches++;
        }
        expect_name(others[i], unknown);
    }
    /* Every value from -64 to 64 that is not a status. */
    for (value = -64; value <= 64; value++) {
        if (is_status(value) == 0) {
            expect_name(value, unknown);
        }
    }
    if (mismatches == 0) {
        (void)printf("statusName: %u statuses and their neighbours named\n", (unsigned)STATUS_COUNT);
    }
    return (mismatches == 0) ? 0 : 1;
}
