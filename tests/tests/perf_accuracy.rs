//! The step's accuracy (`docs/performance.md`, "Accuracy"): the paper's 36 runs under the
//! paper's reading at the default step against a reference at dt = 0.125 ms, itself checked
//! against 0.25 ms (a scenario's step is at least 0.1 ms, so not against 0.0625 ms: for RK4 the
//! reference's own error is about |x(0.25 ms) - x(0.125 ms)| / 15, its Richardson estimate). Each run's contact state within 1 cm (CG and contact point), 0.1 deg
//! (heading, roll, pitch, steer), 0.01 m/s (speed, velocity, forward speed) and 0.1 deg/s (yaw
//! rate); the Table 1 figures (yaw increase rate, longitudinal speed change rate, roll change,
//! energy loss ratio, mu/mu0) and the Table 2 one (the largest lateral displacement, both
//! readings) within 1 % of the reference, or within the reference's own error
//! |x(0.25 ms) - x(0.125 ms)| / 15 where that is wider; every end and verdict the same. The
//! reference's contact state must itself be within the bounds above of the 0.25 ms run.
//!
//! About a minute in the ci profile on 2 cores:
//! `cargo test --profile ci -p errant-tests --test perf_accuracy -- --nocapture`.
//! `ERRANT_PERF_DT=0.002` checks another step instead of the default (bypassing nothing: the
//! step must pass the model's step check), and prints the figures.

use errant_core::run::{self, RunResult};
use errant_core::scenario::{ContactModel, Scenario};
use errant_core::study;

const REFERENCE_DT_S: f64 = 0.000125;
/// The coarser run that checks the reference (twice its step).
const CHECK_DT_S: f64 = 0.00025;

fn run_at(case: &study::StudyCase, dt_s: f64) -> RunResult {
    let mut s: Scenario = case.scenario();
    s.post.contact = ContactModel::Paper;
    s.solver.dt_s = dt_s;
    run::run(&s, |_| {}).unwrap_or_else(|e| panic!("{case:?} at dt {dt_s}: {e}"))
}

