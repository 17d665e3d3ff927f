//! `flexrotor stability`: the JSON shape the issue promises, the plot, clear input errors.

use std::process::Command;

fn flexrotor(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_flexrotor")).args(args).output().unwrap()
}

/// One entry per mu, each with the eigenvalue table (`label`, `real`, `imag` in 1/s,
/// `damping_ratio`, `frequency_hz`), consistent with each other; the SVG is written.
#[test]
fn stability_json_has_one_entry_per_advance_ratio_with_the_eigenvalue_table() {
    let plot = std::env::temp_dir().join(format!("flexrotor_lag_damping_{}.svg", std::process::id()));
    let out = flexrotor(&["stability", "baseline", "--mu", "0,0.1", "--ct-sigma", "0.07", "--json", "--plot", plot.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let points = doc.as_array().unwrap();
    assert_eq!(points.len(), 2);
    for (p, mu) in points.iter().zip([0.0, 0.1]) {
        assert_eq!(p["mu"].as_f64().unwrap(), mu);
        let table = p["eigenvalues"].as_array().unwrap();
        assert!(table.len() >= 34, "67 states give at least 34 entries, got {}", table.len());
        for e in table {
            let (re, im) = (e["real"].as_f64().unwrap(), e["imag"].as_f64().unwrap());
            let zeta = e["damping_ratio"].as_f64().unwrap();
            assert!((zeta + re / re.hypot(im)).abs() < 1e-9, "{e}");
            assert!((e["frequency_hz"].as_f64().unwrap() - im / std::f64::consts::TAU).abs() < 1e-9, "{e}");
            assert!(e["label"].as_str().is_some_and(|l| !l.is_empty()));
        }
        let lag = table.iter().find(|e| e["label"] == "regressive lag 1").expect("regressive lag labelled");
        assert!((p["regressive_lag_decay"].as_f64().unwrap() + lag["real"].as_f64().unwrap()).abs() < 1e-12);
        assert!(table.iter().any(|e| e["label"] == "inflow"));
    }
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("<svg") && svg.contains("baseline"));
    let _ = std::fs::remove_file(plot);
}

#[test]
fn bad_stability_input_fails_with_a_message() {
    for (args, expected) in [
        (vec!["stability", "baseline", "--mu", "0:abc:0.1"], "`abc` is not a number"),
        (vec!["stability", "baseline", "--mu", "0.9"], "outside [0, 0.5]"),
        (vec!["stability", "baseline", "--mu", "0.3:0.1:0.1"], "start <= stop"),
        (vec!["stability", "baseline", "--ct-sigma=-1"], "--ct-sigma -1"),
        (vec!["stability", "nope"], "nope"),
        (vec!["stability", "baseline", "--inflow-states", "0,2s"], "`2s` is not a Pitt-Peters state"),
        (vec!["stability", "baseline", "--inflow-states", "0", "--no-dynamic-inflow"], "cannot be used with"),
    ] {
        let out = flexrotor(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(expected), "{args:?}: {err}");
    }
}
