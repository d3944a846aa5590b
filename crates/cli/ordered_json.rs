//! JSON objects that keep the order mien gives their keys (channel order, label order).

use serde::ser::{Serialize, SerializeMap, Serializer};

/// A JSON object whose keys serialise in the order they were pushed (owned strings, or
/// `&'static str` names where there are many objects to write).
#[derive(Debug, Default)]
pub struct OrderedMap<V, K = String>(pub Vec<(K, V)>);

impl<K: Serialize, V: Serialize> Serialize for OrderedMap<V, K> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

impl<K, Q: Into<K>, V> FromIterator<(Q, V)> for OrderedMap<V, K> {
    fn from_iter<I: IntoIterator<Item = (Q, V)>>(iter: I) -> Self {
        OrderedMap(iter.into_iter().map(|(k, v)| (k.into(), v)).collect())
    }
}
