//! The conventions a renderer can follow where the lecture leaves a choice open, or where
//! real APIs differ from it: one value, [`Conventions`], read from a scene's `[conventions]`
//! table, from `render`'s flags or from `--conventions LIST`, and applied where each one is
//! consulted (one place each: the lighting, the mesh normals, the render loop, the export).
//! The same list names the variants `verify` re-renders to explain an image, so "a
//! convention" and "a mistake" are one list.
//!
//! In: `key=value` settings and named sets (`lecture`, `gl`, `glsl`). Out: a validated
//! [`Conventions`]; `Scene::apply_conventions` writes the specular model, zero-specular rule,
//! normalization and vertex-normal weighting into the scene, `RenderOptions::with_conventions`
//! the interpolation, flat rule and normal, clamp, fill rule and pixel centre into the render
//! loop's options, and [`Conventions::export`] gives the encoding and row order. `docs/conventions.md` says which real API uses which.
//!
//! The words are those of the exercise conventions (`normalize`, `clamp`, `specular_gate`,
//! `face_normal` there; `flat_normal` here is flat shading's choice of normal), so the two
//! lists can meet.

use crate::error::Error;
use crate::framebuffer::{Encoding, Export, Rows};
use crate::illum::SpecularModel;
use crate::mesh::NormalWeighting;
use crate::raster::{FillRule, Interpolation, PixelCentre};
use crate::shading::{Clamp, FlatNormal, FlatRule};
use std::fmt;

/// Every convention, one field each; [`Conventions::default`] is the lecture's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Conventions {
    /// `specular`: Phong's `(V·R)^n` or Blinn's `(N·H)^n`.
    pub specular: SpecularModel,
    /// `specular_gate`: no specular where `N·L ≤ 0`.
    pub specular_gate: bool,
    /// `normalize`: interpolated normals renormalized before lighting.
    pub normalize: bool,
    /// `clamp`: at export, or each vertex colour before interpolation.
    pub clamp: Clamp,
    /// `flat_rule`: flat shading lit at the polygon's centre or its provoking vertex.
    pub flat_rule: FlatRule,
    /// `flat_normal`: flat shading's normal, the face's or the provoking vertex's.
    pub flat_normal: FlatNormal,
    /// `interpolation`: screen-linear (the lecture's) or perspective-correct.
    pub interpolation: Interpolation,
    /// `fill_rule`: who owns a pixel centre on an edge.
    pub fill_rule: FillRule,
    /// `pixel_centre`: where a pixel samples.
    pub pixel_centre: PixelCentre,
    /// `normals`: vertex-normal weighting for every object with averaged normals; `None`
    /// keeps each object's own (`scene`).
    pub normals: Option<NormalWeighting>,
    /// `encoding`: the 8-bit values linear or sRGB-encoded.
    pub encoding: Encoding,
    /// `rows`: the image written top row first or bottom row first.
    pub rows: Rows,
    /// `polygons`: quads and n-gons drawn whole (the lecture's) or as fans of triangles.
    pub polygons: Polygons,
}

/// How polygons with more than three vertices are drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Polygons {
    /// Whole: the lecture's scanline interpolation over the polygon.
    #[default]
    Whole,
    /// Split into the fan `(v0, vi, vi+1)` before vertex normals are computed, as OpenGL
    /// (`GL_POLYGON`, `GL_QUADS`), every GPU API and the peers' loader draw them.
    Triangles,
}

/// One convention: its key, its values (the default first), what it means, who uses what.
#[derive(Clone, Copy, Debug)]
pub struct Key {
    pub key: &'static str,
    pub values: &'static [&'static str],
    pub meaning: &'static str,
    /// Which real APIs or renderers use the non-default values.
    pub used_by: &'static str,
}

