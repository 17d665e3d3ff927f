//! Spanwise aerodynamic sections (`[rotor.spanwise]`, `[rotor.airfoils]`): a table of one
//! section is the uniform rotor, a C81 table of the polynomial's values is the polynomial, a
//! tapered blade of blended airfoils takes the closed-form share of the hover thrust, and bad
//! tables are refused naming the field.

use std::path::Path;

use flexrotor::aero::Airfoil;
use flexrotor::case::Case;
use flexrotor::response::airfoil_range::table_excursions;
use flexrotor::response::fet::{FetOptions, solve_periodic};
use flexrotor::rotor::RotorModel;
use flexrotor::rotor::blade::{InflowField, Operating, PitchControls};

/// Uniform inflow ratio and collective (rad) of the hover checks.
const LAMBDA: f64 = 0.05;
const THETA: f64 = 0.14;
/// The baseline's `[rotor] airfoil` line, its elastic root and radius (m).
const BASELINE_AIRFOIL: &str = "airfoil = { c0 = 0.0, c1 = 5.73, d0 = 0.0095, d1 = 0.0, d2 = 0.2 }";
const HUB_LENGTH: f64 = 0.246888;
const RADIUS: f64 = 4.93776;

/// The baseline case with its `[rotor] airfoil` line replaced by `airfoil_line` and the tables
/// `tables` appended, read as if from `origin`.
fn baseline_with(airfoil_line: &str, tables: &str, origin: &str) -> Result<Case, String> {
    let text = Case::resolve("baseline").unwrap().source_text().unwrap();
    assert!(text.contains(BASELINE_AIRFOIL), "the baseline's airfoil line has changed");
    let text = format!("{}\n{tables}\n", text.replace(BASELINE_AIRFOIL, airfoil_line));
    Case::from_toml(&text, origin).map_err(|e| e.to_string())
}

fn rotor(case: &Case) -> RotorModel {
    RotorModel::from_case(case, 1.225, 5).unwrap()
}

