//! Coarticulation: a viseme track into smooth mouth-channel curves, with the
//! articulatory guarantees (lips close on p/b/m, the lower lip meets the teeth on f/v).

mod dominance;
mod fallback_mouth;
mod guarantees;
mod motion;
mod params;

pub use fallback_mouth::fallback_mouth;
pub use guarantees::lower_lip_at_teeth;
pub use motion::{Contacts, SpeechMotion};
pub use params::{
    COARTICULATION_RON, CoarticulationParams, ContactRule, Group, SPEECH_CHANNELS,
    VISEME_TARGETS_RON, VisemeDominance,
};
