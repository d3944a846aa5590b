//! One line of `mien lines` made into its files: the work every line shares (template,
//! rule set, ARKit weights, faces and their bindings) built once, and the per-line step
//! that reads the line's files, gives the template its voice and writes each format.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use mien_core::limits::{MAX_BINARY_BYTES, MAX_TEXT_BYTES};
use mien_core::quote_token;
use mien_files::FileAccess;
use mien_rig::{ArkitWeights, Face, animation_only};
use mien_timeline::{AnalysisFile, CueFile, Template, Voice, VoiceFiles, VoiceOptions};
use sha2::{Digest, Sha256};

use crate::face_arg::{self, BoundFace};
use crate::lines_csv::{At, LineSpec};
use crate::lines_formats::{Formats, LineFormat};
use crate::{bake, play};

/// A face bound once for every line that uses it.
struct FaceEntry {
    /// The face and its binding, or why it could not be loaded.
    bound: Result<BoundFace, String>,
    /// The face reduced for `glb-anim`, when that format is asked for.
    reduced: Option<Result<Face, String>>,
    /// The hash of the face file's bytes (zeros for the shipped head), for the line's key.
    hash: [u8; 32],
}

/// What every line shares.
pub struct Shared {
    /// The template.
    pub template: Template,
    /// The formats to write.
    pub formats: Formats,
    /// LINES.csv's name in messages.
    pub csv_name: String,
    arkit: ArkitWeights,
    access: FileAccess,
    maps: Vec<PathBuf>,
    /// The audio analysis parameter file for lines without cues (path, bytes), if given.
    analysis: Option<(PathBuf, Vec<u8>)>,
    /// Faces by path (`None`: the template's own, else the shipped head).
    faces: Mutex<BTreeMap<Option<PathBuf>, Arc<FaceEntry>>>,
    /// The hash of everything every line's output depends on besides the line's own files.
    shared_key: [u8; 32],
}

/// A line's files, read, and the key of everything its output depends on.
pub struct Inputs {
    audio: Vec<u8>,
    cues: Option<Vec<u8>>,
    face: Option<Arc<FaceEntry>>,
    /// The SHA-256 (hex) of the line's inputs and the shared work: equal keys, equal outputs.
    pub key: String,
}

/// A line made into its files.
pub struct Rendered {
    /// The line's length (seconds).
    pub duration_s: f64,
    /// Its number of frames.
    pub frames: usize,
    /// Each format's file name and bytes, in [`LineFormat::ALL`] order.
    pub files: Vec<(&'static str, Vec<u8>)>,
    /// Warnings its files gave.
    pub warnings: Vec<String>,
}

/// Feeds `bytes` to `hasher` with its length first, so that fields cannot run together.
fn feed(hasher: &mut Sha256, bytes: &[u8]) {
    hasher.update((bytes.len() as u64).to_le_bytes());
    hasher.update(bytes);
}

impl Shared {
    /// The shared work for `template` (whose text is `template_text`) written in
    /// `formats`; the template's face is loaded now when a format needs it.
    pub fn new(
        template: Template,
        template_text: &[u8],
        formats: Formats,
        csv_name: String,
        maps: Vec<PathBuf>,
        analysis: Option<(PathBuf, Vec<u8>)>,
        access: FileAccess,
    ) -> Result<Shared, String> {
        let mut hasher = Sha256::new();
        feed(&mut hasher, b"mien lines 1");
        feed(&mut hasher, env!("CARGO_PKG_VERSION").as_bytes());
        feed(&mut hasher, template_text);
        feed(
            &mut hasher,
            format!("{:?}", template.timeline().rules).as_bytes(),
        );
        feed(
            &mut hasher,
            format!("{:?}", template.timeline().mix).as_bytes(),
        );
        feed(&mut hasher, formats.names().as_bytes());
        for map in &maps {
            feed(
                &mut hasher,
                &access
                    .read(map, MAX_TEXT_BYTES, "a rig map")
                    .unwrap_or_default(),
            );
        }
        let shared = Shared {
            template,
            formats,
            csv_name,
            arkit: ArkitWeights::shipped(),
            access,
            maps,
            analysis,
            faces: Mutex::new(BTreeMap::new()),
            shared_key: hasher.finalize().into(),
        };
        if shared.formats.need_face() {
            shared.face(None).bound.as_ref().map_err(Clone::clone)?;
        }
        Ok(shared)
    }

