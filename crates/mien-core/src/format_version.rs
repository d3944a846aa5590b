//! The `version` field every mien file format carries.

use serde::de::{self, Deserialize, Deserializer};

/// The version of mien's file formats this build reads.
pub const FORMAT_VERSION: u64 = 1;

/// A `version` field that must be [`FORMAT_VERSION`]; any other number is refused
/// with a message naming both.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FormatVersion;

impl<'de> Deserialize<'de> for FormatVersion {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        match u64::deserialize(d)? {
            FORMAT_VERSION => Ok(FormatVersion),
            v => Err(de::Error::custom(format!(
                "unsupported version {v}; this build reads version {FORMAT_VERSION}"
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_version_1_reads() {
        assert_eq!(ron::from_str::<FormatVersion>("1").unwrap(), FormatVersion);
        let err = ron::from_str::<FormatVersion>("2").unwrap_err();
        assert!(
            err.code.to_string().contains("unsupported version 2"),
            "{err}"
        );
    }
}
