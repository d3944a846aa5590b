//! Checks the shipped `assets/faces/head.glb` with the `gltf` crate: it loads, names the
//! 52 ARKit targets on its mesh, is what the generator makes today, and its targets
//! move what their names say, by amounts large enough to see.

use std::path::PathBuf;

/// Path of the shipped head.
fn shipped() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/faces/head.glb")
}

/// The ARKit names in Apple's order, as mien reads them.
fn arkit() -> Vec<String> {
    std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/rigs/arkit52_shapes.txt"),
    )
    .unwrap()
    .lines()
    .map(str::trim)
    .filter(|l| !l.is_empty() && !l.starts_with('#'))
    .map(str::to_owned)
    .collect()
}

/// One primitive read back: material name, positions and per-target position deltas.
struct Prim {
    material: String,
    positions: Vec<[f32; 3]>,
    deltas: Vec<Vec<[f32; 3]>>,
}

/// Loads a GLB and returns its target names and primitives.
fn load(bytes: &[u8]) -> (Vec<String>, Vec<Prim>) {
    let g = gltf::Gltf::from_slice(bytes).expect("head.glb parses");
    let blob = g.blob.clone().expect("GLB has a BIN chunk");
    assert_eq!(g.meshes().count(), 1, "one mesh");
    let mesh = g.meshes().next().unwrap();
    let extras: serde_json::Value =
        serde_json::from_str(mesh.extras().as_ref().expect("mesh extras").get()).unwrap();
    let names: Vec<String> = extras["targetNames"]
        .as_array()
        .expect("targetNames")
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    let mut prims = Vec::new();
    for p in mesh.primitives() {
        let r = p.reader(|_| Some(&blob[..]));
        let positions: Vec<[f32; 3]> = r.read_positions().expect("positions").collect();
        assert_eq!(r.read_normals().expect("normals").count(), positions.len());
        let deltas: Vec<Vec<[f32; 3]>> = r
            .read_morph_targets()
            .map(|(pos, nor, _)| {
                let d: Vec<[f32; 3]> = pos.expect("POSITION deltas").collect();
                assert_eq!(nor.expect("NORMAL deltas").count(), d.len());
                d
            })
            .collect();
        let material = p.material().name().unwrap_or("").to_string();
        prims.push(Prim {
            material,
            positions,
            deltas,
        });
    }
    (names, prims)
}

#[test]
fn loads_with_the_arkit_names_on_every_primitive() {
    let bytes = std::fs::read(shipped()).expect("assets/faces/head.glb exists");
    assert!(
        bytes.len() < 5_000_000,
        "head.glb stays small ({} bytes)",
        bytes.len()
    );
    let (names, prims) = load(&bytes);
    assert_eq!(names, arkit());
    let materials: Vec<&str> = prims.iter().map(|p| p.material.as_str()).collect();
    for m in [
        "skin",
        "lips",
        "brows",
        "mouth_interior",
        "teeth",
        "tongue",
        "sclera",
        "iris",
        "pupil",
        "hair",
    ] {
        assert!(
            materials.contains(&m),
            "material {m} present in {materials:?}"
        );
    }
    for p in &prims {
        assert_eq!(p.deltas.len(), 52, "{} carries all targets", p.material);
    }
}

#[test]
fn generator_reproduces_the_shipped_file() {
    let out = std::env::temp_dir().join(format!("headgen-test-{}.glb", std::process::id()));
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_headgen"))
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    let made = std::fs::read(&out).unwrap();
    let _ = std::fs::remove_file(&out);
    let shipped = std::fs::read(shipped()).unwrap();
    if made == shipped {
        return;
    }
    // Another platform's libm may round a sine differently in the last bit; accept that,
    // but nothing more.
    let (names_a, a) = load(&made);
    let (names_b, b) = load(&shipped);
    assert_eq!(
        names_a, names_b,
        "assets/faces/head.glb is stale: rerun the generator"
    );
    assert_eq!(
        a.len(),
        b.len(),
        "assets/faces/head.glb is stale: rerun the generator"
    );
    let close = |x: &[[f32; 3]], y: &[[f32; 3]]| {
        x.len() == y.len()
            && x.iter()
                .zip(y)
                .all(|(u, v)| u.iter().zip(v).all(|(p, q)| (p - q).abs() <= 1e-6))
    };
    for (p, q) in a.iter().zip(&b) {
        let same = p.material == q.material
            && close(&p.positions, &q.positions)
            && p.deltas.iter().zip(&q.deltas).all(|(x, y)| close(x, y));
        assert!(
            same,
            "assets/faces/head.glb is stale ({}): rerun the generator",
            p.material
        );
    }
}

