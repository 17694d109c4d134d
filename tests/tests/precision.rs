//! Would single precision do? The drift of the paper's 36 runs to the barrier when the state is
//! held in f32 between steps (every number of the state rounded to the nearest f32 after each
//! step, the arithmetic inside a step left in f64), against the same runs in f64, at the time
//! the f64 run reaches the barrier. A build whose floats are all f32 (the Cortex-M4F's FPU is
//! single precision) rounds at least this much, so this is a lower bound on its drift: had it
//! been over the accuracy the step's choice is held to (`docs/performance.md`: 1 cm, 0.1 deg,
//! 0.01 m/s at the contact), no f32 build could hold that accuracy. It is not (measured at the
//! default 5 ms step: 0.1 mm, under 0.0001 deg, 0.00003 m/s at worst; 0.5 mm, 0.0002 deg,
//! 0.0002 m/s at the old 1 ms step, five times the roundings), so the storage of the state does
//! not rule f32 out; the rounding inside each derivative (the tyre's deflection a difference of
//! positions, the transcendentals) is what a real f32 build would add, and only such a build
//! can measure it.
//!
//! The harness is first held to the core's own run: the f64 loop here (the same model, the
//! same `Model::advance` calls, a whole step and its substeps) gives every 10 ms sample of `run::pre_collision` to the bit.
//! Run with `--nocapture` for the figures.

use errant_core::model::State;
use errant_core::run;
use errant_core::study;

/// The CG position, heading (deg) and speed of a state.
fn pose(s: &State) -> (glam::DVec3, f64, f64) {
    let f = s.orientation() * glam::DVec3::X;
    (
        s.position_m(),
        f.y.atan2(f.x).to_degrees(),
        s.velocity_mps().length(),
    )
}

#[test]
fn a_state_held_in_f32_stays_within_the_contact_accuracy() {
    let (mut worst_pos, mut worst_heading, mut worst_speed) = (0.0f64, 0.0f64, 0.0f64);
    let mut worst_case = String::new();
    for case in study::cases() {
        let scenario = case.scenario();
        let mut samples = Vec::new();
        let result = run::pre_collision(&scenario, |s| samples.push(*s)).unwrap();
        let contact = result.contact.expect("every study run reaches the barrier");
        let model = run::model(&scenario).unwrap();
        let plan = model.substep_plan();
        let dt = scenario.solver.dt_s;
        let start = model.start_state(
            scenario.encroachment.speed_mps(),
            scenario.encroachment.heading_rad(),
        );
        let (mut exact, mut single) = (start, start);
        let steps = (contact.time_s / dt).floor() as u32;
        let mut next_sample = samples.iter().skip(1).peekable();
        for k in 0..steps {
            // The run's own grid: to t_{k+1} = (k + 1) dt from t_k.
            let t = f64::from(k) * dt;
            model
                .advance(&mut exact, t, f64::from(k + 1) * dt, k + 1, &plan)
                .unwrap();
            model
                .advance(&mut single, t, f64::from(k + 1) * dt, k + 1, &plan)
                .unwrap();
            for x in single.0.iter_mut() {
                *x = f64::from(*x as f32);
            }
            if let Some(s) = next_sample.next_if(|s| s.t_s == f64::from(k + 1) * dt) {
                let p = exact.position_m();
                assert_eq!((p.x, p.y), (s.x_m, s.y_m), "{case:?} at {} s", s.t_s);
            }
        }
        let (pe, he, ve) = pose(&exact);
        let (ps, hs, vs) = pose(&single);
        let (dp, dh, dv) = ((ps - pe).length(), (hs - he).abs(), (vs - ve).abs());
        if dp > worst_pos {
            worst_case = format!(
                "{} 1:{} {} deg ({steps} steps)",
                case.preset.name, case.slope, case.angle_deg
            );
        }
        worst_pos = worst_pos.max(dp);
        worst_heading = worst_heading.max(dh);
        worst_speed = worst_speed.max(dv);
    }
    println!(
        "state held in f32, at the f64 run's contact, worst of 36: position {:.2} cm ({worst_case}), \
         heading {worst_heading:.4} deg, speed {worst_speed:.5} m/s",
        100.0 * worst_pos
    );
    assert!(worst_pos < 0.01, "position {worst_pos} m");
    assert!(worst_heading < 0.1, "heading {worst_heading} deg");
    assert!(worst_speed < 0.01, "speed {worst_speed} m/s");
}
