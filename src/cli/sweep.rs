//! `qms sweep SPEC` and `qms sweep merge DIR...`: robustness sweeps on every core with a
//! progress bar (stderr, only on a terminal), Ctrl-C stopping cleanly with the finished runs
//! written, shards for batch schedulers, and their merge.

use crate::sweep::batch::{Manifest, merge, run_batch, write_outputs};
use crate::sweep::{Shard, Summary, spec};
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

#[derive(clap::Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct SweepArgs {
    #[command(subcommand)]
    pub merge: Option<SweepCommand>,
    /// The sweep spec (TOML; assets/sweeps/payload-wind.toml is the example study).
    #[arg(required = true)]
    pub spec: Option<PathBuf>,
    /// Worker threads (default: every core).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..=1024))]
    pub jobs: Option<u16>,
    /// Output folder (created if missing).
    #[arg(long, default_value = "qms-sweep")]
    pub out: PathBuf,
    /// Run only every N-th run starting at K (0 <= K < N), for a batch scheduler's array of
    /// jobs: `--shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`; join the folders with
    /// `qms sweep merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Print the summary as JSON (default: Markdown).
    #[arg(long)]
    pub json: bool,
    /// Write nothing; print only the summary.
    #[arg(long)]
    pub no_files: bool,
}

#[derive(clap::Subcommand, Debug)]
pub enum SweepCommand {
    /// Join shard folders into the files an unsharded run writes (byte for byte).
    Merge(MergeArgs),
}

#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// The shard folders (each written by `qms sweep SPEC --shard K/N --out DIR`).
    #[arg(required = true, num_args = 1..)]
    pub dirs: Vec<PathBuf>,
    /// Output folder (created if missing).
    #[arg(long, default_value = "qms-sweep")]
    pub out: PathBuf,
    /// Print the summary as JSON (default: Markdown).
    #[arg(long)]
    pub json: bool,
    /// Write nothing; print only the summary.
    #[arg(long)]
    pub no_files: bool,
}

/// A sweep's output folder: its data (`write_outputs`) and its figures from the summary.
fn write_folder(
    dir: &std::path::Path,
    manifest: &Manifest,
    sweep: &crate::sweep::Sweep,
    rows: &[crate::sweep::execute::RunRow],
    timings: &[crate::sweep::execute::RunTiming],
) -> Result<(Summary, Vec<std::path::PathBuf>), String> {
    let (summary, mut files) = write_outputs(dir, manifest, sweep, rows, timings)?;
    files.extend(crate::figures::sweep::write_sweep_figures(dir, &summary)?);
    Ok((summary, files))
}

fn print_summary(summary: &Summary, json: bool) {
    if json {
        print!("{}", summary.to_json());
    } else {
        print!("{}", summary.to_markdown());
    }
}

/// `qms sweep merge`.
fn merge_command(args: &MergeArgs) -> Result<(), String> {
    let (manifest, sweep, rows, timings) = merge(&args.dirs)?;
    let summary = if args.no_files {
        Summary::of(&sweep, &rows)
    } else {
        let (summary, files) = write_folder(&args.out, &manifest, &sweep, &rows, &timings)?;
        eprintln!(
            "qms: merged {} folders, {} runs, into {} ({} files)",
            args.dirs.len(),
            rows.len(),
            args.out.display(),
            files.len()
        );
        summary
    };
    print_summary(&summary, args.json);
    Ok(())
}

/// `qms sweep`. Returns whether it was stopped by Ctrl-C.
pub fn sweep_command(args: &SweepArgs) -> Result<bool, String> {
    if let Some(SweepCommand::Merge(m)) = &args.merge {
        return merge_command(m).map(|()| false);
    }
    let path = args.spec.as_ref().ok_or("give the sweep spec file")?;
    let loaded = spec::load(path).map_err(|e| e.to_string())?;
    let sweep = &loaded.sweep;
    let shard = args.shard.as_deref().map(Shard::parse).transpose()?;
    let indices = sweep.run_indices(shard);
    let jobs = args.jobs.map_or_else(
        || std::thread::available_parallelism().map_or(1, |n| n.get()),
        usize::from,
    );
    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        // A second Ctrl-C ends at once.
        let _ = ctrlc::set_handler(move || {
            if stop.swap(true, Ordering::SeqCst) {
                std::process::exit(130);
            }
            eprintln!(
                "\nqms: stopping: the runs in flight finish, the finished runs are written (Ctrl-C again to quit now)"
            );
        });
    }
    let bar = indicatif::ProgressBar::new(indices.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:24}] {pos}/{len} runs, {per_sec}, ETA {eta}",
        )
        .map_err(|e| e.to_string())?
        .progress_chars("=> "),
    );
    let started = std::time::Instant::now();
    let result = run_batch(sweep, &indices, jobs, &stop, &|_| bar.inc(1))?;
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    let done = result.rows.len();
    eprintln!(
        "qms: {done} of {} runs{} in {seconds:.1} s on {jobs} thread(s): {:.2} runs/s, {:.2} per thread",
        indices.len(),
        shard.map_or(String::new(), |s| format!(
            " (shard {}/{} of {})",
            s.index,
            s.count,
            sweep.total_runs()
        )),
        done as f64 / seconds.max(1e-9),
        done as f64 / seconds.max(1e-9) / jobs as f64,
    );
    let summary = if args.no_files {
        Summary::of(sweep, &result.rows)
    } else {
        let manifest = Manifest::new(
            &loaded.spec,
            &loaded.base,
            sweep,
            shard,
            done as u64,
            result.stopped,
        );
        let (summary, files) =
            write_folder(&args.out, &manifest, sweep, &result.rows, &result.timings)?;
        eprintln!(
            "qms: wrote {} (runs.csv, timing.csv, summary.json, summary.md, sweep.json, {} figure files)",
            args.out.display(),
            files.len() - 5
        );
        summary
    };
    print_summary(&summary, args.json);
    if result.stopped {
        eprintln!(
            "qms: stopped by Ctrl-C after {done} of {} runs; the files hold the finished runs",
            indices.len()
        );
    }
    Ok(result.stopped)
}
