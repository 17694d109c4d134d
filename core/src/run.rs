//! A run: the three stages of the paper (`model.md` section 1) in one pure function of the
//! scenario, stepped at its fixed step, with the stop conditions and figures checked after every
//! step.
//!
//! 1. **Pre-collision**, from the median edge ([`crate::model::Model::start_state`]) until a
//!    contact point (the scenario's `post.contact_points`: the wheel centres, or the body's
//!    outline corners) reaches the barrier face y = barrier offset (`first_wheel` watches the
//!    wheel centres too, and after the impact only the one that touched). The step that crosses the
//!    face is redone with the fraction of its length that ends on it (the crossing found by
//!    linear interpolation of the point's y), so the contact state is an integrator state at
//!    the crossing, to within micrometres. With the wheel centres the first contact is the
//!    right-front wheel centre, the paper's assumption 2.
//! 2. **Collision**: [`crate::impact::barrier_impact`] on the contact state: the whole vehicle's
//!    mass and yaw inertia, its CG's planar velocity and yaw rate, its heading, and the touching
//!    point's offset from the whole vehicle's CG in vehicle axes (from the state, so the body's
//!    roll and the suspension's travel are in it). The impulse changes only the velocities: the
//!    whole vehicle's CG velocity becomes the solution's and its yaw rate about earth z the
//!    solution's, every point of the vehicle receiving the same rigid-body velocity change;
//!    positions, roll and pitch rates, suspension, wheel spins, steering and tread states carry
//!    over (assumptions 1 and 4, and the paper's "pitch and roll rates negligible").
//! 3. **Post-collision**, from the impact, controls still released, until an end.
//!
//! The ends ([`End`]): `exited_median` (the CG, having entered the median, beyond either edge),
//! `barrier_recontact` (a contact point reaches the face again, counted only after that point
//! has first moved [`RECONTACT_CLEARANCE_M`] or more away from it; with `solve_recontacts` it
//! is solved as a further impact and the run goes on, up to [`MAX_IMPACTS`]), `stopped` (speed
//! under [`STOPPED_SPEED_MPS`] for [`STOPPED_TIME_S`]), `rollover` (|roll| past
//! [`ROLLOVER_DEG`]) and `time_limit` (the scenario's `max_time_s`, for the whole run). A run of
//! the pre-collision stage alone ([`pre_collision`]) ends at the first contact with
//! `barrier_contact`.
//!
//! **Samples** ([`Sample`]) go to the caller's closure at t = 0 and every `sample_interval_s`
//! (the grid of the fixed step is kept across an impact: the step after it is shortened to
//! land back on the grid), plus two at each impact (the state just before, phase 0 or the phase
//! so far, and just after, phase 1) and one at the end if it falls between two. [`Trajectory`]
//! keeps them in a fixed-capacity buffer; [`crate::digest`] fingerprints them as they go.

use glam::{DVec2, DVec3};

use crate::digest::Digest;
use crate::error::Error;
use crate::impact::{self, BarrierCase, ImpactReport, ImpactVehicle, Restitution};
use crate::math;
use crate::model::{body, Model, State};
use crate::scenario::{ContactPoints, Scenario};
use crate::terrain::Terrain;

/// Speed under which the vehicle counts as stopped, m/s.
pub const STOPPED_SPEED_MPS: f64 = 0.1;
/// How long the speed must stay under [`STOPPED_SPEED_MPS`], s.
pub const STOPPED_TIME_S: f64 = 1.0;
/// Roll beyond which the vehicle has rolled over, deg.
pub const ROLLOVER_DEG: f64 = 90.0;
/// How far a contact point must first move away from the barrier face before its return counts
/// as a re-contact, m (`model.md` section 7).
pub const RECONTACT_CLEARANCE_M: f64 = 0.05;
/// The most impacts a run solves with `solve_recontacts`; the next re-contact ends it.
pub const MAX_IMPACTS: u32 = 16;

/// Why a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum End {
    /// A contact point reached the barrier face (the end of [`pre_collision`] alone).
    BarrierContact,
    /// The CG left the median over either edge.
    ExitedMedian,
    /// A contact point reached the barrier face again after the impact.
    BarrierRecontact,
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
            End::BarrierRecontact => "barrier_recontact",
            End::Stopped => "stopped",
            End::Rollover => "rollover",
            End::TimeLimit => "time_limit",
        }
    }

    /// A number for the digest (the order of the variants).
    fn code(self) -> f64 {
        match self {
            End::BarrierContact => 0.0,
            End::ExitedMedian => 1.0,
            End::BarrierRecontact => 2.0,
            End::Stopped => 3.0,
            End::Rollover => 4.0,
            End::TimeLimit => 5.0,
        }
    }
}

