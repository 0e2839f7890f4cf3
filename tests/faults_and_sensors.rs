//! Rotor faults, sensor noise and delay, model uncertainty (docs/model.md, "Rotor faults", "Sensor
//! noise and delay"; docs/control.md's nominal mass): a faulty rotor loses thrust on that rotor
//! only and the mixer does not know; a total failure ends in a clear stopped state; the
//! controller sees the noisy delayed signal while the plant's state stays true; the delay
//! shifts the measurement by exactly its steps; a push at the end effector changes the
//! momentum by its impulse; the controller told the payload's mass sags less at the pick.

mod common;

use qms::control::ControllerKind;
use qms::frames::Vec3;
use qms::params::Params;
use qms::plant::{Air, Plant, PlantInput, PlantState};
use qms::rotors::RotorModel;
use qms::run::{metrics, run};
use qms::scenario::Scenario;
use qms::simulation::{EventRecord, Sample, Simulation};

fn scenario(extra: &str) -> Scenario {
    Scenario::from_toml_str(&format!("duration_s = 30.0\n{extra}"), None).unwrap()
}

#[test]
fn a_fault_scales_that_rotors_thrust_and_moment_only() {
    let rotors = RotorModel::new(&Params::default());
    let speeds = [400.0, 410.0, 420.0, 430.0];
    let faulty = rotors.thrust_moments_scaled(&speeds, &[1.0, 0.8, 1.0, 1.0]);
    let mut weak = rotors.clone();
    weak.kf[1] *= 0.8;
    weak.km[1] *= 0.8;
    let want = weak.thrust_moments(&speeds);
    assert!((faulty.thrust_n - want.thrust_n).abs() < 1e-12);
    for k in 0..3 {
        assert!((faulty.moments_nm[k] - want.moments_nm[k]).abs() < 1e-12);
    }
    // Rotor 2's share of the thrust is 20% lower; nothing else changed.
    let healthy = rotors.thrust_moments(&speeds);
    let rotor2 = rotors.kf[1] * speeds[1] * speeds[1];
    assert!((healthy.thrust_n - faulty.thrust_n - 0.2 * rotor2).abs() < 1e-12);
    // Healthy effectiveness is the unscaled model bit for bit.
    assert_eq!(rotors.thrust_moments_scaled(&speeds, &[1.0; 4]), healthy);
}

#[test]
fn a_fault_at_a_time_changes_nothing_before_it_and_the_mixer_does_not_know() {
    let clean = scenario("[disturbances.wind]\nmean_m_s = [0.0, 0.0, 0.0]\n");
    let faulty =
        scenario("[[disturbances.faults]]\nrotor = 2\neffectiveness = 0.8\nstart_s = 20.0\n");
    let (a, b) = (
        clean.simulation(ControllerKind::Ric, None),
        faulty.simulation(ControllerKind::Ric, None),
    );
    assert_eq!(a.mixer, b.mixer);
    let (ra, rb) = (run(&a, false), run(&b, false));
    let mut after = 0;
    for (sa, sb) in ra.samples.iter().zip(&rb.samples) {
        if sb.time_s < 20.0 {
            assert_eq!(sa.q, sb.q, "t = {}", sa.time_s);
            assert_eq!(sb.rotor_effectiveness, [1.0; 4]);
        } else {
            assert_eq!(sb.rotor_effectiveness, [1.0, 0.8, 1.0, 1.0]);
            after += 1;
        }
    }
    assert!(after > 100);
    // The controller makes up for the weak rotor: rotor 2 spins faster than in the clean run
    // (by about sqrt(1 / 0.8) at hover), and the vehicle still flies.
    let last = (ra.samples.last().unwrap(), rb.samples.last().unwrap());
    let ratio = last.1.rotor_speeds_rad_s[1] / last.0.rotor_speeds_rad_s[1];
    assert!(ratio > 1.05 && ratio < 1.2, "rotor 2 speed ratio {ratio}");
    assert!(rb.status.is_running());
}

#[test]
fn a_total_rotor_failure_ends_in_a_clear_stopped_state() {
    for kind in ControllerKind::ALL {
        let sc =
            scenario("[[disturbances.faults]]\nrotor = 3\neffectiveness = 0.0\nstart_s = 5.0\n");
        let sim = sc.simulation(kind, None);
        let rec = run(&sim, false);
        let status = &rec.status;
        assert!(!status.is_running(), "{kind:?}: {status:?}");
        let text = format!("{status:?}");
        assert!(text.contains("reason"), "{text}");
        for s in &rec.samples {
            assert!(
                s.q.iter().chain(&s.ee).all(|v| v.is_finite()),
                "{kind:?} at {}",
                s.time_s
            );
        }
    }
}

