//! Wavefront OBJ in and out.
//!
//! In: an OBJ file (or its text and a name to report it under).
//! Out: a [`LoadedObj`]: the [`Mesh`] and a [`LoadReport`] (warnings, counts); [`write_obj`]
//! and [`to_obj_string`] for the way back.
//!
//! Reading goes through tobj with `triangulate: false`, so quads and n-gons stay whole, and
//! `single_index: false`, so texture-coordinate seams do not split vertices (shading ignores
//! texture coordinates). A vertex is a (position, normal) pair: the file's normals are kept
//! when *every* face corner names one (otherwise they are ignored, with a warning). A light
//! pre-scan first reports bad input at `file.obj:LINE`: non-finite coordinates, zero normals,
//! faces with fewer than 3 corners, unreadable or out-of-range indices.
//!
//! Polygons that cannot be interpolated whole are triangulated, with a warning naming their
//! line: a concave polygon (convexity tolerance [`CONVEXITY_TOLERANCE`]) or a strongly
//! non-planar one (a corner farther from the best-fit plane than
//! [`ObjOptions::triangulate_non_planar_beyond`] × the polygon's extent) is ear-clipped on its
//! best-fit plane, each step taking the best-shaped ear (see [`triangulate`]), which for a
//! non-planar quad picks the diagonal giving the better triangles rather than a fan's
//! arbitrary one. Mildly non-planar polygons (beyond [`PLANARITY_TOLERANCE`] but within that
//! limit) are kept whole and counted, with one summary warning: modelled quad meshes are rarely
//! exactly planar (Blender's Suzanne: median deviation 1.4 % of the quad's size, worst 17 %),
//! and their Newell normal and vertex normals are still well defined. Zero-area polygons are
//! kept as they are (they cover no pixel) and counted.
//!
//! Invariant: the library never prints; each warning is a line in [`LoadReport::warnings`].
//! Vertices come in order of first use within each OBJ object/group (tobj's order);
//! unreferenced positions are dropped.

mod scan;
mod write;

pub use write::{to_obj_string, write_obj};

use super::Mesh;
use super::polygon::{face_normal, is_convex, is_planar, planarity_deviation};
use super::triangulate::triangulate;
use crate::error::{Error, Result};
use glam::DVec3;
use std::collections::HashMap;
use std::path::Path;

/// Sine of the largest inward turn a polygon may have and still count as convex.
pub const CONVEXITY_TOLERANCE: f64 = 1e-6;
/// Largest distance of a corner from the best-fit plane, as a fraction of the polygon's
/// extent, for the polygon to count as planar (in [`LoadReport::non_planar_polygons`]).
pub const PLANARITY_TOLERANCE: f64 = 1e-3;

/// Choices when reading OBJ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjOptions {
    /// Triangulate a polygon when a corner lies farther than this fraction of its extent from
    /// its best-fit plane (default 0.25; 0 triangulates every polygon that is not exactly
    /// planar, `f64::INFINITY` keeps all convex ones whole).
    pub triangulate_non_planar_beyond: f64,
}

impl Default for ObjOptions {
    fn default() -> Self {
        ObjOptions {
            triangulate_non_planar_beyond: 0.25,
        }
    }
}
/// At most this many polygons are named one by one in the warnings.
pub const MAX_LISTED_WARNINGS: usize = 20;

/// A mesh read from OBJ, with what happened on the way.
#[derive(Clone, Debug)]
pub struct LoadedObj {
    pub mesh: Mesh,
    pub report: LoadReport,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct LoadReport {
    /// One line each, already naming the file (and line when known).
    pub warnings: Vec<String>,
    /// Whether the mesh carries the file's normals.
    pub file_normals: bool,
    /// Faces in the file (after dropping points and lines).
    pub polygons_in_file: usize,
    /// Concave or non-planar faces replaced by triangles.
    pub triangulated_polygons: usize,
    /// Zero-area faces (kept; they have no face normal).
    pub degenerate_polygons: usize,
    /// Faces kept whole although not planar within [`PLANARITY_TOLERANCE`].
    pub non_planar_polygons: usize,
    /// Largest distance of a corner from its face's best-fit plane, over the faces kept
    /// whole, as a fraction of the face's extent.
    pub worst_planarity_deviation: f64,
}

/// Reads the OBJ file at `path` with the default [`ObjOptions`].
pub fn load_obj(path: impl AsRef<Path>) -> Result<LoadedObj> {
    load_obj_with(path, ObjOptions::default())
}

/// Reads the OBJ file at `path`.
pub fn load_obj_with(path: impl AsRef<Path>, options: ObjOptions) -> Result<LoadedObj> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| Error::Io {
        path: name.clone(),
        message: format!("cannot read the OBJ file: {e}"),
    })?;
    let text = String::from_utf8(bytes).map_err(|_| Error::Io {
        path: name.clone(),
        message: "the OBJ file is not UTF-8 text".to_string(),
    })?;
    parse_obj_with(&text, &name, options)
}

