//! `docs/courses.md`, "Exercises as courses write them": the conventions and the mistakes
//! they name, the course exercises with their sources and worked solutions, a class's
//! variants, and how the PrairieLearn export maps each question.
//!
//! In: the bundled exercises (`exercises/*.toml`, `exercises/variants/`).
//! Out: one [`Page`]; deterministic (no timings, no dates).

use super::{Handbook, Page, table};
use crate::error::Error;
use crate::exercise::check::Tolerance;
use crate::exercise::quantity::Kind;
use crate::exercise::variants::Variants;
use crate::exercise::{Exercise, Source, bundled, solve};

/// The course exercises, in the order the page shows them.
const COURSE_FILES: [&str; 7] = [
    "exercises/textbook_unnormalized.toml",
    "exercises/opengl_lighting.toml",
    "exercises/autograder_blinn_phong.toml",
    "exercises/two_sided.toml",
    "exercises/clamped_colour.toml",
    "exercises/transformed_normal.toml",
    "exercises/per_vertex_colours.toml",
];

const VARIANTS: &str = "exercises/variants/exercise1_variants.toml";

fn bundled_exercise(path: &str) -> Result<Exercise, Error> {
    let (_, text) = bundled::BUNDLED
        .iter()
        .find(|(p, _)| *p == path)
        .ok_or_else(|| Error::input(path, "not bundled"))?;
    Exercise::parse(Source::new(path, *text))
}

fn conventions_table() -> String {
    let rows = [
        [
            "`normalize`",
            "`true`",
            "`false`, or the list normalized (`[\"N\", \"V\"]`)",
            "where N, L, V, H are formed",
            "`unnormalized_n/l/v`, `normalized_n/l/v`",
        ],
        [
            "`clamp`",
            "`false`",
            "`true`: each colour clamped to [0, 1] (Gouraud: each vertex colour first)",
            "every colour a question reports",
            "`clamped_colour`, `unclamped_colour`",
        ],
        [
            "`light_direction`",
            "`\"to_light\"`",
            "`\"from_light\"`: the direction the light travels, L = −direction",
            "where a directional light's L is formed",
            "`light_direction_reversed`",
        ],
        [
            "`face_normal`",
            "`\"geometric\"`",
            "`\"vertex_average\"`: the normalized average of the vertex normals",
            "`face_normal`, `flat`, `back_facing`",
            "`other_face_normal`",
        ],
        [
            "`two_sided`",
            "`false`",
            "`true`: N flipped towards the viewer when N·V < 0",
            "where N meets V",
            "`two_sided_lighting`, `one_sided_lighting`",
        ],
        [
            "`specular_gate`",
            "`true`",
            "`false`: no zero specular where N·L ≤ 0",
            "the specular factor",
            "`specular_not_gated`, `specular_gated`",
        ],
    ];
    let rows: Vec<Vec<String>> = rows
        .iter()
        .map(|r| r.iter().map(|c| c.to_string()).collect())
        .collect();
    table(
        &[
            "key",
            "default (the lecture)",
            "the other convention",
            "consulted at",
            "the mistake it names",
        ],
        &rows,
    )
}

fn element(kind: Kind, tolerance: Tolerance) -> String {
    let comparison = match tolerance {
        Tolerance::Relative { relative, absolute } => format!("relabs, rtol {relative}, atol {absolute}"),
        Tolerance::SigFigs { sigfigs } => format!("sigfig, digits {sigfigs}"),
        Tolerance::Decimals { decimals } => format!("decdig, digits {decimals}"),
    };
    match kind {
        Kind::Scalar => format!("`pl-number-input` ({comparison})"),
        Kind::Vector | Kind::Colour => format!("`pl-matrix-component-input` 1×3 ({comparison})"),
        Kind::Boolean => "`pl-multiple-choice` (yes / no)".into(),
    }
}

