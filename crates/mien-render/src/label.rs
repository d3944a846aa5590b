//! Small text on images: the times on a contact sheet, in a built-in 3×5 pixel font
//! (digits, the point, the colon, the minus, space and `s`), drawn scaled.

use crate::Image;

/// The glyph rows of one character, top to bottom, three bits each (left bit first).
fn glyph(c: char) -> Option<[u8; 5]> {
    Some(match c {
        '0' => [0b111, 0b101, 0b101, 0b101, 0b111],
        '1' => [0b010, 0b110, 0b010, 0b010, 0b111],
        '2' => [0b111, 0b001, 0b111, 0b100, 0b111],
        '3' => [0b111, 0b001, 0b111, 0b001, 0b111],
        '4' => [0b101, 0b101, 0b111, 0b001, 0b001],
        '5' => [0b111, 0b100, 0b111, 0b001, 0b111],
        '6' => [0b111, 0b100, 0b111, 0b101, 0b111],
        '7' => [0b111, 0b001, 0b010, 0b010, 0b010],
        '8' => [0b111, 0b101, 0b111, 0b101, 0b111],
        '9' => [0b111, 0b101, 0b111, 0b001, 0b111],
        '.' => [0b000, 0b000, 0b000, 0b000, 0b010],
        ':' => [0b000, 0b010, 0b000, 0b010, 0b000],
        '-' => [0b000, 0b000, 0b111, 0b000, 0b000],
        's' => [0b011, 0b100, 0b010, 0b001, 0b110],
        ' ' => [0; 5],
        _ => return None,
    })
}

/// The size in pixels of `text` drawn at `scale`: (width, height), with a one-pixel
/// (scaled) margin around it.
pub fn text_size(text: &str, scale: u32) -> (u32, u32) {
    let n = text.chars().count() as u32;
    ((n * 4 + 1) * scale, 7 * scale)
}

/// Draws `text` with its top-left corner at (`x`, `y`) on a dark box, in light pixels
/// `scale` times the font's size; characters the font lacks are left blank.
pub fn draw_text(image: &mut Image, x: u32, y: u32, text: &str, scale: u32) {
    const INK: [u8; 4] = [240, 240, 240, 255];
    const BOX: [u8; 4] = [20, 20, 24, 255];
    let scale = scale.max(1);
    let (w, h) = text_size(text, scale);
    for py in y..(y + h).min(image.height()) {
        for px in x..(x + w).min(image.width()) {
            image.set_pixel(px, py, BOX);
        }
    }
    for (k, c) in text.chars().enumerate() {
        let Some(rows) = glyph(c) else { continue };
        let gx = x + (1 + 4 * k as u32) * scale;
        for (r, bits) in rows.iter().enumerate() {
            for col in 0..3u32 {
                if bits & (0b100 >> col) == 0 {
                    continue;
                }
                let (x0, y0) = (gx + col * scale, y + (1 + r as u32) * scale);
                for py in y0..(y0 + scale).min(image.height()) {
                    for px in x0..(x0 + scale).min(image.width()) {
                        image.set_pixel(px, py, INK);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn digits_are_drawn_in_ink_on_a_box() {
        let mut image = Image::filled(40, 20, [255, 0, 0, 255]);
        draw_text(&mut image, 2, 3, "1.5 s", 2);
        let (w, h) = text_size("1.5 s", 2);
        assert_eq!((w, h), (42, 14));
        // The box covers the text's area; outside it the image is untouched.
        assert_eq!(image.pixel(2, 3), Some([20, 20, 24, 255]));
        assert_eq!(image.pixel(1, 3), Some([255, 0, 0, 255]));
        assert_eq!(image.pixel(2, 17), Some([255, 0, 0, 255]));
        // The `1`'s top-middle pixel (row 0, column 1) is ink.
        assert_eq!(image.pixel(2 + 2 + 2, 3 + 2), Some([240, 240, 240, 255]));
        // Its top-left pixel is not.
        assert_eq!(image.pixel(2 + 2, 3 + 2), Some([20, 20, 24, 255]));
        let inked = |text: &str| {
            let mut i = Image::filled(40, 20, [0, 0, 0, 255]);
            draw_text(&mut i, 0, 0, text, 1);
            i.pixels().chunks(4).filter(|p| p[0] == 240).count()
        };
        assert_ne!(
            inked("0.25 s"),
            inked("0.75 s"),
            "different times look different"
        );
    }
}
