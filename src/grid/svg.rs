//! SVG pictures of a grid: plan view and axonometric view, members coloured by their length
//! deviation from the mean, irregular interior nodes and corners marked, with a legend.

use super::{Grid, NODE_CORNER, NODE_INTERIOR};
use crate::mesh::Point;
use std::fmt::Write as _;

/// Which projection to draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// Looking down the z axis.
    Plan,
    /// Isometric-style axonometric: x and y at 30 degrees below the horizontal, z up.
    Axonometric,
}

/// Drawing width in pixels (height follows the aspect ratio, plus the legend band).
const WIDTH: f64 = 900.0;
const MARGIN: f64 = 30.0;
const LEGEND: f64 = 70.0;

fn project(p: &Point, view: View) -> [f64; 2] {
    match view {
        View::Plan => [p.x, -p.y],
        View::Axonometric => {
            let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
            [(p.x - p.y) * c, (p.x + p.y) * s - p.z]
        }
    }
}

/// Colour of a relative deviation `d` in [-1, 1]: blue (short) - grey - red (long).
fn colour(d: f64) -> String {
    let d = d.clamp(-1.0, 1.0);
    let grey = [150.0, 150.0, 150.0];
    let end = if d < 0.0 { [30.0, 80.0, 220.0] } else { [220.0, 40.0, 30.0] };
    let t = d.abs();
    let c: Vec<u8> = (0..3).map(|k| (grey[k] + t * (end[k] - grey[k])).round() as u8).collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// The SVG document of `grid` in `view`, with `title` in the legend.
pub fn svg_string(grid: &Grid, view: View, title: &str) -> String {
    let pts: Vec<[f64; 2]> = grid.positions.iter().map(|p| project(p, view)).collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &pts {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(f64::MIN_POSITIVE);
    let scale = (WIDTH - 2.0 * MARGIN) / (hi[0] - lo[0]).max(span * 0.2);
    let height = (hi[1] - lo[1]) * scale + 2.0 * MARGIN + LEGEND;
    let xy = |p: [f64; 2]| [MARGIN + (p[0] - lo[0]) * scale, MARGIN + (p[1] - lo[1]) * scale];
    let lengths: Vec<f64> = (0..grid.members.len()).map(|m| grid.member_length(m)).collect();
    let mean = lengths.iter().sum::<f64>() / lengths.len().max(1) as f64;
    let dev_max = lengths.iter().map(|l| ((l - mean) / mean).abs()).fold(0.0f64, f64::max).max(1e-9);
    let mut s = String::new();
    s.push_str(&crate::svg::open(WIDTH, height));
    let _ = writeln!(s, r#"<g stroke-width="1.4" stroke-linecap="round">"#);
    for (m, &[a, b]) in grid.members.iter().enumerate() {
        let (p, q) = (xy(pts[a as usize]), xy(pts[b as usize]));
        let d = (lengths[m] - mean) / mean / dev_max;
        let _ = writeln!(
            s,
            r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{}"/>"#,
            p[0],
            p[1],
            q[0],
            q[1],
            colour(d)
        );
    }
    let _ = writeln!(s, "</g>");
    for (v, &pt) in pts.iter().enumerate() {
        let p = xy(pt);
        if grid.node_flags[v] == NODE_INTERIOR && grid.valence[v] != 6 {
            let _ = writeln!(
                s,
                r#"<circle cx="{:.2}" cy="{:.2}" r="5" fill="none" stroke="magenta" stroke-width="2"/>"#,
                p[0], p[1]
            );
        } else if grid.node_flags[v] == NODE_CORNER {
            let _ =
                writeln!(s, r#"<rect x="{:.2}" y="{:.2}" width="7" height="7" fill="black"/>"#, p[0] - 3.5, p[1] - 3.5);
        }
    }
    let y0 = height - LEGEND + 15.0;
    let view_name = match view {
        View::Plan => "plan",
        View::Axonometric => "axonometric",
    };
    let _ = writeln!(
        s,
        r#"<text x="{MARGIN}" y="{y0:.1}">{} ({view_name}): {} nodes, {} members, mean length {:.4}</text>"#,
        crate::svg::escape(title),
        grid.n_nodes(),
        grid.members.len(),
        mean
    );
    let bar_w = 240.0;
    for i in 0..24 {
        let d = -1.0 + 2.0 * (i as f64 + 0.5) / 24.0;
        let _ = writeln!(
            s,
            r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="12" fill="{}"/>"#,
            MARGIN + i as f64 * bar_w / 24.0,
            y0 + 10.0,
            bar_w / 24.0 + 0.5,
            colour(d)
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{MARGIN}" y="{:.1}">-{:.1}%</text><text x="{:.1}" y="{:.1}" text-anchor="middle">mean</text><text x="{:.1}" y="{:.1}" text-anchor="end">+{:.1}%</text>"#,
        y0 + 38.0,
        dev_max * 100.0,
        MARGIN + bar_w / 2.0,
        y0 + 38.0,
        MARGIN + bar_w,
        y0 + 38.0,
        dev_max * 100.0
    );
    let lx = MARGIN + bar_w + 40.0;
    let _ = writeln!(s, r#"<text x="{lx:.1}" y="{:.1}">member length deviation from the mean</text>"#, y0 + 21.0);
    let _ = writeln!(
        s,
        r#"<circle cx="{:.1}" cy="{:.1}" r="5" fill="none" stroke="magenta" stroke-width="2"/><text x="{:.1}" y="{:.1}">irregular interior node</text>"#,
        lx + 5.0,
        y0 + 34.0,
        lx + 15.0,
        y0 + 38.0
    );
    let _ = writeln!(
        s,
        r#"<rect x="{:.1}" y="{:.1}" width="7" height="7" fill="black"/><text x="{:.1}" y="{:.1}">outline corner node</text>"#,
        lx + 160.0,
        y0 + 30.5,
        lx + 172.0,
        y0 + 38.0
    );
    let _ = writeln!(s, "</svg>");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_run_blue_grey_red() {
        assert_eq!(colour(0.0), "#969696");
        assert_eq!(colour(-1.0), "#1e50dc");
        assert_eq!(colour(2.0), "#dc281e");
    }
}
