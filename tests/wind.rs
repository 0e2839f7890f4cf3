//! The wind field: Dryden turbulence realizes the configured intensity and correlation time,
//! reproducibly from its seed; the MIL-F-8785C scales; gusts and the mean wind add up.
// The standard's formulas are checked with the platform's powf (an independent reference).
#![allow(clippy::disallowed_methods)]

use qms::disturbance::{
    DrydenFilter, DrydenScales, Gust, Shape, Turbulence, TurbulenceLevel, WindConfig, WindField,
};
use qms::random::{Rng, Stream};

/// Standard deviation and the integral of the normalized autocorrelation up to `max_lag` steps.
fn realized(filter: &DrydenFilter, steps: usize, max_lag: usize, seed: u64) -> (f64, f64) {
    let mut s = filter.start(Rng::new(seed, Stream::Turbulence { axis: 0 }));
    let xs: Vec<f64> = (0..steps)
        .map(|_| {
            filter.step(&mut s);
            filter.output(&s)
        })
        .collect();
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n;
    // The trapezoid over about 60 lags.
    let stride = (max_lag / 60).max(1);
    let mut integral = 0.0;
    for lag in (0..max_lag).step_by(stride) {
        let c = xs
            .iter()
            .zip(&xs[lag..])
            .map(|(a, b)| (a - mean) * (b - mean))
            .sum::<f64>()
            / (n - lag as f64);
        let w = if lag == 0 { 0.5 } else { 1.0 };
        integral += w * c / var * filter.dt_s * stride as f64;
    }
    (var.sqrt(), integral)
}

/// The theoretical integral of the normalized autocorrelation over the same lags.
fn theoretical_integral(filter: &DrydenFilter, max_lag: usize) -> f64 {
    let stride = (max_lag / 60).max(1);
    (0..max_lag)
        .step_by(stride)
        .map(|lag| {
            let w = if lag == 0 { 0.5 } else { 1.0 };
            w * filter.autocorrelation(lag as f64 * filter.dt_s) * filter.dt_s * stride as f64
        })
        .sum()
}

#[test]
fn dryden_realizes_its_rms_and_correlation_time() {
    // Moderate turbulence at 10 ft, passing at 5 m/s: T_u = T_v = 4.6 s, T_w = 0.61 s; 5,000
    // time scales of realization.
    let scales = DrydenScales::low_altitude(3.048, TurbulenceLevel::Moderate.wind20_m_s());
    for (i, shape) in [Shape::Longitudinal, Shape::Transverse, Shape::Transverse]
        .into_iter()
        .enumerate()
    {
        let t = scales.length_m[i] / 5.0;
        // Two time steps: the realized RMS must not depend on the step.
        for dt in [0.002, 0.01] {
            let f = DrydenFilter::new(shape, scales.sigma_m_s[i], t, dt);
            let steps = (5000.0 * t / dt) as usize;
            let max_lag = (3.0 * t / dt) as usize;
            let (sd, integral) = realized(&f, steps, max_lag, 11 + i as u64);
            let want = theoretical_integral(&f, max_lag);
            eprintln!(
                "axis {i}, dt {dt} s: sd {sd:.4} of {:.4} m/s, correlation integral {integral:.3} of {want:.3} s",
                scales.sigma_m_s[i]
            );
            assert!(
                (sd / scales.sigma_m_s[i] - 1.0).abs() < 0.1,
                "axis {i}, dt {dt}: sd {sd} against {}",
                scales.sigma_m_s[i]
            );
            assert!(
                (integral / want - 1.0).abs() < 0.1,
                "axis {i}, dt {dt}: correlation integral {integral} s against {want} s"
            );
        }
    }
}

