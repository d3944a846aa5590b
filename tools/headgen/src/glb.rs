//! Writes the head as a binary glTF 2.0 file: one mesh, one primitive per material, all
//! 52 morph targets on every primitive (a target that moves less than half of a
//! primitive's vertices is a sparse accessor over one shared zero-filled buffer view),
//! names in `mesh.extras.targetNames`.

use glam::Vec3;
use serde_json::{Value, json};

use crate::arkit::NAMES;
use crate::materials::{ALL, Material};
use crate::model::Model;
use crate::targets::Target;

/// glTF `ARRAY_BUFFER`.
const ARRAY_BUFFER: u32 = 34962;
/// glTF `ELEMENT_ARRAY_BUFFER`.
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
/// glTF `FLOAT`.
const FLOAT: u32 = 5126;
/// glTF `UNSIGNED_SHORT`.
const UNSIGNED_SHORT: u32 = 5123;
/// glTF `UNSIGNED_INT`.
const UNSIGNED_INT: u32 = 5125;

/// One primitive: the model's vertices it uses (in first-use order) and its triangles
/// over those local indices.
pub struct Primitive {
    /// Its material.
    pub material: Material,
    /// Global vertex index of each local vertex.
    pub vertices: Vec<u32>,
    /// Local indices, three per triangle.
    pub indices: Vec<u32>,
}

/// Splits the model's triangles by material; materials with no triangles are skipped.
pub fn primitives(model: &Model) -> Vec<Primitive> {
    let mut out = Vec::new();
    for m in ALL {
        let mut local = vec![u32::MAX; model.positions.len()];
        let mut vertices = Vec::new();
        let mut indices = Vec::new();
        for s in &model.surfaces {
            for (t, &tm) in s.triangles.iter().zip(&s.materials) {
                if tm != m {
                    continue;
                }
                for &g in t {
                    if local[g as usize] == u32::MAX {
                        local[g as usize] = vertices.len() as u32;
                        vertices.push(g);
                    }
                    indices.push(local[g as usize]);
                }
            }
        }
        if !indices.is_empty() {
            out.push(Primitive {
                material: m,
                vertices,
                indices,
            });
        }
    }
    out
}

/// What the file says about itself beyond the geometry.
pub struct Meta<'a> {
    /// `asset.copyright`.
    pub copyright: &'a str,
    /// `asset.extras`: units, axes and sides, the source.
    pub extras: Value,
}

/// Accumulates the binary chunk and the JSON arrays that point into it.
struct Writer {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Writer {
    /// Starts a buffer view at the end of the binary chunk (4-byte aligned).
    fn begin_view(&mut self) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        self.bin.len()
    }

    /// Closes a buffer view started at `start`; returns its index.
    fn end_view(&mut self, start: usize, target: u32, stride: Option<u32>) -> usize {
        let mut v = json!({ "buffer": 0, "byteOffset": start, "byteLength": self.bin.len() - start, "target": target });
        if let Some(s) = stride {
            v["byteStride"] = json!(s);
        }
        self.views.push(v);
        self.views.len() - 1
    }

    /// Appends VEC3 floats to the open view and an accessor over them; returns its index.
    fn vec3s(
        &mut self,
        view: usize,
        view_start: usize,
        data: &[[f32; 3]],
        with_bounds: bool,
    ) -> usize {
        let offset = self.bin.len() - view_start;
        for v in data {
            for c in v {
                self.bin.extend_from_slice(&c.to_le_bytes());
            }
        }
        let mut acc = json!({
            "bufferView": view, "byteOffset": offset, "componentType": FLOAT, "count": data.len(), "type": "VEC3"
        });
        if with_bounds {
            let (lo, hi) = bounds(data);
            acc["min"] = json!(lo);
            acc["max"] = json!(hi);
        }
        self.accessors.push(acc);
        self.accessors.len() - 1
    }
}

/// A sparse accessor's substitutions, written after the primitive's dense data.
struct Sparse {
    accessor: usize,
    indices: Vec<u32>,
    values: Vec<[f32; 3]>,
}

