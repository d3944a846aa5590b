//! VRM avatars' own declarations: the expressions (VRM 1.0's `VRMC_vrm.expressions`,
//! VRM 0.x's `VRM.blendShapeMaster`), the humanoid eye bones and the look-at ranges,
//! read from a glTF document's root extensions.
//!
//! A VRM file says which of its morph targets make each preset expression (`happy`,
//! `aa`, `blinkLeft`, `lookUp`, …) and by how much, whatever the targets are called:
//! mien drives those presets ([`crate::RigBinding::automatic`]) where no shape it knows
//! by name moves the same region. VRM 0.x presets are read under their 1.0 names
//! (`joy` as `happy`, `a` as `aa`, `blink_l` as `blinkLeft`, `sorrow` as `sad`, `fun` as
//! `relaxed`) and their 0..100 weights as 0..1. Material colour and texture-transform
//! binds and custom expressions are not driven; a bind that names no morph target of
//! the file is skipped with a warning.

use mien_core::{Region, RegionSet};
use serde_json::Value;

use crate::eye_bones::EyeSide;

/// A preset expression of the VRM specification.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum VrmPreset {
    /// Joy (`joy` in VRM 0.x).
    Happy,
    /// Anger.
    Angry,
    /// Sadness (`sorrow` in VRM 0.x).
    Sad,
    /// A calm, content look (`fun` in VRM 0.x).
    Relaxed,
    /// Surprise (1.0 only).
    Surprised,
    /// The open vowel (`a`).
    Aa,
    /// The close front vowel (`i`).
    Ih,
    /// The close rounded vowel (`u`).
    Ou,
    /// The mid front vowel (`e`).
    Ee,
    /// The mid rounded vowel (`o`).
    Oh,
    /// Both eyes closed.
    Blink,
    /// The character's left eye closed (`blink_l`).
    BlinkLeft,
    /// The character's right eye closed (`blink_r`).
    BlinkRight,
    /// The eyes turned up.
    LookUp,
    /// The eyes turned down.
    LookDown,
    /// The eyes turned toward the character's left.
    LookLeft,
    /// The eyes turned toward the character's right.
    LookRight,
    /// The rest face.
    Neutral,
}

/// The procedural groups whose expressions other expressions may override.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VrmGroup {
    /// The five vowels.
    Mouth,
    /// The three blinks.
    Blink,
    /// The four looks.
    LookAt,
}

impl VrmGroup {
    /// The three groups, in the order of [`VrmExpression::overrides`].
    pub const ALL: [VrmGroup; 3] = [VrmGroup::Mouth, VrmGroup::Blink, VrmGroup::LookAt];

    /// The field of an expression that says how it overrides the group (`overrideMouth`).
    pub const fn override_key(self) -> &'static str {
        match self {
            VrmGroup::Mouth => "overrideMouth",
            VrmGroup::Blink => "overrideBlink",
            VrmGroup::LookAt => "overrideLookAt",
        }
    }

    /// What the group moves, in prose (`vowels`).
    pub const fn noun(self) -> &'static str {
        match self {
            VrmGroup::Mouth => "vowels",
            VrmGroup::Blink => "blinks",
            VrmGroup::LookAt => "looks",
        }
    }

    /// Its position in [`VrmGroup::ALL`].
    pub const fn index(self) -> usize {
        match self {
            VrmGroup::Mouth => 0,
            VrmGroup::Blink => 1,
            VrmGroup::LookAt => 2,
        }
    }
}

impl VrmPreset {
    /// Every preset, in the specification's order.
    pub const ALL: [VrmPreset; 18] = [
        VrmPreset::Happy,
        VrmPreset::Angry,
        VrmPreset::Sad,
        VrmPreset::Relaxed,
        VrmPreset::Surprised,
        VrmPreset::Aa,
        VrmPreset::Ih,
        VrmPreset::Ou,
        VrmPreset::Ee,
        VrmPreset::Oh,
        VrmPreset::Blink,
        VrmPreset::BlinkLeft,
        VrmPreset::BlinkRight,
        VrmPreset::LookUp,
        VrmPreset::LookDown,
        VrmPreset::LookLeft,
        VrmPreset::LookRight,
        VrmPreset::Neutral,
    ];

