//! The transcendental functions of the simulation core, on every target from the `libm` crate
//! (Rust's port of musl's libm), so that native and wasm32 builds compute the same bits.
//!
//! `f64::sin` and friends call the platform's C library natively and Rust's own libm in
//! wasm32; the two differ in the last bit now and then, and a learning controller (FMRLC) turns
//! such a bit into a different trajectory. `+ - * /`, `sqrt`, `mul_add`, `abs`, `floor` and
//! `%` are correctly rounded everywhere and stay as they are. The platform-dependent methods
//! are listed in `clippy.toml` (`disallowed-methods`), so clippy refuses them in the core.

/// `sin(x)`.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// `cos(x)`.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `(sin(x), cos(x))`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// The sine and cosine of angles near one whose sine and cosine are known: a plant step's four
/// RK4 stages evaluate the dynamics at angles within a step's motion of the step's start, so
/// the sines and cosines come from the start's by the angle-addition formulas,
/// `sin(x0 + d) = sin(x0) cos(d) + cos(x0) sin(d)`, with `sin(d)` and `cos(d)` by their
/// Taylor series (to `d^7` and `d^6`: the first terms left out are below 3e-17 for
/// `|d| <= 1/32`). Pure `+ - *`, so every target computes the same bits; within 2 ulp of
/// `libm`. Farther than 1/32 rad from the start it is [`sin_cos`] itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SinCosNear {
    x0: f64,
    s0: f64,
    c0: f64,
}

impl SinCosNear {
    /// How far from the start the series serve, rad.
    pub const REACH_RAD: f64 = 0.03125;

    /// The start `x0` (its sine and cosine by [`sin_cos`]).
    #[inline]
    pub fn new(x0: f64) -> Self {
        let (s0, c0) = sin_cos(x0);
        Self { x0, s0, c0 }
    }

    /// `(sin(x), cos(x))`.
    #[inline(always)]
    pub fn at(&self, x: f64) -> (f64, f64) {
        let d = x - self.x0;
        if d == 0.0 {
            // The start itself (a step's first stage).
            return (self.s0, self.c0);
        }
        if !(d.abs() <= Self::REACH_RAD) {
            return sin_cos(x);
        }
        near_series(self.s0, self.c0, d)
    }
}

/// `(sin(x0 + d), cos(x0 + d))` from `s0 = sin(x0)`, `c0 = cos(x0)` and `|d| <= 1/32` by the
/// angle-addition formulas and the series of [`SinCosNear`].
#[inline(always)]
fn near_series(s0: f64, c0: f64, d: f64) -> (f64, f64) {
    let d2 = d * d;
    let cd = 1.0 + d2 * (-1.0 / 2.0 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0)));
    let sd = d * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5_040.0))));
    (s0 * cd + c0 * sd, c0 * cd - s0 * sd)
}

/// `(sin(x), cos(x))` from a table at multiples of 1/32 rad and the series of [`SinCosNear`]
/// (the distance to the nearest multiple is at most 1/64): pure `+ - *` after the table,
/// whose entries are [`sin_cos`]'s, so every target computes the same bits; within 2 ulp of
/// [`sin_cos`] (`tests::tabled_sines_agree_with_libm_to_two_ulp`) for about a quarter of its
/// cost. The table spans `|x| <= 4` (the attitude and joint angles of a flight, 4 KiB);
/// beyond it, and for NaN, it is [`sin_cos`] itself. A plant step takes its start's sines and
/// cosines from here.
#[inline(always)]
pub fn sin_cos_tabled(x: f64) -> (f64, f64) {
    sin_cos_in(&SIN_COS_TABLE, x)
}

/// [`sin_cos_tabled`] with the table at hand.
#[inline(always)]
fn sin_cos_in(table: &[(f64, f64); TABLE_LEN], x: f64) -> (f64, f64) {
    if !(x.abs() <= TABLE_SPAN_RAD) {
        return sin_cos(x);
    }
    // The nearest multiple of 1/32 (ties to even) by adding and taking away 1.5 * 2^52, whose
    // sum's last bits count the multiples: `+ -` only, no rounding function (the baseline
    // x86-64 has none in hardware). `x * 32` is exact.
    const ROUNDER: f64 = 6_755_399_441_055_744.0;
    let t = x * TABLE_PER_RAD + ROUNDER;
    let d = x - (t - ROUNDER) / TABLE_PER_RAD;
    let from_low_end = t.to_bits().wrapping_sub(ROUNDER.to_bits()) as i64 + TABLE_HALF as i64;
    let (s0, c0) = table[from_low_end as usize];
    if d == 0.0 {
        // On a multiple: its entry (and sin(-0) = -0).
        return if x == 0.0 { (x, 1.0) } else { (s0, c0) };
    }
    near_series(s0, c0, d)
}

