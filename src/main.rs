//! The `footing` command: the desktop app and its headless commands.

fn main() -> std::process::ExitCode {
    footing::cli::main()
}
