//! The built FMUs pass `fmpy validate` and fmu-manipulation-toolbox's `fmutool -check`.

mod fmu_common;
mod support;

use std::path::Path;
use std::process::Command;

/// A tool installed beside the test Python (the venv's bin/).
fn tool(name: &str) -> std::path::PathBuf {
    support::python().parent().expect("the venv's bin/").join(name)
}

fn output(cmd: &mut Command) -> (bool, String) {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    (out.status.success(), format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr)))
}

fn fmus() -> [&'static Path; 2] {
    let (fmi2, fmi3) = fmu_common::fmus();
    [fmi2, fmi3]
}

#[test]
fn fmpy_validate_finds_no_problems() {
    for fmu in fmus() {
        let (ok, text) = output(Command::new(tool("fmpy")).arg("validate").arg(fmu));
        assert!(ok && text.contains("No problems found."), "fmpy validate {}:\n{text}", fmu.display());
    }
}

#[test]
fn fmutool_check_passes() {
    for (fmu, version) in fmus().into_iter().zip(["FMI-2.0", "FMI-3.0"]) {
        let (ok, text) = output(Command::new(tool("fmutool")).arg("-input").arg(fmu).arg("-check").current_dir(std::env::temp_dir()));
        assert!(ok, "fmutool -check {} failed:\n{text}", fmu.display());
        assert!(text.contains(&format!("compliant with {version}")), "fmutool -check {}:\n{text}", fmu.display());
        assert!(text.contains("No semantic error"), "fmutool -check {}:\n{text}", fmu.display());
        assert!(!text.contains("ERROR"), "fmutool -check {}:\n{text}", fmu.display());
    }
}
