//! Bounded fuzzing of every parser a user feeds (issue 10), by property tests: the case TOML,
//! the stacking notation, C81 tables, the CSV inputs of `flexrotor simulate` and MCAP run logs.
//! Each target mutates valid input (deleted keys, wrong types, NaN / infinite / negative / huge
//! values, random bytes, truncation, bit flips) and checks that the parser never panics, that
//! what it accepts is usable, and that every rejection names the file (and, for out-of-range
//! values, the field and the value). cargo-fuzz needs a nightly toolchain, which this machine
//! lacks; these run in the suite, a few seconds each.

mod log_common;

use std::io::Cursor;

use flexrotor::aero::{AeroError, C81Table};
use flexrotor::beam::BeamModel;
use flexrotor::case::{BUILTIN_CASES, Case, CaseError};
use flexrotor::log::{Inputs, LogOptions, RunInfo, RunLog, RunLogger, TOPIC_INPUTS};
use flexrotor::section::stacking;
use flexrotor::sim::RotorInputs;
use flexrotor::sim::inputs::InputSeries;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

const ORIGIN: &str = "fuzz/case.toml";

fn baseline_text() -> &'static str {
    BUILTIN_CASES.iter().find(|c| c.name == "baseline").unwrap().text
}

/// Every leaf of a TOML table as a key path (arrays of tables by index).
fn leaves(value: &toml::Value, path: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    match value {
        toml::Value::Table(t) => t.iter().for_each(|(k, v)| {
            path.push(k.clone());
            leaves(v, path, out);
            path.pop();
        }),
        toml::Value::Array(a) if a.iter().all(toml::Value::is_table) && !a.is_empty() => a.iter().enumerate().for_each(|(i, v)| {
            path.push(i.to_string());
            leaves(v, path, out);
            path.pop();
        }),
        _ => out.push(path.clone()),
    }
}

/// The parent of the leaf at `path` and the leaf's key.
fn parent<'a>(root: &'a mut toml::Value, path: &'a [String]) -> (&'a mut toml::Value, &'a str) {
    let (last, head) = path.split_last().unwrap();
    let mut v = root;
    for k in head {
        v = match v {
            toml::Value::Array(a) => &mut a[k.parse::<usize>().unwrap()],
            other => other.get_mut(k.as_str()).unwrap(),
        };
    }
    (v, last.as_str())
}

/// How a leaf of the valid case is changed.
#[derive(Clone, Debug)]
enum Mutation {
    Delete,
    Replace(toml::Value),
}

fn odd_value() -> impl Strategy<Value = toml::Value> {
    prop_oneof![
        Just(toml::Value::Float(f64::NAN)),
        Just(toml::Value::Float(f64::INFINITY)),
        Just(toml::Value::Float(f64::NEG_INFINITY)),
        Just(toml::Value::Float(-1.0)),
        Just(toml::Value::Float(0.0)),
        Just(toml::Value::Float(1e300)),
        Just(toml::Value::Float(-1e300)),
        Just(toml::Value::Float(1e-300)),
        Just(toml::Value::Integer(0)),
        Just(toml::Value::Integer(-3)),
        Just(toml::Value::Integer(i64::MAX)),
        any::<f64>().prop_map(toml::Value::Float),
        (-10.0..10.0f64).prop_map(toml::Value::Float),
        "[a-z0-9_/()\\[\\]. -]{0,12}".prop_map(toml::Value::String),
        any::<bool>().prop_map(toml::Value::Boolean),
        Just(toml::Value::Array(vec![toml::Value::Integer(1)])),
    ]
}

/// A rejected case names the file; a rejected value names its field and the value.
fn check_rejection(e: &CaseError) {
    let text = e.to_string();
    assert!(text.starts_with(ORIGIN), "the error does not name the file: {text}");
    if let CaseError::Invalid { field, value, reason, .. } = e {
        assert!(!field.is_empty() && !value.is_empty() && !reason.is_empty(), "{text}");
    }
}