/// Every key, in the order they are printed.
pub const KEYS: &[Key] = &[
    Key {
        key: "specular",
        values: &["phong", "blinn"],
        meaning: "the specular term: Phong's (V·R)^n or Blinn's (N·H)^n with H = normalize(L + V)",
        used_by: "blinn: OpenGL's and Direct3D 9's fixed-function lighting, three.js, most game engines",
    },
    Key {
        key: "specular_gate",
        values: &["true", "false"],
        meaning: "no specular term where N·L ≤ 0 (the zero-specular rule)",
        used_by: "true: OpenGL (the f_i factor), Direct3D; false: many simple shaders",
    },
    Key {
        key: "normalize",
        values: &["true", "false"],
        meaning: "interpolated normals renormalized before lighting (Phong shading)",
        used_by: "true: every correct per-fragment shader (GLSL normalize(vN)); false: a common mistake",
    },
    Key {
        key: "clamp",
        values: &["export", "vertex"],
        meaning: "where colours are clamped to [0, 1]: when the image is written, or each vertex colour before interpolation",
        used_by: "vertex: OpenGL's fixed-function Gouraud (glShadeModel(GL_SMOOTH) with GL_LIGHTING), Direct3D 9",
    },
    Key {
        key: "flat_rule",
        values: &["centre", "provoking"],
        meaning: "where flat shading lights a polygon: at its centre, or at its provoking (last) vertex",
        used_by: "provoking: OpenGL's GL_FLAT (last vertex), Direct3D (first), Vulkan (first)",
    },
    Key {
        key: "flat_normal",
        values: &["face", "provoking"],
        meaning: "the normal flat shading lights with: the face normal, or the provoking vertex's own",
        used_by: "provoking: plain GL_FLAT on a mesh with smooth vertex normals",
    },
    Key {
        key: "interpolation",
        values: &["linear", "perspective"],
        meaning: "attributes interpolated linearly on screen (the lecture's), or perspective-correct",
        used_by: "perspective: OpenGL, Direct3D, Vulkan (every varying unless noperspective)",
    },
    Key {
        key: "fill_rule",
        values: &["top-left", "gl"],
        meaning: "who owns a pixel centre exactly on an edge: the top-left rule in the image, or GL's (top-left in GL's window coordinates, origin lower left: bottom edges in the image)",
        used_by: "top-left: Direct3D, Vulkan; gl: OpenGL as Mesa (llvmpipe, softpipe) rasterizes it",
    },
    Key {
        key: "pixel_centre",
        values: &["half", "integer"],
        meaning: "where a pixel samples: its centre (x + 0.5, y + 0.5), or its corner (x, y)",
        used_by: "integer: Direct3D 9 (and the half-pixel offset mistake)",
    },
    Key {
        key: "polygons",
        values: &["whole", "triangles"],
        meaning: "quads and n-gons drawn whole (interpolated over the polygon), or split into fans of triangles first",
        used_by: "triangles: OpenGL, Direct3D, Vulkan, every GPU (and mesh loaders that triangulate)",
    },
    Key {
        key: "normals",
        values: &["scene", "uniform", "area", "angle"],
        meaning: "how averaged vertex normals weight the faces around a vertex (scene: each object's own)",
        used_by: "area: the peers' GL meshes, Blender's and many loaders' default; angle: Maya, CGAL",
    },
    Key {
        key: "encoding",
        values: &["linear", "srgb"],
        meaning: "the 8-bit values of the shaded pixels: the linear colour, or sRGB-encoded (the background as given)",
        used_by: "srgb: a gamma 'correction' added in a shader",
    },
    Key {
        key: "rows",
        values: &["top-down", "bottom-up"],
        meaning: "the order the image's rows are written in",
        used_by: "bottom-up: glReadPixels written to a file without flipping (the image upside down)",
    },
];

/// Named sets of conventions, `--conventions NAME`.
pub const NAMED: &[(&str, &str, &str)] = &[
    ("lecture", "", "the lecture's (every default)"),
    (
        "gl",
        "specular=blinn,clamp=vertex,flat_rule=provoking,interpolation=perspective,fill_rule=gl,polygons=triangles",
        "OpenGL's fixed-function pipeline (GL_LIGHTING, GL_FLAT / GL_SMOOTH) as Mesa llvmpipe draws it",
    ),
    (
        "glsl",
        "interpolation=perspective,fill_rule=gl,polygons=triangles",
        "an OpenGL per-fragment GLSL shader with reflect(): Phong specular, GL's rasterization",
    ),
];

impl Conventions {
    /// The lecture's conventions (the default).
    pub fn lecture() -> Self {
        Conventions {
            specular: SpecularModel::Phong,
            specular_gate: true,
            normalize: true,
            clamp: Clamp::Export,
            flat_rule: FlatRule::Centre,
            flat_normal: FlatNormal::Face,
            interpolation: Interpolation::ScreenLinear,
            fill_rule: FillRule::TopLeft,
            pixel_centre: PixelCentre::Half,
            normals: None,
            encoding: Encoding::Linear,
            rows: Rows::TopDown,
            polygons: Polygons::Whole,
        }
    }

