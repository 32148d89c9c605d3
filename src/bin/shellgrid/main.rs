//! The `shellgrid` command line: parse, call the library, write files. One module per subcommand.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod common;
mod demo;
mod flatten;
mod remesh;
mod surface;
mod validate;
// [subcommand modules]
mod analyze;
mod evaluate;
mod genes;
mod grid;
mod optimize;

/// Structured triangular gridshells on free-form roofs.
#[derive(Parser)]
#[command(name = "shellgrid", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Structured triangular grid on a roof: lattice, snap, map back, smooth, metrics.
    Grid(grid::Args),
    /// Write a built-in roof to a mesh file, or list them (`--list`).
    Surface(surface::Args),
    /// Check a mesh file as a roof surface: counts, boundary loops, Euler characteristic, or the error.
    Validate(validate::Args),
    /// Run the default case study end to end and write its files (default `out/demo/`).
    Demo(demo::Args),
    /// Remesh a roof isotropically (near-equilateral triangles of a target edge length).
    Remesh(remesh::Args),
    /// Flatten a roof mesh without folds (Squisher replacement); writes the flat mesh.
    Flatten(flatten::Args),
    /// Map points of a flat mesh back onto its 3D surface (SquishBack replacement).
    MapBack(flatten::MapBackArgs),
    // [subcommands]
    /// List a problem's genes, objectives and constraints (JSON), for external optimisers.
    Genes(genes::Args),
    /// Evaluate one gene vector of a problem: objectives, constraints, optionally its grid files.
    Evaluate(evaluate::Args),
    /// Analyse a grid as a rigid-jointed space frame (strain energy, forces, buckling).
    Analyze(analyze::Args),
    /// Multi-objective optimisation (NSGA-II) of a built-in benchmark.
    Optimize(optimize::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    // Start rayon's worker threads now (they are started on first use otherwise, inside the first
    // timed call); an error here only means the pool exists already.
    let _ = rayon::ThreadPoolBuilder::new().build_global();
    let result: common::CliResult = match cli.command {
        Command::Grid(args) => grid::run(args),
        Command::Surface(a) => surface::run(a),
        Command::Validate(a) => validate::run(a),
        Command::Demo(a) => demo::run(a),
        Command::Remesh(a) => remesh::run(a),
        Command::Flatten(a) => flatten::run(a),
        Command::MapBack(a) => flatten::run_map_back(a),
        // [dispatch]
        Command::Genes(a) => genes::run(a),
        Command::Evaluate(a) => evaluate::run(a),
        Command::Analyze(a) => analyze::run(a),
        Command::Optimize(args) => optimize::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