/// An accepted case builds its sections and its beam model without a panic; a section or beam
/// that cannot be built is an error, not a NaN.
fn use_accepted(case: &Case) {
    match case.blade_sections() {
        Ok(flexrotor::case::BladeSections::PerElement(sections)) => {
            assert!(sections.iter().all(|s| s.stiffness.0.iter().all(|v| v.is_finite())), "a non-finite stiffness was accepted")
        }
        Ok(flexrotor::case::BladeSections::Table(table)) => {
            assert!(table.radii().iter().all(|&r| table.at(r).stiffness.0.iter().all(|v| v.is_finite())), "a non-finite stiffness was accepted")
        }
        Err(e) => check_rejection(&e),
    }
    let _ = BeamModel::from_case(case).map(|beam| beam.validate());
}

/// Up to `most - 1` bytes of a text `len` bytes long, each set to any value.
fn byte_edits(len: usize, most: usize) -> impl Strategy<Value = Vec<(usize, u8)>> {
    prop::collection::vec((0..len, any::<u8>()), 1..most)
}

/// `text` with the bytes of `edits` set, read back as UTF-8 (invalid sequences replaced).
fn with_bytes(text: &str, edits: Vec<(usize, u8)>) -> String {
    let mut bytes = text.as_bytes().to_vec();
    for (at, b) in edits {
        bytes[at] = b;
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

/// A runner of `cases` cases with a fixed seed, so that the suite is repeatable (a finding
/// fails every run until fixed).
fn runner(cases: u32) -> TestRunner {
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
}

/// Runs `cases` cases of `strategy` through `test`, reports how many and how long.
fn fuzz<S: Strategy>(target: &str, cases: u32, strategy: S, test: impl Fn(S::Value) -> Result<(), TestCaseError>)
where
    S::Value: std::fmt::Debug,
{
    let clock = std::time::Instant::now();
    runner(cases).run(&strategy, test).unwrap();
    eprintln!("fuzz {target}: {cases} cases in {:.2} s, no finding", clock.elapsed().as_secs_f64());
}

#[test]
fn case_toml_mutations_never_panic_and_name_the_field() {
    let valid: toml::Value = toml::from_str(baseline_text()).unwrap();
    let mut paths = Vec::new();
    leaves(&valid, &mut Vec::new(), &mut paths);
    assert!(paths.len() > 40, "{} leaves", paths.len());
    let mutation = prop_oneof![1 => Just(Mutation::Delete), 4 => odd_value().prop_map(Mutation::Replace)];
    let strategy = prop::collection::vec((0..paths.len(), mutation), 1..4);
    fuzz("case TOML (mutated keys)", 8000, strategy, |mutations| {
        let mut doc = valid.clone();
        for (k, m) in &mutations {
            let (table, key) = parent(&mut doc, &paths[*k]);
            match (table, m) {
                (toml::Value::Table(t), Mutation::Delete) => {
                    t.remove(key);
                }
                (toml::Value::Table(t), Mutation::Replace(v)) => {
                    t.insert(key.to_string(), v.clone());
                }
                (toml::Value::Array(a), Mutation::Replace(v)) => a[key.parse::<usize>().unwrap()] = v.clone(),
                _ => {}
            }
        }
        let text = toml::to_string(&doc).unwrap();
        match Case::from_toml(&text, ORIGIN) {
            Ok(case) => use_accepted(&case),
            Err(e) => check_rejection(&e),
        }
        Ok(())
    });
}

#[test]
fn a_deleted_required_key_is_named() {
    for key in ["radius", "omega", "elements", "e1", "ply_thickness", "chord", "weight"] {
        let text: String = baseline_text().lines().filter(|l| !l.trim_start().starts_with(&format!("{key} ="))).map(|l| format!("{l}\n")).collect();
        let e = Case::from_toml(&text, ORIGIN).unwrap_err().to_string();
        assert!(e.starts_with(ORIGIN) && e.contains(&format!("missing field `{key}`")), "{key}: {e}");
    }
}

#[test]
fn case_text_with_random_bytes_never_panics() {
    let text = baseline_text();
    fuzz("case TOML (random bytes in the text)", 8000, byte_edits(text.len(), 8), |edits| {
        match Case::from_toml(&with_bytes(text, edits), ORIGIN) {
            Ok(case) => use_accepted(&case),
            Err(e) => check_rejection(&e),
        }
        Ok(())
    });
    fuzz("case TOML (arbitrary text)", 5000, ".{0,200}", |text| {
        if let Err(e) = Case::from_toml(&text, ORIGIN) {
            check_rejection(&e);
        }
        Ok(())
    });
}

#[test]
fn stacking_strings_never_panic_and_round_trip() {
    let strategy = prop_oneof!["[0-9_/()\\[\\]sS±+. -]{0,40}", ".{0,40}"];
    fuzz("stacking notation", 30000, strategy, |text| {
        match stacking::parse(&text) {
            Ok(angles) => {
                prop_assert!(angles.iter().all(|a| a.is_finite() && a.abs() <= 180.0), "{text}: {angles:?}");
                // What parses prints canonically and reads back to the same plies.
                prop_assert_eq!(stacking::parse(&stacking::format(&angles)).unwrap(), angles);
            }
            Err(e) => {
                prop_assert!(e.position <= text.chars().count(), "{text}: position {}", e.position);
                prop_assert!(e.to_string().contains(&text), "{e}");
            }
        }
        Ok(())
    });
}

/// A seven-column C81 field.
fn field(v: f64) -> String {
    format!("{v:7.3}")
}

/// A valid C81 text of one table shape repeated for lift, drag and moment, the values
/// `f(alpha index, mach index)`; Mach and alpha lines continue after nine fields.
fn c81_text(n_mach: usize, n_alpha: usize) -> String {
    let mut t = format!("{:<30}", "FUZZ");
    (0..3).for_each(|_| t += &format!("{n_mach:2}{n_alpha:2}"));
    t += "\n";
    let nine = |values: Vec<String>, first: &str| -> String {
        values.chunks(9).enumerate().map(|(k, c)| format!("{}{}\n", if k == 0 { first.to_string() } else { " ".repeat(7) }, c.concat())).collect()
    };
    for table in 0..3 {
        t += &nine((0..n_mach).map(|j| field(0.9 * j as f64 / n_mach as f64)).collect(), &" ".repeat(7));
        for i in 0..n_alpha {
            let alpha = -180.0 + 360.0 * i as f64 / n_alpha.max(2) as f64;
            t += &nine((0..n_mach).map(|j| field(0.01 * (table * 7 + i * 3 + j) as f64)).collect(), &format!("{alpha:7.2}"));
        }
    }
    t
}

fn check_c81_error(e: AeroError) -> Result<(), TestCaseError> {
    let text = e.to_string();
    prop_assert!(matches!(e, AeroError::C81 { .. }) && text.contains("fuzz.c81") && text.contains("line "), "{text}");
    Ok(())
}

#[test]
fn c81_tables_round_trip_and_damage_is_a_named_error() {
    fuzz("C81 (valid tables, interpolation at any alpha, Mach)", 3000, (1..13usize, 1..14usize, any::<f64>(), any::<f64>()), |(m, a, alpha, mach)| {
        let table = C81Table::parse(&c81_text(m, a), "fuzz.c81").unwrap();
        prop_assert_eq!((table.lift.mach.len(), table.lift.alpha.len()), (m, a));
        let cl = table.coefficients(alpha, mach).cl;
        let (lo, hi) = table.lift.values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(*v), h.max(*v)));
        // Bilinear interpolation, clamped at the edges, stays within the tabulated values.
        prop_assert!(if alpha.is_nan() || mach.is_nan() { cl.is_nan() } else { (lo - 1e-12..=hi + 1e-12).contains(&cl) }, "cl {cl} at {alpha}, {mach}");
        Ok(())
    });
    let text = c81_text(11, 5);
    fuzz("C81 (truncated)", 2000, 0..text.len(), |cut| {
        let truncated = &text[..cut];
        match C81Table::parse(truncated, "fuzz.c81") {
            // Fixed columns read as Fortran's F7 does: a last line cut inside its last field reads
            // the field's remaining digits (the format cannot tell); any other cut is an error.
            Ok(_) => prop_assert!(cut + 8 >= text.len(), "accepted a table cut at byte {cut} of {}", text.len()),
            Err(e) => check_c81_error(e)?,
        }
        Ok(())
    });
    fuzz("C81 (random bytes)", 20000, byte_edits(text.len(), 6), |edits| {
        if let Err(e) = C81Table::parse(&with_bytes(&text, edits), "fuzz.c81") {
            check_c81_error(e)?;
        }
        Ok(())
    });
    fuzz("C81 (arbitrary text)", 5000, ".{0,300}", |t| {
        if let Err(e) = C81Table::parse(&t, "fuzz.c81") {
            check_c81_error(e)?;
        }
        Ok(())
    });
}

