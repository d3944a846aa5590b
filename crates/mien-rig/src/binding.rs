//! Binding: a face's target names resolved against rig maps, once, into the flat
//! list of `(input, gain, weight)` the per-frame step runs.
//!
//! Which maps drive a face without configuration ([`RigBinding::automatic`]):
//! the ARKit 52 map always, for whatever ARKit targets the face has; the Oculus
//! viseme map only when the face has **no ARKit mouth that can speak**: no
//! target that a jaw or lip channel drives (`jawOpen`, `mouthFunnel`,
//! `mouthPress…`, …) and that moves, or, where it has viseme targets that move,
//! no `jawOpen` that moves (lips without a jaw cannot open for speech: exporters
//! that add ARKit names to a face rigged with visemes may leave some empty).
//! Corner shapes alone (`mouthSmile…`) do not count: they
//! cannot form speech, so such a face keeps its viseme targets for the speech
//! layer and its smile for the expression layer. A face with ARKit jaw or lip
//! shapes is driven through the mouth channels, which carry the speech layer and the
//! expression layer's smile or frown together; its viseme targets, if any, stay
//! at rest. The VRoid map drives a face's VRoid expression shapes (`Fcl_…`) that
//! move, in each region where no ARKit target moves (a model with both, such as a
//! "Perfect Sync" VRoid face, has ARKit shapes made for tracking: they drive); so no
//! region is moved by two shapes of the same kind. Where viseme targets carry
//! speech, the jaw and lip shapes of the other maps read the frame's expression part
//! alone ([`Part::Expression`]): the visemes speak, and those shapes open a
//! surprised jaw or raise a disgusted lip without speaking a second time. The Ready Player Me map (its avatars' own
//! `mouthSmile`, `eyesClosed` and `mouthOpen`) drives a face by the same rule. A VRM
//! avatar's declared preset expressions
//! (`vrm:happy`, `vrm:aa`, …: the VRM map) drive the targets the file binds to them,
//! each preset only where none of its targets is driven by name and, with the
//! shipped maps, no target driven by name moves its regions (see `vrm_binding`). A
//! user's maps ([`RigBinding::with_maps`]) are all used as given.

use std::collections::{BTreeMap, BTreeSet};

use mien_core::{Channel, Frame, Region, RegionSet, Viseme};

use crate::eye_bones::EyeSide;
use crate::rig_map::{Input, Part, RigMap};
use crate::target_name::key;
use crate::vrm::VrmPreset;
use crate::vrm_binding::{self, BoundExpression, ExpressionStep};
use crate::{BindError, Face, WeightBufferError};

/// The regions whose ARKit targets can form speech: with any of them, a face is
/// driven through the channels and its viseme targets stay at rest.
const SPEECH_REGIONS: RegionSet = RegionSet::of(&[Region::Jaw, Region::Lips]);

/// A note's group of targets: the map, and why they rest (`None`: they show the
/// expression alone).
type NoteKey<'a> = (&'a str, Option<&'a str>);

/// Why a face's jaw and lip shapes read the expression alone: its visemes speak.
const VISEMES_SPEAK: &str = "the face's visemes carry speech";

/// One input of one map that drives a target.
#[derive(Debug, Clone, PartialEq)]
pub struct Drive {
    /// The map the entry comes from.
    pub map: String,
    /// What the entry reads.
    pub input: Input,
    /// Its gain.
    pub gain: f64,
    /// Which of the frame's channel values it reads: the mixed ones, or the
    /// expression's part alone where the face's visemes carry speech.
    pub part: Part,
}

/// What the binding does with one morph target.
#[derive(Debug, Clone, PartialEq)]
pub enum TargetStatus {
    /// Driven by these entries (summed, then clamped to 0..1).
    Driven(Vec<Drive>),
    /// Named by the map as a shape mien has no channel for; stays at rest.
    WithoutChannel {
        /// The map that knows the name.
        map: String,
    },
    /// Matched by a map that does not drive it on this face; stays at rest.
    NotChosen {
        /// The map that would have driven it.
        map: String,
        /// Why it rests, to follow "at rest because": "the face's visemes carry speech".
        reason: String,
    },
    /// Moved by the face's own VRM preset expressions, each with its bind's weight.
    Expressions(Vec<(VrmPreset, f32)>),
    /// Matched by no map; stays at rest.
    Unmapped,
}

