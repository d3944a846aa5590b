//! The Expression-Unit model of mien: emotion space, fuzzy memberships, rules
//! and their evaluation into channels, regions and frames.
//!
//! Pure and I/O-free: rule files are parsed from text the caller has read.
//!
//! ```
//! use mien_core::{Action, EmotionPoint, RuleSet};
//!
//! let rules = RuleSet::arya2009();
//! let mut eval = rules.new_evaluation();
//! rules.evaluate(EmotionPoint::new(55.0, 33.3, 6.18), &mut eval);
//! assert!((eval.action(Action::OpenCloseJaw) - -34.0).abs() < 1e-9);
//! ```

mod action;
mod aggregation;
mod blend;
mod builtin_rules;
mod channel;
mod cholesky;
mod dimension;
mod emotion;
mod evaluation;
mod fit;
mod fit_targets;
mod format_version;
mod frame;
mod frame_count;
mod label;
mod layer_mix;
pub mod limits;
mod lip_aperture;
mod located_error;
mod membership;
pub mod quote;
mod region;
pub mod ron_text;
mod rule;
mod rule_file;
mod rule_file_writer;
mod rule_set;
mod viseme;

pub use action::{Action, Target};
pub use aggregation::Aggregation;
pub use blend::{BlendError, BlendMode, EmotionState};
pub use builtin_rules::{
    BUILTIN_RULE_SETS, DEFAULT_RULE_SET, PERCEPTUAL_BASE_RON, PERCEPTUAL_RON,
    PERCEPTUAL_TARGETS_RON, names_builtin_rule_set,
};
pub use channel::{Channel, ChannelInfo, UnknownChannel};
pub use dimension::{Dimension, EmotionPoint};
pub use emotion::{Emotion, EmotionMix, MixError, point_of_percents};
pub use evaluation::Evaluation;
pub use fit::{ChannelFit, ChannelTotals, DEFAULT_RIDGE, Fit, FitError, fit, fit_header};
pub use fit_targets::{Others, TargetRow, TargetsError, targets_from_csv, targets_from_ron};
pub use format_version::{FORMAT_VERSION, FormatVersion};
pub use frame::Frame;
pub use frame_count::{checked_frame_count, frame_count};
pub use label::{Comparison, Label};
pub use layer_mix::{DEFAULT_MIX_RON, LayerGains, MixMode, MixRules};
pub use lip_aperture::{bottom_lip_to_close, lip_aperture, lip_seal};
pub use located_error::LocatedError;
pub use membership::{Magnitude, MembershipError, MembershipSet, Shape, ShapeError};
pub use quote::{escape_control, quote_token, seconds};
pub use region::{Region, RegionSet, UnknownRegion};
pub use rule::{Rule, RuleInput};
pub use rule_file::{ARYA2009_RON, RULE_FILE_VERSION};
pub use rule_file_writer::format_nominal;
pub use rule_set::{Face, RuleSet};
pub use viseme::{UnknownViseme, Viseme};