    /// A named set (`lecture`, `gl`, `glsl`).
    pub fn named(name: &str) -> Option<Self> {
        let (_, settings, _) = NAMED.iter().find(|(n, _, _)| *n == name)?;
        let mut c = Conventions::lecture();
        c.apply_list(settings, "").expect("the named sets are valid");
        Some(c)
    }

    /// Reads `LIST`: comma-separated named sets and `key=value` settings, applied in order
    /// on top of the lecture's (e.g. `gl,specular=phong`). `field` names the flag or key in
    /// errors.
    pub fn parse(list: &str, field: &str) -> crate::Result<Self> {
        let mut c = Conventions::lecture();
        c.apply_list(list, field)?;
        Ok(c)
    }

    /// Applies `LIST` (as [`Conventions::parse`]) on top of these conventions.
    pub fn apply_list(&mut self, list: &str, field: &str) -> crate::Result<()> {
        for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            match item.split_once('=') {
                Some((key, value)) => self.set(key.trim(), value.trim())?,
                None => {
                    *self = Conventions::named(item).ok_or_else(|| {
                        let names: Vec<&str> = NAMED.iter().map(|n| n.0).collect();
                        Error::input(
                            field,
                            format!(
                                "`{item}` is neither a named set ({}) nor key=value",
                                names.join(", ")
                            ),
                        )
                    })?
                }
            }
        }
        Ok(())
    }

    /// Sets one convention by its key and value name.
    pub fn set(&mut self, key: &str, value: &str) -> crate::Result<()> {
        let known = KEYS.iter().find(|k| k.key == key).ok_or_else(|| {
            let keys: Vec<&str> = KEYS.iter().map(|k| k.key).collect();
            Error::input(
                "conventions",
                format!("no convention `{key}` (known: {})", keys.join(", ")),
            )
        })?;
        if !known.values.contains(&value) {
            return Err(Error::input(
                key,
                format!("`{value}`: expected {}", known.values.join(" or ")),
            ));
        }
        let on = value == "true";
        match key {
            "specular" => {
                self.specular = match value {
                    "blinn" => SpecularModel::Blinn,
                    _ => SpecularModel::Phong,
                }
            }
            "specular_gate" => self.specular_gate = on,
            "normalize" => self.normalize = on,
            "clamp" => {
                self.clamp = if value == "vertex" {
                    Clamp::Vertex
                } else {
                    Clamp::Export
                }
            }
            "flat_rule" => {
                self.flat_rule = match value {
                    "provoking" => FlatRule::ProvokingVertex,
                    _ => FlatRule::Centre,
                }
            }
            "flat_normal" => {
                self.flat_normal = match value {
                    "provoking" => FlatNormal::Provoking,
                    _ => FlatNormal::Face,
                }
            }
            "interpolation" => {
                self.interpolation = match value {
                    "perspective" => Interpolation::PerspectiveCorrect,
                    _ => Interpolation::ScreenLinear,
                }
            }
            "fill_rule" => {
                self.fill_rule = if value == "gl" {
                    FillRule::Gl
                } else {
                    FillRule::TopLeft
                }
            }
            "pixel_centre" => {
                self.pixel_centre = match value {
                    "integer" => PixelCentre::Integer,
                    _ => PixelCentre::Half,
                }
            }
            "normals" => {
                self.normals = match value {
                    "uniform" => Some(NormalWeighting::Uniform),
                    "area" => Some(NormalWeighting::Area),
                    "angle" => Some(NormalWeighting::Angle),
                    _ => None,
                }
            }
            "encoding" => {
                self.encoding = if value == "srgb" {
                    Encoding::Srgb
                } else {
                    Encoding::Linear
                }
            }
            "polygons" => {
                self.polygons = match value {
                    "triangles" => Polygons::Triangles,
                    _ => Polygons::Whole,
                }
            }
            _ => {
                self.rows = if value == "bottom-up" {
                    Rows::BottomUp
                } else {
                    Rows::TopDown
                }
            }
        }
        Ok(())
    }

    /// The value name of one convention.
    pub fn get(&self, key: &str) -> &'static str {
        let yes_no = |b: bool| if b { "true" } else { "false" };
        match key {
            "specular" => match self.specular {
                SpecularModel::Phong => "phong",
                SpecularModel::Blinn => "blinn",
            },
            "specular_gate" => yes_no(self.specular_gate),
            "normalize" => yes_no(self.normalize),
            "clamp" => match self.clamp {
                Clamp::Export => "export",
                Clamp::Vertex => "vertex",
            },
            "flat_rule" => match self.flat_rule {
                FlatRule::Centre => "centre",
                FlatRule::ProvokingVertex => "provoking",
            },
            "flat_normal" => match self.flat_normal {
                FlatNormal::Face => "face",
                FlatNormal::Provoking => "provoking",
            },
            "interpolation" => match self.interpolation {
                Interpolation::ScreenLinear => "linear",
                Interpolation::PerspectiveCorrect => "perspective",
            },
            "fill_rule" => match self.fill_rule {
                FillRule::TopLeft => "top-left",
                FillRule::Gl => "gl",
            },
            "pixel_centre" => match self.pixel_centre {
                PixelCentre::Half => "half",
                PixelCentre::Integer => "integer",
            },
            "normals" => match self.normals {
                None => "scene",
                Some(NormalWeighting::Uniform) => "uniform",
                Some(NormalWeighting::Area) => "area",
                Some(NormalWeighting::Angle) => "angle",
            },
            "encoding" => match self.encoding {
                Encoding::Linear => "linear",
                Encoding::Srgb => "srgb",
            },
            "polygons" => match self.polygons {
                Polygons::Whole => "whole",
                Polygons::Triangles => "triangles",
            },
            _ => match self.rows {
                Rows::TopDown => "top-down",
                Rows::BottomUp => "bottom-up",
            },
        }
    }

    /// The settings where these conventions differ from `base`, as `key=value`, in key order.
    pub fn differences(&self, base: &Conventions) -> Vec<String> {
        KEYS.iter()
            .filter(|k| self.get(k.key) != base.get(k.key))
            .map(|k| format!("{}={}", k.key, self.get(k.key)))
            .collect()
    }

    /// The named set these conventions are, if any.
    pub fn name(&self) -> Option<&'static str> {
        NAMED
            .iter()
            .find(|(name, _, _)| Conventions::named(name).as_ref() == Some(self))
            .map(|n| n.0)
    }

    /// How the framebuffer becomes the 8-bit image.
    pub fn export(&self) -> Export {
        Export {
            encoding: self.encoding,
            rows: self.rows,
        }
    }
}