/// Reads OBJ `text`, reporting problems under `name` (a file name), with default options.
pub fn parse_obj(text: &str, name: &str) -> Result<LoadedObj> {
    parse_obj_with(text, name, ObjOptions::default())
}

/// Reads OBJ `text`, reporting problems under `name` (a file name).
pub fn parse_obj_with(text: &str, name: &str, options: ObjOptions) -> Result<LoadedObj> {
    if options.triangulate_non_planar_beyond.is_nan() || options.triangulate_non_planar_beyond < 0.0 {
        let value = options.triangulate_non_planar_beyond;
        return Err(Error::number(
            "triangulate_non_planar_beyond",
            value,
            "a fraction ≥ 0",
        ));
    }
    // a BOM would glue itself to the first line, a lone CR would hide every line break
    let text = crate::text::normalized(text);
    let scan = scan::scan(&text, name)?;
    let models = read_with_tobj(&text, name)?;
    let mut report = LoadReport::default();
    // tobj names a normal for every corner exactly when the scan found one on every corner
    let complete = |m: &tobj::Model| m.mesh.normal_indices.len() == m.mesh.indices.len();
    let use_normals = scan.every_corner_has_normal && models.iter().all(complete);
    let raw = RawMesh::from_models(&models, use_normals);
    report.file_normals = raw.normals.is_some();
    if !use_normals && models.iter().any(|m| !m.mesh.normals.is_empty()) {
        report.warnings.push(format!(
            "{name}: some faces name no normal: the file's normals are ignored"
        ));
    }
    let lines = (scan.face_lines.len() == raw.polygons.len()).then_some(&scan.face_lines[..]);
    let polygons = fix_polygons(&raw, name, lines, options, &mut report);
    let mesh = Mesh::new(raw.positions, &polygons, raw.normals).map_err(|e| e.within(name))?;
    Ok(LoadedObj { mesh, report })
}

fn read_with_tobj(text: &str, name: &str) -> Result<Vec<tobj::Model>> {
    let options = tobj::LoadOptions {
        triangulate: false,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    // materials do not matter here: a missing .mtl is not an error
    let no_materials = |_: &Path| Err(tobj::LoadError::OpenFileFailed);
    let (models, _materials) = tobj::load_obj_buf(&mut text.as_bytes(), &options, no_materials)
        .map_err(|e| Error::input(name, format!("cannot read the OBJ file: {e}")))?;
    Ok(models)
}

/// The file's vertices and faces before any fixing.
struct RawMesh {
    positions: Vec<DVec3>,
    normals: Option<Vec<DVec3>>,
    polygons: Vec<Vec<usize>>,
}

impl RawMesh {
    fn from_models(models: &[tobj::Model], use_normals: bool) -> Self {
        let mut raw = RawMesh {
            positions: Vec::new(),
            normals: use_normals.then(Vec::new),
            polygons: Vec::new(),
        };
        for model in models {
            raw.add_model(&model.mesh);
        }
        raw
    }

    fn add_model(&mut self, mesh: &tobj::Mesh) {
        let mut vertex_of: HashMap<(u32, u32), usize> = HashMap::new();
        let mut next = 0;
        for arity in face_arities(mesh) {
            let corners = next..next + arity;
            next += arity;
            let polygon = corners.map(|c| self.vertex(mesh, c, &mut vertex_of)).collect();
            self.polygons.push(polygon);
        }
    }

    /// The mesh vertex of corner `c`: one per (position, normal) pair of the model.
    fn vertex(&mut self, mesh: &tobj::Mesh, c: usize, vertex_of: &mut HashMap<(u32, u32), usize>) -> usize {
        let position = mesh.indices[c];
        let normal = if self.normals.is_some() {
            mesh.normal_indices[c]
        } else {
            0
        };
        *vertex_of.entry((position, normal)).or_insert_with(|| {
            self.positions.push(triple(&mesh.positions, position));
            if let Some(normals) = &mut self.normals {
                // the pre-scan rejected zero normals, so this normalizes
                normals.push(super::unit_length(triple(&mesh.normals, normal)));
            }
            self.positions.len() - 1
        })
    }
}

fn face_arities(mesh: &tobj::Mesh) -> Vec<usize> {
    if mesh.face_arities.is_empty() {
        // tobj leaves the arities empty when every face is a triangle
        vec![3; mesh.indices.len() / 3]
    } else {
        mesh.face_arities.iter().map(|&a| a as usize).collect()
    }
}

fn triple(values: &[f64], index: u32) -> DVec3 {
    let i = 3 * index as usize;
    DVec3::new(values[i], values[i + 1], values[i + 2])
}

/// Keeps convex planar polygons whole, triangulates concave or non-planar ones, counts
/// degenerate ones; warns about each change.
fn fix_polygons(
    raw: &RawMesh,
    name: &str,
    lines: Option<&[usize]>,
    options: ObjOptions,
    report: &mut LoadReport,
) -> Vec<Vec<usize>> {
    report.polygons_in_file = raw.polygons.len();
    let mut polygons = Vec::with_capacity(raw.polygons.len());
    for (f, polygon) in raw.polygons.iter().enumerate() {
        let points: Vec<DVec3> = polygon.iter().map(|&v| raw.positions[v]).collect();
        if face_normal(&points).is_none() {
            report.degenerate_polygons += 1;
            polygons.push(polygon.clone());
            continue;
        }
        let Some(problem) = shape_problem(&points, options) else {
            let deviation = planarity_deviation(&points);
            report.non_planar_polygons += usize::from(deviation > PLANARITY_TOLERANCE);
            report.worst_planarity_deviation = report.worst_planarity_deviation.max(deviation);
            polygons.push(polygon.clone());
            continue;
        };
        report.triangulated_polygons += 1;
        if report.triangulated_polygons <= MAX_LISTED_WARNINGS {
            let at = lines.map_or_else(
                || format!("{name}: face {}", f + 1),
                |l| format!("{name}:{}", l[f]),
            );
            // the method triangulate() takes for this size (see mesh::triangulate)
            let how = if polygon.len() > crate::mesh::triangulate::BEST_EAR_CORNERS {
                "by monotone decomposition (ear clipping where it is not simple)"
            } else {
                "by ear clipping"
            };
            report.warnings.push(format!(
                "{at}: {problem} {}-gon triangulated {how}",
                polygon.len()
            ));
        }
        polygons.extend(
            triangulate(&points)
                .iter()
                .map(|t| t.map(|k| polygon[k]).to_vec()),
        );
    }
    summarize(name, report);
    polygons
}

fn shape_problem(points: &[DVec3], options: ObjOptions) -> Option<&'static str> {
    if !is_planar(points, options.triangulate_non_planar_beyond) {
        Some("non-planar")
    } else if !is_convex(points, CONVEXITY_TOLERANCE) {
        Some("concave")
    } else {
        None
    }
}

