//! The QMS simulation core compiled to wasm32 for Node: the cross-platform determinism check
//! (`e2e/wasm-core.mjs` compares these bytes with the native `qms run`'s) and the wasm speed
//! benchmark (`e2e/wasm-bench.mjs` times `run_with_metrics` against the native `qms bench`).
//! Built by `scripts/test.sh` with the web build's profile:
//!
//! ```text
//! cargo build --profile web --locked -p wasm-core --target wasm32-unknown-unknown
//! wasm-bindgen --target nodejs --out-dir target/wasm-core \
//!     target/wasm32-unknown-unknown/web/wasm_core.wasm
//! ```
//!
//! Natively this crate is empty.

#[cfg(target_arch = "wasm32")]
mod exports {
    use qms::control::ControllerKind;
    use qms::random::{PINNED_FIRST_VALUES, PINNED_NORMALS, PINNED_STREAMS, PINNED_UNIFORMS};
    use qms::random::{Rng, Stream};
    use qms::run::{CsvRecorder, run_with, run_with_metrics};
    use qms::scenario::Scenario;
    use wasm_bindgen::prelude::*;

    /// The scenario file's text and the controller's name, checked.
    fn scenario_and_controller(
        scenario: &str,
        controller: &str,
    ) -> Result<(Scenario, ControllerKind), String> {
        let sc = Scenario::from_toml_str(scenario, None).map_err(|e| e.to_string())?;
        let kind = ControllerKind::parse(controller)
            .ok_or_else(|| format!("unknown controller `{controller}`"))?;
        Ok((sc, kind))
    }

    /// The CSV `qms run SCENARIO --controller CONTROLLER` writes, computed here: `scenario`
    /// is the scenario file's text.
    #[wasm_bindgen]
    pub fn trajectory_csv(scenario: &str, controller: &str) -> Result<String, String> {
        let (sc, kind) = scenario_and_controller(scenario, controller)?;
        let sim = sc.simulation(kind, None);
        let mut csv = CsvRecorder::for_scenario(Vec::new(), &sc);
        run_with(&sim, false, &mut csv);
        let bytes = csv.finish().map_err(|e| e.to_string())?;
        String::from_utf8(bytes).map_err(|e| e.to_string())
    }

    /// One run of the scenario (the file's text) with `controller`, metrics computed online
    /// and nothing kept: what `qms bench` times natively. Returns the hold phase's largest
    /// end-effector error, m (a result the run cannot be optimized away without).
    #[wasm_bindgen]
    pub fn bench_run(scenario: &str, controller: &str) -> Result<f64, String> {
        let (sc, kind) = scenario_and_controller(scenario, controller)?;
        let sim = sc.simulation(kind, None);
        Ok(run_with_metrics(&sc, &sim).hold_ee_position_error_max_m)
    }

    /// The open-loop flight `qms vehicle NAME --open-loop SECONDS` prints, of a built-in
    /// vehicle, computed here.
    #[wasm_bindgen]
    pub fn vehicle_open_loop_csv(name: &str, seconds: f64) -> Result<String, String> {
        let b = qms::vehicle::builtin::builtin(name)
            .ok_or_else(|| format!("no built-in vehicle `{name}`"))?;
        let v = b.load().map_err(|e| e.to_string())?;
        Ok(qms::articulated::open_loop::open_loop_csv(&v, seconds))
    }

    /// Whether the random streams give here the values the native tests pin
    /// (`tests/random_streams.rs`), as a JSON report.
    #[wasm_bindgen]
    pub fn random_streams_report() -> String {
        let firsts: Vec<[u64; 3]> = PINNED_STREAMS
            .iter()
            .map(|&s| {
                let mut r = Rng::new(7, s);
                [r.next_u64(), r.next_u64(), r.next_u64()]
            })
            .collect();
        let mut r = Rng::new(7, Stream::Turbulence { axis: 0 });
        let normals: Vec<u64> = (0..4).map(|_| r.standard_normal().to_bits()).collect();
        let uniforms: Vec<u64> = (0..2).map(|_| r.uniform(-1.0, 3.0).to_bits()).collect();
        let same = firsts == PINNED_FIRST_VALUES
            && normals == PINNED_NORMALS
            && uniforms == PINNED_UNIFORMS;
        format!(
            "{{\"same\":{same},\"first_values\":\"{firsts:?}\",\"normals\":\"{normals:?}\",\"uniforms\":\"{uniforms:?}\"}}"
        )
    }
}
