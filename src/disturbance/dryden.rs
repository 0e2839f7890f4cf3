//! Dryden turbulence (MIL-F-8785C, MIL-HDBK-1797 low-altitude form), one axis at a time, as
//! an exactly discretized linear filter driven by seeded white noise.
//!
//! Low altitude (h < 1000 ft, h in feet, W20 the wind speed at 20 ft):
//! `sigma_w = 0.1 W20`, `sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4`,
//! `L_w = h`, `L_u = L_v = h / (0.177 + 0.000823 h)^1.2`. With the advection speed `V` (the
//! speed at which the frozen field passes the vehicle; the standard assumes a flying aircraft,
//! so a hovering vehicle needs it given explicitly) each component's time scale is `T = L / V`:
//! - longitudinal u: autocorrelation `sigma^2 exp(-|tau| / T)` (filter `1 / (1 + T s)`),
//! - transverse v and w: `sigma^2 (1 - |tau| / (2 T)) exp(-|tau| / T)` (filter
//!   `(1 + sqrt(3) T s) / (1 + T s)^2`).
//!
//! The filter is discretized exactly (Van Loan's method through [`crate::math::expm`]) and its
//! noise is scaled so that the realized stationary standard deviation **is** the configured
//! one at any time step; the state starts from the stationary distribution (no transient).
//! (RotorPy's Dryden filter feeds unscaled discrete noise, so its realized RMS depends on the
//! time step.)

use crate::math;
use crate::random::Rng;

/// Feet per metre.
const FT_PER_M: f64 = 1.0 / 0.3048;

/// The low-altitude model's intensities and length scales at an altitude.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct DrydenScales {
    /// Standard deviations along the mean-wind (u), lateral (v) and vertical (w) axes, m/s.
    pub sigma_m_s: [f64; 3],
    /// Length scales L_u, L_v, L_w, m.
    pub length_m: [f64; 3],
}

impl DrydenScales {
    /// MIL-F-8785C low altitude: `altitude_m` clamped to [10 ft, 1000 ft] (the form's range),
    /// `wind20_m_s` the mean wind speed 20 ft above ground.
    pub fn low_altitude(altitude_m: f64, wind20_m_s: f64) -> Self {
        let h_ft = (altitude_m * FT_PER_M).clamp(10.0, 1000.0);
        let k = 0.177 + 0.000823 * h_ft;
        let sigma_w = 0.1 * wind20_m_s;
        let sigma_uv = sigma_w / math::pow(k, 0.4);
        let l_w_ft = h_ft;
        let l_uv_ft = h_ft / math::pow(k, 1.2);
        Self {
            sigma_m_s: [sigma_uv, sigma_uv, sigma_w],
            length_m: [l_uv_ft / FT_PER_M, l_uv_ft / FT_PER_M, l_w_ft / FT_PER_M],
        }
    }
}

/// Which Dryden shape a component has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// First order: `1 / (1 + T s)` (the longitudinal component).
    Longitudinal,
    /// Second order: `(1 + sqrt(3) T s) / (1 + T s)^2` (lateral and vertical).
    Transverse,
}

/// One component's discrete filter (a system: no state).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrydenFilter {
    /// Shape.
    pub shape: Shape,
    /// Standard deviation, m/s.
    pub sigma_m_s: f64,
    /// Time scale `T = L / V`, s.
    pub time_scale_s: f64,
    /// Step, s.
    pub dt_s: f64,
    phi: [[f64; 2]; 2],
    /// Cholesky factor of the discrete noise covariance.
    noise: [[f64; 2]; 2],
    /// Cholesky factor of the stationary covariance (for the first state).
    stationary: [[f64; 2]; 2],
    output: [f64; 2],
}

/// One component's evolving state.
#[derive(Clone, Debug, PartialEq)]
pub struct DrydenState {
    x: [f64; 2],
    rng: Rng,
}

