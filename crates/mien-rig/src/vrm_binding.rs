//! The binding of a VRM avatar's preset expressions: which presets the rig maps
//! drive (`vrm:happy` and the like, from `assets/rigs/vrm.ron` or a user's map), and
//! the per-frame step that turns their weights into morph weights, with VRM 1.0's
//! binary presets and overrides.

use mien_core::{Frame, Region};

use crate::Face;
use crate::binding::{BoundTarget, Drive, TargetStatus};
use crate::eye_bones;
use crate::rig_map::Input;
use crate::vrm::{MorphBind, VrmExpression, VrmGroup, VrmOverride, VrmPreset};

/// What the binding does with one of the face's preset expressions.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundExpression {
    /// The preset.
    pub preset: VrmPreset,
    /// The morph targets it moves, as the file binds them.
    pub binds: Vec<MorphBind>,
    /// Driven by these entries, or at rest and why.
    pub status: ExpressionStatus,
}

/// Whether a preset expression is driven.
#[derive(Debug, Clone, PartialEq)]
pub enum ExpressionStatus {
    /// Driven by these entries (summed, then clamped to 0..1).
    Driven(Vec<Drive>),
    /// At rest, for this reason (to follow "at rest because").
    Rests(String),
}

/// One driven preset, ready for the per-frame step: its inputs, how it shows and
/// overrides, and the weight slots of its targets.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ExpressionStep {
    preset: VrmPreset,
    terms: Vec<(Input, f64)>,
    binary: bool,
    overrides: [VrmOverride; 3],
    pub(crate) binds: Vec<(usize, f32)>,
}

/// What the preset binding needs to know of the rest of the binding.
pub(crate) struct Context<'a> {
    /// The entries of each used map that name `vrm:<preset>`, by preset.
    pub(crate) drives: &'a dyn Fn(VrmPreset) -> Vec<Drive>,
    /// Why a preset no entry drives rests.
    pub(crate) undriven: &'a dyn Fn(VrmPreset) -> String,
    /// Whether the maps were given by the user (used as given) or chosen for the face.
    pub(crate) given: bool,
    /// The regions whose targets the other maps drive (with the map that drives each).
    pub(crate) taken: Vec<(Region, String)>,
    /// Whether a target `(mesh, index)` is driven by the other maps.
    pub(crate) target_driven: &'a dyn Fn(usize, usize) -> bool,
}

/// Decides, for every preset of the face's VRM declaration, whether it is driven.
pub(crate) fn resolve(face: &Face, context: &Context<'_>) -> Vec<BoundExpression> {
    let Some(vrm) = face.vrm() else {
        return Vec::new();
    };
    let moves = |b: &MorphBind| {
        face.meshes()
            .get(b.mesh)
            .is_some_and(|m| m.target_moves(b.target))
    };
    let mut bound: Vec<BoundExpression> = vrm
        .expressions
        .iter()
        .map(|expression| {
            let preset = expression.preset;
            let drives = (context.drives)(preset);
            let status = if drives.is_empty() {
                ExpressionStatus::Rests((context.undriven)(preset))
            } else if !expression.binds.iter().any(moves) {
                ExpressionStatus::Rests("the morph targets it binds move nothing".to_owned())
            } else if let Some(b) = expression
                .binds
                .iter()
                .find(|b| (context.target_driven)(b.mesh, b.target))
            {
                let name = face.meshes()[b.mesh]
                    .target_names
                    .get(b.target)
                    .cloned()
                    .unwrap_or_else(|| format!("target {}", b.target));
                ExpressionStatus::Rests(format!("its target {name} is driven by name"))
            } else if let Some((region, map)) = (!context.given)
                .then(|| {
                    context
                        .taken
                        .iter()
                        .find(|(r, _)| preset.regions().contains(*r))
                })
                .flatten()
            {
                ExpressionStatus::Rests(format!(
                    "the face's {map} targets drive its {}",
                    region.name().replace('_', " ")
                ))
            } else if preset.group() == Some(VrmGroup::LookAt) && vrm.look_ranges.is_none() {
                ExpressionStatus::Rests(
                    "the file's look-at turns bones, not expressions".to_owned(),
                )
            } else {
                ExpressionStatus::Driven(scaled(drives, preset, vrm))
            };
            BoundExpression {
                preset,
                binds: expression.binds.clone(),
                status,
            }
        })
        .collect();
    // Both eyes' own blinks make the both-eyes blink redundant.
    let driven = |bound: &[BoundExpression], p: VrmPreset| {
        bound
            .iter()
            .any(|b| b.preset == p && matches!(b.status, ExpressionStatus::Driven(_)))
    };
    if driven(&bound, VrmPreset::BlinkLeft) && driven(&bound, VrmPreset::BlinkRight) {
        for b in bound.iter_mut().filter(|b| b.preset == VrmPreset::Blink) {
            if matches!(b.status, ExpressionStatus::Driven(_)) {
                b.status = ExpressionStatus::Rests(
                    "blinkLeft and blinkRight close the eyes one by one".to_owned(),
                );
            }
        }
    }
    bound
}

