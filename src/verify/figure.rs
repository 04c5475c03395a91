//! The side-by-side figure of a verification: image | reference | error map | FLIP map, and
//! a second row for the best explanation when the claimed conventions do not match.
//!
//! In: a [`Verification`]'s pictures. Out: one [`Canvas`]. The error map shows the largest
//! channel difference per pixel (×16, so 2/255 is a dim grey and 16/255 white); pixels
//! covered only in the image are red, only in the reference cyan.

use super::compare::Comparison;
use super::flip::Flip;
use super::{Verdict, Verification};
use crate::picture::{Canvas, Panel, labelled_row};

/// Colour of pixels covered only in the image.
pub const ONLY_IN_IMAGE: [u8; 3] = [255, 60, 60];
/// Colour of pixels covered only in the reference.
pub const ONLY_IN_REFERENCE: [u8; 3] = [60, 220, 255];

fn error_map(comparison: &Comparison, width: u32, height: u32) -> Canvas {
    let mut canvas = Canvas::new(width, height, [0, 0, 0]);
    for (i, pixel) in canvas.pixels.iter_mut().enumerate() {
        *pixel = match comparison.coverage_map[i] {
            1 => ONLY_IN_IMAGE,
            2 => ONLY_IN_REFERENCE,
            _ => [comparison.error[i].saturating_mul(16); 3],
        };
    }
    canvas
}

fn row(image: &Canvas, title: &str, reference: &Canvas, comparison: &Comparison, flip: &Flip) -> Canvas {
    let pct = |v: f64| format!("{:.2} %", 100.0 * v);
    labelled_row(&[
        Panel {
            canvas: image.clone(),
            title: "IMAGE".into(),
            caption: format!("{} x {}", image.width, image.height),
        },
        Panel {
            canvas: reference.clone(),
            title: "REFERENCE".into(),
            caption: title.to_string(),
        },
        Panel {
            canvas: error_map(comparison, image.width, image.height),
            title: "ERROR X16".into(),
            caption: format!(
                "WITHIN 2/255 {}  COVERAGE {}",
                pct(comparison.within_2),
                comparison.coverage.mismatch()
            ),
        },
        Panel {
            canvas: flip.map(),
            title: "FLIP".into(),
            caption: format!("MEAN {:.4}", flip.mean),
        },
    ])
}

/// The figure, or `None` when the verification kept no pictures.
pub fn figure(v: &Verification) -> Option<Canvas> {
    let image = v.pictures.image.as_ref()?;
    let (reference, comparison, flip) = v.pictures.reference.as_ref()?;
    let caption = |s: &str| s.to_uppercase().chars().take(48).collect::<String>();
    let mut rows = vec![row(image, &caption(&v.conventions), reference, comparison, flip)];
    if let (Some((name, canvas, comparison, flip)), false) = (&v.pictures.best, v.verdict == Verdict::Match) {
        rows.push(row(image, &caption(name), canvas, comparison, flip));
    }
    let width = rows.iter().map(|r| r.width).max().unwrap_or(1);
    let height = rows.iter().map(|r| r.height).sum();
    let mut out = Canvas::new(width, height, [24, 24, 28]);
    let mut y = 0;
    for r in &rows {
        out.blit_scaled(r, 0, y, 1);
        y += r.height;
    }
    Some(out)
}
