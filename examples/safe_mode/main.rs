//! Safe mode, closed loop: a rigid spacecraft tumbling at the start turns its +b3 axis to the
//! sun under sunsafepoint guidance, searches at a commanded rate through an eclipse, and
//! reacquires the sun afterwards. The module is called through its C ABI
//! (`SunSafePoint_reset`, `SunSafePoint_updateNav`), as flight software calls it.
//!
//! Writes `safe_mode.csv` and `safe_mode.png` and prints a summary; `--help` lists the flags.

mod figure;
mod plot;
mod sim;

use sim::{Sample, Scenario, Summary};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const HELP: &str = "\
Closed-loop safe-mode run of sunsafepoint: a rigid spacecraft (I = diag(900, 800, 600) kg m^2)
points +b3 at the sun, searches through an eclipse, and reacquires the sun.

Usage: cargo run --release -p safe-mode -- [OPTIONS]

Options (default in brackets):
  --duration S        simulated time [s] [2500]
  --step S            integration, guidance and control step [s] [0.1]
  --out-dir DIR       where safe_mode.csv and safe_mode.png go [.]
  --k K               attitude gain K [N m] [3.5]
  --p P               rate gain P [N m s] [30]
  --torque-limit U    limit on each body torque component [N m] [0.2]
  --eclipse-start S   the sun is hidden from this time [s] [1000]
  --eclipse-end S     to this time; equal to the start for no eclipse [s] [1500]
  --search-rate W     omega_RN_B about b1 while the sun is hidden [rad/s] [0.005236 = 0.3 deg/s]
  --spin W            sunAxisSpinRate, spin about the sun heading [rad/s] [0]
  --noise SIGMA       sun sensor white noise per component, at most 0.005 [0.002]
  --seed N            noise seed [1]
  --csv-interval S    time between rows of safe_mode.csv [s] [1]
  -h, --help          print this help
";

/// Options beyond the scenario itself.
struct Options {
    scenario: Scenario,
    out_dir: PathBuf,
    csv_interval: f64,
}

fn main() -> ExitCode {
    let options = match parse(std::env::args().skip(1)) {
        Ok(Some(options)) => options,
        Ok(None) => {
            print!("{HELP}");
            return ExitCode::SUCCESS;
        }
        Err(message) => {
            eprintln!("safe_mode: {message}\n\n{HELP}");
            return ExitCode::from(2);
        }
    };
    let scenario = &options.scenario;
    let samples = match sim::run(scenario) {
        Ok(samples) => samples,
        Err(status) => {
            eprintln!("safe_mode: sunsafepoint returned status {status}");
            return ExitCode::FAILURE;
        }
    };
    if let Err(error) = std::fs::create_dir_all(&options.out_dir) {
        eprintln!("safe_mode: cannot create {}: {error}", options.out_dir.display());
        return ExitCode::FAILURE;
    }
    let csv = options.out_dir.join("safe_mode.csv");
    let png = options.out_dir.join("safe_mode.png");
    if let Err(error) = write_csv(&csv, scenario, &samples, options.csv_interval) {
        eprintln!("safe_mode: cannot write {}: {error}", csv.display());
        return ExitCode::FAILURE;
    }
    let (canvas, _) = figure::render(scenario, &samples);
    let written =
        canvas.png().map_err(|e| e.to_string()).and_then(|b| std::fs::write(&png, b).map_err(|e| e.to_string()));
    if let Err(error) = written {
        eprintln!("safe_mode: cannot write {}: {error}", png.display());
        return ExitCode::FAILURE;
    }
    println!("{}", summary_line(scenario, &sim::summarize(scenario, &samples)));
    println!("wrote {} and {}", csv.display(), png.display());
    ExitCode::SUCCESS
}

fn summary_line(s: &Scenario, summary: &Summary) -> String {
    let deg = |rad: f64| rad.to_degrees();
    let first = match summary.first_convergence {
        Some(t) => format!("sun within 1° after {t:.1} s"),
        None => "sun not within 1° before the eclipse".to_string(),
    };
    let eclipse = if s.eclipse_end > s.eclipse_start && s.eclipse_start < s.duration {
        match summary.reconvergence {
            Some(t) => {
                format!("; eclipse {:.0}-{:.0} s, within 1° again {t:.1} s after it", s.eclipse_start, s.eclipse_end)
            }
            None => format!("; eclipse {:.0}-{:.0} s, not within 1° again by the end", s.eclipse_start, s.eclipse_end),
        }
    } else {
        String::new()
    };
    format!(
        "{first}{eclipse}; final error {:.3}°; peak rate {:.2}°/s",
        deg(summary.final_sun_angle),
        deg(summary.peak_rate)
    )
}

