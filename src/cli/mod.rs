//! The `rrt-planner` command line: planning (the default), `fk`, `check`,
//! `bench` and `verify`. Input errors exit with 2, a plan without a path with 1.

mod args;
mod bench;
mod inspect;
mod plan;
mod setup;
mod verify;
mod visual;

use std::process::ExitCode;

use clap::Parser;

pub use args::Cli;

/// A failure the binary reports in one line.
#[derive(Debug)]
pub enum CliError {
    /// Bad files or flags: exit code 2.
    Input(String),
    /// The search ran but found nothing (or could not be verified): 1.
    Failed(String),
}

impl<E: std::error::Error> From<E> for CliError {
    fn from(e: E) -> Self {
        CliError::Input(e.to_string())
    }
}

/// Parses the process arguments and runs the command.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                print!("{e}");
                return ExitCode::SUCCESS;
            }
            // clap's first line names the flag and the problem; the usage
            // lines after it are noise for a one-line report.
            let text = e.to_string();
            eprintln!("{}", text.lines().next().unwrap_or("invalid arguments"));
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Some(args::Command::Fk(a)) => inspect::fk(&a),
        Some(args::Command::Check(a)) => inspect::check(&a),
        Some(args::Command::Bench(a)) => bench::run(&a),
        Some(args::Command::Verify(a)) => verify::run(&a),
        None => plan::run(&cli.plan),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Input(msg)) => {
            eprintln!("error: {msg}");
            ExitCode::from(2)
        }
        Err(CliError::Failed(msg)) => {
            eprintln!("{msg}");
            ExitCode::from(1)
        }
    }
}
