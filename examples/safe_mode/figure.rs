//! The safe-mode figure: sun angle error (log scale) above the body rates, against time,
//! with the eclipse shaded.

use crate::plot::{Align, Canvas, Color};
use crate::sim::{Sample, Scenario, POINTED};

const WIDTH: usize = 1200;
const HEIGHT: usize = 870;
const LEFT: f64 = 120.0;
const RIGHT: f64 = WIDTH as f64 - 36.0;
const TOP_PANEL: (f64, f64) = (100.0, 416.0);
const BOTTOM_PANEL: (f64, f64) = (490.0, 800.0);
/// Legends sit in a row this far above their panel.
const LEGEND_OFFSET: f64 = 16.0;
const TEXT: f64 = 2.0;

const WHITE: Color = [255, 255, 255];
const BLACK: Color = [0, 0, 0];
const GREY: Color = [90, 90, 90];
const GRID: Color = [228, 228, 228];
/// The eclipse band.
pub const ECLIPSE: Color = [255, 226, 178];
const ERROR: Color = [31, 92, 170];
const THRESHOLD: Color = [200, 40, 40];
const RATES: [Color; 3] = [[214, 39, 40], [44, 160, 44], [31, 119, 180]];

/// Where the panels sit in the image, so callers can find what was drawn.
pub struct Layout {
    t_end: f64,
}

impl Layout {
    /// Image size in pixels.
    pub const SIZE: (usize, usize) = (WIDTH, HEIGHT);

    /// The pixel column of time `t`.
    pub fn x(&self, t: f64) -> f64 {
        LEFT + (RIGHT - LEFT) * t / self.t_end
    }

    /// The top and bottom pixel rows of the two panels (sun angle, rates).
    pub fn panels(&self) -> [(f64, f64); 2] {
        [TOP_PANEL, BOTTOM_PANEL]
    }
}

