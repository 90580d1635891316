use std::process::ExitCode;

fn main() -> ExitCode {
    legolizer::cli::run()
}