/// One morph target of a mesh and what the binding does with it.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundTarget {
    /// The target's index in its mesh.
    pub index: usize,
    /// The target's name in the face (empty when the face names none).
    pub name: String,
    /// Driven, known, not chosen or unmapped.
    pub status: TargetStatus,
}

/// One mesh with morph targets and how it is driven.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundMesh {
    /// The mesh's index in the face.
    pub mesh: usize,
    /// The mesh's name or `mesh <index>`.
    pub label: String,
    /// The nodes that show the mesh; each gets its own animation channel.
    pub nodes: Vec<usize>,
    /// Where the mesh's weights start in the per-frame buffer, if any target is driven.
    pub offset: Option<usize>,
    /// Every morph target of the mesh.
    pub targets: Vec<BoundTarget>,
}

/// A map considered for the face, and whether and why it is used.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MapChoice {
    /// The map's name.
    pub name: String,
    /// Whether it drives the face.
    pub used: bool,
    /// Why it is (or is not) used.
    pub reason: String,
    /// How many of the face's targets it matches.
    pub matched: usize,
}

/// A map offered to [`RigBinding::bind`]: whether it drives the face, why, why
/// its targets rest where it does not, and the channel regions whose entries stay
/// at rest even so, each with the reason.
struct MapUse {
    map: RigMap,
    used: bool,
    reason: String,
    unused_reason: String,
    resting: Vec<(RegionSet, String)>,
    /// Regions whose entries read the frame's expression part alone (see
    /// [`Part::Expression`]): the jaw and lips, where the face's visemes speak.
    expression_only: RegionSet,
}

impl MapUse {
    /// A map used as given, nothing of it resting.
    fn given(map: RigMap) -> MapUse {
        MapUse {
            map,
            used: true,
            reason: "given".to_owned(),
            unused_reason: String::new(),
            resting: Vec::new(),
            expression_only: RegionSet::EMPTY,
        }
    }

    /// The part of the frame an entry reading `input` reads.
    fn part(&self, input: Input) -> Part {
        if input
            .region()
            .is_some_and(|r| self.expression_only.contains(r))
        {
            Part::Expression
        } else {
            Part::Mixed
        }
    }

    /// Every region whose entries rest.
    fn resting_regions(&self) -> RegionSet {
        self.resting.iter().map(|(regions, _)| *regions).collect()
    }

    /// Why an entry reading `input` rests, if it does.
    fn rests(&self, input: Input) -> Option<&str> {
        let region = input.region()?;
        self.resting
            .iter()
            .find(|(regions, _)| regions.contains(region))
            .map(|(_, why)| why.as_str())
    }
}

/// One term of the per-frame sum.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Term {
    input: Input,
    gain: f64,
    part: Part,
    weight: usize,
}

/// A face bound to rig maps: what drives each target, ready for the per-frame step.
#[derive(Debug, Clone, PartialEq)]
pub struct RigBinding {
    maps: Vec<MapChoice>,
    meshes: Vec<BoundMesh>,
    terms: Vec<Term>,
    expressions: Vec<BoundExpression>,
    expression_steps: Vec<ExpressionStep>,
    weight_count: usize,
    mesh_signature: Vec<usize>,
    eye_bones: Vec<(EyeSide, String)>,
}

