//! Writing and reading a run log: one step is the four channels of a four-bladed rotor and
//! its five frames (9 messages), as a time-marching run logs them.

use std::io::Cursor;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use flexrotor::log::*;

const STEPS: usize = 1000;

fn log_run(steps: usize) -> Vec<u8> {
    let info = RunInfo::new("bench", "name = \"bench\"\n");
    let mut logger = RunLogger::new(Cursor::new(Vec::new()), "bench.mcap", &info, LogOptions::default()).unwrap();
    let blade = |psi: f64| BladeState { azimuth: psi, tip_flap: 0.1 * psi.cos(), tip_lag: 0.01, tip_twist: -0.01, modal: vec![psi.sin(); 8] };
    for k in 0..steps {
        let t = k as f64 * 0.0025;
        let azimuths: Vec<f64> = (0..4).map(|b| 40.0 * t + b as f64 * std::f64::consts::FRAC_PI_2).collect();
        let loads = HubLoads { fz: 2.0e4 + 300.0 * (160.0 * t).cos(), ..Default::default() };
        logger.log(TOPIC_INPUTS, t, &Inputs { rotor: flexrotor::sim::RotorInputs { theta0: 0.1, ..Default::default() }, omega: 40.0 }).unwrap();
        logger.log(TOPIC_HUB_LOADS, t, &loads).unwrap();
        logger.log(TOPIC_ROTOR, t, &RotorState { ct: 0.0065, ..Default::default() }).unwrap();
        logger.log(TOPIC_BLADES, t, &Blades { blade: azimuths.iter().map(|&p| blade(p)).collect() }).unwrap();
        logger.log_frames(t, &azimuths).unwrap();
    }
    logger.finish().unwrap().1.into_inner()
}

fn write_and_read(c: &mut Criterion) {
    let bytes = log_run(STEPS);
    eprintln!("{STEPS} steps, {} messages: {} bytes", STEPS * 9, bytes.len());
    let mut group = c.benchmark_group("log");
    group.throughput(Throughput::Elements((STEPS * 9) as u64));
    group.bench_function("write 1000 steps (9000 messages) to memory", |b| b.iter(|| log_run(STEPS)));
    group.bench_function("open and summarize", |b| b.iter(|| RunLog::from_bytes("bench.mcap", bytes.clone()).unwrap().summary()));
    group.finish();
}

criterion_group!(benches, write_and_read);
criterion_main!(benches);