    /// The preset's VRM 1.0 name (`blinkLeft`).
    pub const fn name(self) -> &'static str {
        match self {
            VrmPreset::Happy => "happy",
            VrmPreset::Angry => "angry",
            VrmPreset::Sad => "sad",
            VrmPreset::Relaxed => "relaxed",
            VrmPreset::Surprised => "surprised",
            VrmPreset::Aa => "aa",
            VrmPreset::Ih => "ih",
            VrmPreset::Ou => "ou",
            VrmPreset::Ee => "ee",
            VrmPreset::Oh => "oh",
            VrmPreset::Blink => "blink",
            VrmPreset::BlinkLeft => "blinkLeft",
            VrmPreset::BlinkRight => "blinkRight",
            VrmPreset::LookUp => "lookUp",
            VrmPreset::LookDown => "lookDown",
            VrmPreset::LookLeft => "lookLeft",
            VrmPreset::LookRight => "lookRight",
            VrmPreset::Neutral => "neutral",
        }
    }

    /// The name rig maps give the preset as a target (`vrm:happy`).
    pub fn map_target(self) -> String {
        format!("vrm:{}", self.name())
    }

    /// Its position in [`VrmPreset::ALL`].
    pub fn index(self) -> usize {
        VrmPreset::ALL
            .iter()
            .position(|p| *p == self)
            .unwrap_or_default()
    }

    /// The preset a VRM 1.0 name means.
    pub fn from_name(name: &str) -> Option<VrmPreset> {
        VrmPreset::ALL.into_iter().find(|p| p.name() == name)
    }

    /// The preset a VRM 0.x `presetName` means (case-insensitive, as UniVRM reads it).
    pub fn from_vrm0_name(name: &str) -> Option<VrmPreset> {
        let preset = match name.to_ascii_lowercase().as_str() {
            "joy" => VrmPreset::Happy,
            "angry" => VrmPreset::Angry,
            "sorrow" => VrmPreset::Sad,
            "fun" => VrmPreset::Relaxed,
            "a" => VrmPreset::Aa,
            "i" => VrmPreset::Ih,
            "u" => VrmPreset::Ou,
            "e" => VrmPreset::Ee,
            "o" => VrmPreset::Oh,
            "blink" => VrmPreset::Blink,
            "blink_l" => VrmPreset::BlinkLeft,
            "blink_r" => VrmPreset::BlinkRight,
            "lookup" => VrmPreset::LookUp,
            "lookdown" => VrmPreset::LookDown,
            "lookleft" => VrmPreset::LookLeft,
            "lookright" => VrmPreset::LookRight,
            "neutral" => VrmPreset::Neutral,
            _ => return None,
        };
        Some(preset)
    }

    /// The procedural group the preset belongs to, if any.
    pub fn group(self) -> Option<VrmGroup> {
        match self {
            VrmPreset::Aa | VrmPreset::Ih | VrmPreset::Ou | VrmPreset::Ee | VrmPreset::Oh => {
                Some(VrmGroup::Mouth)
            }
            VrmPreset::Blink | VrmPreset::BlinkLeft | VrmPreset::BlinkRight => {
                Some(VrmGroup::Blink)
            }
            VrmPreset::LookUp
            | VrmPreset::LookDown
            | VrmPreset::LookLeft
            | VrmPreset::LookRight => Some(VrmGroup::LookAt),
            _ => None,
        }
    }

    /// The regions of the face the preset moves: an emotion moves the whole face
    /// but the eyeballs (a VRM emotion is a whole-face preset), a vowel the jaw
    /// and lips, a blink the lids, a look the eyeballs.
    pub fn regions(self) -> RegionSet {
        match self.group() {
            Some(VrmGroup::Mouth) => RegionSet::of(&[Region::Jaw, Region::Lips]),
            Some(VrmGroup::Blink) => RegionSet::of(&[Region::Eyelids]),
            Some(VrmGroup::LookAt) => RegionSet::of(&[Region::Gaze]),
            None => Region::ALL
                .into_iter()
                .filter(|r| *r != Region::Gaze)
                .collect(),
        }
    }
}

/// How an expression overrides a procedural group (VRM 1.0; 0.x has none).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VrmOverride {
    /// The group is left alone.
    #[default]
    None,
    /// While the expression shows at all, the group is suppressed.
    Block,
    /// The group is weakened by the expression's weight.
    Blend,
}

/// One morph target an expression moves, and by how much (0..1) at full weight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MorphBind {
    /// The mesh's index in the file.
    pub mesh: usize,
    /// The target's index in the mesh.
    pub target: usize,
    /// Its weight at the expression's full weight.
    pub weight: f32,
}

