//! Rays, for picking and intersection tests.

use glam::Vec3;

use crate::error::{Error, ErrorCode, Problem, Result};

/// A ray: origin and unit direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Where the ray starts.
    pub origin: Vec3,
    /// Unit direction.
    pub direction: Vec3,
}

impl Ray {
    /// A ray from `origin` along `direction`, normalised (docs/MODELS.md#conventions).
    ///
    /// Errors: INVALID_DIRECTION for a zero or non-finite direction. (A ray
    /// with a non-finite origin hits nothing.)
    pub fn new(origin: Vec3, direction: Vec3) -> Result<Ray> {
        let Some(direction) = direction.try_normalize() else {
            return Err(Error::one(
                Problem::new(
                    ErrorCode::InvalidDirection,
                    "a ray's direction must be a finite, non-zero vector",
                )
                .field("direction")
                .value(direction.to_string()),
            ));
        };
        Ok(Ray { origin, direction })
    }

    /// The point at distance `t` along the ray.
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + self.direction * t
    }
}