    /// The face at `path` (`None`: the template's), loaded and bound the first time.
    fn face(&self, path: Option<&Path>) -> Arc<FaceEntry> {
        let key = path.map(Path::to_path_buf);
        if let Some(entry) = self.faces.lock().ok().and_then(|f| f.get(&key).cloned()) {
            return entry;
        }
        let character = self.template.character();
        let bound = face_arg::load_for(character, path, &self.maps, &self.access)
            .map_err(|e| e.to_string());
        let file = path.or(character.face.as_deref());
        let hash = file
            .and_then(|f| self.access.read(f, MAX_BINARY_BYTES, "a face").ok())
            .map_or([0; 32], |bytes| Sha256::digest(&bytes).into());
        let reduced = self
            .formats
            .0
            .contains(&LineFormat::GlbAnim)
            .then(|| match &bound {
                Ok(b) => animation_only(&b.face).map_err(|e| format!("{}: {e}", b.source.label())),
                Err(e) => Err(e.clone()),
            });
        let entry = Arc::new(FaceEntry {
            bound,
            reduced,
            hash,
        });
        if let Ok(mut faces) = self.faces.lock() {
            faces.entry(key).or_insert_with(|| entry.clone());
        }
        entry
    }

    /// `message` placed at `at` in LINES.csv.
    fn at(&self, at: At, message: &str) -> String {
        mien_core::LocatedError::new(&self.csv_name, at.line, at.column, message).to_string()
    }

    /// Reads the files of `spec` and computes its key; a missing or unreadable file is
    /// the line's failure.
    pub fn read(&self, spec: &LineSpec) -> Result<Inputs, String> {
        let Some((audio_written, audio_path)) = &spec.audio else {
            return Err(self.at(
                spec.at("audio"),
                "the audio field is empty; every line needs its recording",
            ));
        };
        if let Some(arc) = &spec.arc
            && !self.template.track_names().any(|t| t == arc)
        {
            let known: Vec<String> = self
                .template
                .track_names()
                .map(|t| format!("`{}`", quote_token(t)))
                .collect();
            return Err(self.at(
                spec.at("arc"),
                &format!(
                    "no track `{}` in the template (tracks: {})",
                    quote_token(arc),
                    if known.is_empty() {
                        "none".to_owned()
                    } else {
                        known.join(", ")
                    }
                ),
            ));
        }
        let audio = self
            .access
            .read(audio_path, MAX_BINARY_BYTES, "the audio file")
            .map_err(|e| self.at(spec.at("audio"), &e.to_string()))?;
        let cues = match &spec.cues {
            Some((_, path)) => Some(
                self.access
                    .read(path, MAX_TEXT_BYTES, "the cue file")
                    .map_err(|e| self.at(spec.at("cues"), &e.to_string()))?,
            ),
            None => None,
        };
        let face = if self.formats.need_face() {
            let entry = self.face(spec.face.as_ref().map(|(_, p)| p.as_path()));
            if let Err(e) = &entry.bound {
                return Err(match &spec.face {
                    Some(_) => self.at(spec.at("face"), e),
                    None => e.clone(),
                });
            }
            Some(entry)
        } else {
            None
        };
        let mut hasher = Sha256::new();
        hasher.update(self.shared_key);
        feed(&mut hasher, spec.id.as_bytes());
        feed(&mut hasher, audio_written.as_bytes());
        feed(&mut hasher, &audio);
        match (&spec.cues, &cues) {
            (Some((written, _)), Some(bytes)) => {
                feed(&mut hasher, written.as_bytes());
                feed(&mut hasher, bytes);
            }
            _ => {
                // A line without cues depends on the analysis parameters too.
                feed(&mut hasher, b"(audio only)");
                if let Some((_, bytes)) = &self.analysis {
                    feed(&mut hasher, bytes);
                }
            }
        }
        feed(&mut hasher, spec.arc.as_deref().unwrap_or("").as_bytes());
        if let Some(entry) = &face {
            hasher.update(entry.hash);
            feed(
                &mut hasher,
                spec.face
                    .as_ref()
                    .map_or("", |(w, _)| w.as_str())
                    .as_bytes(),
            );
        }
        Ok(Inputs {
            audio,
            cues,
            face,
            key: crate::batch_items::hex(&hasher.finalize()),
        })
    }

