//! `own-controller`: the whole `qms` command line and app, with `hover-pd` among the
//! controllers: `own-controller run paper.toml --controller hover-pd`, sweeps naming it,
//! `own-controller --compare` (the app).

fn main() -> std::process::ExitCode {
    qms::cli::main_with([own_controller::controller()])
}
