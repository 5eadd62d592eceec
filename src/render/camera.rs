//! The pinhole camera of docs/MODELS.md#camera.

use glam::{Vec2, Vec3};

use crate::geometry::Ray;
use crate::scene::Observer;

/// The observer's camera for an image of `width`×`height` pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Eye position.
    pub eye: Vec3,
    /// Forward f = normalize(direction).
    pub forward: Vec3,
    /// Right r = normalize(f × up).
    pub right: Vec3,
    /// Up u = r × f.
    pub up: Vec3,
    /// t = tan(fov / 2).
    pub tan_half_fov: f32,
    /// width / height.
    pub aspect: f32,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

/// The near clipping distance: geometry closer than this is clipped (docs/MODELS.md#camera).
pub const NEAR: f32 = 1e-3;

impl Camera {
    /// The camera of docs/MODELS.md#camera. World up is +y; when the direction is parallel
    /// to +y the up vector is −z, when parallel to −y it is +z. A zero
    /// direction (refused by validation) looks along −z.
    pub fn new(observer: &Observer, width: u32, height: u32) -> Camera {
        let forward = observer.direction.try_normalize().unwrap_or(Vec3::NEG_Z);
        let world_up = if forward.cross(Vec3::Y).length_squared() < 1e-12 {
            if forward.y > 0.0 {
                Vec3::NEG_Z
            } else {
                Vec3::Z
            }
        } else {
            Vec3::Y
        };
        let right = forward.cross(world_up).normalize();
        let up = right.cross(forward);
        Camera {
            eye: observer.position,
            forward,
            right,
            up,
            tan_half_fov: (observer.fov.to_radians() * 0.5).tan(),
            aspect: width as f32 / height as f32,
            width,
            height,
        }
    }

    /// Camera coordinates (x, y, z) = ((P−eye)·r, (P−eye)·u, (P−eye)·f).
    #[inline]
    pub fn to_camera(&self, p: Vec3) -> Vec3 {
        let d = p - self.eye;
        Vec3::new(d.dot(self.right), d.dot(self.up), d.dot(self.forward))
    }

    /// Camera coordinates to NDC (z > 0): (x / (z·t·aspect), y / (z·t)).
    #[inline]
    pub fn camera_to_ndc(&self, c: Vec3) -> Vec2 {
        Vec2::new(
            c.x / (c.z * self.tan_half_fov * self.aspect),
            c.y / (c.z * self.tan_half_fov),
        )
    }

    /// NDC to continuous pixel coordinates: column (ndc.x + 1)/2 · W,
    /// row (1 − ndc.y)/2 · H, row 0 at the top.
    #[inline]
    pub fn ndc_to_pixel(&self, ndc: Vec2) -> Vec2 {
        Vec2::new(
            (ndc.x + 1.0) * 0.5 * self.width as f32,
            (1.0 - ndc.y) * 0.5 * self.height as f32,
        )
    }

    /// Where world point `p` lands in continuous pixel coordinates, or
    /// `None` when it is not in front of the camera.
    pub fn project(&self, p: Vec3) -> Option<Vec2> {
        let c = self.to_camera(p);
        (c.z > 0.0).then(|| self.ndc_to_pixel(self.camera_to_ndc(c)))
    }

    /// The ray from the eye through continuous pixel position (px, py);
    /// the centre of pixel (i, j) is (i + 0.5, j + 0.5).
    pub fn ray(&self, px: f32, py: f32) -> Ray {
        let ndc_x = px / self.width as f32 * 2.0 - 1.0;
        let ndc_y = 1.0 - py / self.height as f32 * 2.0;
        let d = self.forward
            + self.right * (ndc_x * self.tan_half_fov * self.aspect)
            + self.up * (ndc_y * self.tan_half_fov);
        Ray {
            origin: self.eye,
            direction: d.normalize(),
        }
    }

    /// The ray through the centre of pixel (i, j).
    pub fn pixel_ray(&self, i: u32, j: u32) -> Ray {
        self.ray(i as f32 + 0.5, j as f32 + 0.5)
    }
}
