//! Trajectories and the controllers' laws in isolation: quintic boundary conditions, RIC
//! disturbance rejection and its reference model, FMRLC learning.

use qms::control::{
    FmrlcChannelState, FmrlcConfig, ReferenceModel, RicChannelState, RicConfig, RicGains,
};
use qms::trajectory::{Boundary, Quintic};

#[test]
fn quintic_rest_to_rest_boundaries_and_peak_velocity() {
    let (x0, x1, t) = (-0.3, 1.2, 8.0);
    let q = Quintic::rest_to_rest(x0, x1, t);
    let a = q.sample(0.0);
    let b = q.sample(t);
    assert_eq!((a.pos, a.vel, a.acc), (x0, 0.0, 0.0));
    assert!((b.pos - x1).abs() < 1e-12 && b.vel.abs() < 1e-12 && b.acc.abs() < 1e-12);
    // Peak velocity at mid-time: 1.875 delta / T.
    let mid = q.sample(t / 2.0);
    assert!((mid.vel - 1.875 * (x1 - x0) / t).abs() < 1e-12);
    let max_v = (0..=8000)
        .map(|i| q.sample(i as f64 * t / 8000.0).vel)
        .fold(0.0, f64::max);
    assert!((max_v - 1.875 * (x1 - x0) / t).abs() < 1e-9);
    // Held outside the segment.
    assert_eq!(q.sample(-1.0).pos, x0);
    assert!((q.sample(t + 3.0).pos - x1).abs() < 1e-12);
}

#[test]
fn quintic_general_boundaries_are_met_and_consistent() {
    let s = Boundary {
        pos: 0.5,
        vel: -0.2,
        acc: 0.3,
    };
    let e = Boundary {
        pos: -1.0,
        vel: 0.4,
        acc: -0.1,
    };
    let t = 2.5;
    let q = Quintic::new(s, e, t);
    let a = q.sample(0.0);
    let b = q.sample(t);
    for (got, want) in [
        (a.pos, s.pos),
        (a.vel, s.vel),
        (a.acc, s.acc),
        (b.pos, e.pos),
        (b.vel, e.vel),
        (b.acc, e.acc),
    ] {
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    }
    // Rates are the derivatives of the positions.
    let h = 1e-6;
    for i in 1..10 {
        let tt = i as f64 * t / 10.0;
        let num_v = (q.sample(tt + h).pos - q.sample(tt - h).pos) / (2.0 * h);
        let num_a = (q.sample(tt + h).vel - q.sample(tt - h).vel) / (2.0 * h);
        assert!((num_v - q.sample(tt).vel).abs() < 1e-7);
        assert!((num_a - q.sample(tt).acc).abs() < 1e-7);
    }
}

#[test]
fn yaw_goes_the_short_way() {
    let q = Quintic::rest_to_rest_angle(3.0, -3.0, 1.0);
    // From 3.0 to -3.0 rad is 0.283 rad forward through pi, not 6 rad back.
    let end = q.sample(1.0).pos;
    assert!(
        (end - (3.0 + (2.0 * std::f64::consts::PI - 6.0))).abs() < 1e-12,
        "{end}"
    );
}

/// A unit-inertia double integrator with a constant disturbance: `J y'' = u + d`.
fn simulate_ric(
    g: &RicGains,
    j: f64,
    d: f64,
    steps: usize,
    dt: f64,
) -> (f64, RicChannelState, Vec<(f64, f64)>) {
    let mut s = RicChannelState::default();
    let (mut y, mut dy) = (0.0, 0.0);
    let mut trace = Vec::new();
    for _ in 0..steps {
        let u = s.update(g, (1.0, 0.0), (y, dy), dt, false, false);
        // Exact ZOH integration of the plant.
        let acc = (u + d) / j;
        y += dy * dt + 0.5 * acc * dt * dt;
        dy += acc * dt;
        trace.push((y, s.y_m));
    }
    (y, s, trace)
}

