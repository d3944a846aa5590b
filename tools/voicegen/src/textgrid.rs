//! Writes a Praat TextGrid in the long text format.

use crate::align::Interval;
use std::fmt::Write;

/// Quotes `text` for a TextGrid string (a `"` is doubled).
fn quote(text: &str) -> String {
    format!("\"{}\"", text.replace('"', "\"\""))
}

/// The long-format TextGrid of `tiers` (name, intervals in samples) over a clip of
/// `total` samples at `rate` Hz; times are seconds at full precision.
pub fn write(tiers: &[(&str, &[Interval])], total: usize, rate: u32) -> String {
    let secs = |s: usize| s as f64 / f64::from(rate);
    let mut out = String::new();
    let xmax = secs(total);
    let _ = writeln!(out, "File type = \"ooTextFile\"");
    let _ = writeln!(out, "Object class = \"TextGrid\"");
    let _ = writeln!(out);
    let _ = writeln!(out, "xmin = 0");
    let _ = writeln!(out, "xmax = {xmax}");
    let _ = writeln!(out, "tiers? <exists>");
    let _ = writeln!(out, "size = {}", tiers.len());
    let _ = writeln!(out, "item []:");
    for (n, (name, intervals)) in tiers.iter().enumerate() {
        let _ = writeln!(out, "    item [{}]:", n + 1);
        let _ = writeln!(out, "        class = \"IntervalTier\"");
        let _ = writeln!(out, "        name = {}", quote(name));
        let _ = writeln!(out, "        xmin = 0");
        let _ = writeln!(out, "        xmax = {xmax}");
        let _ = writeln!(out, "        intervals: size = {}", intervals.len());
        for (i, iv) in intervals.iter().enumerate() {
            let _ = writeln!(out, "        intervals [{}]:", i + 1);
            let _ = writeln!(out, "            xmin = {}", secs(iv.start));
            let _ = writeln!(out, "            xmax = {}", secs(iv.end));
            let _ = writeln!(out, "            text = {}", quote(&iv.text));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_format_header_and_intervals() {
        let iv = vec![
            Interval {
                start: 0,
                end: 50,
                text: String::new(),
            },
            Interval {
                start: 50,
                end: 100,
                text: "a\"b".into(),
            },
        ];
        let tg = write(&[("phones", &iv)], 100, 100);
        assert!(tg.starts_with("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n"));
        assert!(tg.contains("xmax = 1\n"));
        assert!(tg.contains("intervals: size = 2\n"));
        assert!(tg.contains("xmin = 0.5\n"));
        assert!(tg.contains("text = \"a\"\"b\"\n"));
    }
}
