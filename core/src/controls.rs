//! The driver's inputs after the edge (`docs/model.md` section 9): a steering-wheel angle
//! history and a brake demand history, each a pure function of the time t from the edge.
//!
//! Both are piecewise-linear [`Profile`]s: the value at t is interpolated linearly between the
//! points, held at the first point's value before it and at the last point's after it. A
//! history is continuous in t, so a Runge-Kutta step that straddles a point loses its order for
//! that step only (the input's slope jumps there, not the input). The named manoeuvres are
//! written as such points:
//!
//! ```text
//! steer_back       (d, 0), (d + A / r, A)
//! over_correction  (d, 0), (d + A / r, A), (d + A / r + h, A), (d + 3 A / r + h, -A)
//! brake ramp       (d, 0), (d + t_rise, demand)
//! ```
//!
//! with A the hand-wheel angle (+ to the left, which for an encroachment from the +y side is
//! towards the road), r its rate, d the delay after the edge and h the hold.
//!
//! Every number is checked by [`HandWheel::validate`] and [`Brake::validate`] with its field's
//! path (`controls.hand_wheel.rate_degps`) and range.

use serde::Serialize;

use crate::error::{check_range as check, Error};
use crate::math;

/// Most points of a history.
pub const MAX_POINTS: usize = 8;
/// Accepted times of a history's points, s from the edge.
pub const TIME_RANGE_S: (f64, f64) = (0.0, 120.0);
/// Accepted hand-wheel angles, deg (two turns either way).
pub const HAND_WHEEL_RANGE_DEG: (f64, f64) = (-720.0, 720.0);
/// Accepted hand-wheel rates of a manoeuvre, deg/s (a fast emergency steer is 500-1000 deg/s).
pub const HAND_WHEEL_RATE_RANGE_DEGPS: (f64, f64) = (1.0, 2000.0);
/// Accepted delays and holds of a manoeuvre, s.
pub const DELAY_RANGE_S: (f64, f64) = (0.0, 60.0);
/// Accepted brake demand, the fraction of the vehicle's brake torque capacity.
pub const DEMAND_RANGE: (f64, f64) = (0.0, 1.0);
/// Accepted rise time of a brake ramp, s (0.01 s keeps the ramp a ramp, not a step).
pub const RISE_RANGE_S: (f64, f64) = (0.01, 10.0);

/// Up to [`MAX_POINTS`] numbers, as read from a JSON array (`len` may exceed [`MAX_POINTS`] when
/// the array was longer: the check refuses it).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Points {
    values: [f64; MAX_POINTS],
    len: usize,
}

impl Points {
    /// The numbers of `values` (the first [`MAX_POINTS`] kept, the length remembered).
    pub fn from_slice(values: &[f64]) -> Points {
        let mut p = Points::default();
        for &v in values {
            p.push(v);
        }
        p
    }

    /// Appends a number (beyond [`MAX_POINTS`] only counted).
    pub fn push(&mut self, v: f64) {
        if let Some(slot) = self.values.get_mut(self.len) {
            *slot = v;
        }
        self.len = self.len.saturating_add(1);
    }

    /// How many numbers were given.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether none were given.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The numbers kept.
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.len.min(MAX_POINTS)]
    }
}

impl Serialize for Points {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.as_slice())
    }
}

impl<'de> serde::Deserialize<'de> for Points {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Points, D::Error> {
        struct Seq;
        impl<'de> serde::de::Visitor<'de> for Seq {
            type Value = Points;
            fn expecting(&self, f: &mut core::fmt::Formatter) -> core::fmt::Result {
                f.write_str("an array of numbers")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<Points, A::Error> {
                let mut p = Points::default();
                while let Some(v) = seq.next_element::<f64>()? {
                    p.push(v);
                }
                Ok(p)
            }
        }
        deserializer.deserialize_seq(Seq)
    }
}

/// A checked piecewise-linear history: `len` points (t_i, v_i), t strictly increasing.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Profile {
    times_s: [f64; MAX_POINTS],
    values: [f64; MAX_POINTS],
    len: usize,
}

impl Profile {
    /// The profile through the points (`times_s[k]`, `value(values[k])`) (checked input: as
    /// many times as values).
    pub fn through(times_s: &Points, values: &Points, value: impl Fn(f64) -> f64) -> Profile {
        let mut pts = [(0.0, 0.0); MAX_POINTS];
        let n = times_s.as_slice().len().min(values.as_slice().len());
        for (slot, (&t, &v)) in pts
            .iter_mut()
            .zip(times_s.as_slice().iter().zip(values.as_slice()))
        {
            *slot = (t, value(v));
        }
        Profile::new(&pts[..n])
    }

    /// The profile through `points` (at most [`MAX_POINTS`]; the rest are dropped: check first).
    pub fn new(points: &[(f64, f64)]) -> Profile {
        let mut p = Profile::default();
        for (k, &(t, v)) in points.iter().take(MAX_POINTS).enumerate() {
            p.times_s[k] = t;
            p.values[k] = v;
            p.len = k + 1;
        }
        p
    }

