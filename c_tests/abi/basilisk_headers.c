/* Basilisk's payload headers (bsk-sdk 2.12.1) and sunsafepoint.h in one C99 translation
 * unit, in the order BASILISK_FIRST picks (1: Basilisk's first, 0: ours first), and
 * Basilisk-typed payloads passed straight to both update functions: the memo's nominal
 * check (section 4.1, c_tests/memo/memo_check.h) against its closed form and the memo's equations. Exits non-zero on any mismatch.
 * Verifies: SSP-ABI-10 */
#if BASILISK_FIRST
#include "architecture/msgPayloadDefC/AttGuidMsgPayload.h"
#include "architecture/msgPayloadDefC/IMUSensorBodyMsgPayload.h"
#include "architecture/msgPayloadDefC/NavAttMsgPayload.h"
#include "sunsafepoint.h"
#else
#include "sunsafepoint.h"
#include "architecture/msgPayloadDefC/NavAttMsgPayload.h"
#include "architecture/msgPayloadDefC/IMUSensorBodyMsgPayload.h"
#include "architecture/msgPayloadDefC/AttGuidMsgPayload.h"
#endif

/* The memo's checks, written against whichever typedefs came first. */
#include "memo_check.h"

int main(void) {
    const int failures = memo_check1("imu") + memo_check1("nav");
    printf("C99, %s first: %s\n", BASILISK_FIRST ? "Basilisk's headers" : "sunsafepoint.h",
           failures == 0 ? "PASSED" : "FAILED");
    return failures == 0 ? 0 : 1;
}
