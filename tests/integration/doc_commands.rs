//! Every command the documentation shows runs as written: the `shadelab …` lines of the fenced
//! code blocks of README.md, exercises/README.md and docs/*.md (also `$ shadelab …` and
//! `target/release/shadelab …`), and the commands standing alone in a table cell, are run
//! through `bash -c`, as a reader pastes them, in a scratch copy of the files they read.
//! A command fails when it exits 2 (bad usage or input) or dies (a signal, a panic's 101);
//! exit 1 ("checked and found wrong") is what some examples show on purpose.
//!
//! Not run: `shadelab serve` (a server), lines with placeholders (`FILE`, `...`, `…`, `<…>`).
//! Long commands are shortened by [`SHORTENED`] (the flags they show are still parsed), or
//! skipped by [`SKIPPED`], each with its reason.

use crate::common::{root, scratch};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The documents whose commands are run.
fn documents() -> Vec<PathBuf> {
    let mut docs = vec![root().join("README.md"), root().join("exercises/README.md")];
    let mut pages: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .expect("docs/ exists")
        .map(|e| e.expect("a readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    pages.sort();
    docs.extend(pages);
    docs
}

/// A command shown in a document, with where it stands.
#[derive(Clone, Debug, PartialEq)]
struct Shown {
    line: usize,
    command: String,
}

/// What a reader would paste: the command without a prompt and without a trailing comment.
fn command_of(text: &str) -> Option<String> {
    let text = text.trim();
    let text = text.strip_prefix("$ ").unwrap_or(text);
    let runs = ["shadelab ", "target/release/shadelab "]
        .iter()
        .any(|p| text.starts_with(p));
    if !runs {
        return None;
    }
    // A comment: ` # …` (a `#` inside a word or a quoted value is not one).
    let command = match text.find(" # ") {
        Some(i) => &text[..i],
        None => text,
    };
    Some(command.trim_end().to_string())
}

/// Whether a command cannot be run as written: a server, or a placeholder for the reader.
fn not_runnable(command: &str) -> bool {
    let words: Vec<&str> = command.split_whitespace().collect();
    words.get(1) == Some(&"serve")
        || command.contains("...")
        || command.contains('…')
        || command.contains('<')
        || words.iter().any(|w| *w == "FILE" || w.starts_with("FILE."))
}

/// The commands in `text`: in fenced code blocks, and a table cell holding only `` `shadelab …` ``.
fn commands_in(text: &str) -> Vec<Shown> {
    let mut shown = Vec::new();
    let mut fenced = false;
    for (i, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        let candidates: Vec<String> = if fenced {
            command_of(line).into_iter().collect()
        } else if line.trim_start().starts_with('|') {
            line.split('|')
                .map(str::trim)
                .filter_map(|cell| cell.strip_prefix('`')?.strip_suffix('`'))
                .filter(|code| !code.contains('`'))
                .filter_map(command_of)
                .collect()
        } else {
            Vec::new()
        };
        for command in candidates.into_iter().filter(|c| !not_runnable(c)) {
            shown.push(Shown { line: i + 1, command });
        }
    }
    shown
}

/// Commands shortened to keep this test short: (the command's start, flags replaced or added).
/// A flag already in the command gets the short value; one missing is added.
const SHORTENED: &[(&str, &[(&str, &str)])] = &[
    // The full sweep is 60 configurations × 8 frames at the scene's size.
    (
        "shadelab tradeoff",
        &[("--size", "48x36"), ("--runs", "1"), ("--warmup", "0")],
    ),
    // 30 frames after 3 warm-up at 1024 × 1024; one frame still parses and renders the size shown.
    ("shadelab bench", &[("--frames", "1"), ("--warmup", "0")]),
    (
        "target/release/shadelab bench",
        &[("--frames", "1"), ("--warmup", "0")],
    ),
];

/// Commands not run, and why.
const SKIPPED: &[(&str, &str)] = &[(
    "shadelab docs",
    "regenerates the whole handbook (a trade-off sweep and every figure, ~20 s); the docs \
     tests generate it through the library, and `shadelab docs --help` is run below",
)];

/// The command as run: shortened when [`SHORTENED`] says so, `None` when [`SKIPPED`].
fn as_run(command: &str) -> Option<String> {
    let starts = |prefix: &str| command == prefix || command.starts_with(&format!("{prefix} "));
    if SKIPPED.iter().any(|(prefix, _)| starts(prefix)) {
        return None;
    }
    let Some((_, flags)) = SHORTENED.iter().find(|(prefix, _)| starts(prefix)) else {
        return Some(command.to_string());
    };
    let mut words: Vec<String> = command.split_whitespace().map(String::from).collect();
    for (flag, value) in flags.iter() {
        match words.iter().position(|w| w == flag) {
            Some(i) if i + 1 < words.len() => words[i + 1] = value.to_string(),
            _ => words.extend([flag.to_string(), value.to_string()]),
        }
    }
    Some(words.join(" "))
}

/// A scratch copy of what the commands read (the exercises, their scenes, the test meshes,
/// `verify`'s Mesa fixtures),
/// with `shadelab` and `target/release/shadelab` standing for the binary under test.
fn workspace() -> tempfile::TempDir {
    let dir = scratch();
    for folder in ["exercises", "tests/meshes", "tests/fixtures"] {
        copy_tree(&root().join(folder), &dir.path().join(folder));
    }
    let binary = PathBuf::from(env!("CARGO_BIN_EXE_shadelab"));
    for place in ["bin", "target/release"] {
        std::fs::create_dir_all(dir.path().join(place)).unwrap();
        std::os::unix::fs::symlink(&binary, dir.path().join(place).join("shadelab")).unwrap();
    }
    dir
}

fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_tree(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).unwrap();
        }
    }
}