impl RigBinding {
    /// Binds `face` to the shipped maps by the rule in the module docs.
    pub fn automatic(face: &Face) -> Result<RigBinding, BindError> {
        let arkit = RigMap::arkit52();
        let oculus = RigMap::oculus15();
        let from = |regions: RegionSet| move |input: Input| matches!(input, Input::Channel(c, _) if regions.contains(c.region()));
        let mouth = moving_matches(face, &arkit, from(SPEECH_REGIONS));
        let jaw = moving_matches(face, &arkit, from(RegionSet::of(&[Region::Jaw])));
        let visemes = moving_matches(face, &oculus, |_| true);
        let arkit_matched = matches_of(face, &arkit);
        let (arkit_reason, use_visemes, oculus_reason) = if mouth > 0 && jaw == 0 && visemes > 0 {
            (
                format!(
                    "the face's {mouth} ARKit lip targets have no jaw that moves; its visemes carry speech, and its jaw and lips show the expression alone"
                ),
                true,
                format!(
                    "the face has {visemes} viseme targets that move and no ARKit jaw that does"
                ),
            )
        } else if mouth > 0 {
            (
                format!("the face has {mouth} ARKit jaw and lip targets"),
                false,
                "not used: the face has ARKit jaw and lip targets, driven through the mouth channels"
                    .to_owned(),
            )
        } else {
            (
                if arkit_matched > 0 {
                    "ARKit targets without the jaw and lips (eyes, brows, cheeks, nose, mouth corners)".to_owned()
                } else {
                    "always tried; no target of the face matches".to_owned()
                },
                true,
                "the face has no ARKit jaw or lip targets".to_owned(),
            )
        };
        // Where visemes carry speech beside ARKit lips, the lips show the
        // expression alone: one layer of speech, not two.
        let expression_only = if use_visemes {
            SPEECH_REGIONS
        } else {
            RegionSet::EMPTY
        };
        let arkit = MapUse {
            map: arkit,
            used: true,
            reason: arkit_reason,
            unused_reason: String::new(),
            resting: Vec::new(),
            expression_only,
        };
        let visemes_speak = use_visemes && visemes > 0;
        let vroid = region_map_use(
            face,
            RigMap::vroid(),
            "VRoid expression shapes",
            &arkit,
            visemes_speak,
        );
        let rpm = region_map_use(
            face,
            RigMap::rpm(),
            "Ready Player Me shapes",
            &arkit,
            visemes_speak,
        );
        let vrm = MapUse {
            map: RigMap::vrm(),
            used: face.vrm().is_some(),
            reason: match face.vrm() {
                Some(v) => format!(
                    "the face is a VRM {} avatar with {} preset expressions, driven where no shape named for another map moves their regions",
                    v.version,
                    v.expressions.len()
                ),
                None => "the face declares no VRM expressions".to_owned(),
            },
            unused_reason: "the face declares no VRM expressions".to_owned(),
            resting: Vec::new(),
            expression_only: RegionSet::EMPTY,
        };
        RigBinding::bind(
            face,
            false,
            vec![
                arkit,
                MapUse {
                    map: oculus,
                    used: use_visemes,
                    reason: oculus_reason,
                    unused_reason: "the face's ARKit jaw and lip targets carry speech".to_owned(),
                    resting: Vec::new(),
                    expression_only: RegionSet::EMPTY,
                },
                vroid,
                rpm,
                vrm,
            ],
        )
    }

    /// Binds `face` to `maps`, all of them used.
    pub fn with_maps(face: &Face, maps: &[RigMap]) -> Result<RigBinding, BindError> {
        let maps = maps.iter().cloned().map(MapUse::given).collect();
        RigBinding::bind(face, true, maps)
    }

