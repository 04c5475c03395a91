//! A light pre-scan of OBJ text, so that bad input is reported as `file.obj:LINE`.
//!
//! In: the text of an OBJ file and the name to report it under.
//! Out: the line number of every face, in file order, and whether every face corner names a
//! normal; or the first problem as an [`Error::Input`] located at `name:line`.
//!
//! Checked: `v` and `vn` lines carry at least three finite numbers (`v` within
//! ±[`MAX_COORDINATE`](crate::limits::MAX_COORDINATE), `vn` not all zero); `f`
//! lines have at least three corners, each with a readable `v[/vt][/vn]` index in range
//! (1-based, or negative relative to the elements read so far; 0 is never valid). Everything
//! else (materials, groups, texture coordinates' values, lines `l`, points `p`) is left to tobj.

use crate::error::{Error, Result, excerpt};
use crate::limits::check_coordinates;

/// What the scan learned about a well-formed file.
pub(super) struct Scan {
    /// 1-based line number of each face, in file order.
    pub face_lines: Vec<usize>,
    /// Whether every corner of every face names a normal (`v//vn` or `v/vt/vn`).
    pub every_corner_has_normal: bool,
}

/// How many of each element were read so far.
#[derive(Clone, Copy, Default)]
struct Counts {
    positions: usize,
    texcoords: usize,
    normals: usize,
}

pub(super) fn scan(text: &str, name: &str) -> Result<Scan> {
    let mut counts = Counts::default();
    let mut faces = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let at = || format!("{name}:{}", i + 1);
        let mut tokens = line.split_whitespace();
        match tokens.next() {
            Some("v") => {
                let p = read_three_finite(tokens, "vertex position").map_err(|m| Error::input(at(), m))?;
                check_coordinates(p, "vertex position").map_err(|e| e.within(&at()))?;
                counts.positions += 1;
            }
            Some("vn") => {
                let n = read_three_finite(tokens, "normal").map_err(|m| Error::input(at(), m))?;
                if n == [0.0; 3] {
                    return Err(Error::input(at(), "normal 0 0 0 has no direction"));
                }
                counts.normals += 1;
            }
            Some("vt") => counts.texcoords += 1,
            Some("f") => faces.push((i + 1, line, counts)),
            _ => {}
        }
    }
    let mut every_corner_has_normal = true;
    for &(line_number, line, seen) in &faces {
        let at = format!("{name}:{line_number}");
        let has_normals = check_face(line, seen, counts).map_err(|m| Error::input(at, m))?;
        every_corner_has_normal &= has_normals;
    }
    Ok(Scan {
        face_lines: faces.iter().map(|f| f.0).collect(),
        every_corner_has_normal,
    })
}

fn read_three_finite<'a>(mut tokens: impl Iterator<Item = &'a str>, what: &str) -> Result<[f64; 3], String> {
    let mut values = [0.0_f64; 3];
    for value in &mut values {
        let token = tokens
            .next()
            .ok_or_else(|| format!("{what} needs three numbers"))?;
        *value = token
            .parse()
            .map_err(|_| format!("{what}: cannot read `{}` as a number", excerpt(token)))?;
        if !value.is_finite() {
            return Err(format!(
                "{what} has a non-finite coordinate `{}`, expected a finite number",
                excerpt(token)
            ));
        }
    }
    Ok(values)
}

/// Checks one `f` line; returns whether every corner names a normal.
fn check_face(line: &str, seen: Counts, total: Counts) -> Result<bool, String> {
    let corners: Vec<&str> = line.split_whitespace().skip(1).collect();
    if corners.len() < 3 {
        return Err(format!(
            "face with {} corners, a polygon needs at least 3",
            corners.len()
        ));
    }
    let mut all_normals = true;
    for corner in corners {
        let mut parts = corner.split('/');
        let position = parts.next().unwrap_or("");
        check_index(position, seen.positions, total.positions, "vertex")?;
        let texcoord = parts.next().unwrap_or("");
        if !texcoord.is_empty() {
            check_index(texcoord, seen.texcoords, total.texcoords, "texture coordinate")?;
        }
        match parts.next() {
            Some(normal) if !normal.is_empty() => check_index(normal, seen.normals, total.normals, "normal")?,
            _ => all_normals = false,
        }
    }
    Ok(all_normals)
}

/// An OBJ index is 1-based (up to `total`), or negative and relative to the `seen` so far.
fn check_index(token: &str, seen: usize, total: usize, what: &str) -> Result<(), String> {
    let index: i64 = token
        .parse()
        .map_err(|_| format!("cannot read {what} index `{}`", excerpt(token)))?;
    let valid = match index {
        0 => false,
        i if i > 0 => i as u64 <= total as u64,
        i => i.unsigned_abs() <= seen as u64,
    };
    match (valid, index < 0) {
        (true, _) => Ok(()),
        (false, true) => Err(format!(
            "relative {what} index {index} is out of range: {seen} read so far"
        )),
        (false, false) => Err(format!(
            "{what} index {index} is out of range: expected 1 to {total}"
        )),
    }
}
