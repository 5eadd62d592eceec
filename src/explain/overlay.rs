//! Drawing the lights and the vectors of an explained point over a render.

use glam::{Vec2, Vec3};

use super::Explanation;
use crate::draw::{arrow, circle, disc, line, Pen};
use crate::lighting::LightType;
use crate::render::{Camera, Image};
use crate::scene::Scene;
use crate::text::draw_text;

/// The colours of the overlay, so a legend can match them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OverlayStyle {
    /// Light markers.
    pub light: [u8; 3],
    /// The normal N.
    pub n: [u8; 3],
    /// The light vector L.
    pub l: [u8; 3],
    /// The view vector V.
    pub v: [u8; 3],
    /// The mirror vector R (Phong).
    pub r: [u8; 3],
    /// The half vector H (Blinn-Phong).
    pub h: [u8; 3],
    /// The explained point.
    pub point: [u8; 3],
}

impl OverlayStyle {
    /// The colours used by [`overlay`].
    pub const DEFAULT: OverlayStyle = OverlayStyle {
        light: [255, 230, 0],
        n: [255, 255, 255],
        l: [255, 200, 0],
        v: [0, 210, 255],
        r: [255, 0, 255],
        h: [0, 255, 90],
        point: [255, 40, 40],
    };
}

impl Default for OverlayStyle {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// The renderer's camera for this image (docs/MODELS.md#camera).
fn camera_for(image: &Image, scene: &Scene) -> Camera {
    Camera::new(&scene.observer, image.width.max(1), image.height.max(1))
}

/// Draws a marker at every point and spot light's projected position
/// (a ring and a cross, labelled `L0`, `L1`, … by scene index) and, for a
/// spotlight, a short stroke along its direction; directional lights get an
/// arrow in the top-left corner showing which way their light travels on
/// screen. Lights behind the camera are not drawn.
pub fn overlay_lights(image: &mut Image, scene: &Scene) {
    let cam = camera_for(image, scene);
    let c = OverlayStyle::DEFAULT.light;
    let mut corner = 0;
    for (k, light) in scene.lights.iter().enumerate() {
        match light.kind {
            LightType::Point | LightType::Spotlight => {
                let Some(q) = cam.project(light.position) else {
                    continue;
                };
                circle(image, q.x, q.y, 6.0, 2, c);
                line(image, [q.x - 9.0, q.y], [q.x + 9.0, q.y], Pen::solid(c, 1));
                line(image, [q.x, q.y - 9.0], [q.x, q.y + 9.0], Pen::solid(c, 1));
                if light.kind == LightType::Spotlight {
                    let len = world_length(&cam, light.position, 0.12);
                    let d = light.direction.normalize_or_zero();
                    if let Some(t) = cam.project(light.position + d * len) {
                        arrow(image, q.into(), t.into(), 6.0, Pen::solid(c, 1));
                    }
                }
                draw_text(
                    image,
                    q.x as i64 + 9,
                    q.y as i64 - 16,
                    &format!("L{k}"),
                    1,
                    c,
                );
            }
            LightType::Directional => {
                let centre = scene.room_centre();
                let d = light.direction.normalize_or_zero();
                let len = world_length(&cam, centre, 0.1);
                let (Some(a), Some(b)) = (cam.project(centre), cam.project(centre + d * len))
                else {
                    continue;
                };
                let dir = (b - a).normalize_or_zero() * 20.0;
                let o = Vec2::new(28.0, 28.0 + 44.0 * corner as f32);
                arrow(
                    image,
                    (o - dir).into(),
                    (o + dir).into(),
                    7.0,
                    Pen::solid(c, 2),
                );
                draw_text(
                    image,
                    o.x as i64 + 22,
                    o.y as i64 - 4,
                    &format!("L{k}"),
                    1,
                    c,
                );
                corner += 1;
            }
            LightType::Ambient => {}
        }
    }
}

/// A world length that shows as about `fraction` of the image height at
/// point `p` (for a segment perpendicular to the view).
fn world_length(cam: &Camera, p: Vec3, fraction: f32) -> f32 {
    let z = cam.to_camera(p).z.max(1e-3);
    fraction * 2.0 * z * cam.tan_half_fov
}

/// Draws the overlay of a render: the lights ([`overlay_lights`]) and, when
/// `explanation` hits a surface, its point p and the vectors N, L (one per
/// light), V and R (Phong lighting) or H (Blinn-Phong) of its lighting
/// evaluation, each an arrow labelled with its letter, in the colours of
/// [`OverlayStyle::DEFAULT`]. For Gouraud shading the three vertices lit
/// are marked and the vectors drawn at the vertex with the largest weight.
/// `image` should be the render the explanation was made for (the camera is
/// the scene observer's for the image's size).
pub fn overlay(image: &mut Image, scene: &Scene, explanation: Option<&Explanation>) {
    overlay_lights(image, scene);
    let Some(e) = explanation else {
        return;
    };
    let (Some(p), true) = (e.p, e.hit) else {
        return;
    };
    let cam = camera_for(image, scene);
    let s = OverlayStyle::DEFAULT;
    let Some(ev) = e
        .evaluations
        .iter()
        .max_by(|a, b| a.weight.total_cmp(&b.weight))
    else {
        return;
    };
    if e.evaluations.len() > 1 {
        for other in &e.evaluations {
            if let Some(q) = cam.project(Vec3::from(other.p)) {
                circle(image, q.x, q.y, 3.0, 1, s.n);
            }
        }
    }
    let q = Vec3::from(ev.p);
    let Some(origin) = cam.project(q) else {
        return;
    };
    let len = world_length(&cam, q, 0.2);
    let mut vector = |d: [f32; 3], colour: [u8; 3], label: &str| {
        let tip = q + Vec3::from(d) * len;
        let Some(t) = cam.project(tip) else {
            return;
        };
        arrow(image, origin.into(), t.into(), 7.0, Pen::solid(colour, 2));
        let away = (t - origin).normalize_or_zero() * 8.0;
        draw_text(
            image,
            (t.x + away.x) as i64 - 4,
            (t.y + away.y) as i64 - 4,
            label,
            1,
            colour,
        );
    };
    vector(ev.v, s.v, "V");
    for c in &ev.lights {
        let suffix = if ev.lights.len() > 1 {
            c.index.to_string()
        } else {
            String::new()
        };
        if let Some(l) = c.l {
            vector(l, s.l, &format!("L{suffix}"));
        }
        match c.specular_vector {
            Some("R") => {
                if let Some(r) = c.r {
                    vector(r, s.r, &format!("R{suffix}"));
                }
            }
            Some("H") => {
                if let Some(h) = c.h {
                    vector(h, s.h, &format!("H{suffix}"));
                }
            }
            _ => {}
        }
    }
    vector(ev.n, s.n, "N");
    if let Some(pp) = cam.project(Vec3::from(p)) {
        disc(image, pp.x, pp.y, 3.0, s.point);
    }
    disc(image, origin.x, origin.y, 2.0, s.point);
}
