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
