//! Speech motion: a viseme track sampled at any time into mouth channels and viseme weights.

use mien_core::{Frame, Viseme};

use super::dominance::{falloff, hold_weight};
use super::guarantees::{apply_closure, apply_labiodental};
use super::params::{CoarticulationParams, Group, SPEECH_CHANNELS};
use crate::VisemeTrack;

/// How long the silence padding on either side of a clip lasts (seconds); longer than any reach.
const PADDING_S: f64 = 2.0;

/// The channel groups, in the order of [`Group`]'s discriminants.
const GROUPS: [Group; 4] = [Group::Jaw, Group::Lips, Group::Protrusion, Group::Corners];

/// One segment the model blends.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    start_s: f64,
    end_s: f64,
    viseme: Viseme,
}

/// Which contact a hold makes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ContactKind {
    Closure,
    Labiodental,
}

/// A span during which a contact is held.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Hold {
    start_s: f64,
    end_s: f64,
    kind: ContactKind,
}

/// How strongly the articulatory contacts apply at a sampled time (0..1 each).
///
/// A mixer that puts other layers over speech uses them to keep the contacts:
/// at 1 the lips must meet (closure) or the lower lip touch the teeth.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Contacts {
    /// Bilabial closure (p, b, m).
    pub closure: f64,
    /// Labiodental contact (f, v).
    pub labiodental: f64,
}

/// The mouth motion of one clip: built once from a viseme track, sampled at any
/// `t` in any order, deterministically and without allocating.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeechMotion {
    params: CoarticulationParams,
    segments: Vec<Segment>,
    holds: Vec<Hold>,
    anticipation_s: f64,
    carryover_s: f64,
    longest_hold_s: f64,
    duration_s: f64,
}

impl SpeechMotion {
    /// The motion of `track` under `params`.
    pub fn new(track: &VisemeTrack, params: &CoarticulationParams) -> SpeechMotion {
        let duration_s = track.duration_s();
        let mut segments = Vec::with_capacity(track.cues().len() + 2);
        segments.push(Segment {
            start_s: -PADDING_S,
            end_s: 0.0,
            viseme: Viseme::Sil,
        });
        for cue in track.cues() {
            segments.push(Segment {
                start_s: cue.start_s,
                end_s: cue.end_s,
                viseme: cue.viseme,
            });
        }
        segments.push(Segment {
            start_s: duration_s,
            end_s: duration_s + PADDING_S,
            viseme: Viseme::Sil,
        });
        let mut holds = Vec::new();
        for cue in track.cues() {
            let (kind, rule) = if params.closure.visemes.contains(&cue.viseme) {
                (ContactKind::Closure, &params.closure)
            } else if params.labiodental.visemes.contains(&cue.viseme) {
                (ContactKind::Labiodental, &params.labiodental)
            } else {
                continue;
            };
            let (mut start_s, mut end_s) = (cue.start_s, cue.end_s);
            if end_s - start_s < rule.min_hold_s {
                let mid = (start_s + end_s) / 2.0;
                start_s = mid - rule.min_hold_s / 2.0;
                end_s = mid + rule.min_hold_s / 2.0;
            }
            holds.push(Hold {
                start_s,
                end_s,
                kind,
            });
        }
        // Widened holds may start before an earlier one; keep them ordered by start.
        holds.sort_by(|a, b| a.start_s.total_cmp(&b.start_s));
        let (anticipation_s, carryover_s) = params.reach();
        let longest_hold_s = holds
            .iter()
            .map(|h| h.end_s - h.start_s)
            .fold(0.0, f64::max);
        SpeechMotion {
            params: params.clone(),
            segments,
            holds,
            anticipation_s,
            carryover_s,
            longest_hold_s,
            duration_s,
        }
    }

    /// The clip's length in seconds.
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// The parameters the motion was built with.
    pub fn params(&self) -> &CoarticulationParams {
        &self.params
    }

