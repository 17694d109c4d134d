//! The paper end to end: one whole run (the paper's default case: C-class, 1:6, 60 km/h,
//! 10 deg, to its barrier re-contact) and the whole 36-run study, next to the paper's "under
//! 30 s per run" of CarSim and MATLAB.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use errant_core::run;
use errant_core::scenario::Scenario;
use errant_core::study;

fn bench_pipeline(c: &mut Criterion) {
    let scenario = Scenario::paper_default();
    let mut group = c.benchmark_group("pipeline");
    group.sample_size(20);
    group.bench_function("run_default", |b| {
        b.iter(|| run::run(black_box(&scenario), |_| {}).unwrap())
    });
    group.sample_size(10);
    group.bench_function("study_36_runs", |b| {
        b.iter(|| {
            study::run_study(|_, r| {
                black_box(r);
            })
            .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, bench_pipeline);
criterion_main!(benches);
