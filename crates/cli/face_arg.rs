//! The face a command drives: `--face`, the timeline character's own, or the shipped
//! head, which is embedded in the binary so that mien needs no source tree.

use std::path::{Path, PathBuf};

use mien_files::{FileAccess, shown};
use mien_rig::{Face, LoadError, RigBinding, RigMap};

use crate::error::CliError;
use crate::input_file;

/// The shipped head (`assets/faces/head.glb`), embedded.
pub const SHIPPED_HEAD_GLB: &[u8] = include_bytes!("../../assets/faces/head.glb");

/// How the shipped head is named in messages.
pub const SHIPPED_HEAD_NAME: &str = "the shipped head (assets/faces/head.glb)";

/// Where a face came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FaceSource {
    /// The head embedded in the binary.
    Shipped,
    /// A file.
    File(PathBuf),
}

impl FaceSource {
    /// The face's name in messages.
    pub fn label(&self) -> String {
        match self {
            FaceSource::Shipped => SHIPPED_HEAD_NAME.to_owned(),
            FaceSource::File(path) => shown(path),
        }
    }
}

/// A loaded face and its binding to the rig maps.
pub struct BoundFace {
    /// Where the face came from.
    pub source: FaceSource,
    /// The face.
    pub face: Face,
    /// Its binding.
    pub binding: RigBinding,
    /// How a bake turns its eye bones, found the first time a bake asks.
    eye_turns: std::sync::OnceLock<Vec<mien_rig::eye_bones::EyeTurn>>,
}

impl BoundFace {
    /// How a bake turns the face's eye bones (none where no bone turns an eye): laid
    /// out once, on the first bake, as the renderer lays the face out. Where the face
    /// cannot be laid out, its rendering says why; a bake then turns no eye.
    pub fn eye_turns(&self) -> &[mien_rig::eye_bones::EyeTurn] {
        self.eye_turns
            .get_or_init(|| mien_render::eye_turns(&self.face, &self.binding).unwrap_or_default())
    }
}

/// Loads `explicit`, else `from_timeline`, else the shipped head, and binds it to the
/// rig maps `maps` (the shipped ones when there are none); warnings go to standard error.
pub fn load(
    explicit: Option<&Path>,
    from_timeline: Option<&Path>,
    maps: &[PathBuf],
    access: &FileAccess,
) -> Result<BoundFace, CliError> {
    let source = explicit
        .or(from_timeline)
        .map_or(FaceSource::Shipped, |p| FaceSource::File(p.to_path_buf()));
    let face = load_face(&source, access)?;
    let binding = bind(&face, &source, maps, access)?;
    Ok(BoundFace {
        source,
        face,
        binding,
        eye_turns: std::sync::OnceLock::new(),
    })
}

/// Loads and binds the face of `character`: `face` (the command line's) else the
/// character's own else the shipped head, driven by `maps` (the command line's) else the
/// character's `map` else the shipped maps.
pub fn load_for(
    character: &mien_timeline::Character,
    face: Option<&Path>,
    maps: &[PathBuf],
    access: &FileAccess,
) -> Result<BoundFace, CliError> {
    let timeline_map: Vec<PathBuf> = character.map.iter().cloned().collect();
    let maps = if maps.is_empty() { &timeline_map } else { maps };
    load(face, character.face.as_deref(), maps, access).map_err(|e| {
        CliError::input(format!(
            "character {}: {e}",
            mien_core::quote_token(&character.name)
        ))
    })
}

/// Loads the face of `source`; every problem is bad input.
pub fn load_face(source: &FaceSource, access: &FileAccess) -> Result<Face, CliError> {
    let face = match source {
        FaceSource::Shipped => Face::from_slice(SHIPPED_HEAD_GLB),
        FaceSource::File(path) => Face::open_with(path, access),
    }
    .map_err(|e| match e {
        // The file access's message names the file already.
        LoadError::Io(message) => CliError::input(message),
        other => CliError::input(format!("{}: {other}", source.label())),
    })?;
    for w in face.warnings() {
        eprintln!("mien: warning: {}: {w}", source.label());
    }
    Ok(face)
}

/// Binds `face` to the maps in `maps`, or to the shipped maps when there are none.
pub fn bind(
    face: &Face,
    source: &FaceSource,
    maps: &[PathBuf],
    access: &FileAccess,
) -> Result<RigBinding, CliError> {
    let binding = if maps.is_empty() {
        RigBinding::automatic(face)
    } else {
        let mut loaded = Vec::new();
        for map in maps {
            let text = input_file::read_text(access, map, "the rig map")?;
            loaded.push(RigMap::from_ron(&shown(map), &text).map_err(CliError::input)?);
        }
        RigBinding::with_maps(face, &loaded)
    };
    let binding = binding.map_err(|e| CliError::input(format!("{}: {e}", source.label())))?;
    for w in binding.warnings() {
        eprintln!("mien: warning: {}: {w}", source.label());
    }
    for n in binding.notes() {
        eprintln!("mien: note: {}: {n}", source.label());
    }
    Ok(binding)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_head_is_the_shipped_file() {
        let on_disk =
            std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/faces/head.glb"))
                .unwrap();
        assert_eq!(SHIPPED_HEAD_GLB, on_disk.as_slice());
        let bound = load(None, None, &[], &FileAccess::unrestricted()).unwrap();
        assert_eq!(bound.source, FaceSource::Shipped);
        assert!(bound.binding.weight_count() > 0);
    }
}