/// One trajectory sample. [`Sample::FIELDS`] names its fields in their order, the trajectory's
/// columns.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time from the edge, s.
    pub t_s: f64,
    /// Sprung-mass CG x (earth), m.
    pub x_m: f64,
    /// Sprung-mass CG y (earth), m.
    pub y_m: f64,
    /// Sprung-mass CG z (earth), m.
    pub z_m: f64,
    /// Roll, deg (+ right side down).
    pub roll_deg: f64,
    /// Pitch, deg (+ nose down).
    pub pitch_deg: f64,
    /// Heading psi, deg (+ counter-clockwise from earth x), in (-180, 180].
    pub heading_deg: f64,
    /// CG speed, m/s.
    pub speed_mps: f64,
    /// 0 before the first impact, 1 after.
    pub phase: u8,
}

impl Sample {
    /// The fields' names, in order.
    pub const FIELDS: [&'static str; 9] = [
        "t_s",
        "x_m",
        "y_m",
        "z_m",
        "roll_deg",
        "pitch_deg",
        "heading_deg",
        "speed_mps",
        "phase",
    ];

    /// The sample of `state` at time `t_s` in `phase`.
    pub fn of(state: &State, t_s: f64, phase: u8) -> Sample {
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
            phase,
        }
    }

    /// The fields as numbers, in the order of [`Sample::FIELDS`] (the phase as 0.0 or 1.0).
    pub fn values(&self) -> [f64; 9] {
        [
            self.t_s,
            self.x_m,
            self.y_m,
            self.z_m,
            self.roll_deg,
            self.pitch_deg,
            self.heading_deg,
            self.speed_mps,
            self.phase as f64,
        ]
    }
}

/// The vehicle at the first barrier contact, in the terms the impact stage and Table 1 use.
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
    /// Which contact point touched: 0 front left, 1 front right, 2 rear left, 3 rear right
    /// (wheel centres or the outline's corners).
    pub point: u8,
    /// The touching point (earth) [x, y], m.
    pub point_m: [f64; 2],
    /// The whole state at contact.
    pub state: State,
}

impl Contact {
    fn of(state: &State, time_s: f64, point: usize, at: DVec3) -> Contact {
        let s = Sample::of(state, time_s, 0);
        let q = state.orientation();
        let v = state.velocity_mps();
        Contact {
            time_s,
            x_m: s.x_m,
            y_m: s.y_m,
            heading_deg: s.heading_deg,
            speed_mps: s.speed_mps,
            velocity_mps: [v.x, v.y],
            forward_speed_mps: (q * DVec3::X).dot(v),
            yaw_rate_radps: (q * state.angular_velocity_radps()).z,
            roll_deg: s.roll_deg,
            pitch_deg: s.pitch_deg,
            steer_deg: math::rad_to_deg(state.steer_rad()),
            point: point as u8,
            point_m: [at.x, at.y],
            state: *state,
        }
    }
}

/// One solved impact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Impact {
    /// When, s.
    pub time_s: f64,
    /// Which contact point (as [`Contact::point`]).
    pub point: u8,
    /// The case solved (the vehicle's planar state at contact, the options).
    pub case: BarrierCase,
    /// The solution and the paper's checks.
    pub report: ImpactReport,
    /// The state just after the impulse.
    pub after: State,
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

impl ApproachFigures {
    fn of(contact: &Contact, start: &Sample, scenario: &Scenario) -> ApproachFigures {
        let alpha = scenario.encroachment.angle_deg;
        let v0 = scenario.encroachment.speed_mps();
        ApproachFigures {
            yaw_increase_rate: (math::abs(contact.heading_deg) - alpha) / alpha,
            longitudinal_speed_change_rate: (contact.forward_speed_mps - v0) / v0,
            roll_change_deg: contact.roll_deg - start.roll_deg,
        }
    }
}

