/* The Legacy Code Tool blocks of docs/simulink.md, driven as a generated model drives them.
 *
 * The model's storage is laid out as Simulink Coder lays it out for these blocks: the
 * parameters p1..p5, the work vector work1, and the outputs y1 (guidance) and y2 (status) in
 * the global block-output structure. The block declares its outputs conditionally written
 * (SS_NOT_REUSABLE_AND_GLOBAL), so nothing but the block writes y1 and its memory persists
 * from step to step. The calls come in the model's order: initialize conditions on storage
 * of indeterminate contents, then one output call per step; an enabled subsystem that resets
 * its states calls initialize conditions again mid-run. Through both entry points:
 * - accepted steps give the memo's values (checks 1 and 2, and check 1's geometry about
 *   another axis with a spin rate);
 * - a NaN sun heading (since 1.2.0) gives y2 = SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR
 *   with y1 written: the no-sun guidance of check 2, also right after a reset;
 * - a refused step (a NaN body rate) leaves y1 bit for bit as the last written step left it;
 * - a parameter edited during the run changes nothing until the next reset, which applies it;
 * - a reset zeroes y1, and with invalid parameters every step reports NOT_RESET on y2 and
 *   leaves y1 zero.
 *
 * Verifies: SSP-SL-1, SSP-SL-2, SSP-SL-3, SSP-SL-5, SSP-SL-6 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../common/update_inputs.h"
#include "sunsafepoint_lct.h"

#define TOLERANCE 1e-12 /* memo Table 2, absolute per component */
#define MEMO_PI 3.14159265358979323846

typedef struct {
    struct {
        double p1[3], p2, p3, p4[3], p5; /* sHatBdyCmd, minUnitMag, smallAngle, omega_RN_B, sunAxisSpinRate */
    } params;
    struct {
        SunSafePointConfig work1;
    } dwork;
    struct {
        AttGuidMsgPayload y1;
        int32_t y2;
    } block_io;
} Model;

typedef enum { WIRING_IMU, WIRING_NAV } Wiring;

static const double NOMINAL_RATE[3] = {0.01, 0.50, -0.20}; /* memo section 5 */
static const double SEARCH_RATE[3] = {0.0, 0.0, 0.1};

static int failures;

static void check(int ok, Wiring wiring, const char *what) {
    if (!ok) {
        fprintf(stderr, "FAIL (%s wiring): %s\n", wiring == WIRING_NAV ? "nav" : "imu", what);
        failures++;
    }
}

static void set_nominal_params(Model *model) {
    static const double axis[3] = {0.0, 0.0, 1.0};
    memcpy(model->params.p1, axis, sizeof axis);
    model->params.p2 = 0.1;
    model->params.p3 = 0.01 * MEMO_PI / 180.0;
    memcpy(model->params.p4, SEARCH_RATE, sizeof SEARCH_RATE);
    model->params.p5 = 0.0;
}

/* mdlInitializeConditions, as the block's InitializeConditionsFcnSpec calls it. */
static void initialize_conditions(Model *model) {
    sunsafepoint_lct_reset(&model->dwork.work1, &model->block_io.y1, model->params.p1, model->params.p2,
                           model->params.p3, model->params.p4, model->params.p5);
}

/* mdlOutputs, as the block's OutputFcnSpec calls it: y2 = f(work1, u1, u2, y1). */
static void output(Model *model, Wiring wiring, const double sun[3], const double rate[3]) {
    UpdateInputs u; /* u1 = u.sun, u2 = u.nav or u.imu */
    update_inputs_fill(&u, sun, rate);
    model->block_io.y2 = wiring == WIRING_NAV
                             ? sunsafepoint_lct_updateNav(&model->dwork.work1, &u.sun, &u.nav, &model->block_io.y1)
                             : sunsafepoint_lct_update(&model->dwork.work1, &u.sun, &u.imu, &model->block_io.y1);
}

static int near3(const double got[3], double x, double y, double z) {
    return fabs(got[0] - x) <= TOLERANCE && fabs(got[1] - y) <= TOLERANCE && fabs(got[2] - z) <= TOLERANCE;
}

/* y1 against a guidance message given as sigma_BR, omega_RN_B (omega_BR_B = rate - omega_RN_B,
 * eqs. 5 and 7; domega_RN_B = 0, eq. 6). */
static int guidance_is(const AttGuidMsgPayload *y1, const double sigma[3], const double omega_RN[3]) {
    return near3(y1->sigma_BR, sigma[0], sigma[1], sigma[2]) &&
           near3(y1->omega_RN_B, omega_RN[0], omega_RN[1], omega_RN[2]) &&
           near3(y1->omega_BR_B, NOMINAL_RATE[0] - omega_RN[0], NOMINAL_RATE[1] - omega_RN[1],
                 NOMINAL_RATE[2] - omega_RN[2]) &&
           near3(y1->domega_RN_B, 0.0, 0.0, 0.0);
}

static int all_zero_bytes(const AttGuidMsgPayload *y1) {
    static const AttGuidMsgPayload zero; /* all bits zero */
    return memcmp(y1, &zero, sizeof zero) == 0;
}

