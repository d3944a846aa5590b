//! Contact sheets: frames laid out in a grid, for looking at an animation at once.

use crate::label::{draw_text, text_size};
use crate::{Image, RenderError};

/// The gap between frames on a sheet, in pixels.
const GAP: u32 = 4;
/// The colour of the sheet behind the frames.
const SHEET: [u8; 4] = [40, 40, 44, 255];

/// Lays `images` (all the same size) out in rows of `columns`, left to right
/// and top to bottom, with a small gap between them; `labels` (one per image, or none)
/// are drawn small in each frame's lower-left corner, e.g. the frame's time.
pub fn contact_sheet(
    images: &[Image],
    labels: &[String],
    columns: u32,
) -> Result<Image, RenderError> {
    let first = images
        .first()
        .ok_or_else(|| RenderError::ContactSheet("no images were given".to_owned()))?;
    if columns == 0 {
        return Err(RenderError::ContactSheet(
            "the sheet needs at least one column".to_owned(),
        ));
    }
    let (w, h) = (first.width(), first.height());
    if let Some(other) = images.iter().find(|i| (i.width(), i.height()) != (w, h)) {
        return Err(RenderError::ContactSheet(format!(
            "the images differ in size ({w}×{h} and {}×{})",
            other.width(),
            other.height()
        )));
    }
    if !labels.is_empty() && labels.len() != images.len() {
        return Err(RenderError::ContactSheet(format!(
            "{} labels for {} images",
            labels.len(),
            images.len()
        )));
    }
    let count = images.len() as u32;
    let columns = columns.min(count);
    let rows = count.div_ceil(columns);
    let mut sheet = Image::filled(columns * (w + GAP) + GAP, rows * (h + GAP) + GAP, SHEET);
    for (i, image) in images.iter().enumerate() {
        let i = i as u32;
        let x0 = GAP + (i % columns) * (w + GAP);
        let y0 = GAP + (i / columns) * (h + GAP);
        for y in 0..h {
            for x in 0..w {
                if let Some(p) = image.pixel(x, y) {
                    sheet.set_pixel(x0 + x, y0 + y, p);
                }
            }
        }
        if let Some(label) = labels.get(i as usize) {
            // About a thirtieth of the frame's height: small, readable at a glance.
            let scale = (h / 90).max(1);
            let (_, th) = text_size(label, scale);
            draw_text(
                &mut sheet,
                x0 + scale,
                (y0 + h).saturating_sub(th + scale),
                label,
                scale,
            );
        }
    }
    Ok(sheet)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_go_left_to_right_then_down() {
        let images: Vec<Image> = (0..3)
            .map(|i| Image::filled(2, 2, [i * 100, 0, 0, 255]))
            .collect();
        let sheet = contact_sheet(&images, &[], 2).unwrap();
        assert_eq!((sheet.width(), sheet.height()), (2 * 6 + 4, 2 * 6 + 4));
        assert_eq!(sheet.pixel(GAP, GAP), Some([0, 0, 0, 255]));
        assert_eq!(sheet.pixel(GAP + 6, GAP), Some([100, 0, 0, 255]));
        assert_eq!(sheet.pixel(GAP, GAP + 6), Some([200, 0, 0, 255]));
        assert_eq!(sheet.pixel(GAP + 6, GAP + 6), Some(SHEET));
        assert!(contact_sheet(&[], &[], 2).is_err());
        assert!(contact_sheet(&images, &["0 s".to_owned()], 2).is_err());
        let big: Vec<Image> = (0..2)
            .map(|_| Image::filled(96, 96, [90, 90, 90, 255]))
            .collect();
        let labelled = contact_sheet(&big, &["0 s".to_owned(), "1.5 s".to_owned()], 2).unwrap();
        let plain = contact_sheet(&big, &[], 2).unwrap();
        assert_ne!(labelled.pixels(), plain.pixels(), "labels are drawn");
        // In the lower-left corner of each frame, and nowhere near the top.
        assert_eq!(
            labelled.pixel(GAP + 50, GAP + 5),
            plain.pixel(GAP + 50, GAP + 5)
        );
    }
}