/// One preset expression as the file declares it.
#[derive(Debug, Clone, PartialEq)]
pub struct VrmExpression {
    /// Which preset.
    pub preset: VrmPreset,
    /// The morph targets it moves.
    pub binds: Vec<MorphBind>,
    /// Whether it shows only fully or not at all (over 0.5 is 1).
    pub binary: bool,
    /// How it overrides the mouth, blink and look-at groups, in [`VrmGroup::ALL`]'s order.
    pub overrides: [VrmOverride; 3],
}

impl VrmExpression {
    /// How it overrides `group`.
    pub fn override_of(&self, group: VrmGroup) -> VrmOverride {
        self.overrides[group.index()]
    }
}

/// How far a look turns for how far the eyes look: at `input_max_deg` degrees of
/// gaze and beyond, the look expression's weight is `output_scale`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VrmRange {
    /// The gaze angle of the full look, in degrees.
    pub input_max_deg: f32,
    /// The look expression's weight there.
    pub output_scale: f32,
}

impl VrmRange {
    /// The specification's default: 90° of gaze for the whole look.
    const DEFAULT: VrmRange = VrmRange {
        input_max_deg: 90.0,
        output_scale: 1.0,
    };

    /// The weight per degree of gaze (an input range of 0 counts as 0.001°, as the
    /// specification recommends).
    pub fn per_degree(self) -> f32 {
        self.output_scale / self.input_max_deg.max(0.001)
    }
}

/// The look-at ranges of a face whose looks are expressions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VrmLookRanges {
    /// Left and right (`rangeMapHorizontalOuter`).
    pub horizontal: VrmRange,
    /// Down.
    pub down: VrmRange,
    /// Up.
    pub up: VrmRange,
}

/// The look-at ranges of a face whose eye bones turn its eyes: at `input_max_deg`
/// degrees of gaze and beyond, the bone turns `output_scale` degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VrmBoneRanges {
    /// Each eye turned toward the nose.
    pub inner: VrmRange,
    /// Each eye turned away from the nose.
    pub outer: VrmRange,
    /// Down.
    pub down: VrmRange,
    /// Up.
    pub up: VrmRange,
}

impl VrmBoneRanges {
    /// How far the bones turn (yaw, pitch, in degrees) at the gaze model's `full`
    /// scale: the file's ranges there, inner and outer averaged, and up and down (mien
    /// turns an eye as far each way).
    pub fn full_turn(&self, full: crate::eye_bones::FullScale) -> [f32; 2] {
        let at = |r: VrmRange, deg: f32| r.per_degree() * deg.min(r.input_max_deg.max(0.001));
        [
            (at(self.inner, full.yaw_deg) + at(self.outer, full.yaw_deg)) / 2.0,
            (at(self.up, full.pitch_deg) + at(self.down, full.pitch_deg)) / 2.0,
        ]
    }
}

/// What a VRM file declares about its face.
#[derive(Debug, Clone, PartialEq)]
pub struct Vrm {
    /// `0.x` or `1.0`.
    pub version: &'static str,
    /// Its preset expressions, one per preset, in [`VrmPreset::ALL`]'s order.
    pub expressions: Vec<VrmExpression>,
    /// The humanoid `leftEye` and `rightEye` bones' nodes, where it names them.
    pub eyes: Vec<(EyeSide, usize)>,
    /// The look-at ranges, where the looks are expressions.
    pub look_ranges: Option<VrmLookRanges>,
    /// The look-at ranges, where the eye bones turn the eyes and the file gives all four.
    pub bone_ranges: Option<VrmBoneRanges>,
}

impl Vrm {
    /// The expression of `preset`, if the file has it.
    pub fn expression(&self, preset: VrmPreset) -> Option<&VrmExpression> {
        self.expressions.iter().find(|e| e.preset == preset)
    }
}

/// What `read` needs of the rest of the file: each node's mesh, and each mesh's
/// number of morph targets.
pub struct FileShape {
    /// The mesh each node shows, by node index.
    pub node_meshes: Vec<Option<usize>>,
    /// The morph-target count of each mesh, by mesh index.
    pub target_counts: Vec<usize>,
}

/// Reads the VRM declarations of `document` (1.0's `VRMC_vrm` first, else 0.x's
/// `VRM`), or `None` for a file that is no VRM; what cannot be used is skipped,
/// each with a warning in `warnings`.
pub fn read(
    document: &serde_json::Map<String, Value>,
    shape: &FileShape,
    warnings: &mut Vec<String>,
) -> Option<Vrm> {
    let extensions = document.get("extensions")?;
    if let Some(vrm1) = extensions.get("VRMC_vrm") {
        return Some(read_vrm1(vrm1, shape, warnings));
    }
    extensions
        .get("VRM")
        .map(|vrm0| read_vrm0(vrm0, shape, warnings))
}

