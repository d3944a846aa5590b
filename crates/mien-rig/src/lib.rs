//! Faces for mien: glTF faces and their morph targets, rig maps from channels
//! and visemes to a face's targets, and baked glTF animations.
//!
//! Three steps, each its own value: [`Face`] loads a `.glb` or `.gltf`;
//! [`RigBinding`] resolves rig maps against the face's target names once; its
//! [`weights`](RigBinding::weights) turns a [`Frame`](mien_core::Frame) into
//! morph weights in a caller-owned buffer; [`bake`] writes frames as a glTF
//! animation appended to the face.
//!
//! ```
//! use mien_core::{Channel, Frame};
//! use mien_rig::synthetic::{SyntheticFace, SyntheticMesh};
//! use mien_rig::{Face, RigBinding, bake};
//!
//! let glb = SyntheticFace::new(vec![SyntheticMesh::new("head", &["jawOpen", "mouthSmile_L"])]).to_glb();
//! let face = Face::from_slice(&glb).unwrap();
//! let binding = RigBinding::automatic(&face).unwrap();
//! let mut frame = Frame::NEUTRAL;
//! frame[Channel::OpenCloseJaw] = -50.0; // the jaw open 50 %: jawOpen 0.5
//! let mut weights = vec![0.0; binding.weight_count()];
//! binding.weights(&frame, &mut weights).unwrap();
//! assert_eq!(weights, [0.5, 0.0]);
//! let baked = bake(&face, &binding, &[Frame::NEUTRAL, frame], 60.0, "greeting").unwrap();
//! assert!(baked.starts_with(b"glTF"));
//! ```

mod accessor;
mod arkit_weights;
mod bake;
mod binding;
mod buffer_writer;
mod container;
mod draco_primitive;
mod error;
mod export_a2f;
mod export_anim;
mod export_live_link;
mod export_vrma;
pub mod eye_bones;
mod face;
pub mod material;
mod meshopt_view;
pub mod model;
pub mod picture;
pub mod rewrite;
mod rig_map;
pub mod synthetic;
pub mod target_name;
pub mod vrm;
mod vrm_binding;

pub use arkit_weights::{ARKIT_SHAPES, ArkitWeights, EyeRotations};
pub use bake::{bake, bake_with_eyes};
pub use binding::{BoundMesh, BoundTarget, Drive, MapChoice, RigBinding, TargetStatus};
pub use buffer_writer::BufferWriter;
pub use container::write_glb;
pub use error::{BakeError, BindError, LoadError, WeightBufferError};
pub use export_a2f::write_a2f_json;
pub use export_anim::animation_only;
pub use export_live_link::{
    LIVE_LINK_ROTATIONS, LIVE_LINK_SHAPES, live_link_header, timecode, write_live_link_csv,
};
pub use export_vrma::write_vrma;
pub use face::{Face, FaceMesh, FaceNode, FacePrimitive, MorphTarget, SourceFormat};
pub use rig_map::{
    ARKIT52_RON, Input, MapEntry, OCULUS15_RON, Part, RIG_MAP_VERSION, RPM_RON, RigMap, Side,
    VRM_RON, VROID_RON,
};
pub use vrm_binding::{BoundExpression, ExpressionStatus};
