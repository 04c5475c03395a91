//! The `shadelab` binary: parse the flags, run the command, map the outcome to an exit code
//! (0 success, 1 checked and found wrong, 2 bad input or usage).

mod cli;

use std::alloc::{GlobalAlloc, Layout, System};
use std::process::ExitCode;

/// The system's allocator, except that an allocation the system refuses ends the program with
/// one line and exit code 2 (bad input: an image or a mesh too large for the memory) instead
/// of an abort with a backtrace. Work that can estimate its memory refuses earlier, naming the
/// flag (`limits::check_memory`); outputs are written to a temporary file and renamed, so an
/// existing output survives either way.
struct ExitOnOutOfMemory;

impl ExitOnOutOfMemory {
    fn check(pointer: *mut u8, size: usize) -> *mut u8 {
        if pointer.is_null() {
            out_of_memory(size);
        }
        pointer
    }
}

/// Writes the message without allocating and leaves with exit code 2.
#[cold]
fn out_of_memory(size: usize) -> ! {
    let mut line = [0u8; 160];
    let mut len = 0;
    let mut put = |bytes: &[u8]| {
        line[len..len + bytes.len()].copy_from_slice(bytes);
        len += bytes.len();
    };
    put(b"shadelab: error: out of memory: an allocation of ");
    let mut digits = [0u8; 20];
    let (mut first, mut n) = (digits.len(), size);
    loop {
        first -= 1;
        digits[first] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    put(&digits[first..]);
    put(b" bytes failed; choose a smaller image or mesh\n");
    // SAFETY: writing a buffer we own to standard error, then ending the process without
    // running destructors (nothing can be allocated now).
    unsafe {
        libc::write(2, line.as_ptr().cast(), len);
        libc::_exit(2)
    }
}

// SAFETY: every call is passed on to `System` unchanged; only a null result is intercepted.
unsafe impl GlobalAlloc for ExitOnOutOfMemory {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        Self::check(unsafe { System.alloc(layout) }, layout.size())
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        Self::check(unsafe { System.alloc_zeroed(layout) }, layout.size())
    }
    unsafe fn dealloc(&self, pointer: *mut u8, layout: Layout) {
        unsafe { System.dealloc(pointer, layout) }
    }
    unsafe fn realloc(&self, pointer: *mut u8, layout: Layout, size: usize) -> *mut u8 {
        Self::check(unsafe { System.realloc(pointer, layout, size) }, size)
    }
}

#[global_allocator]
static ALLOCATOR: ExitOnOutOfMemory = ExitOnOutOfMemory;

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
