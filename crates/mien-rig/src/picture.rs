//! A face's images decoded to RGBA: PNG, JPEG and WebP (lossy, lossless, with
//! alpha; `EXT_texture_webp`) through the `image` crate, KTX2 with Basis Universal (ETC1S or UASTC, as `KHR_texture_basisu` stores
//! them) through the `basisu` transcoder; anything else is refused by name.

/// The largest side of an image mien decodes.
const MAX_SIDE: u32 = 8192;

/// A decoded image: 8-bit RGBA rows, top row first, as the file stores its
/// colours (sRGB for base colours, linear for normal maps).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Picture {
    /// The width in pixels.
    pub width: u32,
    /// The height in pixels.
    pub height: u32,
    /// `width × height × 4` bytes.
    pub rgba: Vec<u8>,
}

/// `mime` as a static string where it is a MIME type of the images glTF faces hold
/// (those mien decodes, and AVIF, which it names when it cannot).
pub(crate) fn known_mime(mime: &str) -> Option<&'static str> {
    [
        "image/png",
        "image/jpeg",
        "image/ktx2",
        "image/webp",
        "image/avif",
    ]
    .into_iter()
    .find(|m| *m == mime)
}

/// The kind of image in `bytes`, from its magic number.
pub(crate) fn sniff(bytes: &[u8]) -> Option<&'static str> {
    if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        Some("image/png")
    } else if bytes.starts_with(&[0xFF, 0xD8, 0xFF]) {
        Some("image/jpeg")
    } else if bytes.len() >= 12 && &bytes[..4] == b"RIFF" && &bytes[8..12] == b"WEBP" {
        Some("image/webp")
    } else if bytes.starts_with(b"\xABKTX 20\xBB\r\n\x1a\n") {
        Some("image/ktx2")
    } else if bytes.len() >= 12 && &bytes[4..12] == b"ftypavif" {
        Some("image/avif")
    } else {
        None
    }
}

/// Decodes `bytes` (its kind found by its magic number, else `mime`).
pub fn decode(bytes: &[u8], mime: Option<&str>) -> Result<Picture, String> {
    let kind = sniff(bytes).or(mime.and_then(known_mime));
    let picture = match kind {
        Some("image/png") => raster(bytes, image::ImageFormat::Png, "PNG")?,
        Some("image/jpeg") => raster(bytes, image::ImageFormat::Jpeg, "JPEG")?,
        Some("image/webp") => raster(bytes, image::ImageFormat::WebP, "WebP")?,
        Some("image/ktx2") => basis(bytes)?,
        Some(other) => {
            return Err(format!(
                "it is {other}, which mien does not decode (it reads PNG, JPEG, WebP and KTX2 with Basis Universal)"
            ));
        }
        None => {
            return Err(
                "it is no image mien knows (it reads PNG, JPEG, WebP and KTX2 with Basis Universal)"
                    .to_owned(),
            );
        }
    };
    Ok(picture)
}

/// Decodes a PNG, JPEG or WebP (`name` in messages).
fn raster(bytes: &[u8], format: image::ImageFormat, name: &str) -> Result<Picture, String> {
    let mut reader = image::ImageReader::with_format(std::io::Cursor::new(bytes), format);
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_SIDE);
    limits.max_image_height = Some(MAX_SIDE);
    reader.limits(limits);
    let decoded = reader
        .decode()
        .map_err(|e| format!("its {name} data is damaged or cut short ({e})"))?
        .to_rgba8();
    Ok(Picture {
        width: decoded.width(),
        height: decoded.height(),
        rgba: decoded.into_raw(),
    })
}

