//! The crate's promises on arbitrary input, as checks the fuzz targets and the test suite
//! share.
//!
//! In: arbitrary bytes, read as one of the inputs a user can give: an expression, an exercise
//! file, a scene file, an OBJ file, an answers file, a class CSV.
//! Out: nothing; each function panics when a promise is broken, which is what `cargo fuzz`
//! (the targets in `fuzz/`) reports as a crash and what `tests/integration/fuzz_regressions.rs`
//! replays for every input a fuzzer ever crashed on.
//!
//! The promises: no panic and no abort (stack overflow, allocation of an absurd size, a hang
//! that a size limit should have stopped); an error is one line, of bounded length; a number
//! printed as an answer is finite (no `NaN` or `inf` in a solution, a verdict or a grade).
//! Inputs that are not UTF-8 are skipped (the CLI refuses them before any parser sees them).

use crate::error::Error;
use crate::exercise::{Exercise, Source, check, grade, solve};
use crate::scene::{Scene, Shape};

/// The longest error message accepted (quoted inputs are cut to
/// [`crate::error::MAX_QUOTED_CHARS`] characters, so messages stay far below this).
pub const MAX_MESSAGE_CHARS: usize = 1000;

/// Largest polygon count a scene may ask for before [`scene`] skips rendering it (the limits
/// allow far more; rendering it would only slow the fuzzer down).
const MAX_FUZZED_POLYGONS: u64 = 20_000;

/// Panics unless `error`'s message is one line of at most [`MAX_MESSAGE_CHARS`] characters.
pub fn assert_one_line(error: &Error) {
    let message = error.to_string();
    assert!(
        !message.contains(['\n', '\r']),
        "a message of several lines: {message:?}"
    );
    let length = message.chars().count();
    assert!(
        length <= MAX_MESSAGE_CHARS,
        "a message of {length} characters: {message:.300}"
    );
}

/// Panics when `text`, printed as answers, holds a non-finite number.
pub fn assert_finite_numbers(text: &str) {
    for word in text.split(|c: char| !(c.is_alphanumeric() || c == '.' || c == '-')) {
        let bare = word.trim_start_matches('-').to_ascii_lowercase();
        assert!(
            !(bare == "nan" || bare == "inf" || bare == "infinity"),
            "a non-finite number printed: {word} in {text:.500}"
        );
    }
}

fn text(data: &[u8]) -> Option<&str> {
    std::str::from_utf8(data).ok()
}

/// An expression, as a flag, a given or an answer gives it.
pub fn expression(data: &[u8]) {
    let Some(input) = text(data) else { return };
    match crate::expr::parse_number(input, "--kd") {
        Ok(v) => assert!(v.is_finite(), "{input:.200} = {v}"),
        Err(e) => assert_one_line(&e),
    }
    match crate::expr::parse_scalar_or_triple(input, "--normal") {
        Ok(v) => assert!(v.iter().all(|c| c.is_finite()), "{input:.200} = {v:?}"),
        Err(e) => assert_one_line(&e),
    }
    if let Err(e) = crate::limits::parse_image_size(input, "--size") {
        assert_one_line(&e);
    }
}

/// An exercise file: read, and when valid, solved.
pub fn exercise(data: &[u8]) {
    let Some(input) = text(data) else { return };
    let exercise = match Exercise::parse(Source::new("fuzz.toml", input)) {
        Ok(exercise) => exercise,
        Err(e) => return assert_one_line(&e),
    };
    match solve(&exercise) {
        Ok(solution) => {
            // The file's own prose (title, source, note, question texts and ids) is echoed as
            // written and may hold the word `inf`: only the rest is the solver's.
            let prose = prose_of(&exercise);
            assert_finite_numbers(&without(solution.text(), &prose));
            assert_finite_numbers(&without(solution.json().to_string(), &prose));
        }
        Err(e) => assert_one_line(&e),
    }
}

/// The words an exercise file gives as text, longest first, as printed and as JSON quotes them.
fn prose_of(exercise: &Exercise) -> Vec<String> {
    let mut prose: Vec<String> = [&exercise.title, &exercise.source, &exercise.note]
        .into_iter()
        .flatten()
        .cloned()
        .chain(
            exercise
                .questions
                .iter()
                .flat_map(|q| q.text.iter().cloned().chain([q.id.clone()])),
        )
        .filter(|p| !p.is_empty())
        .collect();
    let quoted: Vec<String> = prose
        .iter()
        .map(|p| {
            serde_json::to_string(p)
                .expect("a string serializes")
                .trim_matches('"')
                .to_string()
        })
        .collect();
    prose.extend(quoted);
    prose.sort_by_key(|p| std::cmp::Reverse(p.len()));
    prose
}