#[test]
fn c81_tables_out_of_order_are_rejected() {
    let text = c81_text(3, 4);
    let lines: Vec<&str> = text.lines().collect();
    // Lines 3 and 4 are the lift rows at alpha_1 and alpha_2: swapped, alpha decreases.
    let mut swapped = lines.clone();
    swapped.swap(2, 3);
    let e = C81Table::parse(&swapped.join("\n"), "fuzz.c81").unwrap_err().to_string();
    assert!(e.contains("line 4") && e.contains("angles of attack must increase"), "{e}");
    // A repeated Mach number.
    let repeated = text.replacen(&format!("{}{}", field(0.0), field(0.3)), &format!("{}{}", field(0.0), field(0.0)), 1);
    let e = C81Table::parse(&repeated, "fuzz.c81").unwrap_err().to_string();
    assert!(e.contains("line 2") && e.contains("Mach numbers must increase"), "{e}");
}

const CSV: &str = "time,theta0,theta1c,q_hub\n0,0.12,0.0,0\n0.05,0.12,0.01,0.02\n0.1,0.13,0.0,0\n";

fn check_csv_error(e: &str) -> Result<(), TestCaseError> {
    prop_assert!(e.starts_with("fuzz/inputs.csv: "), "{e}");
    Ok(())
}

