//! Validation of a scene (docs/SCENE_FORMAT.md rules).
//!
//! [`validate`] checks a scene built in Rust; the scene-file reader runs the
//! same checks ([`problems`]) and adds the file, line and column to each.
//!
//! Codes for rules the scene format leaves open:
//! - `size`, `ka`, `kd`, `ks`, `alpha`, `detail`, `intensity`, `angle`,
//!   `fov`: COEFFICIENT_TOO_LOW below the range (NaN counts as too low),
//!   COEFFICIENT_TOO_HIGH above it (infinity counts as too high).
//! - no objects or no lights: MISSING_FIELD; more than 64 objects or 16
//!   lights: TOO_MANY_ENTRIES.
//! - a non-finite position or direction is an invalid position or direction;
//!   so is a direction in use whose length under- or overflows (it cannot
//!   be normalised).
//! - positions are checked against the room only when the room's extents are
//!   themselves valid.
//! - objects that together would have more triangles than a scene may hold
//!   (the renderer's limit): INVALID_MESH, field `Object`.

// `!(v > lo)` is deliberate throughout: it is true for NaN, so NaN is refused.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use glam::Vec3;

use super::model::{LightSource, Material, Object, Observer, Scene};
use crate::error::{Error, ErrorCode, Problem, Result};
use crate::geometry::shapes::MAX_SCENE_TRIANGLES;
use crate::lighting::params::{Param, ParamValue};

/// Largest room extent on any axis.
pub const MAX_EXTENT: f32 = 100.0;
/// Most objects in a scene.
pub const MAX_OBJECTS: usize = 64;
/// Most lights in a scene.
pub const MAX_LIGHTS: usize = 16;
/// Largest `alpha`.
pub const MAX_ALPHA: u32 = Param::Alpha.spec().max as u32;

/// Checks every docs/SCENE_FORMAT.md rule on an already-built scene; all problems found
/// are returned together.
pub fn validate(scene: &Scene) -> Result<()> {
    let problems = problems(scene);
    if problems.is_empty() {
        Ok(())
    } else {
        Err(Error { problems })
    }
}

/// Every docs/SCENE_FORMAT.md rule the scene breaks, each with its field path (e.g.
/// `Object[0].ka`), the value and the rule; empty when the scene is valid.
pub fn problems(scene: &Scene) -> Vec<Problem> {
    let mut out = Vec::new();
    let room_ok = [
        extent(
            &mut out,
            "Height",
            scene.height,
            ErrorCode::HeightTooSmall,
            ErrorCode::HeightTooLarge,
        ),
        extent(
            &mut out,
            "Width",
            scene.width,
            ErrorCode::WidthTooSmall,
            ErrorCode::WidthTooLarge,
        ),
        extent(
            &mut out,
            "Depth",
            scene.depth,
            ErrorCode::DepthTooSmall,
            ErrorCode::DepthTooLarge,
        ),
    ]
    .iter()
    .all(|ok| *ok);
    let room = room_ok.then(|| scene.room_size());

    count(&mut out, "Object", scene.objects.len(), MAX_OBJECTS);
    count(&mut out, "LightSource", scene.lights.len(), MAX_LIGHTS);
    for (i, o) in scene.objects.iter().enumerate() {
        object(&mut out, &format!("Object[{i}]"), o, room);
    }
    for (i, l) in scene.lights.iter().enumerate() {
        light(&mut out, &format!("LightSource[{i}]"), l, room);
    }
    observer(&mut out, &scene.observer, room);
    overlaps(&mut out, scene);
    triangles(&mut out, scene);
    out
}

/// Renders a vector as `[x, y, z]`.
pub fn show_vec(v: Vec3) -> String {
    format!("[{}, {}, {}]", v.x, v.y, v.z)
}

fn extent(out: &mut Vec<Problem>, name: &str, v: f32, small: ErrorCode, large: ErrorCode) -> bool {
    let rule = format!("0 < {name} ≤ {MAX_EXTENT}");
    let code = if !(v > 0.0) {
        small
    } else if !(v <= MAX_EXTENT) {
        large
    } else {
        return true;
    };
    out.push(Problem::new(code, rule).field(name).value(v.to_string()));
    false
}

