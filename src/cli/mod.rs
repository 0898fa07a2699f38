//! The `rrt-planner` command line: planning (the default), `fk`, `check`,
//! `bench` and `verify`. Binary-only: the library speaks no flags. Exit
//! codes, in one place ([`CliError::code`]): 0 done, 1 no path or not
//! verified (or not valid), 2 bad input, 3 an output could not be written.

/// `eprintln!` that does not panic when stderr is a closed pipe: the
/// message is lost, but the exit code still tells.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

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
    /// The run succeeded but an output file could not be written: 3.
    Output(String),
}

impl CliError {
    /// A library error, with the flag it came from where there is one.
    pub fn from_setup(e: rrt_planner::setup::SetupError) -> CliError {
        Self::from_setup_in(e, None)
    }

    /// [`Self::from_setup`] for a run set up from a problem file as well
    /// as flags: the setting may be the file's, so both are named.
    pub fn from_setup_in(
        e: rrt_planner::setup::SetupError,
        file: Option<&rrt_planner::problem_file::ProblemFile>,
    ) -> CliError {
        match (setup::flag_of(&e), file) {
            (Some(flag), Some(f)) => {
                CliError::Input(format!("{flag} or {}: {e}", f.source.display()))
            }
            (Some(flag), None) => CliError::Input(format!("{flag}: {e}")),
            (None, _) => CliError::Input(e.to_string()),
        }
    }

    pub fn code(&self) -> u8 {
        match self {
            CliError::Failed(_) => 1,
            CliError::Input(_) => 2,
            CliError::Output(_) => 3,
        }
    }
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
                // `--help | head -1` closes the pipe early: not an error.
                use std::io::Write as _;
                let _ = write!(std::io::stdout(), "{e}");
                return ExitCode::SUCCESS;
            }
            // clap's first line names the flag and the problem; the usage
            // lines after it are noise for a one-line report.
            let text = e.to_string();
            say!("{}", text.lines().next().unwrap_or("invalid arguments"));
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
        Err(e) => {
            match &e {
                CliError::Failed(msg) => say!("{msg}"),
                CliError::Input(msg) | CliError::Output(msg) => say!("error: {msg}"),
            }
            ExitCode::from(e.code())
        }
    }
}
