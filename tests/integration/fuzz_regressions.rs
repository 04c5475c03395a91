//! Every input a fuzzer ever crashed on (`fuzz/regressions/<target>/`), and the minimized
//! corpora the fuzzing reached (`fuzz/corpus/<target>/`), replayed through the same promise
//! checks the fuzz targets run (`shadelab::fuzzing`): no panic, one-line errors, no NaN.
//!
//! A new crash found by `cargo fuzz run TARGET` is fixed at its cause and its input copied
//! into `fuzz/regressions/TARGET/`, named after what it broke.

use crate::common::root;

type Check = fn(&[u8]);

const TARGETS: [(&str, Check); 6] = [
    ("expression", shadelab::fuzzing::expression),
    ("exercise", shadelab::fuzzing::exercise),
    ("scene", shadelab::fuzzing::scene),
    ("obj", shadelab::fuzzing::obj),
    ("answers", shadelab::fuzzing::answers),
    ("grade", shadelab::fuzzing::grade_csv),
];

/// The files directly in `fuzz/<kind>/<target>/`, sorted (none when the folder is missing).
fn inputs(kind: &str, target: &str) -> Vec<std::path::PathBuf> {
    let dir = root().join("fuzz").join(kind).join(target);
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .map(|entries| {
            entries
                .map(|e| e.unwrap().path())
                .filter(|p| p.is_file())
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    files
}

fn replay(kind: &str) -> usize {
    let mut count = 0;
    for (target, check) in TARGETS {
        for path in inputs(kind, target) {
            let data = std::fs::read(&path).unwrap();
            let outcome = std::panic::catch_unwind(|| check(&data));
            assert!(
                outcome.is_ok(),
                "{} breaks a promise (see the panic above)",
                path.display()
            );
            count += 1;
        }
    }
    count
}

#[test]
fn every_input_a_fuzzer_crashed_on_keeps_every_promise() {
    let replayed = replay("regressions");
    assert!(replayed > 0, "fuzz/regressions holds the crash inputs");
}

#[test]
fn the_minimized_fuzz_corpora_keep_every_promise() {
    let replayed = replay("corpus");
    for (target, _) in TARGETS {
        assert!(
            !inputs("corpus", target).is_empty(),
            "fuzz/corpus/{target} is empty"
        );
    }
    assert!(replayed >= TARGETS.len());
}
