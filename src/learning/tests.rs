//! The environments' behaviour: seeds fix episodes, a hand-written PD policy reaches the
//! target, falling terminates, the vectorized environments equal single ones bit for bit, bad
//! input is refused with nothing changed.

use super::*;

fn reach() -> Env {
    Env::new(EnvConfig::new(Task::Reach), None).unwrap()
}

fn observe(env: &Env) -> [f64; OBSERVATION_SIZE] {
    let mut o = [0.0; OBSERVATION_SIZE];
    env.observe(&mut o).unwrap();
    o
}

/// A PD policy at the thrust-and-attitude level from the observation alone.
fn pd(o: &[f64; OBSERVATION_SIZE]) -> [f64; ACTION_SIZE] {
    let (ex, ey, ez) = (o[20], o[21], o[22]);
    let (vx, vy, vz) = (o[8] - o[26], o[9] - o[27], o[10] - o[28]);
    let u_x = 0.3 * ex - 0.3 * vx;
    let u_y = 0.3 * ey - 0.3 * vy;
    let weight = 1.197 * 9.81;
    [
        (6.0 * ez - 4.0 * vz) / weight,
        -u_y / 0.5,
        u_x / 0.5,
        o[23] / 0.05,
        (2.0 * o[24] - 0.3 * (o[14] - o[30])) / 0.63,
        (1.0 * o[25] - 0.1 * (o[15] - o[31])) / 0.40,
    ]
}

#[test]
fn a_seed_fixes_the_episode_and_another_seed_draws_another() {
    let mut a = reach();
    let mut b = reach();
    a.reset(Some(7)).unwrap();
    b.reset(Some(7)).unwrap();
    assert_eq!(observe(&a).map(f64::to_bits), observe(&b).map(f64::to_bits));
    let target = |e: &Env| e.scenario().unwrap().file.waypoints[0].ee_position_m;
    assert_eq!(target(&a), target(&b));
    b.reset(Some(8)).unwrap();
    assert_ne!(target(&a), target(&b));
    // Without a seed, the next episode: the same sequence from the same start.
    a.reset(None).unwrap();
    let mut c = reach();
    c.reset(Some(7)).unwrap();
    c.reset(None).unwrap();
    assert_eq!(target(&a), target(&c));
    assert_ne!(target(&a), target(&b));
}

#[test]
fn a_pd_policy_reaches_the_target_and_holds_it() {
    let mut env = reach();
    env.reset(Some(3)).unwrap();
    let mut total = 0.0;
    let mut steps = 0;
    let last = loop {
        let o = observe(&env);
        let last = env.step(&pd(&o)).unwrap();
        total += last.reward;
        steps += 1;
        if last.terminated || last.truncated {
            break last;
        }
    };
    assert!(!last.terminated, "{:?}", last.reason);
    assert_eq!(steps, 500, "5 s at 100 Hz");
    assert!(last.ee_error_m < 0.03, "ee error {} m", last.ee_error_m);
    assert!(total > 400.0, "return {total}");
    assert!(env.step(&[0.0; 6]).unwrap_err().contains("call reset"));
}

#[test]
fn rotors_off_fall_and_the_crash_terminates_the_episode() {
    let mut config = EnvConfig::new(Task::Reach);
    config.action = ActionLevel::RotorSpeeds;
    let mut env = Env::new(config, None).unwrap();
    env.reset(Some(1)).unwrap();
    let mut t = Transition::default();
    for _ in 0..200 {
        t = env.step(&[-1.0, -1.0, -1.0, -1.0, 0.0, 0.0]).unwrap();
        if t.terminated {
            break;
        }
    }
    assert!(t.terminated && !t.truncated);
    assert_eq!(t.reward, CRASH_REWARD);
    assert!(t.reason.unwrap().contains("ground"));
    // From 1 m with the rotors off: about sqrt(2 * 0.2 / 9.81) s until the arm's tip lands.
    let (_, s) = env.simulation().unwrap();
    assert!(
        s.plant.time_s > 0.1 && s.plant.time_s < 0.5,
        "{}",
        s.plant.time_s
    );
}

