//! Eyes turned by bones: where a face's skeleton turns its eyes (its gaze
//! channels drive no target; see [`RigBinding::eye_bones`]), each eye's turn is
//! added to the geometry as four morph targets, the eye turned the full scale
//! toward the character's left, right, up and down about its bone, each vertex by
//! its skin weight on the bone; a frame's gaze channels weigh them, as ARKit's
//! `eyeLook…` shapes are weighed. A blend of such targets turns the eye along the
//! chord rather than the arc, short of the turn by at most 1 − cos(θ/2) of its
//! radius (under 3.4 % at half the full 30°).
//!
//! The full scale is the gaze model's (30° of yaw, 25° of pitch) for an eye that
//! is a ball about its bone; an eye whose front lies farther from its bone than
//! half its width (a stylised eye, a flat iris over a shallow white, turned about
//! a point deep in the head) turns by as much less, so that its front travels as
//! far as a ball of its width would and the iris stays in the eye.

use mien_core::Frame;
use mien_rig::eye_bones::{EyeSide, EyeTurn, PITCH_FULL_SCALE_DEG, YAW_FULL_SCALE_DEG};
use mien_rig::{EyeRotations, RigBinding};

use crate::geometry::Primitive;
use crate::math::{self, Vec3};

/// The weights an eye-turned face takes after the binding's: per eye (left, right),
/// its turn toward the character's left, right, up and down.
pub(crate) const SLOTS: usize = 8;

/// The gaze weights of `frame`, in [`SLOTS`] order.
pub(crate) fn slots(frame: &Frame) -> [f32; SLOTS] {
    let eyes = EyeRotations::of(frame);
    let mut out = [0.0; SLOTS];
    for (k, [yaw, pitch, _]) in [eyes.left, eyes.right].into_iter().enumerate() {
        out[k * 4..k * 4 + 4].copy_from_slice(&[
            yaw.max(0.0),
            (-yaw).max(0.0),
            pitch.max(0.0),
            (-pitch).max(0.0),
        ]);
    }
    out
}

/// The four turns of one eye at `scale` of the full scale, in [`SLOTS`] order: a
/// rotation matrix (rows) in the upright frame (+X the character's left, +Y up,
/// +Z forward).
fn turns(scale: f32) -> [[Vec3; 3]; 4] {
    let yaw = YAW_FULL_SCALE_DEG.to_radians() * scale;
    let pitch = PITCH_FULL_SCALE_DEG.to_radians() * scale;
    // About +Y: forward toward +X (the character's left) for a positive angle.
    let about_y = |a: f32| {
        [
            [a.cos(), 0.0, a.sin()],
            [0.0, 1.0, 0.0],
            [-a.sin(), 0.0, a.cos()],
        ]
    };
    // About +X by −a: forward toward +Y (up) for a positive a.
    let up = |a: f32| {
        [
            [1.0, 0.0, 0.0],
            [0.0, a.cos(), a.sin()],
            [0.0, -a.sin(), a.cos()],
        ]
    };
    [about_y(yaw), about_y(-yaw), up(pitch), up(-pitch)]
}

fn apply(m: &[Vec3; 3], v: Vec3) -> Vec3 {
    [math::dot(m[0], v), math::dot(m[1], v), math::dot(m[2], v)]
}

/// Adds the eye turns to every primitive with eye weights: `pivots` are the
/// bones' points in the upright frame (by side), `slot_base` where the gaze
/// weights start in the weight buffer; returns each eye's share of the full scale.
pub(crate) fn add_turns(
    primitives: &mut [Primitive],
    eye_weights: &[Option<Vec<[f32; 2]>>],
    pivots: [Option<Vec3>; 2],
    slot_base: usize,
) -> [f32; 2] {
    let scales = EyeSide::BOTH.map(|side| {
        pivots[side.index()].map_or(1.0, |c| {
            ball_scale(primitives, eye_weights, side.index(), c)
        })
    });
    let turns = scales.map(turns);
    for (p, weights) in primitives.iter_mut().zip(eye_weights) {
        let Some(weights) = weights else { continue };
        let first = p.position_deltas.len();
        for side in EyeSide::BOTH {
            for turn in &turns[side.index()] {
                let (mut dp, mut dn) = (Vec::with_capacity(weights.len()), Vec::new());
                dn.reserve(weights.len());
                for ((pos, n), w) in p.positions.iter().zip(&p.normals).zip(weights) {
                    let w = w[side.index()];
                    match pivots[side.index()] {
                        Some(c) if w > 0.0 => {
                            let turned = math::add(apply(turn, math::sub(*pos, c)), c);
                            dp.push(math::scale(math::sub(turned, *pos), w));
                            dn.push(math::scale(math::sub(apply(turn, *n), *n), w));
                        }
                        _ => {
                            dp.push([0.0; 3]);
                            dn.push([0.0; 3]);
                        }
                    }
                }
                p.target_moves
                    .push(dp.iter().chain(&dn).any(|d| *d != [0.0; 3]));
                p.position_deltas.push(dp);
                p.normal_deltas.push(dn);
            }
        }
        p.gaze = Some((first, slot_base));
    }
    scales
}

