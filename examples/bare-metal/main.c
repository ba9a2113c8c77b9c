/* A 10 Hz sun-safe guidance loop on a bare-metal Cortex-M4F, with libsunsafepoint.a.
 *
 * Every SysTick (100 ms) it reads the sun heading and body rate (here from a small
 * simulation of the spacecraft: rigid-body rates, the inertial sun direction seen in body
 * axes, no sun for the first 5 s as in an eclipse), calls SunSafePoint_update, and feeds
 * sigma_BR and omega_BR_B to a PD attitude control law whose torque drives the simulation.
 * It prints the sun angle once every 10 s, and ends with success when the commanded axis
 * has come within 0.01 degrees of the sun and every call returned SUNSAFEPOINT_STATUS_OK.
 * No C library, no libm: build and run with examples/bare-metal/build.sh. */
#include <stdint.h>

#include "platform.h"
#include "sunsafepoint.h"

#define RATE_HZ 10u
#define DT (1.0 / RATE_HZ)
#define SECONDS 150u

static const double INERTIA[3] = {12.0, 10.0, 8.0}; /* kg m^2, principal axes */
static const double K = 0.04, P = 0.2;               /* PD gains per unit inertia: 1/s^2, 1/s */

static void write_number(uint32_t value) {
    char text[11];
    int n = 10;
    text[n] = '\0';
    do {
        text[--n] = (char)('0' + value % 10u);
        value /= 10u;
    } while (value != 0u && n > 0);
    console_write(&text[n]);
}

int main(void) {
    SunSafePointConfig config = {0};
    NavAttMsgPayload sun = {0};
    IMUSensorBodyMsgPayload imu = {0};
    AttGuidMsgPayload guidance = {0};
    /* The simulated spacecraft: body rate, and the sun direction in body axes (120 deg from
     * the solar-panel normal +z at the start). */
    double omega[3] = {0.02, -0.01, 0.015};
    double sun_B[3] = {0.8660254037844386, 0.0, -0.5};
    uint32_t tick = 0, last = systick_ticks, failures = 0;
    double largest_angle = 0.0;
    int32_t status;
    int i;

    config.sHatBdyCmd[2] = 1.0;                          /* the solar-panel normal */
    config.minUnitMag = 0.1;                             /* sun sensor threshold */
    config.smallAngle = 0.01 * 3.14159265358979 / 180.0; /* 0.01 deg */
    config.omega_RN_B[2] = 0.02;                         /* search rate without sun, rad/s */
    status = SunSafePoint_reset(&config, 0);
    if (status != SUNSAFEPOINT_STATUS_OK) {
        console_write(SunSafePoint_statusName(status));
        return 1;
    }
    systick_start(RATE_HZ);

    for (tick = 0; tick < SECONDS * RATE_HZ; tick++) {
        uint64_t time_ns = (uint64_t)tick * (1000000000u / RATE_HZ);
        double torque[3], h[3], cross[3];
        wait_for_tick(last);
        last = systick_ticks;

        /* The sensors. */
        for (i = 0; i < 3; i++) {
            sun.vehSunPntBdy[i] = tick < 5u * RATE_HZ ? 0.0 : sun_B[i]; /* eclipse first */
            imu.AngVelBody[i] = omega[i];
        }
        status = SunSafePoint_update(&config, time_ns, &sun, &imu, &guidance);
        if (status != SUNSAFEPOINT_STATUS_OK) {
            console_write("update: ");
            console_write(SunSafePoint_statusName(status));
            console_write("\n");
            failures++;
            continue; /* hold the last command */
        }

        /* The control law: u = I (-K sigma_BR - P omega_BR_B), and the plant: I dw/dt = u - w x Iw,
         * ds_B/dt = s_B x w (a fixed inertial direction seen from the rotating body). */
        for (i = 0; i < 3; i++) {
            torque[i] = INERTIA[i] * (-K * guidance.sigma_BR[i] - P * guidance.omega_BR_B[i]);
            h[i] = INERTIA[i] * omega[i];
        }
        cross[0] = omega[1] * h[2] - omega[2] * h[1];
        cross[1] = omega[2] * h[0] - omega[0] * h[2];
        cross[2] = omega[0] * h[1] - omega[1] * h[0];
        {
            double s0 = sun_B[0], s1 = sun_B[1], s2 = sun_B[2];
            sun_B[0] += DT * (s1 * omega[2] - s2 * omega[1]);
            sun_B[1] += DT * (s2 * omega[0] - s0 * omega[2]);
            sun_B[2] += DT * (s0 * omega[1] - s1 * omega[0]);
        }
        for (i = 0; i < 3; i++) omega[i] += DT * (torque[i] - cross[i]) / INERTIA[i];

        if (config.sunAngleErr > largest_angle) largest_angle = config.sunAngleErr;
        if ((tick + 1u) % (10u * RATE_HZ) == 0u) {
            console_write("t = ");
            write_number((tick + 1u) / RATE_HZ);
            console_write(" s, sun angle ");
            write_number((uint32_t)(config.sunAngleErr * (180000.0 / 3.14159265358979)));
            console_write(" mdeg\n");
        }
    }
    /* Success: the sun was seen far off at first (120 deg), and is now within 0.01 deg. */
    if (failures == 0u && largest_angle > 2.0 && config.sunAngleErr < 0.01 * 3.14159265358979 / 180.0) {
        console_write("sun acquired: within 0.01 deg, every update OK\n");
        return 0;
    }
    console_write("sun not acquired\n");
    return 1;
}