/// The runs of every case at each step, on two threads.
fn runs_at(dts: &[f64]) -> Vec<Vec<RunResult>> {
    let cases = study::cases();
    let mut out: Vec<Vec<Option<RunResult>>> = vec![vec![None; cases.len()]; dts.len()];
    let jobs: Vec<(usize, usize)> = (0..dts.len())
        .flat_map(|d| (0..cases.len()).map(move |c| (d, c)))
        .collect();
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get().min(4));
    let results: Vec<Vec<(usize, usize, RunResult)>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let jobs = &jobs;
                let cases = &cases;
                scope.spawn(move || {
                    jobs.iter()
                        .skip(t)
                        .step_by(threads)
                        .map(|&(d, c)| (d, c, run_at(&cases[c], dts[d])))
                        .collect()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (d, c, r) in results.into_iter().flatten() {
        out[d][c] = Some(r);
    }
    out.into_iter()
        .map(|v| v.into_iter().map(Option::unwrap).collect())
        .collect()
}

/// One compared quantity: its worst deviation over the runs against its tolerance.
struct Figure {
    name: &'static str,
    unit: &'static str,
    worst: f64,
    worst_allowed: f64,
    worst_ratio: f64,
    fails: Vec<String>,
}

impl Figure {
    fn new(name: &'static str, unit: &'static str) -> Figure {
        Figure {
            name,
            unit,
            worst: 0.0,
            worst_allowed: 0.0,
            worst_ratio: 0.0,
            fails: Vec::new(),
        }
    }

    fn check(&mut self, run: &str, got: f64, want: f64, allowed: f64) {
        let dev = (got - want).abs();
        let ratio = if allowed > 0.0 {
            dev / allowed
        } else if dev == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
        if ratio > self.worst_ratio || (self.worst_ratio == 0.0 && dev > self.worst) {
            self.worst = dev;
            self.worst_allowed = allowed;
            self.worst_ratio = ratio;
        }
        if dev.is_nan() || ratio > 1.0 {
            self.fails
                .push(format!("{run}: {got} against {want} (allowed {allowed})"));
        }
    }
}

/// 1 % of the reference, or its own error (Richardson: the 0.25 ms run's difference over
/// 2^4 - 1) where that is wider.
fn relative(x_ref: f64, x_coarse: f64) -> f64 {
    (0.01 * x_ref.abs()).max((x_ref - x_coarse).abs() / 15.0)
}

#[test]
fn default_step_matches_the_converged_reference() {
    let dt: f64 = std::env::var("ERRANT_PERF_DT")
        .ok()
        .map(|v| v.parse().expect("ERRANT_PERF_DT: a step in s"))
        .unwrap_or(Scenario::paper_default().solver.dt_s);
    let runs = runs_at(&[dt, REFERENCE_DT_S, CHECK_DT_S]);
    let (got, reference, half) = (&runs[0], &runs[1], &runs[2]);
    let cases = study::cases();

    let mut figures = [
        Figure::new("contact CG and point x, y", "m"),
        Figure::new("contact heading, roll, pitch, steer", "deg"),
        Figure::new("contact speed, velocity, forward speed", "m/s"),
        Figure::new("contact yaw rate", "deg/s"),
        Figure::new("contact time", "s"),
        Figure::new("Table 1 yaw increase rate", "1"),
        Figure::new("Table 1 longitudinal speed change rate", "1"),
        Figure::new("Table 1 roll change", "deg"),
        Figure::new("Table 1 energy loss ratio", "1"),
        Figure::new("Table 1 mu/mu0", "1"),
        Figure::new("Table 2 max lateral displacement", "m"),
        Figure::new("Table 2 max distance from barrier", "m"),
    ];
    // The reference's own convergence, 0.125 ms against 0.25 ms, within the contact state's
    // bounds (else the comparison would mean nothing).
    let mut converged = [
        Figure::new("reference: contact x, y", "m"),
        Figure::new("reference: contact angles", "deg"),
        Figure::new("reference: contact speeds", "m/s"),
    ];
    let mut ends = Vec::new();
    for (k, case) in cases.iter().enumerate() {
        let name = format!(
            "{} 1:{} {} deg",
            case.preset.name, case.slope, case.angle_deg
        );
        let (g, r, h) = (&got[k], &reference[k], &half[k]);
        if g.end != r.end
            || g.verdict.contained != r.verdict.contained
            || g.verdict.edge != r.verdict.edge
        {
            ends.push(format!(
                "{name}: end {} verdict {} against {} {}",
                g.end.name(),
                g.verdict.name(),
                r.end.name(),
                r.verdict.name()
            ));
        }
        assert_eq!(r.end, h.end, "{name}: the reference's end is not converged");
        let (Some(gc), Some(rc), Some(hc)) = (g.contact, r.contact, h.contact) else {
            assert!(
                g.contact.is_none() && r.contact.is_none(),
                "{name}: contact at one step only"
            );
            continue;
        };
        for (a, b, c) in [
            (gc.x_m, rc.x_m, hc.x_m),
            (gc.y_m, rc.y_m, hc.y_m),
            (gc.point_m[0], rc.point_m[0], hc.point_m[0]),
            (gc.point_m[1], rc.point_m[1], hc.point_m[1]),
        ] {
            figures[0].check(&name, a, b, 0.01);
            converged[0].check(&name, b, c, 0.01);
        }
        for (a, b, c) in [
            (gc.heading_deg, rc.heading_deg, hc.heading_deg),
            (gc.roll_deg, rc.roll_deg, hc.roll_deg),
            (gc.pitch_deg, rc.pitch_deg, hc.pitch_deg),
            (gc.steer_deg, rc.steer_deg, hc.steer_deg),
        ] {
            figures[1].check(&name, a, b, 0.1);
            converged[1].check(&name, b, c, 0.1);
        }
        for (a, b, c) in [
            (gc.speed_mps, rc.speed_mps, hc.speed_mps),
            (gc.velocity_mps[0], rc.velocity_mps[0], hc.velocity_mps[0]),
            (gc.velocity_mps[1], rc.velocity_mps[1], hc.velocity_mps[1]),
            (
                gc.forward_speed_mps,
                rc.forward_speed_mps,
                hc.forward_speed_mps,
            ),
        ] {
            figures[2].check(&name, a, b, 0.01);
            converged[2].check(&name, b, c, 0.01);
        }
        figures[3].check(
            &name,
            gc.yaw_rate_radps.to_degrees(),
            rc.yaw_rate_radps.to_degrees(),
            0.1,
        );
        // The contact time: as fine as the 1 cm of the position at the contact's speed.
        figures[4].check(&name, gc.time_s, rc.time_s, 0.01 / rc.speed_mps);
        let (gm, rm, hm) = (&g.metrics, &r.metrics, &h.metrics);
        let pairs = [
            (
                5,
                gm.yaw_increase_rate,
                rm.yaw_increase_rate,
                hm.yaw_increase_rate,
            ),
            (
                6,
                gm.longitudinal_speed_change_rate,
                rm.longitudinal_speed_change_rate,
                hm.longitudinal_speed_change_rate,
            ),
            (
                7,
                gm.roll_change_deg,
                rm.roll_change_deg,
                hm.roll_change_deg,
            ),
            (
                8,
                gm.energy_loss_ratio,
                rm.energy_loss_ratio,
                hm.energy_loss_ratio,
            ),
            (9, gm.mu_over_mu0, rm.mu_over_mu0, hm.mu_over_mu0),
            (
                10,
                gm.max_lateral_displacement_m,
                rm.max_lateral_displacement_m,
                hm.max_lateral_displacement_m,
            ),
            (
                11,
                gm.max_distance_from_barrier_m,
                rm.max_distance_from_barrier_m,
                hm.max_distance_from_barrier_m,
            ),
        ];
        for (i, a, b, c) in pairs {
            match (a, b, c) {
                (Some(a), Some(b), Some(c)) => figures[i].check(&name, a, b, relative(b, c)),
                (None, None, _) => {}
                _ => panic!("{name}: {} present at one step only", figures[i].name),
            }
        }
    }
    println!(
        "dt = {} ms against {} ms (the reference checked against {} ms):",
        dt * 1e3,
        REFERENCE_DT_S * 1e3,
        CHECK_DT_S * 1e3
    );
    for f in converged.iter().chain(&figures) {
        println!(
            "  {:44} worst {:.3e} {} (allowed there {:.3e}; {:.1} % of it)",
            f.name,
            f.worst,
            f.unit,
            f.worst_allowed,
            100.0 * f.worst_ratio
        );
    }
    for f in &converged {
        assert!(f.fails.is_empty(), "{}: {:?}", f.name, f.fails);
    }
    assert!(ends.is_empty(), "ends or verdicts changed: {ends:?}");
    for f in &figures {
        assert!(f.fails.is_empty(), "{}: {:?}", f.name, f.fails);
    }
}
