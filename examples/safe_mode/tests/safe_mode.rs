//! The closed-loop safe-mode scenario of `examples/safe_mode`: the physics it must show
//! (acquisition, search through the eclipse, reacquisition), the rigid-body model it rests
//! on (conservation laws and a closed-form slew), and the figure it draws.

#![allow(non_snake_case)]

#[path = "../figure.rs"]
mod figure;
#[path = "../plot.rs"]
mod plot;
#[path = "../sim.rs"]
mod sim;

use nalgebra::{Matrix3, Vector3};
use sim::{Sample, Scenario, State, POINTED};

/// [s] Bound on the first acquisition, from the initial tumble to within 1° for good, and
/// on the reacquisition after the eclipse. The slowest closed-loop time constant is
/// 2 I/P = 60 s and a torque-limited slew through 180° takes about 200 s; the runs here
/// take 350-530 s.
const CONVERGENCE_BOUND: f64 = 600.0;

fn run(scenario: &Scenario) -> Vec<Sample> {
    sim::run(scenario).unwrap_or_else(|status| panic!("sunsafepoint returned status {status}"))
}

/// Every sample from `from` (inclusive) to `to` (exclusive) is within 1° of the sun.
fn pointed_between(samples: &[Sample], from: f64, to: f64) -> bool {
    samples.iter().filter(|s| s.t >= from && s.t < to).all(|s| s.sun_angle < POINTED)
}

/// Verifies: SSP-BR-1, SSP-ACC-6
#[test]
fn finds_the_sun_searches_through_the_eclipse_and_reacquires() {
    let scenario = Scenario::default();
    let samples = run(&scenario);
    let (start, end) = (scenario.eclipse_start, scenario.eclipse_end);
    assert!(samples[0].sun_angle > 100f64.to_radians(), "the run starts far from the sun");

    assert!(
        pointed_between(&samples, CONVERGENCE_BOUND, start),
        "within 1° from {CONVERGENCE_BOUND} s until the eclipse"
    );
    assert!(pointed_between(&samples, end + CONVERGENCE_BOUND, f64::INFINITY), "within 1° again after the eclipse");
    let summary = sim::summarize(&scenario, &samples);
    assert_converges_twice(&summary);

    let search = Vector3::from(scenario.omega_RN_B);
    let eclipse: Vec<&Sample> = samples.iter().filter(|s| s.eclipse).collect();
    assert_eq!(eclipse.len(), ((end - start) / scenario.step).round() as usize);
    for s in &eclipse {
        // Memo §1.2.2: no attitude feedback, the search rate as reference, ω_B/R = ω_B/N - ω_R/N.
        let g = &s.guidance;
        assert_eq!(g.sigma_BR, [0.0; 3], "t = {}", s.t);
        assert_eq!(g.omega_RN_B, scenario.omega_RN_B, "t = {}", s.t);
        assert_eq!(g.omega_BR_B, <[f64; 3]>::from(s.omega_BN_B - search), "t = {}", s.t);
        assert_eq!(g.domega_RN_B, [0.0; 3], "t = {}", s.t);
    }
    // The rate loop (time constant I1/P = 30 s) has the spacecraft turning at the search
    // rate long before the eclipse ends, and so sweeping the panel axis away from the sun.
    let last = eclipse.last().unwrap();
    assert!((last.omega_BN_B - search).norm() < 1e-6, "rate error {}", (last.omega_BN_B - search).norm());
    assert!(last.sun_angle > 90f64.to_radians());

    for s in samples.iter().filter(|s| !s.eclipse) {
        // Memo eq. (4) with sunAxisSpinRate = 0: the reference is at rest.
        assert_eq!(s.guidance.omega_RN_B, [0.0; 3], "t = {}", s.t);
        assert_eq!(s.guidance.omega_BR_B, <[f64; 3]>::from(s.omega_BN_B), "t = {}", s.t);
    }
    for s in &samples {
        assert!(s.torque.amax() <= scenario.torque_limit, "t = {}", s.t);
        assert!(s.sigma_BN.norm() <= 1.0, "t = {}", s.t);
    }
}

/// Verifies: SSP-EQ-2, SSP-TLM-1
#[test]
fn guidance_sees_the_true_sun_angle_through_a_non_unit_heading() {
    let scenario = Scenario { sun_sensor_noise: 0.0, ..Scenario::default() };
    assert!(scenario.sun_sensor_scale != 1.0);
    let samples = run(&scenario);
    for s in samples.iter().filter(|s| !s.eclipse) {
        assert!((s.sunAngleErr - s.sun_angle).abs() < 1e-12, "t = {}", s.t);
        // Memo eq. (3): |σ_B/R| = tan(Φ/4) of the true angle.
        let sigma = Vector3::from(s.guidance.sigma_BR).norm();
        assert!((sigma - (s.sun_angle / 4.0).tan()).abs() < 1e-12, "t = {}", s.t);
    }
    // Through the eclipse the module keeps the last sun angle it saw (Basilisk's telemetry).
    let before = samples.iter().rfind(|s| s.t < scenario.eclipse_start).unwrap();
    assert!(samples.iter().filter(|s| s.eclipse).all(|s| s.sunAngleErr == before.sunAngleErr));
}

