//! The timeline, recordings and share links (`qms::timeline`): a rewind and resume gives the
//! uninterrupted run bit for bit, scrubbing leaves the live run alone, the memory kept stays
//! within its stated bound, a link round-trips
//! and replays to the same states, and every kind of damaged link gets its own error.

mod common;

use common::world;
use qms::control::ControllerKind;
use qms::disturbance::PushPoint;
use qms::interactive::Session;
use qms::scenario::Scenario;
use qms::timeline::link::{self, LinkError};
use qms::timeline::recording::{Recording, RecordingError, View};
use qms::timeline::{Timeline, TimelineLimits};
// ---------------------------------------------------------------------------------------------
// A scripted session: the user's actions at given steps, through the session's own API (as
// the app calls it), so the journal has to catch every one of them.

/// The action of step `step`, if any: moves, a pick attempt, a gain edit, a controller
/// switch, a push held for a second, turbulence and wind on, a place, compare mode.
fn act(s: &mut Session, step: u64) {
    match step {
        2_000 => {
            assert!(s.preview_target([0.4, -0.3, 1.0], [0.0, 0.0, 0.3]));
            s.commit_target().unwrap();
        }
        5_000 => s.set_payload_mass(0.2).unwrap(),
        6_000 => {
            let _ = s.pick();
        }
        8_000 => s.set_ric_gain(2, "kp", 30.0).unwrap(),
        10_000 => s.switch_controller(ControllerKind::Fmrlc),
        12_000 => s.hold_push(PushPoint::Body, [1.0, 0.5, 1.5]),
        12_500 => s.hold_push(PushPoint::Body, [1.2, 0.4, 1.6]),
        13_000 => s.release_push(),
        15_000 => s.set_turbulence(Some(7.7)).unwrap(),
        21_000 => s.set_wind([1.5, -1.0, 0.0]).unwrap(),
        24_000 => {
            let _ = s.place();
        }
        30_000 => s.switch_controller(ControllerKind::Ric),
        35_000 => {
            assert!(s.preview_target([-0.3, 0.3, 1.2], [0.1, 0.0, -0.2]));
            s.commit_target().unwrap();
        }
        40_000 => s.set_noise_scale(1.0).unwrap(),
        45_000 => s
            .set_compare(&[ControllerKind::Ric, ControllerKind::Fmrlc])
            .unwrap(),
        50_000 => s.gust_now(),
        _ => {}
    }
}

/// Step `s` from its step to `to`, acting on the way, observing with `timeline` every 16
/// steps (about a frame).
fn drive(s: &mut Session, timeline: &mut Timeline, to: u64) {
    while s.steps() < to {
        act(s, s.steps());
        assert!(
            s.any_running(),
            "the scripted run stopped at {} s: {:?}",
            s.time_s(),
            s.focused().state.plant.status
        );
        s.step_once();
        if s.steps().is_multiple_of(16) {
            timeline.observe(s);
        }
    }
}

#[test]
fn a_rewind_to_20_s_and_resume_gives_the_uninterrupted_run_bit_for_bit() {
    let mut straight = Session::new(Scenario::paper());
    let mut t1 = Timeline::new(&straight);
    drive(&mut straight, &mut t1, 60_000);
    assert!(straight.any_running());
    assert_eq!(straight.vehicles.len(), 2, "compare mode came on at 45 s");

    let mut rewound = Session::new(Scenario::paper());
    let mut t2 = Timeline::new(&rewound);
    drive(&mut rewound, &mut t2, 52_345);
    let mut resumed = t2.resume(&rewound, 20_000);
    assert_eq!(resumed.steps(), 20_000);
    assert!(resumed.journal().iter().all(|e| e.step <= 20_000));
    assert_eq!(resumed.vehicles.len(), 1);
    // The plots' history was rebuilt over its window.
    let h = &resumed.focused().history.samples;
    assert_eq!(
        h.front().unwrap().time_s,
        0.0,
        "the window reaches back to the start"
    );
    assert!(
        (h.back().unwrap().time_s - 19.98).abs() < 1e-6,
        "{}",
        h.back().unwrap().time_s
    );
    drive(&mut resumed, &mut t2, 60_000);
    assert_eq!(world(&resumed), world(&straight));
    // The histories of the plots agree too (a resumed run's window is the same samples).
    for (a, b) in resumed.vehicles.iter().zip(&straight.vehicles) {
        assert_eq!(a.history.samples, b.history.samples);
    }
}