    /// Resolves every target of every mesh, and every VRM preset expression of the
    /// face, against the maps; unused maps, and a used map's entries read from a
    /// channel of its resting regions, only label the targets they would have
    /// driven. Maps `given` by the user drive presets whatever else drives their
    /// regions; chosen ones only where nothing else does.
    fn bind(face: &Face, given: bool, maps: Vec<MapUse>) -> Result<RigBinding, BindError> {
        let indexed: Vec<MapIndex> = maps.iter().map(|m| MapIndex::new(&m.map)).collect();
        let mut matched = vec![0usize; maps.len()];
        let mut pending = Vec::new();
        for mesh in face.meshes().iter().filter(|m| m.target_count > 0) {
            let mut targets = Vec::new();
            // Per map, the mesh's first target under each key: a second target of the
            // same mesh under that key (`eyeBlink_L` beside `eyeBlinkLeft`, or an
            // ActorCore head's `A25_Jaw_Open` beside its own `Jaw_Open`) is the same
            // shape again, and driving both would move it twice.
            let mut first_of: BTreeSet<(usize, String)> = BTreeSet::new();
            for index in 0..mesh.target_count {
                let name = mesh.target_names.get(index).cloned().unwrap_or_default();
                let mut drives = Vec::new();
                let mut known = None;
                let mut not_chosen = None;
                for (m, (map_use, idx)) in maps.iter().zip(&indexed).enumerate() {
                    let MapUse { map, used, .. } = map_use;
                    if name.is_empty() {
                        continue;
                    }
                    let k = key(&name, &map.prefixes);
                    let entries = idx.entries.get(&k).map_or(&[][..], Vec::as_slice);
                    if !entries.is_empty() {
                        matched[m] += 1;
                        if !first_of.insert((m, k)) {
                            not_chosen.get_or_insert_with(|| {
                                let reason = format!(
                                    "an earlier target of the same mesh has the same name in {}",
                                    map.name
                                );
                                (map.name.clone(), reason)
                            });
                            continue;
                        }
                        let mut driving: Vec<Drive> = entries
                            .iter()
                            .filter(|&&e| *used && map_use.rests(map.entries[e].input).is_none())
                            .map(|&e| Drive {
                                map: map.name.clone(),
                                input: map.entries[e].input,
                                gain: map.entries[e].gain,
                                part: map_use.part(map.entries[e].input),
                            })
                            .collect();
                        // Subtractions alone never move a target: it rests.
                        if driving.iter().all(|d| d.gain <= 0.0) {
                            driving.clear();
                        }
                        if driving.is_empty() {
                            not_chosen.get_or_insert_with(|| {
                                let reason = if !*used {
                                    map_use.unused_reason.clone()
                                } else if let Some(why) = entries
                                    .iter()
                                    .filter(|&&e| map.entries[e].gain > 0.0)
                                    .find_map(|&e| map_use.rests(map.entries[e].input))
                                {
                                    why.to_owned()
                                } else {
                                    format!("only subtractions in {} would move it", map.name)
                                };
                                (map.name.clone(), reason)
                            });
                        }
                        drives.extend(driving);
                    } else if *used && idx.without_channel.contains(&k) {
                        known.get_or_insert_with(|| map.name.clone());
                    }
                }
                let status = if !drives.is_empty() {
                    TargetStatus::Driven(drives)
                } else if let Some((map, reason)) = not_chosen {
                    TargetStatus::NotChosen { map, reason }
                } else if let Some(map) = known {
                    TargetStatus::WithoutChannel { map }
                } else {
                    TargetStatus::Unmapped
                };
                targets.push(BoundTarget {
                    index,
                    name,
                    status,
                });
            }
            pending.push((mesh, targets));
        }
        let taken = vrm_binding::taken_regions(pending.iter().flat_map(|(_, targets)| targets));
        let preset_drives = |preset: VrmPreset| -> Vec<Drive> {
            let name = preset.map_target();
            let mut drives = Vec::new();
            for (map_use, idx) in maps.iter().zip(&indexed) {
                let map = &map_use.map;
                let entries = idx.entries.get(&key(&name, &map.prefixes));
                drives.extend(
                    entries
                        .map_or(&[][..], Vec::as_slice)
                        .iter()
                        .filter(|&&e| map_use.used && map_use.rests(map.entries[e].input).is_none())
                        .map(|&e| Drive {
                            map: map.name.clone(),
                            input: map.entries[e].input,
                            gain: map.entries[e].gain,
                            part: map_use.part(map.entries[e].input),
                        }),
                );
            }
            // Subtractions alone never move a preset.
            if drives.iter().all(|d| d.gain <= 0.0) {
                drives.clear();
            }
            drives
        };
        let undriven = |preset: VrmPreset| {
            let name = preset.map_target();
            maps.iter()
                .zip(&indexed)
                .find(|(m, idx)| {
                    m.used && idx.without_channel.contains(&key(&name, &m.map.prefixes))
                })
                .map_or_else(
                    || "no rig map drives it".to_owned(),
                    |(m, _)| format!("{} knows it, mien has no channel for it", m.map.name),
                )
        };
        let target_driven = |mesh: usize, index: usize| {
            pending.iter().any(|(m, targets)| {
                m.index == mesh
                    && targets
                        .get(index)
                        .is_some_and(|t| matches!(t.status, TargetStatus::Driven(_)))
            })
        };
        let expressions = vrm_binding::resolve(
            face,
            &vrm_binding::Context {
                drives: &preset_drives,
                undriven: &undriven,
                given,
                taken,
                target_driven: &target_driven,
            },
        );
        // A map matches the targets that the presets it names bind.
        if let Some(vrm) = face.vrm() {
            for (m, (map_use, idx)) in maps.iter().zip(&indexed).enumerate() {
                let targets: BTreeSet<(usize, usize)> = vrm
                    .expressions
                    .iter()
                    .filter(|e| {
                        let name = e.preset.map_target();
                        idx.entries.contains_key(&key(&name, &map_use.map.prefixes))
                    })
                    .flat_map(|e| e.binds.iter().map(|b| (b.mesh, b.target)))
                    .collect();
                matched[m] += targets.len();
            }
        }
        vrm_binding::mark_targets(
            &expressions,
            pending.iter_mut().map(|(m, targets)| (m.index, targets)),
        );
        let mut meshes = Vec::new();
        let mut terms = Vec::new();
        let mut weight_count = 0;
        for (mesh, targets) in pending {
            let driven = targets.iter().any(|t| {
                matches!(
                    t.status,
                    TargetStatus::Driven(_) | TargetStatus::Expressions(_)
                )
            });
            let offset = driven.then_some(weight_count);
            if let Some(offset) = offset {
                for target in &targets {
                    if let TargetStatus::Driven(drives) = &target.status {
                        terms.extend(drives.iter().map(|d| Term {
                            input: d.input,
                            gain: d.gain,
                            part: d.part,
                            weight: offset + target.index,
                        }));
                    }
                }
                weight_count += mesh.target_count;
            }
            meshes.push(BoundMesh {
                mesh: mesh.index,
                label: mesh.label(),
                nodes: face
                    .nodes()
                    .iter()
                    .filter(|n| n.mesh == mesh.index)
                    .map(|n| n.index)
                    .collect(),
                offset,
                targets,
            });
        }
        let slot = |mesh: usize, target: usize| {
            meshes
                .iter()
                .find(|m| m.mesh == mesh)
                .and_then(|m| m.offset)
                .map_or(0, |o| o + target)
        };
        let expression_steps: Vec<ExpressionStep> = face.vrm().map_or_else(Vec::new, |vrm| {
            expressions
                .iter()
                .zip(&vrm.expressions)
                .filter_map(|(bound, expression)| vrm_binding::step(bound, expression, slot))
                .collect()
        });
        let choices: Vec<MapChoice> = maps
            .iter()
            .zip(&matched)
            .map(
                |(
                    MapUse {
                        map, used, reason, ..
                    },
                    &matched,
                )| MapChoice {
                    name: map.name.clone(),
                    used: *used,
                    reason: reason.clone(),
                    matched,
                },
            )
            .collect();
        if terms.is_empty() && expression_steps.is_empty() {
            let names: Vec<&str> = meshes
                .iter()
                .flat_map(|m| m.targets.iter().map(|t| t.name.as_str()))
                .filter(|n| !n.is_empty())
                .collect();
            let mut shown = names.iter().take(8).copied().collect::<Vec<_>>().join(", ");
            if names.is_empty() {
                shown = "none named".to_owned();
            } else if names.len() > 8 {
                shown.push_str(&format!(", … {} in all", names.len()));
            }
            return Err(BindError {
                maps: choices
                    .iter()
                    .filter(|c| c.used)
                    .map(|c| c.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
                targets: shown,
                resting: meshes
                    .iter()
                    .flat_map(|m| &m.targets)
                    .filter_map(|t| match &t.status {
                        TargetStatus::NotChosen { reason, .. } => {
                            Some(format!("{}: {reason}", t.name))
                        }
                        _ => None,
                    })
                    .take(8)
                    .collect(),
            });
        }
        // An eye whose gaze channels drive no target is turned by its bone, where
        // the skeleton has one.
        let reads = |c: Channel| {
            terms
                .iter()
                .map(|t| t.input)
                .chain(vrm_binding::inputs(&expression_steps))
                .any(|i| matches!(i, Input::Channel(x, _) if x == c))
        };
        let eye_bones = face
            .model()
            .eyes
            .iter()
            .filter(|e| !e.side.channels().into_iter().any(reads))
            .map(|e| (e.side, e.name.clone()))
            .collect();
        Ok(RigBinding {
            maps: choices,
            meshes,
            terms,
            expressions,
            expression_steps,
            weight_count,
            mesh_signature: face.meshes().iter().map(|m| m.target_count).collect(),
            eye_bones,
        })
    }

    /// The maps considered, with whether and why each is used.
    pub fn maps(&self) -> &[MapChoice] {
        &self.maps
    }

    /// Every mesh with morph targets, driven or not.
    pub fn meshes(&self) -> &[BoundMesh] {
        &self.meshes
    }

    /// The meshes that have at least one driven target, in weight-buffer order.
    pub fn driven_meshes(&self) -> impl Iterator<Item = (&BoundMesh, usize)> {
        self.meshes.iter().filter_map(|m| m.offset.map(|o| (m, o)))
    }

    /// The eyes that their skeleton's bones turn (their gaze channels drive no
    /// target), with the bones' names: a renderer turns them by the gaze channels.
    pub fn eye_bones(&self) -> &[(EyeSide, String)] {
        &self.eye_bones
    }

    /// The length of the per-frame weight buffer: every target of every driven mesh.
    pub fn weight_count(&self) -> usize {
        self.weight_count
    }

    /// Whether the binding was made for a face with these meshes.
    pub(crate) fn fits(&self, face: &Face) -> bool {
        self.mesh_signature.len() == face.meshes().len()
            && self
                .mesh_signature
                .iter()
                .zip(face.meshes())
                .all(|(n, m)| *n == m.target_count)
    }

    /// The per-frame step: writes every driven mesh's target weights (0..1) for
    /// `frame` into `weights`, which must hold [`weight_count`](Self::weight_count)
    /// values; does not allocate.
    pub fn weights(&self, frame: &Frame, weights: &mut [f32]) -> Result<(), WeightBufferError> {
        if weights.len() != self.weight_count {
            return Err(WeightBufferError {
                expected: self.weight_count,
                given: weights.len(),
            });
        }
        weights.fill(0.0);
        let mut i = 0;
        while i < self.terms.len() {
            let weight = self.terms[i].weight;
            let mut sum = 0.0f64;
            while i < self.terms.len() && self.terms[i].weight == weight {
                let term = &self.terms[i];
                sum += term.gain * term.input.read_part(frame, term.part);
                i += 1;
            }
            weights[weight] = sum.clamp(0.0, 1.0) as f32;
        }
        vrm_binding::apply(&self.expression_steps, frame, weights);
        Ok(())
    }

    /// Every input a target or a preset expression reads.
    fn inputs(&self) -> impl Iterator<Item = Input> + '_ {
        self.terms
            .iter()
            .map(|t| t.input)
            .chain(vrm_binding::inputs(&self.expression_steps))
    }

