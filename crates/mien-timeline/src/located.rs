//! Values that remember where they were read, so that problems found after
//! reading can still be reported with their line and column.
//!
//! Reading is done twice when there are problems: the first pass numbers every
//! [`Located`] value in reading order; to place a problem, a second pass reads the
//! same text again and makes the value with that number fail, and the parser's
//! error gives its span.

use std::cell::RefCell;
use std::cmp::Ordering;

use serde::de::{self, Deserialize, Deserializer};

/// A value and its number in reading order.
#[derive(Debug, Clone)]
pub struct Located<T> {
    /// The value.
    pub value: T,
    /// Its number in reading order; [`LocationProbe::locate`] turns it into a position.
    pub id: usize,
}

#[derive(Default)]
struct State {
    next: usize,
    fail_at: Option<(usize, String)>,
}

thread_local! {
    static STATE: RefCell<State> = RefCell::new(State::default());
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Located<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let value = T::deserialize(d)?;
        STATE.with(|s| {
            let mut s = s.borrow_mut();
            let id = s.next;
            s.next += 1;
            match &s.fail_at {
                Some((at, message)) if *at == id => Err(de::Error::custom(message.clone())),
                _ => Ok(Located { value, id }),
            }
        })
    }
}

impl<T: PartialEq> PartialEq for Located<T> {
    fn eq(&self, other: &Self) -> bool {
        self.value == other.value
    }
}

impl<T: Eq> Eq for Located<T> {}

impl<T: Ord> PartialOrd for Located<T> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl<T: Ord> Ord for Located<T> {
    fn cmp(&self, other: &Self) -> Ordering {
        self.value.cmp(&other.value)
    }
}

/// Runs a reading pass with fresh numbering (and, for `fail_at`, one value made to fail).
pub(crate) fn with_numbering<R>(fail_at: Option<(usize, String)>, read: impl FnOnce() -> R) -> R {
    STATE.with(|s| *s.borrow_mut() = State { next: 0, fail_at });
    let result = read();
    STATE.with(|s| *s.borrow_mut() = State::default());
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Deserialize)]
    struct Doc {
        a: Located<f64>,
        b: Vec<Located<String>>,
    }

    #[test]
    fn a_second_pass_finds_the_span_of_a_numbered_value() {
        let text = "(\n  a: 1.5,\n  b: [\"x\",\n      \"yy\"],\n)";
        let doc: Doc = with_numbering(None, || ron::from_str(text)).unwrap();
        assert_eq!((doc.a.id, doc.b[1].id), (0, 2));
        let err = with_numbering(Some((2, "bad".into())), || ron::from_str::<Doc>(text))
            .err()
            .unwrap();
        assert_eq!(err.span.start.line, 4);
        assert_eq!(err.code.to_string(), "bad");
        let err = with_numbering(Some((0, "worse".into())), || {
            serde_json::from_str::<Doc>(r#"{"a": 1.5, "b": []}"#)
        })
        .err()
        .unwrap();
        assert_eq!(err.line(), 1);
    }
}