#[test]
fn an_instant_shown_is_the_live_run_at_that_instant_and_scrubbing_changes_nothing_live() {
    let mut live = Session::new(Scenario::paper());
    let mut timeline = Timeline::new(&live);
    drive(&mut live, &mut timeline, 17_321);
    let then = world(&live);
    drive(&mut live, &mut timeline, 41_000);
    let before = world(&live);
    let history_before = live.focused().history.samples.clone();
    for step in [17_321, 0, 999, 1_000, 12_250, 41_000, 30_000] {
        let shown = timeline.session_at(&live, step);
        assert_eq!(shown.steps(), step);
    }
    let shown = timeline.session_at(&live, 17_321);
    // The shown session's journal is the live one's up to that instant.
    assert_eq!(world(&shown), then);
    assert_eq!(world(&live), before, "scrubbing changed the live run");
    assert_eq!(live.focused().history.samples, history_before);
    // Playing the shown instant forwards reaches the live run's later states.
    let mut shown = timeline.session_at(&live, 30_000);
    assert_eq!(
        timeline.play(&live, &mut shown, 20_000),
        11_000,
        "stops at the live end"
    );
    assert_eq!(world(&shown), before);
}

#[test]
fn memory_stays_within_the_stated_bound_over_a_long_run() {
    // Small limits so that thinning and dropping both happen within a short test: a snapshot
    // every 0.1 s, all kept for 2 s, one in 5 back to 10 s.
    let limits = TimelineLimits {
        every_s: 0.1,
        dense_s: 2.0,
        thin_every: 5,
        keep_s: 10.0,
    };
    let mut live = Session::new(Scenario::paper());
    live.set_turbulence(Some(7.7)).unwrap();
    live.set_noise_scale(1.0).unwrap();
    let mut timeline = Timeline::with_limits(&live, limits);
    let mut most = 0;
    let mut most_bytes = 0;
    while live.steps() < 40_000 {
        assert!(
            live.any_running(),
            "{:?}",
            live.focused().state.plant.status
        );
        live.step_once();
        timeline.observe(&live);
        most = most.max(timeline.snapshots());
        most_bytes = most_bytes.max(timeline.bytes(&live));
    }
    // 20 dense ones (plus the newest), and one per 0.5 s over the 8 s before them.
    let bound = 21 + 17;
    assert!(most <= bound, "{most} snapshots kept, bound {bound}");
    assert!(
        most >= 30,
        "{most}: the limits keep far fewer than they allow"
    );
    let (start, end) = timeline.range_s(&live);
    assert!((end - 40.0).abs() < 1e-9);
    assert!(
        start >= end - 10.0 - 1e-9 && start <= end - 9.0,
        "range starts at {start}"
    );
    // The bytes: each snapshot of this session costs the same, so the bound is that times
    // the count.
    let one = live.snapshot().bytes;
    assert!(most_bytes <= bound * one + std::mem::size_of_val(live.journal()));
    // Every instant of the range can still be shown; older ones show the range's start.
    assert_eq!(
        timeline.session_at(&live, 0).steps(),
        timeline.range_steps(&live).0
    );
}

// ---------------------------------------------------------------------------------------------
// Recordings and links.

fn a_few_edits() -> Session {
    let mut s = Session::new(Scenario::paper());
    let mut t = Timeline::new(&s);
    drive(&mut s, &mut t, 16_000);
    s
}

