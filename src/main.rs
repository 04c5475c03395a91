//! The `shadelab` binary: parse the flags, run the command, map the outcome to an exit code
//! (0 success, 1 checked and found wrong, 2 bad input or usage).

mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    cli::main()
}
