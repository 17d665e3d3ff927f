//! The FMU and the MCAP log agree with the channel table (`flexrotor::log::table`) and with
//! each other: every shared channel has the same name, unit and sign in both, and a run's
//! values are the same numbers in the FMU's outputs and in its log; the sweep's output
//! columns have the names and units of the table's channels and the FMU's variables; the
//! choice parameters are the option enums' tables of names.

use std::path::PathBuf;

use flexrotor::aero::AeroModel;
use flexrotor::case::Case;
use flexrotor::log::table::{CHANNELS, Channel, Group, Quantity, SPEED_INPUTS};
use flexrotor::log::{Blades, ChannelSchema, HubLoads, Inputs, RotorState, RunLog, TOPIC_BLADES, TOPIC_HUB_LOADS, TOPIC_INPUTS, TOPIC_ROTOR, flatten};
use flexrotor::names::FmuCoded;
use flexrotor::section::SectionMethod;
use flexrotor::sim::{INFLOW_STATES, InflowModel, Rotor, RotorInputs, SimOptions, Start};
use flexrotor::sweep::outputs::{NREV, OUTPUTS as OUTPUTS_OF_SWEEP, Source, mode_name};
use flexrotor_fmu::instance::{Instance, Interface};
use flexrotor_fmu::variables::{AERO, INFLOW, INPUTS, Kind, MODE, OUTPUTS, PARAMETERS, SECTION_ANALYSIS, STATE_SLOTS, TRIM_RESULTS, common, state_slot, vr};
use serde_json::Value;