    /// The value at `t_s` (0 for an empty profile).
    pub fn at(&self, t_s: f64) -> f64 {
        let n = self.len.min(MAX_POINTS);
        if n == 0 {
            return 0.0;
        }
        if t_s <= self.times_s[0] {
            return self.values[0];
        }
        for k in 1..n {
            let (t1, t0) = (self.times_s[k], self.times_s[k - 1]);
            if t_s < t1 {
                let w = (t_s - t0) / (t1 - t0);
                return self.values[k - 1] + (self.values[k] - self.values[k - 1]) * w;
            }
        }
        self.values[n - 1]
    }
}

/// Checks the points of a history: 1 to [`MAX_POINTS`] of them, as many values as times, times
/// in [`TIME_RANGE_S`] and strictly increasing, values in `range`.
fn check_points(
    times: &Points,
    values: &Points,
    times_field: &'static str,
    values_field: &'static str,
    range: (f64, f64),
) -> Result<(), Error> {
    if times.is_empty() || times.len() > MAX_POINTS {
        return Err(Error::Inconsistent {
            field: times_field,
            reason: "a history needs 1 to 8 points",
        });
    }
    if values.len() != times.len() {
        return Err(Error::Inconsistent {
            field: values_field,
            reason: "needs as many values as the history has times",
        });
    }
    let mut last = f64::NEG_INFINITY;
    for (&t, &v) in times.as_slice().iter().zip(values.as_slice()) {
        check(times_field, t, TIME_RANGE_S)?;
        check(values_field, v, range)?;
        if t <= last {
            return Err(Error::Inconsistent {
                field: times_field,
                reason: "the times must increase strictly",
            });
        }
        last = t;
    }
    Ok(())
}

/// A named steering manoeuvre, or free points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Manoeuvre {
    /// `times_s` and `angles_deg` as given.
    Points,
    /// Steer back towards the road: to `angle_deg` at `rate_degps` after `delay_s`, then held.
    SteerBack,
    /// Steer back to `angle_deg`, hold `hold_s`, then over-correct to `-angle_deg` at the same
    /// rate and hold.
    OverCorrection,
}

impl Manoeuvre {
    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Manoeuvre::Points => "points",
            Manoeuvre::SteerBack => "steer_back",
            Manoeuvre::OverCorrection => "over_correction",
        }
    }

    /// The value of a JSON name.
    pub fn from_name(name: &str) -> Option<Manoeuvre> {
        [
            Manoeuvre::Points,
            Manoeuvre::SteerBack,
            Manoeuvre::OverCorrection,
        ]
        .into_iter()
        .find(|m| m.name() == name)
    }

    /// The accepted names, for errors.
    pub const ACCEPTED: &'static str = "points, steer_back, over_correction";
}

/// The steering-wheel angle history (`controls.hand_wheel`). Serialised in the input's shape,
/// with only the fields of its kind, so that the echo reads back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandWheel {
    /// Which history.
    pub manoeuvre: Manoeuvre,
    /// A manoeuvre's angle A, deg, + to the left (towards the road).
    pub angle_deg: f64,
    /// A manoeuvre's rate, deg/s.
    pub rate_degps: f64,
    /// A manoeuvre's delay after the edge, s.
    pub delay_s: f64,
    /// An over-correction's hold at A, s.
    pub hold_s: f64,
    /// Free points' times, s.
    pub times_s: Points,
    /// Free points' hand-wheel angles, deg.
    pub angles_deg: Points,
}

impl HandWheel {
    /// A steer-back of `angle_deg` at `rate_degps` after `delay_s`.
    pub fn steer_back(angle_deg: f64, rate_degps: f64, delay_s: f64) -> HandWheel {
        HandWheel {
            manoeuvre: Manoeuvre::SteerBack,
            angle_deg,
            rate_degps,
            delay_s,
            hold_s: 0.0,
            times_s: Points::default(),
            angles_deg: Points::default(),
        }
    }

    /// A constant angle from the edge on.
    pub fn constant(angle_deg: f64) -> HandWheel {
        HandWheel::points(&[0.0], &[angle_deg])
    }

    /// Free points.
    pub fn points(times_s: &[f64], angles_deg: &[f64]) -> HandWheel {
        HandWheel {
            manoeuvre: Manoeuvre::Points,
            angle_deg: 0.0,
            rate_degps: 0.0,
            delay_s: 0.0,
            hold_s: 0.0,
            times_s: Points::from_slice(times_s),
            angles_deg: Points::from_slice(angles_deg),
        }
    }