/// Fly a closed loop step by step and keep the true states, `q` after every step, and what
/// the controller saw in each step (NaN where it did not run).
fn fly(sim: &Simulation, s0: PlantState, steps: usize) -> (Vec<[f64; 8]>, Vec<[f64; 8]>) {
    let mut st = sim.initial_state(s0);
    let mut truth = vec![st.plant.q];
    let mut seen = Vec::new();
    for _ in 0..steps {
        let before = st.clone();
        let controlled = st.steps.is_multiple_of(sim.control_every);
        sim.step(&mut st, None, &mut |_: &Sample, _: &[EventRecord]| {});
        seen.push(if controlled {
            sim.measured(&st).0
        } else {
            [f64::NAN; 8]
        });
        // The plant's own step from where this one started (these scenarios have no payload
        // events), with the commands the step held and its air, gives the same true state:
        // the noise never reaches the plant.
        let mut check = before.plant.clone();
        let air = sim.air(&before);
        let input = PlantInput {
            rotor_speed_commands_rad_s: st.mixer_output.speeds_rad_s,
            joint_torques_nm: st.output.joint_torques_nm,
        };
        sim.plant.step_in(&mut check, &input, &air, sim.plant_dt_s);
        assert_eq!(check, st.plant);
        truth.push(st.plant.q);
    }
    (truth, seen)
}

#[test]
fn a_delay_shifts_what_the_controller_sees_by_exactly_its_steps() {
    // (The direct fuzzy controller: it flies with this delay, RIC does not; README.)
    let sc = scenario("[disturbances]\ndelay_ms = 20.0\n");
    let sim = sc.simulation(ControllerKind::Dflc, None);
    let delay = sim
        .disturbances
        .as_ref()
        .unwrap()
        .sensors
        .as_ref()
        .unwrap()
        .delay_steps;
    assert_eq!(delay, 20);
    let (truth, seen) = fly(&sim, sc.start_state(), 8000);
    let mut compared = 0;
    for (k, m) in seen.iter().enumerate() {
        if m[0].is_nan() {
            continue;
        }
        // Seen at step k (before the step): the true state of step k - 20 (the start before).
        assert_eq!(*m, truth[k.saturating_sub(delay)], "step {k}");
        compared += 1;
    }
    assert!(compared > 700);
    // The motion is real (the first move starts at 5 s): the delayed signal differs from the
    // true one.
    assert_ne!(truth[7000], truth[6980]);
}

#[test]
fn noise_reaches_the_controller_with_its_standard_deviation_and_not_the_plant() {
    let sc = scenario(
        "[disturbances.noise]\npreset = \"mocap\"\nseed = 3\nbias = { position_m = [0.0, 0.0, 0.01] }\n",
    );
    let sim = sc.simulation(ControllerKind::Ric, None);
    let levels = sim
        .disturbances
        .as_ref()
        .unwrap()
        .sensors
        .as_ref()
        .unwrap()
        .noise;
    let (truth, seen) = fly(&sim, sc.start_state(), 20_000);
    let mut sums = [0.0f64; 8];
    let mut squares = [0.0f64; 8];
    let mut n = 0.0;
    for (k, m) in seen.iter().enumerate() {
        if m[0].is_nan() {
            continue;
        }
        for i in 0..8 {
            let e = m[i] - truth[k][i];
            sums[i] += e;
            squares[i] += e * e;
        }
        n += 1.0;
    }
    let want = [
        levels.position_m,
        levels.position_m,
        levels.position_m,
        levels.attitude_rad,
        levels.attitude_rad,
        levels.attitude_rad,
        levels.joint_rad,
        levels.joint_rad,
    ];
    let bias = [0.0, 0.0, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0];
    for i in 0..8 {
        let mean = sums[i] / n;
        let sd = (squares[i] / n - mean * mean).sqrt();
        assert!(
            (sd / want[i] - 1.0).abs() < 0.1,
            "coordinate {i}: sd {sd}, want {}",
            want[i]
        );
        assert!(
            (mean - bias[i]).abs() < 4.0 * want[i] / n.sqrt(),
            "coordinate {i}: mean {mean}"
        );
    }
    // Same seed, same noise; another seed, other noise.
    let again = fly(&sim, sc.start_state(), 3000);
    assert_eq!(again.1[..3000], seen[..3000]);
    let other = scenario("[disturbances.noise]\npreset = \"mocap\"\nseed = 4\n")
        .simulation(ControllerKind::Ric, None);
    let third = fly(&other, sc.start_state(), 3000);
    assert_ne!(third.1[0], seen[0]);
}

use common::hover_input;

