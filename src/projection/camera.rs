//! The camera and the viewport.
//!
//! In: eye, target, up and a [`Projection`]; or a bounding box to frame; a pixel size.
//! Out: a validated [`Camera`] with its view and projection matrices; a validated
//! [`Viewport`].
//!
//! Invariants: all values finite; `eye ≠ target`; `up` not parallel to the view direction;
//! perspective: `0 < fov_y < 180°`, `0 < near < far`; orthographic: `height > 0`, `near < far`.

use crate::error::{Error, Result};
use crate::mesh::BoundingBox;
use glam::{DMat4, DVec3};

/// Largest width or height of a viewport, in pixels: the crate's one image limit.
pub use crate::limits::MAX_IMAGE_SIDE as MAX_VIEWPORT_SIDE;
/// Smallest distance between the eye and the target (the look-at matrix squares it).
pub const MIN_EYE_DISTANCE: f64 = 1e-100;
/// Smallest sine of the angle between `up` and the view direction.
pub const PARALLEL_UP_TOLERANCE: f64 = 1e-9;
/// The peer renderer's vertical field of view when it frames a mesh.
pub const FRAMING_FOV_Y_DEGREES: f64 = 45.0;
/// The direction (from the target) the peer renderer looks from when it frames a mesh.
pub const FRAMING_VIEW_DIRECTION: DVec3 = DVec3::new(0.4, 0.35, 1.0);

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// `gluPerspective(fov_y_degrees, aspect, near, far)`.
    Perspective { fov_y_degrees: f64, near: f64, far: f64 },
    /// `glOrtho` of a view `height` high (and `height · aspect` wide) centred on the axis.
    Orthographic { height: f64, near: f64, far: f64 },
}

/// A look-at camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    eye: DVec3,
    target: DVec3,
    up: DVec3,
    projection: Projection,
}

impl Camera {
    pub fn new(eye: DVec3, target: DVec3, up: DVec3, projection: Projection) -> Result<Camera> {
        for (field, v) in [("camera eye", eye), ("camera target", target), ("camera up", up)] {
            if !v.is_finite() {
                return Err(Error::input(field, format!("{v} is not finite")));
            }
        }
        let view = crate::math::normalize(target - eye, "camera target − eye")?;
        let distance = crate::math::length(target - eye);
        if !(MIN_EYE_DISTANCE..=f64::MAX).contains(&distance) {
            return Err(Error::number(
                "camera target − eye",
                distance,
                format!("a distance from {MIN_EYE_DISTANCE:e} to a finite one"),
            ));
        }
        let up_direction = crate::math::normalize(up, "camera up")?;
        // the look-at matrix squares `up`: beyond that range its unit vector stands in for it
        let up = if (1e-100..=1e100).contains(&crate::math::length(up)) {
            up
        } else {
            up_direction
        };
        if view.cross(up_direction).length() <= PARALLEL_UP_TOLERANCE {
            return Err(Error::input(
                "camera up",
                format!("{up} is parallel to the view direction {view}"),
            ));
        }
        validate_projection(projection)?;
        Ok(Camera {
            eye,
            target,
            up,
            projection,
        })
    }

