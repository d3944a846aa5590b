//! Generates mien's shipped head, `assets/faces/head.glb`, from the canonical face mesh
//! in `assets/faces/source/`: closes the lips and cuts the mouth and eye openings, closes
//! the mask into a head with hair, neck and ears, adds eyeballs, lid margins, a mouth
//! cavity, teeth and a tongue, authors the 52 ARKit morph targets from the landmark
//! regions and writes one glTF binary. The output is the same bytes on every run.
//!
//! Usage: `cargo run --manifest-path tools/headgen/Cargo.toml --release [-- OUT.glb]`.

mod anatomy;
mod arkit;
mod brows;
mod eyes;
mod face;
mod glb;
mod hair;
mod landmarks;
mod materials;
mod math;
mod model;
mod mouth;
mod obj;
mod raycast;
mod shapes;
mod skull;
mod targets;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use glam::Vec3;
use serde_json::json;

use crate::anatomy::Anatomy;
use crate::model::{Model, Piece, Shading, Side, Tag};

/// Centimetres (the canonical mesh's unit) to metres.
const CM_TO_M: f32 = 0.01;

/// Reads a source file to a string, naming it in errors.
fn read(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The vertices of an opening's rim, in order round it: the upper contour from corner
/// to corner, then the lower contour's inner points back.
fn rim(piece: &Piece, upper: &[u32], lower: &[u32]) -> Vec<(Vec3, Tag)> {
    upper
        .iter()
        .chain(lower[1..lower.len() - 1].iter().rev())
        .map(|&i| (piece.positions[i as usize], piece.tags[i as usize]))
        .collect()
}

/// Builds the whole head model and its anatomy.
fn build_model(src: &Path) -> Result<(Model, Anatomy), String> {
    let obj_path = src.join("canonical_face_model.obj");
    let lm_path = src.join("landmarks.json");
    let obj = obj::parse(&read(&obj_path)?, &obj_path.display().to_string())?;
    let lm = landmarks::Landmarks::parse(&read(&lm_path)?, &lm_path.display().to_string())?;
    let face = face::build(&obj, &lm)?;
    let a = Anatomy::new(&face.piece.positions, &lm)?;
    let mut piece = face.piece;
    let mouth_rim = rim(
        &piece,
        lm.get("lips_inner_upper")?,
        lm.get("lips_inner_lower")?,
    );
    let eye_rims = [
        (
            Side::Left,
            rim(
                &piece,
                lm.get("subject_left_eye_upper")?,
                lm.get("subject_left_eye_lower")?,
            ),
        ),
        (
            Side::Right,
            rim(
                &piece,
                lm.get("subject_right_eye_upper")?,
                lm.get("subject_right_eye_lower")?,
            ),
        ),
    ];
    skull::close_head(&mut piece, lm.get("face_oval")?);
    let mut m = Model::default();
    m.add("face", piece, Shading::Smooth);
    let brows = brows::build(&a, &m.positions, &m.surfaces[0].triangles);
    m.add("brows", brows, Shading::Smooth);
    let hair = hair::build(&m.positions, &m.surfaces[0].triangles);
    m.add("hair", hair, Shading::Smooth);
    m.add("neck", skull::neck(), Shading::Smooth);
    for side in [Side::Left, Side::Right] {
        m.add("ear", skull::ear(side), Shading::Smooth);
    }
    for (side, r) in &eye_rims {
        m.add(
            "lid margin",
            eyes::lid_margin(&a, *side, r),
            Shading::Smooth,
        );
        m.add(
            "eyeball",
            eyes::eyeball(&a, *side),
            Shading::Radial(eyes::centre(&a, *side)),
        );
    }
    m.add(
        "mouth cavity",
        mouth::cavity(&a, &mouth_rim),
        Shading::Smooth,
    );
    m.add("upper teeth", mouth::upper_teeth(&a), Shading::Smooth);
    m.add("lower teeth", mouth::lower_teeth(&a), Shading::Smooth);
    m.add("tongue", mouth::tongue(&a), Shading::Smooth);
    Ok((m, a))
}

/// The file's origin in source centimetres: the centre of the head's box (skin and
/// hair above the neck), rounded to a millimetre.
fn origin(m: &Model) -> Vec3 {
    let mut lo = Vec3::splat(f32::INFINITY);
    let mut hi = Vec3::splat(f32::NEG_INFINITY);
    for (p, t) in m.positions.iter().zip(&m.tags) {
        if matches!(
            t.part,
            model::Part::Face | model::Part::Scalp | model::Part::Hair | model::Part::Ear(_)
        ) {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
    }
    let c = (lo + hi) * 0.5;
    Vec3::new(
        0.0,
        (c.y * 10.0).round() / 10.0,
        (c.z * 10.0).round() / 10.0,
    )
}

/// Builds the head and writes it to the path given as the first argument, or to
/// `assets/faces/head.glb`; prints what each primitive holds.
fn run() -> Result<(), String> {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let root = here
        .join("../..")
        .canonicalize()
        .map_err(|e| format!("{}: {e}", here.display()))?;
    let src = root.join("assets/faces/source");
    let out = match std::env::args_os().nth(1) {
        Some(p) => PathBuf::from(p),
        None => root.join("assets/faces/head.glb"),
    };
    let (mut model, a) = build_model(&src)?;
    let map = model.mirror_map()?;
    model.symmetrize(&map);
    let normals = model.normals(&model.positions, &map, true);
    let targets = targets::build(&model, &a, &map, &normals)?;
    let o = origin(&model);
    let meta = glb::Meta {
        copyright: "Derived from MediaPipe's canonical face model, Copyright The MediaPipe Authors, \
                    Apache License 2.0 (see assets/faces/source/LICENSE)",
        extras: json!({
            "units": "metres",
            "up": "+Y",
            "forward": "+Z (the face looks toward +Z)",
            "characterLeft": "+X",
            "source": "assets/faces/source/canonical_face_model.obj",
            "recipe": "assets/faces/README.md",
        }),
    };
    let bytes = glb::write(&model, &normals, &targets, o, CM_TO_M, &meta)?;
    std::fs::write(&out, &bytes).map_err(|e| format!("{}: {e}", out.display()))?;
    println!(
        "wrote {} ({} bytes, {} vertices)",
        out.display(),
        bytes.len(),
        model.positions.len()
    );
    for p in glb::primitives(&model) {
        let moved: Vec<&str> = targets
            .iter()
            .filter(|t| {
                p.vertices
                    .iter()
                    .any(|&g| t.positions[g as usize] != Vec3::ZERO)
            })
            .map(|t| t.name)
            .collect();
        println!(
            "  {:<15} {:>5} vertices {:>5} triangles, {} targets move it",
            p.material.name(),
            p.vertices.len(),
            p.indices.len() / 3,
            moved.len()
        );
    }
    Ok(())
}

/// Runs the generator, reporting an error on stderr.
fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("headgen: {e}");
            ExitCode::FAILURE
        }
    }
}
