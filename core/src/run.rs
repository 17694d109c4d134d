//! A run: the vehicle from the median edge until something ends it, stepped at the scenario's
//! fixed step, with the stop conditions checked after every step.
//!
//! This is the pre-collision stage (`model.md` section 1). It ends with
//!
//! - [`End::BarrierContact`]: the right-front wheel centre reaches the barrier face, the paper's
//!   assumption 2 (the wheel centre, not the tyre's side or the bumper: the paper puts the
//!   impulse's point of application there). The step that crosses the face is redone with the
//!   fraction of dt that ends on it (found by linear interpolation of the wheel centre's y), so
//!   the contact state is an integrator state at the crossing, to within a micrometre;
//! - [`End::ExitedMedian`]: the CG, having entered the median, is beyond either edge;
//! - [`End::Stopped`]: the CG's speed has stayed under [`STOPPED_SPEED_MPS`] for
//!   [`STOPPED_TIME_S`];
//! - [`End::Rollover`]: |roll| exceeds 90 deg;
//! - [`End::TimeLimit`]: the scenario's `max_time_s` is reached.
//!
//! Samples ([`Sample`]) go to the caller's closure at every `sample_interval_s` from t = 0, and
//! once more at the end if the end falls between two; [`Trajectory`] keeps them in a
//! fixed-capacity buffer.

use glam::DVec3;

use crate::error::Error;
use crate::math;
use crate::model::{body, Model, State, FR};
use crate::scenario::Scenario;
use crate::terrain::Terrain;

/// Speed under which the vehicle counts as stopped, m/s.
pub const STOPPED_SPEED_MPS: f64 = 0.1;
/// How long the speed must stay under [`STOPPED_SPEED_MPS`], s.
pub const STOPPED_TIME_S: f64 = 1.0;
/// Roll beyond which the vehicle has rolled over, deg.
pub const ROLLOVER_DEG: f64 = 90.0;

/// Why a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum End {
    /// The right-front wheel centre reached the barrier face.
    BarrierContact,
    /// The CG left the median over either edge.
    ExitedMedian,
    /// The vehicle came to rest.
    Stopped,
    /// |roll| passed 90 deg.
    Rollover,
    /// The scenario's time bound was reached.
    TimeLimit,
}

impl End {
    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            End::BarrierContact => "barrier_contact",
            End::ExitedMedian => "exited_median",
            End::Stopped => "stopped",
            End::Rollover => "rollover",
            End::TimeLimit => "time_limit",
        }
    }
}

/// One trajectory sample. Fields in this order are the trajectory's columns.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time from the edge, s.
    pub t_s: f64,
    /// CG x (earth), m.
    pub x_m: f64,
    /// CG y (earth), m.
    pub y_m: f64,
    /// CG z (earth), m.
    pub z_m: f64,
    /// Roll, deg (+ right side down).
    pub roll_deg: f64,
    /// Pitch, deg (+ nose down).
    pub pitch_deg: f64,
    /// Heading psi, deg (+ counter-clockwise from earth x).
    pub heading_deg: f64,
    /// CG speed, m/s.
    pub speed_mps: f64,
}

impl Sample {
    /// The sample of `state` at time `t_s`.
    pub fn of(state: &State, t_s: f64) -> Sample {
        let p = state.position_m();
        let (roll, pitch, yaw) = body::euler_angles(state.orientation());
        Sample {
            t_s,
            x_m: p.x,
            y_m: p.y,
            z_m: p.z,
            roll_deg: math::rad_to_deg(roll),
            pitch_deg: math::rad_to_deg(pitch),
            heading_deg: math::rad_to_deg(yaw),
            speed_mps: state.velocity_mps().length(),
        }
    }
}

/// The vehicle at barrier contact, in the terms the impact stage and Table 1 use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Time from the edge, s.
    pub time_s: f64,
    /// CG x, m.
    pub x_m: f64,
    /// CG y, m.
    pub y_m: f64,
    /// Heading psi, deg.
    pub heading_deg: f64,
    /// CG speed, m/s.
    pub speed_mps: f64,
    /// CG velocity (earth) [vx, vy], m/s.
    pub velocity_mps: [f64; 2],
    /// Velocity along the vehicle's X axis, V_X, m/s.
    pub forward_speed_mps: f64,
    /// Yaw rate about earth z, rad/s.
    pub yaw_rate_radps: f64,
    /// Roll, deg.
    pub roll_deg: f64,
    /// Pitch, deg.
    pub pitch_deg: f64,
    /// Road-wheel steer angle, deg.
    pub steer_deg: f64,
    /// The whole state at contact.
    pub state: State,
}