impl DrydenFilter {
    /// The filter of `shape` with standard deviation `sigma_m_s`, time scale `T` (> 0) and step
    /// `dt_s` (> 0).
    pub fn new(shape: Shape, sigma_m_s: f64, time_scale_s: f64, dt_s: f64) -> Self {
        let t = time_scale_s;
        // x' = A x + B eta, y = C x, eta white with unit intensity.
        let (a, b, c) = match shape {
            Shape::Longitudinal => ([[-1.0 / t, 0.0], [0.0, -1.0 / t]], [1.0, 0.0], [1.0, 0.0]),
            Shape::Transverse => (
                [[0.0, 1.0], [-1.0 / (t * t), -2.0 / t]],
                [0.0, 1.0],
                [1.0, 3f64.sqrt() * t],
            ),
        };
        let q = [[b[0] * b[0], b[0] * b[1]], [b[1] * b[0], b[1] * b[1]]];
        // Stationary covariance for unit intensity, then the intensity that gives sigma.
        let p_unit = lyapunov(&a, &q);
        let var_unit = quad(&c, &p_unit);
        let scale = if var_unit > 0.0 {
            sigma_m_s * sigma_m_s / var_unit
        } else {
            0.0
        };
        let p = p_unit.map(|r| r.map(|v| v * scale));
        // Van Loan: exp([[-A, Q], [0, A^T]] dt) = [[., Phi^-1 Qd], [0, Phi^T]].
        let mut m = [[0.0; 4]; 4];
        for i in 0..2 {
            for j in 0..2 {
                m[i][j] = -a[i][j] * dt_s;
                m[i][j + 2] = q[i][j] * scale * dt_s;
                m[i + 2][j + 2] = a[j][i] * dt_s;
            }
        }
        let e = math::expm(&m);
        let phi = [[e[2][2], e[3][2]], [e[2][3], e[3][3]]];
        let e12 = [[e[0][2], e[0][3]], [e[1][2], e[1][3]]];
        let mut qd = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                qd[i][j] = phi[i][0] * e12[0][j] + phi[i][1] * e12[1][j];
            }
        }
        // Symmetrize (rounding).
        let off = 0.5 * (qd[0][1] + qd[1][0]);
        qd[0][1] = off;
        qd[1][0] = off;
        Self {
            shape,
            sigma_m_s,
            time_scale_s,
            dt_s,
            phi,
            noise: cholesky(&qd),
            stationary: cholesky(&p),
            output: c,
        }
    }

    /// A state drawn from the stationary distribution, with its own noise stream.
    pub fn start(&self, mut rng: Rng) -> DrydenState {
        let n = [rng.standard_normal(), rng.standard_normal()];
        let l = &self.stationary;
        DrydenState {
            x: [l[0][0] * n[0], l[1][0] * n[0] + l[1][1] * n[1]],
            rng,
        }
    }

    /// The component's value now, m/s.
    pub fn output(&self, s: &DrydenState) -> f64 {
        self.output[0] * s.x[0] + self.output[1] * s.x[1]
    }

    /// Advance by one step.
    pub fn step(&self, s: &mut DrydenState) {
        let n = [s.rng.standard_normal(), s.rng.standard_normal()];
        let l = &self.noise;
        let p = &self.phi;
        let x = s.x;
        s.x = [
            p[0][0] * x[0] + p[0][1] * x[1] + l[0][0] * n[0],
            p[1][0] * x[0] + p[1][1] * x[1] + l[1][0] * n[0] + l[1][1] * n[1],
        ];
    }

    /// The theoretical normalized autocorrelation at lag `tau_s`.
    pub fn autocorrelation(&self, tau_s: f64) -> f64 {
        let r = tau_s.abs() / self.time_scale_s;
        match self.shape {
            Shape::Longitudinal => math::exp(-r),
            Shape::Transverse => (1.0 - 0.5 * r) * math::exp(-r),
        }
    }
}

/// `c^T P c`.
fn quad(c: &[f64; 2], p: &[[f64; 2]; 2]) -> f64 {
    c[0] * (p[0][0] * c[0] + p[0][1] * c[1]) + c[1] * (p[1][0] * c[0] + p[1][1] * c[1])
}

/// The symmetric P with `A P + P A^T + Q = 0` (A stable), by solving for (p11, p12, p22).
fn lyapunov(a: &[[f64; 2]; 2], q: &[[f64; 2]; 2]) -> [[f64; 2]; 2] {
    let m = [
        [2.0 * a[0][0], 2.0 * a[0][1], 0.0],
        [a[1][0], a[0][0] + a[1][1], a[0][1]],
        [0.0, 2.0 * a[1][0], 2.0 * a[1][1]],
    ];
    let r = [-q[0][0], -q[0][1], -q[1][1]];
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&m);
    let solve = |k: usize| {
        let mut mk = m;
        for i in 0..3 {
            mk[i][k] = r[i];
        }
        det(&mk) / d
    };
    let (p11, p12, p22) = (solve(0), solve(1), solve(2));
    [[p11, p12], [p12, p22]]
}

/// The lower Cholesky factor of a symmetric positive semi-definite 2x2 matrix.
fn cholesky(p: &[[f64; 2]; 2]) -> [[f64; 2]; 2] {
    let l11 = p[0][0].max(0.0).sqrt();
    let l21 = if l11 > 0.0 { p[1][0] / l11 } else { 0.0 };
    let l22 = (p[1][1] - l21 * l21).max(0.0).sqrt();
    [[l11, 0.0], [l21, l22]]
}
