//! The memo's nominal case (§5) through the C ABI, as a C caller would make it: prints the
//! guidance message for ŝc = b3, s = b1 and ω_B/N = (0.01, 0.50, -0.20) rad/s.

use sunsafepoint_ffi::ffi::{SunSafePoint_reset, SunSafePoint_update, SUNSAFEPOINT_STATUS_OK};
use sunsafepoint_ffi::{AttGuidMsgPayload, IMUSensorBodyMsgPayload, NavAttMsgPayload, SunSafePointConfig};

fn main() {
    let mut config = SunSafePointConfig {
        sHatBdyCmd: [0.0, 0.0, 1.0],
        minUnitMag: 0.1,
        smallAngle: 0.01_f64.to_radians(),
        omega_RN_B: [0.0, 0.0, 0.1],
        ..Default::default()
    };
    let sun = NavAttMsgPayload { vehSunPntBdy: [1.0, 0.0, 0.0], ..Default::default() };
    let imu = IMUSensorBodyMsgPayload { AngVelBody: [0.01, 0.50, -0.20], ..Default::default() };
    let mut guidance = AttGuidMsgPayload::default();
    // SAFETY: every pointer refers to a live local of the right type.
    let status = unsafe {
        let reset = SunSafePoint_reset(&mut config, 0);
        if reset == SUNSAFEPOINT_STATUS_OK {
            SunSafePoint_update(&mut config, 0, &sun, &imu, &mut guidance)
        } else {
            reset
        }
    };
    if status != SUNSAFEPOINT_STATUS_OK {
        eprintln!("sunsafepoint returned status {status}");
        std::process::exit(1);
    }
    println!("sunAngleErr  = {:.15} rad", config.sunAngleErr);
    println!("sigma_BR     = {:?}", guidance.sigma_BR);
    println!("omega_BR_B   = {:?} rad/s", guidance.omega_BR_B);
    println!("omega_RN_B   = {:?} rad/s", guidance.omega_RN_B);
    println!("domega_RN_B  = {:?} rad/s^2", guidance.domega_RN_B);
}
