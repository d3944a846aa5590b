//! Rendered images: 8-bit sRGB RGBA pixels, row 0 at the top, and their
//! deterministic PNG encoding.

use std::path::Path;

use crate::RenderError;

/// An RGBA image, 8 bits per channel, sRGB, rows top to bottom.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    width: u32,
    height: u32,
    pixels: Vec<u8>,
}

impl Image {
    /// An image of `width` × `height` pixels, all `fill`.
    pub fn filled(width: u32, height: u32, fill: [u8; 4]) -> Image {
        Image {
            width,
            height,
            pixels: fill.repeat(width as usize * height as usize),
        }
    }

    /// An image from its pixels (`width · height · 4` bytes), or `None` when the length differs.
    pub fn from_rgba(width: u32, height: u32, pixels: Vec<u8>) -> Option<Image> {
        (pixels.len() == width as usize * height as usize * 4).then_some(Image {
            width,
            height,
            pixels,
        })
    }

    /// The width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// The height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The pixels, RGBA, row by row from the top.
    pub fn pixels(&self) -> &[u8] {
        &self.pixels
    }

    /// The pixel at column `x`, row `y` (from the top), or `None` outside the image.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let at = (y as usize * self.width as usize + x as usize) * 4;
        let p = &self.pixels[at..at + 4];
        Some([p[0], p[1], p[2], p[3]])
    }

    /// Sets the pixel at column `x`, row `y`; outside the image it does nothing.
    pub fn set_pixel(&mut self, x: u32, y: u32, value: [u8; 4]) {
        if x < self.width && y < self.height {
            let at = (y as usize * self.width as usize + x as usize) * 4;
            self.pixels[at..at + 4].copy_from_slice(&value);
        }
    }

    /// The image as PNG bytes: the same pixels always give the same bytes.
    ///
    /// Encoded for speed (the png crate's fast deflate and filter): a frame of a
    /// render encodes several times faster than at the default level, for files about
    /// a third larger.
    pub fn to_png(&self) -> Result<Vec<u8>, RenderError> {
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, self.width, self.height);
        encoder.set_compression(png::Compression::Fast);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        let mut writer = encoder
            .write_header()
            .map_err(|e| RenderError::Png(e.to_string()))?;
        writer
            .write_image_data(&self.pixels)
            .map_err(|e| RenderError::Png(e.to_string()))?;
        writer
            .finish()
            .map_err(|e| RenderError::Png(e.to_string()))?;
        Ok(out)
    }

    /// Writes the image as a PNG file at `path`.
    pub fn save_png(&self, path: &Path) -> Result<(), RenderError> {
        let bytes = self.to_png()?;
        std::fs::write(path, bytes)
            .map_err(|e| RenderError::Io(format!("cannot write {}: {e}", path.display())))
    }

    /// Reads an 8-bit RGBA or RGB PNG (as [`to_png`](Self::to_png) writes).
    pub fn from_png(bytes: &[u8]) -> Result<Image, RenderError> {
        let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        decoder.set_transformations(png::Transformations::EXPAND);
        let mut reader = decoder
            .read_info()
            .map_err(|e| RenderError::Png(e.to_string()))?;
        let size = reader
            .output_buffer_size()
            .ok_or_else(|| RenderError::Png("the image is too large".to_owned()))?;
        let mut buffer = vec![0; size];
        let info = reader
            .next_frame(&mut buffer)
            .map_err(|e| RenderError::Png(e.to_string()))?;
        buffer.truncate(info.buffer_size());
        if info.bit_depth != png::BitDepth::Eight {
            return Err(RenderError::Png("only 8-bit PNGs are read".to_owned()));
        }
        let pixels = match info.color_type {
            png::ColorType::Rgba => buffer,
            png::ColorType::Rgb => buffer
                .chunks_exact(3)
                .flat_map(|p| [p[0], p[1], p[2], 255])
                .collect(),
            other => return Err(RenderError::Png(format!("{other:?} PNGs are not read"))),
        };
        Image::from_rgba(info.width, info.height, pixels)
            .ok_or_else(|| RenderError::Png("the pixel data has the wrong length".to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_round_trips_and_is_deterministic() {
        let mut image = Image::filled(3, 2, [10, 20, 30, 255]);
        image.set_pixel(2, 1, [200, 100, 0, 128]);
        let a = image.to_png().unwrap();
        assert_eq!(a, image.to_png().unwrap());
        assert_eq!(Image::from_png(&a).unwrap(), image);
    }
}
