//! The 52 ARKit blend shapes as morph targets: which field makes each one, and the
//! evaluation of every field over the whole head (position and normal deltas), with a
//! right-side target made as the exact mirror image of its left twin.

mod brows;
mod cheeks_nose;
mod corners;
pub mod eyes;
mod jaw;
mod lips;
pub mod regions;
mod tongue;

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::arkit::NAMES;
use crate::eyes::margin_point;
use crate::math::mirror;
use crate::model::{Model, Part, Tag};

/// A displacement field: the delta (cm) of a vertex at full weight.
type Field = fn(&Anatomy, Vec3, &Tag) -> Vec3;

/// How a target is made.
#[derive(Clone, Copy)]
enum Make {
    /// A symmetric field (made exactly symmetric after evaluation).
    Both(Field),
    /// A field for the character's left side; the right twin is its mirror image.
    Left(Field),
    /// A jaw field: like `Both`/`Left` but the mouth cavity takes its own jaw weights
    /// instead of following the lips.
    JawBoth(Field),
    /// A sided jaw field.
    JawLeft(Field),
}

/// The field behind an ARKit name, for the `…Left` or unsided member of each pair;
/// `None` for `…Right` names.
fn make(name: &str) -> Option<Make> {
    use Make::*;
    Some(match name {
        "eyeBlinkLeft" => Left(eyes::blink),
        "eyeLookDownLeft" => Left(eyes::look_down),
        "eyeLookInLeft" => Left(eyes::look_in),
        "eyeLookOutLeft" => Left(eyes::look_out),
        "eyeLookUpLeft" => Left(eyes::look_up),
        "eyeSquintLeft" => Left(eyes::squint),
        "eyeWideLeft" => Left(eyes::wide),
        "jawForward" => JawBoth(jaw::forward),
        "jawLeft" => JawLeft(jaw::left),
        "jawOpen" => JawBoth(jaw::open),
        "mouthClose" => Both(jaw::close),
        "mouthFunnel" => Both(lips::funnel),
        "mouthPucker" => Both(lips::pucker),
        "mouthLeft" => Left(lips::shift_left),
        "mouthSmileLeft" => Left(corners::smile),
        "mouthFrownLeft" => Left(corners::frown),
        "mouthDimpleLeft" => Left(corners::dimple),
        "mouthStretchLeft" => Left(corners::stretch),
        "mouthRollLower" => Both(lips::roll_lower),
        "mouthRollUpper" => Both(lips::roll_upper),
        "mouthShrugLower" => Both(lips::shrug_lower),
        "mouthShrugUpper" => Both(lips::shrug_upper),
        "mouthPressLeft" => Left(lips::press),
        "mouthLowerDownLeft" => Left(lips::lower_down),
        "mouthUpperUpLeft" => Left(lips::upper_up),
        "browDownLeft" => Left(brows::down),
        "browInnerUp" => Both(brows::inner_up),
        "browOuterUpLeft" => Left(brows::outer_up),
        "cheekPuff" => Both(cheeks_nose::puff),
        "cheekSquintLeft" => Left(cheeks_nose::squint),
        "noseSneerLeft" => Left(cheeks_nose::sneer),
        "tongueOut" => Both(tongue::out),
        _ => return None,
    })
}

/// Extra bends of the normals (added to the displaced head's normals before they are
/// made unit) for the `…Left` or unsided target of a name: creases finer than the mesh.
fn bend(name: &str) -> Option<Field> {
    match name {
        "noseSneerLeft" => Some(cheeks_nose::sneer_bend),
        "browDownLeft" => Some(brows::down_bend),
        _ => None,
    }
}

/// The left twin of a `…Right` name.
fn left_twin(name: &str) -> Option<String> {
    name.strip_suffix("Right").map(|s| format!("{s}Left"))
}

/// How much of the lips' motion a mouth-cavity ring takes (ring 0 is the lip cut).
const BAG_FOLLOW: [f32; 6] = [1.0, 0.8, 0.4, 0.0, 0.0, 0.0];

/// One morph target: deltas per vertex of the model, in centimetres.
pub struct Target {
    /// The ARKit name.
    pub name: &'static str,
    /// Position deltas.
    pub positions: Vec<Vec3>,
    /// Normal deltas.
    pub normals: Vec<Vec3>,
}

/// Evaluates a field at one vertex, with the special cases of lid margins (their inner
/// ring follows its lid-edge vertex round the eyeball) and the mouth cavity.
fn eval(f: Field, jaw: bool, a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    match t.part {
        Part::LidMargin { side, inner: true } => {
            let parent = Tag {
                part: Part::Face,
                ..*t
            };
            let d = f(a, t.anchor, &parent);
            if d == Vec3::ZERO {
                return Vec3::ZERO;
            }
            let c = crate::eyes::centre(a, side);
            margin_point(t.anchor + d, c, a.eye.radius) - p
        }
        Part::MouthBag { ring } if !jaw => f(a, p, t) * BAG_FOLLOW[usize::from(ring).min(5)],
        Part::Neck | Part::Ear(_) | Part::Hair => Vec3::ZERO,
        _ => f(a, p, t),
    }
}

/// Evaluates all 52 targets over the model. `map` is the model's mirror map and
/// `normals` its neutral normals.
pub fn build(
    model: &Model,
    a: &Anatomy,
    map: &[u32],
    normals: &[Vec3],
) -> Result<Vec<Target>, String> {
    let mut done: Vec<Target> = Vec::new();
    for &name in NAMES.iter() {
        let target = match make(name) {
            Some(m) => {
                let (f, jaw, sided) = match m {
                    Make::Both(f) => (f, false, false),
                    Make::Left(f) => (f, false, true),
                    Make::JawBoth(f) => (f, true, false),
                    Make::JawLeft(f) => (f, true, true),
                };
                let mut d: Vec<Vec3> = model
                    .positions
                    .iter()
                    .zip(&model.tags)
                    .map(|(&p, t)| eval(f, jaw, a, p, t))
                    .collect();
                if !sided {
                    symmetrize(&mut d, &model.positions, map);
                }
                let moved: Vec<Vec3> = model
                    .positions
                    .iter()
                    .zip(&d)
                    .map(|(p, d)| *p + *d)
                    .collect();
                let mut n = model.normals(&moved, map, !sided);
                if let Some(b) = bend(name) {
                    for ((n, p), t) in n.iter_mut().zip(&model.positions).zip(&model.tags) {
                        *n = (*n + b(a, *p, t)).normalize();
                    }
                }
                let nd = n.iter().zip(normals).map(|(a, b)| *a - *b).collect();
                Target {
                    name,
                    positions: d,
                    normals: nd,
                }
            }
            None => {
                let twin = left_twin(name).ok_or_else(|| format!("no field for target {name}"))?;
                let left = done
                    .iter()
                    .find(|t| t.name == twin)
                    .ok_or_else(|| format!("{twin} must come before {name}"))?;
                let n = model.positions.len();
                Target {
                    name,
                    positions: (0..n)
                        .map(|i| mirror(left.positions[map[i] as usize]))
                        .collect(),
                    normals: (0..n)
                        .map(|i| mirror(left.normals[map[i] as usize]))
                        .collect(),
                }
            }
        };
        done.push(target);
    }
    Ok(done)
}

/// Makes a symmetric target's deltas exact mirror images across x = 0.
fn symmetrize(d: &mut [Vec3], positions: &[Vec3], map: &[u32]) {
    for i in 0..d.len() {
        let j = map[i] as usize;
        if j == i {
            d[i].x = 0.0;
        } else if positions[i].x < 0.0 {
            d[i] = mirror(d[j]);
        }
    }
}
