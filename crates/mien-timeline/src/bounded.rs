//! Lists of the timeline document that refuse, while they are read, to grow past
//! their limit from [`mien_core::limits`]: the parser's error then gives the line and
//! column of the list, and nothing is allocated for the excess.

use std::fmt;
use std::marker::PhantomData;
use std::ops::Deref;

use mien_core::limits::{MAX_CHARACTERS, MAX_KEYS, MAX_PER_CHARACTER};
use serde::de::{self, Deserialize, Deserializer, SeqAccess, Visitor};

/// The most items a kind of list holds, and how messages name them.
pub(crate) trait Limit {
    /// The most items.
    const MAX: usize;
    /// The items, in the plural, with what holds them: "keys in one track".
    const ITEMS: &'static str;
}

/// The characters of a timeline.
#[derive(Debug)]
pub(crate) struct Characters;
impl Limit for Characters {
    const MAX: usize = MAX_CHARACTERS;
    const ITEMS: &'static str = "characters in one timeline";
}

/// The emotion tracks of a character.
#[derive(Debug)]
pub(crate) struct Tracks;
impl Limit for Tracks {
    const MAX: usize = MAX_PER_CHARACTER;
    const ITEMS: &'static str = "tracks in one character";
}

/// The voice clips of a character.
#[derive(Debug)]
pub(crate) struct Voices;
impl Limit for Voices {
    const MAX: usize = MAX_PER_CHARACTER;
    const ITEMS: &'static str = "voice clips in one character";
}

/// The dampening envelopes of a character.
#[derive(Debug)]
pub(crate) struct Envelopes;
impl Limit for Envelopes {
    const MAX: usize = MAX_PER_CHARACTER;
    const ITEMS: &'static str = "dampening envelopes in one character";
}

/// The keyframes of an emotion track.
#[derive(Debug)]
pub(crate) struct Keys;
impl Limit for Keys {
    const MAX: usize = MAX_KEYS;
    const ITEMS: &'static str = "keyframes in one track";
}

/// The keys (points) of a dampening envelope.
#[derive(Debug)]
pub(crate) struct EnvelopeKeys;
impl Limit for EnvelopeKeys {
    const MAX: usize = MAX_KEYS;
    const ITEMS: &'static str = "keys in one dampening envelope";
}

/// The region names of a track or envelope (a face has a handful; repeats are allowed).
#[derive(Debug)]
pub(crate) struct Regions;
impl Limit for Regions {
    const MAX: usize = MAX_PER_CHARACTER;
    const ITEMS: &'static str = "region names in one list";
}

/// A list of at most `L::MAX` items.
pub(crate) struct List<T, L> {
    items: Vec<T>,
    limit: PhantomData<L>,
}

impl<T, L: Limit> List<T, L> {
    /// The message of a list past its limit.
    pub(crate) fn too_long() -> String {
        format!("more than {} {} (the limit)", L::MAX, L::ITEMS)
    }
}

impl<T: fmt::Debug, L> fmt::Debug for List<T, L> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.items.fmt(f)
    }
}

impl<T, L> Default for List<T, L> {
    fn default() -> Self {
        List {
            items: Vec::new(),
            limit: PhantomData,
        }
    }
}

impl<T, L> Deref for List<T, L> {
    type Target = [T];

    fn deref(&self) -> &[T] {
        &self.items
    }
}

impl<'de, T: Deserialize<'de>, L: Limit> Deserialize<'de> for List<T, L> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_seq(ListVisitor(PhantomData))
    }
}

struct ListVisitor<T, L>(PhantomData<(T, L)>);

impl<'de, T: Deserialize<'de>, L: Limit> Visitor<'de> for ListVisitor<T, L> {
    type Value = List<T, L>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a list of {}", L::ITEMS)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        // A size hint is the input's claim; never reserve more than a little for it.
        let mut items = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(1024));
        while let Some(item) = seq.next_element()? {
            if items.len() == L::MAX {
                return Err(de::Error::custom(List::<T, L>::too_long()));
            }
            items.push(item);
        }
        Ok(List {
            items,
            limit: PhantomData,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Three;
    impl Limit for Three {
        const MAX: usize = 3;
        const ITEMS: &'static str = "things in a test";
    }

    #[test]
    fn lists_stop_at_their_limit() {
        let ok: List<u8, Three> = serde_json::from_str("[1, 2, 3]").unwrap();
        assert_eq!(&*ok, &[1, 2, 3]);
        let err = serde_json::from_str::<List<u8, Three>>("[1, 2, 3,\n 4]").unwrap_err();
        assert_eq!(
            err.to_string(),
            "more than 3 things in a test (the limit) at line 2 column 3"
        );
        let err = ron::from_str::<List<u8, Three>>("[1, 2, 3, 4, 5]").unwrap_err();
        assert_eq!(
            err.code.to_string(),
            "more than 3 things in a test (the limit)"
        );
        let err = serde_json::from_str::<List<u8, Three>>("7").unwrap_err();
        assert!(
            err.to_string().contains("a list of things in a test"),
            "{err}"
        );
    }
}
