//! Sweeps on one machine or many (native): the runs in parallel on a rayon pool (each run is
//! independent and deterministic; the rows are collected in run order, so `--jobs` does not
//! change a byte), stopping cleanly on request with the finished runs kept; the output folder
//! (`runs.csv`, `timing.csv`, `summary.json`, `summary.md`, the figures, and `sweep.json`,
//! the manifest that lets shards be merged anywhere); and the merge of shard folders into the
//! files an unsharded run writes.

use super::execute::{RunRow, RunTiming, execute};
use super::rows::{parse_runs_csv, parse_timing_csv, runs_csv, timing_csv};
use super::spec::SweepFile;
use super::{Shard, Summary, Sweep};
use crate::output::{create_folder, write_into};
use crate::scenario::ScenarioFile;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// The output folder's format version (`sweep.json`'s `qms_sweep`).
pub const FORMAT_VERSION: u32 = 1;

/// What a batch of runs gave.
#[derive(Clone, Debug, Default)]
pub struct BatchResult {
    /// The finished runs' rows, in run order.
    pub rows: Vec<RunRow>,
    /// Their timings, in the same order.
    pub timings: Vec<RunTiming>,
    /// Whether the batch was stopped before every run finished.
    pub stopped: bool,
}

/// Run `indices` of `sweep` on `jobs` threads. `stop` stops the batch (runs not started are
/// skipped; runs in flight finish); `on_done` is called after each run, from its thread.
pub fn run_batch(
    sweep: &Sweep,
    indices: &[u64],
    jobs: usize,
    stop: &AtomicBool,
    on_done: &(dyn Fn(&RunRow) + Sync),
) -> Result<BatchResult, String> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| format!("cannot start {jobs} worker threads: {e}"))?;
    let results: Vec<Option<Result<(RunRow, RunTiming), String>>> = pool.install(|| {
        indices
            .par_iter()
            .with_max_len(1)
            .map(|&i| {
                if stop.load(Ordering::Relaxed) {
                    return None;
                }
                let r = execute(sweep, i, true);
                if let Ok((row, _)) = &r {
                    on_done(row);
                }
                Some(r)
            })
            .collect()
    });
    let mut out = BatchResult::default();
    for r in results {
        match r {
            None => out.stopped = true,
            Some(Ok((row, timing))) => {
                out.rows.push(row);
                out.timings.push(timing);
            }
            Some(Err(e)) => return Err(e),
        }
    }
    Ok(out)
}

/// `sweep.json`: what an output folder holds, enough to merge it with others anywhere.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// The format version ([`FORMAT_VERSION`]).
    pub qms_sweep: u32,
    /// The spec as TOML.
    pub spec_toml: String,
    /// The base scenario's file as TOML.
    pub scenario_toml: String,
    /// Runs in the whole sweep.
    pub total_runs: u64,
    /// The shard `[K, N]` this folder holds (absent: every run).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<[u64; 2]>,
    /// Runs in `runs.csv`.
    pub runs: u64,
    /// Whether the sweep was stopped before its runs were done.
    pub stopped_early: bool,
}

impl Manifest {
    /// The manifest of a folder of `rows` of a sweep.
    pub fn new(
        spec: &SweepFile,
        base: &ScenarioFile,
        sweep: &Sweep,
        shard: Option<Shard>,
        runs: u64,
        stopped_early: bool,
    ) -> Manifest {
        Manifest {
            qms_sweep: FORMAT_VERSION,
            spec_toml: spec.to_toml(),
            scenario_toml: toml::to_string(base).unwrap_or_default(),
            total_runs: sweep.total_runs(),
            shard: shard.map(|s| [s.index, s.count]),
            runs,
            stopped_early,
        }
    }

    /// The sweep this manifest describes (checked again).
    pub fn sweep(&self, file: &str) -> Result<(SweepFile, ScenarioFile, Sweep), String> {
        let spec = SweepFile::parse(&self.spec_toml, None)
            .map_err(|e| format!("{file}: the spec it holds: {e}"))?;
        let base: ScenarioFile = toml::from_str(&self.scenario_toml)
            .map_err(|e| format!("{file}: the scenario it holds: {}", e.message()))?;
        let sweep = spec.check(&base).map_err(|e| format!("{file}: {e}"))?;
        if sweep.total_runs() != self.total_runs {
            return Err(format!(
                "{file}: says {} runs, its spec gives {}",
                self.total_runs,
                sweep.total_runs()
            ));
        }
        Ok((spec, base, sweep))
    }
}