/// A fresh folder under the target directory for this test's files.
fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("channels_{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Every FMU channel of the table is an FMU variable of its name with its unit and its
/// documentation (description, sign, frame, unit); the inputs are the model's, in its order.
#[test]
fn fmu_variables_are_the_channel_table() {
    let variables = common();
    for c in CHANNELS.iter().filter(|c| c.outputs.fmu) {
        let v = variables.iter().find(|v| v.name == c.name).unwrap_or_else(|| panic!("`{}` is not an FMU variable", c.name));
        let Kind::Real { unit, .. } = v.kind else { panic!("`{}` is not a real", c.name) };
        assert_eq!(unit, c.unit, "`{}`: unit", c.name);
        assert_eq!(v.description, c.documentation(), "`{}`: description", c.name);
        assert!(c.sign.is_empty() || v.description.contains(c.sign), "`{}`: the sign is in the description", c.name);
    }
    let inputs: Vec<&str> = INPUTS.iter().map(|v| v.name).collect();
    let model: Vec<&str> = RotorInputs::FIELDS.iter().chain(&SPEED_INPUTS).copied().collect();
    assert_eq!(inputs, model, "the FMU inputs are the marching model's, in its order, then the rotor speed's");
    assert_eq!(OUTPUTS.len() + TRIM_RESULTS.len() + INPUTS.len(), CHANNELS.iter().filter(|c| c.outputs.fmu).count());
}

/// Every sweep output column is a channel of the table the table marks for the sweep, under
/// its name and with its unit (and the FMU's variable of that name, if the FMU has it), a hub
/// load's N/rev amplitude `<channel>.nrev` in the load's unit, or a Floquet field of a mode
/// `<mode>.<field>` with the unit of the FMU's `floquet[1].<field>`; every channel the table
/// marks for the sweep is a column, and no two columns share a name.
#[test]
fn sweep_outputs_are_the_channel_table() {
    let variables = common();
    let fmu_unit = |name: &str| variables.iter().find(|v| v.name == name).map(|v| if let Kind::Real { unit, .. } = v.kind { unit } else { panic!("`{name}` is not a real") });
    for o in OUTPUTS_OF_SWEEP.iter() {
        match o.source {
            Source::Trim(c) => {
                assert_eq!((o.name.as_str(), o.unit), (c.name, c.unit), "`{}`", o.name);
                assert!(c.group == Group::Trim && c.outputs.sweep, "`{}`", o.name);
                if c.outputs.fmu {
                    assert_eq!(fmu_unit(c.name), Some(c.unit), "`{}`: the FMU's unit", c.name);
                }
            }
            Source::HubAmplitude(c) => {
                assert_eq!((o.name.clone(), o.unit), (format!("{}.{NREV}", c.name), c.unit), "`{}`", o.name);
                assert_eq!(fmu_unit(c.name), Some(o.unit), "`{}`: the FMU's `{}`", o.name, c.name);
            }
            Source::Mode { label, field } => {
                assert_eq!(o.name, format!("{}.{}", mode_name(label), field.name));
                assert_eq!(fmu_unit(&format!("floquet[1].{}", field.name)), Some(o.unit), "`{}`: the FMU's `floquet[1].{}`", o.name, field.name);
            }
            Source::Labels => assert!(variables.iter().any(|v| v.name == "floquet[1].mode" && matches!(v.kind, Kind::String { .. }))),
        }
        assert_eq!(OUTPUTS_OF_SWEEP.iter().filter(|p| p.name == o.name).count(), 1, "`{}` is one column", o.name);
    }
    for c in CHANNELS.iter().filter(|c| c.outputs.sweep) {
        assert!(OUTPUTS_OF_SWEEP.iter().any(|o| matches!(o.source, Source::Trim(s) | Source::HubAmplitude(s) if s == c)), "`{}` is not a sweep column", c.name);
    }
    assert_eq!(mode_name("regressive lag 1"), "regressive_lag1");
}

/// Each group's channels carry the group's prefix, the inputs are named and computed as the
/// model's fields, the inflow channels as its states, in its order, and channels of one last
/// name (an input and its trimmed value, the rotor azimuth and a blade's) have one unit and
/// one sign.
#[test]
fn the_table_names_what_it_computes() {
    for c in &CHANNELS {
        assert!(c.name.starts_with(c.group.prefix()), "`{}`: prefix {}", c.name, c.group.prefix());
        match c.quantity {
            Quantity::Input(k) => assert_eq!(c.name, RotorInputs::FIELDS[k]),
            Quantity::Inflow(k) => assert_eq!(c.leaf(), INFLOW_STATES[k]),
            _ => {}
        }
        for other in CHANNELS.iter().filter(|o| o.leaf() == c.leaf()) {
            assert_eq!((other.unit, other.sign), (c.unit, c.sign), "`{}` and `{}`", c.name, other.name);
        }
    }
}

/// The log's schema of a topic: its field paths (as `flatten` names them, blade 0 for the
/// blades) with their descriptions.
fn schema_fields(schema: &Value, path: &str, out: &mut Vec<(String, String)>) {
    let join = |key: &str| if path.is_empty() { key.to_string() } else { format!("{path}.{key}") };
    match schema.get("type").and_then(Value::as_str) {
        Some("object") => schema["properties"].as_object().unwrap().iter().for_each(|(k, v)| schema_fields(v, &join(k), out)),
        Some("array") if path == "blade" => schema_fields(&schema["items"], "blade[0]", out),
        _ => out.push((path.to_string(), schema["description"].as_str().unwrap_or_default().to_string())),
    }
}

/// Every log channel of the table is a field of its topic's schema, described with its
/// documentation; every message field is in the schema (besides the table: the rotor speed,
/// and the per-mode and per-station arrays, the modal coordinates and the dynamic-stall
/// separation point and vortex lift).
#[test]
fn log_schemas_are_the_channel_table() {
    let blades = Blades { blade: vec![Default::default()] };
    let topics = [
        (TOPIC_INPUTS, Inputs::schema(), serde_json::to_value(Inputs::default()).unwrap()),
        (TOPIC_HUB_LOADS, HubLoads::schema(), serde_json::to_value(HubLoads::default()).unwrap()),
        (TOPIC_ROTOR, RotorState::schema(), serde_json::to_value(RotorState::default()).unwrap()),
        (TOPIC_BLADES, Blades::schema(), serde_json::to_value(blades).unwrap()),
    ];
    for (topic, schema, message) in topics {
        let mut fields = Vec::new();
        schema_fields(&schema, "", &mut fields);
        let channels: Vec<&Channel> = CHANNELS.iter().filter(|c| c.outputs.log && c.group.topic() == Some(topic)).collect();
        for c in &channels {
            let field = c.log_field(0);
            let described = fields.iter().find(|(f, _)| *f == field).unwrap_or_else(|| panic!("{topic}: no field `{field}` ({fields:?})"));
            assert_eq!(described.1, c.documentation(), "{topic} `{field}`");
        }
        let arrays = |k: &str| ["modal", "separation", "cn_vortex"].iter().any(|a| k.contains(a));
        let mut keys: Vec<String> = flatten(&message).into_iter().map(|(k, _)| k).filter(|k| !arrays(k)).collect();
        let mut expected: Vec<String> = fields.iter().map(|(f, _)| f.clone()).filter(|f| !arrays(f)).collect();
        keys.sort();
        expected.sort();
        assert_eq!(keys, expected, "{topic}: the message's fields are the schema's");
        let extra: Vec<&String> = expected.iter().filter(|f| !channels.iter().any(|c| c.log_field(0) == **f)).collect();
        assert!(extra.iter().all(|f| *f == "omega"), "{topic}: fields outside the table: {extra:?}");
    }
}

/// The Model Exchange state names of the inflow states and the azimuth are the rotor's.
#[test]
fn state_names_are_the_rotors() {
    let rotor = Rotor::new(&Case::resolve("baseline").unwrap(), &SimOptions { modes: 2, ..SimOptions::default() }).unwrap();
    let names = rotor.state_names();
    let tail = &names[names.len() - 4..];
    let slots: Vec<String> = (STATE_SLOTS - 4..STATE_SLOTS).map(|slot| state_slot(slot).0).collect();
    assert_eq!(slots, tail.iter().map(|n| format!("state.{n}")).collect::<Vec<_>>());
}

/// The choice parameters offer the option enums' codes, and each code set gives its enum.
#[test]
fn choice_parameters_are_the_option_tables() {
    assert_eq!(MODE, Start::CODES);
    assert_eq!(AERO, AeroModel::CODES);
    assert_eq!(INFLOW, InflowModel::CODES);
    assert_eq!(SECTION_ANALYSIS[0], ("case", 0), "code 0 keeps each section's own analysis");
    assert_eq!(&SECTION_ANALYSIS[1..], SectionMethod::CODES);
    for v in PARAMETERS.iter() {
        if let Kind::Choice { start, choices } = v.kind {
            assert!(choices.iter().any(|(name, _)| *name == start), "`{}`: start `{start}` is a choice", v.name);
        }
    }
    for inflow in InflowModel::ALL {
        for aero in AeroModel::ALL {
            let mut m = Instance::new(Interface::CoSimulation, None);
            m.set_integer(vr::INFLOW, inflow.fmu_code()).unwrap();
            m.set_integer(vr::AERO, aero.fmu_code()).unwrap();
            let options = m.parameters().sim_options().unwrap();
            assert_eq!((options.inflow, options.aero), (inflow, aero));
        }
    }
    for start in Start::ALL {
        let mut m = Instance::new(Interface::CoSimulation, None);
        m.set_integer(vr::MODE, start.fmu_code()).unwrap();
        assert_eq!(m.parameters().mode().unwrap(), start);
    }
    for method in SectionMethod::ALL {
        let mut m = Instance::new(Interface::CoSimulation, None);
        m.set_integer(vr::SECTION_ANALYSIS, method.fmu_code()).unwrap();
        let case = m.parameters().case(None).unwrap();
        let box_methods: Vec<SectionMethod> = case
            .sections
            .values()
            .filter_map(|s| match s {
                flexrotor::case::SectionSpec::Box { analysis, .. } => Some(*analysis),
                _ => None,
            })
            .collect();
        assert!(!box_methods.is_empty() && box_methods.iter().all(|&a| a == method), "section_analysis = {}: {box_methods:?}", method.fmu_code());
    }
    let error = Instance::new(Interface::CoSimulation, None).set_integer(vr::INFLOW, 4).unwrap_err().message;
    assert!(error.contains("`inflow` = 4") && error.contains("3 = frozen"), "{error}");
}

/// The value reference of FMU variable `name`.
fn vr_of(name: &str) -> u32 {
    common().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no FMU variable `{name}`")).vr
}

/// One logged run of the FMU (Co-Simulation, a log sample at every communication point) and
/// the library's rotor marched alongside with the same options and inputs: at every
/// communication point each output channel has the same value in the FMU and in the log; the
/// tip lag is -v of the model (+ lagging back), and the inflow harmonics are the model's
/// states of their names.
fn fmu_and_log_agree(theta0: f64, theta1s: f64, airspeed: f64, inflow: InflowModel, dir: &str) {
    let log_file = scratch(dir).join("run.mcap");
    let mut m = Instance::new(Interface::CoSimulation, None);
    m.set_integer(vr::N_MODES, 2).unwrap();
    m.set_integer(vr::INFLOW, inflow.fmu_code()).unwrap();
    m.set_real(vr::AZIMUTH_STEP, 5f64.to_radians()).unwrap();
    m.set_string(vr::LOG_FILE, log_file.to_str().unwrap()).unwrap();
    for (name, value) in [("theta0", theta0), ("theta1s", theta1s), ("airspeed", airspeed)] {
        m.set_real(vr_of(name), value).unwrap();
    }
    m.setup_experiment(0.0).unwrap();
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();

    let options = SimOptions { modes: 2, inflow, azimuth_step: 5f64.to_radians(), ..SimOptions::default() };
    let mut rotor = Rotor::new(&Case::resolve("baseline").unwrap(), &options).unwrap();
    let inputs: Vec<f64> = (0..RotorInputs::FIELDS.len() as u32).map(|i| m.real(vr::FIRST_INPUT + i).unwrap()).collect();
    rotor.set_inputs(&RotorInputs::from_array(inputs.try_into().unwrap())).unwrap();
    let names = rotor.state_names();
    let state = |rotor: &Rotor, name: &str| rotor.state()[names.iter().position(|n| n == name).unwrap()];

    let steps = 12;
    let mut fmu: Vec<Vec<f64>> = Vec::new();
    for k in 0..=steps {
        if k > 0 {
            let t = m.time();
            m.do_step(t, 0.007).unwrap();
            rotor.advance(0.007).unwrap();
        }
        fmu.push(OUTPUTS.iter().map(|c| m.real(vr_of(c.name)).unwrap()).collect());
        let o = rotor.outputs();
        let value = |name: &str| fmu[k][OUTPUTS.iter().position(|c| c.name == name).unwrap()];
        assert_eq!(value("blade1.tip_lag"), -o.tip[0].lag, "step {k}: the FMU's tip lag is -v");
        for (k_state, name) in INFLOW_STATES.iter().enumerate() {
            assert_eq!(value(&format!("inflow.{name}")), state(&rotor, name), "step {k}: inflow state {k_state} `{name}`");
        }
    }
    m.terminate().unwrap();

    let log = RunLog::open(&log_file).unwrap();
    let messages = |topic: &str| -> Vec<Value> { log.iter().map(Result::unwrap).filter(|l| l.topic == topic).map(|l| l.value).collect() };
    let (hub, rotor_topic, blades, inputs) = (messages(TOPIC_HUB_LOADS), messages(TOPIC_ROTOR), messages(TOPIC_BLADES), messages(TOPIC_INPUTS));
    assert_eq!((hub.len(), rotor_topic.len(), blades.len()), (steps + 1, steps + 1, steps + 1), "one sample per communication point");
    for (k, outputs) in fmu.iter().enumerate() {
        for (c, fmu_value) in OUTPUTS.iter().zip(outputs) {
            // The rotor azimuth is logged as blade 1's, the rotor speed as the inputs' `omega`;
            // the polar inertia, a constant, is not logged.
            let (message, field) = match (c.group.topic(), c.quantity) {
                (Some(TOPIC_HUB_LOADS), _) => (&hub[k], c.log_field(0)),
                (Some(TOPIC_ROTOR), _) if c.outputs.log => (&rotor_topic[k], c.log_field(0)),
                (_, Quantity::RotorSpeed) => (&inputs[k], "omega".to_string()),
                (_, Quantity::PolarInertia) => continue,
                (Some(TOPIC_BLADES), _) => (&blades[k], c.log_field(0)),
                (Some(TOPIC_ROTOR), _) => (&blades[k], "blade[0].azimuth".to_string()),
                _ => continue,
            };
            let logged = flatten(message).into_iter().find(|(f, _)| *f == field).map(|(_, v)| v);
            assert_eq!(logged, Some(flexrotor::log::FlatValue::Number(*fmu_value)), "sample {k}: `{}` vs log `{field}`", c.name);
        }
    }
    assert!(fmu.iter().any(|o| o[OUTPUTS.iter().position(|c| c.group == Group::Blade && c.quantity == Quantity::TipLag).unwrap()] != 0.0), "the tip lags");
}

#[test]
fn fmu_and_log_agree_on_every_output_with_pitt_peters_inflow() {
    for (k, (theta0, theta1s, airspeed)) in [(0.15, 0.0, 30.0), (0.10, -0.05, 60.0), (0.20, 0.03, 0.0)].into_iter().enumerate() {
        fmu_and_log_agree(theta0, theta1s, airspeed, InflowModel::PittPeters, &format!("pitt_peters_{k}"));
    }
}

#[test]
fn fmu_and_log_agree_on_every_output_with_drees_and_frozen_inflow() {
    fmu_and_log_agree(0.15, -0.02, 40.0, InflowModel::Drees, "drees");
    fmu_and_log_agree(0.15, -0.02, 40.0, InflowModel::Frozen, "frozen");
}
