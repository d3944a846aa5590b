//! Sampling a character at any time: tracks in emotion space, EU evaluation, the
//! speech layer, dampening and the mix, into a caller-owned frame.

use mien_core::{
    BlendMode, Channel, EmotionPoint, Evaluation, Frame, LayerGains, Region, RegionSet, Viseme,
    lip_aperture,
};
use mien_speech::Contacts;

use crate::document::Layer;
use crate::gaze::GazeSample;
use crate::timeline::{Character, Timeline};

/// One sampled frame of a character.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SampledFrame {
    /// The time sampled (seconds).
    pub time_s: f64,
    /// The mixed face: channels and viseme weights.
    pub frame: Frame,
    /// The opening between the lips in the mixed face (percent).
    pub lip_aperture: f64,
    /// How strongly the speech contacts applied.
    pub contacts: Contacts,
}

/// The buffers and cursors for sampling one character; make it once, sample many times.
///
/// Sampling does not allocate. Results do not depend on the order of the times
/// sampled: the cursors only speed up sequential playback.
#[derive(Debug, Clone)]
pub struct Sampler {
    evaluations: Vec<Evaluation>,
    values: Vec<f64>,
    track_cursors: Vec<usize>,
    envelope_cursors: Vec<usize>,
    expression: Frame,
    speech: Frame,
    gaze: GazeSample,
}

impl Sampler {
    /// A sampler sized for `character` of `timeline`.
    pub fn new(timeline: &Timeline, character: &Character) -> Sampler {
        let width = character
            .tracks
            .iter()
            .map(|t| t.curve.width())
            .max()
            .unwrap_or(3)
            .max(3);
        Sampler {
            evaluations: character
                .tracks
                .iter()
                .map(|_| timeline.rules.new_evaluation())
                .collect(),
            values: vec![0.0; width],
            track_cursors: vec![0; character.tracks.len()],
            envelope_cursors: vec![0; character.envelopes.len()],
            expression: Frame::NEUTRAL,
            speech: Frame::NEUTRAL,
            gaze: GazeSample::AT_VIEWER,
        }
    }

    /// Each track's evaluation at the last sampled time: its point, memberships and
    /// the strength of every rule.
    pub fn evaluations(&self) -> &[Evaluation] {
        &self.evaluations
    }

    /// The expression layer at the last sampled time, before dampening and mixing.
    pub fn expression(&self) -> &Frame {
        &self.expression
    }

    /// The speech layer at the last sampled time, before dampening and mixing, and
    /// before its contacts are enforced (they are enforced on the mixed face).
    pub fn speech(&self) -> &Frame {
        &self.speech
    }

    /// The eyes at the last sampled time: on the gaze track's target or not, and the
    /// key in force (looking straight at the viewer for a character without a track).
    pub fn gaze(&self) -> &GazeSample {
        &self.gaze
    }

    /// Samples `character` at `t` into `out`.
    ///
    /// The speech contacts (lips closed on p/b/m, lower lip at the teeth on f/v) are
    /// enforced here, once, on the mixed face and nowhere before: the speech layer
    /// cannot know the jaw an expression opens, so only the mixed face can be made
    /// to meet them, and enforcing them on the layer as well would pull a face in a
    /// contact's ramp, and reweight its visemes, twice.
    pub fn sample(
        &mut self,
        timeline: &Timeline,
        character: &Character,
        t: f64,
        out: &mut SampledFrame,
    ) {
        self.ensure_size(timeline, character);
        // Tracks: interpolate in emotion space, evaluate the Expression Units there.
        for (i, track) in character.tracks.iter().enumerate() {
            let values = &mut self.values[..track.curve.width()];
            track.curve.sample(t, &mut self.track_cursors[i], values);
            let eval = &mut self.evaluations[i];
            match timeline.blend {
                BlendMode::Eu => timeline
                    .rules
                    .evaluate(EmotionPoint::new(values[0], values[1], values[2]), eval),
                BlendMode::Average => timeline.rules.average_percents(values, eval),
            }
        }
        // The expression layer: each channel from the last track covering its region.
        let owners = Region::ALL.map(|region| {
            character
                .tracks
                .iter()
                .rposition(|t| t.regions.contains(region))
        });
        self.expression = Frame::NEUTRAL;
        for channel in Channel::ALL {
            if let Some(i) = owners[channel.region().index()] {
                self.expression.channels[channel.index()] =
                    self.evaluations[i].frame.channels[channel.index()];
            }
        }
        // The gaze track, on the expression layer: the eyes, the lids following them, blinks.
        if let Some(gaze) = &character.gaze {
            self.gaze = gaze.sample(t);
            gaze.apply(&self.gaze, &mut self.expression);
        } else {
            self.gaze = GazeSample::AT_VIEWER;
        }
        // The speech layer: the voice clip playing at t.
        self.speech = Frame::NEUTRAL;
        self.speech.visemes[Viseme::Sil.index()] = 1.0;
        let mut contacts = Contacts::default();
        let mut gains = LayerGains::NONE;
        let voice = character.voices.iter().rev().find(|v| v.start_s <= t);
        if let Some(voice) = voice {
            contacts = voice
                .motion
                .sample_layer(t - voice.start_s, &mut self.speech);
            for region in RegionSet::MOUTH.iter() {
                gains.speech[region.index()] = voice.gain;
            }
        }
        // Dampening envelopes: gains on the same layer and region multiply.
        let mut gain = [0.0];
        for (i, envelope) in character.envelopes.iter().enumerate() {
            envelope
                .curve
                .sample(t, &mut self.envelope_cursors[i], &mut gain);
            for region in envelope.regions.iter() {
                if envelope.layer != Layer::Expression {
                    gains.speech[region.index()] *= gain[0];
                }
                if envelope.layer != Layer::Speech {
                    gains.expression[region.index()] *= gain[0];
                }
            }
        }
        timeline
            .mix
            .mix(&self.expression, &self.speech, &gains, &mut out.frame);
        if let Some(voice) = voice {
            let scale = timeline
                .mix
                .contact_scale(gains.speech[Region::Lips.index()]);
            let scaled = Contacts {
                closure: contacts.closure * scale,
                labiodental: contacts.labiodental * scale,
            };
            voice.motion.enforce_contacts(scaled, &mut out.frame);
        }
        out.time_s = t;
        out.contacts = contacts;
        out.lip_aperture = lip_aperture(&out.frame);
    }

    /// Resizes the buffers when the character has changed (live control); a no-op otherwise.
    fn ensure_size(&mut self, timeline: &Timeline, character: &Character) {
        if self.evaluations.len() != character.tracks.len()
            || self.envelope_cursors.len() != character.envelopes.len()
        {
            *self = Sampler::new(timeline, character);
        }
        let width = character
            .tracks
            .iter()
            .map(|t| t.curve.width())
            .max()
            .unwrap_or(3);
        if self.values.len() < width {
            self.values.resize(width, 0.0);
        }
    }
}

#[cfg(test)]
mod tests;
