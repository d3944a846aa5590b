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
//! far as a ball of its width would and the iris stays in the eye. A VRM avatar
//! that declares how far its eye bones turn (its look-at range maps) turns them as
//! it declares instead.

use mien_core::Frame;
use mien_rig::eye_bones::{EyeSide, EyeTurn, full_scale, quat_rotate};
use mien_rig::{EyeRotations, RigBinding};

use crate::geometry::Primitive;
use crate::math::{self, Vec3};

/// The weights an eye-turned face takes after the binding's: per eye (left, right),
/// its turn toward the character's left, right, up and down.
pub(crate) const SLOTS: usize = 8;

/// The weights that follow the binding's for a face whose eyes its bones turn (see
/// `extras.mien.gaze` in [`plain_glb`](crate::plain_glb)): each eye's turn toward the
/// character's left, right, up and down in `frame`; none for a face without such eyes.
pub fn gaze_weights(binding: &RigBinding, frame: &Frame) -> Option<[f32; SLOTS]> {
    (!binding.eye_bones().is_empty()).then(|| slots(frame))
}

/// The gaze weights of `frame`, in [`SLOTS`] order.
fn slots(frame: &Frame) -> [f32; SLOTS] {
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

/// The eye's turn in the upright frame (+X the character's left, +Y up, +Z
/// forward) by `[yaw, pitch]` degrees at full scale.
fn upright_turn(side: EyeSide, [yaw, pitch]: [f32; 2]) -> EyeTurn {
    EyeTurn {
        side,
        up: [0.0, 1.0, 0.0],
        left: [1.0, 0.0, 0.0],
        yaw_full_deg: yaw,
        pitch_full_deg: pitch,
    }
}

/// The four full turns of `turn`, in [`SLOTS`] order: toward the character's left,
/// right, up and down.
fn turns(turn: &EyeTurn) -> [[f32; 4]; 4] {
    [
        turn.world_rotation(1.0, 0.0),
        turn.world_rotation(-1.0, 0.0),
        turn.world_rotation(0.0, 1.0),
        turn.world_rotation(0.0, -1.0),
    ]
}

/// Adds the eye turns to every primitive with eye weights: `pivots` are the
/// bones' points in the upright frame (by side), `slot_base` where the gaze
/// weights start in the weight buffer, `declared` the full turn (yaw, pitch in
/// degrees) the file declares for its eye bones, if it does (a VRM avatar's look-at
/// ranges); returns each eye's full turn.
pub(crate) fn add_turns(
    primitives: &mut [Primitive],
    eye_weights: &[Option<Vec<[f32; 2]>>],
    pivots: [Option<Vec3>; 2],
    slot_base: usize,
    declared: Option<[f32; 2]>,
) -> [[f32; 2]; 2] {
    let full = full_scale();
    let degrees = EyeSide::BOTH.map(|side| {
        declared.unwrap_or_else(|| {
            let scale = pivots[side.index()].map_or(1.0, |c| {
                ball_scale(primitives, eye_weights, side.index(), c)
            });
            [full.yaw_deg * scale, full.pitch_deg * scale]
        })
    });
    let turns = EyeSide::BOTH.map(|side| turns(&upright_turn(side, degrees[side.index()])));
    // Only the eyes whose bones turn them (those with a pivot) count.
    let turned = |w: &[f32; 2]| {
        EyeSide::BOTH
            .iter()
            .any(|s| pivots[s.index()].is_some() && w[s.index()] > 0.0)
    };
    for (p, weights) in primitives.iter_mut().zip(eye_weights) {
        let Some(weights) = weights.as_ref().filter(|ws| ws.iter().any(turned)) else {
            continue;
        };
        let first = p.position_deltas.len();
        for side in EyeSide::BOTH {
            for turn in &turns[side.index()] {
                let (mut dp, mut dn) = (
                    Vec::with_capacity(weights.len()),
                    Vec::with_capacity(weights.len()),
                );
                for ((pos, n), w) in p.positions.iter().zip(&p.normals).zip(weights) {
                    let w = w[side.index()];
                    let (d, e) = match pivots[side.index()] {
                        Some(c) if w > 0.0 => {
                            let turned = math::add(quat_rotate(*turn, math::sub(*pos, c)), c);
                            (
                                math::sub(turned, *pos),
                                math::sub(quat_rotate(*turn, *n), *n),
                            )
                        }
                        _ => ([0.0; 3], [0.0; 3]),
                    };
                    dp.push(math::scale(d, w));
                    dn.push(math::scale(e, w));
                }
                p.target_moves
                    .push(dp.iter().chain(&dn).any(|d| *d != [0.0; 3]));
                p.position_deltas.push(dp);
                p.normal_deltas.push(dn);
            }
        }
        p.gaze = Some((first, slot_base));
    }
    degrees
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
    // The upright frame's axes, back in the file's space: the frame's rows.
    let [left, up, _] = geometry.upright;
    Ok(binding
        .eye_bones()
        .iter()
        .map(|(side, _)| EyeTurn {
            up,
            left,
            ..upright_turn(*side, geometry.eye_degrees[side.index()])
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
        let full = full_scale();
        let [left, right, up, down] =
            turns(&upright_turn(EyeSide::Left, [full.yaw_deg, full.pitch_deg]));
        let f = [0.0, 0.0, 1.0];
        let (l, r, u, d) = (
            quat_rotate(left, f),
            quat_rotate(right, f),
            quat_rotate(up, f),
            quat_rotate(down, f),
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
