/* Memo check 5 (section 4.5): s = -sHatBdyCmd with sHatBdyCmd = b1, so eHat180_B = sc x b2 = (0,0,1) (eq. 9).
 * Verifies: SSP-EQ-9, SSP-BR-3 */
#include "memo_check.h"

int main(int argc, char **argv) {
    SunSafePointConfig config;
    AttGuidMsgPayload want;
    double s[3], omega_BN_B[3];
    nominal_case(&config, s, omega_BN_B, &want);

    config.sHatBdyCmd[0] = 1.0;
    config.sHatBdyCmd[2] = 0.0;
    s[0] = -1.0;
    want.sigma_BR[2] = 1.0; /* tan(180 deg / 4) = 1 */
    return argc == 2 && run_check(argv[1], &config, s, omega_BN_B, &want) == 0 ? 0 : 1;
}