#[test]
fn csv_inputs_never_panic_and_name_the_place() {
    let base = RotorInputs {
        theta0: 0.1,
        theta1c: 0.0,
        theta1s: 0.0,
        alpha_s: 0.05,
        phi_s: 0.0,
        airspeed: 50.0,
        p_hub: 0.0,
        q_hub: 0.0,
        u_hub: 0.0,
        v_hub: 0.0,
        w_hub: 0.0,
        ..RotorInputs::default()
    };
    let cell = prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-1e309".to_string()),
        Just("".to_string()),
        Just("1e308".to_string()),
        Just("time".to_string()),
        Just("theta0".to_string()),
        any::<f64>().prop_map(|v| v.to_string()),
        "[0-9a-z.,+-]{0,8}",
    ];
    let cells: Vec<(usize, usize)> = CSV.lines().enumerate().flat_map(|(l, line)| (0..line.split(',').count()).map(move |c| (l, c))).collect();
    let strategy = (prop::collection::vec((0..cells.len(), cell), 1..4), any::<f64>());
    fuzz("CSV inputs (cells replaced)", 20000, strategy, |(edits, t)| {
        let mut table: Vec<Vec<String>> = CSV.lines().map(|l| l.split(',').map(str::to_string).collect()).collect();
        for (k, v) in edits {
            let (l, c) = cells[k];
            table[l][c] = v;
        }
        let text: String = table.iter().map(|r| r.join(",") + "\n").collect();
        match InputSeries::parse(&text, "fuzz/inputs.csv") {
            Ok(series) => {
                // Interpolation between finite rows at a finite time is finite; held beyond.
                let inputs = series.at(if t.is_finite() { t } else { 0.0 }, &base);
                prop_assert!(inputs.to_array().iter().all(|v| v.is_finite()), "{text} at {t}: {inputs:?}");
            }
            Err(e) => check_csv_error(&e)?,
        }
        Ok(())
    });
    fuzz("CSV inputs (random bytes)", 20000, byte_edits(CSV.len(), 6), |edits| {
        if let Err(e) = InputSeries::parse(&with_bytes(CSV, edits), "fuzz/inputs.csv") {
            check_csv_error(&e)?;
        }
        Ok(())
    });
}

