//! Axis-aligned bounding boxes.
//!
//! In: a mesh's positions (or any points).
//! Out: [`BoundingBox`] with its centre, diagonal and the radius the camera framing uses
//! (half the diagonal).
//!
//! Invariant: `min ≤ max` component-wise; an empty point set has no box (`None`).

use super::Mesh;
use glam::DVec3;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundingBox {
    pub min: DVec3,
    pub max: DVec3,
}

impl BoundingBox {
    /// The smallest box holding every point; `None` for no points.
    pub fn of_points(points: &[DVec3]) -> Option<Self> {
        let first = *points.first()?;
        Some(points.iter().fold(
            BoundingBox {
                min: first,
                max: first,
            },
            |b, &p| BoundingBox {
                min: b.min.min(p),
                max: b.max.max(p),
            },
        ))
    }

    pub fn centre(&self) -> DVec3 {
        (self.min + self.max) / 2.0
    }

    /// `max − min`.
    pub fn diagonal(&self) -> DVec3 {
        self.max - self.min
    }

    /// Half the diagonal's length: the radius of the sphere around the box the camera frames.
    pub fn radius(&self) -> f64 {
        // |d|² underflows below 1e-154 and overflows above 1e154: there, the scaled length
        let d = self.diagonal();
        let plain = d.length();
        if (1e-150..=1e150).contains(&plain) {
            plain / 2.0
        } else {
            crate::math::length(d) / 2.0
        }
    }

    /// The eight corners.
    pub fn corners(&self) -> [DVec3; 8] {
        let (a, b) = (self.min, self.max);
        std::array::from_fn(|i| {
            DVec3::new(
                if i & 1 == 0 { a.x } else { b.x },
                if i & 2 == 0 { a.y } else { b.y },
                if i & 4 == 0 { a.z } else { b.z },
            )
        })
    }

    /// Whether `p` lies in the box grown by `tolerance` on every side.
    pub fn contains(&self, p: DVec3, tolerance: f64) -> bool {
        p.cmpge(self.min - tolerance).all() && p.cmple(self.max + tolerance).all()
    }
}

impl Mesh {
    /// The bounding box of every vertex; `None` for a mesh without vertices.
    pub fn bounding_box(&self) -> Option<BoundingBox> {
        BoundingBox::of_points(self.positions())
    }
}
