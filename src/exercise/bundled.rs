//! The exercises shipped in `exercises/`, embedded so the main job runs from any directory.
//!
//! In: nothing. Out: [`BUNDLED`] (path, text) pairs and [`all`], every one parsed.
//! Invariant: every bundled exercise parses and solves (tested).

use crate::error::Error;
use crate::exercise::question::Exercise;
use crate::exercise::source::Source;

/// `(path, text)` of each bundled exercise, in the order the summary prints them.
pub const BUNDLED: [(&str, &str); 1] = [(
    "exercises/exercise1.toml",
    include_str!("../../exercises/exercise1.toml"),
)];

/// Every bundled exercise, parsed.
pub fn all() -> Result<Vec<Exercise>, Error> {
    BUNDLED
        .iter()
        .map(|(path, text)| Exercise::parse(Source::new(*path, *text)))
        .collect()
}