#[test]
fn bad_actions_and_settings_are_refused_naming_the_problem() {
    let mut env = reach();
    assert!(env.step(&[0.0; 6]).unwrap_err().contains("reset"));
    env.reset(Some(0)).unwrap();
    let before = observe(&env);
    assert!(env.step(&[0.0; 5]).unwrap_err().contains("expected 6"));
    let e = env.step(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0]).unwrap_err();
    assert!(e.contains("action[2]"), "{e}");
    assert_eq!(observe(&env).map(f64::to_bits), before.map(f64::to_bits));
    let mut config = EnvConfig::new(Task::PickPlace);
    config.randomization.wind_max_m_s = 40.0;
    let e = Env::new(config, None).unwrap_err();
    assert!(e.contains("wind_max_m_s") && e.contains("[0, 30]"), "{e}");
    config.randomization.wind_max_m_s = 1.0;
    config.randomization.mass_scale = [1.2, 0.9];
    assert!(Env::new(config, None).unwrap_err().contains("mass_scale"));
    assert!(
        Task::parse("fly")
            .unwrap_err()
            .contains("reach, pick_place")
    );
    assert!(
        ActionLevel::parse("x")
            .unwrap_err()
            .contains("rotor_speeds")
    );
}

#[test]
fn vectorized_environments_equal_single_ones_bit_for_bit_across_autoresets() {
    let mut config = EnvConfig::new(Task::Reach);
    config.episode_s = Some(0.05);
    config.randomization.wind_max_m_s = 3.0;
    config.randomization.turbulence = true;
    config.randomization.noise_scale_max = 1.0;
    let n = 5;
    let seeds: Vec<u64> = (0..n as u64).map(|i| 100 + i).collect();
    let mut vec = VecEnv::new(config, None, n).unwrap();
    let mut obs = vec![0.0; n * OBSERVATION_SIZE];
    vec.reset(Some(&seeds), &mut obs).unwrap();
    let mut singles: Vec<Env> = seeds
        .iter()
        .map(|&s| {
            let mut e = Env::new(config, None).unwrap();
            e.reset(Some(s)).unwrap();
            e
        })
        .collect();
    let mut ended = 0;
    for k in 0..12 {
        let actions: Vec<f64> = (0..n * ACTION_SIZE)
            .map(|j| ((j * 7 + k * 3) % 11) as f64 / 20.0 - 0.25)
            .collect();
        vec.step(&actions, &mut obs).unwrap();
        for (i, env) in singles.iter_mut().enumerate() {
            let t = env
                .step(&actions[i * ACTION_SIZE..(i + 1) * ACTION_SIZE])
                .unwrap();
            assert_eq!(t, vec.transitions[i]);
            let mut o = observe(env);
            if t.terminated || t.truncated {
                ended += 1;
                assert!(vec.has_final[i]);
                let f = &vec.final_observations[i * OBSERVATION_SIZE..(i + 1) * OBSERVATION_SIZE];
                assert_eq!(
                    f.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                    o.map(f64::to_bits)
                );
                env.reset(None).unwrap();
                o = observe(env);
            }
            let row = &obs[i * OBSERVATION_SIZE..(i + 1) * OBSERVATION_SIZE];
            assert_eq!(
                row.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                o.map(f64::to_bits)
            );
        }
    }
    assert_eq!(
        ended,
        2 * n,
        "5 steps an episode: two ends each in 12 steps"
    );
    let mut bad = vec![0.0; n * ACTION_SIZE];
    bad[3 * ACTION_SIZE + 1] = f64::INFINITY;
    let e = vec.step(&bad, &mut obs).unwrap_err();
    assert!(e.starts_with("environment 3: action[1]"), "{e}");
}

#[test]
fn pick_place_draws_the_payload_and_randomizes_the_world_from_the_seed() {
    let mut config = EnvConfig::new(Task::PickPlace);
    config.randomization.payload_kg = [0.1, 0.2];
    config.randomization.mass_scale = [0.9, 1.1];
    config.randomization.fault_probability = 1.0;
    config.randomization.fault_min_effectiveness = 0.5;
    let mut env = Env::new(config, None).unwrap();
    env.reset(Some(11)).unwrap();
    let s = env.scenario().unwrap();
    let pick = s.file.events.iter().find(|e| e.action == "pick").unwrap();
    let m = pick.mass_kg.unwrap();
    assert!((0.1..0.2).contains(&m), "{m}");
    let d = s.file.disturbances.as_ref().unwrap();
    assert_eq!(d.faults.len(), 1);
    assert!(d.faults[0].effectiveness >= 0.5);
    let u = d.uncertainty.unwrap().mass_scale;
    assert!((0.9..1.1).contains(&u), "{u}");
    assert_eq!(s.file.duration_s, 100.0);
}
