//! One module per subcommand; each has an `Args` struct and a `run` function.

pub mod cases;
pub mod figures;
pub mod modes;
pub mod paper;
pub mod replay;
pub mod section;
pub mod simulate;
pub mod stability;
pub mod sweep;
pub mod trim;
pub mod validate;

/// What a subcommand returns: errors are printed by `main` and end the process with status 2.
pub type CommandResult = Result<(), Box<dyn std::error::Error>>;

/// Writes one JSON document to stdout.
pub fn print_json<T: serde::Serialize>(value: &T) -> CommandResult {
    println!("{}", serde_json::to_string_pretty(value)?);
    Ok(())
}
