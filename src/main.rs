//! The `shadelab` binary: parse the flags, run the command, map the outcome to an exit code
//! (0 success, 1 checked and found wrong, 2 bad input or usage).

mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    // Die quietly on a closed pipe (`shadelab solve … | head`), as command-line tools do,
    // instead of panicking inside println!.
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
        // A file size limit (`ulimit -f`) makes a write fail with EFBIG, reported as an error
        // (the output written to a temporary file first, the old one kept), not a killed process.
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
    cli::main()
}