fn write_csv(path: &Path, scenario: &Scenario, samples: &[Sample], interval: f64) -> std::io::Result<()> {
    let every = ((interval / scenario.step).round() as usize).max(1);
    let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
    write!(out, "t_s,mode,sun_angle_deg,sunAngleErr_deg")?;
    for name in ["omega_BN_B", "sigma_BR", "omega_BR_B", "omega_RN_B", "domega_RN_B", "torque_Nm"] {
        write!(out, ",{name}_1,{name}_2,{name}_3")?;
    }
    writeln!(out)?;
    for s in samples.iter().step_by(every) {
        let g = &s.guidance;
        let mode = if s.eclipse { "search" } else { "sun" };
        write!(out, "{:.3},{mode},{:.6e},{:.6e}", s.t, s.sun_angle.to_degrees(), s.sunAngleErr.to_degrees())?;
        let torque: [f64; 3] = s.torque.into();
        let omega: [f64; 3] = s.omega_BN_B.into();
        for v in [omega, g.sigma_BR, g.omega_BR_B, g.omega_RN_B, g.domega_RN_B, torque] {
            write!(out, ",{:.6e},{:.6e},{:.6e}", v[0], v[1], v[2])?;
        }
        writeln!(out)?;
    }
    out.flush()
}

/// The options that take a value, as the help lists them.
const VALUE_OPTIONS: [&str; 13] = [
    "--duration",
    "--step",
    "--out-dir",
    "--k",
    "--p",
    "--torque-limit",
    "--eclipse-start",
    "--eclipse-end",
    "--search-rate",
    "--spin",
    "--noise",
    "--seed",
    "--csv-interval",
];

/// Parses the flags; `Ok(None)` asks for the help text.
fn parse(mut args: impl Iterator<Item = String>) -> Result<Option<Options>, String> {
    let mut s = Scenario::default();
    let mut out_dir = PathBuf::from(".");
    let mut csv_interval = 1.0;
    while let Some(flag) = args.next() {
        if flag == "-h" || flag == "--help" {
            return Ok(None);
        }
        // An unknown option is named as such, before any value is looked for.
        if !VALUE_OPTIONS.contains(&flag.as_str()) {
            return Err(format!("unknown option {flag}"));
        }
        let value = args.next().ok_or_else(|| format!("{flag} needs a value"))?;
        let number = || {
            value.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| format!("{flag}: not a number: {value}"))
        };
        match flag.as_str() {
            "--duration" => s.duration = number()?,
            "--step" => s.step = number()?,
            "--out-dir" => out_dir = PathBuf::from(&value),
            "--k" => s.K = number()?,
            "--p" => s.P = number()?,
            "--torque-limit" => s.torque_limit = number()?,
            "--eclipse-start" => s.eclipse_start = number()?,
            "--eclipse-end" => s.eclipse_end = number()?,
            "--search-rate" => s.omega_RN_B = [number()?, 0.0, 0.0],
            "--spin" => s.sunAxisSpinRate = number()?,
            "--noise" => s.sun_sensor_noise = number()?,
            "--seed" => s.seed = value.parse().map_err(|_| format!("{flag}: not an unsigned integer: {value}"))?,
            "--csv-interval" => csv_interval = number()?,
            _ => return Err(format!("unknown option {flag}")),
        }
    }
    if !(s.duration > 0.0 && s.step > 0.0 && s.duration / s.step <= 1e7) {
        return Err("need --duration > 0, --step > 0 and at most 1e7 steps".into());
    }
    if !(s.K >= 0.0 && s.P >= 0.0 && s.torque_limit > 0.0) {
        return Err("need --k >= 0, --p >= 0 and --torque-limit > 0".into());
    }
    if !(0.0 <= s.eclipse_start && s.eclipse_start <= s.eclipse_end) {
        return Err("need 0 <= --eclipse-start <= --eclipse-end".into());
    }
    // Gaussian samples from 53-bit uniforms stay below 8.6 sigma per component, so up to
    // 0.005 the noise alone cannot reach minUnitMag (0.1) in eclipse.
    if !(0.0..=0.005).contains(&s.sun_sensor_noise) {
        return Err("need 0 <= --noise <= 0.005".into());
    }
    if csv_interval <= 0.0 {
        return Err("need --csv-interval > 0".into());
    }
    Ok(Some(Options { scenario: s, out_dir, csv_interval }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_args(args: &[&str]) -> Result<Option<Options>, String> {
        parse(args.iter().map(|a| a.to_string()))
    }

    /// Unknown options are named as unknown (with or without a value after them), a known
    /// one without its value says so, and every option the help lists is accepted.
    /// Verifies: SSP-BLD-6
    #[test]
    fn unknown_options_are_named_unknown() {
        assert_eq!(parse_args(&["--bogus"]).err().as_deref(), Some("unknown option --bogus"));
        assert_eq!(parse_args(&["--bogus", "1"]).err().as_deref(), Some("unknown option --bogus"));
        assert_eq!(parse_args(&["--duration"]).err().as_deref(), Some("--duration needs a value"));
        assert!(matches!(parse_args(&["--help"]), Ok(None)));
        for option in VALUE_OPTIONS {
            assert!(HELP.contains(&format!("  {option} ")), "{option} is not in the help");
            let value = match option {
                "--seed" => "3",
                "--noise" => "0.001",
                _ => "1",
            };
            let mut args = vec![option, value];
            if option == "--eclipse-end" {
                args.extend(["--eclipse-start", "0"]);
            }
            assert!(matches!(parse_args(&args), Ok(Some(_))), "{option} {value} refused");
        }
    }
}