/// The regions that `targets` driven by name move, each with the map that drives it
/// first (a viseme moves the jaw and lips).
pub(crate) fn taken_regions<'a>(
    targets: impl Iterator<Item = &'a BoundTarget>,
) -> Vec<(Region, String)> {
    let mut taken: Vec<(Region, String)> = Vec::new();
    for drive in targets.flat_map(|t| match &t.status {
        TargetStatus::Driven(drives) => drives.as_slice(),
        _ => &[],
    }) {
        // A viseme moves the whole mouth: the jaw and the lips.
        let regions = match drive.input.region() {
            Some(region) => vec![region],
            None => vec![Region::Jaw, Region::Lips],
        };
        for region in regions {
            if !taken.iter().any(|(r, _)| *r == region) {
                taken.push((region, drive.map.clone()));
            }
        }
    }
    taken
}

/// Marks the targets the driven presets of `bound` move, in `meshes` (each mesh's
/// index and targets): moved by those presets, with each bind's weight.
pub(crate) fn mark_targets<'a>(
    bound: &[BoundExpression],
    meshes: impl Iterator<Item = (usize, &'a mut Vec<BoundTarget>)>,
) {
    let mut meshes: Vec<(usize, &mut Vec<BoundTarget>)> = meshes.collect();
    for expression in bound {
        if !matches!(expression.status, ExpressionStatus::Driven(_)) {
            continue;
        }
        for b in &expression.binds {
            let Some(target) = meshes
                .iter_mut()
                .find(|(m, _)| *m == b.mesh)
                .and_then(|(_, targets)| targets.get_mut(b.target))
            else {
                continue;
            };
            match &mut target.status {
                TargetStatus::Expressions(list) => list.push((expression.preset, b.weight)),
                TargetStatus::Driven(_) => {}
                other => *other = TargetStatus::Expressions(vec![(expression.preset, b.weight)]),
            }
        }
    }
}

/// A look's drives scaled by the file's range map: a gaze channel at 100 % is the
/// gaze model's full scale in degrees.
fn scaled(drives: Vec<Drive>, preset: VrmPreset, vrm: &crate::vrm::Vrm) -> Vec<Drive> {
    let Some(ranges) = vrm.look_ranges else {
        return drives;
    };
    let full = eye_bones::full_scale();
    let per_unit = match preset {
        VrmPreset::LookLeft | VrmPreset::LookRight => ranges.horizontal.per_degree() * full.yaw_deg,
        VrmPreset::LookUp => ranges.up.per_degree() * full.pitch_deg,
        VrmPreset::LookDown => ranges.down.per_degree() * full.pitch_deg,
        _ => return drives,
    };
    drives
        .into_iter()
        .map(|d| Drive {
            gain: d.gain * f64::from(per_unit),
            ..d
        })
        .collect()
}

/// The per-frame step of a driven preset, its targets' weight slots found by `slot`.
pub(crate) fn step(
    bound: &BoundExpression,
    expression: &VrmExpression,
    slot: impl Fn(usize, usize) -> usize,
) -> Option<ExpressionStep> {
    let ExpressionStatus::Driven(drives) = &bound.status else {
        return None;
    };
    Some(ExpressionStep {
        preset: bound.preset,
        terms: drives.iter().map(|d| (d.input, d.gain)).collect(),
        binary: expression.binary,
        overrides: expression.overrides,
        binds: expression
            .binds
            .iter()
            .map(|b| (slot(b.mesh, b.target), b.weight))
            .collect(),
    })
}