/// The figures of a run (`null` in JSON when the run has none: no contact, no impact).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Metrics {
    /// Largest y_CG - y_CG at contact over the post-collision stage, m (the paper's "maximum
    /// lateral displacement" read from the CG's y at impact).
    pub max_lateral_displacement_m: Option<f64>,
    /// Largest distance of the CG from the barrier face over the post-collision stage, m (the
    /// other reading of Table 2).
    pub max_distance_from_barrier_m: Option<f64>,
    /// Table 1's yaw increase rate.
    pub yaw_increase_rate: Option<f64>,
    /// Table 1's change rate of longitudinal speed.
    pub longitudinal_speed_change_rate: Option<f64>,
    /// Table 1's change of roll angle, deg.
    pub roll_change_deg: Option<f64>,
    /// Table 1's rate of kinetic energy loss (first impact).
    pub energy_loss_ratio: Option<f64>,
    /// Table 1's mu / mu0 (first impact; absent also when mu0 is 0 or undefined).
    pub mu_over_mu0: Option<f64>,
}

/// Where a vehicle that left the median went.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Edge {
    /// Back over the entry edge, into its own carriageway.
    Entry,
    /// Over the far edge, into the opposing carriageway.
    Far,
}

impl Edge {
    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Edge::Entry => "entry",
            Edge::Far => "far",
        }
    }
}

/// What a road authority asks of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Verdict {
    /// `true` if the vehicle stayed in the median (it did not leave over either edge).
    pub contained: bool,
    /// The edge it left over, if it left.
    pub edge: Option<Edge>,
    /// Where it left (CG x), m.
    pub exit_x_m: Option<f64>,
    /// Its speed there, m/s.
    pub exit_speed_mps: Option<f64>,
    /// Its heading there, deg.
    pub exit_heading_deg: Option<f64>,
    /// Smallest distance of the CG from the entry edge after the first impact (or after the CG
    /// entered the median, without an impact), m; negative once it is back over the edge.
    pub min_margin_to_entry_edge_m: Option<f64>,
    /// Largest |roll| over the run, deg.
    pub max_roll_deg: f64,
}

impl Verdict {
    /// `"contained"` or `"redirected"`.
    pub fn name(&self) -> &'static str {
        if self.contained {
            "contained"
        } else {
            "redirected"
        }
    }
}

/// Everything a run produced but its samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunResult {
    /// Why it ended.
    pub end: End,
    /// The first barrier contact, if any.
    pub contact: Option<Contact>,
    /// The first impact, if any.
    pub impact: Option<Impact>,
    /// Impacts solved (0, 1, or more with `solve_recontacts`).
    pub impacts: u32,
    /// The figures.
    pub metrics: Metrics,
    /// Contained or redirected.
    pub verdict: Verdict,
    /// The vehicle at the edge (t = 0).
    pub start: Sample,
    /// The last state.
    pub last: State,
    /// Time of the last state, s.
    pub end_time_s: f64,
    /// Steps taken (partial steps at contacts counted).
    pub steps: u32,
    /// The digest of the samples and figures ([`crate::digest`]).
    pub digest: u64,
}

impl RunResult {
    /// The Table 1 figures of the approach, if the run reached the barrier.
    pub fn approach_figures(&self, scenario: &Scenario) -> Option<ApproachFigures> {
        self.contact
            .as_ref()
            .map(|c| ApproachFigures::of(c, &self.start, scenario))
    }

    /// The figures the digest covers after the samples, in order: the end (as its index in
    /// [`End`]'s order), the end time, the number of impacts, then the seven metrics in the
    /// order of [`Metrics`]' fields.
    pub fn digest_figures(&self) -> [Option<f64>; 10] {
        let m = &self.metrics;
        [
            Some(self.end.code()),
            Some(self.end_time_s),
            Some(self.impacts as f64),
            m.max_lateral_displacement_m,
            m.max_distance_from_barrier_m,
            m.yaw_increase_rate,
            m.longitudinal_speed_change_rate,
            m.roll_change_deg,
            m.energy_loss_ratio,
            m.mu_over_mu0,
        ]
    }
}

/// How a pre-collision run ended (the result of [`pre_collision`]).
pub type PreCollision = RunResult;

/// Runs the whole pipeline of `scenario`, handing every sample to `on_sample`.
///
/// Errors: the scenario's own ([`Scenario::validate`]), a step too large for the vehicle's
/// fastest mode (on `solver.dt_s`), a non-finite state (naming the step), and an impact the
/// first contact cannot solve.
pub fn run<F: FnMut(&Sample)>(scenario: &Scenario, on_sample: F) -> Result<RunResult, Error> {
    Engine::new(scenario)?.go(false, on_sample)
}

