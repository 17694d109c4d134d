//! The maths shim's identities (`core/src/math.rs`: `cos_atan`, `sin_2atan`,
//! `cos_asin_clamped`) against libm's compositions, on a dense grid and on random samples over
//! the ranges the model feeds them and beyond (`docs/performance.md`, "Identities").
//!
//! The bound: the identity's own rounding (a handful of correctly rounded + * / sqrt, within
//! 3 ulp of the result) plus the libm composition's, which is libm's inner function's error
//! (under 1 ulp of the angle) carried through the outer one's slope, and under 1 ulp of the
//! outer result. Where the slope is large (cos near pi/2) the identity is the more accurate of
//! the two.

use errant_core::math;
use errant_tests::SplitMix64;

fn ulp(x: f64) -> f64 {
    let a = x.abs();
    if a == 0.0 {
        f64::MIN_POSITIVE
    } else {
        f64::from_bits(a.to_bits() + 1) - a
    }
}

/// Worst |fast - libm| over `xs` in units of `ulp(libm)`, and whether each point is within the
/// bound 3 ulp(fast) + ulp(libm) + |slope| ulp(angle).
fn check(
    name: &str,
    xs: &mut dyn Iterator<Item = f64>,
    fast: fn(f64) -> f64,
    angle: fn(f64) -> f64,
    outer: fn(f64) -> f64,
    slope: fn(f64) -> f64,
) {
    let mut worst = 0.0f64;
    let mut worst_x = 0.0;
    let mut worst_ratio = 0.0f64;
    let mut n = 0u64;
    for x in xs {
        n += 1;
        let theta = angle(x);
        let want = outer(theta);
        let got = fast(x);
        let diff = (got - want).abs();
        let bound = 3.0 * ulp(got) + ulp(want) + slope(theta).abs() * ulp(theta);
        assert!(
            diff <= bound,
            "{name}({x:e}): {got:e} against libm's {want:e} (|diff| {diff:e} > {bound:e})"
        );
        worst_ratio = worst_ratio.max(diff / bound);
        // In ulp where libm's composition is itself good to an ulp (its slope term small).
        if slope(theta).abs() * ulp(theta) <= ulp(want) {
            let in_ulp = diff / ulp(want);
            if in_ulp > worst {
                worst = in_ulp;
                worst_x = x;
            }
        }
    }
    println!(
        "{name}: {n} points; worst {worst:.2} ulp of libm's result where libm's own is within \
         1 ulp (at {worst_x:e}); worst |diff| / bound {worst_ratio:.3}"
    );
}

/// A dense grid over [-a, a] and log-spaced magnitudes to 1e8 of both signs, and random
/// samples of both.
fn points(a: f64, seed: u64) -> impl Iterator<Item = f64> {
    let grid = (0..=400_000).map(move |k| -a + 2.0 * a * k as f64 / 400_000.0);
    let logs = (0..=16_000).flat_map(|k| {
        let m = 10f64.powf(-8.0 + 16.0 * k as f64 / 16_000.0);
        [m, -m]
    });
    let mut rng = SplitMix64(seed);
    let random = (0..200_000).map(move |k| {
        if k % 2 == 0 {
            rng.uniform(-a, a)
        } else {
            10f64.powf(rng.uniform(-8.0, 8.0)) * if k % 4 == 1 { 1.0 } else { -1.0 }
        }
    });
    grid.chain(logs).chain(random)
}

#[test]
fn cos_atan_matches_libm() {
    // The tyre feeds it rBx2 kappa (|kappa| <= 22), rBy2 alpha and B_t alpha (|alpha| <= pi/2):
    // a few hundred at most for the presets.
    check(
        "cos_atan",
        &mut points(1000.0, 1),
        math::cos_atan,
        math::atan,
        math::cos,
        math::sin,
    );
}

#[test]
fn sin_2atan_matches_libm() {
    // The cornering stiffness feeds it Fz / (pKy2 Fz0) >= 0, under 10 for any sane load; both
    // signs are checked.
    check(
        "sin_2atan",
        &mut points(50.0, 2),
        math::sin_2atan,
        math::atan,
        |t| math::sin(2.0 * t),
        |t| 2.0 * math::cos(2.0 * t),
    );
}

#[test]
fn cos_asin_matches_libm() {
    // The wheel feeds it u_y / sigma_y, within [-1, 1] (and clamped there).
    let mut xs = points(1.0, 3).filter(|x| x.abs() <= 1.0).chain(
        // Near +-1, where 1 - x^2 would cancel.
        (1..=60).flat_map(|k| {
            let d = 2f64.powi(-k);
            [1.0 - d, -1.0 + d]
        }),
    );
    check(
        "cos_asin_clamped",
        &mut xs,
        math::cos_asin_clamped,
        math::asin_clamped,
        math::cos,
        math::sin,
    );
}
