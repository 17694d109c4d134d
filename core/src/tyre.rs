//! Tyre forces: a Magic Formula (Pacejka) model with load sensitivity, combined slip and the
//! aligning moment, after PAC2002 / MF-Tyre 5.2 (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed.,
//! 2012, section 4.3.2) without camber, shifts or turn slip.
//!
//! This module is algebraic: given the normal load and the slips it returns the forces in the
//! wheel's contact frame. The slips themselves, with their relaxation lengths (the low-speed
//! treatment), are states of the vehicle model.
//!
//! ## Conventions
//!
//! The contact frame: x along the wheel's heading in the ground plane, y to its left, z along
//! the ground normal. The slips are
//!
//! - longitudinal slip kappa = (omega R_e - v_x) / |v_x|, positive when the wheel drives;
//! - lateral slip alpha (rad), positive when the contact point slides to the wheel's left,
//!   tan alpha = v_y / |v_x|; the force then points right (Fy < 0).
//!
//! ## Equations
//!
//! With dfz = (Fz - Fz0) / Fz0 (clamped to [-1, 3]: the load sensitivity is not extrapolated
//! beyond four times the nominal load), and MF(x) = D sin(C atan(B x - E (B x - atan(B x)))):
//!
//! ```text
//! lateral     C_y = pCy1,  D_y = (pDy1 + pDy2 dfz) Fz,
//!             K_ya = pKy1 Fz0 sin(2 atan(Fz / (pKy2 Fz0))),  B_y = K_ya / (C_y D_y),  E_y = pEy1
//!             Fy0 = -MF_y(alpha)
//! longitudinal C_x = pCx1,  D_x = (pDx1 + pDx2 dfz) Fz,  K_x = pKx1 Fz,  B_x = K_x / (C_x D_x),
//!             E_x = pEx1,   Fx0 = MF_x(kappa)
//! combined    G_xa = cos(rCx1 atan(B_xa alpha)),  B_xa = rBx1 cos(atan(rBx2 kappa))
//!             G_yk = cos(rCy1 atan(B_yk kappa)),  B_yk = rBy1 cos(atan(rBy2 alpha))
//!             Fx = G_xa Fx0,  Fy = G_yk Fy0     (each G clamped to [0, 1])
//! aligning    t = t0 sqrt(Fz / Fz0) cos(atan(B_t alpha)) cos(alpha),   Mz = -t Fy
//! ```
//!
//! cos(atan x) and sin(2 atan x) are evaluated by their identities 1 / sqrt(1 + x^2) and
//! 2 x / (1 + x^2) ([`math::cos_atan`], [`math::sin_2atan`]): the same functions to within a
//! few ulp, at a fraction of the cost (`docs/performance.md`); the arctangents left are those
//! inside a Magic Formula and the weights G, whose factors C are not 1.
//!
//! The weights G are PAC2002's; PAC2002 lets them go negative at slips far outside a tyre
//! test's range (|alpha| beyond about 13 deg for G_xa with the default coefficients), which would
//! reverse a force; here they are held at zero instead. The pneumatic trail t0 (at zero slip and
//! the nominal load) scales with the square root of the load, as the contact length does
//! (contact length 2 sqrt(R delta) with the deflection delta proportional to the load), and
//! decays with slip angle with the rate B_t (PAC2002's cosine form with C_t = 1, so t never
//! changes sign). Mz = -t Fy is the self-aligning moment: the lateral force acts a trail t
//! behind the contact centre.

use crate::math;
use crate::vehicle::VehicleParams;

/// The smallest friction coefficient the load sensitivity may bring a tyre to: a steep
/// (negative) sensitivity at a high load would otherwise reach zero or below, and a zero peak
/// force makes B = K / (C D) infinite.
pub const MIN_FRICTION: f64 = 0.05;

