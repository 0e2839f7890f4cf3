//! Fixed-step integration: the classical fourth-order Runge-Kutta method on a fixed-size state,
//! allocation-free.

/// One RK4 step of `dy/dt = f(y)` (time-invariant within the step: inputs are held) of size
/// `dt`, in place. If `f` fails at any stage, `y` is left unchanged and the error returned.
#[inline]
pub fn rk4_step<const N: usize, E>(
    y: &mut [f64; N],
    dt: f64,
    mut f: impl FnMut(&[f64; N]) -> Result<[f64; N], E>,
) -> Result<(), E> {
    let k1 = f(y)?;
    let mut tmp = [0.0; N];
    for i in 0..N {
        tmp[i] = y[i] + 0.5 * dt * k1[i];
    }
    let k2 = f(&tmp)?;
    for i in 0..N {
        tmp[i] = y[i] + 0.5 * dt * k2[i];
    }
    let k3 = f(&tmp)?;
    for i in 0..N {
        tmp[i] = y[i] + dt * k3[i];
    }
    let k4 = f(&tmp)?;
    for i in 0..N {
        y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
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
                rk4_step::<2, ()>(&mut y, dt, |s| Ok([s[1], -s[0]])).unwrap();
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
        let r = rk4_step(&mut y, 0.1, |s| {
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
