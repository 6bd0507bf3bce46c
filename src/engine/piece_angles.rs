//! Sines and cosines of the deck's angles across one quadrature piece, by angle addition.
//!
//! On a moving deck a quadrature piece samples the IMU's attitude ten times (its ends and its 8
//! nodes), and each sample takes the sine and cosine of up to seven angles: the sways' phase,
//! the heading, the pitch and the roll, and the two gimbal angles. Through the C library each
//! costs about 130 instructions, half of what a sample costs. Across a piece none of them moves
//! far from its value at the piece's middle `a0` (a piece is a third of a sway period, 60 deg
//! of phase either side; the gimbals turn at most 30 deg a piece; the pitch and roll are within
//! 45 deg of 0), so the piece takes each angle's sine and cosine once, there, and each sample's
//! by angle addition,
//!
//! ```text
//! sin(a0 + d) = sin(a0) cos(d) + cos(a0) sin(d),    cos(a0 + d) = cos(a0) cos(d) - sin(a0) sin(d)
//! ```
//!
//! with `sin d` and `cos d` from their Taylor series, which for `|d| <= pi/2` reach 1e-18
//! within 12 terms ([`sin_cos_small`]). `d = a - a0` is exact (the two are within a factor of
//! two of each other, or `d` is as small as the rounding of `a` itself), so the result is the
//! sine of the same angle to a few units in the last place, as the C library's is to one.
//! An angle farther than `pi/2` from its base (which no piece's sample is) takes the library's.

/// The angles whose sines and cosines the deck's attitude takes ([`crate::engine::vehicle`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeckAngle {
    /// The pitch sway's phase `2 pi t / T_pitch` (also the roll's when their periods agree).
    PitchPhase,
    /// The roll sway's phase `2 pi t / T_roll`.
    RollPhase,
    /// The yaw sway's phase `2 pi t / T_yaw`.
    YawPhase,
    /// The heading `psi`.
    Heading,
    /// The pitch angle `theta`.
    Pitch,
    /// The roll angle `gamma`.
    Roll,
    /// The outer gimbal angle `alpha` as it stands on the deck.
    Outer,
    /// The inner gimbal angle `beta`.
    Inner,
}

/// How many [`DeckAngle`]s there are.
const DECK_ANGLES: usize = 8;

/// Where a sine and cosine come from.
pub trait SinCos {
    /// The sine and cosine of `rad`, which is the deck's angle `angle` at some instant.
    fn sin_cos(&self, angle: DeckAngle, rad: f64) -> (f64, f64);
}

/// The C library's sine and cosine, for any angle at any instant: what a vehicle at rest and a
/// lone sample take, to the bit as before.
#[derive(Clone, Copy, Debug, Default)]
pub struct Libm;

impl SinCos for Libm {
    fn sin_cos(&self, _angle: DeckAngle, rad: f64) -> (f64, f64) {
        rad.sin_cos()
    }
}

/// An angle whose sine and cosine are known: the base of angle addition.
#[derive(Clone, Copy, Debug, PartialEq)]
struct KnownAngle {
    rad: f64,
    sin: f64,
    cos: f64,
}

impl KnownAngle {
    fn new(rad: f64) -> Self {
        // The still angles' base (the pitch and roll's, a still sway's phase) costs nothing.
        let (sin, cos) = if rad == 0.0 {
            (0.0, 1.0)
        } else {
            rad.sin_cos()
        };
        Self { rad, sin, cos }
    }

    /// The sine and cosine of `rad` by angle addition from this one (module doc).
    #[inline]
    fn sin_cos_of(&self, rad: f64) -> (f64, f64) {
        let d = rad - self.rad;
        if d == 0.0 {
            // An angle that holds still across the piece (the gimbal that does not turn, the
            // heading between course changes): the base itself, as the series would give it.
            return (self.sin, self.cos);
        }
        if !within_series(d) {
            return rad.sin_cos();
        }
        let (s, c) = sin_cos_small(d);
        (self.sin * c + self.cos * s, self.cos * c - self.sin * s)
    }
}

/// The deck's angles at a piece's middle, each with its sine and cosine: every sample of the
/// piece takes its sines and cosines from these by angle addition (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PieceAngles {
    bases: [KnownAngle; DECK_ANGLES],
}

impl PieceAngles {
    /// The bases `base(angle)` for each angle, their sines and cosines from the C library.
    pub fn new(base: impl Fn(DeckAngle) -> f64) -> Self {
        use DeckAngle::*;
        let order = [
            PitchPhase, RollPhase, YawPhase, Heading, Pitch, Roll, Outer, Inner,
        ];
        Self {
            bases: order.map(|angle| KnownAngle::new(base(angle))),
        }
    }
}

impl SinCos for PieceAngles {
    #[inline]
    fn sin_cos(&self, angle: DeckAngle, rad: f64) -> (f64, f64) {
        self.bases[angle as usize].sin_cos_of(rad)
    }
}

