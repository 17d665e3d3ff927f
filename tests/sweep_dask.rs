//! The Dask driver (scripts/dask_sweep.py) on a `LocalCluster` of two worker processes on
//! loopback gives, row by row, the rows of the local rayon sweep, and resumes like it.

mod support;

use std::process::Command;

use flexrotor::sweep::{Row, Table};

fn rows(path: &std::path::Path) -> Vec<Row> {
    let mut rows = Table::read(path, None).unwrap().rows;
    rows.sort_by_key(|r| r.point());
    rows
}

#[test]
fn the_dask_driver_and_the_local_sweep_write_the_same_rows() {
    let root = env!("CARGO_MANIFEST_DIR");
    let (binary, sweep) = (env!("CARGO_BIN_EXE_flexrotor"), format!("{root}/cases/sweeps/smoke.toml"));
    let dir = std::env::temp_dir().join(format!("flexrotor-sweep-dask-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    // Different formats too: a row reads back the same from CSV and from JSON lines.
    let (local, dask) = (dir.join("local.csv"), dir.join("dask.jsonl"));
    let done = Command::new(binary).args(["sweep", &sweep, "--jobs", "2", "--out", local.to_str().unwrap()]).output().unwrap();
    assert!(done.status.success(), "{}", String::from_utf8_lossy(&done.stderr));
    let driver = || {
        Command::new(support::python())
            .args([&format!("{root}/scripts/dask_sweep.py"), &sweep, "--out", dask.to_str().unwrap(), "--binary", binary, "--local-workers", "2"])
            .output()
            .unwrap()
    };
    let done = driver();
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(done.status.success(), "{stderr}");
    assert!(stderr.contains("4 points to run") && stderr.contains("2 local workers"), "{stderr}");
    assert_eq!(Table::read(&local, None).unwrap().columns, Table::read(&dask, None).unwrap().columns, "the same columns in the same order");
    let (expected, got) = (rows(&local), rows(&dask));
    assert_eq!(got.len(), 4);
    for (a, b) in expected.iter().zip(&got) {
        assert_eq!(a, b, "point {:?}: the local and the Dask rows differ", a.point());
    }
    let text = std::fs::read_to_string(&dask).unwrap();
    let again = driver();
    let stderr = String::from_utf8_lossy(&again.stderr);
    assert!(again.status.success() && stderr.contains("0 points to run"), "a finished results file is not run again: {stderr}");
    assert_eq!(std::fs::read_to_string(&dask).unwrap(), text);
    let _ = std::fs::remove_dir_all(dir);
}
