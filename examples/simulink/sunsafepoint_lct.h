/* Glue for Simulink's Legacy Code Tool (LCT), as docs/simulink.md builds the blocks:
 * - the initialize-conditions function copies the block parameters into the
 *   SunSafePointConfig work vector, resets it, and zeroes the guidance output (LCT cannot
 *   fill a work vector's fields from block parameters);
 * - one output function per update entry point, without the 64-bit callTime (the library
 *   does not use it), so no LCT specification carries a 64-bit type.
 * The guidance output is written when the status is SUNSAFEPOINT_STATUS_OK or
 * SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR (a sun heading that is not finite: the output then
 * holds the no-sun guidance, the search rate) and on no other status; the block declares it
 * conditionally written, so on a refused step its memory holds the last written command. */
#ifndef SUNSAFEPOINT_LCT_H
#define SUNSAFEPOINT_LCT_H

#include "sunsafepoint.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Zeroes *config and *guidance, sets the parameters (Basilisk's names and units) and calls
 * SunSafePoint_reset. If the parameters are invalid, every update then returns
 * SUNSAFEPOINT_STATUS_NOT_RESET on the block's status output and writes nothing. */
void sunsafepoint_lct_reset(SunSafePointConfig *config, AttGuidMsgPayload *guidance, const double sHatBdyCmd[3],
                            double minUnitMag, double smallAngle, const double omega_RN_B[3], double sunAxisSpinRate);

/* SunSafePoint_update (body rate from the IMU's AngVelBody) with callTime 0. */
int32_t sunsafepoint_lct_update(SunSafePointConfig *config, const NavAttMsgPayload *sunDirectionInMsg,
                                const IMUSensorBodyMsgPayload *imuInMsg, AttGuidMsgPayload *attGuidanceOutMsg);

/* SunSafePoint_updateNav (body rate from NavAttMsgPayload's omega_BN_B) with callTime 0. */
int32_t sunsafepoint_lct_updateNav(SunSafePointConfig *config, const NavAttMsgPayload *sunDirectionInMsg,
                                   const NavAttMsgPayload *imuInMsg, AttGuidMsgPayload *attGuidanceOutMsg);

#ifdef __cplusplus
}
#endif

#endif /* SUNSAFEPOINT_LCT_H */
