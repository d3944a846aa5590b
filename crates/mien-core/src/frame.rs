//! Frames: one instant of a face, every channel and every viseme weight.

use std::ops::{Index, IndexMut};

use crate::{Channel, Viseme};

/// One instant of a face: a signed percentage per channel (-100..100, the
/// paper's sign conventions), the speech layer's weight per viseme (0..1), and
/// the expression layer's part of each channel.
///
/// A frame is a fixed-size value; the per-frame path fills caller-owned frames
/// and never allocates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Channel values, indexed by [`Channel::index`].
    pub channels: [f64; Channel::COUNT],
    /// Viseme weights, indexed by [`Viseme::index`].
    pub visemes: [f64; Viseme::COUNT],
    /// The expression layer's part of each channel, indexed like `channels`: what
    /// the layer mix gave it over the speech layer's (see
    /// [`MixRules::mix`](crate::MixRules::mix)). A face whose visemes carry speech
    /// shows its jaw and lips' expression from these, and speech through the
    /// visemes. An evaluated expression's frame holds its channels here too; a frame
    /// with no expression layer (a speech track's, or one made by hand) holds 0, and
    /// such a face then shows its jaw and lips through the visemes alone.
    pub expression: [f64; Channel::COUNT],
}

impl Frame {
    /// The neutral face: every channel 0, no viseme.
    pub const NEUTRAL: Frame = Frame {
        channels: [0.0; Channel::COUNT],
        visemes: [0.0; Viseme::COUNT],
        expression: [0.0; Channel::COUNT],
    };

    /// The weight of `viseme`.
    pub fn viseme(&self, viseme: Viseme) -> f64 {
        self.visemes[viseme.index()]
    }

    /// Sets every channel and viseme back to neutral.
    pub fn reset(&mut self) {
        *self = Frame::NEUTRAL;
    }

    /// The channels with their values, in frame order.
    pub fn iter(&self) -> impl Iterator<Item = (Channel, f64)> + '_ {
        Channel::ALL.into_iter().zip(self.channels.iter().copied())
    }
}

impl Default for Frame {
    fn default() -> Self {
        Frame::NEUTRAL
    }
}

impl Index<Channel> for Frame {
    type Output = f64;

    fn index(&self, channel: Channel) -> &f64 {
        &self.channels[channel.index()]
    }
}

impl IndexMut<Channel> for Frame {
    fn index_mut(&mut self, channel: Channel) -> &mut f64 {
        &mut self.channels[channel.index()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indexing_by_channel_reaches_the_array() {
        let mut frame = Frame::NEUTRAL;
        frame[Channel::SqueezeEyebrowLeft] = 21.5;
        assert_eq!(frame.channels[Channel::SqueezeEyebrowLeft.index()], 21.5);
        assert_eq!(frame.iter().filter(|(_, v)| *v != 0.0).count(), 1);
        frame.reset();
        assert_eq!(frame, Frame::NEUTRAL);
    }
}