fn summarize(name: &str, report: &mut LoadReport) {
    if report.triangulated_polygons > MAX_LISTED_WARNINGS {
        let more = report.triangulated_polygons - MAX_LISTED_WARNINGS;
        report.warnings.push(format!(
            "{name}: {more} more concave or non-planar faces triangulated"
        ));
    }
    if report.non_planar_polygons > 0 {
        report.warnings.push(format!(
            "{name}: {} faces are not planar (worst: a corner {:.3} of the face's size off its plane), kept whole",
            report.non_planar_polygons, report.worst_planarity_deviation
        ));
    }
    if report.degenerate_polygons > 0 {
        report.warnings.push(format!(
            "{name}: {} zero-area faces (no face normal; they cover no pixel)",
            report.degenerate_polygons
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quad_stays_whole_and_a_concave_pentagon_is_ear_clipped_with_a_warning() {
        let text = "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 1 0\nv 0 2 0\nv 0 -1 0\n\
                    f 1 2 3 4 5\nf 1 6 2 3\n";
        let loaded = parse_obj(text, "shapes.obj").unwrap();
        assert_eq!(loaded.report.triangulated_polygons, 1);
        assert_eq!(loaded.mesh.polygons_with_corners(3), 3);
        assert_eq!(loaded.mesh.polygons_with_corners(4), 1);
        assert!(
            loaded.report.warnings[0].starts_with("shapes.obj:7: concave 5-gon"),
            "{:?}",
            loaded.report
        );
    }

    #[test]
    fn file_normals_are_kept_when_every_corner_names_one() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nf 1//1 2//1 3//1\n";
        let loaded = parse_obj(text, "n.obj").unwrap();
        assert!(loaded.report.file_normals);
        assert_eq!(loaded.mesh.normals().unwrap(), &[DVec3::Z; 3]);
    }

    #[test]
    fn a_non_planar_quad_is_triangulated_with_a_warning() {
        let text = "v 0 0 0\nv 1 0 0\nv 1 1 0.5\nv 0 1 0\nf 1 2 3 4\n";
        let kept = parse_obj(text, "bent.obj").unwrap();
        assert_eq!(
            (kept.mesh.polygon_count(), kept.report.non_planar_polygons),
            (1, 1)
        );
        let options = ObjOptions {
            triangulate_non_planar_beyond: 0.01,
        };
        let loaded = parse_obj_with(text, "bent.obj", options).unwrap();
        assert_eq!(loaded.mesh.polygon_count(), 2);
        assert!(
            loaded.report.warnings[0].contains("bent.obj:5: non-planar"),
            "{:?}",
            loaded.report
        );
    }
}
