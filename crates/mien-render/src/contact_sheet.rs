//! Contact sheets: frames laid out in a grid, for looking at an animation at once.

use crate::{Image, RenderError};

/// The gap between frames on a sheet, in pixels.
const GAP: u32 = 4;
/// The colour of the sheet behind the frames.
const SHEET: [u8; 4] = [40, 40, 44, 255];

/// Lays `images` (all the same size) out in rows of `columns`, left to right
/// and top to bottom, with a small gap between them.
pub fn contact_sheet(images: &[Image], columns: u32) -> Result<Image, RenderError> {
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
        let sheet = contact_sheet(&images, 2).unwrap();
        assert_eq!((sheet.width(), sheet.height()), (2 * 6 + 4, 2 * 6 + 4));
        assert_eq!(sheet.pixel(GAP, GAP), Some([0, 0, 0, 255]));
        assert_eq!(sheet.pixel(GAP + 6, GAP), Some([100, 0, 0, 255]));
        assert_eq!(sheet.pixel(GAP, GAP + 6), Some([200, 0, 0, 255]));
        assert_eq!(sheet.pixel(GAP + 6, GAP + 6), Some(SHEET));
        assert!(contact_sheet(&[], 2).is_err());
    }
}