/// How a bake turns `binding`'s bone-turned eyes of `face`: about the face's own up
/// and left (as the renderer finds them to turn it upright), by the full scale the
/// renderer turns each (see the module docs).
pub fn eye_turns(
    face: &mien_rig::Face,
    binding: &RigBinding,
) -> Result<Vec<EyeTurn>, crate::RenderError> {
    if binding.eye_bones().is_empty() {
        return Ok(Vec::new());
    }
    let geometry = crate::geometry::Geometry::from_face(face, binding)?;
    let [left, up, _] = geometry.upright;
    Ok(binding
        .eye_bones()
        .iter()
        .filter_map(|(side, _)| {
            let bone = face.model().eye(*side)?;
            let scale = geometry.eye_scales[side.index()];
            Some(EyeTurn {
                side: *side,
                node: bone.node,
                up,
                left,
                yaw_full_deg: YAW_FULL_SCALE_DEG * scale,
                pitch_full_deg: PITCH_FULL_SCALE_DEG * scale,
            })
        })
        .collect())
}

/// The share of the full scale an eye turns (see the module docs): half its
/// width across the face over how far its front lies ahead of its bone's point
/// `c`, at most 1; its vertices are those that follow the bone by more than half.
fn ball_scale(
    primitives: &[Primitive],
    eye_weights: &[Option<Vec<[f32; 2]>>],
    side: usize,
    c: Vec3,
) -> f32 {
    let (mut left, mut right, mut front) = (f32::INFINITY, f32::NEG_INFINITY, f32::NEG_INFINITY);
    for (p, weights) in primitives.iter().zip(eye_weights) {
        let Some(weights) = weights else { continue };
        for (pos, w) in p.positions.iter().zip(weights) {
            if w[side] > 0.5 {
                left = left.min(pos[0]);
                right = right.max(pos[0]);
                front = front.max(pos[2] - c[2]);
            }
        }
    }
    let half_width = (right - left) / 2.0;
    if half_width.is_finite() && front.is_finite() && front > half_width && half_width > 0.0 {
        half_width / front
    } else {
        1.0
    }
}

/// The bones' points by side, for `binding`'s bone-turned eyes.
pub(crate) fn pivots(face: &mien_rig::Face, binding: &RigBinding) -> [Option<Vec3>; 2] {
    let mut out = [None, None];
    for (side, _) in binding.eye_bones() {
        out[side.index()] = face.model().eye(*side).map(|e| e.pivot);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_turns_move_forward_toward_the_left_right_up_and_down() {
        let [left, right, up, down] = turns(1.0);
        let f = [0.0, 0.0, 1.0];
        let (l, r, u, d) = (
            apply(&left, f),
            apply(&right, f),
            apply(&up, f),
            apply(&down, f),
        );
        assert!(l[0] > 0.49 && l[0] < 0.51 && l[2] > 0.86, "{l:?}");
        assert!(r[0] < -0.49, "{r:?}");
        assert!(u[1] > 0.42 && u[1] < 0.43, "{u:?}");
        assert!(d[1] < -0.42, "{d:?}");
    }

    #[test]
    fn gaze_slots_split_each_channel_into_its_two_sides() {
        let mut frame = Frame::NEUTRAL;
        frame[mien_core::Channel::YawEyeballLeft] = 50.0;
        frame[mien_core::Channel::PitchEyeballRight] = -20.0;
        assert_eq!(slots(&frame), [0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.2]);
    }
}
