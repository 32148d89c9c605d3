//! `pareto.svg`: a scatter of the first two objectives: every valid evaluation of the history in grey, the
//! front in blue joined in first-objective order, the picks circled and labelled (A1, A2, ...). The axes
//! reach at most two front widths beyond the front, so outliers (a bad design's huge strain energy) cannot
//! squash it; evaluations beyond are drawn on the plot's edge. With more than two objectives the picture is
//! the projection on the first two.

use crate::optimize::picks::Pick;
use crate::optimize::problem::EvalStatus;
use crate::optimize::report::RunResult;
use std::fmt::Write;

const WIDTH: f64 = 720.0;
const HEIGHT: f64 = 540.0;
const LEFT: f64 = 80.0;
const RIGHT: f64 = 24.0;
const TOP: f64 = 36.0;
const BOTTOM: f64 = 60.0;
/// How many front widths the axes may extend beyond the front.
const FOCUS: f64 = 2.0;

/// About five (4 to 12) "nice" tick values (1, 2 or 5 times a power of ten) covering `[lo, hi]`.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let raw = (hi - lo) / 5.0;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step =
        [1.0, 2.0, 5.0, 10.0].into_iter().map(|f| f * magnitude).find(|s| raw <= 1.2 * s).unwrap_or(10.0 * magnitude);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick label: up to 4 decimals, trailing zeros trimmed; exponent form outside [1e-3, 1e6).
fn tick_label(v: f64) -> String {
    if v == 0.0 || (1e-3..1e6).contains(&v.abs()) {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.2e}")
    }
}

