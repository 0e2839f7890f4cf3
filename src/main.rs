//! `qms`: natively the command line (and, without a subcommand, the app); in the browser the
//! app.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    qms::cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {
    qms::web::start();
}
