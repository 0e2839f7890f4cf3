//! Headless UI tests of the app for every screen and every newcomer: the Identification
//! window (the paper's section 4 in the app), the first-run guide, the narrow-screen layout.
#![cfg(feature = "app")]

mod common;

use common::ui::{app, harness};

use egui_kittest::kittest::Queryable;

#[test]
fn the_identification_window_runs_the_stand_fits_and_applies_to_the_mixer() {
    let mut h = harness(app());
    h.run();
    h.get_by_label("rotor identification...").click();
    h.run();
    assert!(h.state().identification.open);
    // Rotor 2, a shorter experiment, sped up.
    {
        let p = &mut h.state_mut().identification;
        p.rotor = 2;
        p.schedule.step_rad_s = 100.0;
        p.schedule.dwell_s = 1.0;
        p.speed_up = 100.0;
    }
    h.get_by_label("run the test stand").click();
    h.step();
    assert!(h.state().identification.running());
    // The readings stream in: after some frames, part of the experiment is done.
    for _ in 0..3 {
        h.step();
    }
    let state = h.state().state_json();
    let ident = &state["identification"];
    let samples = ident["samples"].as_u64().unwrap();
    assert!(samples > 0 && ident["running"] == true, "{ident}");
    assert!(h.state().widgets.contains_key("ident/plot/thrust"));
    // The rest at once.
    h.get_by_label("to the end").click();
    h.run();
    let state = h.state().state_json();
    let ident = &state["identification"];
    assert_eq!(ident["running"], false, "{ident}");
    let r = &ident["result"];
    assert_eq!(r["rotor"], 2);
    assert_eq!(r["points"], 8, "100 to 800 rad/s by 100: {r}");
    let (kf, kf_true) = (r["kf"].as_f64().unwrap(), r["kf_true"].as_f64().unwrap());
    let ci = [
        r["kf_ci95"][0].as_f64().unwrap(),
        r["kf_ci95"][1].as_f64().unwrap(),
    ];
    assert!(
        ci[0] < kf && kf < ci[1] && (kf / kf_true - 1.0).abs() < 0.01,
        "{r}"
    );
    // The fit's numbers are the ones `qms identify` computes from the same stand.
    let stand = qms::identification::TestStand::new(
        h.state().session.sim.plant.params(),
        2,
        h.state().identification.schedule,
        h.state().identification.sensor,
        true,
    )
    .unwrap();
    let fit = qms::identification::fit_rotor(&stand.run().points).unwrap();
    assert_eq!(fit.thrust.coefficient, kf);
    assert!(h.query_by_label_contains("95% interval").is_some());
    assert!(h.state().widgets.contains_key("ident/plot/fit"));
    // Apply: the mixer's rotor 2 assumes the fitted numbers; the plant keeps its own.
    let plant = h.state().session.sim.plant.rotors.clone();
    h.get_by_label("apply to rotor 2 of the mixer").click();
    h.run();
    let (mkf, mkm) = h.state().session.mixer_coefficients();
    assert_eq!(mkf[1], kf);
    assert_eq!(mkm[1], fit.moment.coefficient);
    assert_eq!(
        [mkf[0], mkf[2], mkf[3]],
        [plant.kf[0], plant.kf[2], plant.kf[3]]
    );
    assert_eq!(h.state().session.sim.plant.rotors, plant);
    let state = h.state().state_json();
    assert_eq!(state["identification"]["mixer"]["identified"], true);
    assert!(matches!(
        h.state().session.journal().last().map(|e| &e.input),
        Some(qms::interactive::Input::Mixer { model: Some(_) })
    ));
    // All four, then back.
    h.get_by_label("apply to all four rotors").click();
    h.run();
    assert_eq!(h.state().session.mixer_coefficients().0, [kf; 4]);
    h.get_by_label("back to the scenario's coefficients")
        .click();
    h.run();
    assert_eq!(h.state().session.mixer_coefficients(), (plant.kf, plant.km));
}

#[test]
fn a_measured_csv_is_fitted_and_a_bad_one_says_where() {
    let mut h = harness(app());
    h.state_mut().identification.open = true;
    h.run();
    // A spreadsheet's export of one rotor: KF = 2e-5, KM = 4e-7 exactly.
    let csv: String = std::iter::once("speed_rad_s;thrust_n;moment_nm\r\n".to_owned())
        .chain((1..=6).map(|i| {
            let w = 100.0 * f64::from(i);
            format!("{w};{};{}\r\n", 2e-5 * w * w, 4e-7 * w * w).replace('.', ",")
        }))
        .collect();
    let dir = std::env::temp_dir().join(format!("qms-ident-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("stand.csv");
    std::fs::write(&path, &csv).unwrap();
    h.state_mut().identification.csv_path = path.display().to_string();
    h.get_by_label("load measured CSV…").click();
    h.run();
    let r = h.state().identification.result.clone().expect("fitted");
    assert!((r.report.kf / 2e-5 - 1.0).abs() < 1e-9, "{}", r.report.kf);
    assert!((r.report.km / 4e-7 - 1.0).abs() < 1e-9, "{}", r.report.km);
    assert_eq!(r.report.kf_true, None);
    assert!(h.query_all_by_label_contains("unknown").next().is_some());
    // A bad row: the message names the file, the line and the column; the fit stays.
    std::fs::write(
        &path,
        "speed_rad_s,thrust_n,moment_nm\n100,0.2,0.004\n200,abc,0.016\n",
    )
    .unwrap();
    h.get_by_label("load measured CSV…").click();
    h.run();
    let msg = h.state().identification.message.clone();
    assert!(
        msg.contains("stand.csv:3") && msg.contains("thrust_n"),
        "{msg}"
    );
    assert_eq!(
        h.state()
            .identification
            .result
            .as_ref()
            .map(|r| r.report.kf),
        Some(r.report.kf)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
