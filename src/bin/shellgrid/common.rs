//! Helpers shared by the subcommands.

/// What a subcommand returns: library errors print as `error: <message>` and exit with code 2.
pub type CliResult = Result<(), shellgrid::Error>;
