//! `shellgrid demo [-o DIR] [--json]`: the default case study, end to end, as a sequence of steps.
//!
//! Each step reads what earlier steps left in [`Demo`], writes its files into the output directory
//! and returns a one-line summary. Later pipeline stages add their step to [`STEPS`] (and the fields
//! they need to [`Demo`]).

use crate::common::{self, CliResult};
use crate::{surface, validate};
use serde::Serialize;
use shellgrid::surfaces::{self, BuiltinSurface};
use shellgrid::Error;
use std::path::PathBuf;
use std::time::Instant;

/// Run the default case study (the `case-study` roof) and write its files into a directory.
#[derive(clap::Args)]
pub struct Args {
    /// Output directory (created if missing).
    #[arg(short, long, default_value = "out/demo")]
    pub output: PathBuf,
    /// Print the summary as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// What the steps share: the input roof, the output directory, results of earlier steps.
pub struct Demo {
    /// Output directory.
    dir: PathBuf,
    /// The case-study roof (M1).
    roof: &'static BuiltinSurface,
    /// Files written so far, in order.
    files: Vec<PathBuf>,
}

/// A step: does its work, records its files, returns a one-line summary.
type Step = fn(&mut Demo) -> Result<String, Error>;

/// The demo's steps in pipeline order.
const STEPS: &[(&str, Step)] = &[("roof", step_roof), ("validate", step_validate)];

/// Writes the case-study input mesh as `roof.obj`.
fn step_roof(demo: &mut Demo) -> Result<String, Error> {
    let path = demo.dir.join("roof.obj");
    surface::write_surface(demo.roof, &path)?;
    demo.files.push(path);
    let m = &demo.roof.mesh;
    Ok(format!(
        "`{}` roof: {} vertices, {} faces, model unit {}, {} supports",
        demo.roof.name,
        m.n_vertices(),
        m.n_faces(),
        common::unit_name(demo.roof.model_unit_m),
        demo.roof.supports.len()
    ))
}

/// Validates the roof and writes `roof-validation.json` (the `validate --json` report).
fn step_validate(demo: &mut Demo) -> Result<String, Error> {
    let (report, error) = validate::check(format!("built-in:{}", demo.roof.name), demo.roof.mesh.clone(), None, false);
    let path = demo.dir.join("roof-validation.json");
    common::write_json(&path, &report)?;
    demo.files.push(path);
    if let Some(e) = error {
        return Err(e);
    }
    let info = report.info.ok_or_else(|| Error::invalid("roof", "validation gave no summary"))?;
    Ok(format!(
        "valid roof: {} boundary loop(s), Euler characteristic {}, genus {}, edges {:.0}..{:.0} (mean {:.0})",
        info.boundary_loops,
        info.euler_characteristic,
        info.genus,
        info.edge_length_min,
        info.edge_length_max,
        info.edge_length_mean
    ))
}

/// One step's outcome, for the summary.
#[derive(Serialize)]
struct StepReport {
    step: &'static str,
    summary: String,
    milliseconds: f64,
}

/// The `--json` summary.
#[derive(Serialize)]
struct Summary {
    output: String,
    steps: Vec<StepReport>,
    files: Vec<String>,
}

/// Runs `shellgrid demo`.
pub fn run(args: Args) -> CliResult {
    common::create_dir(&args.output)?;
    let mut demo = Demo { dir: args.output.clone(), roof: surfaces::builtin_cached("case-study")?, files: vec![] };
    let mut steps = Vec::new();
    for (i, (name, step)) in STEPS.iter().enumerate() {
        let start = Instant::now();
        let summary = step(&mut demo)?;
        let ms = start.elapsed().as_secs_f64() * 1e3;
        if !args.json {
            println!("[{}/{}] {name:<10} {summary} ({ms:.1} ms)", i + 1, STEPS.len());
        }
        steps.push(StepReport { step: name, summary, milliseconds: ms });
    }
    let files: Vec<String> = demo.files.iter().map(|p| p.display().to_string()).collect();
    if args.json {
        print!("{}", common::to_json(&Summary { output: args.output.display().to_string(), steps, files })?);
    } else {
        println!("wrote {} files to {}:", files.len(), args.output.display());
        for f in &files {
            println!("  {f}");
        }
    }
    Ok(())
}
