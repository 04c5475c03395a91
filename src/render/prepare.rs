//! A scene made ready to draw: meshes built, welded, given vertex normals and moved into
//! world space; the camera resolved (or framed on the scene's bounding box, as the peers do).
//!
//! In: a validated [`Scene`]. Out: a [`Prepared`] scene, reused by every render of it (the
//! three models of `--compare`, the trade-off sweep), plus the warnings of loading.

use crate::conventions::{Conventions, Polygons};
use crate::error::Error;
use crate::illum::{Lighting, Material};
use crate::limits::coordinate_problem;
use crate::math::Rgb;
use crate::mesh::{BoundingBox, LoadedObj, Mesh, Primitive, Surface, VertexNormalOptions, load_obj};
use crate::projection::{Camera, Projection, Viewport};
use crate::scene::{CameraSpec, Object, ProjectionKind, Scene, Shape, VertexNormals, ViewerKind};
use glam::{DMat4, DVec3};
use std::path::{Component, Path, PathBuf};
use std::sync::Arc;

/// Vertices closer than this fraction of the mesh's radius are welded.
pub const WELD_TOLERANCE: f64 = 1e-7;

/// Ridge height of the scene's `corrugated` primitive (pitch 1: slopes at 45°).
pub const CORRUGATED_HEIGHT: f64 = 0.5;

/// One object, ready to draw.
#[derive(Clone, Debug)]
pub struct PreparedObject {
    /// World-space mesh, with a vertex normal for every vertex.
    pub mesh: Mesh,
    /// World-space face normal per polygon (`None` for a zero-area polygon).
    pub face_normals: Vec<Option<DVec3>>,
    /// World-space centre per polygon (the vertex average, flat shading's point), once per
    /// scene: a frame reads them in order instead of gathering each polygon's corners.
    pub centres: Vec<DVec3>,
    pub material: Material<f64>,
    /// The exact surface in object space and the object's transform (primitives only).
    pub surface: Option<(Surface, DMat4)>,
    /// The object-space bounding box of the tessellated primitive (limits a plane's extent).
    pub object_bounds: Option<BoundingBox>,
}

#[derive(Clone, Debug)]
pub struct Prepared {
    pub name: String,
    pub width: u32,
    pub height: u32,
    pub background: Rgb<f64>,
    pub camera: Camera,
    pub viewer: ViewerKind,
    pub lighting: Lighting<f64>,
    pub objects: Vec<PreparedObject>,
    pub warnings: Vec<String>,
    /// The scene's conventions (those of the lighting and the meshes are applied; the render
    /// loop's and the export's are for the caller's options).
    pub conventions: Conventions,
}

impl Prepared {
    pub fn polygon_count(&self) -> usize {
        self.objects.iter().map(|o| o.mesh.polygon_count()).sum()
    }

    pub fn vertex_count(&self) -> usize {
        self.objects.iter().map(|o| o.mesh.vertex_count()).sum()
    }

    /// Whether every object is a primitive with an exact surface (the analytic reference exists).
    pub fn has_exact_surfaces(&self) -> bool {
        self.objects
            .iter()
            .all(|o| matches!(o.surface, Some((s, _)) if !matches!(s, Surface::Faceted)))
    }
}

/// Builds a primitive's tessellation.
pub fn primitive(shape: &Shape) -> crate::Result<Option<Primitive>> {
    let p = match *shape {
        Shape::UvSphere { stacks, slices } => Primitive::uv_sphere(1.0, slices as usize, stacks as usize)?,
        Shape::Icosphere { level } => Primitive::icosphere(1.0, level)?,
        Shape::Plane { divisions, size } => Primitive::floor_plane(size, divisions as usize)?,
        Shape::Cylinder { slices, stacks, caps } => {
            Primitive::cylinder(1.0, 2.0, slices as usize, stacks as usize, caps)?
        }
        Shape::Corrugated { ridges, depth } => {
            Primitive::corrugated(ridges as usize, 1.0, CORRUGATED_HEIGHT, depth)?
        }
        Shape::Obj(_) => return Ok(None),
    };
    Ok(Some(p))
}

/// OBJ files held in memory (the server's bundled and uploaded meshes), by path: an object
/// whose `mesh` path names one of them (compared with `.` and `..` resolved) is read from here,
/// not from disk.
#[derive(Clone, Debug, Default)]
pub struct MeshFiles {
    files: Vec<(PathBuf, Arc<LoadedObj>)>,
}

/// `a/./b/../c` → `a/c`, without touching the file system.
fn lexical(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.components().next_back(), Some(Component::Normal(_))) => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

impl MeshFiles {
    pub fn insert(&mut self, path: impl AsRef<Path>, mesh: Arc<LoadedObj>) {
        let path = lexical(path.as_ref());
        self.files.retain(|(p, _)| *p != path);
        self.files.push((path, mesh));
    }

    pub fn get(&self, path: &Path) -> Option<&Arc<LoadedObj>> {
        let path = lexical(path);
        self.files.iter().find(|(p, _)| *p == path).map(|(_, m)| m)
    }
}