    /// Enforces the contacts of a sample on the final face, so the lips meet on
    /// p/b/m and the lower lip reaches the teeth on f/v whatever else moved the mouth.
    ///
    /// This is the one place contacts are enforced, and it runs once per face, on
    /// the face that is output: after mixing when other layers go over speech (a
    /// smile, a surprised jaw the speech layer cannot know), or on the speech frame
    /// itself when speech is all there is ([`SpeechMotion::sample`]). Running it
    /// twice would pull a face in a contact's ramp twice as far and reweight its
    /// visemes twice, so the layer a mixer takes ([`SpeechMotion::sample_layer`]) has
    /// no contacts applied.
    /// The viseme weights follow: the contact's viseme (the first of its rule's list)
    /// takes the contact's share of the weights.
    pub fn enforce_contacts(&self, contacts: Contacts, frame: &mut Frame) {
        apply_labiodental(frame, &self.params.labiodental, contacts.labiodental);
        apply_closure(frame, &self.params.closure, contacts.closure);
        for (w, rule) in [
            (contacts.labiodental, &self.params.labiodental),
            (contacts.closure, &self.params.closure),
        ] {
            if let Some(viseme) = rule.visemes.first()
                && w > 0.0
            {
                for v in &mut frame.visemes {
                    *v *= 1.0 - w;
                }
                frame.visemes[viseme.index()] += w;
            }
        }
    }

    /// The speech-only face at time `t`: [`SpeechMotion::sample_layer`] with its
    /// contacts enforced ([`SpeechMotion::enforce_contacts`]). Returns how strongly
    /// the contacts apply.
    pub fn sample(&self, t: f64, frame: &mut Frame) -> Contacts {
        let contacts = self.sample_layer(t, frame);
        self.enforce_contacts(contacts, frame);
        contacts
    }

    /// Writes the speech layer at time `t` into `frame` (the speech channels,
    /// [`SPEECH_CHANNELS`], and the 15 viseme weights, leaving its other channels as
    /// they are) and returns how strongly the contacts apply, without applying them:
    /// a mixer puts other layers over this and then enforces the contacts once on
    /// the mixed face. Before 0 and after the clip the mouth is at rest.
    pub fn sample_layer(&self, t: f64, frame: &mut Frame) -> Contacts {
        let mut numerator = [0.0; SPEECH_CHANNELS.len()];
        let mut denominator = [0.0; 4];
        let mut visemes = [0.0; Viseme::COUNT];
        let first = self
            .segments
            .partition_point(|s| s.end_s + self.carryover_s < t);
        for s in &self.segments[first..] {
            if s.start_s - self.anticipation_s > t {
                break;
            }
            let dominance = &self.params.dominance[s.viseme.index()];
            let pull_of = |group: Group| {
                if t < s.start_s {
                    falloff(s.start_s - t, dominance.anticipation(group))
                } else {
                    falloff(t - s.end_s, dominance.carryover_s)
                }
            };
            let pulls = GROUPS.map(pull_of);
            if pulls.iter().all(|p| *p <= 0.0) {
                continue;
            }
            let target = &self.params.targets[s.viseme.index()];
            for (g, group) in GROUPS.into_iter().enumerate() {
                denominator[g] += pulls[g] * dominance.weight(group);
            }
            for (i, group) in Group::OF_CHANNEL.into_iter().enumerate() {
                numerator[i] += pulls[group as usize] * dominance.weight(group) * target[i];
            }
            visemes[s.viseme.index()] += pulls[Group::Jaw as usize] * dominance.mean_weight();
        }
        for (i, channel) in SPEECH_CHANNELS.into_iter().enumerate() {
            let d = denominator[Group::OF_CHANNEL[i] as usize];
            frame[channel] = if d > 0.0 { numerator[i] / d } else { 0.0 };
        }
        let total: f64 = visemes.iter().sum();
        if total > 0.0 {
            for w in &mut visemes {
                *w /= total;
            }
        } else {
            visemes[Viseme::Sil.index()] = 1.0;
        }

        let mut contacts = Contacts::default();
        let ramp = self
            .params
            .closure
            .ramp_s
            .max(self.params.labiodental.ramp_s);
        let first = self.holds.partition_point(|h| h.start_s - ramp <= t);
        for h in self.holds[..first].iter().rev() {
            if h.start_s + self.longest_hold_s + ramp < t {
                break;
            }
            let (rule, weight) = match h.kind {
                ContactKind::Closure => (&self.params.closure, &mut contacts.closure),
                ContactKind::Labiodental => (&self.params.labiodental, &mut contacts.labiodental),
            };
            *weight = weight.max(hold_weight(t, h.start_s, h.end_s, rule.ramp_s));
        }
        frame.visemes = visemes;
        contacts
    }
}

#[cfg(test)]
mod tests;