impl Default for Conventions {
    fn default() -> Self {
        Conventions::lecture()
    }
}

impl fmt::Display for Conventions {
    /// `lecture`, a named set, or the differences from the lecture's (`specular=blinn, …`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.name() {
            Some(name) => write!(f, "{name}"),
            None => write!(f, "{}", self.differences(&Conventions::lecture()).join(", ")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_value_of_every_key_reads_back_as_written() {
        for key in KEYS {
            for value in key.values {
                let mut c = Conventions::lecture();
                c.set(key.key, value).unwrap();
                assert_eq!(c.get(key.key), *value, "{}", key.key);
                let others: Vec<_> = c.differences(&Conventions::lecture());
                let expected = usize::from(*value != key.values[0]);
                assert_eq!(others.len(), expected, "{}={value}: {others:?}", key.key);
            }
        }
    }

    #[test]
    fn the_first_value_of_every_key_is_the_lecture_default() {
        let lecture = Conventions::lecture();
        for key in KEYS {
            assert_eq!(lecture.get(key.key), key.values[0], "{}", key.key);
        }
        assert_eq!(Conventions::default(), lecture);
    }

    #[test]
    fn lists_apply_named_sets_then_settings_in_order() {
        let c = Conventions::parse("gl,specular=phong", "--conventions").unwrap();
        assert_eq!(c.get("specular"), "phong");
        assert_eq!(c.get("clamp"), "vertex");
        assert_eq!(
            c.to_string(),
            "clamp=vertex, flat_rule=provoking, interpolation=perspective, fill_rule=gl, polygons=triangles"
        );
        assert_eq!(Conventions::named("gl").unwrap().to_string(), "gl");
        assert_eq!(Conventions::lecture().to_string(), "lecture");
    }

    #[test]
    fn unknown_keys_values_and_names_are_errors_naming_them() {
        let e = Conventions::parse("clamp=always", "--conventions")
            .unwrap_err()
            .to_string();
        assert!(e.contains("always") && e.contains("export or vertex"), "{e}");
        let e = Conventions::parse("gamma=2.2", "--conventions")
            .unwrap_err()
            .to_string();
        assert!(e.contains("gamma"), "{e}");
        let e = Conventions::parse("opengl", "--conventions")
            .unwrap_err()
            .to_string();
        assert!(e.contains("opengl") && e.contains("gl, glsl"), "{e}");
    }
}
