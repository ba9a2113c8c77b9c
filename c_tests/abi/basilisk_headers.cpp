// Basilisk's payload headers (bsk-sdk 2.12.1) and sunsafepoint.h in one C++11 translation
// unit, in the order BASILISK_FIRST picks (1: Basilisk's first, 0: ours first), and
// Basilisk-typed payloads passed straight to both update functions: the memo's nominal
// check (section 4.1) against its closed form. Exits non-zero on any mismatch.
// Verifies: SSP-ABI-10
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

#include "nominal_check.hpp"

int main() {
    const int failures = nominal(false) + nominal(true);
    std::printf("C++11, %s first: %s\n", BASILISK_FIRST ? "Basilisk's headers" : "sunsafepoint.h",
                failures == 0 ? "PASSED" : "FAILED");
    return failures == 0 ? 0 : 1;
}
