//! The glTF containers: binary `.glb` (a JSON chunk and an optional BIN chunk) and
//! plain `.gltf` JSON, read without trusting a single length, and `.glb` written.

use crate::LoadError;

/// The magic number that opens every `.glb` file (`glTF` in ASCII).
const GLB_MAGIC: &[u8; 4] = b"glTF";
/// The chunk type of the JSON chunk (`JSON`).
const CHUNK_JSON: u32 = 0x4E4F_534A;
/// The chunk type of the binary chunk (`BIN\0`).
const CHUNK_BIN: u32 = 0x004E_4942;

/// A file's parts: its JSON text and, for a `.glb`, its BIN chunk.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Container<'a> {
    /// The JSON document's bytes.
    pub json: &'a [u8],
    /// The BIN chunk, where the file is a `.glb` that has one.
    pub bin: Option<&'a [u8]>,
}

/// Splits `bytes` into JSON and BIN: a `.glb` by its header and chunks, anything
/// else that starts like JSON as a `.gltf`.
pub(crate) fn read(bytes: &[u8]) -> Result<Container<'_>, LoadError> {
    if bytes.len() >= 4 && &bytes[..4] == GLB_MAGIC {
        return read_glb(bytes);
    }
    let first = bytes
        .iter()
        .copied()
        .find(|b| !(b.is_ascii_whitespace() || *b == 0xEF || *b == 0xBB || *b == 0xBF));
    match first {
        Some(b'{') => Ok(Container {
            json: bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes),
            bin: None,
        }),
        Some(_) => Err(LoadError::NotGltf),
        None => Err(LoadError::Truncated("the file is empty".to_owned())),
    }
}

/// Reads a little-endian `u32` at `at`, where there are four bytes.
fn u32_at(bytes: &[u8], at: usize) -> Option<u32> {
    let word = bytes.get(at..at.checked_add(4)?)?;
    Some(u32::from_le_bytes([word[0], word[1], word[2], word[3]]))
}

/// Reads a `.glb`: a 12-byte header, the JSON chunk, then an optional BIN chunk.
fn read_glb(bytes: &[u8]) -> Result<Container<'_>, LoadError> {
    let truncated = |what: &str| LoadError::Truncated(what.to_owned());
    let version = u32_at(bytes, 4).ok_or_else(|| truncated("the .glb header is cut short"))?;
    if version != 2 {
        return Err(LoadError::Unsupported(format!(
            "glTF binary version {version}; mien reads glTF 2.0"
        )));
    }
    let length =
        u32_at(bytes, 8).ok_or_else(|| truncated("the .glb header is cut short"))? as usize;
    if length > bytes.len() {
        return Err(LoadError::Truncated(format!(
            "the .glb header promises {length} bytes but the file has {}",
            bytes.len()
        )));
    }
    let body = &bytes[..length];
    let mut chunks = Vec::new();
    let mut at = 12usize;
    while at < body.len() {
        let chunk_length =
            u32_at(body, at).ok_or_else(|| truncated("a .glb chunk header is cut short"))?;
        let chunk_type =
            u32_at(body, at + 4).ok_or_else(|| truncated("a .glb chunk header is cut short"))?;
        let start = at + 8;
        let end = start
            .checked_add(chunk_length as usize)
            .filter(|end| *end <= body.len())
            .ok_or_else(|| truncated("a .glb chunk runs past the end of the file"))?;
        chunks.push((chunk_type, &body[start..end]));
        at = end;
    }
    let mut chunks = chunks.into_iter();
    let json = match chunks.next() {
        // Some exporters pad the JSON with NULs rather than spaces.
        Some((CHUNK_JSON, json)) => {
            let end = json.iter().rposition(|b| *b != 0).map_or(0, |i| i + 1);
            &json[..end]
        }
        Some(_) => {
            return Err(LoadError::Invalid(
                "the first .glb chunk is not the JSON chunk".to_owned(),
            ));
        }
        None => return Err(truncated("the .glb has no JSON chunk")),
    };
    let bin = match chunks.next() {
        Some((CHUNK_BIN, bin)) => Some(bin),
        _ => None,
    };
    Ok(Container { json, bin })
}