    /// Makes the line `spec` (its files read into `inputs`) into its files.
    pub fn render(&self, spec: &LineSpec, inputs: &Inputs) -> Result<Rendered, String> {
        let timeline = self.template.timeline();
        let audio_path = spec
            .audio
            .as_ref()
            .map_or(Path::new(""), |(_, p)| p.as_path());
        let cue_path = spec.cues.as_ref().map(|(_, p)| p.as_path());
        let files = VoiceFiles {
            audio_path,
            audio: &inputs.audio,
            cues: cue_path
                .zip(inputs.cues.as_deref())
                .map(|(path, bytes)| CueFile { path, bytes }),
            analysis: self
                .analysis
                .as_ref()
                .filter(|_| cue_path.is_none())
                .map(|(path, bytes)| AnalysisFile { path, bytes }),
        };
        let options = VoiceOptions {
            gain: 1.0,
            fps: timeline.fps,
            tier: None,
        };
        let voice = Voice::from_bytes(&files, &options).map_err(|e| e.to_string())?;
        let line = self
            .template
            .line(&voice, spec.arc.as_deref())
            .map_err(|e| e.to_string().replace('\n', "; "))?;
        let frames = bake::frames(&line, 0);
        let fps = line.fps;
        let mut out = Vec::new();
        for format in &self.formats.0 {
            let mut bytes = Vec::new();
            let written = match format {
                LineFormat::ArkitCsv => {
                    mien_rig::write_live_link_csv(&mut bytes, &frames, fps, &self.arkit)
                        .map_err(|e| e.to_string())
                }
                LineFormat::A2fJson => {
                    let track = spec.audio.as_ref().map_or("", |(w, _)| w.as_str());
                    mien_rig::write_a2f_json(&mut bytes, &frames, fps, track, &self.arkit)
                        .map_err(|e| e.to_string())
                }
                LineFormat::Channels => {
                    play::write_csv(&mut bytes, &line, 0, fps).map_err(|e| e.to_string())
                }
                LineFormat::Vrma => mien_rig::write_vrma(&frames, fps, &line.characters[0].name)
                    .map(|vrma| bytes = vrma)
                    .map_err(|e| e.to_string()),
                LineFormat::Glb | LineFormat::GlbAnim => {
                    let entry = inputs.face.as_ref().ok_or("no face was loaded")?;
                    let bound = entry.bound.as_ref().map_err(Clone::clone)?;
                    let face = if *format == LineFormat::Glb {
                        &bound.face
                    } else {
                        match &entry.reduced {
                            Some(Ok(reduced)) => reduced,
                            Some(Err(e)) => return Err(e.clone()),
                            None => return Err("the reduced face was not made".into()),
                        }
                    };
                    let name = &line.characters[0].name;
                    mien_rig::bake_with_eyes(
                        face,
                        &bound.binding,
                        &frames,
                        fps,
                        name,
                        bound.eye_turns(),
                    )
                    .map(|glb| bytes = glb)
                    .map_err(|e| format!("{}: {e}", bound.source.label()))
                }
            };
            written?;
            out.push((format.file(), bytes));
        }
        Ok(Rendered {
            duration_s: line.duration_s,
            frames: frames.len(),
            files: out,
            warnings: voice.warnings,
        })
    }
}