impl Writer {
    /// Writes the index and value arrays of a primitive's sparse accessors into one
    /// buffer view (no target, no stride) and points each accessor at its part.
    fn sparse_view(&mut self, sparse: &[Sparse], count: usize) {
        let start = self.begin_view();
        let view = self.views.len();
        let small = count <= usize::from(u16::MAX);
        for s in sparse {
            while !(self.bin.len() - start).is_multiple_of(4) {
                self.bin.push(0);
            }
            let idx_off = self.bin.len() - start;
            for &i in &s.indices {
                if small {
                    self.bin.extend_from_slice(&(i as u16).to_le_bytes());
                } else {
                    self.bin.extend_from_slice(&i.to_le_bytes());
                }
            }
            while !(self.bin.len() - start).is_multiple_of(4) {
                self.bin.push(0);
            }
            let val_off = self.bin.len() - start;
            for v in &s.values {
                for c in v {
                    self.bin.extend_from_slice(&c.to_le_bytes());
                }
            }
            self.accessors[s.accessor]["sparse"] = json!({
                "count": s.indices.len(),
                "indices": {
                    "bufferView": view,
                    "byteOffset": idx_off,
                    "componentType": if small { UNSIGNED_SHORT } else { UNSIGNED_INT },
                },
                "values": { "bufferView": view, "byteOffset": val_off },
            });
        }
        self.views.push(
            json!({ "buffer": 0, "byteOffset": start, "byteLength": self.bin.len() - start }),
        );
    }
}

/// Component-wise min and max, counting the zeros a sparse accessor keeps.
fn bounds_with_zero(data: &[[f32; 3]]) -> ([f32; 3], [f32; 3]) {
    let (mut lo, mut hi) = bounds(data);
    for k in 0..3 {
        lo[k] = lo[k].min(0.0);
        hi[k] = hi[k].max(0.0);
    }
    (lo, hi)
}

/// Component-wise min and max.
fn bounds(data: &[[f32; 3]]) -> ([f32; 3], [f32; 3]) {
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for v in data {
        for k in 0..3 {
            lo[k] = lo[k].min(v[k]);
            hi[k] = hi[k].max(v[k]);
        }
    }
    (lo, hi)
}