fn variants_section() -> Result<String, Error> {
    let exercise = bundled_exercise(VARIANTS)?;
    let variants = Variants::read(&exercise)?.ok_or_else(|| Error::input(VARIANTS, "has no [variants]"))?;
    let keys: Vec<String> = variants.keys.iter().map(|k| variant_key_name(&k.path)).collect();
    let mut header: Vec<&str> = vec!["seed"];
    header.extend(keys.iter().map(String::as_str));
    header.extend(["diffuse", "specular", "specular_moved_camera"]);
    let mut rows = Vec::new();
    for seed in 0..8u64 {
        let drawn = variants.draw(&exercise, seed)?;
        let solution = solve(&drawn.exercise)?;
        let mut row = vec![seed.to_string()];
        row.extend(drawn.values.iter().map(|(_, v)| format!("`{v}`")));
        row.extend(solution.solutions.iter().map(|s| s.answer()));
        rows.push(row);
    }
    Ok(format!(
        "## A class's variants\n\n`{VARIANTS}` is the lecture's Exercise 1 with a `[variants]` table \
         ({} different exercises before `require`). The first seeds draw:\n\n{}\n\
         `shadelab variant {VARIANTS} --seed 3` prints seed 3's exercise; \
         `shadelab grade` with a `seed` column grades each student against their own numbers.\n",
        variants.combinations(),
        table(&header, &rows)
    ))
}

fn variant_key_name(path: &[crate::exercise::variants::rewrite::Segment]) -> String {
    crate::exercise::variants::rewrite::path_text(path)
}

pub fn add(book: &mut Handbook) -> Result<(), Error> {
    let mut text = String::from(
        "# Exercises as courses write them\n\n\
         Generated by `shadelab docs`. Courses, textbooks and autograders compute the Phong model in \
         conventions of their own: vectors used as given, colours clamped as OpenGL clamps them, a \
         light's direction as the way it travels, no zero-specular gate, two-sided lighting; lights \
         with separate ambient, diffuse and specular intensities, spotlights, quadratic attenuation; \
         colours per vertex; a model matrix. An exercise file says which (`[conventions]`, or \
         `conventions = {...}` on a question), and the solver, the checker and the grader follow it. \
         The file format is in [exercises/README.md](../exercises/README.md).\n\n\
         ## Conventions, and the mistakes they name\n\n\
         Every convention is one field of one value (`src/illum/conventions.rs`), consulted at one \
         place; the other value of a field is also a known mistake, so a student who clamps, who \
         forgets the gate or who takes the light's travel direction is diagnosed as such. Two \
         mistakes at once are diagnosed too (\"N and L both unnormalized\"), after any single \
         mistake that fits.\n\n",
    );
    text += &conventions_table();
    text += "\n## The course exercises\n\n";
    let mut rows = Vec::new();
    for path in COURSE_FILES {
        let exercise = bundled_exercise(path)?;
        let conventions = exercise.conventions.written();
        rows.push(vec![
            format!("`{path}`"),
            exercise.title.clone().unwrap_or_default(),
            if conventions.is_empty() {
                "the lecture's".into()
            } else {
                format!("`{}`", conventions.join("`, `"))
            },
        ]);
    }
    text += &table(&["file", "what it asks", "conventions"], &rows);
    for path in COURSE_FILES {
        let exercise = bundled_exercise(path)?;
        let solution = solve(&exercise)?;
        text += &format!(
            "\n### {path}\n\n`shadelab solve {path}`\n\n```text\n{}\n```\n",
            solution.text().trim_end()
        );
    }
    text += "\n";
    text += &variants_section()?;
    text += "\n## Export to PrairieLearn\n\n\
             `shadelab export prairielearn FILE -o DIR --variants N` writes `info.json`, `question.html` \
             and `server.py`, whose `generate(data)` picks one of N precomputed variants. Each question \
             becomes one element, its tolerance mapped to the element's comparison:\n\n";
    let exercise = bundled_exercise("exercises/textbook_unnormalized.toml")?;
    let two_sided = bundled_exercise("exercises/two_sided.toml")?;
    let rows: Vec<Vec<String>> = exercise
        .questions
        .iter()
        .chain(two_sided.questions.iter().take(2))
        .map(|q| {
            vec![
                format!("`{}`", q.id),
                q.tolerance.describe(),
                element(q.kind(), q.tolerance),
            ]
        })
        .collect();
    text += &table(&["question", "shadelab tolerance", "PrairieLearn element"], &rows);
    book.pages.push(Page {
        path: "courses.md".into(),
        text,
    });
    Ok(())
}
