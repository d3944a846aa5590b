//! Reads the vertices and triangles of a Wavefront OBJ file (positions only).

use glam::Vec3;

/// The positions and triangles of an OBJ mesh, in file order.
pub struct ObjMesh {
    /// One position per `v` line.
    pub positions: Vec<Vec3>,
    /// One 0-based index triple per `f` line.
    pub triangles: Vec<[u32; 3]>,
}

/// Parses OBJ text with triangular faces; texture and normal indices are ignored.
pub fn parse(text: &str, file: &str) -> Result<ObjMesh, String> {
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    for (line_no, line) in text.lines().enumerate() {
        let at = || format!("{file}:{}", line_no + 1);
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => {
                let mut c = [0.0f32; 3];
                for slot in &mut c {
                    let w = words
                        .next()
                        .ok_or_else(|| format!("{}: expected 3 coordinates", at()))?;
                    *slot = w
                        .parse()
                        .map_err(|e| format!("{}: bad coordinate {w:?}: {e}", at()))?;
                }
                positions.push(Vec3::from_array(c));
            }
            Some("f") => {
                let idx: Vec<u32> = words
                    .map(|w| {
                        let first = w.split('/').next().unwrap_or("");
                        first
                            .parse::<u32>()
                            .ok()
                            .filter(|&i| i >= 1)
                            .map(|i| i - 1)
                            .ok_or_else(|| format!("{}: bad vertex reference {w:?}", at()))
                    })
                    .collect::<Result<_, _>>()?;
                if idx.len() != 3 {
                    return Err(format!(
                        "{}: expected a triangle, found {} vertices",
                        at(),
                        idx.len()
                    ));
                }
                triangles.push([idx[0], idx[1], idx[2]]);
            }
            _ => {}
        }
    }
    let n = positions.len() as u32;
    if let Some(t) = triangles.iter().find(|t| t.iter().any(|&i| i >= n)) {
        return Err(format!(
            "{file}: triangle {t:?} refers past the {n} vertices"
        ));
    }
    Ok(ObjMesh {
        positions,
        triangles,
    })
}