/// The SVG document of a run's history, front and picks (picks index the front).
pub fn pareto_svg(result: &RunResult, picks: &[Pick]) -> String {
    let records = &result.history.records;
    let point = |i: usize| {
        let f = &records[i].evaluation.objectives;
        (f.first().copied().unwrap_or(f64::NAN), f.get(1).copied().unwrap_or(0.0))
    };
    let valid: Vec<usize> = (0..records.len())
        .filter(|&i| records[i].evaluation.status == EvalStatus::Ok)
        .filter(|&i| point(i).0.is_finite() && point(i).1.is_finite())
        .collect();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &i in &valid {
        let (x, y) = point(i);
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    if valid.is_empty() {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    // Keep the front readable: the axes extend at most FOCUS front-widths beyond the front; evaluations
    // further out are drawn clamped to the plot's edge (and counted in the caption).
    let front_points: Vec<(f64, f64)> =
        result.front.iter().map(|&i| point(i)).filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
    if !front_points.is_empty() {
        let (mut fx0, mut fx1, mut fy0, mut fy1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for &(x, y) in &front_points {
            (fx0, fx1, fy0, fy1) = (fx0.min(x), fx1.max(x), fy0.min(y), fy1.max(y));
        }
        let focus = |lo: f64, hi: f64, flo: f64, fhi: f64| {
            let span = (fhi - flo).max(1e-9 * fhi.abs().max(1.0));
            (lo.max(flo - FOCUS * span), hi.min(fhi + FOCUS * span))
        };
        ((x0, x1), (y0, y1)) = (focus(x0, x1, fx0, fx1), focus(y0, y1, fy0, fy1));
    }
    let clamped = valid
        .iter()
        .filter(|&&i| {
            let (x, y) = point(i);
            x < x0 || x > x1 || y < y0 || y > y1
        })
        .count();
    let pad = |lo: f64, hi: f64| {
        let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
        (lo - 0.04 * span, hi + 0.04 * span)
    };
    let ((x0, x1), (y0, y1)) = (pad(x0, x1), pad(y0, y1));
    let (pw, ph) = (WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM);
    let sx = |x: f64| LEFT + (x - x0) / (x1 - x0) * pw;
    let sy = |y: f64| TOP + (1.0 - (y - y0) / (y1 - y0)) * ph;
    let names = &result.history.objective_names;
    let name = |k: usize| crate::svg::escape(names.get(k).map_or("", String::as_str));

    let mut s = String::new();
    s.push_str(&crate::svg::open(WIDTH, HEIGHT));
    let _ = writeln!(s, r##"<rect x="{LEFT}" y="{TOP}" width="{pw}" height="{ph}" fill="none" stroke="#444"/>"##);
    for t in ticks(x0, x1) {
        let x = sx(t);
        let _ = writeln!(
            s,
            r##"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{:.1}" stroke="#444"/><text x="{x:.1}" y="{:.1}" text-anchor="middle">{}</text>"##,
            TOP + ph,
            TOP + ph + 5.0,
            TOP + ph + 19.0,
            tick_label(t)
        );
    }
    for t in ticks(y0, y1) {
        let y = sy(t);
        let _ = writeln!(
            s,
            r##"<line x1="{:.1}" y1="{y:.1}" x2="{LEFT}" y2="{y:.1}" stroke="#444"/><text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"##,
            LEFT - 5.0,
            LEFT - 8.0,
            y + 4.0,
            tick_label(t)
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
        LEFT + pw / 2.0,
        HEIGHT - 14.0,
        name(0)
    );
    let _ = writeln!(
        s,
        r#"<text transform="translate(18 {:.1}) rotate(-90)" text-anchor="middle">{}</text>"#,
        TOP + ph / 2.0,
        name(1)
    );
    let _ = writeln!(
        s,
        r#"<text x="{LEFT}" y="22" font-size="13">{} evaluations (grey{}), front of {} (blue), picks A1..A{}</text>"#,
        valid.len(),
        if clamped > 0 { format!("; {clamped} off-scale, on the edge") } else { String::new() },
        result.front.len(),
        picks.len()
    );
    let _ = writeln!(s, r##"<g fill="#bbb">"##);
    for &i in &valid {
        let (x, y) = point(i);
        let _ = writeln!(s, r#"<circle cx="{:.1}" cy="{:.1}" r="1.8"/>"#, sx(x.clamp(x0, x1)), sy(y.clamp(y0, y1)));
    }
    let _ = writeln!(s, "</g>");
    let mut front: Vec<(f64, f64)> =
        result.front.iter().map(|&i| point(i)).filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
    front.sort_by(|a, b| a.0.total_cmp(&b.0));
    let path: Vec<String> = front.iter().map(|&(x, y)| format!("{:.1},{:.1}", sx(x), sy(y))).collect();
    let _ = writeln!(
        s,
        r##"<polyline points="{}" fill="none" stroke="#1f6fd0" stroke-width="1" opacity="0.6"/>"##,
        path.join(" ")
    );
    let _ = writeln!(s, r##"<g fill="#1f6fd0">"##);
    for &(x, y) in &front {
        let _ = writeln!(s, r#"<circle cx="{:.1}" cy="{:.1}" r="3"/>"#, sx(x), sy(y));
    }
    let _ = writeln!(s, "</g>");
    for p in picks {
        let Some(&row) = result.front.get(p.index) else { continue };
        let (x, y) = point(row);
        if !(x.is_finite() && y.is_finite()) {
            continue;
        }
        let _ = writeln!(
            s,
            r##"<circle cx="{:.1}" cy="{:.1}" r="6" fill="none" stroke="#d0301f" stroke-width="2"/><text x="{:.1}" y="{:.1}" fill="#d0301f" font-weight="bold">{}</text>"##,
            sx(x),
            sy(y),
            sx(x) + 8.0,
            sy(y) - 8.0,
            crate::svg::escape(&p.label)
        );
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice_and_inside() {
        assert_eq!(ticks(0.0, 1.0), vec![0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0]);
        let t = ticks(-0.77, 6.2);
        assert!(t.iter().all(|&v| (-0.77..=6.2).contains(&v)));
        assert!(t.len() >= 3 && t.len() <= 11);
        assert_eq!(tick_label(0.5), "0.5");
        assert_eq!(tick_label(2.0), "2");
        assert_eq!(tick_label(12345678.0), "1.23e7");
    }
}
