//! Which way is up: the face's up, forward and own left found from the scene,
//! and the geometry turned so that they are +Y, +Z and +X, whatever axes the
//! file was exported with.
//!
//! Up comes from the morph targets' regions where the binding drives both
//! upper-face targets (brows, eyelids, or a VRM avatar's blinks) and mouth targets
//! (jaw, lips, corners, or its vowels): the eyes are above the mouth. Else from a skeleton's head bone (its own +Y);
//! else the scene's +Y after node transforms. The character's left comes from
//! sided targets (`…Left` against `…Right`); where there are none, forward is
//! where the moving part of the face looks (the mean normal of the vertices the
//! targets move: the face looks where the nose points). An axis found within
//! [`SNAP_DEGREES`] of a scene axis is snapped to it, so files exported along
//! axes come out exactly upright.

use mien_core::Region;
use mien_rig::model::SceneNode;
use mien_rig::vrm::{VrmGroup, VrmPreset};
use mien_rig::{Input, RigBinding, TargetStatus};

use crate::geometry::{Primitive, WeightSource};
use crate::math::{self, Vec3};

/// How close (in degrees) a found axis must be to a scene axis to be snapped to it.
const SNAP_DEGREES: f32 = 25.0;

/// What part of the face a target moves, by the inputs that drive it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Part {
    Upper,
    Mouth,
}

/// A weighted sum of points, for a centroid.
#[derive(Debug, Clone, Copy, Default)]
struct Centroid {
    sum: [f64; 3],
    weight: f64,
}

impl Centroid {
    fn add(&mut self, p: Vec3, w: f64) {
        for (s, c) in self.sum.iter_mut().zip(p) {
            *s += f64::from(c) * w;
        }
        self.weight += w;
    }

    fn get(&self) -> Option<Vec3> {
        (self.weight > 0.0).then(|| self.sum.map(|s| (s / self.weight) as f32))
    }
}

/// The part and side (+1 left, −1 right, 0 neither) a driven target moves: by
/// the channels that drive it, or by the VRM presets that move it (a vowel the
/// mouth, a blink or look the eyes; an emotion, a whole-face preset, nothing).
fn classify(status: &TargetStatus) -> (Option<Part>, i32) {
    if let TargetStatus::Expressions(presets) = status {
        let mut part = None;
        let mut side = 0;
        for (preset, _) in presets {
            part = part.or(match preset.group() {
                Some(VrmGroup::Mouth) => Some(Part::Mouth),
                Some(VrmGroup::Blink | VrmGroup::LookAt) => Some(Part::Upper),
                None => None,
            });
            match preset {
                VrmPreset::BlinkLeft => side = 1,
                VrmPreset::BlinkRight => side = -1,
                _ => {}
            }
        }
        return (part, side);
    }
    let TargetStatus::Driven(drives) = status else {
        return (None, 0);
    };
    let mut part = None;
    let mut side = 0;
    for d in drives {
        match d.input {
            Input::Channel(channel, _) => {
                let p = match channel.region() {
                    Region::Brows | Region::Eyelids => Some(Part::Upper),
                    Region::Jaw | Region::Lips | Region::MouthCorners => Some(Part::Mouth),
                    _ => None,
                };
                part = part.or(p);
                let name = channel.name();
                if name.ends_with("Left") {
                    side = 1;
                } else if name.ends_with("Right") {
                    side = -1;
                }
            }
            Input::Viseme(_) | Input::LipSeal => part = part.or(Some(Part::Mouth)),
        }
    }
    (part, side)
}