/// VRM 1.0: `expressions.preset.<name>.morphTargetBinds[{node, index, weight}]`,
/// `humanoid.humanBones.leftEye.node`, `lookAt.type` and its range maps.
fn read_vrm1(vrm: &Value, shape: &FileShape, warnings: &mut Vec<String>) -> Vrm {
    let mut expressions = Vec::new();
    if let Some(Value::Object(presets)) = vrm.pointer("/expressions/preset") {
        for preset in VrmPreset::ALL {
            let Some(expression) = presets.get(preset.name()) else {
                continue;
            };
            let at = format!("VRMC_vrm.expressions.preset.{}", preset.name());
            // VRM 1.0 binds name the node that shows the mesh.
            let binds = read_binds(
                expression.get("morphTargetBinds"),
                &format!("{at}.morphTargetBinds"),
                1.0,
                |bind| {
                    index(bind.get("node"))
                        .and_then(|n| shape.node_meshes.get(n).copied().flatten())
                        .ok_or_else(|| format!("node {} shows no mesh", show(bind.get("node"))))
                },
                shape,
                warnings,
            );
            let overrides = VrmGroup::ALL.map(|group| {
                match expression.get(group.override_key()).and_then(Value::as_str) {
                    Some("block") => VrmOverride::Block,
                    Some("blend") => VrmOverride::Blend,
                    _ => VrmOverride::None,
                }
            });
            expressions.push(VrmExpression {
                preset,
                binds,
                binary: expression.get("isBinary").and_then(Value::as_bool) == Some(true),
                overrides,
            });
        }
    }
    let eyes = EyeSide::BOTH
        .into_iter()
        .filter_map(|side| {
            let bone = format!("/humanoid/humanBones/{}Eye/node", side.name());
            index(vrm.pointer(&bone)).map(|n| (side, n))
        })
        .collect();
    let look = vrm.get("lookAt");
    let kind = match look.and_then(|l| l.get("type")).and_then(Value::as_str) {
        Some("bone") => Some(LookKind::Bone),
        Some("expression") => Some(LookKind::Expression),
        _ => None,
    };
    let maps = [
        "rangeMapHorizontalInner",
        "rangeMapHorizontalOuter",
        "rangeMapVerticalDown",
        "rangeMapVerticalUp",
    ]
    .map(|key| range_map(look, key, "inputMaxValue", "outputScale"));
    let given = look
        .and_then(Value::as_object)
        .is_some_and(|l| l.keys().any(|k| k.starts_with("rangeMap")));
    let (look_ranges, bone_ranges) =
        look_at(kind, maps, given.then_some("VRMC_vrm.lookAt"), warnings);
    // The licence: modification defaults to prohibited, redistribution to not allowed.
    let meta = vrm.get("meta");
    let modification = meta
        .and_then(|m| m.get("modification"))
        .and_then(Value::as_str)
        .unwrap_or("prohibited");
    let redistribution = meta
        .and_then(|m| m.get("allowRedistribution"))
        .and_then(Value::as_bool)
        .unwrap_or(false);
    let url = meta
        .and_then(|m| m.get("licenseUrl"))
        .and_then(Value::as_str);
    let mut limits = Vec::new();
    if modification == "prohibited" {
        limits.push("modification prohibited".to_owned());
    } else if modification == "allowModification" {
        limits.push("modified copies not to be redistributed".to_owned());
    }
    if !redistribution {
        limits.push("redistribution not allowed".to_owned());
    }
    licence_warning(&limits, url, warnings);
    Vrm {
        version: "1.0",
        expressions,
        eyes,
        look_ranges,
        bone_ranges,
    }
}

/// What a look-at turns: the eye bones, or the look expressions.
#[derive(Clone, Copy, PartialEq, Eq)]
enum LookKind {
    Bone,
    Expression,
}

/// The range map `key` of `look`, read from its `input` and `output` fields (both
/// needed), if the file gives it.
fn range_map(look: Option<&Value>, key: &str, input: &str, output: &str) -> Option<VrmRange> {
    let map = look?.get(key)?;
    Some(VrmRange {
        input_max_deg: number(map.get(input))?,
        output_scale: number(map.get(output))?,
    })
}