/// Longest a documented command may take here before it counts as failed.
const TIMEOUT: Duration = Duration::from_secs(60);

/// Runs `command` with `bash -c` in `dir`: its exit code (`None` if killed by a signal or the
/// timeout) and the first line of its stderr.
fn run(dir: &Path, command: &str) -> (Option<i32>, String) {
    let path = format!(
        "{}:{}",
        dir.join("bin").display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut child = Command::new("bash")
        .args(["-c", command])
        .current_dir(dir)
        .env("PATH", path)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("bash runs");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break Some(status);
        }
        if start.elapsed() > TIMEOUT {
            child.kill().ok();
            child.wait().ok();
            break None;
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let mut stderr = String::new();
    if let Some(mut pipe) = child.stderr.take() {
        std::io::Read::read_to_string(&mut pipe, &mut stderr).ok();
    }
    let first = stderr
        .lines()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("")
        .to_string();
    match status {
        Some(s) => (s.code(), first),
        None => (None, format!("still running after {} s", TIMEOUT.as_secs())),
    }
}

#[test]
fn every_command_the_documentation_shows_runs_as_written() {
    let mut failures = Vec::new();
    let mut ran = 0;
    for document in documents() {
        let name = document.strip_prefix(root()).unwrap().display().to_string();
        let text = std::fs::read_to_string(&document).unwrap();
        // Each document in its own copy, its commands in order (a later one may read what an
        // earlier one wrote, as a reader's would).
        let dir = workspace();
        for shown in commands_in(&text) {
            let Some(command) = as_run(&shown.command) else {
                continue;
            };
            ran += 1;
            let (code, stderr) = run(dir.path(), &command);
            if !matches!(code, Some(0 | 1)) {
                let code = code.map_or("a signal".to_string(), |c| format!("exit {c}"));
                failures.push(format!(
                    "{name}:{}: `{}` → {code}: {stderr}",
                    shown.line, shown.command
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "documented commands that fail:\n{}",
        failures.join("\n")
    );
    assert!(
        ran >= 30,
        "only {ran} documented commands found: is the extraction broken?"
    );
}

#[test]
fn the_skipped_commands_still_parse() {
    let dir = workspace();
    for (prefix, _) in SKIPPED {
        let (code, stderr) = run(dir.path(), &format!("{prefix} --help"));
        assert_eq!(code, Some(0), "{prefix} --help: {stderr}");
    }
}

#[test]
fn commands_are_taken_from_code_blocks_and_table_cells_without_prompts_comments_or_placeholders() {
    let text = "\
shadelab solve outside.toml
```sh
shadelab solve a.toml            # a comment
$ shadelab check a.toml --answer 'x=1/2'
target/release/shadelab bench --sphere 64x32
shadelab: error: an output line, not a command
shadelab solve FILE
shadelab serve --port 8080
shadelab check a.toml --answer ID=VALUE ...
```
| command | example |
|---|---|
| `solve` | `shadelab solve b.toml` |
| prose | see `shadelab solve c.toml` and more |
";
    let commands: Vec<(usize, String)> = commands_in(text)
        .into_iter()
        .map(|s| (s.line, s.command))
        .collect();
    assert_eq!(
        commands,
        [
            (3, "shadelab solve a.toml".to_string()),
            (4, "shadelab check a.toml --answer 'x=1/2'".to_string()),
            (5, "target/release/shadelab bench --sphere 64x32".to_string()),
            (13, "shadelab solve b.toml".to_string()),
        ]
    );
}

#[test]
fn long_commands_are_shortened_keeping_their_flags_and_skipped_ones_are_not_run() {
    assert_eq!(
        as_run("shadelab tradeoff --precisions f64 --size 320x240 --runs 9 --warmup 2").as_deref(),
        Some("shadelab tradeoff --precisions f64 --size 48x36 --runs 1 --warmup 0")
    );
    assert_eq!(
        as_run("shadelab bench --size 1024x1024").as_deref(),
        Some("shadelab bench --size 1024x1024 --frames 1 --warmup 0")
    );
    assert_eq!(as_run("shadelab docs"), None);
    assert_eq!(as_run("shadelab docsmith").as_deref(), Some("shadelab docsmith"));
}