fn count(out: &mut Vec<Problem>, name: &str, n: usize, max: usize) {
    if n == 0 {
        out.push(
            Problem::new(
                ErrorCode::MissingField,
                format!("{name} needs 1..={max} entries (leave the key out for the default)"),
            )
            .field(name)
            .value("[]"),
        );
    } else if n > max {
        out.push(
            Problem::new(
                ErrorCode::TooManyEntries,
                format!("{name} takes at most {max} entries"),
            )
            .field(name)
            .value(format!("{n} entries")),
        );
    }
}

/// Checks `lo ≤ v ≤ hi` (or strict bounds), reporting COEFFICIENT_TOO_LOW /
/// COEFFICIENT_TOO_HIGH. NaN is too low, infinity too high.
fn range(
    out: &mut Vec<Problem>,
    path: &str,
    v: f32,
    lo: f32,
    lo_strict: bool,
    hi: Option<(f32, bool)>,
) {
    let low = if lo_strict { !(v > lo) } else { !(v >= lo) };
    let high = match hi {
        Some((h, true)) => !(v < h),
        Some((h, false)) => !(v <= h),
        None => !v.is_finite(),
    };
    if !(low || high) {
        return;
    }
    let key = path
        .rsplit('.')
        .next()
        .unwrap_or(path)
        .trim_start_matches('-');
    let lo_op = if lo_strict { "<" } else { "≤" };
    let rule = match hi {
        Some((h, strict)) => format!("{lo} {lo_op} {key} {} {h}", if strict { "<" } else { "≤" }),
        None => format!("{lo} {lo_op} {key}, finite"),
    };
    let code = if low {
        ErrorCode::CoefficientTooLow
    } else {
        ErrorCode::CoefficientTooHigh
    };
    out.push(Problem::new(code, rule).field(path).value(v.to_string()));
}

/// Checks every parameter of `m` against its range
/// (`docs/MODELS.md#parameters`); `field` names a parameter's field from its
/// key (e.g. `Object[0].ka`, or `--ka` for a command-line flag).
pub fn material(out: &mut Vec<Problem>, m: &Material, field: impl Fn(&str) -> String) {
    for p in Param::ALL {
        let spec = p.spec();
        let field = field(spec.key);
        match m.get(p) {
            Some(ParamValue::Number(v)) => {
                range(out, &field, v, spec.min, false, Some((spec.max, false)))
            }
            Some(ParamValue::Integer(n)) => {
                let code = if (n as f32) < spec.min {
                    Some(ErrorCode::CoefficientTooLow)
                } else if (n as f32) > spec.max {
                    Some(ErrorCode::CoefficientTooHigh)
                } else {
                    None
                };
                if let Some(code) = code {
                    out.push(
                        Problem::new(code, spec.rule())
                            .field(field)
                            .value(n.to_string()),
                    );
                }
            }
            // Colours are bytes: always in range once read.
            Some(ParamValue::Colour(_)) | None => {}
        }
    }
}

fn inside(p: Vec3, room: Vec3) -> bool {
    p.x >= 0.0 && p.y >= 0.0 && p.z >= 0.0 && p.x <= room.x && p.y <= room.y && p.z <= room.z
}

fn position(out: &mut Vec<Problem>, path: String, p: Vec3, room: Option<Vec3>, code: ErrorCode) {
    let bad = match room {
        Some(room) => !inside(p, room),
        None => !p.is_finite(),
    };
    if bad {
        let rule = match room {
            Some(r) => format!(
                "inside the room: 0 ≤ x ≤ {}, 0 ≤ y ≤ {}, 0 ≤ z ≤ {}",
                r.x, r.y, r.z
            ),
            None => "finite coordinates".to_string(),
        };
        out.push(Problem::new(code, rule).field(path).value(show_vec(p)));
    }
}

