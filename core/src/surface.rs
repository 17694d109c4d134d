//! The median's surfaces (`docs/model.md` section 9): a paved shoulder inside each edge, then
//! turf or soil down the slopes and across the bottom; the carriageway beyond the edges is the
//! road the tyre data describe.
//!
//! Each surface scales the tyre's peak friction (lateral and longitudinal alike, so the
//! Magic Formula's peak D = scale mu(Fz) Fz while its slip stiffnesses stay the tyre's) and adds
//! to its rolling-resistance coefficient. Under each wheel the values are those at its own
//! contact point's y, so a car half on the shoulder has two frictions at once.
//!
//! **Borders.** The values change across a border y_b by a smoothstep over
//! [`BORDER_BLEND_M`], s(u) = 3u^2 - 2u^3 with u = (y - y_b) / L_b + 1/2 clamped to [0, 1]: C^1,
//! so a contact point crossing a border at a lateral speed v_y sees the friction change over
//! L_b / v_y (0.09 s at 5.7 m/s, 18 steps of 5 ms) rather than within one Runge-Kutta step.
//!
//! **Values** (scale of the tyre data's dry-asphalt peak friction; added rolling resistance):
//!
//! | surface | scale | + f_rr | source |
//! |---|---|---|---|
//! | `road` | 1 | 0 | the tyre data (its own surface) |
//! | `paved_dry` | 1 | 0 | the same asphalt |
//! | `paved_wet` | 0.75 | 0 | E: wet traveled asphalt about three quarters of dry in the NUTI friction table (Fricke and Baker, *Drag factor and coefficient of friction in traffic accident reconstruction*, Topic 862 of the Traffic Accident Investigation Manual) |
//! | `turf_dry` | 0.55 | 0.05 | E: between Noon's wet grass and dry asphalt; rolling resistance between worn gravel (0.04) and medium-hard soil (0.08) of Carvill's table |
//! | `turf_wet` | 0.31 | 0.05 | Noon (1994), *Engineering Analysis of Vehicular Accidents*: sliding friction wet grass 0.2 against dry asphalt 0.65 |
//! | `soil` | 0.6 | 0.07 | scale E; rolling resistance: medium-hard soil 0.08 against new asphalt 0.01 (Carvill, *Mechanical Engineer's Data Handbook*, 1993) |
//!
//! The defaults (no shoulder, the median's surface `road`) give every tyre the road's friction
//! everywhere: the paper's study, bit for bit.

use crate::error::{check_range as check, Error};

/// Length over which a border between two surfaces is smoothed, m (E: a contact patch's length
/// several times over, as the slope breaks' rounding in `crate::terrain`).
pub const BORDER_BLEND_M: f64 = 0.5;

/// Accepted width of the paved shoulder inside each edge, m.
pub const SHOULDER_WIDTH_RANGE_M: (f64, f64) = (0.0, 10.0);

/// A named surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Surface {
    /// The carriageway's own surface (the tyre data's).
    Road,
    /// A dry paved shoulder.
    PavedDry,
    /// A wet paved shoulder.
    PavedWet,
    /// Mown turf, dry.
    TurfDry,
    /// Mown turf, wet.
    TurfWet,
    /// Medium-hard bare soil.
    Soil,
}

impl Surface {
    /// Every surface.
    pub const ALL: [Surface; 6] = [
        Surface::Road,
        Surface::PavedDry,
        Surface::PavedWet,
        Surface::TurfDry,
        Surface::TurfWet,
        Surface::Soil,
    ];

    /// The accepted names, for errors.
    pub const ACCEPTED: &'static str = "road, paved_dry, paved_wet, turf_dry, turf_wet, soil";

    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Surface::Road => "road",
            Surface::PavedDry => "paved_dry",
            Surface::PavedWet => "paved_wet",
            Surface::TurfDry => "turf_dry",
            Surface::TurfWet => "turf_wet",
            Surface::Soil => "soil",
        }
    }

    /// The value of a JSON name.
    pub fn from_name(name: &str) -> Option<Surface> {
        Surface::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Its friction scale and added rolling resistance (module docs).
    pub fn grip(self) -> Grip {
        let (friction_scale, rolling_resistance) = match self {
            Surface::Road | Surface::PavedDry => (1.0, 0.0),
            Surface::PavedWet => (0.75, 0.0),
            Surface::TurfDry => (0.55, 0.05),
            Surface::TurfWet => (0.31, 0.05),
            Surface::Soil => (0.6, 0.07),
        };
        Grip {
            friction_scale,
            rolling_resistance,
        }
    }
}

