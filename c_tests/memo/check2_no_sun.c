/* Memo check 2 (section 4.2): |s| below minUnitMag, so sigma = 0 and the search rate is the reference.
 * Verifies: SSP-EQ-6, SSP-EQ-7, SSP-BR-1 */
#include "memo_check.h"

int main(int argc, char **argv) {
    SunSafePointConfig config;
    AttGuidMsgPayload want;
    double s[3], omega_BN_B[3];
    nominal_case(&config, s, omega_BN_B, &want);

    s[0] = 0.01; /* |s| = 0.01 < minUnitMag = 0.1 */
    memcpy(want.omega_RN_B, NOMINAL_SEARCH_RATE, sizeof want.omega_RN_B);
    want.omega_BR_B[2] = omega_BN_B[2] - NOMINAL_SEARCH_RATE[2]; /* eq. (7) */
    return argc == 2 && run_check(argv[1], &config, s, omega_BN_B, &want) == 0 ? 0 : 1;
}