/// A direction that is used must be normalisable (docs/MODELS.md#conventions): finite and
/// non-zero, and not so short or long that its length under- or overflows.
fn direction(out: &mut Vec<Problem>, path: String, d: Vec3, needed: bool) {
    let rule = if !d.is_finite() {
        if needed {
            "a non-zero direction with finite components"
        } else {
            "finite components"
        }
    } else if needed && d == Vec3::ZERO {
        "a non-zero direction with finite components"
    } else if needed && d.try_normalize().is_none() {
        "a direction whose length is neither too small nor too large to normalise"
    } else {
        return;
    };
    out.push(
        Problem::new(ErrorCode::InvalidDirection, rule)
            .field(path)
            .value(show_vec(d)),
    );
}

fn object(out: &mut Vec<Problem>, path: &str, o: &Object, room: Option<Vec3>) {
    position(
        out,
        format!("{path}.position"),
        o.position,
        room,
        ErrorCode::InvalidObjectPosition,
    );
    range(out, &format!("{path}.size"), o.size, 0.0, true, None);
    material(out, &o.material, |key| format!("{path}.{key}"));
    if let Some(d) = o.detail {
        let (lo, hi) = (o.shape.min_detail(), o.shape.max_detail());
        let code = if d < lo {
            Some(ErrorCode::CoefficientTooLow)
        } else if d > hi {
            Some(ErrorCode::CoefficientTooHigh)
        } else {
            None
        };
        if let Some(code) = code {
            out.push(
                Problem::new(
                    code,
                    format!("{lo} ≤ detail ≤ {hi} for a {}, integer", o.shape.name()),
                )
                .field(format!("{path}.detail"))
                .value(d.to_string()),
            );
        }
    }
}

fn light(out: &mut Vec<Problem>, path: &str, l: &LightSource, room: Option<Vec3>) {
    let pos_room = if l.kind.is_positional() { room } else { None };
    position(
        out,
        format!("{path}.position"),
        l.position,
        pos_room,
        ErrorCode::InvalidLightPosition,
    );
    direction(
        out,
        format!("{path}.direction"),
        l.direction,
        l.kind.is_directed(),
    );
    let i = l.intensity;
    let low = [i.x, i.y, i.z].iter().any(|c| !(*c >= 0.0));
    let high = !low && !i.is_finite();
    if low || high {
        let code = if low {
            ErrorCode::CoefficientTooLow
        } else {
            ErrorCode::CoefficientTooHigh
        };
        let value = if i.x == i.y && i.y == i.z {
            i.x.to_string()
        } else {
            show_vec(i)
        };
        out.push(
            Problem::new(code, "0 ≤ intensity, finite (each channel)")
                .field(format!("{path}.intensity"))
                .value(value),
        );
    }
    range(
        out,
        &format!("{path}.angle"),
        l.angle,
        0.0,
        true,
        Some((90.0, true)),
    );
}

fn observer(out: &mut Vec<Problem>, o: &Observer, room: Option<Vec3>) {
    position(
        out,
        "Observer.position".into(),
        o.position,
        room,
        ErrorCode::InvalidObsvPosition,
    );
    direction(out, "Observer.direction".into(), o.direction, true);
    range(out, "Observer.fov", o.fov, 0.0, true, Some((180.0, true)));
}

/// The most objects a refusal of the scene's triangle count names one by one.
const NAMED_OBJECTS: usize = 4;

/// INVALID_MESH when the objects together would have more triangles than a
/// scene may ([`MAX_SCENE_TRIANGLES`]): the limit the renderer refuses a
/// scene by, so that a scene that passes validation is one it draws. Names
/// the count, the limit, and the objects with the most triangles.
fn triangles(out: &mut Vec<Problem>, scene: &Scene) {
    // A detail over its shape's range is its own problem; counted at the
    // range's end, it adds no second one here.
    let counts: Vec<(usize, &Object, u64)> = scene
        .objects
        .iter()
        .enumerate()
        .map(|(i, o)| {
            let detail = o.effective_detail().min(o.shape.max_detail());
            (i, o, o.shape.triangle_count(detail))
        })
        .collect();
    let total = counts.iter().map(|c| c.2).fold(0u64, u64::saturating_add);
    if total <= MAX_SCENE_TRIANGLES {
        return;
    }
    let mut largest = counts.clone();
    largest.sort_by(|a, b| b.2.cmp(&a.2).then(a.0.cmp(&b.0)));
    let mut named: Vec<String> = largest
        .iter()
        .take(NAMED_OBJECTS)
        .map(|(i, o, n)| {
            format!(
                "Object[{i}], a {} at detail {}: {n}",
                o.shape.name(),
                o.effective_detail()
            )
        })
        .collect();
    if largest.len() > NAMED_OBJECTS {
        named.push(format!("{} more objects", largest.len() - NAMED_OBJECTS));
    }
    out.push(
        Problem::new(
            ErrorCode::InvalidMesh,
            format!(
                "the objects together would have {total} triangles ({}); at most \
                 {MAX_SCENE_TRIANGLES} are allowed in one scene: lower their detail",
                named.join("; ")
            ),
        )
        .field("Object")
        .value(format!("{total} triangles")),
    );
}