    /// The face's VRM preset expressions, driven or not (none for a face that is no VRM avatar).
    pub fn expressions(&self) -> &[BoundExpression] {
        &self.expressions
    }

    /// The channels that drive no target of this face, on either side.
    pub fn unmapped_channels(&self) -> Vec<Channel> {
        let used: BTreeSet<Channel> = self
            .inputs()
            .filter_map(|i| match i {
                Input::Channel(c, _) => Some(c),
                Input::Viseme(_) | Input::LipSeal => None,
            })
            .collect();
        Channel::ALL
            .into_iter()
            .filter(|c| !used.contains(c))
            .collect()
    }

    /// The visemes that drive no target of this face.
    pub fn unmapped_visemes(&self) -> Vec<Viseme> {
        let used: BTreeSet<Viseme> = self
            .inputs()
            .filter_map(|i| match i {
                Input::Viseme(v) => Some(v),
                Input::Channel(..) | Input::LipSeal => None,
            })
            .collect();
        Viseme::ALL
            .into_iter()
            .filter(|v| !used.contains(v))
            .collect()
    }

    /// Whether any target is driven by a channel (rather than only by visemes).
    pub fn reads_channels(&self) -> bool {
        self.inputs().any(|i| matches!(i, Input::Channel(..)))
    }