fn view() -> View {
    View {
        target_m: [0.1, 0.0, 0.9],
        yaw_rad: -2.0,
        pitch_rad: 0.5,
        distance_m: 3.0,
        follow: true,
    }
}

#[test]
fn a_link_round_trips_and_replays_to_the_same_states() {
    let live = a_few_edits();
    let rec = Recording::of(&live, 12_345, Some(view()));
    let url = link::link("https://example.org/qms/?backend=gl#old", &rec);
    assert!(url.starts_with("https://example.org/qms/?backend=gl#run="));
    eprintln!(
        "a link to the paper scenario with {} inputs over 16 s: {} characters",
        live.journal().len(),
        url.len()
    );
    assert!(url.len() < 2000, "{} characters", url.len());
    let back = link::decode(&url).unwrap();
    assert_eq!(back, rec);
    let (replayed, timeline) = back.replay().unwrap();
    assert_eq!(world(&replayed), world(&live));
    let shown = timeline.session_at(&replayed, back.at_step);
    assert_eq!(shown.steps(), 12_345);
    // A recording file round-trips too.
    let file = rec.to_json();
    assert_eq!(Recording::from_json(file.as_bytes()).unwrap(), rec);
}

/// The baselines travel in a link too: a switch to `se3`, its gain edited, compare mode with
/// `pid`, the PID's gain edited; the replay reaches the same states bit for bit.
#[test]
fn a_link_with_the_baselines_and_their_gains_replays_to_the_same_states() {
    let mut live = Session::new(Scenario::paper());
    let mut t = Timeline::new(&live);
    while live.steps() < 8_000 {
        match live.steps() {
            1_000 => live.switch_controller(ControllerKind::Se3),
            2_000 => live
                .set_baseline_gain(ControllerKind::Se3, "k_x", 20.0)
                .unwrap(),
            3_000 => live
                .set_compare(&[ControllerKind::Se3, ControllerKind::Pid])
                .unwrap(),
            4_000 => {
                live.focus_on(1);
                live.set_baseline_gain(ControllerKind::Pid, "vel_k_p", 7.0)
                    .unwrap();
            }
            _ => {}
        }
        live.step_once();
        if live.steps().is_multiple_of(16) {
            t.observe(&live);
        }
    }
    assert!(live.vehicles.iter().all(|v| v.running()));
    assert_eq!(live.vehicles[1].sim.controller.pid.vel_k_p, 7.0);
    let rec = Recording::of(&live, 7_000, None);
    let url = link::link(link::DEFAULT_BASE_URL, &rec);
    let back = link::decode(&url).unwrap();
    assert_eq!(back, rec);
    let (replayed, _) = back.replay().unwrap();
    assert_eq!(world(&replayed), world(&live));
    assert_eq!(replayed.vehicles[0].sim.controller.se3.k_x, 20.0);
}

#[test]
fn a_scenario_that_is_not_built_in_travels_as_its_text() {
    let mut sc = Scenario::from_toml_str(qms::scenario::PAPER_SCENARIO, None).unwrap();
    sc.file.duration_s = 110.0;
    let sc = Scenario::check(sc.file).unwrap();
    let mut live = Session::new(sc);
    for _ in 0..1500 {
        live.step_once();
    }
    live.set_wind([0.0, 2.0, 0.0]).unwrap();
    for _ in 0..1500 {
        live.step_once();
    }
    let rec = Recording::of(&live, live.steps(), None);
    assert!(matches!(
        rec.scenario,
        qms::timeline::recording::ScenarioSource::Toml(_)
    ));
    let url = link::link(link::DEFAULT_BASE_URL, &rec);
    eprintln!("a link with the scenario's text: {} characters", url.len());
    let (replayed, _) = link::decode(&url).unwrap().replay().unwrap();
    assert_eq!(world(&replayed), world(&live));
}