/// Draws the figure for a run of `scenario`.
pub fn render(scenario: &Scenario, samples: &[Sample]) -> (Canvas, Layout) {
    let layout = Layout { t_end: samples.last().map_or(1.0, |s| s.t.max(1e-9)) };
    let mut c = Canvas::new(Layout::SIZE.0, Layout::SIZE.1, WHITE);
    c.text(
        WIDTH as f64 / 2.0,
        14.0,
        "Safe mode: sun acquisition, eclipse search, reacquisition",
        3.0,
        Align::Center,
        BLACK,
    );
    let mut subtitle = format!(
        "I = diag({}, {}, {}) kg m^2   K = {}   P = {}   |u_i| <= {} N m",
        scenario.inertia[0], scenario.inertia[1], scenario.inertia[2], scenario.K, scenario.P, scenario.torque_limit
    );
    if scenario.sunAxisSpinRate != 0.0 {
        subtitle += &format!("   spin {:.2}°/s", scenario.sunAxisSpinRate.to_degrees());
    }
    c.text(WIDTH as f64 / 2.0, 46.0, &subtitle, TEXT, Align::Center, GREY);

    let has_eclipse = scenario.eclipse_end > scenario.eclipse_start && scenario.eclipse_start < layout.t_end;
    let band = (layout.x(scenario.eclipse_start.min(layout.t_end)), layout.x(scenario.eclipse_end.min(layout.t_end)));
    for (y0, y1) in layout.panels() {
        if has_eclipse {
            c.fill_rect(band.0, y0, band.1, y1, ECLIPSE);
        }
        time_axis(&mut c, &layout, y0, y1);
    }

    // Top: sun angle error [deg], log scale from the decade of the smallest error
    // (0.001 to 0.1) up to 200°.
    let (y0, y1) = TOP_PANEL;
    let smallest = samples.iter().map(|s| s.sun_angle.to_degrees()).filter(|&e| e > 0.0).fold(1.0, f64::min);
    let low = 10f64.powf(smallest.log10().floor()).clamp(1e-3, 0.1);
    let (lo, hi) = (low.log10(), 200f64.log10());
    let y_err = |deg: f64| y1 - (y1 - y0) * ((deg.max(low).log10() - lo) / (hi - lo));
    let mut decade = lo.round() as i32;
    while f64::from(decade) <= hi {
        let v = 10f64.powi(decade);
        let y = y_err(v);
        c.line(LEFT, y, RIGHT, y, 1.0, GRID);
        c.line(LEFT - 8.0, y, LEFT, y, 1.5, BLACK);
        c.text(LEFT - 12.0, y - 7.0, &format_decade(decade), TEXT, Align::Right, BLACK);
        for m in 2..10 {
            let ym = y_err(v * f64::from(m));
            if ym >= y0 {
                c.line(LEFT - 4.0, ym, LEFT, ym, 1.0, BLACK);
            }
        }
        decade += 1;
    }
    let threshold = y_err(POINTED.to_degrees());
    c.dashed_hline(LEFT, RIGHT, threshold, 8.0, 1.5, THRESHOLD);
    let error: Vec<(f64, f64)> = samples.iter().map(|s| (layout.x(s.t), y_err(s.sun_angle.to_degrees()))).collect();
    c.polyline(&error, 2.0, ERROR);
    c.stroke_rect(LEFT, y0, RIGHT, y1, 1.5, BLACK);
    c.text_up(16.0, (y0 + y1) / 2.0, "sun angle error [°]", TEXT, BLACK);
    let mut entries = vec![(Key::Line(ERROR), "angle between b3 and the sun"), (Key::Dash(THRESHOLD), "1°")];
    if has_eclipse {
        entries.push((Key::Band(ECLIPSE), "eclipse: no sun heading"));
    }
    legend(&mut c, y0 - LEGEND_OFFSET, &entries);

    // Bottom: body rates [deg/s], with the commanded search rate during the eclipse.
    let (y0, y1) = BOTTOM_PANEL;
    let search: Vec<f64> = scenario.omega_RN_B.iter().map(|w| w.to_degrees()).collect();
    let rates = samples.iter().flat_map(|s| s.omega_BN_B.iter().map(|w| w.to_degrees()));
    let (mut r_lo, mut r_hi) =
        rates.chain(search.iter().copied()).fold((0.0f64, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
    let pad = 0.08 * (r_hi - r_lo).max(1e-6);
    (r_lo, r_hi) = (r_lo - pad, r_hi + pad);
    let y_rate = |v: f64| y1 - (y1 - y0) * (v - r_lo) / (r_hi - r_lo);
    let step = nice_step(r_hi - r_lo, 6.0);
    let mut k = (r_lo / step).ceil() as i64;
    while k as f64 * step <= r_hi {
        let v = k as f64 * step;
        let y = y_rate(v);
        c.line(LEFT, y, RIGHT, y, if k == 0 { 1.5 } else { 1.0 }, if k == 0 { GREY } else { GRID });
        c.line(LEFT - 8.0, y, LEFT, y, 1.5, BLACK);
        c.text(LEFT - 12.0, y - 7.0, &format_tick(v, step), TEXT, Align::Right, BLACK);
        k += 1;
    }
    if has_eclipse {
        for &w in &search {
            if w != 0.0 {
                let y = y_rate(w);
                let mut x = band.0;
                while x < band.1 {
                    c.line(x, y, (x + 6.0).min(band.1), y, 1.5, GREY);
                    x += 12.0;
                }
            }
        }
    }
    for (axis, &color) in RATES.iter().enumerate() {
        let line: Vec<(f64, f64)> =
            samples.iter().map(|s| (layout.x(s.t), y_rate(s.omega_BN_B[axis].to_degrees()))).collect();
        c.polyline(&line, 2.0, color);
    }
    c.stroke_rect(LEFT, y0, RIGHT, y1, 1.5, BLACK);
    c.text_up(16.0, (y0 + y1) / 2.0, "body rate ω_B/N [°/s]", TEXT, BLACK);
    let search_label = format!("search rate, {:.2}°/s", search.iter().map(|w| w * w).sum::<f64>().sqrt());
    let mut entries = vec![(Key::Line(RATES[0]), "ω1"), (Key::Line(RATES[1]), "ω2"), (Key::Line(RATES[2]), "ω3")];
    if has_eclipse && search.iter().any(|&w| w != 0.0) {
        entries.push((Key::Dash(GREY), &search_label));
    }
    legend(&mut c, y0 - LEGEND_OFFSET, &entries);
    if has_eclipse && band.1 - band.0 > Canvas::text_width("eclipse", TEXT) {
        c.text((band.0 + band.1) / 2.0, y0 + 10.0, "eclipse", TEXT, Align::Center, GREY);
    }

    c.text((LEFT + RIGHT) / 2.0, BOTTOM_PANEL.1 + 40.0, "time [s]", TEXT, Align::Center, BLACK);
    (c, layout)
}

/// Time ticks, grid and labels under a panel spanning rows y0..y1.
fn time_axis(c: &mut Canvas, layout: &Layout, y0: f64, y1: f64) {
    let step = nice_step(layout.t_end, 10.0);
    let mut k = 0;
    while k as f64 * step <= layout.t_end * (1.0 + 1e-9) {
        let t = k as f64 * step;
        let x = layout.x(t);
        c.line(x, y0, x, y1, 1.0, GRID);
        c.line(x, y1, x, y1 + 8.0, 1.5, BLACK);
        c.text(x, y1 + 12.0, &format_tick(t, step), TEXT, Align::Center, BLACK);
        k += 1;
    }
}

/// A legend key: a line, a dashed line or a filled band.
enum Key {
    Line(Color),
    Dash(Color),
    Band(Color),
}

/// A legend in one row, from the panel's left edge, centred on height `y`: above the
/// panel, where no curve can hide it.
fn legend(c: &mut Canvas, y: f64, entries: &[(Key, &str)]) {
    let key = 36.0;
    let mut x = LEFT;
    for (k, label) in entries {
        match *k {
            Key::Line(color) => c.line(x, y, x + key, y, 2.5, color),
            Key::Dash(color) => c.dashed_hline(x, x + key, y, 7.0, 1.5, color),
            Key::Band(color) => c.fill_rect(x, y - 7.0, x + key, y + 7.0, color),
        }
        c.text(x + key + 8.0, y - 7.0, label, TEXT, Align::Left, BLACK);
        x += key + 8.0 + Canvas::text_width(label, TEXT) + 32.0;
    }
}

/// The tick spacing 1, 2 or 5 times a power of ten that splits `range` into about `count`.
fn nice_step(range: f64, count: f64) -> f64 {
    let raw = range / count;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].into_iter().find(|m| m * magnitude >= raw).unwrap_or(10.0);
    step * magnitude
}

/// A tick value with as many decimals as the spacing needs.
fn format_tick(v: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let v = if v.abs() < step * 1e-6 { 0.0 } else { v };
    format!("{v:.decimals$}")
}

/// 10^k as a plain decimal: 0.001, 0.01, ..., 1, 10, 100.
fn format_decade(k: i32) -> String {
    let decimals = (-k).max(0) as usize;
    format!("{:.decimals$}", 10f64.powi(k))
}