/// What a tyre's contact sees of the surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grip {
    /// Scale of the tyre's peak friction.
    pub friction_scale: f64,
    /// Added rolling-resistance coefficient.
    pub rolling_resistance: f64,
}

impl Grip {
    /// The road's: scale 1, nothing added.
    pub const ROAD: Grip = Grip {
        friction_scale: 1.0,
        rolling_resistance: 0.0,
    };

    /// `a` blended towards `b` by `s` in [0, 1].
    fn blend(a: Grip, b: Grip, s: f64) -> Grip {
        Grip {
            friction_scale: a.friction_scale + (b.friction_scale - a.friction_scale) * s,
            rolling_resistance: a.rolling_resistance
                + (b.rolling_resistance - a.rolling_resistance) * s,
        }
    }
}

/// The median's surfaces: `median.shoulder_width_m`, `median.shoulder`, `median.surface`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Surfaces {
    /// Width of the flat paved shoulder inside each edge, m (default 0); the slope starts at its
    /// inner border.
    pub shoulder_width_m: f64,
    /// The shoulder's surface (default [`Surface::PavedDry`]).
    pub shoulder: Surface,
    /// The slopes' and bottom's surface (default [`Surface::Road`]: one friction everywhere).
    pub median: Surface,
}

impl Surfaces {
    /// The defaults: no shoulder, the road's surface everywhere.
    pub const DEFAULT: Surfaces = Surfaces {
        shoulder_width_m: 0.0,
        shoulder: Surface::PavedDry,
        median: Surface::Road,
    };

    /// Checks the shoulder's width: 0, or in [`SHOULDER_WIDTH_RANGE_M`] and at least
    /// [`BORDER_BLEND_M`] (so that its two borders' blends do not overlap). The geometry's fit
    /// is checked by the terrain.
    pub fn validate(&self) -> Result<(), Error> {
        let w = self.shoulder_width_m;
        check("median.shoulder_width_m", w, SHOULDER_WIDTH_RANGE_M)?;
        if w > 0.0 && w < BORDER_BLEND_M {
            return Err(Error::OutOfRange {
                field: "median.shoulder_width_m",
                value: w,
                min: BORDER_BLEND_M,
                max: SHOULDER_WIDTH_RANGE_M.1,
            });
        }
        Ok(())
    }

    /// Whether every point has the road's grip (then nothing is computed per contact).
    pub fn is_uniform(&self) -> bool {
        let road = Grip::ROAD;
        self.median.grip() == road && (self.shoulder_width_m == 0.0 || self.shoulder.grip() == road)
    }

    /// The grip at lateral position `y_m` of a median whose edges are at +-`half_width_m`.
    pub fn grip_at(&self, y_m: f64, half_width_m: f64) -> Grip {
        let a = y_m.abs();
        let road = Grip::ROAD;
        let median = self.median.grip();
        if self.shoulder_width_m <= 0.0 {
            return Grip::blend(median, road, smoothstep(a, half_width_m));
        }
        let shoulder = self.shoulder.grip();
        let inner = half_width_m - self.shoulder_width_m;
        // Nearer the outer border (the edge) or the inner one (the shoulder's end)?
        if a > half_width_m - 0.5 * self.shoulder_width_m {
            Grip::blend(shoulder, road, smoothstep(a, half_width_m))
        } else {
            Grip::blend(median, shoulder, smoothstep(a, inner))
        }
    }
}

impl Default for Surfaces {
    fn default() -> Surfaces {
        Surfaces::DEFAULT
    }
}

/// The smoothstep from 0 to 1 across the border at `border` (module docs).
fn smoothstep(x: f64, border: f64) -> f64 {
    let u = ((x - border) / BORDER_BLEND_M + 0.5).clamp(0.0, 1.0);
    u * u * (3.0 - 2.0 * u)
}

serialize_as_name!(Surface);