/// Adds the driven presets' morph weights for `frame` to `weights` (each slot a
/// preset binds holds 0 before, as no other map drives it), then clamps those slots
/// to 1. A preset's weight is its inputs' sum, clamped to 0..1, and for a binary
/// preset 1 over 0.5 and else 0; a group's presets (the vowels, the blinks, the
/// looks) are multiplied by `1 − Σ` of the other presets' overrides of that group (a
/// `block` counts 1 while its preset shows, a `blend` its weight), floored at 0, and a
/// binary preset so weakened at all shows not at all. Does not allocate.
pub(crate) fn apply(steps: &[ExpressionStep], frame: &Frame, weights: &mut [f32]) {
    if steps.is_empty() {
        return;
    }
    let mut values = [0.0f64; VrmPreset::ALL.len()];
    for step in steps {
        let sum: f64 = step.terms.iter().map(|(i, g)| g * i.read(frame)).sum();
        let value = sum.clamp(0.0, 1.0);
        values[step.preset.index()] = if step.binary {
            if value > 0.5 { 1.0 } else { 0.0 }
        } else {
            value
        };
    }
    let mut multipliers = [1.0f64; 3];
    for group in VrmGroup::ALL {
        let amount: f64 = steps
            .iter()
            .filter(|s| s.preset.group() != Some(group))
            .map(|s| {
                let value = values[s.preset.index()];
                match s.overrides[group.index()] {
                    VrmOverride::None => 0.0,
                    VrmOverride::Block => f64::from(u8::from(value > 0.0)),
                    VrmOverride::Blend => value,
                }
            })
            .sum();
        multipliers[group.index()] = (1.0 - amount).clamp(0.0, 1.0);
    }
    for step in steps {
        let mut applied = values[step.preset.index()];
        if let Some(group) = step.preset.group() {
            applied *= multipliers[group.index()];
        }
        if step.binary && applied < 1.0 {
            applied = 0.0;
        }
        for &(slot, weight) in &step.binds {
            weights[slot] += (f64::from(weight) * applied) as f32;
        }
    }
    for step in steps {
        for &(slot, _) in &step.binds {
            weights[slot] = weights[slot].min(1.0);
        }
    }
}

/// What a person should know of the driven presets' overrides: for each group that
/// has driven presets (the vowels, the blinks, the looks), the other driven presets
/// that stop it (`block`) or weaken it (`blend`) while they show.
pub(crate) fn override_warnings(steps: &[ExpressionStep]) -> Vec<String> {
    let mut out = Vec::new();
    for group in VrmGroup::ALL {
        if !steps.iter().any(|s| s.preset.group() == Some(group)) {
            continue;
        }
        let (what, key) = (group.noun(), group.override_key());
        let by = |kind: VrmOverride| -> Vec<&str> {
            steps
                .iter()
                .filter(|s| s.preset.group() != Some(group) && s.overrides[group.index()] == kind)
                .map(|s| s.preset.name())
                .collect()
        };
        let (block, blend) = (by(VrmOverride::Block), by(VrmOverride::Blend));
        let one = |names: &[&str], single: &'static str, plural: &'static str| {
            if names.len() == 1 { single } else { plural }
        };
        let mut segments = Vec::new();
        if !block.is_empty() {
            segments.push(format!(
                "{} {} the {what} while {} (`{key}: block`)",
                block.join(", "),
                one(&block, "stops", "stop"),
                one(&block, "it shows", "they show"),
            ));
        }
        if !blend.is_empty() {
            segments.push(format!(
                "{} {} the {what} by {} weight (`{key}: blend`)",
                blend.join(", "),
                one(&blend, "weakens", "weaken"),
                one(&blend, "its", "their"),
            ));
        }
        if !segments.is_empty() {
            out.push(format!("the avatar's VRM {}", segments.join("; ")));
        }
    }
    out
}

/// Every input the preset steps read.
pub(crate) fn inputs(steps: &[ExpressionStep]) -> impl Iterator<Item = Input> + '_ {
    steps.iter().flat_map(|s| s.terms.iter().map(|(i, _)| *i))
}
