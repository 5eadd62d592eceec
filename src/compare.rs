//! `compare`: one scene under several models, as a contact sheet
//! (placeholder until implemented).

use crate::error::Result;
use crate::render::{render, Image, RenderOptions};
use crate::scene::Scene;

/// Which models a contact sheet varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CompareBy {
    /// The four lighting models.
    Lighting,
    /// The three shading models.
    Shading,
    /// All twelve combinations.
    Both,
}

/// Renders the contact sheet; `options` gives the size of each panel.
pub fn compare(scene: &Scene, options: &RenderOptions, by: CompareBy) -> Result<Image> {
    let _ = by;
    render(scene, options)
}
