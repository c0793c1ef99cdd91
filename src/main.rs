//! The `tutor` command line; see [`tutor::cli`].

fn main() -> std::process::ExitCode {
    tutor::cli::main(None)
}
