//! Accessors read into floats or indices: any component type (normalised
//! integers as `KHR_mesh_quantization` stores them, or plain integers), any
//! stride, sparse or not, from buffer views already decoded where compressed —
//! read without trusting a single offset.

use std::borrow::Cow;

use gltf::accessor::sparse::IndexType;
use gltf::accessor::{DataType, Dimensions};

/// One buffer view's bytes and its byte stride, where it has one.
pub(crate) type View<'a> = (Cow<'a, [u8]>, Option<usize>);

/// The bytes of every buffer view, by index: a slice of its buffer, or the
/// decoded stream of a compressed view (`None`: the view could not be had).
pub(crate) struct ViewBytes<'a> {
    /// Per view, where it could be had.
    pub views: Vec<Option<View<'a>>>,
}

impl ViewBytes<'_> {
    pub(crate) fn get(&self, index: usize) -> Result<(&[u8], Option<usize>), String> {
        match self.views.get(index) {
            Some(Some((bytes, stride))) => Ok((bytes, *stride)),
            _ => Err(format!("buffer view {index} cannot be read")),
        }
    }
}

/// The size in bytes of one component of `data_type`.
fn component_size(data_type: DataType) -> usize {
    match data_type {
        DataType::I8 | DataType::U8 => 1,
        DataType::I16 | DataType::U16 => 2,
        DataType::U32 | DataType::F32 => 4,
    }
}

/// The component at `at` of `bytes` as a float: normalised integers mapped to
/// 0..1 or −1..1 as glTF says, other integers as they are.
fn component(bytes: &[u8], at: usize, data_type: DataType, normalized: bool) -> Option<f32> {
    let b = bytes.get(at..at + component_size(data_type))?;
    Some(match (data_type, normalized) {
        (DataType::F32, _) => {
            let v = f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
            if v.is_finite() { v } else { 0.0 }
        }
        (DataType::I8, true) => (f32::from(b[0] as i8) / 127.0).max(-1.0),
        (DataType::I8, false) => f32::from(b[0] as i8),
        (DataType::U8, true) => f32::from(b[0]) / 255.0,
        (DataType::U8, false) => f32::from(b[0]),
        (DataType::I16, true) => (f32::from(i16::from_le_bytes([b[0], b[1]])) / 32767.0).max(-1.0),
        (DataType::I16, false) => f32::from(i16::from_le_bytes([b[0], b[1]])),
        (DataType::U16, true) => f32::from(u16::from_le_bytes([b[0], b[1]])) / 65535.0,
        (DataType::U16, false) => f32::from(u16::from_le_bytes([b[0], b[1]])),
        (DataType::U32, true) => {
            u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f32 / 4_294_967_295.0
        }
        (DataType::U32, false) => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f32,
    })
}

/// The number of components of `dimensions` (scalars, vectors and 4×4 matrices, as
/// skins store their inverse bind matrices; the smaller matrices are not read).
fn component_count(dimensions: Dimensions) -> Option<usize> {
    match dimensions {
        Dimensions::Scalar => Some(1),
        Dimensions::Vec2 => Some(2),
        Dimensions::Vec3 => Some(3),
        Dimensions::Vec4 => Some(4),
        Dimensions::Mat4 => Some(16),
        _ => None,
    }
}