/// The look-at ranges of a look of `kind` from its four maps (inner, outer, down,
/// up): expression looks take the specification's default for a map the file does
/// not give (and use the outer map for both sides); bone looks need all four, and
/// where the file gives some but not all (at `given`, a warning there says so) the
/// eyes turn by mien's own rule.
fn look_at(
    kind: Option<LookKind>,
    [inner, outer, down, up]: [Option<VrmRange>; 4],
    given: Option<&str>,
    warnings: &mut Vec<String>,
) -> (Option<VrmLookRanges>, Option<VrmBoneRanges>) {
    match kind {
        Some(LookKind::Expression) => {
            let or_default = |r: Option<VrmRange>| r.unwrap_or(VrmRange::DEFAULT);
            let ranges = VrmLookRanges {
                horizontal: or_default(outer),
                down: or_default(down),
                up: or_default(up),
            };
            (Some(ranges), None)
        }
        Some(LookKind::Bone) => {
            let ranges = (|| {
                Some(VrmBoneRanges {
                    inner: inner?,
                    outer: outer?,
                    down: down?,
                    up: up?,
                })
            })();
            if let (None, Some(at)) = (ranges, given) {
                warnings.push(format!(
                    "{at}: the eye bones' range maps are incomplete (each needs its input and output angle); \
                     the eyes turn by the gaze model's full scale and mien's stylised-eye rule"
                ));
            }
            (None, ranges)
        }
        None => (None, None),
    }
}

/// The warning for an avatar whose licence `limits` what may be done with copies of
/// it (a bake's `animation.glb` is one), naming the licence's `url`.
fn licence_warning(limits: &[String], url: Option<&str>, warnings: &mut Vec<String>) {
    if limits.is_empty() {
        return;
    }
    let url = url.filter(|u| !u.is_empty()).map_or_else(String::new, |u| {
        format!(", {}", mien_core::escape_control(u))
    });
    warnings.push(format!(
        "the VRM licence says {}{url}: the animation.glb a bake writes is a modified copy of \
         the avatar, so share it only as the licence allows (animation.vrma holds nothing of the avatar)",
        limits.join(" and ")
    ));
}

/// VRM 0.x: `blendShapeMaster.blendShapeGroups[{presetName, binds[{mesh, index,
/// weight 0..100}], isBinary}]`, `humanoid.humanBones[{bone, node}]`,
/// `firstPerson.lookAtTypeName` and its curves' ranges.
fn read_vrm0(vrm: &Value, shape: &FileShape, warnings: &mut Vec<String>) -> Vrm {
    let mut expressions: Vec<VrmExpression> = Vec::new();
    let groups = list(vrm.pointer("/blendShapeMaster/blendShapeGroups"));
    for (g, group) in groups.iter().enumerate() {
        let name = group
            .get("presetName")
            .and_then(Value::as_str)
            .unwrap_or("");
        let Some(preset) = VrmPreset::from_vrm0_name(name) else {
            continue;
        };
        if expressions.iter().any(|e| e.preset == preset) {
            warnings.push(format!(
                "VRM.blendShapeMaster.blendShapeGroups[{g}]: a second `{name}`; the first is used"
            ));
            continue;
        }
        // VRM 0.x binds name the mesh, and weigh 0..100.
        let binds = read_binds(
            group.get("binds"),
            &format!("VRM.blendShapeMaster.blendShapeGroups[{g}].binds"),
            0.01,
            |bind| {
                index(bind.get("mesh"))
                    .filter(|m| *m < shape.target_counts.len())
                    .ok_or_else(|| format!("mesh {} is not in the file", show(bind.get("mesh"))))
            },
            shape,
            warnings,
        );
        expressions.push(VrmExpression {
            preset,
            binds,
            binary: group.get("isBinary").and_then(Value::as_bool) == Some(true),
            overrides: [VrmOverride::None; 3],
        });
    }
    expressions.sort_by_key(|e| e.preset);
    let bones = list(vrm.pointer("/humanoid/humanBones"));
    let eyes = EyeSide::BOTH
        .into_iter()
        .filter_map(|side| {
            let name = format!("{}Eye", side.name());
            bones
                .iter()
                .find(|b| b.get("bone").and_then(Value::as_str) == Some(name.as_str()))
                .and_then(|b| index(b.get("node")))
                .map(|n| (side, n))
        })
        .collect();
    // A 0.x curve maps `xRange` degrees of gaze to `yRange`: degrees of bone, or a
    // blend shape's weight.
    let first_person = vrm.get("firstPerson");
    let kind = match first_person
        .and_then(|f| f.get("lookAtTypeName"))
        .and_then(Value::as_str)
    {
        Some("Bone") => Some(LookKind::Bone),
        Some("BlendShape") => Some(LookKind::Expression),
        _ => None,
    };
    let maps = [
        "lookAtHorizontalInner",
        "lookAtHorizontalOuter",
        "lookAtVerticalDown",
        "lookAtVerticalUp",
    ]
    .map(|key| range_map(first_person, key, "xRange", "yRange"));
    let given = first_person.and_then(Value::as_object).is_some_and(|f| {
        f.keys()
            .any(|k| k.starts_with("lookAtHorizontal") || k.starts_with("lookAtVertical"))
    });
    let (look_ranges, bone_ranges) =
        look_at(kind, maps, given.then_some("VRM.firstPerson"), warnings);
    let meta = vrm.get("meta");
    let licence = meta
        .and_then(|m| m.get("licenseName"))
        .and_then(Value::as_str)
        .unwrap_or("");
    if licence == "Redistribution_Prohibited" {
        let url = meta
            .and_then(|m| m.get("otherLicenseUrl"))
            .and_then(Value::as_str);
        licence_warning(&["redistribution prohibited".to_owned()], url, warnings);
    }
    Vrm {
        version: "0.x",
        expressions,
        eyes,
        look_ranges,
        bone_ranges,
    }
}

