//! Name matching for scene files: case-insensitive keys, forgiving shape,
//! model and type names (SPEC §3), and "did you mean" hints.

use crate::scene::{Falloff, LightType, LightingModel, ShadingModel, Shape};

/// A name folded for comparison: lower case, without '-', '_' and spaces.
pub fn fold(name: &str) -> String {
    name.chars()
        .filter(|c| !matches!(c, '-' | '_' | ' '))
        .flat_map(char::to_lowercase)
        .collect()
}

/// Edit distance between two strings, by characters: insertions,
/// deletions, substitutions and swaps of two neighbours (`Widht` → `Width`)
/// each count one (optimal string alignment).
pub fn edit_distance(a: &str, b: &str) -> usize {
    strsim::osa_distance(a, b)
}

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

/// Lighting model names accepted in files, aliases included.
pub const LIGHTING_NAMES: &[&str] = &[
    "Lambert",
    "Diffuse",
    "Lambertian",
    "Half-Lambert",
    "Mod-Lambert",
    "Diffuse-Wrap",
    "Phong",
    "Blinn-Phong",
];

/// Parses a lighting model name, aliases included (SPEC §3).
pub fn lighting(name: &str) -> Option<LightingModel> {
    match fold(name).as_str() {
        "lambert" | "diffuse" | "lambertian" => Some(LightingModel::Lambert),
        "halflambert" | "modlambert" | "diffusewrap" => Some(LightingModel::HalfLambert),
        "phong" => Some(LightingModel::Phong),
        "blinnphong" => Some(LightingModel::BlinnPhong),
        _ => None,
    }
}

/// Shading model names accepted in files.
pub const SHADING_NAMES: &[&str] = &["Flat", "Gouraud", "Phong"];

/// Parses a shading model name.
pub fn shading(name: &str) -> Option<ShadingModel> {
    let f = fold(name);
    ShadingModel::ALL.into_iter().find(|m| m.name() == f)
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