    /// Whether any target is driven by a viseme.
    pub fn reads_visemes(&self) -> bool {
        self.inputs().any(|i| matches!(i, Input::Viseme(_)))
    }

    /// What a person may have to act on: targets no map matches, channels that
    /// move nothing, a face that shows no emotion, VRM presets that stop others.
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        for mesh in &self.meshes {
            let unmapped: Vec<&str> = mesh
                .targets
                .iter()
                .filter(|t| t.status == TargetStatus::Unmapped)
                .map(|t| t.name.as_str())
                .collect();
            if !unmapped.is_empty() && unmapped.iter().all(|n| n.is_empty()) {
                out.push(format!(
                    "{}: {} unnamed morph targets stay at rest",
                    mesh.label,
                    unmapped.len()
                ));
            } else if !unmapped.is_empty() {
                out.push(format!(
                    "{}: {} {} at rest: {}",
                    mesh.label,
                    unmapped.len(),
                    match (unmapped.len() == 1, self.expressions.is_empty()) {
                        (true, true) => "target matches no rig map and stays",
                        (false, true) => "targets match no rig map and stay",
                        (true, false) =>
                            "target matches no rig map, no VRM preset moves it, and it stays",
                        (false, false) =>
                            "targets match no rig map, no VRM preset moves them, and they stay",
                    },
                    unmapped.join(", ")
                ));
            }
        }
        out.extend(vrm_binding::override_warnings(&self.expression_steps));
        let bone_channels: Vec<Channel> = self
            .eye_bones
            .iter()
            .flat_map(|(side, _)| side.channels())
            .collect();
        let channels: Vec<Channel> = self
            .unmapped_channels()
            .into_iter()
            .filter(|c| !bone_channels.contains(c))
            .collect();
        if !channels.is_empty() && self.reads_channels() {
            let names: Vec<&str> = channels.iter().map(|c| c.name()).collect();
            out.push(format!(
                "{} channels drive no target of this face: {}",
                names.len(),
                names.join(", ")
            ));
        } else if !self.reads_channels() {
            // Emotions live in the channels: a face that reads none of them (an avatar
            // downloaded with visemes alone) speaks but never shows the emotion asked for.
            out.push(format!(
                "no channel drives this face: only the speech layer's visemes move it{}, so \
                 no emotion shows on it (it has no target for the brows, lids, cheeks or \
                 mouth corners; a face with ARKit, VRoid or VRM expression shapes shows them)",
                if self.eye_bones.is_empty() {
                    ""
                } else {
                    " (and the gaze its eye bones)"
                }
            ));
        }
        out
    }

    /// What mien chose, for a person to know: targets a map matches that rest (by
    /// map and reason: another map carries speech or moves the region, a second
    /// target of a mesh has the same name), and the eye bones the gaze turns.
    pub fn notes(&self) -> Vec<String> {
        // Resting targets, by mesh, map and reason, in the order first met; meshes
        // whose resting targets have the same names, map and reason (an avatar's
        // head, teeth and eyes that all carry the visemes) share one note.
        // Targets that show the expression alone (their face's visemes speak) are
        // grouped the same way, with no reason to rest (`None`).
        let mut groups: Vec<(Vec<&str>, NoteKey, Vec<&str>)> = Vec::new();
        for mesh in &self.meshes {
            let mut resting: Vec<(NoteKey, Vec<&str>)> = Vec::new();
            for t in &mesh.targets {
                let (map, reason) = match &t.status {
                    TargetStatus::NotChosen { map, reason } => {
                        (map.as_str(), Some(reason.as_str()))
                    }
                    TargetStatus::Driven(drives)
                        if drives.iter().any(|d| d.part == Part::Expression) =>
                    {
                        (drives[0].map.as_str(), None)
                    }
                    _ => continue,
                };
                match resting.iter_mut().find(|(key, _)| *key == (map, reason)) {
                    Some((_, names)) => names.push(&t.name),
                    None => resting.push(((map, reason), vec![&t.name])),
                }
            }
            for (key, names) in resting {
                match groups.iter_mut().find(|(_, k, n)| *k == key && *n == names) {
                    Some((meshes, ..)) => meshes.push(&mesh.label),
                    None => groups.push((vec![&mesh.label], key, names)),
                }
            }
        }
        let mut out = Vec::new();
        for (meshes, (map, reason), names) in groups {
            let (one, many) = match map {
                "oculus15" => ("viseme target".to_owned(), "viseme targets".to_owned()),
                "arkit52" => ("ARKit target".to_owned(), "ARKit targets".to_owned()),
                "vroid" => ("VRoid shape".to_owned(), "VRoid shapes".to_owned()),
                "rpm" => (
                    "Ready Player Me shape".to_owned(),
                    "Ready Player Me shapes".to_owned(),
                ),
                other => (format!("target of {other}"), format!("targets of {other}")),
            };
            let single = names.len() == 1;
            let noun = if single { one } else { many };
            let each = if meshes.len() == 1 { "" } else { "on each " };
            let what = match reason {
                None => {
                    let verb = if single { "shows" } else { "show" };
                    format!("{verb} the expression alone, not speech, because {VISEMES_SPEAK}")
                }
                Some(reason) => {
                    let verb = if single { "stays" } else { "stay" };
                    format!("{verb} at rest because {reason}")
                }
            };
            out.push(format!(
                "{}: {} {noun} {each}{what}: {}",
                meshes.join(", "),
                names.len(),
                names.join(", ")
            ));
        }
        if !self.eye_bones.is_empty() {
            let names: Vec<&str> = self.eye_bones.iter().map(|(_, n)| n.as_str()).collect();
            out.push(format!(
                "the gaze channels turn the eye bones {} (in renders, bakes and the studio)",
                names.join(" and ")
            ));
        }
        out
    }
}

