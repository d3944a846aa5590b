//! The paper's facial actions and the targets a rule can set.

use std::fmt;

use crate::Channel;

/// One of the paper's nine side-less facial actions; each drives one or more channels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Action {
    /// The jaw; negative opens.
    OpenCloseJaw,
    /// The top lip's middle; positive raises.
    LowerRaiseTopLip,
    /// The bottom lip's middle; positive raises.
    LowerRaiseBottomLip,
    /// Both mouth corners; positive stretches.
    StretchMouthCorner,
    /// Both mouth corners; positive raises (smile).
    LowerRaiseMouthCorner,
    /// Both upper lids; positive closes.
    CloseEyelidTop,
    /// Both lower lids; positive closes.
    CloseEyelidBottom,
    /// Both brows, inner, middle and outer alike; positive raises.
    LowerRaiseEyebrow,
    /// Both brows; positive squeezes (frown).
    SqueezeEyebrow,
}

impl Action {
    /// The number of actions.
    pub const COUNT: usize = 9;

    /// Every action, in the paper's order.
    pub const ALL: [Action; Action::COUNT] = [
        Action::OpenCloseJaw,
        Action::LowerRaiseTopLip,
        Action::LowerRaiseBottomLip,
        Action::StretchMouthCorner,
        Action::LowerRaiseMouthCorner,
        Action::CloseEyelidTop,
        Action::CloseEyelidBottom,
        Action::LowerRaiseEyebrow,
        Action::SqueezeEyebrow,
    ];

    /// The paper's name of the action (`LowerRaiseMouthCorner`).
    pub const fn name(self) -> &'static str {
        match self {
            Action::OpenCloseJaw => "OpenCloseJaw",
            Action::LowerRaiseTopLip => "LowerRaiseTopLip",
            Action::LowerRaiseBottomLip => "LowerRaiseBottomLip",
            Action::StretchMouthCorner => "StretchMouthCorner",
            Action::LowerRaiseMouthCorner => "LowerRaiseMouthCorner",
            Action::CloseEyelidTop => "CloseEyelidTop",
            Action::CloseEyelidBottom => "CloseEyelidBottom",
            Action::LowerRaiseEyebrow => "LowerRaiseEyebrow",
            Action::SqueezeEyebrow => "SqueezeEyebrow",
        }
    }

    /// The action's position in [`Action::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The channels the action drives, all with the same value.
    pub const fn channels(self) -> &'static [Channel] {
        use Channel::*;
        match self {
            Action::OpenCloseJaw => &[OpenCloseJaw],
            Action::LowerRaiseTopLip => &[LowerRaiseTopLip],
            Action::LowerRaiseBottomLip => &[LowerRaiseBottomLip],
            Action::StretchMouthCorner => &[StretchMouthCornerLeft, StretchMouthCornerRight],
            Action::LowerRaiseMouthCorner => {
                &[LowerRaiseMouthCornerLeft, LowerRaiseMouthCornerRight]
            }
            Action::CloseEyelidTop => &[CloseEyelidTopLeft, CloseEyelidTopRight],
            Action::CloseEyelidBottom => &[CloseEyelidBottomLeft, CloseEyelidBottomRight],
            Action::LowerRaiseEyebrow => &[
                LowerRaiseEyebrowInnerLeft,
                LowerRaiseEyebrowInnerRight,
                LowerRaiseEyebrowMiddleLeft,
                LowerRaiseEyebrowMiddleRight,
                LowerRaiseEyebrowOuterLeft,
                LowerRaiseEyebrowOuterRight,
            ],
            Action::SqueezeEyebrow => &[SqueezeEyebrowLeft, SqueezeEyebrowRight],
        }
    }

    /// The action that drives `channel`, if one does.
    pub fn of_channel(channel: Channel) -> Option<Action> {
        Action::ALL
            .into_iter()
            .find(|a| a.channels().contains(&channel))
    }

    /// The action spelled `name`, exactly.
    pub fn from_name(name: &str) -> Option<Action> {
        Action::ALL.into_iter().find(|a| a.name() == name)
    }
}

impl fmt::Display for Action {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What a rule sets: one of the paper's actions (both sides, all brow parts)
/// or a single channel (so a study can drive one side, or a channel the paper lacks).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Target {
    /// A side-less action of the paper.
    Action(Action),
    /// One channel.
    Channel(Channel),
}

impl Target {
    /// The target's name: the action's or the channel's.
    pub const fn name(self) -> &'static str {
        match self {
            Target::Action(a) => a.name(),
            Target::Channel(c) => c.name(),
        }
    }

    /// The target spelled `name`: an action's name first, else a channel's.
    pub fn from_name(name: &str) -> Option<Target> {
        Action::from_name(name)
            .map(Target::Action)
            .or_else(|| Channel::from_name(name).map(Target::Channel))
    }

    /// The channels the target drives.
    pub fn channels(&self) -> &[Channel] {
        match self {
            Target::Action(a) => a.channels(),
            Target::Channel(c) => std::slice::from_ref(c),
        }
    }
}

impl fmt::Display for Target {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_channel_has_at_most_one_action() {
        for channel in Channel::ALL {
            let owners = Action::ALL
                .iter()
                .filter(|a| a.channels().contains(&channel))
                .count();
            assert!(owners <= 1, "{channel}");
        }
        assert_eq!(
            Action::of_channel(Channel::LowerRaiseEyebrowOuterRight),
            Some(Action::LowerRaiseEyebrow)
        );
        assert_eq!(Action::of_channel(Channel::RaiseNose), None);
    }

    #[test]
    fn targets_resolve_actions_before_channels() {
        assert_eq!(
            Target::from_name("OpenCloseJaw"),
            Some(Target::Action(Action::OpenCloseJaw))
        );
        assert_eq!(
            Target::from_name("RaiseNose"),
            Some(Target::Channel(Channel::RaiseNose))
        );
        assert_eq!(Target::from_name("Smile"), None);
        assert_eq!(
            Target::Action(Action::LowerRaiseEyebrow).channels().len(),
            6
        );
    }
}
