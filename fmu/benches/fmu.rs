//! One 10 ms communication step of the paper's rotor at 40 m/s with cyclic (8 modes, the
//! default 2.5 deg azimuth step, Pitt-Peters inflow), single thread: through the library's
//! `Rotor::advance` and through the FMU instance (`do_step` plus reading every output, as a
//! co-simulation master does). Simulated seconds per wall second = 0.01 s / the time per
//! iteration. scripts/fmpy_example.py --benchmark measures the same through fmpy.

use criterion::{Criterion, criterion_group, criterion_main};
use flexrotor::case::Case;
use flexrotor::sim::{Rotor, RotorInputs, SimOptions};
use flexrotor_fmu::instance::{Instance, Interface};
use flexrotor_fmu::variables::{OUTPUTS, vr};

const STEP: f64 = 0.01;

fn communication_step(c: &mut Criterion) {
    let case = Case::resolve("baseline").unwrap();
    let mut rotor = Rotor::new(&case, &SimOptions::default()).unwrap();
    rotor.set_inputs(&RotorInputs { theta0: 0.14, theta1s: -0.05, airspeed: 40.0, ..RotorInputs::default() }).unwrap();
    let mut fmu = Instance::new(Interface::CoSimulation, None);
    for (input, value) in [(0, 0.14), (2, -0.05), (5, 40.0)] {
        fmu.set_real(vr::FIRST_INPUT + input, value).unwrap();
    }
    fmu.setup_experiment(0.0).unwrap();
    fmu.enter_initialization().unwrap();
    fmu.exit_initialization().unwrap();

    let mut group = c.benchmark_group("fmu");
    group.sample_size(20);
    group.bench_function("library Rotor::advance, 10 ms, 8 modes, 2.5 deg", |b| b.iter(|| rotor.advance(STEP).unwrap()));
    group.bench_function("FMU instance do_step + outputs, 10 ms, 8 modes, 2.5 deg", |b| {
        b.iter(|| {
            let t = fmu.time();
            fmu.do_step(t, STEP).unwrap();
            (0..OUTPUTS.len() as u32).map(|k| fmu.real(vr::FIRST_OUTPUT + k).unwrap()).sum::<f64>()
        })
    });
    group.finish();
}

criterion_group!(benches, communication_step);
criterion_main!(benches);
