//! The `ringwing` binary: the command line over the library.

fn main() -> std::process::ExitCode {
    ringwing::cli::main()
}