/// A push of (1.5, -2, 1) N at the gripper for 0.3 s: the total linear momentum changes by the
/// impulse plus thrust's and gravity's; the arm swings (the push has a moment about the
/// joints), and the angular momentum about the world origin changes by the push's moment
/// `p_ee x F` integrated, plus the thrust's and gravity's moments.
#[test]
fn a_push_at_the_end_effector_changes_the_momentum_by_its_impulse() {
    let plant = Plant::new(Params::default()).unwrap();
    let input = hover_input(&plant);
    let mut s = PlantState::hovering_at(0.2, -0.1, 2.0, 0.3);
    s.q[6] = 1.2;
    s.q[7] = 0.4;
    let force = Vec3::new(1.5, -2.0, 1.0);
    let push = Air {
        push_ee_force_world_n: [force.x, force.y, force.z],
        ..Air::CALM
    };
    let (dt, steps) = (1e-4, 3000);
    let mb = &plant.multibody;
    let m = mb.total_mass_kg(0.0);
    let g = mb.gravity_m_s2();
    let thrust_n = plant
        .rotors
        .thrust_moments(&input.rotor_speed_commands_rad_s)
        .thrust_n;
    // Everything but the push, as force and moment about the world origin.
    let others = |s: &PlantState| {
        let r = qms::frames::world_from_body_rotation(s.q[3], s.q[4], s.q[5]);
        let p = Vec3::new(s.q[0], s.q[1], s.q[2]);
        let thrust = r * Vec3::new(0.0, 0.0, thrust_n);
        // The rotors' moments with their gyroscopic term (the rotors' spin is not part of the
        // multibody's angular momentum).
        let trig = qms::frames::EulerTrig::new(s.q[3], s.q[4], s.q[5]);
        let omega_b = trig.body_rate(&Vec3::new(s.dq[3], s.dq[4], s.dq[5]));
        let body_moment = r * plant
            .rotors
            .body_wrench(&input.rotor_speed_commands_rad_s, &omega_b)
            .ang;
        let inv = mb.invariants(&s.q, &s.dq, s.payload_kg);
        let weight = Vec3::new(0.0, 0.0, -m * g);
        let ee = mb.geometry.link_poses(&s.q).world_from_ee.translation;
        (
            thrust + weight,
            p.cross(&thrust) + body_moment + inv.com_world_m.cross(&weight),
            ee.cross(&force),
        )
    };
    let inv0 = mb.invariants(&s.q, &s.dq, 0.0);
    let (mut f_int, mut m_int, mut push_m_int) = (Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
    let theta1_0 = s.q[6];
    for _ in 0..steps {
        let a = others(&s);
        plant.step_in(&mut s, &input, &push, dt);
        let b = others(&s);
        f_int += 0.5 * (a.0 + b.0) * dt;
        m_int += 0.5 * (a.1 + b.1) * dt;
        push_m_int += 0.5 * (a.2 + b.2) * dt;
    }
    let inv1 = mb.invariants(&s.q, &s.dq, 0.0);
    let t = dt * steps as f64;
    let dp = inv1.linear_momentum_world - inv0.linear_momentum_world;
    let err = dp - f_int - force * t;
    assert!(
        err.norm() < 1e-6,
        "dp {dp:?}, others {f_int:?}, push {:?}",
        force * t
    );
    let dl = inv1.angular_momentum_world - inv0.angular_momentum_world;
    let err = dl - m_int - push_m_int;
    assert!(
        err.norm() < 1e-5,
        "dL {dl:?}, others {m_int:?}, push {push_m_int:?}"
    );
    assert!((s.q[6] - theta1_0).abs() > 1e-3, "the arm swung");
}

#[test]
fn the_controller_told_the_payload_sags_less_at_the_pick() {
    // The paper scenario picks 0.15 kg at 15 s.
    let base = qms::scenario::PAPER_SCENARIO;
    let told = format!("{base}\n[disturbances.uncertainty]\ncontroller_payload_kg = 0.15\n");
    let sag = |text: &str| {
        let sc = Scenario::from_toml_str(text, None).unwrap();
        let sim = sc.simulation(ControllerKind::Ric, None);
        let rec = run(&sim, false);
        let m = metrics(&sc, &rec);
        m.channels[2].peak_after_pick.unwrap().abs()
    };
    let (unknown, known) = (sag(base), sag(&told));
    assert!(
        known < 0.5 * unknown,
        "Z peak after the pick: told {known}, not told {unknown}"
    );
}

#[test]
fn a_heavier_plant_keeps_the_controllers_nominal_mass() {
    let sc = scenario("[disturbances.uncertainty]\nmass_scale = 1.2\ninertia_scale = 1.5\n");
    let sim = sc.simulation(ControllerKind::Ric, None);
    let nominal = Scenario::from_toml_str("duration_s = 30.0\n", None)
        .unwrap()
        .simulation(ControllerKind::Ric, None);
    let (m, m0) = (
        sim.plant.multibody.total_mass_kg(0.0),
        nominal.plant.multibody.total_mass_kg(0.0),
    );
    assert!((m / m0 - 1.2).abs() < 1e-12, "{m} {m0}");
    assert_eq!(
        sim.controller.cascade.nominal_mass_kg,
        nominal.controller.cascade.nominal_mass_kg
    );
    let p = sim.plant.params();
    assert!(
        (p.quadrotor.inertia_xx_kg_m2 / Params::default().quadrotor.inertia_xx_kg_m2 - 1.5).abs()
            < 1e-12
    );
    // It still flies, lower at first (more weight than the feed-forward holds).
    let rec = run(&sim, false);
    assert!(rec.status.is_running());
}

#[test]
fn bad_faults_noise_delay_and_uncertainty_name_their_line_and_field() {
    let err = |extra: &str| common::scenario_error("f.toml", extra);
    let e = err("[[disturbances.faults]]\nrotor = 5\neffectiveness = 0.5\nstart_s = 1.0\n");
    assert!(
        e.starts_with("f.toml:3: field `disturbances.faults[0].rotor`: must be 1, 2, 3 or 4"),
        "{e}"
    );
    let e = err("[[disturbances.faults]]\nrotor = 1\neffectiveness = 1.5\nstart_s = 1.0\n");
    assert!(
        e.starts_with("f.toml:4: field `disturbances.faults[0].effectiveness`: must be in [0, 1]"),
        "{e}"
    );
    let e = err("[disturbances]\ndelay_ms = 2.5\n");
    assert!(
        e.starts_with(
            "f.toml:3: field `disturbances.delay_ms`: must be a whole number of plant steps (1 ms)"
        ),
        "{e}"
    );
    let e = err("[disturbances.noise]\npreset = \"gps\"\n");
    assert!(e.starts_with("f.toml:3: field `disturbances.noise.preset`: unknown preset `gps` (allowed: none, mocap)"), "{e}");
    let e = err("[disturbances.noise]\nposition_m = -1.0\n");
    assert!(e.starts_with("f.toml:3: field `disturbances.noise.position_m`: must be a standard deviation in [0, 1]"), "{e}");
    let e = err("[disturbances.uncertainty]\nmass_scale = 10.0\n");
    assert!(
        e.starts_with(
            "f.toml:3: field `disturbances.uncertainty.mass_scale`: must be in [0.25, 4]"
        ),
        "{e}"
    );
    let e = err(
        "[[disturbances.pushes]]\nstart_s = 1.0\nduration_s = 1.0\nforce_n = [1.0, 0.0, 0.0]\nmoment_nm = [0.0, 0.0, 1.0]\nat = \"end_effector\"\n",
    );
    assert!(
        e.contains(
            "field `disturbances.pushes[0].moment_nm`: a push at the end effector is a force only"
        ),
        "{e}"
    );
}

#[test]
fn qms_run_takes_fault_noise_delay_and_uncertainty_flags() {
    let paper =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/paper.toml");
    let paper = paper.to_str().unwrap();
    let (ok, stdout, stderr) = common::qms(&[
        "run",
        paper,
        "--controller",
        "ric",
        "--fault",
        "2:0.9@40",
        "--noise",
        "mocap*0.5",
        "--noise-seed",
        "9",
        "--delay-ms",
        "1",
        "--controller-payload-kg",
        "0.1",
        "--mass-scale",
        "1.05",
        "--push-ee",
        "60:0.2:0,1,0",
        "--no-files",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let d = &v[0]["disturbances"];
    assert_eq!(d["faults"][0]["rotor"], 2);
    assert_eq!(d["faults"][0]["effectiveness"], 0.9);
    assert_eq!(d["noise"]["preset"], "mocap");
    assert_eq!(d["noise"]["scale"], 0.5);
    assert_eq!(d["noise"]["seed"], 9);
    assert_eq!(d["delay_ms"], 1.0);
    assert_eq!(d["uncertainty"]["controller_payload_kg"], 0.1);
    assert_eq!(d["uncertainty"]["mass_scale"], 1.05);
    assert_eq!(d["pushes"][0]["at"], "end_effector");
    assert_eq!(v[0]["status"]["status"], "completed", "{}", v[0]["status"]);
    for (flag, value, want) in [
        (
            "--fault",
            "2:0.8",
            "--fault: expected ROTOR:EFFECTIVENESS@START",
        ),
        (
            "--fault",
            "7:0.8@3",
            "field `disturbances.faults[0].rotor`: must be 1, 2, 3 or 4",
        ),
        (
            "--noise",
            "mocap*x",
            "--noise: expected PRESET or PRESET*SCALE",
        ),
        ("--delay-ms", "0.5", "must be a whole number of plant steps"),
    ] {
        let (ok, _, stderr) = common::qms(&["run", paper, flag, value, "--no-files"]);
        assert!(!ok && stderr.contains(want), "{flag} {value}: {stderr}");
    }
}