/// Multiples of `1 / TABLE_PER_RAD` rad in [`SIN_COS_TABLE`].
const TABLE_PER_RAD: f64 = 32.0;
/// [`SIN_COS_TABLE`] spans `[-TABLE_SPAN_RAD, TABLE_SPAN_RAD]`.
const TABLE_SPAN_RAD: f64 = 4.0;
/// The entries below zero.
const TABLE_HALF: usize = 32 * 4;
/// Its entries.
const TABLE_LEN: usize = 2 * TABLE_HALF + 1;

/// `sin_cos(k / 32)` for `k = -128 ..= 128`, computed once.
static SIN_COS_TABLE: std::sync::LazyLock<[(f64, f64); TABLE_LEN]> =
    std::sync::LazyLock::new(|| {
        std::array::from_fn(|i| sin_cos((i as f64 - TABLE_HALF as f64) / TABLE_PER_RAD))
    });

/// [`SinCosNear`] of `N` angles at once, by the same numbers, laid out angle by angle in
/// each quantity (the starts, their sines, their cosines) so that the series of all `N` run
/// as one vector computation where the target has vectors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SinCosNearMany<const N: usize> {
    x0: [f64; N],
    s0: [f64; N],
    c0: [f64; N],
}

impl<const N: usize> SinCosNearMany<N> {
    /// The starts `x0`, their sines and cosines by [`sin_cos_tabled`].
    #[inline(always)]
    pub fn new(x0: [f64; N]) -> Self {
        let table = &*SIN_COS_TABLE;
        let (mut s0, mut c0) = ([0.0; N], [0.0; N]);
        for i in 0..N {
            (s0[i], c0[i]) = sin_cos_in(table, x0[i]);
        }
        Self { x0, s0, c0 }
    }

    /// Angle `i`'s start `(sin(x0), cos(x0))`.
    #[inline]
    pub fn start(&self, i: usize) -> (f64, f64) {
        (self.s0[i], self.c0[i])
    }

    /// `(sin(x_i), cos(x_i))` for each angle: [`SinCosNear::at`]'s numbers.
    #[inline(always)]
    pub fn at(&self, x: &[f64; N]) -> [(f64, f64); N] {
        let mut d = [0.0; N];
        for i in 0..N {
            d[i] = x[i] - self.x0[i];
        }
        // Every angle within reach (the usual case: a step's stages): the series for all, the
        // start's own numbers where `d` is 0. Otherwise angle by angle.
        if d.iter()
            .fold(true, |near, d| near & (d.abs() <= SinCosNear::REACH_RAD))
        {
            let (mut s, mut c) = ([0.0; N], [0.0; N]);
            for i in 0..N {
                (s[i], c[i]) = near_series(self.s0[i], self.c0[i], d[i]);
            }
            let mut out = [(0.0, 0.0); N];
            for i in 0..N {
                out[i] = if d[i] == 0.0 {
                    (self.s0[i], self.c0[i])
                } else {
                    (s[i], c[i])
                };
            }
            out
        } else {
            let mut out = [(0.0, 0.0); N];
            for i in 0..N {
                out[i] = SinCosNear {
                    x0: self.x0[i],
                    s0: self.s0[i],
                    c0: self.c0[i],
                }
                .at(x[i]);
            }
            out
        }
    }
}

/// `tan(x)`.
#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

/// `asin(x)`.
#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// `acos(x)`.
#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// `atan(x)`.
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

/// `atan2(y, x)`: the angle of `(x, y)`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// `exp(x)`.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// `ln(x)`.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// `tanh(x)`.
#[inline]
pub fn tanh(x: f64) -> f64 {
    libm::tanh(x)
}

