//! Buffer views compressed with `EXT_meshopt_compression` (or its ratified twin
//! `KHR_meshopt_compression`), decoded with the `meshopt` crate's decoders into
//! the plain bytes the view stands for.

use serde_json::Value;

/// The extension names whose buffer views hold meshoptimizer streams.
pub(crate) const MESHOPT_EXTENSIONS: [&str; 2] =
    ["EXT_meshopt_compression", "KHR_meshopt_compression"];

/// The most elements one compressed view may decode to, so a hostile count
/// cannot ask for more memory than a face could use.
const MAX_ELEMENTS: usize = 1 << 26;

/// Where a compressed view's stream lies and how it decodes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Compressed {
    /// The buffer holding the stream.
    pub buffer: usize,
    /// The stream's first byte in that buffer.
    pub offset: usize,
    /// The stream's length in bytes.
    pub length: usize,
    /// The byte stride of one decoded element.
    pub stride: usize,
    /// The number of elements.
    pub count: usize,
    /// `ATTRIBUTES`, `TRIANGLES` or `INDICES`.
    pub mode: String,
    /// `NONE`, `OCTAHEDRAL`, `QUATERNION` or `EXPONENTIAL`.
    pub filter: String,
}

/// The compression of a buffer view's JSON, where it names a meshopt extension.
pub(crate) fn compressed(view: &Value) -> Result<Option<Compressed>, String> {
    let Some(ext) = MESHOPT_EXTENSIONS
        .iter()
        .find_map(|name| view.get("extensions").and_then(|e| e.get(name)))
    else {
        return Ok(None);
    };
    let number = |field: &str, default: Option<usize>| -> Result<usize, String> {
        match ext.get(field) {
            Some(v) => v
                .as_u64()
                .and_then(|n| usize::try_from(n).ok())
                .ok_or_else(|| format!("`{field}` is not a whole number")),
            None => default.ok_or_else(|| format!("`{field}` is missing")),
        }
    };
    let text = |field: &str, default: &str| -> Result<String, String> {
        match ext.get(field) {
            Some(Value::String(s)) => Ok(s.clone()),
            Some(_) => Err(format!("`{field}` is not a name")),
            None => Ok(default.to_owned()),
        }
    };
    Ok(Some(Compressed {
        buffer: number("buffer", None)?,
        offset: number("byteOffset", Some(0))?,
        length: number("byteLength", None)?,
        stride: number("byteStride", None)?,
        count: number("count", None)?,
        mode: text("mode", "ATTRIBUTES")?,
        filter: text("filter", "NONE")?,
    }))
}

/// `S` bytes of one element, decodable by meshopt whatever `S` is.
#[derive(Clone, Copy)]
struct Element<const S: usize>([u8; S]);

impl<const S: usize> Default for Element<S> {
    fn default() -> Self {
        Element([0; S])
    }
}

/// Decodes an attribute stream of `count` elements of `S` bytes.
fn attributes<const S: usize>(stream: &[u8], count: usize) -> Result<Vec<u8>, String> {
    let decoded: Vec<Element<S>> =
        meshopt::decode_vertex_buffer(stream, count).map_err(|e| e.to_string())?;
    Ok(decoded.into_iter().flat_map(|e| e.0).collect())
}

/// Decodes an exponential-filtered stream of `N` 32-bit components per element.
fn exponential<const N: usize>(stream: &[u8], count: usize) -> Result<Vec<u8>, String>
where
    [u32; N]: Default,
{
    let mut decoded: Vec<[u32; N]> =
        meshopt::decode_vertex_buffer(stream, count).map_err(|e| e.to_string())?;
    meshopt::decode_filter_exp(&mut decoded);
    Ok(decoded
        .into_iter()
        .flatten()
        .flat_map(u32::to_le_bytes)
        .collect())
}

/// Calls `$f::<S>` for the stride `$s` (a multiple of 4 up to 256).
macro_rules! by_stride {
    ($f:ident, $s:expr, $($args:expr),*) => {
        match $s {
            4 => $f::<4>($($args),*), 8 => $f::<8>($($args),*), 12 => $f::<12>($($args),*),
            16 => $f::<16>($($args),*), 20 => $f::<20>($($args),*), 24 => $f::<24>($($args),*),
            28 => $f::<28>($($args),*), 32 => $f::<32>($($args),*), 36 => $f::<36>($($args),*),
            40 => $f::<40>($($args),*), 44 => $f::<44>($($args),*), 48 => $f::<48>($($args),*),
            52 => $f::<52>($($args),*), 56 => $f::<56>($($args),*), 60 => $f::<60>($($args),*),
            64 => $f::<64>($($args),*), 80 => $f::<80>($($args),*), 96 => $f::<96>($($args),*),
            112 => $f::<112>($($args),*), 128 => $f::<128>($($args),*),
            s => Err(format!("a byte stride of {s} (mien decodes multiples of 4 up to 64, and 80, 96, 112, 128)")),
        }
    };
}

