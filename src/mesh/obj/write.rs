//! Writing a mesh as Wavefront OBJ.
//!
//! In: a mesh (and a path for [`write_obj`]).
//! Out: OBJ text: `v x y z` per vertex, `vn` per vertex when the mesh has normals, and one
//! `f` line per polygon (`f a//a b//b …` with normals), 1-based.
//!
//! Invariant: coordinates are written with Rust's shortest round-trip formatting, so reading
//! the file back gives bit-identical positions and normals.

use crate::error::Result;
use crate::mesh::Mesh;
use std::fmt::Write as _;
use std::path::Path;

/// The mesh as OBJ text.
pub fn to_obj_string(mesh: &Mesh) -> String {
    let mut text = String::from("# written by shadelab\n");
    for p in mesh.positions() {
        let _ = writeln!(text, "v {} {} {}", p.x, p.y, p.z);
    }
    for n in mesh.normals().unwrap_or(&[]) {
        let _ = writeln!(text, "vn {} {} {}", n.x, n.y, n.z);
    }
    let with_normals = mesh.normals().is_some();
    for polygon in mesh.polygons() {
        text.push('f');
        for &v in polygon {
            let _ = if with_normals {
                write!(text, " {}//{}", v + 1, v + 1)
            } else {
                write!(text, " {}", v + 1)
            };
        }
        text.push('\n');
    }
    text
}

/// Writes the mesh to `path` as OBJ (atomically, see [`crate::output`]).
pub fn write_obj(mesh: &Mesh, path: impl AsRef<Path>) -> Result<()> {
    crate::output::write_file(path.as_ref(), to_obj_string(mesh).as_bytes())
}
