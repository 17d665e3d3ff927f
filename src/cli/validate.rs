//! `flexrotor validate`: regenerates docs/validation.md, the README's generated sections (the
//! validation summary, and the performance table copied from docs/performance.md) and the list
//! of output columns in docs/sweep.md.

use std::path::{Path, PathBuf};

use flexrotor::validation::{self, Settings};

use super::CommandResult;

/// Arguments of `flexrotor validate`.
#[derive(clap::Args)]
pub struct ValidateArgs {
    /// Where to write the document.
    #[arg(long, default_value = "docs/validation.md")]
    out: PathBuf,
    /// The README whose validation summary and performance table are rewritten in place.
    #[arg(long, default_value = "README.md")]
    readme: PathBuf,
    /// The performance document the README's performance table is copied from.
    #[arg(long, default_value = "docs/performance.md")]
    performance: PathBuf,
    /// The sweep document whose list of output columns is rewritten in place.
    #[arg(long, default_value = "docs/sweep.md")]
    sweep_doc: PathBuf,
}

/// Writes the sweep document's output columns, the validation document and the README's
/// generated sections.
pub fn run(args: &ValidateArgs) -> CommandResult {
    let read = |path: &Path| std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()));
    let (readme, performance) = (read(&args.readme)?, read(&args.performance)?);
    write(&args.sweep_doc, &validation::readme::sweep_doc_from(&read(&args.sweep_doc)?)?)?;
    let data = validation::compute(&Settings::full());
    write(&args.out, &validation::document_from(&data)?)?;
    let folder = args.out.parent().unwrap_or(Path::new("."));
    super::paper::draw_stall_map(folder, &data)?;
    super::paper::draw_uh60a_fan(folder)?;
    write(&args.readme, &validation::readme::readme_from(&data, &readme, &performance)?)
}

fn write(path: &Path, text: &str) -> CommandResult {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    eprintln!("wrote {}", path.display());
    Ok(())
}
