//! Proptest settings shared by the unit tests and the integration tests (which include this
//! file by path): `cases` cases unless `PROPTEST_CASES` says otherwise, a fixed seed unless
//! `PROPTEST_RNG_SEED` gives another (so a run of the suite draws the same cases every time
//! and cannot fail by chance), failures persisted in a committed file and replayed first.
//! Compiled only for tests.

#![allow(dead_code)]

use proptest::test_runner::{Config, FileFailurePersistence, RngSeed};

/// The seed every property starts from.
pub const SEED: u64 = 0x5ead_1ab0;

/// The settings for the unit tests (failures in `src/proptest-regressions.txt`).
pub fn config(cases: u32) -> Config {
    config_persisted_in(cases, "src/proptest-regressions.txt")
}

/// The settings, with failures persisted in `path` (relative to the package root).
pub fn config_persisted_in(cases: u32, path: &'static str) -> Config {
    let mut config = Config::default(); // reads PROPTEST_CASES and PROPTEST_RNG_SEED
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = cases;
    }
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = RngSeed::Fixed(SEED);
    }
    config.failure_persistence = Some(Box::new(FileFailurePersistence::Direct(path)));
    config
}
