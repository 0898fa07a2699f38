fn main() -> std::process::ExitCode {
    rrt_planner::cli::main()
}
