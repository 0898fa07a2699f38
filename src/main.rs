//! The `rrt-planner` binary: the command line lives here, not in the
//! library.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
