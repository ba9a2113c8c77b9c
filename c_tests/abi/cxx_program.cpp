// The library from C++11: memo check 1 (section 4.1) through both update entry points,
// against the memo's closed form. Exits non-zero on any mismatch.
// Verifies: SSP-ABI-8
#include "sunsafepoint.h"
#include "nominal_check.hpp"

int main() {
    const int failures = nominal(false) + nominal(true);
    std::printf("C++ nominal check: %s\n", failures == 0 ? "PASSED" : "FAILED");
    return failures == 0 ? 0 : 1;
}