/// Transcodes level 0 of a Basis Universal `.ktx2` to RGBA.
fn basis(bytes: &[u8]) -> Result<Picture, String> {
    let texture = basisu::Transcoder::new(bytes)
        .map_err(|e| format!("a KTX2 file mien cannot read ({e:?})"))?;
    let (width, height) = texture.base_dimensions();
    if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
        return Err(format!(
            "a KTX2 image of {width}×{height} (mien reads sides of 1..={MAX_SIDE})"
        ));
    }
    let rgba = texture
        .transcode(0, basisu::TargetFormat::Rgba32, basisu::DecodeFlags::NONE)
        .map_err(|e| format!("its Basis Universal data does not transcode ({e:?})"))?;
    if rgba.len() != width as usize * height as usize * 4 {
        return Err("its transcoded pixels do not fill the image".to_owned());
    }
    Ok(Picture {
        width,
        height,
        rgba,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_png_decodes_and_strangers_are_named() {
        let mut png = Vec::new();
        let image = image::RgbaImage::from_fn(3, 2, |x, y| {
            image::Rgba([x as u8 * 80, y as u8 * 200, 7, 255])
        });
        image
            .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
            .unwrap();
        let picture = decode(&png, None).unwrap();
        assert_eq!((picture.width, picture.height), (3, 2));
        assert_eq!(&picture.rgba[4 * 4..4 * 5], &[80, 200, 7, 255]);
        let avif = b"\0\0\0\x1cftypavif\0\0\0\0";
        assert!(decode(avif, None).unwrap_err().contains("image/avif"));
        assert!(
            decode(b"\xABKTX 20\xBB\r\n\x1a\n\0\0", None)
                .unwrap_err()
                .contains("KTX2")
        );
        assert!(
            decode(b"hello", Some("image/gif"))
                .unwrap_err()
                .contains("no image")
        );
    }

    /// The KTX2 fixtures, encoded by Basis Universal's own `basisu` (1.15) from a
    /// 128×128 gradient: red falling and blue rising from top to bottom, green
    /// waving across.
    fn gradient(x: u32, y: u32) -> [f32; 3] {
        let (x, y) = (x as f32, y as f32 / 128.0);
        [
            230.0 - 150.0 * y,
            140.0 + 50.0 * (x / 6.0).sin(),
            90.0 + 140.0 * y,
        ]
    }

    #[test]
    fn real_etc1s_and_uastc_ktx2_files_decode_to_their_image() {
        let dir =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/faces");
        for (name, tolerance) in [("gradient_etc1s.ktx2", 6.0), ("gradient_uastc.ktx2", 1.5)] {
            let bytes = std::fs::read(dir.join(name)).unwrap();
            let picture = decode(&bytes, None).unwrap();
            assert_eq!((picture.width, picture.height), (128, 128), "{name}");
            let mut error = 0.0;
            for (i, p) in picture.rgba.chunks_exact(4).enumerate() {
                let want = gradient(i as u32 % 128, i as u32 / 128);
                for c in 0..3 {
                    error += (f32::from(p[c]) - want[c]).abs();
                }
                assert_eq!(p[3], 255, "{name}");
            }
            let mean = error / (128.0 * 128.0 * 3.0);
            assert!(mean < tolerance, "{name}: mean error {mean}");
            // A truncated file is refused, not read past its end.
            assert!(decode(&bytes[..bytes.len() / 2], None).is_err(), "{name}");
        }
    }

    /// The mean error of `picture` against the gradient, per channel value, over
    /// its opaque pixels (an encoder may drop the colour under clear ones), and
    /// its alpha values.
    fn gradient_error(picture: &Picture) -> (f32, Vec<u8>) {
        assert_eq!((picture.width, picture.height), (128, 128));
        let (mut error, mut count) = (0.0, 0.0);
        let mut alpha = Vec::new();
        for (i, p) in picture.rgba.chunks_exact(4).enumerate() {
            alpha.push(p[3]);
            if p[3] < 128 {
                continue;
            }
            let want = gradient(i as u32 % 128, i as u32 / 128);
            for c in 0..3 {
                error += (f32::from(p[c]) - want[c]).abs();
            }
            count += 3.0;
        }
        (error / count, alpha)
    }

    #[test]
    fn real_lossy_lossless_and_alpha_webp_files_decode_to_their_image() {
        let dir =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/faces");
        for (name, tolerance) in [
            ("gradient_lossy.webp", 4.0),
            ("gradient_lossless.webp", 0.5),
            ("gradient_alpha.webp", 4.0),
        ] {
            let bytes = std::fs::read(dir.join(name)).unwrap();
            let picture = decode(&bytes, Some("image/webp")).unwrap();
            let (mean, alpha) = gradient_error(&picture);
            assert!(mean < tolerance, "{name}: mean error {mean}");
            if name == "gradient_alpha.webp" {
                // Opaque on the left half, clear on the right.
                for (i, a) in alpha.iter().enumerate() {
                    let want = if i % 128 < 64 { 255 } else { 0 };
                    assert!(a.abs_diff(want) <= 8, "{name}: alpha {a} at {i}");
                }
            } else {
                assert!(alpha.iter().all(|&a| a == 255), "{name}");
            }
            assert!(decode(&bytes[..bytes.len() / 2], None).is_err(), "{name}");
        }
        let cut = std::fs::read(dir.join("gradient_lossy.webp")).unwrap();
        let message = decode(&cut[..40], None).unwrap_err();
        assert!(
            message.starts_with("its WebP data is damaged or cut short"),
            "{message}"
        );
    }
}
