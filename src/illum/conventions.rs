//! The conventions a lighting computation follows, as one value: the lecture's by default,
//! or those of a textbook, of OpenGL's fixed-function pipeline, of a course's autograder.
//!
//! In: nothing (data only): [`Conventions::LECTURE`], changed field by field by whoever reads
//! a file or flags (the exercise solver reads `[conventions]`).
//! Out: a [`Conventions`] value that an evaluator consults at one place per field, and that
//! names a mistake when a student's computation follows another value of a field.
//!
//! | field | lecture (default) | the other choice |
//! |---|---|---|
//! | `normalize` | N, L, V, H normalized before use | used as given (textbook worked examples) |
//! | `clamp` | colours unclamped | each colour clamped to [0, 1] per channel (OpenGL) |
//! | `light_direction` | a light's direction points to the light | it is the direction the light travels |
//! | `face_normal` | the geometric normal of the polygon | the normalized average of its vertex normals |
//! | `two_sided` | N as given | N flipped towards the viewer when N·V < 0 |
//! | `specular_gate` | specular 0 when N·L ≤ 0 | not gated (many simple renderers) |
//! | `diffuse_clamp` | `max(0, ·)` on N·L and V·R | none (only ever a student's mistake) |

use serde::Serialize;

/// Which vectors are normalized before use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub struct Normalize {
    pub n: bool,
    pub l: bool,
    pub v: bool,
    /// `H = normalize(L + V)` (else `L + V`).
    pub h: bool,
}

impl Normalize {
    pub const ALL: Normalize = Normalize {
        n: true,
        l: true,
        v: true,
        h: true,
    };
    pub const NONE: Normalize = Normalize {
        n: false,
        l: false,
        v: false,
        h: false,
    };

    pub fn all(self) -> bool {
        self == Normalize::ALL
    }

    /// The names of the normalized vectors, `["N", "L", "V", "H"]` when all are.
    pub fn names(self) -> Vec<&'static str> {
        [(self.n, "N"), (self.l, "L"), (self.v, "V"), (self.h, "H")]
            .into_iter()
            .filter_map(|(on, name)| on.then_some(name))
            .collect()
    }
}

/// What a light's `direction` means.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LightDirection {
    /// From the surface towards the light: `L = normalize(direction)` (the lecture).
    ToLight,
    /// The direction the light travels: `L = −normalize(direction)` (GL's spot direction,
    /// many ray tracers' directional lights).
    FromLight,
}

/// How a polygon's face normal is formed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FaceNormal {
    /// From the vertices' positions (the cross product; Newell's method for n-gons).
    Geometric,
    /// The normalized average of the vertex normals.
    VertexAverage,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub struct Conventions {
    pub normalize: Normalize,
    /// Every colour clamped to `[0, 1]` per channel (Gouraud: each vertex colour first).
    pub clamp: bool,
    pub light_direction: LightDirection,
    pub face_normal: FaceNormal,
    /// `N` flipped towards the viewer when `N·V < 0`.
    pub two_sided: bool,
    /// The specular term is 0 when `N·L ≤ 0`.
    pub specular_gate: bool,
    /// `max(0, N·L)` and `max(0, V·R)`; without it, no clamp and no zero-specular rule.
    pub diffuse_clamp: bool,
}

impl Conventions {
    /// The lecture's conventions (`docs/conventions.md`).
    pub const LECTURE: Conventions = Conventions {
        normalize: Normalize::ALL,
        clamp: false,
        light_direction: LightDirection::ToLight,
        face_normal: FaceNormal::Geometric,
        two_sided: false,
        specular_gate: true,
        diffuse_clamp: true,
    };

    /// The fields that differ from the lecture's, as `key = value` (as an exercise file
    /// writes them).
    pub fn written(&self) -> Vec<String> {
        let lecture = Conventions::LECTURE;
        let mut out = Vec::new();
        if self.normalize != lecture.normalize {
            out.push(match self.normalize {
                Normalize::NONE => "normalize = false".to_string(),
                n => format!("normalize = {:?}", n.names()),
            });
        }
        if self.clamp != lecture.clamp {
            out.push(format!("clamp = {}", self.clamp));
        }
        if self.light_direction != lecture.light_direction {
            out.push("light_direction = \"from_light\"".into());
        }
        if self.face_normal != lecture.face_normal {
            out.push("face_normal = \"vertex_average\"".into());
        }
        if self.two_sided != lecture.two_sided {
            out.push(format!("two_sided = {}", self.two_sided));
        }
        if self.specular_gate != lecture.specular_gate {
            out.push(format!("specular_gate = {}", self.specular_gate));
        }
        if self.diffuse_clamp != lecture.diffuse_clamp {
            out.push("no max(0, ·)".into());
        }
        out
    }
}

impl Default for Conventions {
    fn default() -> Self {
        Conventions::LECTURE
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lecture_writes_nothing_and_each_change_is_named() {
        assert!(Conventions::LECTURE.written().is_empty());
        let gl = Conventions {
            clamp: true,
            normalize: Normalize::NONE,
            ..Conventions::LECTURE
        };
        assert_eq!(gl.written(), ["normalize = false", "clamp = true"]);
        let partly = Conventions {
            normalize: Normalize {
                n: false,
                ..Normalize::ALL
            },
            ..Conventions::LECTURE
        };
        assert_eq!(partly.written(), ["normalize = [\"L\", \"V\", \"H\"]"]);
    }
}