/// Reads `accessor` as `N`-component float vectors (fewer components in the
/// file are padded with `pad`, more are an error).
pub(crate) fn read_vectors<const N: usize>(
    accessor: &gltf::Accessor<'_>,
    views: &ViewBytes<'_>,
    pad: f32,
) -> Result<Vec<[f32; N]>, String> {
    let what = || format!("accessor {}", accessor.index());
    let components = component_count(accessor.dimensions())
        .filter(|c| *c <= N)
        .ok_or_else(|| {
            format!(
                "{} holds {:?} where {N} components were expected",
                what(),
                accessor.dimensions()
            )
        })?;
    let data_type = accessor.data_type();
    let normalized = accessor.normalized();
    let size = component_size(data_type);
    let element = size * components;
    let count = accessor.count();
    let mut out = vec![[pad; N]; count];
    if let Some(view) = accessor.view() {
        let (bytes, stride) = views.get(view.index())?;
        let stride = stride.unwrap_or(element).max(element);
        for (i, v) in out.iter_mut().enumerate() {
            let at = i
                .checked_mul(stride)
                .and_then(|x| x.checked_add(accessor.offset()))
                .ok_or_else(|| format!("{} runs past its buffer view", what()))?;
            for (k, c) in v.iter_mut().take(components).enumerate() {
                *c = component(bytes, at + k * size, data_type, normalized)
                    .ok_or_else(|| format!("{} runs past its buffer view", what()))?;
            }
        }
    } else {
        for v in &mut out {
            v[..components].fill(0.0);
        }
    }
    if let Some(sparse) = accessor.sparse() {
        let indices = sparse.indices();
        let (index_bytes, _) = views.get(indices.view().index())?;
        let index_size = match indices.index_type() {
            IndexType::U8 => 1,
            IndexType::U16 => 2,
            IndexType::U32 => 4,
        };
        let values = sparse.values();
        let (value_bytes, _) = views.get(values.view().index())?;
        for k in 0..sparse.count() {
            let at = indices.offset() + k * index_size;
            let raw = index_bytes
                .get(at..at + index_size)
                .ok_or_else(|| format!("{}: its sparse indices run past their view", what()))?;
            let index = match *raw {
                [a] => usize::from(a),
                [a, b] => usize::from(u16::from_le_bytes([a, b])),
                [a, b, c, d] => u32::from_le_bytes([a, b, c, d]) as usize,
                _ => unreachable!("index sizes are 1, 2 or 4"),
            };
            let v = out.get_mut(index).ok_or_else(|| {
                format!(
                    "{}: sparse index {index} is beyond its {count} elements",
                    what()
                )
            })?;
            let base = values.offset() + k * element;
            for (c, slot) in v.iter_mut().take(components).enumerate() {
                *slot = component(value_bytes, base + c * size, data_type, normalized)
                    .ok_or_else(|| format!("{}: its sparse values run past their view", what()))?;
            }
        }
    }
    Ok(out)
}

/// Reads an index accessor (unsigned bytes, shorts or ints) as `u32`s.
pub(crate) fn read_indices(
    accessor: &gltf::Accessor<'_>,
    views: &ViewBytes<'_>,
) -> Result<Vec<u32>, String> {
    if !matches!(
        accessor.data_type(),
        DataType::U8 | DataType::U16 | DataType::U32
    ) || accessor.dimensions() != Dimensions::Scalar
        || accessor.normalized()
    {
        return Err(format!(
            "accessor {} holds indices as {:?} {:?} (expected unsigned integer scalars)",
            accessor.index(),
            accessor.data_type(),
            accessor.dimensions()
        ));
    }
    // Through the float reader: exact for every index below 2^24, far more
    // vertices than a face could hold in memory.
    let floats = read_vectors::<1>(accessor, views, 0.0)?;
    Ok(floats.into_iter().map(|[v]| v as u32).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalised_components_map_as_gltf_says() {
        assert_eq!(component(&[127], 0, DataType::I8, true), Some(1.0));
        assert_eq!(component(&[0x80], 0, DataType::I8, true), Some(-1.0));
        assert_eq!(component(&[255], 0, DataType::U8, true), Some(1.0));
        assert_eq!(
            component(&32767i16.to_le_bytes(), 0, DataType::I16, true),
            Some(1.0)
        );
        assert_eq!(
            component(&(-300i16).to_le_bytes(), 0, DataType::I16, false),
            Some(-300.0)
        );
        assert_eq!(
            component(&65535u16.to_le_bytes(), 0, DataType::U16, true),
            Some(1.0)
        );
        assert_eq!(component(&[1, 2], 0, DataType::F32, false), None);
        assert_eq!(
            component(&f32::NAN.to_le_bytes(), 0, DataType::F32, false),
            Some(0.0)
        );
    }
}