#[test]
fn ric_rejects_a_constant_disturbance_with_zero_steady_state_error() {
    let g = RicConfig::table2_literal().gains[2]; // Z: kp 5, kd 3, kp_i 5, kd_i 3, ki_i 1, tau_c 1
    let (y, s, _) = simulate_ric(&g, 1.0, -1.47, 60_000, 1e-3);
    assert!((y - 1.0).abs() < 1e-6, "steady-state error {}", 1.0 - y);
    // The internal loop's signal is the disturbance observer's estimate: u_k = -d at rest,
    // and the external loop's u_c goes to zero.
    assert!((s.u_k - 1.47).abs() < 1e-5, "u_k = {}", s.u_k);
    assert!(s.u_c.abs() < 1e-5);
    // The reference model's double integrator is what makes this complete: even without
    // the internal integral (ki_i = 0) the error vanishes, y_m settling at a fixed offset
    // e_m = -d / kp_i.
    let mut g0 = g;
    g0.ki_i = 0.0;
    let (y0, s0, _) = simulate_ric(&g0, 1.0, -1.47, 60_000, 1e-3);
    assert!(
        (y0 - 1.0).abs() < 1e-6,
        "error without integral {}",
        1.0 - y0
    );
    assert!((s0.y_m - y0 - 1.47 / g0.kp_i).abs() < 1e-4);
    // A plain PD (no internal loop at all) keeps an error d / kp.
    let mut pd = g;
    pd.kp_i = 0.0;
    pd.kd_i = 0.0;
    pd.ki_i = 0.0;
    let (y_pd, _, _) = simulate_ric(&pd, 1.0, -1.47, 60_000, 1e-3);
    assert!(
        (1.0 - y_pd - 1.47 / pd.kp).abs() < 1e-4,
        "PD error {}",
        1.0 - y_pd
    );
}

#[test]
fn ric_reference_model_is_driven_by_the_external_loop() {
    // tau_c y_m'' = u_c, propagated exactly: with the plant equal to the model (J = tau_c, no
    // disturbance) the plant follows the model exactly and u_k stays zero.
    let g = RicConfig::table2_literal().gains[2];
    let (_, _, trace) = simulate_ric(&g, g.tau_c, 0.0, 5000, 1e-3);
    for (y, y_m) in trace {
        assert!((y - y_m).abs() < 1e-12, "{y} vs {y_m}");
    }
    // One step by hand: y_m advances by dy_m dt + u_c/tau_c dt^2 / 2.
    let mut s = RicChannelState::default();
    let u = s.update(&g, (1.0, 0.0), (0.0, 0.0), 0.01, false, false);
    let u_c = g.kp * 1.0;
    assert!((u - u_c).abs() < 1e-15, "u_k is zero at the first step");
    assert!((s.y_m - 0.5 * u_c / g.tau_c * 1e-4).abs() < 1e-15);
    assert!((s.dy_m - u_c / g.tau_c * 0.01).abs() < 1e-15);
}

#[test]
fn ric_anti_windup_freezes_the_integral() {
    let g = RicConfig::table2_literal().gains[2];
    let mut s = RicChannelState::default();
    s.update(&g, (1.0, 0.0), (0.0, 0.0), 1e-3, false, false);
    for _ in 0..100 {
        s.update(&g, (1.0, 0.0), (-0.5, 0.0), 1e-3, true, false);
    }
    // y_m moved away from y, but the integral did not grow while saturated.
    assert!(s.integral.abs() < 1e-12);
}

/// A first-order-ish plant y'' = b u - 2 y' for FMRLC checks.
fn fmrlc_episode(
    state: &mut FmrlcChannelState,
    g: &qms::control::FmrlcGains,
    model: &ReferenceModel,
    dt: f64,
) -> f64 {
    let (mut y, mut dy) = (0.0, 0.0);
    state.initialized = false;
    let mut err2 = 0.0;
    for k in 0..400 {
        let r = if k < 200 { 1.0 } else { 0.0 };
        // The model state before this step's update is what y is compared with.
        let ym = if state.initialized { state.model[0] } else { y };
        err2 += (ym - y) * (ym - y);
        let u = state.update(g, model, r, y, dt, false);
        for _ in 0..10 {
            let acc = 4.0 * u - 2.0 * dy;
            dy += acc * dt / 10.0;
            y += dy * dt / 10.0;
        }
    }
    (err2 / 400.0).sqrt()
}