/// Hub thrust and torque (N, N m) of `rotor` at the collective [`THETA`], the advance ratio `mu`
/// and the cyclic `theta_1s` (rad) with the uniform inflow [`LAMBDA`].
fn thrust_and_torque(rotor: &RotorModel, mu: f64, theta_1s: f64) -> (f64, f64) {
    let op = Operating { wind_azimuth: 0.0, mu, inflow: InflowField::Uniform(LAMBDA), controls: PitchControls { theta_75: THETA, theta_1s, ..Default::default() } };
    let response = solve_periodic(&rotor.blade().problem(&op), &FetOptions::default(), None).unwrap();
    let hub = rotor.blade().hub_loads(&op, &response, rotor.blades(), 0.0);
    (hub.force.z, hub.moment.z)
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// A table of one chord and one airfoil at its two ends is the uniform rotor: the same hub
/// thrust and torque in hover and at mu = 0.3 with cyclic, to round-off.
#[test]
fn a_table_of_one_section_is_the_uniform_rotor() {
    let uniform = rotor(&Case::resolve("baseline").unwrap());
    let tables = format!(
        "[rotor.spanwise]\nradius = [{HUB_LENGTH}, {RADIUS}]\nchord = [0.395021, 0.395021]\nquarter_chord_y = [0.0, 0.0]\nairfoil = [\"p\", \"p\"]\n\
         [rotor.airfoils.p]\ntype = \"polynomial\"\nc0 = 0.0\nc1 = 5.73\nd0 = 0.0095\nd1 = 0.0\nd2 = 0.2\n"
    );
    let table = rotor(&baseline_with("", &tables, "spanwise.toml").unwrap());
    for (mu, theta_1s) in [(0.0, 0.0), (0.3, -0.06)] {
        let (a, b) = (thrust_and_torque(&table, mu, theta_1s), thrust_and_torque(&uniform, mu, theta_1s));
        eprintln!("mu = {mu}: thrust {:.3e}, torque {:.3e} relative", relative(a.0, b.0), relative(a.1, b.1));
        assert!(relative(a.0, b.0) < 1e-12 && relative(a.1, b.1) < 1e-12, "mu = {mu}: table {a:?}, uniform {b:?}");
    }
}

/// One seven-column C81 field.
fn field(v: f64) -> String {
    format!("{v:7.3}")
}

/// A C81 table of `cl = 0.1 alpha_deg`, `cd = 0.01`, `cm = 0` at -30 to 30 deg by 1 deg and
/// Mach 0 and 0.9: the polynomial `c1 = 18/pi`, `d0 = 0.01` exactly there (three decimals
/// suffice).
fn linear_c81() -> String {
    let alphas: Vec<f64> = (-30..=30).map(f64::from).collect();
    let mut text = format!("{:<30}{:2}{:2}{:2}{:2}{:2}{:2}\n", "LINEAR", 2, alphas.len(), 2, alphas.len(), 2, alphas.len());
    for coefficient in [|a: f64| 0.1 * a, |_| 0.01, |_| 0.0] {
        text += &format!("       {}{}\n", field(0.0), field(0.9));
        for &a in &alphas {
            text += &format!("{}{}{}\n", field(a), field(coefficient(a)), field(coefficient(a)));
        }
    }
    text
}

/// The same airfoil as a polynomial and as a C81 table of its values gives the same rotor: the
/// table's lift slope is the polynomial's and the hover thrust and torque agree to round-off
/// (incompressible, where the table's Mach columns are the polynomial's; the hover angles of
/// attack lie within the table, where it is linear in alpha, so its interpolation is exact).
/// In forward flight the two differ where the polynomial's post-stall and reverse-flow extension
/// (`aero::airfoil::attached_weight`) is nonlinear, which no table of 99 angles reproduces; at
/// mu = 0.3 the retreating side leaves this table's +-30 deg, and the stations that do are
/// reported (hover stays inside).
#[test]
fn a_c81_table_of_the_polynomial_is_the_polynomial() {
    let folder = std::env::temp_dir().join(format!("flexrotor-spanwise-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    std::fs::write(folder.join("linear.c81"), linear_c81()).unwrap();
    let origin = folder.join("case.toml").display().to_string();
    let slope = 18.0 / std::f64::consts::PI;
    let polynomial = format!("airfoil = {{ c0 = 0.0, c1 = {slope}, d0 = 0.01, d1 = 0.0, d2 = 0.0 }}\ncompressibility = false");
    let tables = format!("[rotor.spanwise]\nradius = [{HUB_LENGTH}, {RADIUS}]\nairfoil = [\"t\", \"t\"]\n[rotor.airfoils.t]\ntype = \"c81\"\nfile = \"linear.c81\"\n");
    let by_polynomial = rotor(&baseline_with(&polynomial, "", &origin).unwrap());
    let by_table = rotor(&baseline_with("compressibility = false", &tables, &origin).unwrap());
    assert!(matches!(by_table.blade().aero().airfoil, Airfoil::Table(_)));
    assert!(relative(by_table.lift_slope(), slope) < 1e-12, "the table's lift slope {} against {slope}", by_table.lift_slope());
    let (a, b) = (thrust_and_torque(&by_table, 0.0, 0.0), thrust_and_torque(&by_polynomial, 0.0, 0.0));
    eprintln!("hover: thrust {:.3e}, torque {:.3e} relative", relative(a.0, b.0), relative(a.1, b.1));
    assert!(relative(a.0, b.0) < 1e-12 && relative(a.1, b.1) < 1e-12, "table {a:?}, polynomial {b:?}");
    let op = |mu: f64, theta_1s: f64| Operating {
        wind_azimuth: 0.0,
        mu,
        inflow: InflowField::Uniform(LAMBDA),
        controls: PitchControls { theta_75: THETA, theta_1s, ..Default::default() },
    };
    let excursions = |op: &Operating| table_excursions(by_table.blade(), op, &solve_periodic(&by_table.blade().problem(op), &FetOptions::default(), None).unwrap());
    assert_eq!(excursions(&op(0.0, 0.0)), Vec::new(), "hover stays inside the table");
    let forward = excursions(&op(0.3, -0.06));
    eprintln!("{}", forward.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n"));
    assert!(!forward.is_empty(), "the retreating side's reverse flow leaves the table's +-30 deg");
    for e in &forward {
        assert!(e.table == "LINEAR" && (e.alpha.0 < e.range.alpha.0 || e.alpha.1 > e.range.alpha.1), "{e}");
        assert!((e.range.alpha.1 - 30f64.to_radians()).abs() < 1e-12 && e.range.mach == (0.0, 0.9), "{e}");
    }
    std::fs::remove_dir_all(&folder).ok();
}

/// A blade whose inboard half has twice the chord and an airfoil of half the coefficients is
/// the uniform blade in hover: the section loads `c (c_l, c_d)` are the same at every station
/// (the noncirculatory loads, the only ones of the chord alone, vanish in steady hover), so the
/// hub thrust and torque agree to round-off; the step, the chord column and the airfoil column
/// each take their side of it.
#[test]
fn a_step_of_chord_and_airfoil_of_the_same_loads_is_the_uniform_rotor() {
    let tables = format!(
        "[rotor.spanwise]\nradius = [{HUB_LENGTH}, 2.0, 2.0, {RADIUS}]\nchord = [0.790042, 0.790042, 0.395021, 0.395021]\nairfoil = [\"half\", \"half\", \"base\", \"base\"]\n\
         [rotor.airfoils.half]\ntype = \"polynomial\"\nc0 = 0.0\nc1 = 2.865\nd0 = 0.00475\nd1 = 0.0\nd2 = 0.1\n\
         [rotor.airfoils.base]\ntype = \"polynomial\"\nc0 = 0.0\nc1 = 5.73\nd0 = 0.0095\nd1 = 0.0\nd2 = 0.2\n"
    );
    let uniform = rotor(&Case::resolve("baseline").unwrap());
    let stepped = rotor(&baseline_with("", &tables, "spanwise.toml").unwrap());
    let inboard = stepped.blade().stations().iter().filter(|st| st.radius() < 2.0).count();
    assert!(inboard > 0 && inboard < stepped.blade().stations().len(), "stations on both sides of the step");
    let (a, b) = (thrust_and_torque(&stepped, 0.0, 0.0), thrust_and_torque(&uniform, 0.0, 0.0));
    eprintln!("hover: thrust {:.3e}, torque {:.3e} relative", relative(a.0, b.0), relative(a.1, b.1));
    assert!(relative(a.0, b.0) < 1e-12 && relative(a.1, b.1) < 1e-12, "stepped {a:?}, uniform {b:?}");
}

/// The baseline with its composite spar replaced by a stiff isotropic section, so that the blade
/// is rigid to a few parts in a million, and the `[rotor]` airfoil line and tables as given.
fn rigid_baseline_with(airfoil_line: &str, tables: &str) -> RotorModel {
    let stiff = "[sections.stiff]\ntype = \"isotropic\"\nea = 1e11\nga_y = 1e10\nga_z = 1e10\ngj = 1e8\nei_flap = 1e8\nei_lag = 1e9\n\
                 inertia = { mass_per_length = 8.0, km1 = 0.01, km2 = 0.02 }\n";
    let text = Case::resolve("baseline").unwrap().source_text().unwrap().replace("section = \"spar\"", "section = \"stiff\"").replace("[blade]", &format!("{stiff}\n[blade]"));
    let text = format!("{}\n{tables}\n", text.replace(BASELINE_AIRFOIL, airfoil_line));
    rotor(&Case::from_toml(&text, "rigid.toml").unwrap())
}

/// Root and tip chords (m) and lift slopes (1/rad) of the tapered, blended blade.
const CHORDS: [f64; 2] = [0.474, 0.237];
const SLOPES: [f64; 2] = [5.73, 4.5];

/// The strip-theory hover thrust of the rigid untwisted blade with uniform inflow, per unit
/// `N rho (Omega R)^2 R^2 / 2`, at the rotor's own aerodynamic stations (their radii and
/// weights): the sum of `c(r)/R (c_l U_T - c_d U_P) V w/R` over the stations outboard of the root
/// cutout, `U_T = r`, `U_P = lambda`, `alpha = theta - atan(lambda / r)`, `c_l = c1(r) alpha /
/// beta(M)`, with the chord and the lift slope `shape(r) = (c, c1)` (the drag is the baseline's).
fn strip_thrust(rotor: &RotorModel, shape: impl Fn(f64) -> (f64, f64)) -> f64 {
    let root = rotor.blade().aero().options.root_cutout;
    let tip_mach = rotor.tip_speed() / rotor.blade().aero().speed_of_sound;
    let stations = rotor.blade().stations().iter().map(|st| (st.radius() / RADIUS, st.weight() / RADIUS)).filter(|(r, _)| *r >= root);
    stations
        .map(|(r, w)| {
            let (chord, slope) = shape(r);
            let (speed, phi) = (r.hypot(LAMBDA), LAMBDA.atan2(r));
            let alpha = THETA - phi;
            let beta = (1.0 - (speed * tip_mach).powi(2)).sqrt();
            let (cl, cd) = (slope * alpha / beta, 0.0095 + 0.2 * alpha * alpha);
            chord / RADIUS * (cl * r - cd * LAMBDA) * speed * w
        })
        .sum()
}

/// A rigid blade tapered 2:1 from the elastic root to the tip, its airfoil blended from the
/// baseline's lift slope to a lower one, takes the strip-theory thrust of its chord and lift
/// slope interpolated linearly: the ratio of its hover thrust to the uniform blade's within 1e-5
/// of the strip sums' ratio.
#[test]
fn a_tapered_blade_of_blended_airfoils_takes_the_strip_theory_thrust() {
    let tables = format!(
        "[rotor.spanwise]\nradius = [{HUB_LENGTH}, {RADIUS}]\nchord = [{}, {}]\nairfoil = [\"root\", \"tip\"]\n\
         [rotor.airfoils.root]\ntype = \"polynomial\"\nc0 = 0.0\nc1 = {}\nd0 = 0.0095\nd1 = 0.0\nd2 = 0.2\n\
         [rotor.airfoils.tip]\ntype = \"polynomial\"\nc0 = 0.0\nc1 = {}\nd0 = 0.0095\nd1 = 0.0\nd2 = 0.2\n",
        CHORDS[0], CHORDS[1], SLOPES[0], SLOPES[1]
    );
    let uniform = rigid_baseline_with(BASELINE_AIRFOIL, "");
    let tapered = rigid_baseline_with("", &tables);
    let share = |r: f64| ((r * RADIUS - HUB_LENGTH) / (RADIUS - HUB_LENGTH)).clamp(0.0, 1.0);
    let blend = |pair: [f64; 2], r: f64| (1.0 - share(r)) * pair[0] + share(r) * pair[1];
    let expected = strip_thrust(&tapered, |r| (blend(CHORDS, r), blend(SLOPES, r))) / strip_thrust(&uniform, |_| (0.395021, 5.73));
    let ours = thrust_and_torque(&tapered, 0.0, 0.0).0 / thrust_and_torque(&uniform, 0.0, 0.0).0;
    eprintln!("thrust of the tapered, blended blade over the uniform one: ours {ours:.6}, strip theory {expected:.6}");
    assert!((expected - 1.0).abs() > 0.3, "the check needs a visible change: {expected}");
    assert!((ours - expected).abs() < 1e-5, "ours {ours:.6} against the strip theory {expected:.6}");
}

/// The error of reading the baseline with `airfoil_line` and `tables`.
fn error_of(airfoil_line: &str, tables: &str) -> String {
    match baseline_with(airfoil_line, tables, "bad.toml") {
        Err(message) => message,
        Ok(case) => match RotorModel::from_case(&case, 1.225, 3) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("accepted: {tables}"),
        },
    }
}

/// Bad spanwise tables and airfoils are refused, naming the file, the field and the value.
#[test]
fn bad_spanwise_tables_are_refused_naming_the_field() {
    let polynomial = "type = \"polynomial\"\nc0 = 0.0\nc1 = 5.73\nd0 = 0.0095\nd1 = 0.0\nd2 = 0.2";
    let span = format!("radius = [{HUB_LENGTH}, {RADIUS}]");
    let cases = [
        (BASELINE_AIRFOIL.to_string(), format!("[rotor.spanwise]\n{span}\nairfoil = [\"p\", \"p\"]\n[rotor.airfoils.p]\n{polynomial}"), vec!["rotor.airfoil", "not both"]),
        (String::new(), format!("[rotor.spanwise]\n{span}\nchord = [0.4, 0.4]"), vec!["rotor.airfoil", "absent"]),
        (String::new(), format!("[rotor.spanwise]\n{span}\nairfoil = [\"p\", \"q\"]\n[rotor.airfoils.p]\n{polynomial}"), vec!["rotor.spanwise.airfoil[1]", "\"q\"", "defined: p"]),
        (BASELINE_AIRFOIL.to_string(), format!("[rotor.spanwise]\nradius = [1.0, {RADIUS}]\nchord = [0.4, 0.4]"), vec!["rotor.spanwise.radius", "1 to"]),
        (BASELINE_AIRFOIL.to_string(), format!("[rotor.spanwise]\n{span}\nchord = [0.0, 0.4]"), vec!["rotor.spanwise.chord[0]", "positive"]),
        (BASELINE_AIRFOIL.to_string(), format!("[rotor.spanwise]\nradius = [{RADIUS}, {HUB_LENGTH}]\nchord = [0.4, 0.4]"), vec!["rotor.spanwise.radius"]),
        (BASELINE_AIRFOIL.to_string(), format!("[rotor.spanwise]\n{span}"), vec!["rotor.spanwise.radius", "at least one column"]),
        (String::new(), format!("[rotor.spanwise]\n{span}\nairfoil = [\"p\"]\n[rotor.airfoils.p]\n{polynomial}"), vec!["rotor.spanwise.airfoil", "one value per station"]),
        (
            String::new(),
            format!("[rotor.spanwise]\n{span}\nairfoil = [\"t\", \"t\"]\n[rotor.airfoils.t]\ntype = \"c81\"\nfile = \"no-such.c81\""),
            vec!["rotor.airfoils.t.file", "no-such.c81"],
        ),
        (
            String::new(),
            format!("[rotor.spanwise]\n{span}\nairfoil = [\"t\", \"t\"]\n[rotor.airfoils.t]\ntype = \"xfoil\""),
            vec!["line", "xfoil", "expected `polynomial` or `c81`"],
        ),
        (
            String::new(),
            format!("[rotor.spanwise]\n{span}\nairfoil = [\"p\", \"p\"]\n[rotor.airfoils.p]\n{}", polynomial.replace("c1 = 5.73", "c1 = -1.0")),
            vec!["rotor.airfoils.p.c1", "-1"],
        ),
    ];
    for (airfoil_line, tables, expected) in cases {
        let message = error_of(&airfoil_line, &tables);
        assert!(message.contains("bad.toml"), "the file is named: {message}");
        for part in expected {
            assert!(message.contains(part), "`{part}` in: {message}");
        }
    }
    assert!(!Path::new("no-such.c81").exists());
}