/// Runs the pre-collision stage of `scenario` alone: it ends at the first barrier contact with
/// [`End::BarrierContact`] (or with another end before it).
pub fn pre_collision<F: FnMut(&Sample)>(
    scenario: &Scenario,
    on_sample: F,
) -> Result<RunResult, Error> {
    Engine::new(scenario)?.go(true, on_sample)
}

/// Runs the whole pipeline of `scenario` into `trajectory`: every sample offered to it, and the
/// run's last one kept whatever thinning dropped (see [`Trajectory`]).
pub fn record<const CAP: usize>(
    scenario: &Scenario,
    trajectory: &mut Trajectory<CAP>,
) -> Result<RunResult, Error> {
    let mut last = None;
    let result = run(scenario, |s| {
        trajectory.push(s);
        last = Some(*s);
    })?;
    if let Some(s) = last {
        trajectory.finish(&s);
    }
    Ok(result)
}

/// The constants of one run.
struct Engine<'a> {
    scenario: &'a Scenario,
    terrain: Terrain,
    model: Model,
    /// The outline's corners in body axes from the sprung CG (FL, FR, RL, RR).
    outline_m: [DVec3; 4],
}

/// The figures followed step by step.
struct Watch {
    entered: bool,
    slow_steps: u32,
    max_roll_deg: f64,
    max_lateral_m: Option<f64>,
    max_from_barrier_m: Option<f64>,
    min_margin_m: Option<f64>,
    exit: Option<(Edge, Sample)>,
}

