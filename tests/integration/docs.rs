//! The handbook in `docs/` is what `shadelab docs` generates: every page is snapshotted
//! (insta) and must equal the committed file; every picture's pixels must equal the committed
//! PNG's, and their digests are snapshotted. When this fails, the docs are stale: run
//! `cargo run --release -- docs` and review with `cargo insta review`.

use shadelab::handbook::{Handbook, Sources};

use crate::common::root;

fn handbook() -> Handbook {
    Handbook::generate(&Sources {
        meshes: root().join("tests/meshes"),
        scenes: root().join("exercises/scenes"),
    })
    .unwrap()
}

#[test]
fn every_generated_page_matches_its_snapshot_and_the_committed_docs() {
    for page in handbook().pages {
        insta::assert_snapshot!(page.path.replace(['/', '.'], "_"), page.text);
        let committed = std::fs::read_to_string(root().join("docs").join(&page.path)).unwrap_or_default();
        assert!(
            committed == page.text,
            "docs/{} is stale: run `cargo run --release -- docs`",
            page.path
        );
    }
}

#[test]
fn every_picture_matches_its_digest_and_the_committed_png_and_its_renders_are_unchanged() {
    let book = handbook();
    let digests: Vec<String> = book
        .pictures
        .iter()
        .map(|p| format!("{} {}x{} {}", p.path, p.canvas.width, p.canvas.height, p.digest()))
        .collect();
    insta::assert_snapshot!("pictures", digests.join("\n"));
    // The renders inside the figures, without their labels: annotations may change (the
    // snapshot above), the rendered pixels may not.
    let renders: Vec<String> = book
        .pictures
        .iter()
        .filter(|p| !p.renders.is_empty())
        .map(|p| format!("{} {}", p.path, p.renders.join(" ")))
        .collect();
    insta::assert_snapshot!("renders", renders.join("\n"));
    for picture in &book.pictures {
        let path = root().join("docs").join(&picture.path);
        let committed = image::open(&path)
            .unwrap_or_else(|e| panic!("{}: {e}: run `cargo run --release -- docs`", path.display()));
        let rgb = committed.to_rgb8();
        let same = rgb.width() == picture.canvas.width
            && rgb.height() == picture.canvas.height
            && rgb.pixels().zip(&picture.canvas.pixels).all(|(a, b)| a.0 == *b);
        assert!(
            same,
            "docs/{} is stale: run `cargo run --release -- docs`",
            picture.path
        );
    }
}

#[test]
fn every_picture_a_page_references_exists_and_every_picture_is_referenced() {
    let book = handbook();
    let text: String = book.pages.iter().map(|p| p.text.as_str()).collect();
    for picture in &book.pictures {
        assert!(
            text.contains(&format!("({})", picture.path)),
            "{} is not referenced",
            picture.path
        );
    }
    for page in &book.pages {
        for (i, _) in page.text.match_indices("](img/") {
            let rest = &page.text[i + 2..];
            let target = &rest[..rest.find(')').unwrap()];
            assert!(
                book.pictures.iter().any(|p| p.path == target),
                "{} references missing {target}",
                page.path
            );
        }
    }
}