fn object(
    o: &Object,
    files: &MeshFiles,
    fan: bool,
    warnings: &mut Vec<String>,
) -> crate::Result<PreparedObject> {
    let (mesh, surface, exact, bounds) = match &o.shape {
        Shape::Obj(path) => {
            let loaded = match files.get(path) {
                Some(held) => LoadedObj::clone(held),
                None => load_obj(path)?,
            };
            warnings.extend(loaded.report.warnings);
            (loaded.mesh, None, None, None)
        }
        shape => {
            let p = primitive(shape)?.expect("a primitive shape");
            let exact = p.mesh_with_exact_normals();
            let bounds = p.mesh.bounding_box();
            (p.mesh, Some((p.surface, o.transform)), exact, bounds)
        }
    };
    // The `polygons = "triangles"` convention: fans before normals, as GL's loaders do.
    let (mesh, exact) = match fan {
        true => (mesh.fan_triangulated(), exact.map(|m| m.fan_triangulated())),
        false => (mesh, exact),
    };
    let mut mesh = match (o.normals.source, exact) {
        (VertexNormals::Exact, Some(exact)) => exact,
        (VertexNormals::Exact, None) => {
            return Err(Error::input(
                "normals = \"exact\"",
                "this primitive has no exact surface normals",
            ));
        }
        (VertexNormals::Averaged(weighting), _) => {
            let keep = o.normals.keep_file_normals && mesh.normals().is_some();
            let mut m = if keep { mesh } else { mesh.without_normals() };
            // Welding applies to computed normals; the file's own normals are kept as they are.
            if o.normals.weld && !keep {
                let radius = m.bounding_box().map_or(1.0, |b| b.radius());
                let (welded, _) = m.welded(WELD_TOLERANCE * radius)?;
                m = welded;
            }
            if m.normals().is_none() || o.normals.crease_angle.is_some() {
                let options = VertexNormalOptions {
                    weighting,
                    crease_angle_degrees: o.normals.crease_angle,
                };
                m = m.with_vertex_normals(options)?;
            }
            m
        }
    };
    mesh = mesh.transformed(o.transform)?;
    if let Some(problem) = mesh
        .positions()
        .iter()
        .find_map(|p| coordinate_problem(p.to_array()))
    {
        return Err(Error::input(
            "world space (after scale, rotate and translate)",
            format!("a vertex {problem}"),
        ));
    }
    let face_normals = mesh.face_normals();
    let centres = mesh.polygon_centres();
    Ok(PreparedObject {
        mesh,
        face_normals,
        centres,
        material: o.material,
        surface,
        object_bounds: bounds,
    })
}

fn camera(spec: &CameraSpec, bounds: &BoundingBox, width: u32, height: u32) -> crate::Result<Camera> {
    let framed = Camera::framing(bounds, width, height)?;
    let (eye, target, up) = spec
        .look_at
        .unwrap_or((framed.eye(), framed.target(), framed.up()));
    let (near, far) = spec.near_far.unwrap_or_else(|| {
        // Around the scene's bounding sphere as seen from this eye.
        let d = (bounds.centre() - eye).length();
        let r = bounds.radius();
        ((d - 1.5 * r).max(0.01 * d).max(1e-6), d + 1.5 * r)
    });
    let projection = match spec.projection {
        ProjectionKind::Perspective { fov_y_degrees } => Projection::Perspective {
            fov_y_degrees,
            near,
            far,
        },
        ProjectionKind::Orthographic { height } => Projection::Orthographic { height, near, far },
    };
    Camera::new(eye, target, up, projection)
}

/// Builds every object and resolves the camera.
pub fn prepare(scene: &Scene) -> crate::Result<Prepared> {
    prepare_with(scene, &MeshFiles::default())
}

/// [`prepare`], reading the OBJ files that `files` holds from memory.
pub fn prepare_with(scene: &Scene, files: &MeshFiles) -> crate::Result<Prepared> {
    Viewport::new(scene.width, scene.height)?;
    let mut warnings = Vec::new();
    let fan = scene.conventions.polygons == Polygons::Triangles;
    let objects = scene
        .objects
        .iter()
        .enumerate()
        .map(|(i, o)| {
            object(o, files, fan, &mut warnings)
                .map_err(|e| e.within(&format!("{}: objects[{i}]", scene.name)))
        })
        .collect::<crate::Result<Vec<_>>>()?;
    let points: Vec<DVec3> = objects
        .iter()
        .flat_map(|o| o.mesh.positions().iter().copied())
        .collect();
    let bounds = BoundingBox::of_points(&points)
        .ok_or_else(|| Error::input(&scene.name, "the scene's objects have no vertices"))?;
    let camera =
        camera(&scene.camera, &bounds, scene.width, scene.height).map_err(|e| e.within(&scene.name))?;
    Ok(Prepared {
        name: scene.name.clone(),
        width: scene.width,
        height: scene.height,
        background: scene.background,
        camera,
        viewer: scene.viewer,
        lighting: scene.lighting.clone(),
        objects,
        warnings,
        conventions: scene.conventions,
    })
}
