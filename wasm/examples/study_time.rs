//! Times the page's on-load work natively: the paper's 36 cases (3 slopes x 3 angles x 4
//! presets) through the adapter's own path ([`errant_wasm::native::run_scenario`]: parse, run,
//! summary JSON, flat trajectory), to set beside the browser's figure.
//!
//! `cargo run --release -p errant-wasm --example study_time`

use std::time::Instant;

use errant_core::paper::{ANGLES_DEG, SLOPES};
use errant_core::vehicle::PRESETS;
use errant_wasm::native::run_scenario;

fn main() {
    let mut cases = Vec::new();
    for preset in &PRESETS {
        for slope in SLOPES {
            for angle in ANGLES_DEG {
                cases.push(format!(
                    r#"{{"vehicle": {{"preset": "{}"}}, "median": {{"slope": {slope}}}, "encroachment": {{"angle_deg": {angle}}}}}"#,
                    preset.name
                ));
            }
        }
    }
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let t0 = Instant::now();
        let mut samples = 0;
        for case in &cases {
            match run_scenario(case.as_bytes()) {
                Ok(out) => samples += out.samples,
                Err(e) => eprintln!("{case}: {e}"),
            }
        }
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        best = best.min(ms);
        println!("{} runs, {samples} samples: {ms:.1} ms", cases.len());
    }
    println!("best of 3: {best:.1} ms");
}
