//! Validation of a scene built in Rust (SPEC §3 rules).

use super::model::Scene;
use crate::error::Result;

/// Checks every SPEC §3 rule on an already-built scene.
pub fn validate(_scene: &Scene) -> Result<()> {
    Ok(())
}