fn overlaps(out: &mut Vec<Problem>, scene: &Scene) {
    let mut seen: Vec<(String, Vec3)> = Vec::new();
    let points = scene
        .objects
        .iter()
        .enumerate()
        .map(|(i, o)| (format!("Object[{i}].position"), o.position))
        .chain(
            scene
                .lights
                .iter()
                .enumerate()
                .filter(|(_, l)| l.kind.is_positional())
                .map(|(i, l)| (format!("LightSource[{i}].position"), l.position)),
        )
        .chain(std::iter::once((
            "Observer.position".to_string(),
            scene.observer.position,
        )));
    for (path, p) in points {
        if let Some((other, _)) = seen.iter().find(|(_, q)| *q == p) {
            out.push(
                Problem::new(
                    ErrorCode::OverlappingPositions,
                    format!("object, light and observer positions must all differ; this is the position of {other}"),
                )
                .field(path.clone())
                .value(show_vec(p)),
            );
        }
        seen.push((path, p));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    #[test]
    fn default_scene_is_valid() {
        assert_eq!(validate(&Scene::default()), Ok(()));
    }

    #[test]
    fn reports_every_problem() {
        let mut s = Scene {
            height: 0.0,
            width: f32::INFINITY,
            ..Scene::default()
        };
        s.objects[0].material.kd = Some(0.2);
        s.objects[0].material.alpha = 1001;
        s.observer.direction = Vec3::ZERO;
        s.observer.fov = f32::NAN;
        let err = validate(&s).unwrap_err();
        let got: Vec<(ErrorCode, &str)> = err
            .problems
            .iter()
            .map(|p| (p.code, p.field.as_deref().unwrap()))
            .collect();
        assert_eq!(
            got,
            vec![
                (ErrorCode::HeightTooSmall, "Height"),
                (ErrorCode::WidthTooLarge, "Width"),
                (ErrorCode::CoefficientTooLow, "Object[0].kd"),
                (ErrorCode::CoefficientTooHigh, "Object[0].alpha"),
                (ErrorCode::InvalidDirection, "Observer.direction"),
                (ErrorCode::CoefficientTooLow, "Observer.fov"),
            ]
        );
    }

    #[test]
    fn directions_must_normalise() {
        let mut s = Scene::default();
        for d in [Vec3::ZERO, Vec3::splat(1e-30), Vec3::splat(3e38), Vec3::NAN] {
            s.observer.direction = d;
            let err = validate(&s).unwrap_err();
            assert_eq!(err.code(), ErrorCode::InvalidDirection, "{d}");
        }
        s.observer.direction = Vec3::splat(1e-10);
        assert_eq!(validate(&s), Ok(()));
        // A point light's direction only needs to be finite.
        s.lights[0].direction = Vec3::ZERO;
        assert_eq!(validate(&s), Ok(()));
    }

    #[test]
    fn positions_and_overlaps() {
        let mut s = Scene::default();
        s.objects.push(s.objects[0]);
        s.lights[0].position = Vec3::new(11.0, 1.0, 1.0);
        let err = validate(&s).unwrap_err();
        assert!(err
            .problems
            .iter()
            .any(|p| p.code == ErrorCode::OverlappingPositions
                && p.field.as_deref() == Some("Object[1].position")));
        assert!(err
            .problems
            .iter()
            .any(|p| p.code == ErrorCode::InvalidLightPosition
                && p.field.as_deref() == Some("LightSource[0].position")));
    }
}