/// Verifies: SSP-EQ-4, SSP-BR-4
#[test]
fn with_a_sun_axis_spin_it_ends_spinning_about_the_sun_line() {
    let spin = 0.01;
    let scenario = Scenario { sunAxisSpinRate: spin, ..Scenario::default() };
    let samples = run(&scenario);
    let summary = sim::summarize(&scenario, &samples);
    assert_converges_twice(&summary);
    for s in &samples {
        let reference = Vector3::from(s.guidance.omega_RN_B);
        if s.eclipse {
            assert_eq!(s.guidance.omega_RN_B, scenario.omega_RN_B, "t = {}", s.t);
        } else {
            // Memo eq. (4): the spin rate about the unit sun heading.
            assert!((reference.norm() - spin).abs() < 1e-15, "t = {}", s.t);
        }
    }
    let last = samples.last().unwrap();
    let axis = Vector3::from(scenario.sHatBdyCmd);
    assert!((last.omega_BN_B.dot(&axis) - spin).abs() < 1e-5, "{:?}", last.omega_BN_B);
    assert!(last.omega_BN_B.cross(&axis).norm() < 1e-5, "{:?}", last.omega_BN_B);
}

/// Verifies: SSP-ACC-6
#[test]
fn torque_free_motion_conserves_angular_momentum_and_energy() {
    let inertia = Matrix3::from_diagonal(&Vector3::new(900.0, 800.0, 600.0));
    // Fast enough to pass through the shadow-set switch many times.
    let mut x = State { sigma: Vector3::new(0.1, 0.2, -0.3), omega: Vector3::new(0.1, -0.2, 0.3) };
    let momentum = |x: &State| sim::dcm_BN(&x.sigma).transpose() * (inertia * x.omega);
    let energy = |x: &State| 0.5 * x.omega.dot(&(inertia * x.omega));
    let (h0, e0) = (momentum(&x), energy(&x));
    let mut switches = 0;
    for _ in 0..30_000 {
        let next = sim::propagate(&x, &Vector3::zeros(), &inertia, 0.01);
        if (next.sigma - x.sigma).norm() > 0.5 {
            switches += 1;
        }
        x = next;
        assert!(x.sigma.norm() <= 1.0);
    }
    assert!(switches > 10, "{switches} shadow-set switches");
    assert!((momentum(&x) - h0).norm() < 1e-10 * h0.norm(), "{:?} vs {:?}", momentum(&x), h0);
    assert!((energy(&x) - e0).abs() < 1e-10 * e0, "{} vs {e0}", energy(&x));
}

/// Verifies: SSP-ACC-6
#[test]
fn a_constant_torque_slew_about_a_principal_axis_matches_the_closed_form() {
    // From rest, u about b2: ω = u t / I2 and θ = u t² / (2 I2), so σ = tan(θ/4) b2.
    let inertia = Matrix3::from_diagonal(&Vector3::new(900.0, 800.0, 600.0));
    let torque = Vector3::new(0.0, 0.2, 0.0);
    let mut x = State { sigma: Vector3::zeros(), omega: Vector3::zeros() };
    let dt = 0.1;
    for _ in 0..1000 {
        x = sim::propagate(&x, &torque, &inertia, dt);
    }
    let t = 1000.0 * dt;
    let theta = 0.2 * t * t / (2.0 * 800.0);
    assert!((x.omega - Vector3::new(0.0, 0.2 * t / 800.0, 0.0)).norm() < 1e-15);
    assert!((x.sigma - Vector3::new(0.0, (theta / 4.0).tan(), 0.0)).norm() < 1e-12, "{:?}", x.sigma);
}

/// Verifies: SSP-BLD-4
#[test]
fn the_figure_is_a_png_with_the_eclipse_shaded() {
    let scenario = Scenario::default();
    let samples = run(&scenario);
    let (canvas, layout) = figure::render(&scenario, &samples);
    let bytes = canvas.png().unwrap();
    assert!(bytes.len() < 200_000, "{} bytes", bytes.len());

    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes)).read_info().unwrap();
    let mut rgb = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut rgb).unwrap();
    assert_eq!((info.width as usize, info.height as usize), figure::Layout::SIZE);
    assert_eq!(info.color_type, png::ColorType::Rgb);
    let pixel = |x: f64, y: f64| {
        let i = (y as usize * info.width as usize + x as usize) * 3;
        [rgb[i], rgb[i + 1], rgb[i + 2]]
    };
    // Share of a panel's pixel column in the eclipse colour.
    let shaded = |t: f64, (y0, y1): (f64, f64)| {
        let x = layout.x(t);
        let rows = (y0 as usize + 3)..(y1 as usize - 3);
        let n = rows.len() as f64;
        rows.filter(|&y| pixel(x, y as f64) == figure::ECLIPSE).count() as f64 / n
    };
    let mid = (scenario.eclipse_start + scenario.eclipse_end) / 2.0;
    for panel in layout.panels() {
        assert!(shaded(mid, panel) > 0.8, "eclipse column {}", shaded(mid, panel));
        // Just outside the band (8 px), clear of the legends.
        assert_eq!(shaded(scenario.eclipse_start - 20.0, panel), 0.0);
        assert_eq!(shaded(scenario.eclipse_end + 20.0, panel), 0.0);
    }
}

/// The summary's two convergence times, before and after the eclipse, within the bound.
fn assert_converges_twice(summary: &sim::Summary) {
    assert!(summary.first_convergence.is_some_and(|t| t <= CONVERGENCE_BOUND), "{summary:?}");
    assert!(summary.reconvergence.is_some_and(|t| t <= CONVERGENCE_BOUND), "{summary:?}");
}