#[test]
fn targets_move_what_their_names_say() {
    let bytes = std::fs::read(shipped()).unwrap();
    let (names, prims) = load(&bytes);
    let idx = |n: &str| names.iter().position(|x| x == n).unwrap();
    let lips = prims.iter().find(|p| p.material == "lips").unwrap();
    // Mouth corners: the lip vertices farthest along +X (character's left) and −X.
    let by_x = |sign: f32| {
        (0..lips.positions.len())
            .max_by(|&a, &b| {
                (sign * lips.positions[a][0]).total_cmp(&(sign * lips.positions[b][0]))
            })
            .unwrap()
    };
    let (left, right) = (by_x(1.0), by_x(-1.0));
    let smile_l = &lips.deltas[idx("mouthSmileLeft")];
    assert!(smile_l[left][1] > 0.005, "left smile raises the +X corner");
    assert!(
        smile_l[right][1].abs() < 1e-4,
        "left smile leaves the −X corner"
    );
    let smile_r = &lips.deltas[idx("mouthSmileRight")];
    assert!(smile_r[right][1] > 0.005 && smile_r[left][1].abs() < 1e-4);
    // jawOpen moves nothing outside the mouth above the lips in the middle of the face,
    // and nothing at all higher than 3 cm above them (the jaw line rises toward the ears).
    let jaw = idx("jawOpen");
    let mouth_y = lips.positions[left][1];
    for p in prims.iter().filter(|p| p.material != "mouth_interior") {
        for (pos, d) in p.positions.iter().zip(&p.deltas[jaw]) {
            let above =
                pos[1] > mouth_y + 0.03 || (pos[1] > mouth_y + 0.005 && pos[0].abs() < 0.03);
            if above {
                assert!(
                    d.iter().all(|c| c.abs() < 1e-6),
                    "{}: jawOpen moved {pos:?}",
                    p.material
                );
            }
        }
    }
    // Blink closes the +X eye only: skin above the +X eye moves down, the −X side stays.
    let skin = prims.iter().find(|p| p.material == "skin").unwrap();
    let blink = &skin.deltas[idx("eyeBlinkLeft")];
    let down = skin
        .positions
        .iter()
        .zip(blink)
        .filter(|(p, d)| p[0] > 0.0 && d[1] < -0.002)
        .count();
    let wrong = skin
        .positions
        .iter()
        .zip(blink)
        .filter(|(p, d)| p[0] < 0.0 && d[1] != 0.0)
        .count();
    assert!(
        down > 5 && wrong == 0,
        "eyeBlinkLeft: {down} lid vertices down, {wrong} on −X"
    );
}

#[test]
fn left_and_right_mirror_exactly() {
    let bytes = std::fs::read(shipped()).unwrap();
    let (names, prims) = load(&bytes);
    let mirror = |v: [f32; 3]| [-v[0], v[1], v[2]];
    let key = |v: [f32; 3]| v.map(|c| if c == 0.0 { 0u32 } else { c.to_bits() });
    for p in &prims {
        // Vertices grouped by position (the two sides of the lip cut, or the facets of a
        // tooth, share positions); every group must have a mirror-image group.
        let mut at: std::collections::BTreeMap<[u32; 3], Vec<usize>> = Default::default();
        for (i, v) in p.positions.iter().enumerate() {
            at.entry(key(*v)).or_default().push(i);
        }
        for (k, name) in names.iter().enumerate() {
            let twin = match name.strip_suffix("Right") {
                Some(stem) => names
                    .iter()
                    .position(|n| *n == format!("{stem}Left"))
                    .unwrap(),
                None if name.ends_with("Left") => continue,
                None => k,
            };
            for (pos, group) in &at {
                let pos = pos.map(f32::from_bits);
                let other = at
                    .get(&key(mirror(pos)))
                    .unwrap_or_else(|| panic!("{}: no mirror twin of {pos:?}", p.material));
                let mut mine: Vec<[u32; 3]> = group.iter().map(|&i| key(p.deltas[k][i])).collect();
                let mut theirs: Vec<[u32; 3]> = other
                    .iter()
                    .map(|&j| key(mirror(p.deltas[twin][j])))
                    .collect();
                mine.sort();
                theirs.sort();
                assert_eq!(
                    mine, theirs,
                    "{}: {name} at {pos:?} is not the mirror of {}",
                    p.material, names[twin]
                );
            }
        }
    }
}

