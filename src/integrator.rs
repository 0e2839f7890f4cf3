//! Fixed-step integration: the classical fourth-order Runge-Kutta method on a fixed-size state,
//! allocation-free.

/// The right-hand side `f` of `dy/dt = f(y)` on a state of `N` numbers.
pub trait Derivative<const N: usize> {
    /// Why `f` could not be evaluated.
    type Error;
    /// `f(y)`.
    fn derivative(&mut self, y: &[f64; N]) -> Result<[f64; N], Self::Error>;
}

impl<const N: usize, E, F: FnMut(&[f64; N]) -> Result<[f64; N], E>> Derivative<N> for F {
    type Error = E;
    #[inline(always)]
    fn derivative(&mut self, y: &[f64; N]) -> Result<[f64; N], E> {
        self(y)
    }
}

/// One RK4 step of `dy/dt = f(y)` (time-invariant within the step: inputs are held) of size
/// `dt`, in place. If `f` fails at any stage, `y` is left unchanged and the error returned.
///
/// The four stages are one loop, so `f` is called from one place and a caller can inline it
/// once (the plant step inlines its whole evaluation). The arithmetic is the textbook form's,
/// in its order: stage `k + 1` at `y + h_k k_k` with `h = (dt/2, dt/2, dt)`, and
/// `y + dt/6 (((k1 + 2 k2) + 2 k3) + k4)`.
///
/// `f` is a closure, or a [`Derivative`] whose method is always inlined (a closure is a
/// function of its own, compiled for the baseline instruction set when the compiler does not
/// inline it: the plant step's AVX build passes a [`Derivative`]).
#[inline(always)]
pub fn rk4_step<const N: usize, E>(
    y: &mut [f64; N],
    dt: f64,
    mut f: impl Derivative<N, Error = E>,
) -> Result<(), E> {
    let half = 0.5 * dt;
    let to_next = [half, half, dt];
    let mut at = *y;
    let mut sum = [0.0; N];
    for stage in 0..4 {
        let k = f.derivative(&at)?;
        match stage {
            0 => sum = k,
            3 => {
                for i in 0..N {
                    sum[i] += k[i];
                }
            }
            _ => {
                for i in 0..N {
                    sum[i] += 2.0 * k[i];
                }
            }
        }
        if stage < 3 {
            for i in 0..N {
                at[i] = y[i] + to_next[stage] * k[i];
            }
        }
    }
    for i in 0..N {
        y[i] += dt / 6.0 * sum[i];
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math;

    #[test]
    fn rk4_is_fourth_order_on_the_harmonic_oscillator() {
        // y'' = -y, y(0) = 1: after t = 1, y = cos(1). Halving dt divides the error by ~16.
        let err = |dt: f64| {
            let mut y = [1.0, 0.0];
            let n = (1.0 / dt).round() as usize;
            for _ in 0..n {
                rk4_step::<2, ()>(&mut y, dt, |s: &[f64; 2]| Ok([s[1], -s[0]])).unwrap();
            }
            (y[0] - math::cos(1.0)).abs()
        };
        let ratio = err(0.1) / err(0.05);
        assert!((14.0..18.0).contains(&ratio), "ratio {ratio}");
    }

    #[test]
    fn a_failing_stage_leaves_the_state_unchanged() {
        let mut y = [1.0, 2.0];
        let mut calls = 0;
        let r = rk4_step(&mut y, 0.1, |s: &[f64; 2]| {
            calls += 1;
            if calls == 3 {
                Err("boom")
            } else {
                Ok([s[1], s[0]])
            }
        });
        assert_eq!(r, Err("boom"));
        assert_eq!(y, [1.0, 2.0]);
    }
}
