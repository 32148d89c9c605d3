//! The `shellgrid` command line: parse, call the library, write files. One module per subcommand.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod common;
mod demo;
mod remesh;
mod surface;
mod validate;
// [subcommand modules]

/// Structured triangular gridshells on free-form roofs.
#[derive(Parser)]
#[command(name = "shellgrid", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Write a built-in roof to a mesh file, or list them (`--list`).
    Surface(surface::Args),
    /// Check a mesh file as a roof surface: counts, boundary loops, Euler characteristic, or the error.
    Validate(validate::Args),
    /// Run the default case study end to end and write its files (default `out/demo/`).
    Demo(demo::Args),
    /// Remesh a roof isotropically (near-equilateral triangles of a target edge length).
    Remesh(remesh::Args),
    // [subcommands]
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result: common::CliResult = match cli.command {
        Command::Surface(a) => surface::run(a),
        Command::Validate(a) => validate::run(a),
        Command::Demo(a) => demo::run(a),
        Command::Remesh(a) => remesh::run(a),
        // [dispatch]
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