    /// Checks the fields its manoeuvre uses.
    pub fn validate(&self) -> Result<(), Error> {
        match self.manoeuvre {
            Manoeuvre::Points => check_points(
                &self.times_s,
                &self.angles_deg,
                "controls.hand_wheel.times_s",
                "controls.hand_wheel.angles_deg",
                HAND_WHEEL_RANGE_DEG,
            ),
            m => {
                check(
                    "controls.hand_wheel.angle_deg",
                    self.angle_deg,
                    HAND_WHEEL_RANGE_DEG,
                )?;
                check(
                    "controls.hand_wheel.rate_degps",
                    self.rate_degps,
                    HAND_WHEEL_RATE_RANGE_DEGPS,
                )?;
                check("controls.hand_wheel.delay_s", self.delay_s, DELAY_RANGE_S)?;
                if m == Manoeuvre::OverCorrection {
                    check("controls.hand_wheel.hold_s", self.hold_s, DELAY_RANGE_S)?;
                }
                Ok(())
            }
        }
    }

    /// The history of the hand-wheel angle, rad (checked input).
    pub fn profile_rad(&self) -> Profile {
        let a = math::deg_to_rad(self.angle_deg);
        let ramp = math::abs(self.angle_deg) / self.rate_degps;
        let d = self.delay_s;
        match self.manoeuvre {
            Manoeuvre::Points => {
                Profile::through(&self.times_s, &self.angles_deg, math::deg_to_rad)
            }
            Manoeuvre::SteerBack => Profile::new(&[(d, 0.0), (d + ramp.max(1e-6), a)]),
            Manoeuvre::OverCorrection => {
                let t1 = d + ramp.max(1e-6);
                let t2 = t1 + self.hold_s.max(1e-6);
                Profile::new(&[(d, 0.0), (t1, a), (t2, a), (t2 + 2.0 * ramp.max(1e-6), -a)])
            }
        }
    }
}

/// The brake demand history (`controls.brake`): a ramp or free points, with or without ABS.
/// Serialised in the input's shape, with only the fields of its kind, so that the echo reads
/// back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Brake {
    /// A ramp's final demand, the fraction of the brake torque capacity (absent with points).
    pub demand: f64,
    /// A ramp's delay after the edge, s.
    pub delay_s: f64,
    /// A ramp's rise time, s.
    pub rise_s: f64,
    /// Free points' times, s (empty: the ramp).
    pub times_s: Points,
    /// Free points' demands.
    pub demands: Points,
    /// Whether an anti-lock system modulates the torque (`docs/model.md` section 9).
    pub abs: bool,
}

impl Brake {
    /// A ramp to `demand` over `rise_s` after `delay_s`.
    pub fn ramp(demand: f64, delay_s: f64, rise_s: f64, abs: bool) -> Brake {
        Brake {
            demand,
            delay_s,
            rise_s,
            times_s: Points::default(),
            demands: Points::default(),
            abs,
        }
    }

    /// Checks the fields it uses.
    pub fn validate(&self) -> Result<(), Error> {
        if self.times_s.is_empty() && self.demands.is_empty() {
            check("controls.brake.demand", self.demand, DEMAND_RANGE)?;
            check("controls.brake.delay_s", self.delay_s, DELAY_RANGE_S)?;
            check("controls.brake.rise_s", self.rise_s, RISE_RANGE_S)
        } else {
            check_points(
                &self.times_s,
                &self.demands,
                "controls.brake.times_s",
                "controls.brake.demands",
                DEMAND_RANGE,
            )
        }
    }

    /// The demand's history (checked input).
    pub fn profile(&self) -> Profile {
        if self.times_s.is_empty() {
            Profile::new(&[
                (self.delay_s, 0.0),
                (self.delay_s + self.rise_s, self.demand),
            ])
        } else {
            Profile::through(&self.times_s, &self.demands, |v| v)
        }
    }
}

serialize_as_name!(Manoeuvre);

impl Serialize for HandWheel {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(None)?;
        map.serialize_entry("manoeuvre", &self.manoeuvre)?;
        match self.manoeuvre {
            Manoeuvre::Points => {
                map.serialize_entry("times_s", &self.times_s)?;
                map.serialize_entry("angles_deg", &self.angles_deg)?;
            }
            Manoeuvre::SteerBack | Manoeuvre::OverCorrection => {
                map.serialize_entry("angle_deg", &self.angle_deg)?;
                map.serialize_entry("rate_degps", &self.rate_degps)?;
                map.serialize_entry("delay_s", &self.delay_s)?;
                if self.manoeuvre == Manoeuvre::OverCorrection {
                    map.serialize_entry("hold_s", &self.hold_s)?;
                }
            }
        }
        map.end()
    }
}

impl Serialize for Brake {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(None)?;
        if self.times_s.is_empty() && self.demands.is_empty() {
            map.serialize_entry("demand", &self.demand)?;
            map.serialize_entry("delay_s", &self.delay_s)?;
            map.serialize_entry("rise_s", &self.rise_s)?;
        } else {
            map.serialize_entry("times_s", &self.times_s)?;
            map.serialize_entry("demands", &self.demands)?;
        }
        map.serialize_entry("abs", &self.abs)?;
        map.end()
    }
}
