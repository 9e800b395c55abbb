//! The `ringwing` binary: the command line over the library (natively, with
//! no subcommand, the design explorer); in the browser, the design explorer.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    ringwing::cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {
    #[cfg(feature = "app")]
    ringwing::app::start_web();
}