/// The binds in the array `binds` (at `at` in the file): each one's mesh found by
/// `mesh_of` (or a warning that names why not, and the bind skipped), then read by
/// [`morph_bind`] with its weight times `scale`.
fn read_binds(
    binds: Option<&Value>,
    at: &str,
    scale: f32,
    mesh_of: impl Fn(&Value) -> Result<usize, String>,
    shape: &FileShape,
    warnings: &mut Vec<String>,
) -> Vec<MorphBind> {
    let mut out = Vec::new();
    for (i, bind) in list(binds).iter().enumerate() {
        let here = format!("{at}[{i}]");
        match mesh_of(bind) {
            Ok(mesh) => out.extend(morph_bind(bind, mesh, scale, shape, &here, warnings)),
            Err(why) => warnings.push(format!("{here}: {why}; the bind is skipped")),
        }
    }
    out
}

/// One bind of `mesh`: its `index` (the morph target) and `weight` times `scale`,
/// clamped to 0..1; `None`, with a warning, where the target is not in the mesh.
fn morph_bind(
    bind: &Value,
    mesh: usize,
    scale: f32,
    shape: &FileShape,
    here: &str,
    warnings: &mut Vec<String>,
) -> Option<MorphBind> {
    let count = shape.target_counts.get(mesh).copied().unwrap_or(0);
    let Some(target) = index(bind.get("index")).filter(|t| *t < count) else {
        warnings.push(format!(
            "{here}: mesh {mesh} has {count} morph targets, not a target {}; the bind is skipped",
            show(bind.get("index"))
        ));
        return None;
    };
    let weight = number(bind.get("weight")).map_or(1.0, |w| (w * scale).clamp(0.0, 1.0));
    Some(MorphBind {
        mesh,
        target,
        weight,
    })
}

/// The array at `value`, or nothing.
fn list(value: Option<&Value>) -> &[Value] {
    value.and_then(Value::as_array).map_or(&[], Vec::as_slice)
}

/// A non-negative whole number.
fn index(value: Option<&Value>) -> Option<usize> {
    value
        .and_then(Value::as_u64)
        .and_then(|n| usize::try_from(n).ok())
}

/// A finite number.
fn number(value: Option<&Value>) -> Option<f32> {
    value
        .and_then(Value::as_f64)
        .filter(|x| x.is_finite())
        .map(|x| x as f32)
}

/// A JSON value as a message shows it.
fn show(value: Option<&Value>) -> String {
    value.map_or_else(|| "(none)".to_owned(), Value::to_string)
}

#[cfg(test)]
mod tests {
    use serde_json::json;

    use super::*;

    fn shape() -> FileShape {
        FileShape {
            node_meshes: vec![None, Some(0), Some(1)],
            target_counts: vec![4, 2],
        }
    }

    fn doc(value: Value) -> serde_json::Map<String, Value> {
        let Value::Object(map) = value else {
            unreachable!("an object")
        };
        map
    }