/// The tyre's force-model coefficients (a copy of the vehicle data's `tyre_*` fields).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreParams {
    /// Nominal load Fz0, N.
    pub nominal_load_n: f64,
    /// pCy1.
    pub lateral_shape: f64,
    /// pDy1.
    pub lateral_friction: f64,
    /// pDy2.
    pub lateral_friction_load_sensitivity: f64,
    /// pEy1.
    pub lateral_curvature: f64,
    /// pKy1 (magnitude).
    pub cornering_stiffness_peak: f64,
    /// pKy2.
    pub cornering_stiffness_peak_load: f64,
    /// pCx1.
    pub longitudinal_shape: f64,
    /// pDx1.
    pub longitudinal_friction: f64,
    /// pDx2.
    pub longitudinal_friction_load_sensitivity: f64,
    /// pEx1.
    pub longitudinal_curvature: f64,
    /// pKx1.
    pub longitudinal_stiffness: f64,
    /// Pneumatic trail t0 at zero slip and nominal load, m.
    pub pneumatic_trail_m: f64,
    /// B_t, per rad.
    pub trail_decay: f64,
    /// rBx1.
    pub rbx1: f64,
    /// rBx2.
    pub rbx2: f64,
    /// rCx1.
    pub rcx1: f64,
    /// rBy1.
    pub rby1: f64,
    /// rBy2.
    pub rby2: f64,
    /// rCy1.
    pub rcy1: f64,
}

impl TyreParams {
    /// The coefficients of a vehicle's tyres (all four alike).
    pub fn from_vehicle(p: &VehicleParams) -> TyreParams {
        TyreParams {
            nominal_load_n: p.tyre_nominal_load_n,
            lateral_shape: p.tyre_lateral_shape,
            lateral_friction: p.tyre_lateral_friction,
            lateral_friction_load_sensitivity: p.tyre_lateral_friction_load_sensitivity,
            lateral_curvature: p.tyre_lateral_curvature,
            cornering_stiffness_peak: p.tyre_cornering_stiffness_peak,
            cornering_stiffness_peak_load: p.tyre_cornering_stiffness_peak_load,
            longitudinal_shape: p.tyre_longitudinal_shape,
            longitudinal_friction: p.tyre_longitudinal_friction,
            longitudinal_friction_load_sensitivity: p.tyre_longitudinal_friction_load_sensitivity,
            longitudinal_curvature: p.tyre_longitudinal_curvature,
            longitudinal_stiffness: p.tyre_longitudinal_stiffness,
            pneumatic_trail_m: p.tyre_pneumatic_trail_m,
            trail_decay: p.tyre_trail_decay,
            rbx1: p.tyre_combined_rbx1,
            rbx2: p.tyre_combined_rbx2,
            rcx1: p.tyre_combined_rcx1,
            rby1: p.tyre_combined_rby1,
            rby2: p.tyre_combined_rby2,
            rcy1: p.tyre_combined_rcy1,
        }
    }

    /// Cornering stiffness dFy/dalpha at zero slip (magnitude), N/rad, at load `fz_n`.
    pub fn cornering_stiffness_n_per_rad(&self, fz_n: f64) -> f64 {
        if fz_n <= 0.0 {
            return 0.0;
        }
        let fz0 = self.nominal_load_n;
        self.cornering_stiffness_peak
            * fz0
            * math::sin_2atan(fz_n / (self.cornering_stiffness_peak_load * fz0))
    }

    /// Longitudinal slip stiffness dFx/dkappa at zero slip, N, at load `fz_n`.
    pub fn longitudinal_stiffness_n(&self, fz_n: f64) -> f64 {
        if fz_n <= 0.0 {
            0.0
        } else {
            self.longitudinal_stiffness * fz_n
        }
    }

    /// Lateral friction coefficient (peak Fy over Fz) at load `fz_n`, never below
    /// [`MIN_FRICTION`].
    pub fn lateral_friction_at(&self, fz_n: f64) -> f64 {
        (self.lateral_friction + self.lateral_friction_load_sensitivity * self.dfz(fz_n))
            .max(MIN_FRICTION)
    }

    /// Longitudinal friction coefficient (peak Fx over Fz) at load `fz_n`, never below
    /// [`MIN_FRICTION`].
    pub fn longitudinal_friction_at(&self, fz_n: f64) -> f64 {
        (self.longitudinal_friction + self.longitudinal_friction_load_sensitivity * self.dfz(fz_n))
            .max(MIN_FRICTION)
    }

