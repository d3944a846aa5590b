//! Face regions: the closed list that dampening, masking and rig maps refer to.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

/// One region of the face; every [`Channel`](crate::Channel) belongs to exactly one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Region {
    /// Eyebrows: raise (inner, middle, outer) and squeeze.
    Brows,
    /// Upper and lower eyelids.
    Eyelids,
    /// Eyeball yaw and pitch.
    Gaze,
    /// Cheek puff and lift.
    Cheeks,
    /// Nose wrinkle and nostril stretch.
    Nose,
    /// The jaw.
    Jaw,
    /// The lips: raise, lower, protrusion and press.
    Lips,
    /// The mouth corners: stretch and raise.
    MouthCorners,
}

impl Region {
    /// Every region, in a fixed order.
    pub const ALL: [Region; 8] = [
        Region::Brows,
        Region::Eyelids,
        Region::Gaze,
        Region::Cheeks,
        Region::Nose,
        Region::Jaw,
        Region::Lips,
        Region::MouthCorners,
    ];

    /// The region's name as files and logs spell it (`mouth_corners`).
    pub const fn name(self) -> &'static str {
        match self {
            Region::Brows => "brows",
            Region::Eyelids => "eyelids",
            Region::Gaze => "gaze",
            Region::Cheeks => "cheeks",
            Region::Nose => "nose",
            Region::Jaw => "jaw",
            Region::Lips => "lips",
            Region::MouthCorners => "mouth_corners",
        }
    }

    /// The region's position in [`Region::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for Region {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A set of regions, named either region by region or by the groups
/// `upper_face` (brows, eyelids, gaze), `lower_face` (cheeks, nose, jaw, lips,
/// mouth corners) and `mouth` (jaw, lips, mouth corners).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct RegionSet(u16);

impl RegionSet {
    /// No region.
    pub const EMPTY: RegionSet = RegionSet(0);
    /// Every region.
    pub const ALL: RegionSet = RegionSet((1 << Region::ALL.len()) - 1);
    /// Brows, eyelids and gaze.
    pub const UPPER_FACE: RegionSet =
        RegionSet::of(&[Region::Brows, Region::Eyelids, Region::Gaze]);
    /// Cheeks, nose, jaw, lips and mouth corners.
    pub const LOWER_FACE: RegionSet = RegionSet::of(&[
        Region::Cheeks,
        Region::Nose,
        Region::Jaw,
        Region::Lips,
        Region::MouthCorners,
    ]);
    /// Jaw, lips and mouth corners.
    pub const MOUTH: RegionSet = RegionSet::of(&[Region::Jaw, Region::Lips, Region::MouthCorners]);

    /// The names a region set may be written with: the regions, then the groups.
    pub const NAMES: [&'static str; 11] = [
        "brows",
        "eyelids",
        "gaze",
        "cheeks",
        "nose",
        "jaw",
        "lips",
        "mouth_corners",
        "upper_face",
        "lower_face",
        "mouth",
    ];

    /// The set holding exactly `regions`.
    pub const fn of(regions: &[Region]) -> RegionSet {
        let mut bits = 0u16;
        let mut i = 0;
        while i < regions.len() {
            bits |= 1 << regions[i] as u16;
            i += 1;
        }
        RegionSet(bits)
    }

    /// Whether `region` is in the set.
    pub const fn contains(self, region: Region) -> bool {
        self.0 & (1 << region as u16) != 0
    }

    /// The union of two sets.
    pub const fn union(self, other: RegionSet) -> RegionSet {
        RegionSet(self.0 | other.0)
    }

    /// Whether the set holds no region.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The regions in the set, in [`Region::ALL`] order.
    pub fn iter(self) -> impl Iterator<Item = Region> {
        Region::ALL.into_iter().filter(move |r| self.contains(*r))
    }
}

impl FromIterator<Region> for RegionSet {
    /// The set of the regions given.
    fn from_iter<I: IntoIterator<Item = Region>>(regions: I) -> RegionSet {
        regions
            .into_iter()
            .fold(RegionSet::EMPTY, |set, r| set.union(RegionSet::of(&[r])))
    }
}

impl FromIterator<RegionSet> for RegionSet {
    /// The union of the sets given.
    fn from_iter<I: IntoIterator<Item = RegionSet>>(sets: I) -> RegionSet {
        sets.into_iter().fold(RegionSet::EMPTY, RegionSet::union)
    }
}

/// A name that is neither a region nor a region group.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown region `{}` (expected one of: {names})", crate::quote_token(.0), names = RegionSet::NAMES.join(", "))]
pub struct UnknownRegion(pub String);

impl FromStr for RegionSet {
    type Err = UnknownRegion;

    /// Parses one region or group name.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if let Some(region) = Region::ALL.into_iter().find(|r| r.name() == s) {
            return Ok(RegionSet::of(&[region]));
        }
        match s {
            "upper_face" => Ok(RegionSet::UPPER_FACE),
            "lower_face" => Ok(RegionSet::LOWER_FACE),
            "mouth" => Ok(RegionSet::MOUTH),
            _ => Err(UnknownRegion(s.to_owned())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_partition_the_face() {
        assert_eq!(
            RegionSet::UPPER_FACE.union(RegionSet::LOWER_FACE),
            RegionSet::ALL
        );
        assert!(RegionSet::LOWER_FACE.contains(Region::MouthCorners));
        assert!(!RegionSet::MOUTH.contains(Region::Cheeks));
    }

    #[test]
    fn names_parse_back() {
        for region in Region::ALL {
            let set: RegionSet = region.name().parse().unwrap();
            assert_eq!(set.iter().collect::<Vec<_>>(), vec![region]);
        }
        assert_eq!("mouth".parse::<RegionSet>().unwrap(), RegionSet::MOUTH);
        let err = "mouths".parse::<RegionSet>().unwrap_err();
        assert!(err.to_string().contains("mouth_corners"), "{err}");
    }
}