    #[test]
    fn reads_vrm1_presets_bones_and_ranges() {
        let document = doc(json!({"extensions": {"VRMC_vrm": {
            "specVersion": "1.0",
            "humanoid": {"humanBones": {"leftEye": {"node": 5}, "rightEye": {"node": 6}, "head": {"node": 4}}},
            "lookAt": {"type": "expression", "rangeMapHorizontalOuter": {"inputMaxValue": 45, "outputScale": 0.5}},
            "expressions": {
                "preset": {
                    "happy": {"morphTargetBinds": [{"node": 1, "index": 2, "weight": 0.8}], "overrideMouth": "blend"},
                    "aa": {"morphTargetBinds": [{"node": 2, "index": 1, "weight": 1.0}], "isBinary": true},
                    "lookLeft": {"morphTargetBinds": [{"node": 0, "index": 0, "weight": 1.0}, {"node": 1, "index": 9, "weight": 1}]}
                },
                "custom": {"wink": {"morphTargetBinds": [{"node": 1, "index": 3, "weight": 1.0}]}}
            }
        }}}));
        let mut warnings = Vec::new();
        let vrm = read(&document, &shape(), &mut warnings).expect("a VRM");
        assert_eq!(vrm.version, "1.0");
        assert_eq!(vrm.eyes, [(EyeSide::Left, 5), (EyeSide::Right, 6)]);
        let presets: Vec<VrmPreset> = vrm.expressions.iter().map(|e| e.preset).collect();
        assert_eq!(
            presets,
            [VrmPreset::Happy, VrmPreset::Aa, VrmPreset::LookLeft]
        );
        let happy = vrm.expression(VrmPreset::Happy).expect("happy");
        assert_eq!(
            happy.binds,
            [MorphBind {
                mesh: 0,
                target: 2,
                weight: 0.8
            }]
        );
        assert_eq!(happy.override_of(VrmGroup::Mouth), VrmOverride::Blend);
        assert_eq!(happy.override_of(VrmGroup::Blink), VrmOverride::None);
        assert!(vrm.expression(VrmPreset::Aa).expect("aa").binary);
        // Both of lookLeft's binds are unusable: node 0 shows no mesh, target 9 is not in mesh 0.
        assert!(
            vrm.expression(VrmPreset::LookLeft)
                .expect("lookLeft")
                .binds
                .is_empty()
        );
        assert_eq!(warnings.len(), 3, "{warnings:?}");
        assert!(warnings[0].contains("lookLeft.morphTargetBinds[0]: node 0 shows no mesh"));
        assert!(warnings[1].contains("mesh 0 has 4 morph targets, not a target 9"));
        // No `meta`: VRM 1.0's defaults, modification prohibited and no redistribution.
        assert!(warnings[2].starts_with(
            "the VRM licence says modification prohibited and redistribution not allowed: the animation.glb"
        ));
        let ranges = vrm.look_ranges.expect("expression looks");
        assert_eq!(ranges.horizontal.per_degree(), 0.5 / 45.0);
        assert_eq!(ranges.up, VrmRange::DEFAULT);
    }

    #[test]
    fn reads_vrm0_groups_under_their_1_0_names() {
        let document = doc(json!({"extensions": {"VRM": {
            "humanoid": {"humanBones": [{"bone": "rightEye", "node": 8}, {"bone": "leftEye", "node": 7}]},
            "firstPerson": {"lookAtTypeName": "Bone"},
            "blendShapeMaster": {"blendShapeGroups": [
                {"name": "Joy", "presetName": "joy", "binds": [{"mesh": 0, "index": 1, "weight": 100}]},
                {"name": "A", "presetName": "a", "binds": [{"mesh": 1, "index": 0, "weight": 50}]},
                {"name": "Blink_L", "presetName": "blink_l", "binds": [{"mesh": 3, "index": 0, "weight": 100}]},
                {"name": "Smirk", "presetName": "unknown", "binds": [{"mesh": 0, "index": 0, "weight": 100}]},
                {"name": "Joy2", "presetName": "joy", "binds": []}
            ]}
        }}}));
        let mut warnings = Vec::new();
        let vrm = read(&document, &shape(), &mut warnings).expect("a VRM");
        assert_eq!(vrm.version, "0.x");
        assert_eq!(vrm.eyes, [(EyeSide::Left, 7), (EyeSide::Right, 8)]);
        assert_eq!(vrm.look_ranges, None);
        assert_eq!(vrm.bone_ranges, None, "a bone look-at without its ranges");
        let presets: Vec<VrmPreset> = vrm.expressions.iter().map(|e| e.preset).collect();
        assert_eq!(
            presets,
            [VrmPreset::Happy, VrmPreset::Aa, VrmPreset::BlinkLeft]
        );
        assert_eq!(
            vrm.expression(VrmPreset::Aa).expect("aa").binds[0].weight,
            0.5
        );
        assert_eq!(warnings.len(), 2, "{warnings:?}");
        assert!(warnings[0].contains("binds[0]: mesh 3 is not in the file"));
        assert!(warnings[1].contains("a second `joy`"));
    }

