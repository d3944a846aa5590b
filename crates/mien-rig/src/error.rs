//! The errors of loading faces, reading rig maps, binding and baking.

/// A face file that could not be loaded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LoadError {
    /// The bytes are neither a `.glb` nor glTF JSON.
    #[error("not a glTF file (expected a .glb or a .gltf JSON document)")]
    NotGltf,
    /// The file ends before its own lengths say it should.
    #[error("truncated glTF file: {0}")]
    Truncated(String),
    /// The document is not valid glTF 2.0.
    #[error("invalid glTF: {0}")]
    Invalid(String),
    /// The document is valid but uses a feature mien cannot read.
    #[error("unsupported glTF: {0}")]
    Unsupported(String),
    /// `extensionsRequired` names an extension mien cannot read.
    #[error(
        "the file requires the glTF extension `{0}`, which mien cannot read (export the face without it: mien reads Draco and meshopt compression and quantization)"
    )]
    RequiredExtension(String),
    /// A buffer's data could not be reached.
    #[error("buffer {index} (`{uri}`): {reason}")]
    Buffer {
        /// The buffer's index.
        index: usize,
        /// The buffer's URI as the file spells it.
        uri: String,
        /// Why its bytes could not be had.
        reason: String,
    },
    /// The file could not be read from disk (the message names it).
    #[error("{0}")]
    Io(String),
    /// No mesh of the file has morph targets, so there is nothing to drive.
    #[error(
        "the file has no morph targets (blend shapes); mien drives faces through their morph targets"
    )]
    NoMorphTargets,
}

/// Binding a face to rig maps found nothing to drive.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}", bind_message(self))]
pub struct BindError {
    /// The maps that were tried, comma-separated.
    pub maps: String,
    /// Some of the face's target names, for the message.
    pub targets: String,
    /// The targets the maps match but that rest, each with why (`Fcl_MTH_A: only
    /// subtractions in mine would move it`); empty where the maps match none.
    pub resting: Vec<String>,
}

/// What [`BindError`] says: that the maps match nothing, or that all they match rests.
fn bind_message(e: &BindError) -> String {
    let plural = if e.maps.contains(',') { "s" } else { "" };
    let what = if e.resting.is_empty() {
        format!(
            "no morph target of the face matches the rig map{plural} {}",
            e.maps
        )
    } else {
        format!(
            "every morph target the rig map{plural} {} match{} stays at rest ({})",
            e.maps,
            if plural.is_empty() { "es" } else { "" },
            e.resting.join("; ")
        )
    };
    format!(
        "{what} (its targets: {}); pass a rig map written for this face with --map",
        e.targets
    )
}

/// A frame buffer of the wrong size for a binding.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("the weight buffer holds {given} weights but the binding drives {expected}")]
pub struct WeightBufferError {
    /// The binding's [`weight_count`](crate::RigBinding::weight_count).
    pub expected: usize,
    /// The length of the buffer given.
    pub given: usize,
}

/// A bake that could not be written.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BakeError {
    /// There are no frames to bake.
    #[error("there are no frames to bake")]
    NoFrames,
    /// The frame rate is not a positive finite number.
    #[error("the frame rate {0} is not a positive number of frames per second")]
    FrameRate(f64),
    /// Frame times collapse at single precision (too many frames at too high a rate).
    #[error(
        "frames {0} and {1} fall on the same time at single precision; bake fewer frames or a lower frame rate"
    )]
    TimesCollide(usize, usize),
    /// The binding was made for another face.
    #[error("the binding was made for a face with other meshes")]
    ForeignBinding,
    /// The baked file would exceed glTF's 4 GiB limit.
    #[error("the baked file would exceed the 4 GiB a .glb can hold")]
    TooLarge,
}
