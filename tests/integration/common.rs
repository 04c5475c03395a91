//! Helpers every area's tests share: running the `shadelab` binary, scratch folders unique to
//! each test, and the proptest settings.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// What a run of the binary gave: its exit code and its output as text.
#[derive(Debug)]
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `shadelab` with `args` in the repository's root (so that `exercises/…` paths resolve).
pub fn shadelab<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> Run {
    shadelab_in(&root(), args)
}

/// Runs `shadelab` with `args` in `dir`.
pub fn shadelab_in<S: AsRef<std::ffi::OsStr>>(dir: &Path, args: &[S]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_shadelab"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the shadelab binary runs");
    Run {
        // A signal (no exit code) is reported as -1, which no assertion accepts.
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// The repository's root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The real meshes shipped with the tests (`tests/meshes/`, provenance in its SOURCES.md).
pub fn meshes() -> PathBuf {
    root().join("tests/meshes")
}

/// A fresh folder of its own for one test, removed when the value is dropped: tests running
/// in parallel threads never share a file.
pub fn scratch() -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix("shadelab-test-")
        .tempdir()
        .expect("a temporary folder")
}

/// Writes `text` as `name` in `dir` and returns the path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("the scratch folder is writable");
    path
}

#[path = "../../src/testing.rs"]
mod testing;

/// Proptest settings (`src/testing.rs`): `cases` cases unless `PROPTEST_CASES` says
/// otherwise, a fixed seed, failures persisted in `tests/integration/proptest-regressions.txt`.
pub fn config(cases: u32) -> proptest::test_runner::Config {
    testing::config_persisted_in(cases, "tests/integration/proptest-regressions.txt")
}

/// A file written in a folder of its own; the folder is removed when the value is dropped.
pub struct TempFile {
    _dir: tempfile::TempDir,
    pub path: String,
}

/// Writes `text` as `name` in a fresh scratch folder.
pub fn temp_file(name: &str, text: &str) -> TempFile {
    let dir = scratch();
    let path = write(dir.path(), name, text).to_string_lossy().into_owned();
    TempFile { _dir: dir, path }
}
