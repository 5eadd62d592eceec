//! Name matching for scene files: case-insensitive keys, forgiving shape,
//! model and type names (docs/SCENE_FORMAT.md), and "did you mean" hints.

use crate::error::{Error, ErrorCode, Problem};
use crate::geometry::NormalRule;
use crate::geometry::Shape;
use crate::lighting::{Falloff, LightType};
use crate::scene::{LightingModel, ShadingModel};

pub use crate::spelling::{edit_distance, fold};

/// The candidate closest to `name` (compared folded), if it is close enough
/// to be a plausible typo: at most a third of its length, and at least 1.
/// Failing that, the one candidate that contains `name` (at least four
/// characters), as `colour` for `light_colour`.
pub fn suggest<'c>(name: &str, candidates: &[&'c str]) -> Option<&'c str> {
    // Very long input is never a typo of a short key; skip the work.
    if name.chars().count() > 64 {
        return None;
    }
    let folded = fold(name);
    let mut best: Option<(usize, &'c str)> = None;
    for &c in candidates {
        let fc = fold(c);
        let d = edit_distance(&folded, &fc);
        let limit = (fc.chars().count() / 3).max(1);
        if d <= limit && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    if let Some((_, c)) = best {
        return Some(c);
    }
    if folded.chars().count() < 4 {
        return None;
    }
    let mut containing = candidates.iter().filter(|c| fold(c).contains(&folded));
    match (containing.next(), containing.next()) {
        (Some(c), None) => Some(c),
        _ => None,
    }
}

/// " did you mean `x`?" or an empty string.
pub fn hint(name: &str, candidates: &[&str]) -> String {
    match suggest(name, candidates) {
        Some(c) => format!("; did you mean `{c}`?"),
        None => String::new(),
    }
}

/// Shape names accepted in files.
pub const SHAPE_NAMES: &[&str] = &["sphere", "cube", "torus", "teapot"];

/// Parses a shape name.
pub fn shape(name: &str) -> Option<Shape> {
    let f = fold(name);
    Shape::ALL.into_iter().find(|s| s.name() == f)
}

/// Light type names accepted in files (with the alias `spot`).
pub const LIGHT_TYPE_NAMES: &[&str] = &["point", "spotlight", "spot", "directional", "ambient"];

/// Parses a light type name (`spot` is an alias of `spotlight`).
pub fn light_type(name: &str) -> Option<LightType> {
    match fold(name).as_str() {
        "spot" => Some(LightType::Spotlight),
        f => LightType::ALL.into_iter().find(|t| t.name() == f),
    }
}

/// Falloff names accepted in files.
pub const FALLOFF_NAMES: &[&str] = &["inverse-square", "inverse-linear", "none"];

/// Parses a falloff name.
pub fn falloff(name: &str) -> Option<Falloff> {
    let f = fold(name);
    [
        Falloff::InverseSquare,
        Falloff::InverseLinear,
        Falloff::None,
    ]
    .into_iter()
    .find(|x| fold(x.name()) == f)
}

/// Parses a normal rule's name (docs/MODELS.md#normal-rules).
pub fn normals(name: &str) -> Option<NormalRule> {
    let f = fold(name);
    NormalRule::ALL.into_iter().find(|r| fold(r.name()) == f)
}

/// The normal rules' names, as files spell them.
pub const NORMALS_NAMES: [&str; NormalRule::ALL.len()] = {
    let mut names = [""; NormalRule::ALL.len()];
    let mut i = 0;
    while i < names.len() {
        names[i] = NormalRule::ALL[i].name();
        i += 1;
    }
    names
};

/// Parses a lighting model name, aliases included (`docs/MODELS.md`).
pub fn lighting(name: &str) -> Option<LightingModel> {
    LightingModel::from_name(name)
}

/// Shading model names accepted in files.
pub const SHADING_NAMES: &[&str] = &["Flat", "Gouraud", "Phong"];

/// Parses a shading model name.
pub fn shading(name: &str) -> Option<ShadingModel> {
    let f = fold(name);
    ShadingModel::ALL.into_iter().find(|m| m.name() == f)
}

/// The rule a name must follow: one of `names` (matched ignoring case,
/// '-', '_' and spaces), with a "did you mean" for `given` among
/// `candidates` (the names and their aliases).
pub fn name_rule(given: &str, names: &[&str], candidates: &[&str]) -> String {
    format!(
        "one of {} (case, '-', '_' and spaces do not matter){}",
        names.join(", "),
        hint(given, candidates)
    )
}

/// The lighting model `text` names, or the problem with it, for a flag or
/// request field `field`.
pub fn lighting_model(text: &str, field: &str) -> Result<LightingModel, Error> {
    lighting(text).ok_or_else(|| {
        let names: Vec<&str> = LightingModel::ALL.iter().map(|m| m.title()).collect();
        Error::one(
            Problem::new(
                ErrorCode::InvalidLightingModel,
                name_rule(text, &names, &LightingModel::names()),
            )
            .field(field)
            .value(shortened(text)),
        )
    })
}

/// The shading model `text` names, or the problem with it.
pub fn shading_model(text: &str, field: &str) -> Result<ShadingModel, Error> {
    shading(text).ok_or_else(|| {
        Error::one(
            Problem::new(
                ErrorCode::InvalidShadingModel,
                name_rule(text, SHADING_NAMES, SHADING_NAMES),
            )
            .field(field)
            .value(shortened(text)),
        )
    })
}

/// A value shown in a message: at most 64 characters.
fn shortened(text: &str) -> String {
    if text.chars().count() <= 64 {
        text.to_string()
    } else {
        format!("{}…", text.chars().take(64).collect::<String>())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        assert_eq!(edit_distance("", ""), 0);
        assert_eq!(edit_distance("postion", "position"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("widht", "width"), 1);
        assert_eq!(edit_distance("ab", "ba"), 1);
    }

    #[test]
    fn suggestions() {
        assert_eq!(suggest("postion", &["type", "position"]), Some("position"));
        assert_eq!(suggest("BaseColour", &["base_colour"]), Some("base_colour"));
        assert_eq!(suggest("zzzzzz", &["type", "position"]), None);
        assert_eq!(
            suggest("colour", &["type", "light_colour"]),
            Some("light_colour")
        );
        // Two keys contain it: no guess.
        assert_eq!(suggest("colour", &["base_colour", "spec_colour"]), None);
        assert_eq!(suggest("pos", &["position"]), None);
        assert_eq!(
            suggest("Widht", &["Height", "Width", "Depth"]),
            Some("Width")
        );
    }

    #[test]
    fn aliases() {
        assert_eq!(lighting("Diffuse-Wrap"), Some(LightingModel::HalfLambert));
        assert_eq!(lighting("blinn_phong"), Some(LightingModel::BlinnPhong));
        assert_eq!(light_type("SPOT"), Some(LightType::Spotlight));
        assert_eq!(shape("Tea Pot"), Some(Shape::Teapot));
        assert_eq!(falloff("Inverse_Linear"), Some(Falloff::InverseLinear));
        assert_eq!(shading("GOURAUD"), Some(ShadingModel::Gouraud));
    }
}