/// `(sin x, cos x)` for `|x| <= pi/2` by their Taylor series in Horner form (the leading terms added last, so that
/// the small angle's sine is `x` plus its correction): the first
/// neglected terms, `x^23 / 23!` and `x^24 / 24!`, are below 1.3e-18 there. Outside, the C
/// library's.
#[inline]
pub fn sin_cos_small(x: f64) -> (f64, f64) {
    if !within_series(x) {
        return x.sin_cos();
    }
    let x2 = x * x;
    // 1/(2k+1)! and 1/(2k)!, k = 11 down to 1: each Horner step multiplies by x^2.
    // Written out (a loop is not unrolled), plain products and sums: `mul_add` is a library
    // call where the target has no FMA.
    let (a, b) = (&SIN_COEFFICIENTS, &COS_COEFFICIENTS);
    let s = a[11] * x2 + a[10];
    let c = b[11] * x2 + b[10];
    let s = (s * x2 + a[9]) * x2 + a[8];
    let c = (c * x2 + b[9]) * x2 + b[8];
    let s = (s * x2 + a[7]) * x2 + a[6];
    let c = (c * x2 + b[7]) * x2 + b[6];
    let s = (s * x2 + a[5]) * x2 + a[4];
    let c = (c * x2 + b[5]) * x2 + b[4];
    let s = ((s * x2 + a[3]) * x2 + a[2]) * x2 + a[1];
    let c = ((c * x2 + b[3]) * x2 + b[2]) * x2 + b[1];
    (x + x * (s * x2), 1.0 + c * x2)
}

/// Whether `x` is where [`sin_cos_small`]'s series holds, `|x| <= pi/2` (not a NaN).
fn within_series(x: f64) -> bool {
    x.abs() <= std::f64::consts::FRAC_PI_2
}

/// `(-1)^k / (2k+1)!`, k = 0..=11.
const SIN_COEFFICIENTS: [f64; 12] = taylor_coefficients(1);
/// `(-1)^k / (2k)!`, k = 0..=11.
const COS_COEFFICIENTS: [f64; 12] = taylor_coefficients(0);

/// `(-1)^k / (2k + first)!`, k = 0..=11, by repeated division (exact enough: each step rounds
/// once, 12 roundings of 1.1e-16 at most).
const fn taylor_coefficients(first: u32) -> [f64; 12] {
    let mut out = [0.0; 12];
    let mut term = 1.0;
    let mut n = 1;
    while n <= first {
        term /= n as f64;
        n += 1;
    }
    let mut k = 0;
    while k < 12 {
        out[k] = term;
        term = -term / ((n * (n + 1)) as f64);
        n += 2;
        k += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn the_small_angle_series_is_the_library_sine_and_cosine_to_a_few_ulp() {
        let n = 20_000;
        for i in 0..=n {
            let x = -FRAC_PI_2 + std::f64::consts::PI * i as f64 / n as f64;
            let (s, c) = sin_cos_small(x);
            let (s0, c0) = x.sin_cos();
            assert!((s - s0).abs() <= 4e-16, "sin({x}): {s} vs {s0}");
            assert!((c - c0).abs() <= 4e-16, "cos({x}): {c} vs {c0}");
        }
        assert_eq!(sin_cos_small(0.0), (0.0, 1.0));
        assert_eq!(sin_cos_small(3.0), 3f64.sin_cos(), "outside: the library's");
    }

    #[test]
    fn angle_addition_from_a_far_base_is_the_library_sine_of_the_same_angle() {
        // A gimbal 72 h into a continuous turn at 9 deg/s: 2.3e6 rad.
        let base = 2.3e6;
        let angles = PieceAngles::new(|_| base);
        for k in -100..=100 {
            let a = base + 0.015 * k as f64;
            let (s, c) = angles.sin_cos(DeckAngle::Outer, a);
            let (s0, c0) = a.sin_cos();
            assert!((s - s0).abs() <= 6e-16 && (c - c0).abs() <= 6e-16, "at {a}");
        }
        let far = base + 2.0;
        assert_eq!(angles.sin_cos(DeckAngle::Inner, far), far.sin_cos());
        assert_eq!(Libm.sin_cos(DeckAngle::Heading, 0.3), 0.3f64.sin_cos());
    }

    #[test]
    fn the_series_coefficients_are_the_factorials() {
        assert_eq!(SIN_COEFFICIENTS[0], 1.0);
        assert_eq!(SIN_COEFFICIENTS[1], -1.0 / 6.0);
        assert_eq!(COS_COEFFICIENTS[1], -0.5);
        // 22! and 23!, each coefficient within its 12 roundings.
        let close = |got: f64, want: f64| ((got - want) / want).abs() < 2e-15;
        assert!(close(
            COS_COEFFICIENTS[11],
            -1.0 / 1.124_000_727_777_607_7e21
        ));
        assert!(close(SIN_COEFFICIENTS[11], -1.0 / 2.585_201_673_888_498e22));
    }
}
