//! The renderer's errors: every way making a device, loading a face or
//! rendering a frame can fail, as values.

use thiserror::Error;

/// Something the renderer could not do.
#[derive(Debug, Error)]
pub enum RenderError {
    /// No graphics adapter answered for the backends asked for.
    #[error(
        "no graphics adapter for {backends}: install a GPU driver, or for software rendering \
         Mesa's llvmpipe (Debian/Ubuntu: `apt-get install libegl1 libgl1-mesa-dri` for GL, \
         `apt-get install mesa-vulkan-drivers` for Vulkan); choose the backend with \
         MIEN_RENDER_BACKEND=gl|vulkan|auto"
    )]
    NoAdapter {
        /// The backends that were tried.
        backends: String,
    },
    /// The backend name (from an option or `MIEN_RENDER_BACKEND`) is not one mien knows.
    #[error("unknown render backend `{0}`: expected auto, gl, vulkan, metal or dx12")]
    UnknownBackend(String),
    /// GPU morphing was demanded but the adapter cannot read storage buffers in
    /// the vertex stage.
    #[error(
        "the adapter {adapter} cannot read storage buffers in the vertex stage, so morph \
         targets cannot be applied on the GPU; use the CPU morph path"
    )]
    GpuMorphUnsupported {
        /// The adapter's name.
        adapter: String,
    },
    /// The adapter refused the device mien asked for.
    #[error("the adapter {adapter} refused a device: {reason}")]
    Device {
        /// The adapter's name.
        adapter: String,
        /// What it said.
        reason: String,
    },
    /// The face has no triangles to draw.
    #[error("the face has no triangle meshes to draw")]
    NothingToDraw,
    /// The rig binding was made for another face.
    #[error("the rig binding does not fit this face: {0}")]
    BindingMismatch(String),
    /// The weight buffer has the wrong length for the face's binding.
    #[error("the weight buffer holds {given} values but the face's binding has {expected}")]
    WeightCount {
        /// The binding's weight count.
        expected: usize,
        /// The buffer's length.
        given: usize,
    },
    /// The requested image size is zero or beyond what the adapter can render.
    #[error("cannot render {width}×{height}: sizes must be 1..={max} on this adapter")]
    Size {
        /// The width asked for.
        width: u32,
        /// The height asked for.
        height: u32,
        /// The largest side the adapter allows.
        max: u32,
    },
    /// The GPU reported an error while building or running work.
    #[error("the GPU reported an error while {during}: {message}")]
    Gpu {
        /// What the renderer was doing.
        during: &'static str,
        /// The GPU's message.
        message: String,
    },
    /// Reading the rendered image back from the GPU failed.
    #[error("cannot read the rendered image back: {0}")]
    Readback(String),
    /// Reading or writing a file failed.
    #[error("{0}")]
    Io(String),
    /// The PNG encoder failed.
    #[error("cannot encode the PNG: {0}")]
    Png(String),
    /// A contact sheet was asked for with nothing to put on it, or images of different sizes.
    #[error("cannot make a contact sheet: {0}")]
    ContactSheet(String),
}