#[test]
fn every_kind_of_damaged_link_gets_its_own_error() {
    let rec = Recording::of(&a_few_edits(), 1000, None);
    let good = link::link(link::DEFAULT_BASE_URL, &rec);
    // Truncated: at a whole number of base64 groups the data decode and do not inflate;
    // anywhere else base64 itself may refuse the tail. Either says the link is damaged.
    let data_at = good.find("#run=").unwrap() + 5;
    let whole = data_at + (good.len() - data_at - 12) / 4 * 4;
    let e = link::decode(&good[..whole]).unwrap_err();
    assert!(matches!(e, LinkError::Inflate(_)), "{e:?}");
    for cut in 1..8 {
        let e = link::decode(&good[..good.len() - cut]).unwrap_err();
        assert!(
            matches!(e, LinkError::Inflate(_) | LinkError::Base64(_)),
            "{e:?}"
        );
        assert!(e.to_string().contains("damaged"), "{e}");
    }
    // One character changed in the middle: the checksum (or the inflater) catches it.
    let mut flipped = good.clone().into_bytes();
    let i = flipped.len() - 40;
    flipped[i] = if flipped[i] == b'A' { b'B' } else { b'A' };
    let flipped = String::from_utf8(flipped).unwrap();
    let e = link::decode(&flipped).unwrap_err();
    assert!(matches!(e, LinkError::Inflate(_)), "{e:?}");
    assert!(e.to_string().contains("damaged"), "{e}");
    // Not base64url.
    let e = link::decode(&format!("{good}%20")).unwrap_err();
    assert!(matches!(e, LinkError::Base64(_)), "{e:?}");
    assert!(e.to_string().contains("'%'"), "{e}");
    // No fragment.
    assert_eq!(
        link::decode("https://example.org/qms/"),
        Err(LinkError::NotALink)
    );
    // Oversized.
    let huge = format!("#run={}", "A".repeat(link::MAX_LINK_CHARS + 1));
    assert!(matches!(
        link::decode(&huge),
        Err(LinkError::TooLong { .. })
    ));
    // Another version.
    let mut newer = rec.clone();
    newer.qms_recording = 2;
    let e = link::decode(&link::link("x", &newer)).unwrap_err();
    assert_eq!(
        e,
        LinkError::Recording(RecordingError::Version { found: 2 }),
        "{e}"
    );
    assert!(e.to_string().contains("version 2"), "{e}");
    // Something else deflated.
    let foreign = {
        use base64::Engine as _;
        use std::io::Write as _;
        let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
        z.write_all(br#"{"hello": "world"}"#).unwrap();
        base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(z.finish().unwrap())
    };
    // A deflate bomb: 17 MB of spaces in a short link, refused at the limit, in megabytes.
    let bomb = {
        use base64::Engine as _;
        use std::io::Write as _;
        let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::best());
        z.write_all(&vec![b' '; 17 << 20]).unwrap();
        base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(z.finish().unwrap())
    };
    let e = link::decode(&format!("#run={bomb}")).unwrap_err();
    assert_eq!(e, LinkError::TooBig);
    assert!(e.to_string().contains("more than 16 MB"), "{e}");
    let e = link::decode(&format!("#run={foreign}")).unwrap_err();
    assert!(
        e.to_string().contains("no `qms_recording` version field"),
        "{e}"
    );
}

