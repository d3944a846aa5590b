//! The formats `mien lines` writes each line in, and the file each is written to.

use std::fmt;
use std::str::FromStr;

/// One output format of `mien lines`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum LineFormat {
    /// `weights.csv`: Live Link Face's CSV layout.
    ArkitCsv,
    /// `weights.json`: Audio2Face's blend-shape export layout.
    A2fJson,
    /// `animation.glb`: the face with the animation, as `mien bake` writes it.
    Glb,
    /// `animation_only.glb`: the animation on the face's names, with minimal geometry.
    GlbAnim,
    /// `channels.csv`: every frame's channels, as `mien play` writes them.
    Channels,
    /// `animation.vrma`: VRM Animation, the VRM presets' weights and the gaze, for any VRM avatar.
    Vrma,
}

impl LineFormat {
    /// Every format, in the order of its files in a line's summary.
    pub const ALL: [LineFormat; 6] = [
        LineFormat::ArkitCsv,
        LineFormat::A2fJson,
        LineFormat::Glb,
        LineFormat::GlbAnim,
        LineFormat::Channels,
        LineFormat::Vrma,
    ];

    /// The name `--formats` takes.
    pub fn name(self) -> &'static str {
        match self {
            LineFormat::ArkitCsv => "arkit-csv",
            LineFormat::A2fJson => "a2f-json",
            LineFormat::Glb => "glb",
            LineFormat::GlbAnim => "glb-anim",
            LineFormat::Channels => "channels",
            LineFormat::Vrma => "vrma",
        }
    }

    /// The file it is written to in the line's folder.
    pub fn file(self) -> &'static str {
        match self {
            LineFormat::ArkitCsv => "weights.csv",
            LineFormat::A2fJson => "weights.json",
            LineFormat::Glb => "animation.glb",
            LineFormat::GlbAnim => "animation_only.glb",
            LineFormat::Channels => "channels.csv",
            LineFormat::Vrma => "animation.vrma",
        }
    }

    /// Whether it needs the face (and its binding).
    pub fn needs_face(self) -> bool {
        matches!(self, LineFormat::Glb | LineFormat::GlbAnim)
    }
}

impl fmt::Display for LineFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A set of formats, in [`LineFormat::ALL`] order, each once.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Formats(pub Vec<LineFormat>);

impl FromStr for Formats {
    type Err = String;

    /// Parses a comma-separated list: `arkit-csv,channels`.
    fn from_str(text: &str) -> Result<Formats, String> {
        let mut picked = Vec::new();
        for name in text.split(',').map(str::trim) {
            let format = LineFormat::ALL
                .into_iter()
                .find(|f| f.name() == name)
                .ok_or_else(|| {
                    let known: Vec<&str> = LineFormat::ALL.iter().map(|f| f.name()).collect();
                    format!(
                        "unknown format {name:?} (formats: {}; comma-separated)",
                        known.join(", ")
                    )
                })?;
            if !picked.contains(&format) {
                picked.push(format);
            }
        }
        picked.sort();
        Ok(Formats(picked))
    }
}

impl Formats {
    /// Whether any format needs the face.
    pub fn need_face(&self) -> bool {
        self.0.iter().any(|f| f.needs_face())
    }

    /// The list as `--formats` takes it.
    pub fn names(&self) -> String {
        self.0
            .iter()
            .map(|f| f.name())
            .collect::<Vec<_>>()
            .join(",")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_parse_in_one_order() {
        let f: Formats = "channels, arkit-csv,channels".parse().unwrap();
        assert_eq!(f.0, [LineFormat::ArkitCsv, LineFormat::Channels]);
        assert_eq!(f.names(), "arkit-csv,channels");
        assert!(!f.need_face());
        let e = "arkit-csv,fbx".parse::<Formats>().unwrap_err();
        assert!(e.starts_with("unknown format \"fbx\""), "{e}");
        assert!("glb-anim".parse::<Formats>().unwrap().need_face());
    }
}