#[test]
fn csv_inputs_errors_name_line_column_and_value() {
    for (text, needle) in [
        ("time,theta0\n0,0.1\n0.1,nan\n", "line 3, column 2 (`theta0`): `nan` is not a finite number"),
        ("time,theta0,theta0\n0,0.1,0.1\n", "line 1, column 3: input `theta0` is given twice"),
        ("time,theta9\n0,0.1\n", "line 1, column 2: unknown input `theta9`"),
        ("time,theta0\n0.1,0.1\n0.1,0.2\n", "line 3, column 1 (`time`): 0.1 does not increase"),
        ("time,theta0\n0,0.1,3\n", "line 2: 3 values, the header has 2"),
        ("theta0\n0.1\n", "line 1: no `time` column"),
        ("\u{feff}time,theta0\n", "no rows after the header"),
    ] {
        let e = InputSeries::parse(text, "fuzz/inputs.csv").unwrap_err();
        assert!(e.starts_with("fuzz/inputs.csv: ") && e.contains(needle), "{text:?}: {e}");
    }
}

/// A small valid log of the synthetic run with the baseline case attached, in several chunks.
fn valid_log() -> Vec<u8> {
    let info = RunInfo::new("baseline", baseline_text()).option("modes", 8).build("v0-test");
    let options = LogOptions { chunk_messages: 20, ..LogOptions::default() };
    let mut logger = RunLogger::new(Cursor::new(Vec::new()), "fuzz.mcap", &info, options).unwrap();
    (0..12).for_each(|k| log_common::log_step(&mut logger, &log_common::step(k)));
    logger.finish().unwrap().1.into_inner()
}

/// Everything replay reads of a log: summary, metadata, the case, every message, the inputs.
fn read_like_replay(bytes: Vec<u8>) -> Result<(), TestCaseError> {
    let log = match RunLog::from_bytes("fuzz.mcap", bytes) {
        Ok(log) => log,
        Err(e) => {
            prop_assert!(e.to_string().starts_with("fuzz.mcap"), "{e}");
            return Ok(());
        }
    };
    let _ = log.summary();
    if let Err(e) = log.metadata() {
        prop_assert!(e.to_string().starts_with("fuzz.mcap"), "{e}");
    }
    if let Some(text) = log.case_text()
        && let Err(e) = Case::from_toml(text, "fuzz.mcap:case.toml")
    {
        prop_assert!(e.to_string().starts_with("fuzz.mcap:case.toml"), "{e}");
    }
    for m in log.iter() {
        if let Err(e) = m {
            prop_assert!(e.to_string().starts_with("fuzz.mcap"), "{e}");
        }
    }
    if let Ok(messages) = log.messages::<Inputs>(TOPIC_INPUTS) {
        for m in messages {
            if let Err(e) = m {
                prop_assert!(e.to_string().starts_with("fuzz.mcap"), "{e}");
            }
        }
    }
    Ok(())
}

#[test]
fn mcap_logs_truncated_or_bit_flipped_never_panic() {
    let bytes = valid_log();
    read_like_replay(bytes.clone()).unwrap();
    fuzz("MCAP (truncated)", 3000, 0..bytes.len(), |cut| read_like_replay(bytes[..cut].to_vec()));
    fuzz("MCAP (bit flips)", 4000, prop::collection::vec((0..bytes.len(), 0..8u8), 1..4), |flips| {
        let mut damaged = bytes.clone();
        for (at, bit) in flips {
            damaged[at] ^= 1 << bit;
        }
        read_like_replay(damaged)
    });
    fuzz("MCAP (random bytes after the magic)", 3000, prop::collection::vec(any::<u8>(), 0..400), |tail| {
        let mut data = mcap::MAGIC.to_vec();
        data.extend(tail);
        read_like_replay(data)
    });
}