/// Builds the GLB bytes. Positions are mapped with `to_file(p) = (p − origin) · scale`;
/// deltas are scaled only.
pub fn write(
    model: &Model,
    normals: &[Vec3],
    targets: &[Target],
    origin: Vec3,
    scale: f32,
    meta: &Meta,
) -> Result<Vec<u8>, String> {
    let prims = primitives(model);
    let mut w = Writer {
        bin: Vec::new(),
        views: Vec::new(),
        accessors: Vec::new(),
    };
    // One zero-filled view, long enough for any primitive, is the base of every sparse
    // or all-zero target accessor.
    let max_count = prims.iter().map(|p| p.vertices.len()).max().unwrap_or(0);
    let zero_start = w.begin_view();
    w.bin.resize(zero_start + max_count * 12, 0);
    let zero_view = w.end_view(zero_start, ARRAY_BUFFER, Some(12));
    let mut json_prims = Vec::new();
    for (pi, prim) in prims.iter().enumerate() {
        let pick = |f: &dyn Fn(u32) -> Vec3| -> Vec<[f32; 3]> {
            prim.vertices.iter().map(|&g| f(g).to_array()).collect()
        };
        let start = w.begin_view();
        let view = w.views.len();
        w.views.push(Value::Null);
        let pos = w.vec3s(
            view,
            start,
            &pick(&|g| (model.positions[g as usize] - origin) * scale),
            true,
        );
        let nor = w.vec3s(view, start, &pick(&|g| normals[g as usize]), false);
        let mut json_targets = Vec::new();
        let mut sparse: Vec<Sparse> = Vec::new();
        for t in targets {
            let dp = pick(&|g| t.positions[g as usize] * scale);
            let dn = pick(&|g| t.normals[g as usize]);
            let slot = |d: &[[f32; 3]], bounds: bool, w: &mut Writer, sparse: &mut Vec<Sparse>| {
                let moved: Vec<u32> = (0..d.len() as u32)
                    .filter(|&i| d[i as usize].iter().any(|&c| c != 0.0))
                    .collect();
                if moved.len() * 2 < d.len() {
                    // Mostly zero: a sparse accessor over the shared zero view.
                    let mut acc = json!({
                        "bufferView": zero_view, "byteOffset": 0,
                        "componentType": FLOAT, "count": d.len(), "type": "VEC3",
                    });
                    if bounds {
                        let (lo, hi) = bounds_with_zero(d);
                        acc["min"] = json!(lo);
                        acc["max"] = json!(hi);
                    }
                    w.accessors.push(acc);
                    if moved.is_empty() {
                        // All zero: the shared zero view alone.
                        return w.accessors.len() - 1;
                    }
                    sparse.push(Sparse {
                        accessor: w.accessors.len() - 1,
                        values: moved.iter().map(|&i| d[i as usize]).collect(),
                        indices: moved,
                    });
                    w.accessors.len() - 1
                } else {
                    w.vec3s(view, start, d, bounds)
                }
            };
            let a_p = slot(&dp, true, &mut w, &mut sparse);
            let a_n = slot(&dn, false, &mut w, &mut sparse);
            json_targets.push(json!({ "POSITION": a_p, "NORMAL": a_n }));
        }
        while !w.bin.len().is_multiple_of(4) {
            w.bin.push(0);
        }
        w.views[view] = json!({
            "buffer": 0, "byteOffset": start, "byteLength": w.bin.len() - start, "byteStride": 12, "target": ARRAY_BUFFER
        });
        if !sparse.is_empty() {
            w.sparse_view(&sparse, prim.vertices.len());
        }
        let istart = w.begin_view();
        let small = prim.vertices.len() <= usize::from(u16::MAX);
        for &i in &prim.indices {
            if small {
                w.bin.extend_from_slice(&(i as u16).to_le_bytes());
            } else {
                w.bin.extend_from_slice(&i.to_le_bytes());
            }
        }
        let iview = w.end_view(istart, ELEMENT_ARRAY_BUFFER, None);
        w.accessors.push(json!({
            "bufferView": iview, "byteOffset": 0,
            "componentType": if small { UNSIGNED_SHORT } else { UNSIGNED_INT },
            "count": prim.indices.len(), "type": "SCALAR"
        }));
        let idx = w.accessors.len() - 1;
        json_prims.push(json!({
            "attributes": { "POSITION": pos, "NORMAL": nor },
            "indices": idx,
            "material": pi,
            "mode": 4,
            "targets": json_targets,
        }));
    }
    while !w.bin.len().is_multiple_of(4) {
        w.bin.push(0);
    }
    let materials: Vec<Value> = prims
        .iter()
        .map(|p| {
            let m = p.material;
            json!({
                "name": m.name(),
                "pbrMetallicRoughness": {
                    "baseColorFactor": m.linear_rgba(),
                    "metallicFactor": 0.0,
                    "roughnessFactor": m.roughness(),
                },
            })
        })
        .collect();
    let doc = json!({
        "asset": { "version": "2.0", "generator": "mien headgen", "copyright": meta.copyright, "extras": meta.extras },
        "scene": 0,
        "scenes": [{ "name": "head", "nodes": [0] }],
        "nodes": [{ "name": "Head", "mesh": 0 }],
        "meshes": [{
            "name": "Head",
            "primitives": json_prims,
            "weights": vec![0.0; NAMES.len()],
            "extras": { "targetNames": NAMES.to_vec() },
        }],
        "materials": materials,
        "accessors": w.accessors,
        "bufferViews": w.views,
        "buffers": [{ "byteLength": w.bin.len() }],
    });
    let mut text = serde_json::to_vec(&doc).map_err(|e| e.to_string())?;
    while !text.len().is_multiple_of(4) {
        text.push(b' ');
    }
    let total = 12 + 8 + text.len() + 8 + w.bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(text.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&text);
    out.extend_from_slice(&(w.bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&w.bin);
    Ok(out)
}
