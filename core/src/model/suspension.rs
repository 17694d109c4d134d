//! The four suspension corners: where each wheel sits on the body, and the force between them.
//!
//! Each wheel's unsprung mass m_u moves along the body's Z axis through its hardpoint: the wheel
//! centre is at `r_i = (x_i, y_i, z_i + s_i)` in body axes, s_i the compression (0 at static ride
//! height, + in bump). `z_i` is chosen so that at s = 0, on level ground, the sprung CG stands at
//! the vehicle data's `sprung_cg_height_m` with each tyre deflected by its static load.
//!
//! The force that the suspension pushes the body up with (and the wheel down), per corner:
//!
//! ```text
//! F_s,i = F0_i + k_i s_i + c_i s'_i + F_stop(s_i) + F_bar,i
//! F0_i   = static share of the sprung weight: m_s g b_s / (2 L) front, m_s g a_s / (2 L) rear
//! F_stop = k_stop (s - s_bump)      if s > s_bump     (bump stop)
//!        = k_stop (s + s_rebound)   if s < -s_rebound (rebound stop)
//! F_bar  = +-K_bar (s_left - s_right) / t^2   (+ on the left corner, - on the right)
//! ```
//!
//! The anti-roll bar's term is the bar's moment K_bar (s_left - s_right) / t over the track: a
//! moment per radian of axle roll (s_left - s_right) / t, as the vehicle data defines it.

use glam::DVec3;

use super::state::{FL, RL};
use crate::vehicle::VehicleParams;
use crate::GRAVITY_MPS2;

/// One corner's constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// Wheel centre at s = 0, body axes, m.
    pub hardpoint_m: DVec3,
    /// Unsprung mass of this corner, kg.
    pub unsprung_mass_kg: f64,
    /// Spring rate at the wheel, N/m.
    pub spring_rate_n_per_m: f64,
    /// Damping at the wheel, N s/m.
    pub damping_ns_per_m: f64,
    /// Static sprung load carried at s = 0, N.
    pub preload_n: f64,
    /// Static tyre load on level ground, N.
    pub static_tyre_load_n: f64,
    /// Anti-roll bar rate of the axle over its track squared, N/m.
    pub bar_rate_n_per_m: f64,
    /// +1 for a left corner, -1 for a right one.
    pub side: f64,
    /// Whether the corner steers.
    pub steered: bool,
}

/// The suspension's constants: four corners and the travel limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Suspension {
    /// The corners in the order FL, FR, RL, RR.
    pub corners: [Corner; 4],
    /// Bump travel to the stop, m.
    pub bump_travel_m: f64,
    /// Rebound travel to the stop, m.
    pub rebound_travel_m: f64,
    /// Stop rate, N/m.
    pub stop_rate_n_per_m: f64,
}

impl Suspension {
    /// The corners of a vehicle.
    pub fn new(p: &VehicleParams) -> Suspension {
        let l = p.wheelbase_m;
        let a = p.sprung_cg_to_front_axle_m;
        let b = l - a;
        let ms_g = p.sprung_mass_kg * GRAVITY_MPS2;
        let corner = |front: bool, left: bool| {
            let (x, track, mu_axle, k, c, bar, share) = if front {
                (
                    a,
                    p.front_track_m,
                    p.front_unsprung_mass_kg,
                    p.front_spring_rate_n_per_m,
                    p.front_damping_ns_per_m,
                    p.front_antiroll_nm_per_rad,
                    b / l,
                )
            } else {
                (
                    -b,
                    p.rear_track_m,
                    p.rear_unsprung_mass_kg,
                    p.rear_spring_rate_n_per_m,
                    p.rear_damping_ns_per_m,
                    p.rear_antiroll_nm_per_rad,
                    a / l,
                )
            };
            let side = if left { 1.0 } else { -1.0 };
            let m_u = 0.5 * mu_axle;
            let preload = 0.5 * ms_g * share;
            let tyre_load = preload + m_u * GRAVITY_MPS2;
            let deflection = tyre_load / p.tyre_vertical_rate_n_per_m;
            let wheel_centre_height = p.tyre_unloaded_radius_m - deflection;
            Corner {
                hardpoint_m: DVec3::new(
                    x,
                    side * 0.5 * track,
                    wheel_centre_height - p.sprung_cg_height_m,
                ),
                unsprung_mass_kg: m_u,
                spring_rate_n_per_m: k,
                damping_ns_per_m: c,
                preload_n: preload,
                static_tyre_load_n: tyre_load,
                bar_rate_n_per_m: bar / (track * track),
                side,
                steered: front,
            }
        };
        Suspension {
            // The order of the state: FL, FR, RL, RR.
            corners: [
                corner(true, true),
                corner(true, false),
                corner(false, true),
                corner(false, false),
            ],
            bump_travel_m: p.bump_travel_m,
            rebound_travel_m: p.rebound_travel_m,
            stop_rate_n_per_m: p.bump_stop_rate_n_per_m,
        }
    }

    /// The force of each corner pushing the body up (N), from compressions `s` and their rates.
    #[cfg_attr(feature = "profile", inline(never))]
    pub fn forces_n(&self, s: &[f64; 4], rate: &[f64; 4]) -> [f64; 4] {
        let mut f = [0.0; 4];
        for (i, c) in self.corners.iter().enumerate() {
            let mut stop = 0.0;
            if s[i] > self.bump_travel_m {
                stop = self.stop_rate_n_per_m * (s[i] - self.bump_travel_m);
            } else if s[i] < -self.rebound_travel_m {
                stop = self.stop_rate_n_per_m * (s[i] + self.rebound_travel_m);
            }
            // The axle partner: FL <-> FR, RL <-> RR.
            let j = i ^ 1;
            let bar = c.bar_rate_n_per_m * (s[i] - s[j]);
            f[i] = c.preload_n
                + c.spring_rate_n_per_m * s[i]
                + c.damping_ns_per_m * rate[i]
                + stop
                + bar;
        }
        f
    }

    /// Potential energy stored in the springs, stops and bars, J, measured from s = 0 (for the
    /// energy checks; the preload's work is included, F0 s).
    pub fn stored_energy_j(&self, s: &[f64; 4]) -> f64 {
        let mut e = 0.0;
        for (i, c) in self.corners.iter().enumerate() {
            e += c.preload_n * s[i] + 0.5 * c.spring_rate_n_per_m * s[i] * s[i];
            let over = if s[i] > self.bump_travel_m {
                s[i] - self.bump_travel_m
            } else if s[i] < -self.rebound_travel_m {
                s[i] + self.rebound_travel_m
            } else {
                0.0
            };
            e += 0.5 * self.stop_rate_n_per_m * over * over;
        }
        for axle in [FL, RL] {
            let d = s[axle] - s[axle + 1];
            // Each corner's bar force is rate (s_i - s_j): energy 1/2 rate d^2 for the pair.
            e += 0.5 * self.corners[axle].bar_rate_n_per_m * d * d;
        }
        e
    }
}
