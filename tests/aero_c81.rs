//! C81 airfoil tables: reading, bilinear interpolation, errors with line numbers.

use flexrotor::aero::{AeroError, Airfoil, C81Table};

/// A seven-column C81 field.
fn field(v: f64) -> String {
    let s = format!("{v:7.3}");
    if s.len() > 7 { format!("{v:7.1}") } else { s }
}

/// A C81 text: lift on 2 Mach x 3 alpha, drag on 10 Mach (two Mach lines, continued rows) x 2
/// alpha, moment on 1 Mach x 2 alpha. `cl = 0.1 alpha_deg (1 + M)`, `cd = 0.01 + 0.001 j`,
/// `cm = -0.001 alpha_deg`.
fn sample() -> String {
    let mut t = format!("{:<30}{:2}{:2}{:2}{:2}{:2}{:2}\n", "TEST AIRFOIL", 2, 3, 10, 2, 1, 2);
    t += &format!("       {}{}\n", field(0.0), field(0.8));
    for a in [-10.0, 0.0, 10.0] {
        t += &format!("{}{}{}\n", field(a), field(0.1 * a), field(0.1 * a * 1.8));
    }
    let machs: Vec<f64> = (0..10).map(|j| 0.1 * f64::from(j)).collect();
    t += &format!("       {}\n", machs[..9].iter().map(|&m| field(m)).collect::<String>());
    t += &format!("       {}\n", field(machs[9]));
    for a in [-180.0, 180.0] {
        let cds: Vec<String> = (0..10).map(|j| field(0.01 + 0.001 * f64::from(j))).collect();
        t += &format!("{}{}\n", field(a), cds[..9].concat());
        t += &format!("       {}\n", cds[9]);
    }
    t += &format!("       {}\n", field(0.5));
    for a in [-20.0, 20.0] {
        t += &format!("{}{}\n", field(a), field(-0.001 * a));
    }
    t
}

#[test]
fn reads_and_interpolates_bilinearly() {
    let table = C81Table::parse(&sample(), "sample.c81").unwrap();
    assert_eq!(table.name, "TEST AIRFOIL");
    assert_eq!(table.drag.mach.len(), 10);
    let airfoil = Airfoil::Table(std::sync::Arc::new(table));
    let c = |alpha_deg: f64, mach: f64| airfoil.coefficients(f64::to_radians(alpha_deg), mach, 0.95);
    // At grid points and in between (the data is bilinear, so interpolation is exact).
    for (a, m) in [(-10.0, 0.0), (10.0, 0.8), (5.0, 0.4), (-2.5, 0.2)] {
        assert!((c(a, m).cl - 0.1 * a * (1.0 + m)).abs() < 1e-12, "{a} {m}");
    }
    assert!((c(0.0, 0.45).cd - (0.01 + 0.001 * 4.5)).abs() < 1e-12);
    assert!((c(7.0, 0.5).cm + 0.007).abs() < 1e-12);
    // Clamped outside the table.
    assert!((c(15.0, 0.8).cl - 1.8).abs() < 1e-12);
    assert!((c(5.0, 1.2).cl - 0.9).abs() < 1e-12);
}

#[test]
fn malformed_tables_name_the_line() {
    let good = sample();
    let lines: Vec<&str> = good.lines().collect();
    let with_line = |k: usize, text: &str| {
        let mut l = lines.clone();
        l[k] = text;
        l.join("\n")
    };
    let line_of = |text: &str| match C81Table::parse(text, "bad.c81") {
        Err(AeroError::C81 { line, source_name, .. }) => {
            assert_eq!(source_name, "bad.c81");
            line
        }
        other => panic!("expected a C81 error, got {other:?}"),
    };
    // Line 4 (the second lift row) with a non-number in the Mach-0.8 column.
    let bad_row = format!("{}{}   x.yz", field(0.0), field(0.0));
    assert_eq!(line_of(&with_line(3, &bad_row)), 4);
    // Header with a missing count.
    assert_eq!(line_of(&with_line(0, "TEST AIRFOIL                   2 3")), 1);
    // Angles of attack out of order on line 5.
    let swapped = format!("{}{}{}", field(-20.0), field(0.0), field(0.0));
    assert_eq!(line_of(&with_line(4, &swapped)), 5);
    // Truncated file: the error names the line after the last one.
    let truncated = lines[..lines.len() - 1].join("\n");
    assert_eq!(line_of(&truncated), lines.len());
    let message = C81Table::parse(&with_line(3, &bad_row), "bad.c81").unwrap_err().to_string();
    assert!(message.contains("bad.c81") && message.contains("line 4") && message.contains("x.yz"), "{message}");
}
