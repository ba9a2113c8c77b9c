//! The closed-loop safe-mode scenario: a rigid spacecraft, its sun sensor and rate gyro, the
//! sunsafepoint module called through its C ABI, and an MRP feedback law on its output.
//!
//! Shared by the `safe_mode` example and `examples/safe_mode/tests/safe_mode.rs`, so the test checks the very
//! simulation the example plots.

#![allow(non_snake_case)]

use nalgebra::{Matrix3, Vector3};
use sunsafepoint_ffi::ffi::{SunSafePoint_reset, SunSafePoint_updateNav, SUNSAFEPOINT_STATUS_OK};
use sunsafepoint_ffi::{AttGuidMsgPayload, NavAttMsgPayload, SunSafePointConfig};

/// Everything that defines one run. `Default` is the scenario docs/safe-mode.md describes.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// `[s]` Simulated time.
    pub duration: f64,
    /// `[s]` Integration step, which is also the guidance and control period.
    pub step: f64,
    /// [kg m^2] Principal inertias, body axes.
    pub inertia: [f64; 3],
    /// [-] Initial attitude σ_B/N.
    pub sigma_BN: [f64; 3],
    /// [rad/s] Initial body rate ω_B/N in body axes.
    pub omega_BN_B: [f64; 3],
    /// [-] Sun direction in the inertial frame N (fixed; normalised by the sensor model).
    pub sun_N: [f64; 3],
    /// [N m/-] Attitude gain K.
    pub K: f64,
    /// [N m s] Rate gain P.
    pub P: f64,
    /// [N m] Limit on each body-axis torque component, as a reaction-wheel set imposes.
    pub torque_limit: f64,
    /// `[s]` The sun is hidden for `eclipse_start <= t < eclipse_end`.
    pub eclipse_start: f64,
    /// `[s]` End of the eclipse.
    pub eclipse_end: f64,
    /// [-] Sun sensor gain: the measured heading is this times the unit sun vector.
    pub sun_sensor_scale: f64,
    /// [-] Standard deviation of the white noise on each heading component.
    pub sun_sensor_noise: f64,
    /// Seed of the noise generator.
    pub seed: u64,
    /// Module parameter: body axis to point at the sun.
    pub sHatBdyCmd: [f64; 3],
    /// Module parameter: headings no longer than this count as "no sun".
    pub minUnitMag: f64,
    /// `[rad]` Module parameter: alignment dead band.
    pub smallAngle: f64,
    /// [rad/s] Module parameter: body-fixed search rate without sun.
    pub omega_RN_B: [f64; 3],
    /// [rad/s] Module parameter: spin about the sun heading while the sun is seen.
    pub sunAxisSpinRate: f64,
}

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            duration: 2500.0,
            step: 0.1,
            // Basilisk's attitude-feedback scenario: spacecraft, initial state and gains.
            inertia: [900.0, 800.0, 600.0],
            sigma_BN: [0.1, 0.2, -0.3],
            omega_BN_B: [0.001, -0.01, 0.03],
            sun_N: [-1.0, 0.0, 0.0],
            K: 3.5,
            P: 30.0,
            torque_limit: 0.2,
            eclipse_start: 1000.0,
            eclipse_end: 1500.0,
            sun_sensor_scale: 0.8,
            sun_sensor_noise: 0.002,
            seed: 1,
            sHatBdyCmd: [0.0, 0.0, 1.0],
            minUnitMag: 0.1,
            smallAngle: 0.0,
            // A slow tumble about b1 sweeps the commanded axis b3 around a great circle.
            omega_RN_B: [0.3_f64.to_radians(), 0.0, 0.0],
            sunAxisSpinRate: 0.0,
        }
    }
}

/// The state at one control instant, with what the sensors, the module and the controller
/// made of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// `[s]` Time.
    pub t: f64,
    /// Whether the sun was hidden (eclipse).
    pub eclipse: bool,
    /// [-] True attitude σ_B/N.
    pub sigma_BN: Vector3<f64>,
    /// [rad/s] True body rate ω_B/N.
    pub omega_BN_B: Vector3<f64>,
    /// `[rad]` True angle between the commanded axis and the sun direction.
    pub sun_angle: f64,
    /// The module's output message.
    pub guidance: AttGuidMsgPayload,
    /// `[rad]` The module's `sunAngleErr` telemetry after the update.
    pub sunAngleErr: f64,
    /// [N m] Torque applied until the next sample.
    pub torque: Vector3<f64>,
}