#[test]
fn low_altitude_scales_follow_mil_f_8785c() {
    // At 10 ft with W20 = 30 kt: sigma_w = 0.1 W20, sigma_u = sigma_w / (0.177 + 0.000823 h)^0.4,
    // L_w = h, L_u = h / (0.177 + 0.000823 h)^1.2 (feet).
    let s = DrydenScales::low_altitude(3.048, 30.0 * 0.514_444);
    let k: f64 = 0.177 + 0.00823;
    let w20 = 30.0 * 0.514_444;
    assert!((s.sigma_m_s[2] - 0.1 * w20).abs() < 1e-12);
    assert!((s.sigma_m_s[0] - 0.1 * w20 / k.powf(0.4)).abs() < 1e-12);
    assert!((s.length_m[2] - 3.048).abs() < 1e-12);
    assert!((s.length_m[0] - 10.0 / k.powf(1.2) * 0.3048).abs() < 1e-9);
    // Below 10 ft the form holds at 10 ft; the scales grow with altitude.
    assert_eq!(DrydenScales::low_altitude(1.0, w20), s);
    let high = DrydenScales::low_altitude(100.0, w20);
    assert!(high.length_m[0] > s.length_m[0] && high.sigma_m_s[0] < s.sigma_m_s[0]);
    // The levels.
    assert!((TurbulenceLevel::Light.wind20_m_s() - 7.716_66).abs() < 1e-4);
    assert!((TurbulenceLevel::Severe.wind20_m_s() - 23.15).abs() < 1e-2);
    assert_eq!(
        TurbulenceLevel::parse("moderate"),
        Some(TurbulenceLevel::Moderate)
    );
    assert_eq!(TurbulenceLevel::parse("strong"), None);
}

fn turbulent(seed: u64) -> WindField {
    WindField::new(
        WindConfig {
            mean_m_s: [3.0, 4.0, 0.0],
            turbulence: Some(Turbulence {
                wind20_m_s: TurbulenceLevel::Light.wind20_m_s(),
                altitude_m: 3.048,
                advection_m_s: 5.0,
                seed,
            }),
            gusts: vec![Gust {
                start_s: 1.0,
                duration_s: 0.5,
                peak_m_s: [0.0, 0.0, 2.0],
            }],
        },
        0.001,
    )
}

#[test]
fn same_seed_same_wind_other_seed_other_wind() {
    let run = |field: &WindField| {
        let mut s = field.start();
        (0..2000)
            .map(|k| {
                field.step(&mut s);
                field.velocity_m_s(&s, k as f64 * 1e-3)
            })
            .collect::<Vec<_>>()
    };
    let a = run(&turbulent(5));
    assert_eq!(a, run(&turbulent(5)));
    assert_ne!(a, run(&turbulent(6)));
    // A copied state continues exactly.
    let f = turbulent(5);
    let mut s = f.start();
    for _ in 0..100 {
        f.step(&mut s);
    }
    let mut copy = s.clone();
    f.step(&mut s);
    f.step(&mut copy);
    assert_eq!(f.velocity_m_s(&s, 0.1), f.velocity_m_s(&copy, 0.1));
}

#[test]
fn mean_wind_gusts_and_turbulence_add_up() {
    let f = turbulent(5);
    let s = f.start();
    // The turbulence's u axis lies along the mean wind (3, 4, 0) / 5, v across it.
    assert!((f.axes[0][0] - 0.6).abs() < 1e-15 && (f.axes[0][1] - 0.8).abs() < 1e-15);
    assert!((f.axes[1][0] + 0.8).abs() < 1e-15 && (f.axes[1][1] - 0.6).abs() < 1e-15);
    let turb = f.turbulence_m_s(&s);
    let at = |t: f64| f.velocity_m_s(&s, t);
    let before = at(0.5);
    let mid = at(1.25);
    for k in 0..3 {
        let want = f.config.mean_m_s[k] + (0..3).map(|i| f.axes[i][k] * turb[i]).sum::<f64>();
        assert!((before[k] - want).abs() < 1e-12);
    }
    assert!(
        (mid[2] - before[2] - 2.0).abs() < 1e-12,
        "the gust's peak adds 2 m/s up"
    );
    assert!((mid[0] - before[0]).abs() < 1e-15);
    // No turbulence, no gusts: the mean wind alone, exactly.
    let calm = WindField::new(
        WindConfig {
            mean_m_s: [1.0, -2.0, 0.5],
            ..WindConfig::default()
        },
        0.001,
    );
    assert_eq!(calm.velocity_m_s(&calm.start(), 3.0), [1.0, -2.0, 0.5]);
}
