//! Grid writers: Wavefront OBJ (faces, optionally members as `l` lines) and JSON.

use super::Grid;
use crate::error::{Error, Result};
use std::fmt::Write as _;
use std::path::Path;

/// The grid as OBJ text: `v` lines, `f` lines (1-based), and with `members` one `l` line per member.
pub fn obj_string(grid: &Grid, members: bool) -> String {
    let mut s = String::with_capacity(grid.n_nodes() * 40 + grid.triangles.len() * 20);
    let _ = writeln!(
        s,
        "# shellgrid grid: {} nodes, {} triangles, {} members",
        grid.n_nodes(),
        grid.triangles.len(),
        grid.members.len()
    );
    let p = &grid.params;
    let _ = writeln!(
        s,
        "# l = {} angle = {} deg dx = {} dy = {} model_unit_m = {}",
        p.length, p.angle_deg, p.dx, p.dy, grid.model_unit_m
    );
    for v in &grid.positions {
        let _ = writeln!(s, "v {} {} {}", v.x, v.y, v.z);
    }
    for t in &grid.triangles {
        let _ = writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    if members {
        for m in &grid.members {
            let _ = writeln!(s, "l {} {}", m[0] + 1, m[1] + 1);
        }
    }
    s
}

/// Writes [`obj_string`] to `path`.
///
/// # Errors
/// [`Error::Io`] when the file cannot be written.
pub fn write_obj(grid: &Grid, path: &Path, members: bool) -> Result<()> {
    write_text(path, &obj_string(grid, members))
}

/// The grid as JSON: positions, triangles, members, boundary, flags, valences, parameters.
pub fn json_string(grid: &Grid) -> String {
    serde_json::to_string(grid).expect("a grid serialises")
}

/// Writes `text` to `path`.
///
/// # Errors
/// [`Error::Io`] with the operating system's message.
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| Error::Io { path: path.display().to_string(), reason: e.to_string() })
}