impl Contact {
    fn of(state: &State, time_s: f64) -> Contact {
        let s = Sample::of(state, time_s);
        let q = state.orientation();
        let v = state.velocity_mps();
        let forward = (q * DVec3::X).dot(v);
        let yaw_rate = (q * state.angular_velocity_radps()).z;
        Contact {
            time_s,
            x_m: s.x_m,
            y_m: s.y_m,
            heading_deg: s.heading_deg,
            speed_mps: s.speed_mps,
            velocity_mps: [v.x, v.y],
            forward_speed_mps: forward,
            yaw_rate_radps: yaw_rate,
            roll_deg: s.roll_deg,
            pitch_deg: s.pitch_deg,
            steer_deg: math::rad_to_deg(state.steer_rad()),
            state: *state,
        }
    }
}

/// How a pre-collision run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreCollision {
    /// Why it ended.
    pub end: End,
    /// The vehicle at barrier contact, if that is how it ended.
    pub contact: Option<Contact>,
    /// The vehicle at the edge (t = 0).
    pub start: Sample,
    /// The last state, and its time.
    pub last: State,
    /// Time of the last state, s.
    pub end_time_s: f64,
    /// Steps taken (the contact's partial step counted as one).
    pub steps: u32,
}

/// The three Table 1 figures that the pre-collision stage alone decides (`model.md` section 5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApproachFigures {
    /// Increase rate of the yaw angle's magnitude, (theta1 - alpha) / alpha, theta1 = |psi| at
    /// contact.
    pub yaw_increase_rate: f64,
    /// Change rate of the longitudinal speed, (V_X at contact - v0) / v0.
    pub longitudinal_speed_change_rate: f64,
    /// Roll at contact less roll at the edge, deg.
    pub roll_change_deg: f64,
}

impl PreCollision {
    /// The Table 1 figures of a run that reached the barrier (`None` otherwise), against the
    /// encroachment of `scenario` (the one it ran).
    pub fn approach_figures(&self, scenario: &Scenario) -> Option<ApproachFigures> {
        let c = self.contact.as_ref()?;
        let alpha = scenario.encroachment.angle_deg;
        let v0 = scenario.encroachment.speed_mps();
        Some(ApproachFigures {
            yaw_increase_rate: (math::abs(c.heading_deg) - alpha) / alpha,
            longitudinal_speed_change_rate: (c.forward_speed_mps - v0) / v0,
            roll_change_deg: c.roll_deg - self.start.roll_deg,
        })
    }
}

