//! `own-controller`: the whole `qms` command line and app, with `hover-pd` among the
//! controllers: `own-controller run paper.toml --controller hover-pd`, sweeps naming it,
//! `own-controller --compare` (the app). Built for wasm32 (with trunk, QMS's `index.html`
//! and `Trunk.toml` beside this crate's `Cargo.toml`), the page's app has it too.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    qms::cli::main_with([own_controller::controller()])
}

#[cfg(target_arch = "wasm32")]
fn main() {
    qms::web::start_with([own_controller::controller()]);
}