fn without(mut text: String, prose: &[String]) -> String {
    for p in prose {
        text = text.replace(p.as_str(), " ");
    }
    text
}

/// A bundled exercise for the answer and grade targets.
fn bundled_exercise() -> Exercise {
    crate::exercise::bundled::all()
        .expect("the bundled exercises are valid")
        .into_iter()
        .find(|e| e.path.ends_with("several_lights.toml"))
        .expect("several_lights.toml is bundled")
}

/// An answers file, checked against a bundled exercise.
pub fn answers(data: &[u8]) {
    let Some(input) = text(data) else { return };
    let answers = match crate::exercise::check::read_answers(&Source::new("answers.toml", input)) {
        Ok(answers) => answers,
        Err(e) => return assert_one_line(&e),
    };
    match check(&bundled_exercise(), &answers) {
        Ok(verdicts) => {
            for line in verdicts.iter().flat_map(|v| v.lines()) {
                assert!(!line.contains('\n'), "{line:?}");
            }
        }
        Err(e) => assert_one_line(&e),
    }
}

/// A class CSV, graded against a bundled exercise.
pub fn grade_csv(data: &[u8]) {
    let Some(input) = text(data) else { return };
    match grade(&bundled_exercise(), &Source::new("class.csv", input)) {
        Ok(grades) => {
            grades.table();
            grades.json();
        }
        Err(e) => assert_one_line(&e),
    }
}

/// An OBJ file: read, then given vertex normals and searched for T-junctions.
pub fn obj(data: &[u8]) {
    let Some(input) = text(data) else { return };
    let loaded = match crate::mesh::parse_obj(input, "fuzz.obj") {
        Ok(loaded) => loaded,
        Err(e) => return assert_one_line(&e),
    };
    for warning in &loaded.report.warnings {
        assert!(!warning.contains('\n'), "{warning:?}");
    }
    let mesh = loaded.mesh.without_normals();
    match mesh.with_vertex_normals(Default::default()) {
        Ok(with_normals) => {
            for n in with_normals.normals().unwrap_or(&[]) {
                assert!(n.is_finite(), "{n:?}");
            }
        }
        Err(e) => assert_one_line(&e),
    }
    mesh.t_junctions(crate::mesh::T_JUNCTION_TOLERANCE);
}

/// A scene file: read, and when valid and small, prepared and rendered in the three models at
/// 48 × 32 pixels (OBJ objects are not loaded: a scene may name any path, `/dev/zero` too).
pub fn scene(data: &[u8]) {
    let Some(input) = text(data) else { return };
    let mut scene = match Scene::parse("fuzz.toml", input) {
        Ok(scene) => scene,
        Err(e) => return assert_one_line(&e),
    };
    let polygons: u64 = scene.objects.iter().map(|o| polygon_estimate(&o.shape)).sum();
    if polygons > MAX_FUZZED_POLYGONS || scene.objects.iter().any(|o| matches!(o.shape, Shape::Obj(_))) {
        return;
    }
    (scene.width, scene.height) = (48, 32);
    let prepared = match crate::render::prepare(&scene) {
        Ok(prepared) => prepared,
        Err(e) => return assert_one_line(&e),
    };
    for model in crate::shading::ShadingModel::ALL {
        if let Err(e) = crate::render::render(&prepared, &crate::render::RenderOptions::new(model)) {
            assert_one_line(&e);
        }
    }
}

/// About how many polygons a shape tessellates into.
fn polygon_estimate(shape: &Shape) -> u64 {
    match *shape {
        Shape::UvSphere { stacks, slices } => stacks as u64 * slices as u64,
        Shape::Icosphere { level } => 20 << (2 * level.min(20)),
        Shape::Plane { divisions, .. } => divisions as u64 * divisions as u64,
        Shape::Cylinder { slices, stacks, .. } => slices as u64 * (stacks as u64 + 2),
        Shape::Corrugated { ridges, .. } => 2 * ridges as u64,
        Shape::Obj(_) => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_finite_number_check_finds_nan_and_inf_words_only() {
        assert_finite_numbers("diffuse = 0.70711 (= √2/2), info: infinite-precision");
        assert!(std::panic::catch_unwind(|| assert_finite_numbers("N = (NaN, NaN, NaN)")).is_err());
        assert!(std::panic::catch_unwind(|| assert_finite_numbers("total -inf")).is_err());
    }
}
