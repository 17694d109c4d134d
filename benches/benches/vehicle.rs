//! The vehicle model: one integrator step (four RK4 stages, four tyre-model calls each,
//! `Model::TYRE_CALLS_PER_STEP`), and one whole pre-collision run of the paper's default case
//! (C-class, 1:6, 60 km/h, 10 deg, steering free: about 2870 steps to barrier contact).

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
