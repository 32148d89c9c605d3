//! The `shellgrid` command line: parse, call the library, write files. One module per subcommand.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod common;
// [subcommand modules]
mod grid;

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
    // [subcommands]
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result: common::CliResult = match cli.command {
        Command::Grid(args) => grid::run(args),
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