    /// The longitudinal slip |kappa*| at which Fx peaks (pure slip, at load `fz_n`): the root of
    /// C atan(z - E (z - atan z)) = pi/2 in z = B kappa, by 60 bisections in [0, 50] (the left
    /// side grows with z for E < 1). A shape C <= 1 has no peak (the force rises towards its
    /// limit): 1 then.
    pub fn longitudinal_peak_slip(&self, fz_n: f64) -> f64 {
        let c = self.longitudinal_shape;
        let e = self.longitudinal_curvature;
        let d = self.longitudinal_friction_at(fz_n) * fz_n;
        let b = self.longitudinal_stiffness_n(fz_n) / (c * d);
        if b.is_nan() || b <= 0.0 || c <= 1.0 {
            return 1.0;
        }
        let target = math::tan(core::f64::consts::FRAC_PI_2 / c);
        let (mut lo, mut hi) = (0.0f64, 50.0f64);
        for _ in 0..60 {
            let z = 0.5 * (lo + hi);
            if z - e * (z - math::atan(z)) < target {
                lo = z;
            } else {
                hi = z;
            }
        }
        (0.5 * (lo + hi) / b).min(1.0)
    }

    fn dfz(&self, fz_n: f64) -> f64 {
        ((fz_n - self.nominal_load_n) / self.nominal_load_n).clamp(-1.0, 3.0)
    }
}

/// The slips of one tyre.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Slip {
    /// Longitudinal slip kappa, dimensionless (positive: driving).
    pub longitudinal: f64,
    /// Lateral slip angle alpha, rad (positive: the contact slides to the left).
    pub angle_rad: f64,
}

/// Forces of one tyre in its contact frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TyreForces {
    /// Longitudinal force, N.
    pub fx_n: f64,
    /// Lateral force, N.
    pub fy_n: f64,
    /// Aligning moment about the contact normal, N m.
    pub mz_nm: f64,
}

/// D sin(C atan(B x - E (B x - atan(B x)))).
#[inline]
fn magic_formula(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    d * math::sin(c * math::atan(bx - e * (bx - math::atan(bx))))
}

/// A combined-slip weight cos(C atan(B x)), held in [0, 1].
#[inline]
fn weight(b: f64, c: f64, x: f64) -> f64 {
    math::cos(c * math::atan(b * x)).clamp(0.0, 1.0)
}

/// The tyre's forces at normal load `fz_n` (N, zero or negative: no contact) and slips `slip`.
pub fn forces(p: &TyreParams, fz_n: f64, slip: Slip) -> TyreForces {
    forces_on(p, fz_n, slip, 1.0)
}

/// [`forces`] on a surface that scales the tyre's peak friction by `friction_scale`
/// (`crate::surface`): D_y and D_x are scaled, the slip stiffnesses K_ya and K_x are not (so B
/// grows as D shrinks: the tyre is as stiff at small slip, and saturates sooner). A scale of 1
/// gives [`forces`] to the bit.
pub fn forces_on(p: &TyreParams, fz_n: f64, slip: Slip, friction_scale: f64) -> TyreForces {
    forces_with_cos(p, fz_n, slip, friction_scale, math::cos(slip.angle_rad))
}

/// [`forces_on`] with cos(alpha) given by the caller (who may know it without a cosine: the
/// wheel's slip angle is an arcsine, `crate::model::wheel`).
pub fn forces_with_cos(
    p: &TyreParams,
    fz_n: f64,
    slip: Slip,
    friction_scale: f64,
    cos_alpha: f64,
) -> TyreForces {
    if fz_n.is_nan() || fz_n <= 0.0 {
        return TyreForces::default();
    }
    let kappa = slip.longitudinal;
    let alpha = slip.angle_rad;

    let dy = p.lateral_friction_at(fz_n) * friction_scale * fz_n;
    let cy = p.lateral_shape;
    let by = p.cornering_stiffness_n_per_rad(fz_n) / (cy * dy);
    let fy0 = -magic_formula(by, cy, dy, p.lateral_curvature, alpha);

    let dx = p.longitudinal_friction_at(fz_n) * friction_scale * fz_n;
    let cx = p.longitudinal_shape;
    let bx = p.longitudinal_stiffness_n(fz_n) / (cx * dx);
    let fx0 = magic_formula(bx, cx, dx, p.longitudinal_curvature, kappa);

    let bxa = p.rbx1 * math::cos_atan(p.rbx2 * kappa);
    let byk = p.rby1 * math::cos_atan(p.rby2 * alpha);
    let fx = weight(bxa, p.rcx1, alpha) * fx0;
    let fy = weight(byk, p.rcy1, kappa) * fy0;

    let trail = p.pneumatic_trail_m
        * math::sqrt(fz_n / p.nominal_load_n)
        * math::cos_atan(p.trail_decay * alpha)
        * cos_alpha.max(0.0);
    TyreForces {
        fx_n: fx,
        fy_n: fy,
        mz_nm: -trail * fy,
    }
}
