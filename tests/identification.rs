//! Rotor parameter identification: exact on noise-free data, honest confidence intervals,
//! offset recovery, CSV input, and applying the result to the controller's mixer only.

use qms::control::ControllerKind;
use qms::identification::{
    DataPoint, IdentifyReport, RotorReport, SensorModel, SpeedSchedule, TestStand, fit_rotor,
    fit_with_offset, parse_csv, points_to_csv,
};
use qms::params::Params;
use qms::rotors::Mixer;
use qms::scenario::{MixerOverride, Scenario};

fn quiet() -> SensorModel {
    SensorModel {
        thrust_noise_sd_n: 0.0,
        moment_noise_sd_nm: 0.0,
        ..SensorModel::default()
    }
}

#[test]
fn noise_free_data_gives_the_true_coefficients() {
    let p = Params::default();
    for rotor in 1..=4 {
        // Without lag, and with lag but a settling time long enough for the transient to vanish.
        for (lag, settle) in [(false, 0.0), (true, 1.0)] {
            let schedule = SpeedSchedule {
                settle_s: settle,
                ..SpeedSchedule::default()
            };
            let stand = TestStand::new(&p, rotor, schedule, quiet(), lag).unwrap();
            let fit = fit_rotor(&stand.run().points).unwrap();
            let kf = p.rotors.thrust_coefficients_n_s2[rotor - 1];
            let km = p.rotors.drag_coefficients_n_m_s2[rotor - 1];
            assert!(
                (fit.thrust.coefficient / kf - 1.0).abs() < 1e-12,
                "rotor {rotor}: {}",
                fit.thrust.coefficient
            );
            assert!((fit.moment.coefficient / km - 1.0).abs() < 1e-12);
            assert!((fit.thrust.r2 - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn the_settling_time_is_what_removes_the_lag_transient() {
    // Keeping the first samples of each step (settle 0) biases KF low: the rotor is still
    // spinning up when they are taken.
    let p = Params::default();
    let schedule = SpeedSchedule {
        settle_s: 0.0,
        ..SpeedSchedule::default()
    };
    let stand = TestStand::new(&p, 1, schedule, quiet(), true).unwrap();
    let fit = fit_rotor(&stand.run().points).unwrap();
    let kf = p.rotors.thrust_coefficients_n_s2[0];
    assert!(
        fit.thrust.coefficient < kf * (1.0 - 1e-4),
        "{} vs {kf}",
        fit.thrust.coefficient
    );
    // With the default settling time the transient is gone.
    let stand = TestStand::new(&p, 1, SpeedSchedule::default(), quiet(), true).unwrap();
    let s = stand.run();
    assert!(s.samples.iter().any(|x| x.transient));
    let fit = fit_rotor(&s.points).unwrap();
    assert!((fit.thrust.coefficient / kf - 1.0).abs() < 1e-6);
}

#[test]
fn the_95_percent_interval_covers_the_truth_about_95_percent_of_the_time() {
    let p = Params::default();
    let kf = p.rotors.thrust_coefficients_n_s2[1];
    let km = p.rotors.drag_coefficients_n_m_s2[1];
    let schedule = SpeedSchedule {
        dwell_s: 0.5,
        settle_s: 0.2,
        ..SpeedSchedule::default()
    };
    let (mut cover_f, mut cover_m) = (0, 0);
    for seed in 0..200 {
        let sensor = SensorModel {
            seed,
            sample_rate_hz: 200.0,
            ..SensorModel::default()
        };
        let stand = TestStand::new(&p, 2, schedule, sensor, true).unwrap();
        let fit = fit_rotor(&stand.run().points).unwrap();
        cover_f += usize::from(fit.thrust.ci95[0] <= kf && kf <= fit.thrust.ci95[1]);
        cover_m += usize::from(fit.moment.ci95[0] <= km && km <= fit.moment.ci95[1]);
    }
    eprintln!("coverage over 200 seeds: KF {cover_f}, KM {cover_m}");
    for c in [cover_f, cover_m] {
        assert!((180..=198).contains(&c), "coverage {c} of 200");
    }
}

#[test]
fn the_offset_fit_recovers_a_known_offset() {
    let p = Params::default();
    let sensor = SensorModel {
        thrust_bias_n: 0.3,
        moment_bias_nm: -0.004,
        ..quiet()
    };
    let stand = TestStand::new(&p, 3, SpeedSchedule::default(), sensor, false).unwrap();
    let fit = fit_rotor(&stand.run().points).unwrap();
    let t = &fit.thrust_with_offset;
    assert!((t.offset.unwrap() - 0.3).abs() < 1e-9, "{:?}", t.offset);
    assert!((t.coefficient / p.rotors.thrust_coefficients_n_s2[2] - 1.0).abs() < 1e-9);
    assert!((fit.moment_with_offset.offset.unwrap() + 0.004).abs() < 1e-10);
    // The fit through the origin is biased by the offset.
    assert!((fit.thrust.coefficient / p.rotors.thrust_coefficients_n_s2[2] - 1.0).abs() > 1e-3);
    // Directly, on made-up points: y = 2 x + 5.
    let x = [1.0, 2.0, 3.0, 4.0];
    let y = x.map(|v| 2.0 * v + 5.0);
    let f = fit_with_offset(&x, &y).unwrap();
    assert!((f.coefficient - 2.0).abs() < 1e-12 && (f.offset.unwrap() - 5.0).abs() < 1e-12);
}

#[test]
fn csv_round_trip() {
    let p = Params::default();
    let stand = TestStand::new(
        &p,
        4,
        SpeedSchedule::default(),
        SensorModel::default(),
        true,
    )
    .unwrap();
    let points = stand.run().points;
    let back = parse_csv(points_to_csv(&points).as_bytes(), "x.csv").unwrap();
    assert_eq!(back, points);
}

#[test]
fn bad_csv_files_are_refused_with_line_and_column() {
    let e = |t: &str| parse_csv(t.as_bytes(), "d.csv").unwrap_err();
    assert_eq!(
        e(""),
        "d.csv: no data rows (expected `speed_rad_s,thrust_n,moment_nm` rows)"
    );
    assert_eq!(
        e("speed_rad_s,thrust_n,moment_nm\n"),
        "d.csv: no data rows (expected `speed_rad_s,thrust_n,moment_nm` rows)"
    );
    assert_eq!(
        e("speed,thrust,moment\n100,1,0.01\n"),
        "d.csv:1: the header has no column `speed_rad_s` (it has: speed, thrust, moment; needed: speed_rad_s, thrust_n, moment_nm)"
    );
    assert_eq!(
        e("100,0.2,0.004\n200,abc,0.01\n"),
        "d.csv:2: column 2 (thrust_n): not a number: `abc`"
    );
    assert_eq!(
        e("100,0.2,NaN\n"),
        "d.csv:1: column 3 (moment_nm): must be finite, got NaN"
    );
    assert_eq!(
        e("100,inf,0.1\n"),
        "d.csv:1: column 2 (thrust_n): must be finite, got inf"
    );
    assert_eq!(
        e("-100,0.2,0.004\n"),
        "d.csv:1: column 1 (speed_rad_s): a speed must be >= 0 rad/s, got -100"
    );
    assert_eq!(
        e("100,0.2\n"),
        "d.csv:1: expected 3 columns (speed_rad_s,thrust_n,moment_nm), got 2"
    );
    // A single point is data, but not enough to fit.
    let one = parse_csv(b"100,0.2,0.004\n", "d.csv").unwrap();
    assert!(
        fit_rotor(&one)
            .unwrap_err()
            .to_string()
            .contains("at least")
    );
    let same = vec![
        DataPoint {
            speed_rad_s: 0.0,
            thrust_n: 0.0,
            moment_nm: 0.0
        };
        4
    ];
    assert!(fit_rotor(&same).is_err());
}

#[test]
fn bad_stand_settings_are_refused() {
    let p = Params::default();
    assert!(
        TestStand::new(
            &p,
            5,
            SpeedSchedule::default(),
            SensorModel::default(),
            true
        )
        .unwrap_err()
        .contains("rotor")
    );
    let s = SpeedSchedule {
        to_rad_s: 2000.0,
        ..SpeedSchedule::default()
    };
    assert!(
        TestStand::new(&p, 1, s, SensorModel::default(), true)
            .unwrap_err()
            .contains("rotor limit 838")
    );
    let n = SensorModel {
        thrust_noise_sd_n: -1.0,
        ..SensorModel::default()
    };
    assert!(
        TestStand::new(&p, 1, SpeedSchedule::default(), n, true)
            .unwrap_err()
            .contains("thrust noise")
    );
}

#[test]
fn identified_coefficients_change_the_mixer_and_not_the_plant() {
    let sc = Scenario::paper();
    let truth = sc.simulation(ControllerKind::Ric, None);
    let mut kf = truth.plant.rotors.kf;
    let km = truth.plant.rotors.km;
    kf[0] *= 1.1;
    let given = MixerOverride {
        thrust_coefficients_n_s2: kf,
        drag_coefficients_n_m_s2: km,
    };
    let sim = sc.simulation(ControllerKind::Ric, Some(&given));
    assert_eq!(
        sim.plant.rotors, truth.plant.rotors,
        "the plant keeps its rotors"
    );
    assert_ne!(sim.mixer, truth.mixer);
    let mut model = truth.plant.rotors.clone();
    model.kf = kf;
    assert_eq!(sim.mixer, Mixer::new(&model).unwrap());
    assert!(matches!(
        sim.mixer_model,
        qms::simulation::MixerModel::Given { .. }
    ));
    // A report with all four rotors gives the same override; a missing rotor is named.
    let fit = fit_rotor(&[
        DataPoint {
            speed_rad_s: 100.0,
            thrust_n: 0.1667,
            moment_nm: 0.003965,
        },
        DataPoint {
            speed_rad_s: 200.0,
            thrust_n: 0.6668,
            moment_nm: 0.01586,
        },
        DataPoint {
            speed_rad_s: 300.0,
            thrust_n: 1.5003,
            moment_nm: 0.035685,
        },
    ])
    .unwrap();
    let mut report = IdentifyReport {
        rotors: (1..=4)
            .map(|r| RotorReport::new(r, &fit, None, 3))
            .collect(),
    };
    assert!(report.mixer_coefficients().is_ok());
    report.rotors.remove(2);
    assert_eq!(
        report.mixer_coefficients().unwrap_err(),
        "rotor 3 is missing: the mixer needs all four rotors"
    );
}