impl<'a> Engine<'a> {
    fn new(scenario: &'a Scenario) -> Result<Engine<'a>, Error> {
        scenario.validate()?;
        let terrain = Terrain::new(&scenario.median)?;
        let model = Model::new(&scenario.vehicle, &terrain, scenario.controls.steering);
        model.check_step(scenario.solver.dt_s)?;
        let p = &scenario.vehicle;
        let front = p.sprung_cg_to_front_axle_m + p.front_overhang_m;
        let rear = -(p.sprung_cg_to_rear_axle_m() + p.rear_overhang_m);
        let half = 0.5 * p.overall_width_m;
        Ok(Engine {
            scenario,
            terrain,
            model,
            outline_m: [
                DVec3::new(front, half, 0.0),
                DVec3::new(front, -half, 0.0),
                DVec3::new(rear, half, 0.0),
                DVec3::new(rear, -half, 0.0),
            ],
        })
    }

    /// The four contact points (earth) of `state`.
    fn points(&self, state: &State) -> [DVec3; 4] {
        match self.scenario.post.contact_points {
            ContactPoints::Wheels | ContactPoints::FirstWheel => {
                core::array::from_fn(|i| self.model.wheel_centre_m(state, i))
            }
            ContactPoints::Body => {
                let p = state.position_m();
                let q = state.orientation();
                core::array::from_fn(|i| p + q * self.outline_m[i])
            }
        }
    }

    fn go<F: FnMut(&Sample)>(
        &self,
        stop_at_contact: bool,
        mut on_sample: F,
    ) -> Result<RunResult, Error> {
        let sc = self.scenario;
        let solver = sc.solver;
        let dt = solver.dt_s;
        let per_sample = solver.steps_per_sample();
        let max_steps = solver.max_steps();
        let face = self.terrain.barrier_y_m();
        let stopped_steps = math::ceil(STOPPED_TIME_S / dt - 1e-9) as u32;
        let mut digest = Digest::new();
        let mut emit = |s: &Sample, digest: &mut Digest| {
            for v in s.values() {
                digest.write_f64(v);
            }
            on_sample(s);
        };

        let mut state = self
            .model
            .start_state(sc.encroachment.speed_mps(), sc.encroachment.heading_rad());
        let start = Sample::of(&state, 0.0, 0);
        emit(&start, &mut digest);
        let mut watch = Watch {
            entered: false,
            slow_steps: 0,
            max_roll_deg: 0.0,
            max_lateral_m: None,
            max_from_barrier_m: None,
            min_margin_m: None,
            exit: None,
        };
        let entry_edge = self.terrain.entry_edge_y_m();
        let mut phase = 0u8;
        let mut armed = [false; 4];
        let mut prev = self.points(&state);
        let mut contact: Option<Contact> = None;
        let mut first_impact: Option<Impact> = None;
        let mut impacts = 0u32;
        let mut step = 0u32;
        let mut t = 0.0;
        let mut last_emitted_t = 0.0;
        let mut y_at_contact = 0.0;

        let end = 'run: loop {
            if step >= max_steps {
                break End::TimeLimit;
            }
            let before = state;
            let t_next = (step + 1) as f64 * dt;
            let h = t_next - t;
            if h > 0.0 {
                self.model.step(&mut state, h, step + 1)?;
            }
            let points = self.points(&state);
            if let Some(face) = face {
                let mut hit: Option<(usize, f64)> = None;
                for i in 0..4 {
                    let y0 = prev[i].y;
                    let y1 = points[i].y;
                    let watched = phase == 0
                        || (armed[i]
                            && (sc.post.contact_points != ContactPoints::FirstWheel
                                || contact.is_some_and(|c| c.point as usize == i)));
                    if watched && y0 > face && y1 <= face {
                        let f = ((y0 - face) / (y0 - y1)).clamp(0.0, 1.0);
                        if hit.is_none_or(|(_, g)| f < g) {
                            hit = Some((i, f));
                        }
                    }
                    if phase == 1 && points[i].y >= face + RECONTACT_CLEARANCE_M {
                        armed[i] = true;
                    }
                }
                if let Some((i, f)) = hit {
                    state = before;
                    let partial = f * h;
                    if partial > 0.0 {
                        self.model.step(&mut state, partial, step + 1)?;
                    }
                    t += partial;
                    let at = self.points(&state)[i];
                    let pre = Sample::of(&state, t, phase);
                    emit(&pre, &mut digest);
                    last_emitted_t = t;
                    if phase == 0 {
                        let c = Contact::of(&state, t, i, at);
                        y_at_contact = c.y_m;
                        contact = Some(c);
                        if stop_at_contact {
                            break 'run End::BarrierContact;
                        }
                    } else if !sc.post.solve_recontacts || impacts >= MAX_IMPACTS {
                        break 'run End::BarrierRecontact;
                    }
                    let solved = self.impact(&mut state, at, t, i, step + 1);
                    let imp = match solved {
                        Ok(imp) => imp,
                        Err(e) if phase == 0 => return Err(e),
                        Err(_) => break 'run End::BarrierRecontact,
                    };
                    impacts += 1;
                    if first_impact.is_none() {
                        first_impact = Some(imp);
                    }
                    phase = 1;
                    armed = [false; 4];
                    watch.max_lateral_m.get_or_insert(0.0);
                    let post = Sample::of(&state, t, phase);
                    emit(&post, &mut digest);
                    prev = self.points(&state);
                    continue;
                }
            }
            step += 1;
            t = t_next;
            prev = points;
            let sample = Sample::of(&state, t, phase);
            if step.is_multiple_of(per_sample) {
                emit(&sample, &mut digest);
                last_emitted_t = t;
            }
            watch.max_roll_deg = watch.max_roll_deg.max(math::abs(sample.roll_deg));
            let inside = self.terrain.is_within_median(sample.y_m);
            if inside {
                watch.entered = true;
            }
            if watch.entered && (phase == 1 || first_impact.is_none()) {
                let margin = entry_edge - sample.y_m;
                watch.min_margin_m =
                    Some(watch.min_margin_m.map_or(margin, |m: f64| m.min(margin)));
            }
            if phase == 1 {
                let lateral = sample.y_m - y_at_contact;
                watch.max_lateral_m =
                    Some(watch.max_lateral_m.map_or(lateral, |m: f64| m.max(lateral)));
                if let Some(face) = face {
                    let d = sample.y_m - face;
                    watch.max_from_barrier_m =
                        Some(watch.max_from_barrier_m.map_or(d, |m: f64| m.max(d)));
                }
            }
            if math::abs(sample.roll_deg) > ROLLOVER_DEG {
                break End::Rollover;
            }
            if !inside && watch.entered {
                let edge = if sample.y_m > entry_edge {
                    Edge::Entry
                } else {
                    Edge::Far
                };
                watch.exit = Some((edge, sample));
                break End::ExitedMedian;
            }
            if sample.speed_mps < STOPPED_SPEED_MPS {
                watch.slow_steps += 1;
                if watch.slow_steps >= stopped_steps {
                    break End::Stopped;
                }
            } else {
                watch.slow_steps = 0;
            }
        };
        if t != last_emitted_t {
            emit(&Sample::of(&state, t, phase), &mut digest);
        }

        let approach = contact.as_ref().map(|c| ApproachFigures::of(c, &start, sc));
        if phase == 1 {
            // The post-impact state itself counts for the post-stage figures.
            if let Some(face) = face {
                let d = y_at_contact - face;
                watch.max_from_barrier_m =
                    Some(watch.max_from_barrier_m.map_or(d, |m: f64| m.max(d)));
            }
        }
        let metrics = Metrics {
            max_lateral_displacement_m: watch.max_lateral_m,
            max_distance_from_barrier_m: watch.max_from_barrier_m,
            yaw_increase_rate: approach.map(|a| a.yaw_increase_rate),
            longitudinal_speed_change_rate: approach.map(|a| a.longitudinal_speed_change_rate),
            roll_change_deg: approach.map(|a| a.roll_change_deg),
            energy_loss_ratio: first_impact.map(|i| i.report.energy_loss_ratio),
            mu_over_mu0: first_impact.and_then(|i| i.report.mu_over_mu0),
        };
        let exit = watch.exit;
        let verdict = Verdict {
            contained: exit.is_none(),
            edge: exit.map(|(e, _)| e),
            exit_x_m: exit.map(|(_, s)| s.x_m),
            exit_speed_mps: exit.map(|(_, s)| s.speed_mps),
            exit_heading_deg: exit.map(|(_, s)| s.heading_deg),
            min_margin_to_entry_edge_m: watch.min_margin_m,
            max_roll_deg: watch.max_roll_deg,
        };
        let mut result = RunResult {
            end,
            contact,
            impact: first_impact,
            impacts,
            metrics,
            verdict,
            start,
            last: state,
            end_time_s: t,
            steps: step,
            digest: 0,
        };
        for v in result.digest_figures() {
            digest.write_option(v);
        }
        result.digest = digest.value();
        Ok(result)
    }