/// The finding of the bit-flip target: a flipped bit in a chunk's zstd frame header made the
/// mcap crate's reader allocate 5e17 bytes and abort the process. Every bit of the first 64
/// bytes of the first compressed chunk, flipped in turn, is now an error or a readable log.
#[test]
fn a_damaged_zstd_frame_header_is_an_error_not_an_abort() {
    let bytes = valid_log();
    let frame = bytes.windows(4).position(|w| w == [0x28, 0xb5, 0x2f, 0xfd]).expect("a zstd frame");
    for at in frame..frame + 64 {
        for bit in 0..8 {
            let mut damaged = bytes.clone();
            damaged[at] ^= 1 << bit;
            read_like_replay(damaged).unwrap();
        }
    }
}

/// A blade of spanwise tables, four stations with a step, and a twist table.
const TABLE_CASE: &str = r#"
name = "table"
description = "a blade of spanwise tables"

[sections]

[blade]
radius = 5.0
hub_length = 0.25
omega = 40.0
elements = 4

[blade.twist]
radius = [0.25, 2.0, 5.0]
twist_deg = [4.0, 0.0, -6.0]

[blade.properties]
radius = [0.25, 2.0, 2.0, 5.0]
mass_per_length = [9.0, 8.0, 6.0, 5.0]
km1 = [0.01, 0.01, 0.01, 0.01]
km2 = [0.03, 0.03, 0.02, 0.02]
cg_y = [0.0, 0.01, 0.0, -0.01]
ea = [2e8, 2e8, 1e8, 1e8]
ga_y = [2e7, 2e7, 1e7, 1e7]
ga_z = [2e7, 2e7, 1e7, 1e7]
gj = [3e4, 3e4, 1e4, 1e4]
ei_flap = [3e4, 3e4, 1e4, 1e4]
ei_lag = [2e5, 2e5, 1e5, 1e5]
tc_y = [0.0, 0.0, 0.01, 0.01]
sc_y = [0.0, 0.0, -0.01, -0.01]
"#;

/// How a table column is changed.
#[derive(Clone, Debug)]
enum ColumnEdit {
    /// One value replaced.
    Value(usize, toml::Value),
    /// The last value dropped.
    Shorten,
    /// Two values swapped.
    Swap(usize, usize),
    /// The column removed.
    Delete,
}

/// Edits of a column of `stations` values, a replaced value drawn from `values`.
fn column_edit(stations: usize, values: impl Strategy<Value = toml::Value> + 'static) -> impl Strategy<Value = ColumnEdit> {
    prop_oneof![
        4 => (0..stations, values).prop_map(|(i, v)| ColumnEdit::Value(i, v)),
        1 => Just(ColumnEdit::Shorten),
        1 => (0..stations, 0..stations).prop_map(|(i, j)| ColumnEdit::Swap(i, j)),
        1 => Just(ColumnEdit::Delete),
    ]
}

/// Applies `edit` to the column `key` of `table` (nothing where the column is absent or the
/// index beyond it).
fn apply_edit(table: &mut toml::map::Map<String, toml::Value>, key: &str, edit: &ColumnEdit) {
    let Some(toml::Value::Array(a)) = table.get_mut(key) else { return };
    match edit {
        ColumnEdit::Value(i, v) if *i < a.len() => a[*i] = v.clone(),
        ColumnEdit::Shorten => {
            a.pop();
        }
        ColumnEdit::Swap(i, j) if *i < a.len() && *j < a.len() => a.swap(*i, *j),
        ColumnEdit::Delete => {
            table.remove(key);
        }
        _ => {}
    }
}