    #[test]
    fn bone_look_at_ranges_give_the_full_turn() {
        let range = |x: f64, y: f64| json!({"xRange": x, "yRange": y});
        let document = doc(json!({"extensions": {"VRM": {"firstPerson": {
            "lookAtTypeName": "Bone",
            "lookAtHorizontalInner": range(90.0, 8.0),
            "lookAtHorizontalOuter": range(90.0, 12.0),
            "lookAtVerticalDown": range(60.0, 10.0),
            "lookAtVerticalUp": range(10.0, 5.0),
        }}}}));
        let vrm = read(&document, &shape(), &mut Vec::new()).unwrap();
        let full = crate::eye_bones::FullScale {
            yaw_deg: 30.0,
            pitch_deg: 25.0,
        };
        // Yaw: (8 + 12) / 2 × 30 / 90; pitch: (10 × 25 / 60 + 5, the up range's
        // 10° reached) / 2.
        let [yaw, pitch] = vrm.bone_ranges.unwrap().full_turn(full);
        // One map without its output angle: no ranges, and a warning says so.
        let incomplete = doc(json!({"extensions": {"VRMC_vrm": {"lookAt": {
            "type": "bone", "rangeMapHorizontalInner": {"inputMaxValue": 90},
        }}}}));
        let mut warnings = Vec::new();
        let vrm1 = read(&incomplete, &shape(), &mut warnings).unwrap();
        assert_eq!(vrm1.bone_ranges, None);
        assert!(
            warnings[0].starts_with("VRMC_vrm.lookAt: the eye bones' range maps are incomplete")
        );
        assert!((yaw - 10.0 / 3.0).abs() < 1e-5, "{yaw}");
        assert!((pitch - (250.0 / 60.0 + 5.0) / 2.0).abs() < 1e-5, "{pitch}");
    }

    #[test]
    fn a_licence_that_limits_copies_is_named() {
        let vrm1 = |meta: Value| doc(json!({"extensions": {"VRMC_vrm": {"meta": meta}}}));
        let mut warnings = Vec::new();
        read(
            &vrm1(
                json!({"modification": "allowModificationRedistribution", "allowRedistribution": true}),
            ),
            &shape(),
            &mut warnings,
        );
        assert!(warnings.is_empty(), "{warnings:?}");
        read(
            &vrm1(
                json!({"modification": "allowModification", "allowRedistribution": true,
                         "licenseUrl": "https://example.org/l"}),
            ),
            &shape(),
            &mut warnings,
        );
        assert_eq!(warnings.len(), 1);
        assert!(
            warnings[0].starts_with(
                "the VRM licence says modified copies not to be redistributed, https://example.org/l:"
            ),
            "{warnings:?}"
        );
        let vrm0 = doc(
            json!({"extensions": {"VRM": {"meta": {"licenseName": "Redistribution_Prohibited"}}}}),
        );
        warnings.clear();
        read(&vrm0, &shape(), &mut warnings);
        assert!(warnings[0].starts_with("the VRM licence says redistribution prohibited:"));
    }

    #[test]
    fn a_file_without_vrm_has_none() {
        let mut warnings = Vec::new();
        assert_eq!(
            read(&doc(json!({"asset": {}})), &shape(), &mut warnings),
            None
        );
        assert!(warnings.is_empty());
    }

    #[test]
    fn presets_know_their_groups_and_regions() {
        for preset in VrmPreset::ALL {
            assert_eq!(VrmPreset::from_name(preset.name()), Some(preset));
            assert_eq!(VrmPreset::ALL[preset.index()], preset);
        }
        assert_eq!(VrmPreset::from_vrm0_name("Sorrow"), Some(VrmPreset::Sad));
        assert_eq!(VrmPreset::Oh.group(), Some(VrmGroup::Mouth));
        assert!(VrmPreset::Happy.regions().contains(Region::Brows));
        assert!(!VrmPreset::Happy.regions().contains(Region::Gaze));
        assert!(VrmPreset::LookUp.regions().contains(Region::Gaze));
    }
}
