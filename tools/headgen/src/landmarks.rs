//! Reads `landmarks.json`: named, ordered contours of vertex indices into the face mesh.

use std::collections::BTreeMap;

/// Contour name → ordered 0-based vertex indices.
pub struct Landmarks {
    contours: BTreeMap<String, Vec<u32>>,
}

impl Landmarks {
    /// Parses the JSON document `{ "contours": { name: [index, …], … } }`.
    pub fn parse(text: &str, file: &str) -> Result<Self, String> {
        let doc: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| format!("{file}:{}:{}: {e}", e.line(), e.column()))?;
        let obj = doc
            .get("contours")
            .and_then(|c| c.as_object())
            .ok_or_else(|| format!("{file}: expected an object field \"contours\""))?;
        let mut contours = BTreeMap::new();
        for (name, list) in obj {
            let arr = list
                .as_array()
                .ok_or_else(|| format!("{file}: contour {name:?}: expected an array of indices"))?;
            let idx = arr
                .iter()
                .map(|v| v.as_u64().map(|i| i as u32))
                .collect::<Option<Vec<u32>>>()
                .ok_or_else(|| {
                    format!("{file}: contour {name:?}: expected non-negative integers")
                })?;
            contours.insert(name.clone(), idx);
        }
        Ok(Landmarks { contours })
    }

    /// The contour called `name`.
    pub fn get(&self, name: &str) -> Result<&[u32], String> {
        self.contours
            .get(name)
            .map(|v| v.as_slice())
            .ok_or_else(|| format!("landmarks.json has no contour {name:?}"))
    }
}