    /// Solves the impact of contact point `point` (at `at`, earth) and applies it to `state`.
    fn impact(
        &self,
        state: &mut State,
        at: DVec3,
        t: f64,
        point: usize,
        step: u32,
    ) -> Result<Impact, Error> {
        let sc = self.scenario;
        let whole = sc.vehicle.whole_vehicle();
        let p_s = state.position_m();
        let v_s = state.velocity_mps();
        let q = state.orientation();
        let omega = state.angular_velocity_radps();
        let (p_w, v_w) = self.model.whole_cg(state);
        let (_, _, psi) = body::euler_angles(q);
        let yaw_rate = (q * omega).z;
        let offset = at - p_w;
        let (s, c) = (math::sin(psi), math::cos(psi));
        let contact_point_body_m =
            DVec2::new(c * offset.x + s * offset.y, -s * offset.x + c * offset.y);
        let case = BarrierCase {
            vehicle: ImpactVehicle {
                mass_kg: whole.mass_kg,
                yaw_inertia_kgm2: whole.yaw_inertia_kgm2,
                contact_point_body_m,
            },
            heading_rad: psi,
            velocity_mps: DVec2::new(v_w.x, v_w.y),
            yaw_rate_radps: yaw_rate,
            restitution: match sc.impact.restitution {
                Some(e) => Restitution::Given(e),
                None => Restitution::Eq19,
            },
            impulse_ratio: sc.impact.impulse_ratio,
            barrier_mass_kg: sc.impact.barrier_mass_kg,
            barrier_yaw_inertia_kgm2: sc.impact.barrier_yaw_inertia_kgm2,
        };
        let report = impact::barrier_impact(&case)?;
        let dv = report.solution.vehicle_velocity_mps - case.velocity_mps;
        let dr = report.solution.vehicle_yaw_rate_radps - yaw_rate;
        // The same rigid-body velocity change at every point: dV + dr z x (p - p_w).
        let lever = p_s - p_w;
        let dv_s = DVec3::new(dv.x - dr * lever.y, dv.y + dr * lever.x, 0.0);
        state.set_velocity_mps(v_s + dv_s);
        let omega_earth = q * omega + DVec3::Z * dr;
        state.set_angular_velocity_radps(q.inverse() * omega_earth);
        crate::integrator::check_finite(&state.0, step)?;
        Ok(Impact {
            time_s: t,
            point: point as u8,
            case,
            report,
            after: *state,
        })
    }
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