#[test]
fn spanwise_table_edits_never_panic_and_name_the_field() {
    let valid: toml::Value = toml::from_str(TABLE_CASE).unwrap();
    Case::from_toml(TABLE_CASE, ORIGIN).and_then(|case| BeamModel::from_case(&case).map_err(|e| panic!("{e}"))).unwrap();
    let columns: Vec<(String, String)> =
        ["twist", "properties"].iter().flat_map(|table| valid["blade"][*table].as_table().unwrap().keys().map(move |k| (table.to_string(), k.clone()))).collect();
    let strategy = prop::collection::vec((0..columns.len(), column_edit(4, odd_value())), 1..4);
    fuzz("spanwise tables (edited columns)", 3000, strategy, |edits| {
        let mut doc = valid.clone();
        for (c, e) in &edits {
            let (table, key) = &columns[*c];
            apply_edit(doc["blade"][table.as_str()].as_table_mut().unwrap(), key, e);
        }
        let text = toml::to_string(&doc).unwrap();
        match Case::from_toml(&text, ORIGIN) {
            Ok(case) => match BeamModel::from_case(&case) {
                Ok(beam) => assert!(modes_are_finite(&beam), "an accepted table gave non-finite modes"),
                Err(e) => assert!(e.to_string().contains(ORIGIN), "the beam's error does not name the file: {e}"),
            },
            Err(e) => check_rejection(&e),
        }
        Ok(())
    });
}

/// Whether the beam's lowest modes, if they can be computed (an extreme but valid table can
/// make the eigenproblem fail with an error), are finite.
fn modes_are_finite(beam: &BeamModel) -> bool {
    flexrotor::beam::modes::normal_modes(beam, 4, false).map_or(true, |set| set.modes.iter().all(|m| m.omega.is_finite()))
}

/// The blade of [`TABLE_CASE`] with a rotor of spanwise aerodynamic tables: five stations with
/// a step, two named airfoils.
fn rotor_table_case() -> String {
    format!(
        "{TABLE_CASE}\n[rotor]\nblades = 4\nchord = 0.3\nroot_cutout = 0.1\n\n\
         [rotor.spanwise]\nradius = [0.25, 1.0, 3.0, 3.0, 5.0]\nchord = [0.35, 0.3, 0.3, 0.25, 0.2]\n\
         quarter_chord_y = [0.0, 0.0, 0.0, -0.02, -0.05]\nairfoil = [\"root\", \"root\", \"root\", \"tip\", \"tip\"]\n\n\
         [rotor.airfoils.root]\ntype = \"polynomial\"\nc0 = 0.0\nc1 = 5.73\nd0 = 0.01\nd1 = 0.0\nd2 = 0.2\n\n\
         [rotor.airfoils.tip]\ntype = \"polynomial\"\nc0 = 0.1\nc1 = 6.0\nd0 = 0.008\nd1 = 0.0\nd2 = 0.3\n"
    )
}

#[test]
fn rotor_spanwise_table_edits_never_panic_and_name_the_field() {
    use flexrotor::rotor::RotorModel;
    let text = rotor_table_case();
    let valid: toml::Value = toml::from_str(&text).unwrap();
    RotorModel::from_case(&Case::from_toml(&text, ORIGIN).unwrap(), 1.225, 3).unwrap();
    let columns: Vec<String> = valid["rotor"]["spanwise"].as_table().unwrap().keys().cloned().collect();
    let strategy = prop::collection::vec((0..columns.len(), column_edit(5, prop_oneof![odd_value(), "[a-z]{1,5}".prop_map(toml::Value::String)])), 1..4);
    fuzz("rotor spanwise tables (edited columns)", 1000, strategy, |edits| {
        let mut doc = valid.clone();
        for (c, e) in &edits {
            apply_edit(doc["rotor"]["spanwise"].as_table_mut().unwrap(), &columns[*c], e);
        }
        match Case::from_toml(&toml::to_string(&doc).unwrap(), ORIGIN) {
            Ok(case) => {
                if let Ok(rotor) = RotorModel::from_case(&case, 1.225, 3) {
                    assert!(rotor.blade().stations().iter().all(|st| st.aero().chord > 0.0 && st.aero().chord.is_finite()), "an accepted table gave a bad chord");
                }
            }
            Err(e) => check_rejection(&e),
        }
        Ok(())
    });
}
