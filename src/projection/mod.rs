//! From world space to screen pixels: camera, clip space, near-plane clipping, viewport.
//!
//! In: a [`Camera`] (look-at: eye, target, up, with a perspective or orthographic
//! [`Projection`]), a [`Viewport`] (pixels), polygons in world space with any number of
//! attributes per vertex (normals, world positions, colours: plain `f64`s).
//! Out: [`ScreenPolygon`]s: per vertex screen `x, y` (f64 pixels), `depth` and `1/w`, plus the
//! attributes; a back-face test from the signed screen area.
//!
//! Conventions (OpenGL's, so that frames match the peer renderer):
//! - world and eye space are right-handed, the camera looks down −Z of eye space, +Y up;
//! - clip space is GL's (`glam::DMat4::perspective_rh_gl` = `gluPerspective`,
//!   `orthographic_rh_gl` = `glOrtho`): inside the near plane when `z ≥ −w`, the far plane
//!   when `z ≤ w`; the vertical field of view is in degrees;
//! - clipping ([`ClipPolygon::clipped`], Sutherland–Hodgman) happens in clip space, where
//!   attributes are linear in world space, so every attribute is interpolated linearly there;
//!   after near clipping `w ≥ near > 0` (perspective) and the divide is safe; the renderer
//!   also clips against a guard band ([`GUARD_BAND`] viewports out), so no screen coordinate
//!   leaves the rasterizer's exact range, whatever the near plane;
//! - screen: NDC `x = −1` is the left edge of pixel column 0, `x = 1` the right edge of column
//!   `width − 1`; **y grows downwards** (NDC `y = 1` is the top of row 0); pixel `(x, y)` has
//!   its centre at `(x + 0.5, y + 0.5)` — GL's window mapping with the rows flipped;
//! - `depth = (z/w + 1)/2`: 0 on the near plane, 1 on the far plane, smaller is nearer;
//! - `inverse_w = 1/w`, for perspective-correct interpolation downstream (`a/w` and `1/w` are
//!   screen-linear); the lecture's screen-linear interpolation just ignores it;
//! - front faces are counter-clockwise as the viewer sees them: [`ScreenPolygon::signed_area`]
//!   is positive for them. Culling is the renderer's choice; this only provides the test.

mod camera;
mod clip;
mod screen;

pub use camera::{
    Camera, FRAMING_FOV_Y_DEGREES, FRAMING_VIEW_DIRECTION, MAX_VIEWPORT_SIDE, MIN_EYE_DISTANCE,
    PARALLEL_UP_TOLERANCE, Projection, Viewport,
};
pub use clip::{ClipPlane, ClipPolygon, GUARD_BAND};
pub use screen::{Projector, ScreenPolygon, ScreenVertex, signed_area};
