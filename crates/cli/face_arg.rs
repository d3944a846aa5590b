//! The face a command drives: `--face`, the timeline character's own, or the shipped head.

use std::path::{Path, PathBuf};

use mien_rig::{Face, RigBinding};

use crate::error::CliError;

/// The shipped head, relative to the repository root.
pub const SHIPPED_HEAD: &str = "assets/faces/head.glb";

/// A loaded face and its binding to the rig maps.
pub struct BoundFace {
    /// Where the face came from.
    pub path: PathBuf,
    /// The face.
    pub face: Face,
    /// Its binding.
    pub binding: RigBinding,
}

/// The shipped head: beside the current folder (a checkout) or in the source tree mien was built from.
fn shipped_head() -> PathBuf {
    let local = PathBuf::from(SHIPPED_HEAD);
    if local.is_file() {
        local
    } else {
        Path::new(env!("CARGO_MANIFEST_DIR")).join(SHIPPED_HEAD)
    }
}

/// Loads `explicit`, else `from_timeline`, else the shipped head, and binds it; the
/// binding's warnings go to standard error.
pub fn load(explicit: Option<&Path>, from_timeline: Option<&Path>) -> Result<BoundFace, CliError> {
    let path = explicit
        .map(Path::to_path_buf)
        .or_else(|| from_timeline.map(Path::to_path_buf))
        .unwrap_or_else(shipped_head);
    let face =
        Face::open(&path).map_err(|e| CliError::input(format!("{}: {e}", path.display())))?;
    for w in face.warnings() {
        eprintln!("mien: warning: {}: {w}", path.display());
    }
    let binding = RigBinding::automatic(&face)
        .map_err(|e| CliError::input(format!("{}: {e}", path.display())))?;
    for w in binding.warnings() {
        eprintln!("mien: warning: {}: {w}", path.display());
    }
    Ok(BoundFace {
        path,
        face,
        binding,
    })
}