/// A map's entries by target key (names and aliases), and its known-unmapped keys.
struct MapIndex {
    entries: BTreeMap<String, Vec<usize>>,
    without_channel: BTreeSet<String>,
}

impl MapIndex {
    fn new(map: &RigMap) -> MapIndex {
        let mut entries: BTreeMap<String, Vec<usize>> = BTreeMap::new();
        for (i, entry) in map.entries.iter().enumerate() {
            let mut keys: BTreeSet<String> = BTreeSet::new();
            keys.insert(key(&entry.target, &map.prefixes));
            keys.extend(entry.aliases.iter().map(|a| key(a, &map.prefixes)));
            for k in keys {
                entries.entry(k).or_default().push(i);
            }
        }
        let without_channel = map
            .without_channel
            .iter()
            .map(|n| key(n, &map.prefixes))
            .collect();
        MapIndex {
            entries,
            without_channel,
        }
    }
}

/// How many of the face's targets `map` matches.
fn matches_of(face: &Face, map: &RigMap) -> usize {
    let index = MapIndex::new(map);
    face.meshes()
        .iter()
        .flat_map(|m| &m.target_names)
        .filter(|n| index.entries.contains_key(&key(n, &map.prefixes)))
        .count()
}

/// How a map of region looks (the VRoid map, `noun` "VRoid expression shapes"; the
/// Ready Player Me map, "Ready Player Me shapes") drives `face`: where its shapes
/// move, in the regions where none of `arkit`'s targets (those it does not rest)
/// moves, and in the jaw and lips only where `visemes_speak` is false.
fn region_map_use(
    face: &Face,
    map: RigMap,
    noun: &str,
    arkit: &MapUse,
    visemes_speak: bool,
) -> MapUse {
    let in_region = |region: Region| move |input: Input| matches!(input, Input::Channel(c, _) if c.region() == region);
    let arkit_rests = arkit.resting_regions();
    let by_arkit: Vec<Region> = Region::ALL
        .into_iter()
        .filter(|r| {
            !arkit_rests.contains(*r) && moving_matches(face, &arkit.map, in_region(*r)) > 0
        })
        .collect();
    // Region names as prose: `mouth_corners` as "mouth corners".
    let prose = |r: &Region| r.name().replace('_', " ");
    let resting: Vec<(RegionSet, String)> = by_arkit
        .iter()
        .map(|r| {
            (
                RegionSet::of(&[*r]),
                format!("the face's ARKit targets drive its {}", prose(r)),
            )
        })
        .collect();
    let expression_only = if visemes_speak {
        SPEECH_REGIONS
    } else {
        RegionSet::EMPTY
    };
    let mut region_map = MapUse {
        map,
        used: false,
        reason: String::new(),
        unused_reason: format!("its {noun} move nothing"),
        resting,
        expression_only,
    };
    let rests = region_map.resting_regions();
    let moving = moving_matches(face, &region_map.map, |_| true);
    let free = moving_matches(
        face,
        &region_map.map,
        |input| matches!(input, Input::Channel(c, _) if !rests.contains(c.region())),
    );
    region_map.used = moving > 0;
    region_map.reason = if moving == 0 {
        "no target of the face matches that moves".to_owned()
    } else {
        let mut reason = format!("the face has {moving} {noun} that move");
        if !by_arkit.is_empty() {
            let names: Vec<String> = by_arkit.iter().map(prose).collect();
            reason.push_str(&format!(
                "; its ARKit targets drive its {}",
                names.join(", ")
            ));
        }
        if visemes_speak {
            reason.push_str("; its visemes carry speech, its jaw and lips the expression alone");
        }
        if free == 0 {
            reason.push_str("; so none is driven");
        }
        reason
    };
    region_map
}

/// How many of the face's targets that move `map` drives from an input that
/// `counts` (for the channels of [`SPEECH_REGIONS`]: the targets that can form
/// speech).
fn moving_matches(face: &Face, map: &RigMap, counts: impl Fn(Input) -> bool) -> usize {
    let index = MapIndex::new(map);
    face.meshes()
        .iter()
        .flat_map(|m| {
            m.target_names
                .iter()
                .enumerate()
                .map(move |(i, n)| (m, i, n))
        })
        .filter(|(m, i, n)| {
            m.target_moves(*i)
                && index
                    .entries
                    .get(&key(n, &map.prefixes))
                    .is_some_and(|es| es.iter().any(|&e| counts(map.entries[e].input)))
        })
        .count()
}
