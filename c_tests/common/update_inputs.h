/* The input messages of one update, filled from a sun heading and a body rate, and the
 * update entry point chosen by the wiring: SunSafePoint_update reads the body rate from
 * IMUSensorBodyMsgPayload.AngVelBody, SunSafePoint_updateNav from NavAttMsgPayload.omega_BN_B.
 * Shared by the C test programs of c_tests/ (hosted, freestanding and cross-compiled): it
 * needs no C library header, only the memcpy every C runtime has for a struct copy. */
#ifndef SUNSAFEPOINT_TEST_UPDATE_INPUTS_H
#define SUNSAFEPOINT_TEST_UPDATE_INPUTS_H

#include "sunsafepoint.h"

/* The messages of one update; every field the update does not read is zero. */
typedef struct {
    NavAttMsgPayload sun;        /* vehSunPntBdy: the sun heading s */
    NavAttMsgPayload nav;        /* omega_BN_B: the body rate, for SunSafePoint_updateNav */
    IMUSensorBodyMsgPayload imu; /* AngVelBody: the body rate, for SunSafePoint_update */
} UpdateInputs;

/* Zeroes the messages, then writes s and omega_BN_B into the fields the updates read. */
static inline void update_inputs_fill(UpdateInputs *in, const double s[3], const double omega_BN_B[3]) {
    static const UpdateInputs zero = {0}; /* every field zero */
    int i;
    *in = zero;
    for (i = 0; i < 3; i++) {
        in->sun.vehSunPntBdy[i] = s[i];
        in->nav.omega_BN_B[i] = omega_BN_B[i];
        in->imu.AngVelBody[i] = omega_BN_B[i];
    }
}

/* One update, callTime 0, through SunSafePoint_updateNav (with `nav`) if through_nav is
 * non-zero, else SunSafePoint_update (with `imu`). The pointers pass through as given, NULL
 * or misaligned ones included. */
static inline int32_t update_call(SunSafePointConfig *config, int through_nav, const NavAttMsgPayload *sun,
                                  const NavAttMsgPayload *nav, const IMUSensorBodyMsgPayload *imu,
                                  AttGuidMsgPayload *out) {
    return through_nav ? SunSafePoint_updateNav(config, 0, sun, nav, out) : SunSafePoint_update(config, 0, sun, imu, out);
}

/* One update of `config` with the sun heading s and the body rate omega_BN_B, through the
 * entry point chosen by through_nav (as update_call). */
static inline int32_t update_from(SunSafePointConfig *config, int through_nav, const double s[3],
                                  const double omega_BN_B[3], AttGuidMsgPayload *out) {
    UpdateInputs in;
    update_inputs_fill(&in, s, omega_BN_B);
    return update_call(config, through_nav, &in.sun, &in.nav, &in.imu, out);
}

#endif /* SUNSAFEPOINT_TEST_UPDATE_INPUTS_H */
