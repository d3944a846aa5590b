//! Channels: the closed set of facial actions a frame carries, with their
//! regions and MPEG-4 facial animation parameters.
//!
//! Values are signed percentages (-100..100) with the paper's sign conventions.
//! A sided channel ends in `Left` or `Right`, the character's own left.

use std::fmt;
use std::str::FromStr;

use crate::Region;

/// Facts about one channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChannelInfo {
    /// The full name, as files and logs spell it.
    pub name: &'static str,
    /// The face region the channel moves.
    pub region: Region,
    /// The MPEG-4 low-level FAP number, where the action has one.
    pub fap: Option<u8>,
    /// Whether a positive channel value moves the FAP in its positive direction.
    pub sign_agrees_with_fap: bool,
    /// What a positive value does.
    pub positive: &'static str,
}

macro_rules! channels {
    ($( $(#[$doc:meta])* $variant:ident => $region:ident, $fap:expr, $agrees:expr, $positive:literal; )*) => {
        /// One facial action of a frame; the per-frame path indexes arrays by it.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
        #[repr(u8)]
        pub enum Channel {
            $( $(#[$doc])* $variant, )*
        }

        impl Channel {
            /// Every channel, in frame order.
            pub const ALL: [Channel; [$(Channel::$variant),*].len()] = [$(Channel::$variant),*];

            const INFO: [ChannelInfo; Channel::COUNT] = [$(
                ChannelInfo {
                    name: stringify!($variant),
                    region: Region::$region,
                    fap: $fap,
                    sign_agrees_with_fap: $agrees,
                    positive: $positive,
                },
            )*];
        }
    };
}

channels! {
    /// The jaw; **negative opens**, positive closes past neutral (FAP 3 open_jaw, opposite sign).
    OpenCloseJaw => Jaw, Some(3), false, "closes the jaw (negative opens)";
    /// The top lip's middle; positive raises (FAP 4 lower_t_midlip, opposite sign).
    LowerRaiseTopLip => Lips, Some(4), false, "raises the top lip";
    /// The bottom lip's middle; positive raises (FAP 5 raise_b_midlip), as f/v tuck it to the upper teeth.
    LowerRaiseBottomLip => Lips, Some(5), true, "raises the bottom lip";
    /// The top lip pushed forward (protrusion, rounding); negative pulls it back (FAP 17 push_t_lip).
    PushPullTopLip => Lips, Some(17), true, "pushes the top lip forward";
    /// The bottom lip pushed forward; negative pulls it back under the upper teeth, as in f/v (FAP 16 push_b_lip).
    PushPullBottomLip => Lips, Some(16), true, "pushes the bottom lip forward";
    /// The lips pressed together beyond contact, as in p/b/m (no MPEG-4 FAP; ARKit mouthPress).
    PressLips => Lips, None, true, "presses the lips together";
    /// The left mouth corner; positive stretches outward, negative narrows (rounding) (FAP 6 stretch_l_cornerlip).
    StretchMouthCornerLeft => MouthCorners, Some(6), true, "stretches the corner outward";
    /// The right mouth corner; positive stretches outward (FAP 7 stretch_r_cornerlip).
    StretchMouthCornerRight => MouthCorners, Some(7), true, "stretches the corner outward";
    /// The left mouth corner; positive raises (smile), negative lowers (FAP 12 raise_l_cornerlip).
    LowerRaiseMouthCornerLeft => MouthCorners, Some(12), true, "raises the corner";
    /// The right mouth corner; positive raises (smile), negative lowers (FAP 13 raise_r_cornerlip).
    LowerRaiseMouthCornerRight => MouthCorners, Some(13), true, "raises the corner";
    /// The left upper lid; positive closes, negative widens (FAP 19 close_t_l_eyelid).
    CloseEyelidTopLeft => Eyelids, Some(19), true, "closes the upper lid";
    /// The right upper lid; positive closes, negative widens (FAP 20 close_t_r_eyelid).
    CloseEyelidTopRight => Eyelids, Some(20), true, "closes the upper lid";
    /// The left lower lid; positive closes (raises the lid) (FAP 21 close_b_l_eyelid).
    CloseEyelidBottomLeft => Eyelids, Some(21), true, "raises the lower lid";
    /// The right lower lid; positive closes (raises the lid) (FAP 22 close_b_r_eyelid).
    CloseEyelidBottomRight => Eyelids, Some(22), true, "raises the lower lid";
    /// The left eyeball turned toward the character's left (FAP 23 yaw_l_eyeball).
    YawEyeballLeft => Gaze, Some(23), true, "turns the eye toward the character's left";
    /// The right eyeball turned toward the character's left (FAP 24 yaw_r_eyeball).
    YawEyeballRight => Gaze, Some(24), true, "turns the eye toward the character's left";
    /// The left eyeball turned up (FAP 25 pitch_l_eyeball, whose positive is down).
    PitchEyeballLeft => Gaze, Some(25), false, "turns the eye up";
    /// The right eyeball turned up (FAP 26 pitch_r_eyeball, whose positive is down).
    PitchEyeballRight => Gaze, Some(26), false, "turns the eye up";
    /// The inner part of the left brow; positive raises (FAP 31 raise_l_i_eyebrow).
    LowerRaiseEyebrowInnerLeft => Brows, Some(31), true, "raises the brow";
    /// The inner part of the right brow; positive raises (FAP 32 raise_r_i_eyebrow).
    LowerRaiseEyebrowInnerRight => Brows, Some(32), true, "raises the brow";
    /// The middle of the left brow; positive raises (FAP 33 raise_l_m_eyebrow).
    LowerRaiseEyebrowMiddleLeft => Brows, Some(33), true, "raises the brow";
    /// The middle of the right brow; positive raises (FAP 34 raise_r_m_eyebrow).
    LowerRaiseEyebrowMiddleRight => Brows, Some(34), true, "raises the brow";
    /// The outer part of the left brow; positive raises (FAP 35 raise_l_o_eyebrow).
    LowerRaiseEyebrowOuterLeft => Brows, Some(35), true, "raises the brow";
    /// The outer part of the right brow; positive raises (FAP 36 raise_r_o_eyebrow).
    LowerRaiseEyebrowOuterRight => Brows, Some(36), true, "raises the brow";
    /// The left brow drawn toward the middle (frown) (FAP 37 squeeze_l_eyebrow).
    SqueezeEyebrowLeft => Brows, Some(37), true, "squeezes the brow (frown)";
    /// The right brow drawn toward the middle (frown) (FAP 38 squeeze_r_eyebrow).
    SqueezeEyebrowRight => Brows, Some(38), true, "squeezes the brow (frown)";
    /// The left cheek puffed out (FAP 39 puff_l_cheek).
    PuffCheekLeft => Cheeks, Some(39), true, "puffs the cheek";
    /// The right cheek puffed out (FAP 40 puff_r_cheek).
    PuffCheekRight => Cheeks, Some(40), true, "puffs the cheek";
    /// The left cheek lifted, as in a Duchenne smile (FAP 41 lift_l_cheek).
    LiftCheekLeft => Cheeks, Some(41), true, "lifts the cheek";
    /// The right cheek lifted (FAP 42 lift_r_cheek).
    LiftCheekRight => Cheeks, Some(42), true, "lifts the cheek";
    /// The nose wrinkled upward, as in disgust (FAP 63 raise_nose).
    RaiseNose => Nose, Some(63), true, "wrinkles the nose upward";
    /// The left nostril widened (FAP 61 stretch_l_nose).
    StretchNoseLeft => Nose, Some(61), true, "widens the nostril";
    /// The right nostril widened (FAP 62 stretch_r_nose).
    StretchNoseRight => Nose, Some(62), true, "widens the nostril";
    /// The chin boss pushed up, raising and pouting the lower lip, as in sadness (FACS AU17; FAP 18 depress_chin).
    RaiseChin => Lips, Some(18), true, "raises the chin, pushing the lower lip up";
}

impl Channel {
    /// The number of channels.
    pub const COUNT: usize = Channel::ALL.len();

    /// The channel's facts.
    pub const fn info(self) -> &'static ChannelInfo {
        &Channel::INFO[self as usize]
    }

    /// The full name (`LowerRaiseMouthCornerLeft`).
    pub const fn name(self) -> &'static str {
        self.info().name
    }

    /// The region the channel moves.
    pub const fn region(self) -> Region {
        self.info().region
    }

    /// The MPEG-4 FAP number, where there is one.
    pub const fn fap(self) -> Option<u8> {
        self.info().fap
    }

    /// Whether the channel's positive direction is its FAP's positive direction.
    pub const fn sign_agrees_with_fap(self) -> bool {
        self.info().sign_agrees_with_fap
    }

    /// The channel's position in a frame.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The channel at `index` in frame order.
    pub fn from_index(index: usize) -> Option<Channel> {
        Channel::ALL.get(index).copied()
    }

    /// The channel spelled `name`, exactly.
    pub fn from_name(name: &str) -> Option<Channel> {
        Channel::ALL.into_iter().find(|c| c.name() == name)
    }
}

impl fmt::Display for Channel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is not a channel.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown channel `{}`", crate::quote_token(.0))]
pub struct UnknownChannel(pub String);

impl FromStr for Channel {
    type Err = UnknownChannel;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Channel::from_name(s).ok_or_else(|| UnknownChannel(s.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_names_and_order_agree() {
        for (i, channel) in Channel::ALL.into_iter().enumerate() {
            assert_eq!(channel.index(), i);
            assert_eq!(Channel::from_index(i), Some(channel));
            assert_eq!(channel.name().parse::<Channel>(), Ok(channel));
        }
        assert_eq!(Channel::from_index(Channel::COUNT), None);
    }

    #[test]
    fn sided_channels_come_in_pairs_with_neighbouring_faps() {
        for channel in Channel::ALL {
            if let Some(stem) = channel.name().strip_suffix("Left") {
                let right = Channel::from_name(&format!("{stem}Right")).expect("a right twin");
                assert_eq!(right.region(), channel.region());
                assert_eq!(right.fap().map(|f| f - 1), channel.fap(), "{channel}");
                assert_eq!(right.sign_agrees_with_fap(), channel.sign_agrees_with_fap());
            }
        }
    }

    #[test]
    fn faps_are_unique_and_the_jaw_disagrees() {
        let mut faps: Vec<u8> = Channel::ALL.iter().filter_map(|c| c.fap()).collect();
        let n = faps.len();
        faps.sort_unstable();
        faps.dedup();
        assert_eq!(faps.len(), n);
        assert_eq!(Channel::OpenCloseJaw.fap(), Some(3));
        assert!(!Channel::OpenCloseJaw.sign_agrees_with_fap());
        assert_eq!(Channel::SqueezeEyebrowRight.fap(), Some(38));
    }
}
