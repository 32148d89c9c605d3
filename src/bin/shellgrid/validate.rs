//! `shellgrid validate FILE [--json] [--orient]`: read a mesh file and check it as a roof surface.

use crate::common::{self, CliResult};
use serde::Serialize;
use shellgrid::mesh::io::{self, ReadReport};
use shellgrid::{Error, MeshInfo, TriMesh};
use std::path::PathBuf;

/// Read a mesh (.obj or .off) and check it as a roof: counts, boundary loops, Euler characteristic,
/// genus, bounding box and edge lengths, or the precise error (exit code 2).
#[derive(clap::Args)]
pub struct Args {
    /// Mesh file (.obj or .off).
    pub file: PathBuf,
    /// Print the report as JSON on stdout (also on failure, with `ok: false`).
    #[arg(long)]
    pub json: bool,
    /// Make the face orientation consistent (normals up) before validating.
    #[arg(long)]
    pub orient: bool,
}

/// The validation report (`--json`, and `roof-validation.json` in the demo).
#[derive(Debug, Serialize)]
pub struct Report {
    /// The file checked (or the built-in roof's name).
    pub source: String,
    /// Whether the mesh is a valid roof.
    pub ok: bool,
    /// What the reader converted or ignored (absent for meshes not read from a file).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub read: Option<ReadReport>,
    /// Faces flipped by `--orient` (absent without it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub faces_flipped: Option<usize>,
    /// The mesh summary when valid.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub info: Option<MeshInfo>,
    /// Reader warnings (fan-triangulated polygons, ignored `l` elements).
    pub warnings: Vec<String>,
    /// The error when invalid.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<ErrorReport>,
}

/// An error as JSON: message and C status name.
#[derive(Debug, Serialize)]
pub struct ErrorReport {
    /// The full message (includes the line number for parse errors).
    pub message: String,
    /// The C status name, e.g. "SG_ERR_PARSE".
    pub status: &'static str,
}

impl Report {
    fn failed(source: String, read: Option<ReadReport>, e: &Error) -> Self {
        Report {
            source,
            ok: false,
            warnings: read.as_ref().map(ReadReport::warnings).unwrap_or_default(),
            read,
            faces_flipped: None,
            info: None,
            error: Some(ErrorReport { message: e.to_string(), status: common::status_name(e) }),
        }
    }
}

/// Validates `mesh` (orienting it first when asked) and builds the report; the error is returned too.
pub fn check(source: String, mut mesh: TriMesh, read: Option<ReadReport>, orient: bool) -> (Report, Option<Error>) {
    let flipped = if orient {
        match mesh.orient() {
            Ok(n) => Some(n),
            Err(e) => return (Report::failed(source, read, &e), Some(e)),
        }
    } else {
        None
    };
    match mesh.validate() {
        Ok(info) => {
            let warnings = read.as_ref().map(ReadReport::warnings).unwrap_or_default();
            (Report { source, ok: true, read, faces_flipped: flipped, info: Some(info), warnings, error: None }, None)
        }
        Err(e) => {
            let mut report = Report::failed(source, read, &e);
            report.faces_flipped = flipped;
            (report, Some(e))
        }
    }
}

/// The human-readable summary of a valid mesh.
pub fn summary_text(info: &MeshInfo) -> String {
    let sizes: Vec<String> = info.boundary_loop_sizes.iter().map(usize::to_string).collect();
    let (lo, hi) = (info.bbox.min, info.bbox.max);
    format!(
        "vertices: {}\nfaces: {}\nedges: {} ({} on the boundary)\nboundary loops: {} (vertices: {})\n\
         Euler characteristic: {}\ngenus: {}\narea: {:.6} model units^2\n\
         bbox: [{:.6}, {:.6}, {:.6}] .. [{:.6}, {:.6}, {:.6}]\nedge length: min {:.6}, mean {:.6}, max {:.6}\n",
        info.vertices,
        info.faces,
        info.edges,
        info.boundary_edges,
        info.boundary_loops,
        sizes.join(", "),
        info.euler_characteristic,
        info.genus,
        info.area,
        lo[0],
        lo[1],
        lo[2],
        hi[0],
        hi[1],
        hi[2],
        info.edge_length_min,
        info.edge_length_mean,
        info.edge_length_max,
    )
}

/// Runs `shellgrid validate`.
pub fn run(args: Args) -> CliResult {
    let source = args.file.display().to_string();
    let (report, error) = match io::read_mesh(&args.file) {
        Ok((mesh, read)) => check(source, mesh, Some(read), args.orient),
        Err(e) => (Report::failed(source, None, &e), Some(e)),
    };
    if args.json {
        print!("{}", common::to_json(&report)?);
    } else {
        println!("file: {}", report.source);
        if let Some(n) = report.faces_flipped {
            println!("orientation: {n} faces flipped");
        }
        if let Some(info) = &report.info {
            print!("{}", summary_text(info));
        }
        for w in &report.warnings {
            println!("warning: {w}");
        }
    }
    error.map_or(Ok(()), Err)
}
