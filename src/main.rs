//! The `ringwing` binary: the command line over the library (natively, with
//! no subcommand, the design explorer); in the browser, the design explorer.

/// mimalloc natively (Cargo.toml says why); the browser keeps Rust's own.
#[cfg(not(target_arch = "wasm32"))]
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    ringwing::cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {
    #[cfg(feature = "app")]
    ringwing::app::web::start();
}

/// The state the page shows, as JSON, for the page's end-to-end test
/// (`window.wasmBindings.ringwing_state()`).
#[cfg(all(target_arch = "wasm32", feature = "app"))]
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn ringwing_state() -> String {
    ringwing::app::web::state_json()
}
