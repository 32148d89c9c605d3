//! The `shellgrid` command line: parse, call the library, write files. One module per subcommand.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod common;
mod flatten;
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
    /// Flatten a roof mesh without folds (Squisher replacement); writes the flat mesh.
    Flatten(flatten::Args),
    /// Map points of a flat mesh back onto its 3D surface (SquishBack replacement).
    MapBack(flatten::MapBackArgs),
    // [subcommands]
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result: common::CliResult = match cli.command {
        Command::Flatten(a) => flatten::run(a),
        Command::MapBack(a) => flatten::run_map_back(a),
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
