//! Defaults of docs/SCENE_FORMAT.md and the built-in default scene of docs/SCENE_FORMAT.md#the-default-scene.

use glam::Vec3;

use super::model::*;

/// Default room extent on each axis.
pub const ROOM_EXTENT: f32 = 10.0;
/// Default vertical field of view, degrees.
pub const FOV: f32 = 60.0;
/// Default spotlight half-angle, degrees.
pub const SPOT_ANGLE: f32 = 30.0;
/// Default intensity of point and spot lights: with inverse-square falloff it
/// lights the default scene's sphere so that ambient plus diffuse stays
/// below 1 (at most 0.1 + 0.87 at the point nearest the light) and only a
/// specular highlight reaches white.
pub const POSITIONAL_INTENSITY: f32 = 32.0;
/// Default intensity of directional and ambient lights.
pub const UNIFORM_INTENSITY: f32 = 1.0;

/// Where the default light sits, as a share of the room's extent on each axis.
pub const LIGHT_AT: [f32; 3] = [0.75, 0.8, 0.8];
/// Where the default observer stands, as a share of the room's extents.
pub const OBSERVER_AT: [f32; 3] = [0.5, 0.3, 0.95];
/// The point the default observer looks at, as a share of the room's extents.
pub const OBSERVER_LOOKS_AT: [f32; 3] = [0.5, 0.15, 0.5];

/// Default light position: near the top front right of the room.
/// The front of the room is the wall at z = depth, where the default
/// observer stands looking towards −z (so +x is to its right).
pub fn light_position(room: Vec3) -> Vec3 {
    room * Vec3::from(LIGHT_AT)
}

/// Default light direction: from `position` towards the room centre
/// (straight down if the light sits at the centre).
pub fn light_direction(room: Vec3, position: Vec3) -> Vec3 {
    let d = room * 0.5 - position;
    if d.length_squared() > 0.0 {
        d
    } else {
        Vec3::NEG_Y
    }
}

/// Default intensity for a light type (docs/SCENE_FORMAT.md).
pub fn light_intensity(kind: LightType) -> Vec3 {
    if kind.is_positional() {
        Vec3::splat(POSITIONAL_INTENSITY)
    } else {
        Vec3::splat(UNIFORM_INTENSITY)
    }
}

/// Default observer: near the front wall, a little above the floor, looking
/// at a point low in the room centre.
pub fn observer(room: Vec3) -> Observer {
    let position = room * Vec3::from(OBSERVER_AT);
    let target = room * Vec3::from(OBSERVER_LOOKS_AT);
    Observer {
        position,
        direction: target - position,
        fov: FOV,
    }
}

/// A light of `kind` with every field at its default for `room`.
pub fn light(kind: LightType, room: Vec3) -> LightSource {
    let position = light_position(room);
    LightSource {
        kind,
        position,
        direction: light_direction(room, position),
        colour: Colour::WHITE,
        intensity: light_intensity(kind),
        angle: SPOT_ANGLE,
        falloff: Falloff::InverseSquare,
    }
}

/// An object of `shape` with every field at its default for `room`.
pub fn object(shape: Shape, room: Vec3) -> Object {
    Object {
        shape,
        position: room * 0.5,
        size: 1.0,
        material: Material::default(),
        detail: None,
        normals: crate::geometry::NormalRule::Welded,
    }
}

impl Default for Scene {
    /// The default scene of docs/SCENE_FORMAT.md#the-default-scene: a 10×10×10 room, a white sphere of size
    /// 1.5 resting on the floor near the centre, a white point light above and
    /// in front of it to the right, the observer near the front wall looking
    /// at the sphere; Gouraud shading, Lambert lighting.
    fn default() -> Self {
        let room = Vec3::splat(ROOM_EXTENT);
        let sphere = Object {
            position: Vec3::new(5.0, 1.5, 5.0),
            size: 1.5,
            ..object(Shape::Sphere, room)
        };
        Scene {
            width: room.x,
            height: room.y,
            depth: room.z,
            lighting: LightingModel::Lambert,
            shading: ShadingModel::Gouraud,
            room: true,
            objects: vec![sphere],
            lights: vec![light(LightType::Point, room)],
            observer: observer(room),
        }
    }
}
