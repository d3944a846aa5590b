//! The engine's live control: commands a game sends while the engine runs.

use crate::live::{DampeningChange, EmotionChange, LiveError};
use crate::timeline::{Timeline, Voice};

/// A command to a running engine, applied to its character between frames.
///
/// In real time a command applies at the clock's time when the engine takes it; offline,
/// at the time of the next frame not yet sampled.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    /// Move an emotion track to a new state ([`crate::Character::set_emotion`]).
    SetEmotion(EmotionChange),
    /// Start a voice line now ([`crate::Character::start_voice`]).
    StartVoice(Box<Voice>),
    /// Change a layer's dampening in some regions ([`crate::Character::set_dampening`]).
    SetDampening(DampeningChange),
    /// Stop at once: frames already sent stay in the channel.
    Stop,
}

/// A command the engine could not apply, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct RejectedCommand {
    /// The time the command was to apply at (seconds).
    pub at_s: f64,
    /// Why it was refused.
    pub error: LiveError,
}

/// What the engine does after a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Flow {
    /// Go on producing frames.
    Continue,
    /// Stop now.
    Stop,
}

/// Applies `command` to character `character` of `timeline` at `at_s`.
pub(super) fn apply(
    timeline: &mut Timeline,
    character: usize,
    at_s: f64,
    command: Command,
) -> Result<Flow, LiveError> {
    match command {
        Command::SetEmotion(change) => timeline.set_emotion(character, at_s, &change)?,
        Command::StartVoice(voice) => timeline.start_voice(character, at_s, *voice)?,
        Command::SetDampening(change) => timeline.set_dampening(character, at_s, &change)?,
        Command::Stop => return Ok(Flow::Stop),
    }
    Ok(Flow::Continue)
}