#[test]
fn targets_are_large_enough_to_see() {
    let bytes = std::fs::read(shipped()).unwrap();
    let (names, prims) = load(&bytes);
    let idx = |n: &str| names.iter().position(|x| x == n).unwrap();
    let prim = |m: &str| prims.iter().find(|p| p.material == m).unwrap();
    let len = |d: [f32; 3]| (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    // Largest upward (or, with `sign` −1, downward) move of a primitive's vertices, m.
    let most_y = |m: &str, t: &str, sign: f32| {
        prim(m).deltas[idx(t)]
            .iter()
            .map(|d| sign * d[1])
            .fold(0.0f32, f32::max)
    };
    // A full smile moves the mouth corner about 2 cm (FACS 12E: 15–25 mm).
    let lips = prim("lips");
    let corner = (0..lips.positions.len())
        .max_by(|&a, &b| lips.positions[a][0].total_cmp(&lips.positions[b][0]))
        .unwrap();
    let smile = len(lips.deltas[idx("mouthSmileLeft")][corner]);
    assert!(
        (0.017..0.025).contains(&smile),
        "mouthSmileLeft moves the corner {smile} m"
    );
    assert!(lips.deltas[idx("mouthSmileLeft")][corner][1] > 0.012);
    // The brows rise about 1 cm (1+2E: 8–12 mm) and lower about 7 mm at the inner end
    // (4E; less does not read as a frown at a contact sheet's size, in either style).
    let inner = most_y("brows", "browInnerUp", 1.0);
    let outer = most_y("brows", "browOuterUpLeft", 1.0);
    let down = most_y("brows", "browDownLeft", -1.0);
    assert!((0.008..0.012).contains(&inner), "browInnerUp {inner} m");
    assert!((0.008..0.012).contains(&outer), "browOuterUpLeft {outer} m");
    assert!((0.006..0.008).contains(&down), "browDownLeft {down} m");
    // The upper lid rises a few millimetres (5E: 2–4 mm, shown sclera above the iris),
    // the upper lip 5–8 mm (10E), the lower lip drops off the teeth.
    let wide = most_y("skin", "eyeWideLeft", 1.0);
    assert!((0.003..0.006).contains(&wide), "eyeWideLeft {wide} m");
    let upper = most_y("lips", "mouthUpperUpLeft", 1.0);
    assert!(
        (0.005..0.008).contains(&upper),
        "mouthUpperUpLeft {upper} m"
    );
    let lower = most_y("lips", "mouthLowerDownLeft", -1.0);
    assert!(lower > 0.005, "mouthLowerDownLeft {lower} m");
    // The cheek raiser, a smile and the lid tightener push the lower lid up (the lower
    // lid: the skin that a blink raises); the sneer lifts the nose wing.
    let skin = prim("skin");
    let blink = &skin.deltas[idx("eyeBlinkLeft")];
    for t in ["cheekSquintLeft", "mouthSmileLeft", "eyeSquintLeft"] {
        let lid = skin.deltas[idx(t)]
            .iter()
            .zip(blink)
            .filter(|(_, b)| b[1] > 0.0)
            .map(|(d, _)| d[1])
            .fold(0.0f32, f32::max);
        assert!(lid > 0.0015, "{t} lifts the lower lid {lid} m");
    }
    assert!(most_y("skin", "noseSneerLeft", 1.0) > 0.005);
}