#[test]
fn fmrlc_learning_reduces_the_model_following_error() {
    let mut g = FmrlcConfig::tuned().gains[2];
    g.g_e = 1.0;
    g.g_c = 0.5;
    g.g_u = 1.0;
    g.g_ye = 2.0;
    g.g_yc = 0.5;
    g.g_p = 0.05;
    g.omega_m_rad_s = 3.0;
    let dt = 0.01;
    let model = ReferenceModel::new(g.omega_m_rad_s, g.zeta_m, dt);
    let mut s = FmrlcChannelState::new(&g);
    let first = fmrlc_episode(&mut s, &g, &model, dt);
    let mut last = first;
    for _ in 0..15 {
        last = fmrlc_episode(&mut s, &g, &model, dt);
    }
    assert!(
        last < 0.5 * first,
        "model-following RMS error {first} -> {last}"
    );
    assert_ne!(s.rules, qms::control::initial_rule_base(g.g_u));
}

#[test]
fn fmrlc_without_learning_never_changes_its_rules() {
    let g = FmrlcConfig::direct_fuzzy().gains[2];
    assert_eq!(g.g_p, 0.0);
    let dt = 0.01;
    let model = ReferenceModel::new(g.omega_m_rad_s, g.zeta_m, dt);
    let mut s = FmrlcChannelState::new(&g);
    let initial = s.rules;
    for _ in 0..5 {
        fmrlc_episode(&mut s, &g, &model, dt);
    }
    assert_eq!(s.rules, initial);
}

/// Every gain of every channel has its tooltip: the symbol, the paper's equation (RIC) or the
/// algorithm's part (FMRLC), the channel's unit and the accepted range; an unknown name has
/// none.
#[test]
fn every_gain_has_its_help_text() {
    use qms::control::{CHANNELS, FmrlcGains, RicGains};
    for (c, ch) in CHANNELS.iter().enumerate() {
        for name in RicGains::NAMES {
            let h = qms::help::ric_gain(c, name).unwrap_or_default();
            assert!(
                h.contains(name)
                    && h.contains("eq")
                    && h.contains(&format!("Channel {ch}"))
                    && h.contains("unit ")
                    && h.contains("valid:"),
                "RIC {name} on {ch}: {h}"
            );
            let zero_ok = !RicGains::must_be_positive(name);
            assert_eq!(h.contains(">= 0"), zero_ok, "{h}");
        }
        for name in FmrlcGains::NAMES {
            let h = qms::help::fmrlc_gain(c, name).unwrap_or_default();
            let symbol = name.trim_end_matches("_rad_s").replace("omega", "w");
            assert!(
                h.contains("FMRLC")
                    && h.contains(&symbol)
                    && h.contains("unit ")
                    && h.contains("valid:"),
                "FMRLC {name} on {ch}: {h}"
            );
        }
    }
    // The unit follows what the channel outputs: a force on Z, a torque on the joints, a
    // desired angle on X and Y.
    assert!(qms::help::ric_gain(2, "kp").unwrap().contains("unit N/m"));
    assert!(
        qms::help::ric_gain(6, "kd")
            .unwrap()
            .contains("unit N m/(rad/s)")
    );
    assert!(
        qms::help::ric_gain(0, "tau_c")
            .unwrap()
            .contains("unit rad/(m/s^2)")
    );
    assert!(qms::help::ric_gain(2, "kp_i").unwrap().contains("eq. 47"));
    assert_eq!(qms::help::ric_gain(2, "kq"), None);
    assert_eq!(qms::help::fmrlc_gain(8, "g_e"), None);
}
