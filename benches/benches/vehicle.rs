//! The vehicle model: one RK4 step of 1 ms (four stages, four tyre-model calls each,
//! `Model::TYRE_CALLS_PER_STEP`), one default step of 5 ms as a run takes it (`Model::advance`:
//! the substeps the state asks for, one at speed), and one whole pre-collision run of the
//! paper's default case (C-class, 1:6, 60 km/h, 10 deg, steering free: 2.7 s to barrier contact,
//! 543 steps of 5 ms).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use errant_core::model::Model;
use errant_core::run;
use errant_core::scenario::Scenario;
use errant_core::terrain::Terrain;

fn bench_vehicle(c: &mut Criterion) {
    let scenario = Scenario::paper_default();
    let terrain = Terrain::new(&scenario.median).unwrap();
    let model = Model::new(&scenario.vehicle, &terrain, scenario.controls.steering);
    let start = model.start_state(
        scenario.encroachment.speed_mps(),
        scenario.encroachment.heading_rad(),
    );
    // Step from a state on the slope, one second in.
    let mut on_slope = start;
    for k in 0..1000 {
        model.step(&mut on_slope, 0.001, k + 1).unwrap();
    }
    c.bench_function("vehicle/step", |b| {
        b.iter(|| {
            let mut s = black_box(on_slope);
            model.step(&mut s, 0.001, 1).unwrap();
            s
        })
    });
    let plan = model.substep_plan();
    let dt = scenario.solver.dt_s;
    c.bench_function("vehicle/default_step", |b| {
        b.iter(|| {
            let mut s = black_box(on_slope);
            model.advance(&mut s, 1.0, 1.0 + dt, 1, &plan).unwrap();
            s
        })
    });
    c.bench_function("vehicle/derivative", |b| {
        let mut dx = [0.0; errant_core::model::STATE_LEN];
        b.iter(|| model.derivative(black_box(&on_slope.0), &mut dx))
    });
    let mut group = c.benchmark_group("vehicle");
    group.sample_size(20);
    group.bench_function("pre_collision_run", |b| {
        b.iter(|| run::pre_collision(black_box(&scenario), |_| {}).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench_vehicle);
criterion_main!(benches);
