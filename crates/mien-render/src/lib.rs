//! The wgpu renderer for mien faces: headless offscreen rendering of a glTF
//! face with its morph targets applied on the GPU (or the CPU where the adapter
//! cannot), in a lit `realistic` style or an illustration-like `drawing` style,
//! read back as deterministic PNGs.
//!
//! A [`Renderer`] owns one device and queue for many frames; a face is loaded
//! onto it once as a [`FaceScene`] for its [`RigBinding`](mien_rig::RigBinding),
//! then every frame is a weight buffer (or a [`Frame`](mien_core::Frame)) and a
//! [`View`]. The face is turned upright and facing the camera whatever axes
//! its file uses (from its targets' regions, a head bone or node transforms),
//! and the camera frames a portrait of the head whose meshes carry the driven
//! face targets (not the neck or a body below it), seen from the front, the
//! character's left on the image's right, or from an [`Orbit`].
//!
//! ```no_run
//! use mien_core::{Channel, Frame};
//! use mien_rig::{Face, RigBinding};
//! use mien_render::{RenderOptions, Renderer, Style, View};
//!
//! let face = Face::open("assets/faces/head.glb".as_ref())?;
//! let binding = RigBinding::automatic(&face)?;
//! let renderer = Renderer::new(&RenderOptions::default())?;
//! let scene = renderer.load(&face, &binding)?;
//! let mut frame = Frame::NEUTRAL;
//! frame[Channel::LowerRaiseMouthCornerLeft] = 80.0;
//! let image = renderer.render_frame(&scene, &frame, &View::square(Style::Drawing, 512))?;
//! image.save_png("smile.png".as_ref())?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod backend;
mod camera;
mod contact_sheet;
mod error;
mod eye_turn;
mod geometry;
mod image;
mod label;
mod looks;
mod math;
mod morph;
mod orientation;
mod pipelines;
mod plain_glb;
mod renderer;
mod scene;
mod style;

pub use backend::{AdapterSummary, BACKEND_ENV, Backend};
pub use camera::{Orbit, ParseOrbitError};
pub use contact_sheet::contact_sheet;
pub use error::RenderError;
pub use eye_turn::{eye_turns, gaze_weights};
pub use image::Image;
pub use looks::{Looks, StyleLook};
pub use math::Bounds;
pub use pipelines::MorphPath;
pub use plain_glb::plain_glb;
pub use renderer::{MorphChoice, RenderOptions, Renderer};
pub use scene::{FaceScene, PixelRect};
pub use style::{ParseStyleError, Style, View};