/// Rigid-body state: attitude σ_B/N (MRPs) and body rate ω_B/N [rad/s].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// [-] σ_B/N, kept on |σ| <= 1.
    pub sigma: Vector3<f64>,
    /// [rad/s] ω_B/N in body axes.
    pub omega: Vector3<f64>,
}

/// Runs the scenario. Returns one sample per step, or the status of a failed module call.
pub fn run(scenario: &Scenario) -> Result<Vec<Sample>, i32> {
    let inertia = Matrix3::from_diagonal(&Vector3::from(scenario.inertia));
    let sun_N = Vector3::from(scenario.sun_N).normalize();
    let sHatBdyCmd = Vector3::from(scenario.sHatBdyCmd).normalize();
    let mut config = SunSafePointConfig {
        sHatBdyCmd: scenario.sHatBdyCmd,
        minUnitMag: scenario.minUnitMag,
        smallAngle: scenario.smallAngle,
        omega_RN_B: scenario.omega_RN_B,
        sunAxisSpinRate: scenario.sunAxisSpinRate,
        ..Default::default()
    };
    // SAFETY: `config` is a live, exclusively borrowed local.
    let status = unsafe { SunSafePoint_reset(&mut config, 0) };
    if status != SUNSAFEPOINT_STATUS_OK {
        return Err(status);
    }

    let steps = (scenario.duration / scenario.step).round() as usize;
    let mut samples = Vec::with_capacity(steps + 1);
    let mut noise = Gaussian::new(scenario.seed);
    let mut state = State { sigma: Vector3::from(scenario.sigma_BN), omega: Vector3::from(scenario.omega_BN_B) };
    for k in 0..=steps {
        let t = k as f64 * scenario.step;
        let time_ns = (t * 1e9).round() as u64;
        let eclipse = scenario.eclipse_start <= t && t < scenario.eclipse_end;
        let sun_B = dcm_BN(&state.sigma) * sun_N;

        // Sensors. In eclipse the sun term vanishes and only the noise is left, far below
        // minUnitMag, so the module takes its no-sun branch.
        let illumination = if eclipse { 0.0 } else { scenario.sun_sensor_scale };
        let heading = sun_B * illumination + noise.vector() * scenario.sun_sensor_noise;
        let sun_msg = NavAttMsgPayload { timeTag: t, vehSunPntBdy: heading.into(), ..Default::default() };
        let nav_msg = NavAttMsgPayload { timeTag: t, omega_BN_B: state.omega.into(), ..Default::default() };

        let mut guidance = AttGuidMsgPayload::default();
        // SAFETY: every pointer refers to a live local of the right type.
        let status = unsafe { SunSafePoint_updateNav(&mut config, time_ns, &sun_msg, &nav_msg, &mut guidance) };
        if status != SUNSAFEPOINT_STATUS_OK {
            return Err(status);
        }

        let torque = control(scenario, &inertia, &guidance, &state.omega);
        samples.push(Sample {
            t,
            eclipse,
            sigma_BN: state.sigma,
            omega_BN_B: state.omega,
            sun_angle: sHatBdyCmd.cross(&sun_B).norm().atan2(sHatBdyCmd.dot(&sun_B)),
            guidance,
            sunAngleErr: config.sunAngleErr,
            torque,
        });
        state = propagate(&state, &torque, &inertia, scenario.step);
    }
    Ok(samples)
}

/// MRP feedback on the guidance message, u = -K σ_B/R - P ω_B/R + ω_B/N × (I ω_B/N),
/// the last term cancelling the gyroscopic torque; each component is then limited.
fn control(s: &Scenario, inertia: &Matrix3<f64>, g: &AttGuidMsgPayload, omega_BN_B: &Vector3<f64>) -> Vector3<f64> {
    let u = -Vector3::from(g.sigma_BR) * s.K - Vector3::from(g.omega_BR_B) * s.P
        + omega_BN_B.cross(&(inertia * omega_BN_B));
    u.map(|c| c.clamp(-s.torque_limit, s.torque_limit))
}