#[test]
fn a_recording_out_of_range_is_refused_with_the_entry_and_the_field() {
    let live = a_few_edits();
    let mut rec = Recording::of(&live, 100, None);
    let i = rec
        .journal
        .iter()
        .position(|e| matches!(e.input, qms::interactive::Input::RicGain { .. }))
        .unwrap();
    if let qms::interactive::Input::RicGain { value, .. } = &mut rec.journal[i].input {
        *value = -1.0;
    }
    let err = rec.replay().unwrap_err();
    let e = err.to_string();
    assert!(
        e.contains(&format!("journal entry {}", i + 1)) && e.contains("kp"),
        "{e}"
    );
    // The one validation error: the field is the entry's (0-based, as in the JSON).
    match &err {
        RecordingError::Invalid(input) => assert_eq!(input.field_path(), format!("journal[{i}]")),
        other => panic!("{other:?}"),
    }
    let mut rec = Recording::of(&live, 100, None);
    rec.end_step = 10_000_000;
    let err = rec.replay().unwrap_err();
    let e = err.to_string();
    assert!(e.contains("at most 3600 s"), "{e}");
    match &err {
        RecordingError::Invalid(input) => assert_eq!(input.field_path(), "end_step"),
        other => panic!("{other:?}"),
    }
    // A live setting out of range names its field too.
    let mut rec = Recording::of(&live, 100, None);
    rec.journal.push(qms::interactive::Entry {
        step: rec.end_step,
        input: qms::interactive::Input::Delay { ms: 500.0 },
    });
    let err = rec.replay().unwrap_err();
    match &err {
        RecordingError::Invalid(input) => {
            assert_eq!(
                input.field_path(),
                format!("journal[{}].delay_ms", rec.journal.len() - 1)
            );
            assert!(input.message.contains("[0, 200] ms, got 500"), "{input}");
        }
        other => panic!("{other:?}"),
    }
    let mut rec = Recording::of(&live, 100, None);
    rec.journal.swap(0, 3);
    let e = rec.replay().unwrap_err().to_string();
    assert!(e.contains("must not decrease"), "{e}");
    let e = Recording::from_json(b"{\"qms_recording\": 1, \"scenario\": {\"builtin\": \"moon\"}, \"end_step\": 0, \"at_step\": 0, \"journal\": []}")
        .unwrap()
        .replay()
        .unwrap_err()
        .to_string();
    assert!(e.contains("no built-in scenario is called `moon`"), "{e}");
    // Steps that are not counts: said in the user's terms, not the parser's.
    for (json, said) in [
        (
            r#"{"qms_recording": 1, "scenario": {"builtin": "paper"}, "end_step": -5, "at_step": 0, "journal": []}"#,
            "the end step is negative (-5)",
        ),
        (
            r#"{"qms_recording": 1, "scenario": {"builtin": "paper"}, "end_step": 10, "at_step": 2.5, "journal": []}"#,
            "the shown step must be a whole number of steps, got 2.5",
        ),
        (
            r#"{"qms_recording": 1, "scenario": {"builtin": "paper"}, "end_step": 10, "at_step": 0, "journal": [{"step": -1, "input": "pick"}]}"#,
            "journal entry 1's step is negative (-1)",
        ),
    ] {
        let e = Recording::from_json(json.as_bytes()).unwrap_err();
        assert!(matches!(e, RecordingError::Format(_)), "{e:?}");
        let e = e.to_string();
        assert!(e.contains(said), "{e}");
        assert!(!e.contains("expected u64"), "{e}");
    }
}

#[test]
fn the_csv_of_a_recording_without_inputs_is_qms_runs_csv() {
    let sc = Scenario::paper();
    let mut live = Session::new(sc.clone());
    for _ in 0..10_000 {
        live.step_once();
    }
    let csv = Recording::of(&live, live.steps(), None).run_csv().unwrap();
    let sim = sc.simulation(ControllerKind::Ric, None);
    let record = qms::run::run(&sim, false);
    let full = qms::run::to_csv(&record);
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 1 + 500, "a row every 20 ms over 10 s");
    // `qms run` logs every 10 ms: every other one of its rows.
    let every_other: Vec<&str> = full
        .lines()
        .take(1)
        .chain(full.lines().skip(1).step_by(2))
        .take(rows.len())
        .collect();
    assert!(rows == every_other, "the session's rows are not qms run's");
}