/// The rotation (rows: the character's left, up and forward) that turns the
/// scene upright, facing +Z.
pub(crate) fn find_frame(
    primitives: &[Primitive],
    binding: &RigBinding,
    nodes: &[SceneNode],
) -> [Vec3; 3] {
    let mut upper = Centroid::default();
    let mut mouth = Centroid::default();
    let mut left = Centroid::default();
    let mut right = Centroid::default();
    let mut facing = [0.0f64; 3];
    for p in primitives {
        let WeightSource::Binding { mesh, .. } = p.weights else {
            continue;
        };
        let Some(bound) = binding.meshes().iter().find(|m| m.mesh == mesh) else {
            continue;
        };
        for (t, deltas) in p.position_deltas.iter().enumerate() {
            let Some(target) = bound.targets.get(t) else {
                continue;
            };
            let (part, side) = classify(&target.status);
            if part.is_none() {
                continue;
            }
            for (v, d) in deltas.iter().enumerate() {
                let w = f64::from(math::dot(*d, *d).sqrt());
                if w <= 0.0 || !w.is_finite() {
                    continue;
                }
                let at = p.positions[v];
                match part {
                    Some(Part::Upper) => upper.add(at, w),
                    Some(Part::Mouth) => mouth.add(at, w),
                    None => {}
                }
                match side {
                    1 => left.add(at, w),
                    -1 => right.add(at, w),
                    _ => {}
                }
                for (f, c) in facing.iter_mut().zip(p.normals[v]) {
                    *f += f64::from(c) * w;
                }
            }
        }
    }
    let head_bone = nodes.iter().find(|n| is_head_bone(&n.name)).map(|n| {
        let y = n.world[1];
        [y[0], y[1], y[2]]
    });
    let up = match (upper.get(), mouth.get()) {
        (Some(a), Some(b)) if length(math::sub(a, b)) > 0.0 => math::sub(a, b),
        _ => head_bone.unwrap_or([0.0, 1.0, 0.0]),
    };
    let up = snap(math::normalize_or(up, [0.0, 1.0, 0.0]));
    let facing = facing.map(|f| f as f32);
    let sided = match (left.get(), right.get()) {
        (Some(l), Some(r)) => Some(math::sub(l, r)),
        _ => None,
    };
    // Forward from the character's left where sided targets show it, else from
    // where the moving face looks; both kept square to up.
    let forward = match sided.map(|s| reject(s, up)).filter(|s| length(*s) > 1e-6) {
        Some(l) => math::cross(math::normalize_or(l, [1.0, 0.0, 0.0]), up),
        None => reject(facing, up),
    };
    let forward = if length(forward) > 1e-6 {
        forward
    } else {
        reject([0.0, 0.0, 1.0], up)
    };
    let forward = snap(math::normalize_or(
        if length(forward) > 1e-6 {
            forward
        } else {
            reject([0.0, -1.0, 0.0], up)
        },
        [0.0, 0.0, 1.0],
    ));
    let forward = math::normalize_or(reject(forward, up), [0.0, 0.0, 1.0]);
    let left = math::normalize_or(math::cross(up, forward), [1.0, 0.0, 0.0]);
    [left, up, forward]
}

/// Turns `primitives` upright (see the module docs): positions, normals and
/// deltas rotated so that the face's up is +Y and it looks along +Z; returns the
/// rotation (rows), to turn other points of the scene with them.
pub(crate) fn make_upright(
    primitives: &mut [Primitive],
    binding: &RigBinding,
    nodes: &[SceneNode],
) -> [Vec3; 3] {
    let frame = find_frame(primitives, binding, nodes);
    if frame == [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
        return frame;
    }
    let turn = |v: Vec3| {
        [
            math::dot(frame[0], v),
            math::dot(frame[1], v),
            math::dot(frame[2], v),
        ]
    };
    for p in primitives {
        for v in p
            .positions
            .iter_mut()
            .chain(p.normals.iter_mut())
            .chain(p.position_deltas.iter_mut().flatten())
            .chain(p.normal_deltas.iter_mut().flatten())
        {
            *v = turn(*v);
        }
    }
    frame
}

/// Whether a node's name is a skeleton's head bone (`Head`, `mixamorig:Head`,
/// `head_JNT`), not an end bone above it.
fn is_head_bone(name: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    let stem = lower
        .rsplit([':', '|', '/'])
        .next()
        .unwrap_or(&lower)
        .trim_end_matches("_jnt")
        .trim_end_matches("_bone");
    stem == "head" || stem == "head_m" || stem == "bip01 head" || stem == "bip001 head"
}

fn length(v: Vec3) -> f32 {
    math::dot(v, v).sqrt()
}

/// `v` less its part along the unit vector `axis`.
fn reject(v: Vec3, axis: Vec3) -> Vec3 {
    math::sub(v, math::scale(axis, math::dot(v, axis)))
}

/// The unit vector `v`, or the scene axis within [`SNAP_DEGREES`] of it.
fn snap(v: Vec3) -> Vec3 {
    let cos = SNAP_DEGREES.to_radians().cos();
    for k in 0..3 {
        for sign in [1.0f32, -1.0] {
            if v[k] * sign >= cos {
                let mut axis = [0.0; 3];
                axis[k] = sign;
                return axis;
            }
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn head_bones_are_told_from_their_neighbours() {
        for name in ["Head", "mixamorig:Head", "head_JNT", "Armature|head"] {
            assert!(is_head_bone(name), "{name}");
        }
        for name in ["HeadTop_End", "Wolf3D_Head", "Neck", "headphones"] {
            assert!(!is_head_bone(name), "{name}");
        }
    }

    #[test]
    fn near_axes_snap_and_others_stay() {
        assert_eq!(snap([0.1, 0.0, -0.995]), [0.0, 0.0, -1.0]);
        let diagonal = [0.6, 0.8, 0.0];
        assert_eq!(snap(diagonal), diagonal);
    }
}