/// One fixed RK4 step of Euler's equations and the MRP kinematics under a constant torque,
/// then the switch to the shadow set if |σ| > 1.
pub fn propagate(x: &State, torque: &Vector3<f64>, inertia: &Matrix3<f64>, dt: f64) -> State {
    let inertia_inv = inertia.try_inverse().expect("a positive-definite inertia");
    let f = |x: &State| State {
        sigma: mrp_rate_matrix(&x.sigma) * x.omega,
        omega: inertia_inv * (torque - x.omega.cross(&(inertia * x.omega))),
    };
    let add = |x: &State, d: &State, h: f64| State { sigma: x.sigma + d.sigma * h, omega: x.omega + d.omega * h };
    let k1 = f(x);
    let k2 = f(&add(x, &k1, dt / 2.0));
    let k3 = f(&add(x, &k2, dt / 2.0));
    let k4 = f(&add(x, &k3, dt));
    let mut next = State {
        sigma: x.sigma + (k1.sigma + k2.sigma * 2.0 + k3.sigma * 2.0 + k4.sigma) * (dt / 6.0),
        omega: x.omega + (k1.omega + k2.omega * 2.0 + k3.omega * 2.0 + k4.omega) * (dt / 6.0),
    };
    let s2 = next.sigma.norm_squared();
    if s2 > 1.0 {
        next.sigma = -next.sigma / s2;
    }
    next
}

/// B(σ)/4 of the MRP kinematics σ̇ = ¼ [(1 - σ²) I + 2 [σ×] + 2 σ σᵀ] ω.
fn mrp_rate_matrix(sigma: &Vector3<f64>) -> Matrix3<f64> {
    let s2 = sigma.norm_squared();
    (Matrix3::identity() * (1.0 - s2) + sigma.cross_matrix() * 2.0 + sigma * sigma.transpose() * 2.0) * 0.25
}

/// The direction cosine matrix `[BN]` of σ_B/N: `I + (8 [σ×]² - 4 (1 - σ²) [σ×]) / (1 + σ²)²`.
pub fn dcm_BN(sigma: &Vector3<f64>) -> Matrix3<f64> {
    let s2 = sigma.norm_squared();
    let x = sigma.cross_matrix();
    Matrix3::identity() + (x * x * 8.0 - x * (4.0 * (1.0 - s2))) / ((1.0 + s2) * (1.0 + s2))
}

/// The figures a reader wants from a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// `[s]` From the start until the sun angle stays below [`POINTED`] (up to the eclipse).
    pub first_convergence: Option<f64>,
    /// `[s]` From the end of the eclipse until the sun angle stays below [`POINTED`].
    pub reconvergence: Option<f64>,
    /// `[rad]` Sun angle at the end of the run.
    pub final_sun_angle: f64,
    /// [rad/s] Largest |ω_B/N| over the run.
    pub peak_rate: f64,
}

/// `[rad]` The pointing the summary counts as "on the sun": 1°.
pub const POINTED: f64 = 1.0 * core::f64::consts::PI / 180.0;

/// Reduces a run to its [`Summary`].
pub fn summarize(scenario: &Scenario, samples: &[Sample]) -> Summary {
    let has_eclipse = scenario.eclipse_end > scenario.eclipse_start && scenario.eclipse_start < scenario.duration;
    let before: Vec<&Sample> = samples.iter().filter(|s| !has_eclipse || s.t < scenario.eclipse_start).collect();
    let after: Vec<&Sample> = samples.iter().filter(|s| has_eclipse && s.t >= scenario.eclipse_end).collect();
    Summary {
        first_convergence: settling_time(&before),
        reconvergence: settling_time(&after).map(|t| t - scenario.eclipse_end),
        final_sun_angle: samples.last().map_or(f64::NAN, |s| s.sun_angle),
        peak_rate: samples.iter().map(|s| s.omega_BN_B.norm()).fold(0.0, f64::max),
    }
}

/// The time of the first sample from which every later one in `samples` is within
/// [`POINTED`]; `None` if the last one is not.
fn settling_time(samples: &[&Sample]) -> Option<f64> {
    let last_off = samples.iter().rposition(|s| s.sun_angle >= POINTED);
    match last_off {
        None => samples.first().map(|s| s.t),
        Some(i) => samples.get(i + 1).map(|s| s.t),
    }
}

/// Seeded standard normal variates: SplitMix64 uniforms through the Box-Muller transform,
/// so a seed repeats its run (bit for bit with the same libm, whose ln and cos it uses).
struct Gaussian {
    state: u64,
}

impl Gaussian {
    fn new(seed: u64) -> Self {
        Gaussian { state: seed }
    }

    /// A uniform variate in (0, 1].
    fn uniform(&mut self) -> f64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) + 1) as f64 / (1u64 << 53) as f64
    }

    fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (2.0 * core::f64::consts::PI * u2).cos()
    }

    fn vector(&mut self) -> Vector3<f64> {
        Vector3::new(self.normal(), self.normal(), self.normal())
    }
}
