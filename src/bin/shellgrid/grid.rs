//! `shellgrid grid`: a structured triangular grid on a roof (lattice, snap, map back, smooth,
//! metrics), written as OBJ with optional SVG pictures and a JSON report.

use crate::common::CliResult;
use shellgrid::grid::{svg, write, GridParams};
use shellgrid::mesh::{Point, TriMesh};
use shellgrid::surface::{model_unit_m, Surface, SurfaceOptions};
use shellgrid::{surfaces, Error};
use std::path::{Path, PathBuf};

/// Arguments of `shellgrid grid`.
#[derive(clap::Args)]
pub struct Args {
    /// Input roof mesh (OBJ), normals up; or use --surface.
    #[arg(required_unless_present = "surface")]
    input: Option<PathBuf>,
    /// A built-in roof instead of a file (case-study, dome, saddle, courtyard).
    #[arg(long, conflicts_with = "input")]
    surface: Option<String>,
    /// Member length l of the base lattice, model units (default for --surface: its grid length).
    #[arg(long)]
    length: Option<f64>,
    /// Clockwise lattice rotation alpha, degrees (period 60).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    angle: f64,
    /// Offset of the generation point from the anchor along x, model units.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    dx: f64,
    /// Offset of the generation point from the anchor along y, model units.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    dy: f64,
    /// Lattice cells along the first lattice direction (0 = automatic).
    #[arg(long, default_value_t = 0)]
    nx: u32,
    /// Lattice cell rows (0 = automatic).
    #[arg(long, default_value_t = 0)]
    ny: u32,
    /// Model units of the input file: mm, cm or m (default: mm for files, the roof's own for --surface).
    #[arg(long)]
    units: Option<String>,
    /// Output grid OBJ.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Also write the members as OBJ `l` lines.
    #[arg(long)]
    members: bool,
    /// Plan-view SVG picture.
    #[arg(long)]
    svg: Option<PathBuf>,
    /// Axonometric SVG picture.
    #[arg(long)]
    axo_svg: Option<PathBuf>,
    /// The grid itself (positions, triangles, members, boundary, flags, parameters) as JSON.
    #[arg(long)]
    grid_json: Option<PathBuf>,
    /// Print the full report as JSON instead of the summary table.
    #[arg(long)]
    json: bool,
}

/// Runs the subcommand.
pub fn run(args: Args) -> CliResult {
    let (mesh, unit, default_length, title) = match (&args.surface, &args.input) {
        (Some(name), _) => {
            let s = surfaces::builtin_cached(name)?;
            let unit = match &args.units {
                Some(u) => model_unit_m(u)?,
                None => s.model_unit_m,
            };
            (s.mesh.clone(), unit, Some(s.grid_length), name.clone())
        }
        (None, Some(path)) => {
            let unit = model_unit_m(args.units.as_deref().unwrap_or("mm"))?;
            (read_obj(path)?, unit, None, path.display().to_string())
        }
        (None, None) => return Err(Error::invalid("input", "give an OBJ file or --surface NAME")),
    };
    let length =
        args.length.or(default_length).ok_or_else(|| Error::invalid("--length", "is required for a file input"))?;
    let surface = Surface::plan_projection(mesh, &SurfaceOptions { model_unit_m: unit, ..Default::default() })?;
    let params = GridParams {
        angle_deg: args.angle,
        dx: args.dx,
        dy: args.dy,
        nx: args.nx,
        ny: args.ny,
        ..GridParams::with_length(length)
    };
    let (grid, report) = surface.grid(&params)?;
    if let Some(path) = &args.output {
        write::write_obj(&grid, path, args.members)?;
    }
    if let Some(path) = &args.svg {
        write::write_text(path, &svg::svg_string(&grid, svg::View::Plan, &title))?;
    }
    if let Some(path) = &args.axo_svg {
        write::write_text(path, &svg::svg_string(&grid, svg::View::Axonometric, &title))?;
    }
    if let Some(path) = &args.grid_json {
        write::write_text(path, &write::json_string(&grid))?;
    }
    if args.json {
        let text = serde_json::to_string_pretty(&report).map_err(|e| Error::invalid("report", e.to_string()))?;
        println!("{text}");
    } else {
        print!("{}", shellgrid::metrics::summary_table(&report.metrics, unit));
    }
    Ok(())
}

/// Minimal OBJ reader (vertices and faces; polygons fanned), until `shellgrid::mesh::io` lands.
fn read_obj(path: &Path) -> Result<TriMesh, Error> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::Io { path: path.display().to_string(), reason: e.to_string() })?;
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let parse_err = |reason: &str| Error::Parse { format: "OBJ".into(), line: i + 1, reason: reason.into() };
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                let c: Vec<f64> = it
                    .take(3)
                    .map(|t| t.parse::<f64>().map_err(|_| parse_err("a vertex needs 3 numbers")))
                    .collect::<Result<_, _>>()?;
                if c.len() != 3 {
                    return Err(parse_err("a vertex needs 3 numbers"));
                }
                positions.push(Point::new(c[0], c[1], c[2]));
            }
            Some("f") => {
                let idx: Vec<u32> = it
                    .map(|t| {
                        let first = t.split('/').next().unwrap_or("");
                        let k: i64 = first.parse().map_err(|_| parse_err("a face index must be an integer"))?;
                        let k = if k < 0 { positions.len() as i64 + k } else { k - 1 };
                        u32::try_from(k).map_err(|_| parse_err("face index out of range"))
                    })
                    .collect::<Result<_, _>>()?;
                if idx.len() < 3 {
                    return Err(parse_err("a face needs at least 3 vertices"));
                }
                for j in 1..idx.len() - 1 {
                    triangles.push([idx[0], idx[j], idx[j + 1]]);
                }
            }
            _ => {}
        }
    }
    Ok(TriMesh::new(positions, triangles))
}