    /// The peer renderer's automatic camera for `bbox`: perspective with a 45° vertical field
    /// of view, looking at the box centre from [`FRAMING_VIEW_DIRECTION`] at distance
    /// `d = r / sin(fov/2)`, `r` half the box diagonal, `near = max(d − 1.5r, 0.01d)`,
    /// `far = d + 1.5r`, +Y up. The sphere of radius `r` then fits the vertical field of view;
    /// for a portrait viewport (`width < height`) the horizontal field of view is the narrower
    /// one and `d` uses it instead (the peer does not: it only renders square frames), so the
    /// whole box is always inside the viewport.
    pub fn framing(bbox: &BoundingBox, width: u32, height: u32) -> Result<Camera> {
        let viewport = Viewport::new(width, height)?;
        let radius = bbox.radius();
        if !(radius >= MIN_EYE_DISTANCE && radius.is_finite()) {
            return Err(Error::number(
                "bounding box radius",
                radius,
                format!("a finite size ≥ {MIN_EYE_DISTANCE:e} to frame"),
            ));
        }
        let half_fov_y = FRAMING_FOV_Y_DEGREES.to_radians() / 2.0;
        let half_fov_x = (viewport.aspect() * half_fov_y.tan()).atan();
        // d = r / sin(fov/2), with the narrower of the two fields of view
        let distance = radius / half_fov_y.min(half_fov_x).sin();
        let eye = bbox.centre() + FRAMING_VIEW_DIRECTION.normalize() * distance;
        let projection = Projection::Perspective {
            fov_y_degrees: FRAMING_FOV_Y_DEGREES,
            near: (distance - 1.5 * radius).max(0.01 * distance),
            far: distance + 1.5 * radius,
        };
        Camera::new(eye, bbox.centre(), DVec3::Y, projection)
    }

    pub fn eye(&self) -> DVec3 {
        self.eye
    }

    pub fn target(&self) -> DVec3 {
        self.target
    }

    pub fn up(&self) -> DVec3 {
        self.up
    }

    pub fn projection(&self) -> Projection {
        self.projection
    }

    /// World → eye space (`gluLookAt`).
    pub fn view_matrix(&self) -> DMat4 {
        DMat4::look_at_rh(self.eye, self.target, self.up)
    }

    /// Eye → clip space for a viewport of the given `aspect` (width / height).
    pub fn projection_matrix(&self, aspect: f64) -> DMat4 {
        match self.projection {
            Projection::Perspective {
                fov_y_degrees,
                near,
                far,
            } => DMat4::perspective_rh_gl(fov_y_degrees.to_radians(), aspect, near, far),
            Projection::Orthographic { height, near, far } => {
                let (half_w, half_h) = (height * aspect / 2.0, height / 2.0);
                DMat4::orthographic_rh_gl(-half_w, half_w, -half_h, half_h, near, far)
            }
        }
    }

    /// World → clip space: `P · V`.
    pub fn view_projection(&self, viewport: Viewport) -> DMat4 {
        self.projection_matrix(viewport.aspect()) * self.view_matrix()
    }
}

fn validate_projection(projection: Projection) -> Result<()> {
    let (near, far) = match projection {
        Projection::Perspective {
            fov_y_degrees,
            near,
            far,
        } => {
            if !(fov_y_degrees > 0.0 && fov_y_degrees < 180.0) {
                return Err(Error::number(
                    "camera fov_y_degrees",
                    fov_y_degrees,
                    "an angle in (0, 180)",
                ));
            }
            if near.is_nan() || near <= 0.0 {
                return Err(Error::number(
                    "camera near",
                    near,
                    "a distance > 0 for a perspective camera",
                ));
            }
            (near, far)
        }
        Projection::Orthographic { height, near, far } => {
            if !(height > 0.0 && height.is_finite()) {
                return Err(Error::number("camera height", height, "a finite height > 0"));
            }
            (near, far)
        }
    };
    if !near.is_finite() {
        return Err(Error::number("camera near", near, "a finite distance"));
    }
    if !(far > near && far.is_finite()) {
        return Err(Error::number(
            "camera far",
            far,
            format!("a finite distance > near ({near})"),
        ));
    }
    Ok(())
}

/// The image size in pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    width: u32,
    height: u32,
}

impl Viewport {
    /// A viewport of `width × height` pixels within the crate's image limit
    /// ([`crate::limits::check_image_size`]: each side at most `MAX_VIEWPORT_SIDE`).
    pub fn new(width: u32, height: u32) -> Result<Viewport> {
        crate::limits::check_image_size(width.into(), height.into(), "viewport")?;
        Ok(Viewport { width, height })
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// `width / height`.
    pub fn aspect(&self) -> f64 {
        self.width as f64 / self.height as f64
    }
}
