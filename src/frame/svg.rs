//! SVG picture of a static result: the undeformed grid in light grey, the deformed shape
//! (displacements exaggerated so the largest is 5 % of the span) in an axonometric view, members
//! coloured by utilisation (green 0, yellow 0.5, red >= 1), supports marked, with a legend.

use super::{CaseResult, PlacedSupport};
use crate::mesh::{Point, TriMesh};
use std::fmt::Write as _;

const WIDTH: f64 = 900.0;
const MARGIN: f64 = 30.0;
const LEGEND: f64 = 80.0;

fn axonometric(p: &Point) -> [f64; 2] {
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    [(p.x - p.y) * c, (p.x + p.y) * s - p.z]
}

/// Green (0) - yellow (0.5) - red (1 and above).
fn utilisation_colour(u: f64) -> String {
    let t = u.clamp(0.0, 1.0);
    let (r, g) = if t < 0.5 { (510.0 * t, 170.0 + 60.0 * t) } else { (255.0, 200.0 * (1.0 - t) * 2.0) };
    format!("#{:02x}{:02x}30", r.round().min(255.0) as u8, g.round().min(255.0) as u8)
}

/// The SVG document. `mesh` is the analysed grid (model units), `model_unit_m` its unit; members
/// are `mesh.edges()` in order, as in the analysis.
pub fn deformed_svg(
    mesh: &TriMesh,
    model_unit_m: f64,
    case: &CaseResult,
    supports: &[PlacedSupport],
    title: &str,
) -> String {
    let members = mesh.edges();
    let span = mesh.bbox().plan_diagonal();
    let max_d = case.max_displacement_m / model_unit_m;
    let scale = if max_d > 0.0 { 0.05 * span / max_d } else { 0.0 };
    let deformed: Vec<Point> = mesh
        .positions
        .iter()
        .zip(&case.displacements)
        .map(|(p, d)| {
            Point::new(
                p.x + scale * d[0] / model_unit_m,
                p.y + scale * d[1] / model_unit_m,
                p.z + scale * d[2] / model_unit_m,
            )
        })
        .collect();
    let before: Vec<[f64; 2]> = mesh.positions.iter().map(axonometric).collect();
    let after: Vec<[f64; 2]> = deformed.iter().map(axonometric).collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in before.iter().chain(&after) {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let px = (WIDTH - 2.0 * MARGIN) / (hi[0] - lo[0]).max(f64::MIN_POSITIVE);
    let height = (hi[1] - lo[1]) * px + 2.0 * MARGIN + LEGEND;
    let xy = |p: [f64; 2]| [MARGIN + (p[0] - lo[0]) * px, MARGIN + (p[1] - lo[1]) * px];
    let mut s = String::new();
    s.push_str(&crate::svg::open(WIDTH, height));
    let line = |s: &mut String, a: [f64; 2], b: [f64; 2], colour: &str, width: f64| {
        let (p, q) = (xy(a), xy(b));
        let _ = writeln!(
            s,
            r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{colour}" stroke-width="{width}"/>"#,
            p[0], p[1], q[0], q[1]
        );
    };
    for &[a, b] in &members {
        line(&mut s, before[a as usize], before[b as usize], "#dddddd", 1.0);
    }
    for (m, &[a, b]) in members.iter().enumerate() {
        let u = case.member_utilisation.get(m).copied().unwrap_or(0.0);
        line(&mut s, after[a as usize], after[b as usize], &utilisation_colour(u), 1.6);
    }
    for sup in supports {
        let p = xy(after[sup.node as usize]);
        let _ = writeln!(s, r#"<path d="M {:.2} {:.2} l -6 10 l 12 0 z" fill="black"/>"#, p[0], p[1]);
    }
    let y0 = height - LEGEND + 15.0;
    let _ = writeln!(s, r#"<text x="{MARGIN}" y="{y0:.0}">{}</text>"#, crate::svg::escape(title));
    let _ = writeln!(
        s,
        r#"<text x="{MARGIN}" y="{:.0}">strain energy {:.4e} J, max displacement {:.2} mm (drawn x{:.0}), max utilisation {:.3}</text>"#,
        y0 + 18.0,
        case.strain_energy_j,
        case.max_displacement_m * 1e3,
        scale,
        case.max_utilisation
    );
    for (i, u) in [0.0, 0.25, 0.5, 0.75, 1.0].iter().enumerate() {
        let x = MARGIN + 60.0 * i as f64;
        let _ = writeln!(
            s,
            r#"<rect x="{x:.0}" y="{:.0}" width="50" height="10" fill="{}"/>"#,
            y0 + 30.0,
            utilisation_colour(*u)
        );
        let _ = writeln!(s, r#"<text x="{x:.0}" y="{:.0}">{u:.2}</text>"#, y0 + 54.0);
    }
    let _ =
        writeln!(s, r#"<text x="{:.0}" y="{:.0}">utilisation; triangles: supports</text>"#, MARGIN + 310.0, y0 + 40.0);
    let _ = writeln!(s, "</svg>");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_run_green_yellow_red() {
        assert_eq!(utilisation_colour(0.0), "#00aa30");
        assert_eq!(utilisation_colour(1.0), "#ff0030");
        assert_eq!(utilisation_colour(7.0), utilisation_colour(1.0));
        assert!(utilisation_colour(0.5).starts_with("#ff"));
    }
}