/// Write an output folder's data: `runs.csv`, `timing.csv`, `summary.json`, `summary.md` and
/// `sweep.json` (the front end draws the figures from the summary: `figures::sweep`).
/// Returns the summary and the files written.
pub fn write_outputs(
    dir: &Path,
    manifest: &Manifest,
    sweep: &Sweep,
    rows: &[RunRow],
    timings: &[RunTiming],
) -> Result<(Summary, Vec<PathBuf>), String> {
    create_folder(dir)?;
    let summary = Summary::of(sweep, rows);
    let mut files = vec![
        write_into(dir, "runs.csv", runs_csv(sweep, rows).as_bytes())?,
        write_into(dir, "timing.csv", timing_csv(timings).as_bytes())?,
        write_into(dir, "summary.json", summary.to_json().as_bytes())?,
        write_into(dir, "summary.md", summary.to_markdown().as_bytes())?,
    ];
    let json = serde_json::to_string_pretty(manifest).map_err(|e| e.to_string())? + "\n";
    files.push(write_into(dir, "sweep.json", json.as_bytes())?);
    Ok((summary, files))
}

/// A read output folder.
#[derive(Clone, Debug)]
pub struct Folder {
    /// Its manifest.
    pub manifest: Manifest,
    /// Its rows.
    pub rows: Vec<RunRow>,
    /// Its timings.
    pub timings: Vec<RunTiming>,
}

fn read(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))
}

/// Read an output folder (`sweep.json`, `runs.csv`, `timing.csv`).
pub fn read_folder(dir: &Path) -> Result<(Folder, Sweep, SweepFile, ScenarioFile), String> {
    let mpath = dir.join("sweep.json");
    let manifest: Manifest = serde_json::from_str(&read(&mpath)?)
        .map_err(|e| format!("{}: not a QMS sweep manifest: {e}", mpath.display()))?;
    if manifest.qms_sweep != FORMAT_VERSION {
        return Err(format!(
            "{}: format version {}, this qms reads version {FORMAT_VERSION}",
            mpath.display(),
            manifest.qms_sweep
        ));
    }
    let (spec, base, sweep) = manifest.sweep(&mpath.display().to_string())?;
    let rpath = dir.join("runs.csv");
    let rows = parse_runs_csv(&sweep, &read(&rpath)?, &rpath.display().to_string())?;
    let tpath = dir.join("timing.csv");
    let timings = parse_timing_csv(&read(&tpath)?, &tpath.display().to_string())?;
    Ok((
        Folder {
            manifest,
            rows,
            timings,
        },
        sweep,
        spec,
        base,
    ))
}

/// Join shard folders into one sweep's rows: the same spec and scenario in each, no run
/// twice, every run present. Returns what [`write_outputs`] needs.
pub fn merge(dirs: &[PathBuf]) -> Result<(Manifest, Sweep, Vec<RunRow>, Vec<RunTiming>), String> {
    let Some(first) = dirs.first() else {
        return Err("merge: name the shard folders to merge".into());
    };
    let (folder, sweep, _, _) = read_folder(first)?;
    let mut rows = folder.rows;
    let mut timings = folder.timings;
    let reference = folder.manifest;
    for dir in &dirs[1..] {
        let (f, _, _, _) = read_folder(dir)?;
        if f.manifest.spec_toml != reference.spec_toml
            || f.manifest.scenario_toml != reference.scenario_toml
        {
            return Err(format!(
                "{}: not the same sweep as {} (its spec or scenario differs)",
                dir.display(),
                first.display()
            ));
        }
        rows.extend(f.rows);
        timings.extend(f.timings);
    }
    rows.sort_by_key(|r| r.spec.index);
    timings.sort_by_key(|t| t.index);
    for w in rows.windows(2) {
        if w[0].spec.index == w[1].spec.index {
            return Err(format!(
                "merge: run {} is in more than one folder (the same shard given twice?)",
                w[0].spec.index
            ));
        }
    }
    let total = sweep.total_runs();
    if rows.len() as u64 != total {
        let missing = (0..total)
            .find(|i| rows.binary_search_by_key(i, |r| r.spec.index).is_err())
            .unwrap_or(0);
        return Err(format!(
            "merge: {} of the sweep's {total} runs are missing (run {missing} first): a shard \
             not given, or one stopped early",
            total - rows.len() as u64
        ));
    }
    let manifest = Manifest {
        shard: None,
        runs: total,
        stopped_early: false,
        ..reference
    };
    Ok((manifest, sweep, rows, timings))
}