static void run(Wiring wiring) {
    static const double sun[3] = {1.0, 0.0, 0.0};        /* memo check 1 */
    static const double sun_faint[3] = {0.01, 0.0, 0.0}; /* memo check 2: |s| < minUnitMag */
    const double not_a_number = nan("");
    const double sun_nan[3] = {not_a_number, 0.0, 0.0}, rate_nan[3] = {0.01, not_a_number, -0.2};
    const double t = tan(MEMO_PI / 8.0); /* Phi = 90 deg: |sigma| = tan(Phi/4), eq. (3) */
    const double sigma_check1[3] = {0.0, -t, 0.0}; /* e = s x sc = (1,0,0) x (0,0,1) = (0,-1,0), eq. (1) */
    const double sigma_about_b3[3] = {0.0, 0.0, t}; /* sc = b2: e = (1,0,0) x (0,1,0) = (0,0,1) */
    const double zero[3] = {0.0, 0.0, 0.0}, spin_about_sun[3] = {0.1, 0.0, 0.0}; /* eq. (4) */
    static const double axis_b2[3] = {0.0, 1.0, 0.0}, short_axis[3] = {0.0, 0.0, 0.01};
    Model model;
    AttGuidMsgPayload held;

    /* Start: storage of indeterminate contents, then initialize conditions. */
    memset(&model, 0xA5, sizeof model);
    set_nominal_params(&model);
    initialize_conditions(&model);
    check(all_zero_bytes(&model.block_io.y1), wiring, "initialize conditions did not zero y1");

    output(&model, wiring, sun, NOMINAL_RATE);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_OK && guidance_is(&model.block_io.y1, sigma_check1, zero),
          wiring, "step 1: not memo check 1");
    held = model.block_io.y1;

    output(&model, wiring, sun_nan, NOMINAL_RATE);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR &&
              guidance_is(&model.block_io.y1, zero, SEARCH_RATE),
          wiring, "step 2: a NaN sun heading did not give the no-sun guidance");
    check(memcmp(&model.block_io.y1, &held, sizeof held) != 0, wiring, "step 2: y1 not written");
    held = model.block_io.y1;

    output(&model, wiring, sun_faint, NOMINAL_RATE);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_OK && guidance_is(&model.block_io.y1, zero, SEARCH_RATE),
          wiring, "step 3: not memo check 2");
    check(memcmp(&model.block_io.y1, &held, sizeof held) == 0, wiring, "step 3: not the guidance of step 2");
    held = model.block_io.y1;

    output(&model, wiring, sun, rate_nan);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE, wiring, "step 4: a NaN body rate accepted");
    check(memcmp(&model.block_io.y1, &held, sizeof held) == 0, wiring, "step 4: refused, but y1 changed");

    /* Parameters edited during the run: the work vector keeps the values of the last reset. */
    memcpy(model.params.p1, axis_b2, sizeof axis_b2);
    model.params.p5 = 0.1;
    output(&model, wiring, sun, NOMINAL_RATE);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_OK && guidance_is(&model.block_io.y1, sigma_check1, zero),
          wiring, "step 5: a parameter edit took effect before the reset");

    /* Enabled subsystem re-enabled with "States when enabling: reset". */
    initialize_conditions(&model);
    check(all_zero_bytes(&model.block_io.y1), wiring, "reset did not zero y1");
    output(&model, wiring, sun_nan, NOMINAL_RATE);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR &&
              guidance_is(&model.block_io.y1, zero, SEARCH_RATE),
          wiring, "step 6: a NaN sun heading after the reset did not give the no-sun guidance");
    output(&model, wiring, sun_nan, rate_nan);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE &&
              guidance_is(&model.block_io.y1, zero, SEARCH_RATE),
          wiring, "step 6b: a NaN sun heading and body rate changed y1");
    output(&model, wiring, sun, NOMINAL_RATE);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_OK &&
              guidance_is(&model.block_io.y1, sigma_about_b3, spin_about_sun),
          wiring, "step 7: the reset did not apply the edited parameters");

    /* A reset with an invalid commanded axis: NOT_RESET on every step, y1 stays zero. */
    memcpy(model.params.p1, short_axis, sizeof short_axis);
    initialize_conditions(&model);
    output(&model, wiring, sun, NOMINAL_RATE);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_NOT_RESET && all_zero_bytes(&model.block_io.y1), wiring,
          "step 8: invalid parameters did not give NOT_RESET with y1 zero");
    output(&model, wiring, sun, NOMINAL_RATE);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_NOT_RESET && all_zero_bytes(&model.block_io.y1), wiring,
          "step 9: invalid parameters did not give NOT_RESET with y1 zero");

    /* Valid parameters again at the next reset. */
    set_nominal_params(&model);
    initialize_conditions(&model);
    output(&model, wiring, sun, NOMINAL_RATE);
    check(model.block_io.y2 == SUNSAFEPOINT_STATUS_OK && guidance_is(&model.block_io.y1, sigma_check1, zero),
          wiring, "step 10: not memo check 1 after a reset with valid parameters");
}

int main(void) {
    run(WIRING_IMU);
    run(WIRING_NAV);
    printf("Legacy Code Tool call sequence: %s\n", failures == 0 ? "PASSED" : "FAILED");
    return failures == 0 ? 0 : 1;
}