/// Writes a `.glb`: the JSON padded with spaces and the BIN chunk padded with zeros
/// to four bytes, as the glTF 2.0 binary format requires.
pub fn write_glb(json: &[u8], bin: &[u8]) -> Vec<u8> {
    let json_padded = json.len().next_multiple_of(4);
    let bin_padded = bin.len().next_multiple_of(4);
    let total = 12 + 8 + json_padded + if bin.is_empty() { 0 } else { 8 + bin_padded };
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(GLB_MAGIC);
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json_padded as u32).to_le_bytes());
    out.extend_from_slice(&CHUNK_JSON.to_le_bytes());
    out.extend_from_slice(json);
    out.resize(20 + json_padded, b' ');
    if !bin.is_empty() {
        out.extend_from_slice(&(bin_padded as u32).to_le_bytes());
        out.extend_from_slice(&CHUNK_BIN.to_le_bytes());
        out.extend_from_slice(bin);
        out.resize(total, 0);
    }
    out
}

/// Decodes the payload of a `data:` URI, base64 or percent-free plain text.
pub(crate) fn decode_data_uri(uri: &str) -> Option<Vec<u8>> {
    let rest = uri.strip_prefix("data:")?;
    let (header, payload) = rest.split_once(',')?;
    if header.ends_with(";base64") {
        decode_base64(payload)
    } else {
        Some(payload.as_bytes().to_vec())
    }
}

/// Decodes standard base64 (padding optional); `None` on any other character.
fn decode_base64(text: &str) -> Option<Vec<u8>> {
    fn value(c: u8) -> Option<u32> {
        match c {
            b'A'..=b'Z' => Some(u32::from(c - b'A')),
            b'a'..=b'z' => Some(u32::from(c - b'a') + 26),
            b'0'..=b'9' => Some(u32::from(c - b'0') + 52),
            b'+' | b'-' => Some(62),
            b'/' | b'_' => Some(63),
            _ => None,
        }
    }
    let digits = text.trim_end_matches('=').as_bytes();
    let mut out = Vec::with_capacity(digits.len() * 3 / 4);
    for group in digits.chunks(4) {
        if group.len() == 1 {
            return None;
        }
        let mut word = 0u32;
        for (i, c) in group.iter().enumerate() {
            word |= value(*c)? << (18 - 6 * i);
        }
        let bytes = word.to_be_bytes();
        out.extend_from_slice(&bytes[1..group.len()]);
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_written_glb_reads_back_with_its_padding() {
        let glb = write_glb(br#"{"asset":{"version":"2.0"}}"#, &[1, 2, 3, 4, 5]);
        assert_eq!(glb.len() % 4, 0);
        assert_eq!(u32_at(&glb, 8), Some(glb.len() as u32));
        let parts = read(&glb).unwrap();
        assert_eq!(
            parts.json,
            br#"{"asset":{"version":"2.0"}}  "#.as_slice().get(..28).unwrap()
        );
        assert_eq!(parts.bin, Some([1u8, 2, 3, 4, 5, 0, 0, 0].as_slice()));
    }

    #[test]
    fn cut_files_and_strangers_are_told_apart() {
        let glb = write_glb(b"{}", &[9; 16]);
        for cut in [5, 11, 15, 30] {
            assert!(
                matches!(read(&glb[..cut]), Err(LoadError::Truncated(_))),
                "cut at {cut}"
            );
        }
        assert!(matches!(read(b"PK\x03\x04zip"), Err(LoadError::NotGltf)));
        assert!(matches!(read(b""), Err(LoadError::Truncated(_))));
        assert!(read(b"  {\"asset\":{}}").is_ok());
        assert_eq!(read(b"\xEF\xBB\xBF{}").unwrap().json, b"{}");
        let padded_with_nuls = write_glb(b"{}\0\0", &[]);
        assert_eq!(read(&padded_with_nuls).unwrap().json, b"{}");
    }

    #[test]
    fn base64_data_uris_decode() {
        assert_eq!(
            decode_data_uri("data:application/octet-stream;base64,AAECAw=="),
            Some(vec![0, 1, 2, 3])
        );
        assert_eq!(
            decode_data_uri("data:application/gltf-buffer;base64,TWFu"),
            Some(b"Man".to_vec())
        );
        assert_eq!(decode_data_uri("data:;base64,TWE"), Some(b"Ma".to_vec()));
        assert_eq!(decode_data_uri("data:;base64,T*=="), None);
        assert_eq!(decode_data_uri("file.bin"), None);
    }
}