/// Runs the pre-collision stage of `scenario`, handing every sample to `on_sample`.
///
/// Errors: the scenario's own ([`Scenario::validate`]), a step too large for the vehicle's
/// fastest mode (on `solver.dt_s`), and a non-finite state (naming the step).
pub fn pre_collision<F: FnMut(&Sample)>(
    scenario: &Scenario,
    mut on_sample: F,
) -> Result<PreCollision, Error> {
    scenario.validate()?;
    let terrain = Terrain::new(&scenario.median)?;
    let model = Model::new(&scenario.vehicle, &terrain, scenario.controls.steering);
    let solver = scenario.solver;
    model.check_step(solver.dt_s)?;
    let mut state = model.start_state(
        scenario.encroachment.speed_mps(),
        scenario.encroachment.heading_rad(),
    );
    let start = Sample::of(&state, 0.0);
    on_sample(&start);

    let dt = solver.dt_s;
    let per_sample = solver.steps_per_sample();
    let max_steps = solver.max_steps();
    let barrier = terrain.barrier_y_m();
    let stopped_steps = math::ceil(STOPPED_TIME_S / dt - 1e-9) as u32;
    let mut slow_steps = 0u32;
    let mut entered = false;
    let mut step = 0u32;
    let mut t = 0.0;
    let mut contact = None;
    let end = loop {
        if step >= max_steps {
            break End::TimeLimit;
        }
        let before = state;
        let rf_before = model.wheel_centre_m(&state, FR).y;
        model.step(&mut state, dt, step + 1)?;
        step += 1;
        t = step as f64 * dt;
        if let Some(face) = barrier {
            let rf = model.wheel_centre_m(&state, FR).y;
            if rf_before > face && rf <= face {
                let fraction = ((rf_before - face) / (rf_before - rf)).clamp(0.0, 1.0);
                state = before;
                let partial = fraction * dt;
                if partial > 0.0 {
                    model.step(&mut state, partial, step)?;
                }
                t = (step - 1) as f64 * dt + partial;
                contact = Some(Contact::of(&state, t));
                break End::BarrierContact;
            }
        }
        let sample = Sample::of(&state, t);
        if step.is_multiple_of(per_sample) {
            on_sample(&sample);
        }
        if math::abs(sample.roll_deg) > ROLLOVER_DEG {
            break End::Rollover;
        }
        let inside = terrain.is_within_median(sample.y_m);
        if inside {
            entered = true;
        } else if entered {
            break End::ExitedMedian;
        }
        if sample.speed_mps < STOPPED_SPEED_MPS {
            slow_steps += 1;
            if slow_steps >= stopped_steps {
                break End::Stopped;
            }
        } else {
            slow_steps = 0;
        }
    };
    let on_grid = end != End::BarrierContact && step.is_multiple_of(per_sample);
    if !on_grid && step > 0 {
        on_sample(&Sample::of(&state, t));
    }
    Ok(PreCollision {
        end,
        contact,
        start,
        last: state,
        end_time_s: t,
        steps: step,
    })
}

/// Runs the pre-collision stage of `scenario` into `trajectory`: every sample offered to it,
/// and the run's last one kept whatever thinning dropped (see [`Trajectory`]).
pub fn record<const CAP: usize>(
    scenario: &Scenario,
    trajectory: &mut Trajectory<CAP>,
) -> Result<PreCollision, Error> {
    let mut last = None;
    let result = pre_collision(scenario, |s| {
        trajectory.push(s);
        last = Some(*s);
    })?;
    if let Some(s) = last {
        trajectory.finish(&s);
    }
    Ok(result)
}

/// Samples in a fixed-capacity buffer of `CAP`. When it is full, every other sample is dropped
/// and the stride doubles (so the kept samples stay evenly spaced, at twice the interval); the
/// final sample of a run is always kept ([`Trajectory::finish`]).
#[derive(Debug, Clone)]
pub struct Trajectory<const CAP: usize> {
    samples: heapless::Vec<Sample, CAP>,
    stride: u32,
    seen: u32,
}

impl<const CAP: usize> Default for Trajectory<CAP> {
    fn default() -> Self {
        Trajectory {
            samples: heapless::Vec::new(),
            stride: 1,
            seen: 0,
        }
    }
}

impl<const CAP: usize> Trajectory<CAP> {
    /// An empty trajectory.
    pub fn new() -> Self {
        Self::default()
    }

    /// Offers the next sample on the sample grid.
    pub fn push(&mut self, s: &Sample) {
        let n = self.seen;
        self.seen = self.seen.wrapping_add(1);
        if !n.is_multiple_of(self.stride) {
            return;
        }
        if self.samples.is_full() {
            self.thin();
            if !n.is_multiple_of(self.stride) {
                return;
            }
        }
        let _ = self.samples.push(*s);
    }

    /// Appends the run's last sample if it is not already the last one kept.
    pub fn finish(&mut self, s: &Sample) {
        if self.samples.last() == Some(s) {
            return;
        }
        if self.samples.is_full() {
            self.thin();
        }
        let _ = self.samples.push(*s);
    }

    /// The samples kept.
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    /// Samples of the grid between two kept ones (1 until the buffer first fills).
    pub fn stride(&self) -> u32 {
        self.stride
    }

    fn thin(&mut self) {
        let mut kept = 0;
        for i in (0..self.samples.len()).step_by(2) {
            self.samples[kept] = self.samples[i];
            kept += 1;
        }
        self.samples.truncate(kept);
        self.stride = self.stride.saturating_mul(2);
    }
}
