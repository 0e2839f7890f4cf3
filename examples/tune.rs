use qms::control::ControllerKind;
use qms::scenario::Scenario;
fn main() {
    let mut sc = Scenario::paper();
    let mut kinds = Vec::new();
    let mut verbose = false;
    for a in std::env::args().skip(1) {
        if let Some(k) = ControllerKind::parse(&a) {
            kinds.push(k);
            continue;
        }
        if a == "-v" {
            verbose = true;
            continue;
        }
        // chan:field=value
        let (lhs, v) = a.split_once('=').unwrap();
        let (c, f) = lhs.split_once(':').unwrap();
        let v: f64 = v.parse().unwrap();
        let chans: Vec<usize> = c.split(',').map(|x| x.parse().unwrap()).collect();
        for ci in chans {
            let g = &mut sc.fmrlc.gains[ci];
            match f {
                "ge" => g.g_e = v,
                "gc" => g.g_c = v,
                "gu" => g.g_u = v,
                "gye" => g.g_ye = v,
                "gyc" => g.g_yc = v,
                "gp" => g.g_p = v,
                "wm" => g.omega_m_rad_s = v,
                _ => panic!(),
            }
        }
    }
    for kind in kinds {
        let sim = sc.simulation(kind, None);
        let rec = qms::run::run(&sc, kind, &sim, true);
        let m = qms::run::metrics(&sc, &rec);
        let late: Vec<_> = rec.samples.iter().filter(|x| x.time_s > 66.0).collect();
        let tv2: f64 = late.windows(2).map(|w| (w[1].q[7] - w[0].q[7]).abs()).sum();
        println!("theta2 TV after 66 s: {tv2:.3}");
        println!(
            "{} status {:?} max tilt {:.3} hold ee err {:.4} tv {:.2?} compute {:?} sat {:.3}",
            m.controller,
            m.status,
            m.max_tilt_rad,
            m.hold_ee_position_error_max_m,
            m.total_variation_phi_theta_rad,
            m.compute_ns_mean_p99,
            m.rotor_saturation_fraction
        );
        for c in &m.channels {
            if verbose || ["X", "Y", "Z", "theta2", "ee_x"].contains(&c.channel.as_str()) {
                println!(
                    "  {:14} rmse {:9.5} max {:9.5} pick {:?} {:?} place {:?} {:?}",
                    c.channel,
                    c.rmse,
                    c.max_error,
                    c.peak_after_pick.map(|x| (x * 1e4).round() / 1e4),
                    c.recovery_after_pick_s,
                    c.peak_after_place.map(|x| (x * 1e4).round() / 1e4),
                    c.recovery_after_place_s
                );
            }
        }
    }
}