/// Decodes the stream of `c` (its bytes in `buffer`) into the view's plain bytes.
pub(crate) fn decode(c: &Compressed, buffer: &[u8]) -> Result<Vec<u8>, String> {
    let stream = c
        .offset
        .checked_add(c.length)
        .and_then(|end| buffer.get(c.offset..end))
        .ok_or_else(|| {
            format!(
                "its stream ({} bytes at {}) runs past the end of buffer {}",
                c.length, c.offset, c.buffer
            )
        })?;
    if c.count > MAX_ELEMENTS {
        return Err(format!(
            "it decodes to {} elements, more than mien reads",
            c.count
        ));
    }
    let bytes = match c.mode.as_str() {
        "ATTRIBUTES" => match (c.filter.as_str(), c.stride) {
            ("NONE", s) => by_stride!(attributes, s, stream, c.count),
            ("OCTAHEDRAL", 4) => {
                let mut v: Vec<[i8; 4]> =
                    meshopt::decode_vertex_buffer(stream, c.count).map_err(|e| e.to_string())?;
                meshopt::decode_filter_oct(&mut v);
                Ok(v.into_iter().flatten().map(|b| b as u8).collect())
            }
            ("OCTAHEDRAL", 8) => {
                let mut v: Vec<[i16; 4]> =
                    meshopt::decode_vertex_buffer(stream, c.count).map_err(|e| e.to_string())?;
                meshopt::decode_filter_oct(&mut v);
                Ok(v.into_iter().flatten().flat_map(i16::to_le_bytes).collect())
            }
            ("QUATERNION", 8) => {
                let mut v: Vec<[i16; 4]> =
                    meshopt::decode_vertex_buffer(stream, c.count).map_err(|e| e.to_string())?;
                meshopt::decode_filter_quat(&mut v);
                Ok(v.into_iter().flatten().flat_map(i16::to_le_bytes).collect())
            }
            ("EXPONENTIAL", 4) => exponential::<1>(stream, c.count),
            ("EXPONENTIAL", 8) => exponential::<2>(stream, c.count),
            ("EXPONENTIAL", 12) => exponential::<3>(stream, c.count),
            ("EXPONENTIAL", 16) => exponential::<4>(stream, c.count),
            (filter, stride) => Err(format!(
                "the filter {filter} with a byte stride of {stride}, which meshopt streams do not combine"
            )),
        },
        "TRIANGLES" | "INDICES" if c.filter != "NONE" => Err(format!(
            "the filter {} on indices, which meshopt streams do not allow",
            c.filter
        )),
        "TRIANGLES" | "INDICES" => {
            let sequence = c.mode == "INDICES";
            match c.stride {
                2 => {
                    let v: Vec<u16> = if sequence {
                        meshopt::decode_index_sequence(stream, c.count)
                    } else {
                        meshopt::decode_index_buffer(stream, c.count)
                    }
                    .map_err(|e| e.to_string())?;
                    Ok(v.into_iter().flat_map(u16::to_le_bytes).collect())
                }
                4 => {
                    let v: Vec<u32> = if sequence {
                        meshopt::decode_index_sequence(stream, c.count)
                    } else {
                        meshopt::decode_index_buffer(stream, c.count)
                    }
                    .map_err(|e| e.to_string())?;
                    Ok(v.into_iter().flat_map(u32::to_le_bytes).collect())
                }
                s => Err(format!("indices {s} bytes wide (expected 2 or 4)")),
            }
        }
        mode => Err(format!(
            "the mode {mode} (expected ATTRIBUTES, TRIANGLES or INDICES)"
        )),
    }?;
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encoded_attributes_and_indices_decode_to_their_bytes() {
        let vertices: Vec<[u16; 4]> = (0..50u16).map(|i| [i, i * 3, 7, 65535 - i]).collect();
        let stream = meshopt::encode_vertex_buffer(&vertices).unwrap();
        let c = Compressed {
            buffer: 0,
            offset: 0,
            length: stream.len(),
            stride: 8,
            count: vertices.len(),
            mode: "ATTRIBUTES".to_owned(),
            filter: "NONE".to_owned(),
        };
        let plain: Vec<u8> = vertices
            .iter()
            .flatten()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        assert_eq!(decode(&c, &stream).unwrap(), plain);
        let indices: Vec<u32> = vec![0, 1, 2, 2, 1, 3, 3, 1, 4];
        let stream = meshopt::encode_index_buffer(&indices, 5).unwrap();
        let c = Compressed {
            length: stream.len(),
            stride: 4,
            count: indices.len(),
            mode: "TRIANGLES".to_owned(),
            ..c
        };
        let plain: Vec<u8> = indices.iter().flat_map(|v| v.to_le_bytes()).collect();
        assert_eq!(decode(&c, &stream).unwrap(), plain);
    }

    #[test]
    fn bad_streams_are_errors_not_panics() {
        let c = Compressed {
            buffer: 0,
            offset: 4,
            length: 100,
            stride: 12,
            count: 10,
            mode: "ATTRIBUTES".to_owned(),
            filter: "NONE".to_owned(),
        };
        assert!(decode(&c, &[0; 50]).unwrap_err().contains("runs past"));
        let garbage = vec![0xA0u8; 200];
        assert!(
            decode(
                &Compressed {
                    offset: 0,
                    length: 200,
                    ..c.clone()
                },
                &garbage
            )
            .is_err()
        );
        assert!(
            decode(
                &Compressed {
                    stride: 6,
                    offset: 0,
                    length: 10,
                    ..c
                },
                &garbage
            )
            .unwrap_err()
            .contains("stride of 6")
        );
    }
}