/// `sqrt(x^2 + y^2)` without overflow.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// `x^y`.
#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// The matrix exponential `e^A` by scaling and squaring with a Taylor series: only `+ - * /`,
/// so every target computes the same bits (nalgebra's `exp` chooses its scaling through the
/// platform's `log2`). Accurate to a few ulps for the small, well-conditioned matrices of the
/// controllers' reference models.
pub fn expm<const N: usize>(a: &[[f64; N]; N]) -> [[f64; N]; N] {
    // Scale by 2^-s so that the 1-norm is at most 1/2.
    let norm = (0..N)
        .map(|j| (0..N).map(|i| a[i][j].abs()).sum::<f64>())
        .fold(0.0, f64::max);
    if !norm.is_finite() {
        return [[f64::NAN; N]; N];
    }
    let mut s = 0u32;
    let mut scale = 1.0;
    while norm * scale > 0.5 && s < 1100 {
        scale *= 0.5;
        s += 1;
    }
    let x: [[f64; N]; N] = std::array::from_fn(|i| std::array::from_fn(|j| a[i][j] * scale));
    let mul = |p: &[[f64; N]; N], q: &[[f64; N]; N]| -> [[f64; N]; N] {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| (0..N).fold(0.0, |acc, k| acc + p[i][k] * q[k][j]))
        })
    };
    // Taylor: sum of x^k / k! for k <= 20 (the remainder is below 0.5^21 / 21!).
    let mut term: [[f64; N]; N] =
        std::array::from_fn(|i| std::array::from_fn(|j| f64::from(u8::from(i == j))));
    let mut sum = term;
    for k in 1..=20 {
        let next = mul(&term, &x);
        term = std::array::from_fn(|i| std::array::from_fn(|j| next[i][j] / f64::from(k)));
        for i in 0..N {
            for j in 0..N {
                sum[i][j] += term[i][j];
            }
        }
    }
    for _ in 0..s {
        sum = mul(&sum, &sum);
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sines_near_a_start_agree_with_libm_to_two_ulp() {
        // Starts over many turns, offsets across the series' reach and past it.
        let mut worst = 0.0f64;
        for i in 0..2_000 {
            let x0 = -300.0 + 0.3001 * f64::from(i);
            let near = SinCosNear::new(x0);
            assert_eq!(near.at(x0), sin_cos(x0), "exact at the start");
            for k in -40..=40 {
                let d =
                    SinCosNear::REACH_RAD * f64::from(k) / 40.0 * (1.0 + 1e-3 * f64::from(i % 7));
                let x = x0 + d;
                let (s, c) = near.at(x);
                let (ls, lc) = sin_cos(x);
                if d.abs() > SinCosNear::REACH_RAD {
                    assert_eq!((s, c), (ls, lc), "beyond the reach it is libm's");
                    continue;
                }
                // In units of the last place of a number of magnitude 1 (2^-52).
                let ulp = f64::EPSILON;
                worst = worst.max((s - ls).abs() / ulp).max((c - lc).abs() / ulp);
            }
        }
        assert!(worst <= 2.0, "worst difference {worst} ulp");
        assert!(worst > 0.0, "the series are not libm's own bits");
        let (s, c) = SinCosNear::new(1.0).at(f64::NAN);
        assert!(s.is_nan() && c.is_nan(), "NaN in, NaN out");
    }

    #[test]
    fn tabled_sines_agree_with_libm_to_two_ulp() {
        // Across the table and past its ends; the multiples themselves, and halfway between.
        let mut worst = 0.0f64;
        let mut differ = 0;
        for i in -90_000..=90_000 {
            let x = f64::from(i) * 4.5e-5 + 1e-9 * f64::from(i % 13);
            let (s, c) = sin_cos_tabled(x);
            let (ls, lc) = sin_cos(x);
            if x.abs() > TABLE_SPAN_RAD {
                assert_eq!((s, c), (ls, lc), "beyond the table it is libm's");
                continue;
            }
            let ulp = f64::EPSILON;
            worst = worst.max((s - ls).abs() / ulp).max((c - lc).abs() / ulp);
            differ += usize::from((s, c) != (ls, lc));
        }
        for k in -128..=128 {
            let x = f64::from(k) / 32.0;
            assert_eq!(
                sin_cos_tabled(x),
                sin_cos(x),
                "a multiple of 1/32 is its entry"
            );
        }
        assert!(worst <= 2.0, "worst difference {worst} ulp");
        assert!(
            differ > 1_000,
            "the series are not libm's own bits ({differ} differ)"
        );
        let (s, c) = sin_cos_tabled(f64::NAN);
        assert!(s.is_nan() && c.is_nan(), "NaN in, NaN out");
        assert_eq!(
            sin_cos_tabled(-0.0).0.to_bits(),
            (-0.0f64).to_bits(),
            "sin(-0) = -0"
        );
    }

    proptest::proptest! {
        /// The five angles side by side give each angle's own [`SinCosNear`] bits: all within
        /// reach (the vector path), some at their start, some beyond the reach or NaN (the
        /// angle-by-angle path).
        #[test]
        fn many_angles_near_their_starts_are_each_angles_own_bits(
            x0 in proptest::array::uniform5(-20.0..20.0f64),
            d in proptest::array::uniform5(-0.03125..0.03125f64),
            kind in proptest::array::uniform5(0..12u8),
        ) {
            // Four cases in ten have every angle at its start or within reach.
            let x: [f64; 5] = std::array::from_fn(|i| match kind[i] {
                0 => x0[i],
                1 => f64::NAN,
                2 => x0[i] + 1.5 * d[i] + 0.04_f64.copysign(d[i]),
                _ => x0[i] + d[i],
            });
            let many = SinCosNearMany::new(x0).at(&x);
            for i in 0..5 {
                let (s0, c0) = sin_cos_tabled(x0[i]);
                let one = SinCosNear { x0: x0[i], s0, c0 }.at(x[i]);
                proptest::prop_assert_eq!(many[i].0.to_bits(), one.0.to_bits(), "sin {}", i);
                proptest::prop_assert_eq!(many[i].1.to_bits(), one.1.to_bits(), "cos {}", i);
            }
        }
    }

    #[test]
    fn expm_of_a_rotation_generator_and_against_nalgebra() {
        let t = 0.7;
        let r = expm(&[[0.0, -t], [t, 0.0]]);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-15;
        assert!(close(r[0][0], cos(t)) && close(r[0][1], -sin(t)));
        assert!(close(r[1][0], sin(t)) && close(r[1][1], cos(t)));
        // A reference model's augmented matrix (w = 12 rad/s, zeta = 0.9, dt = 10 ms).
        let (w, z, dt) = (12.0, 0.9, 0.01);
        let a = [
            [0.0, dt, 0.0],
            [-w * w * dt, -2.0 * z * w * dt, w * w * dt],
            [0.0, 0.0, 0.0],
        ];
        let e = expm(&a);
        let n = nalgebra::Matrix3::from_fn(|i, j| a[i][j]).exp();
        for i in 0..3 {
            for j in 0..3 {
                assert!((e[i][j] - n[(i, j)]).abs() < 1e-14, "{i}{j}");
            }
        }
        // A large norm goes through the squaring.
        let big = expm(&[[-40.0]]);
        assert!((big[0][0] / exp(-40.0) - 1.0).abs() < 1e-12);
    }

    /// The wrappers compute what their names say (within an ulp or two of the platform's).
    #[test]
    #[allow(clippy::disallowed_methods)]
    fn agree_with_the_platform_within_rounding() {
        let xs = [-3.0, -1.2, -0.5, 0.0, 1e-9, 0.3, 0.7, 1.5, 2.9, 10.0];
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(1.0);
        for x in xs {
            assert!(close(sin(x), x.sin()), "sin {x}");
            assert!(close(cos(x), x.cos()), "cos {x}");
            let (s, c) = sin_cos(x);
            assert!(close(s, x.sin()) && close(c, x.cos()), "sin_cos {x}");
            assert!(close(atan2(x, 0.7), x.atan2(0.7)), "atan2 {x}");
            assert!(close(exp(x), x.exp()), "exp {x}");
            assert!(close(tanh(x), x.tanh()), "tanh {x}");
            assert!(close(atan(x), x.atan()), "atan {x}");
            assert!(close(hypot(x, 2.0), x.hypot(2.0)), "hypot {x}");
            if x.abs() <= 1.0 {
                assert!(close(asin(x), x.asin()) && close(acos(x), x.acos()), "{x}");
            }
            if x > 0.0 {
                assert!(
                    close(ln(x), x.ln()) && close(pow(x, 1.5), x.powf(1.5)),
                    "{x}"
                );
            }
        }
        assert!(close(tan(0.4), 0.4f64.tan()));
    }
}
