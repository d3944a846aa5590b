//! Loading faces: meshes, targets and their names and deltas, nodes, skins, the
//! three containers, and the errors of bad files.

use mien_rig::synthetic::{SyntheticFace, SyntheticMesh, SyntheticTarget};
use mien_rig::{Face, LoadError, SourceFormat};

fn two_meshes() -> SyntheticFace {
    SyntheticFace::new(vec![
        SyntheticMesh::new(
            "head",
            &["jawOpen", "mouthSmile_L", "eyeBlinkLeft", "browInnerUp"],
        ),
        SyntheticMesh::new("teeth", &["jawOpen"]),
    ])
}

#[test]
fn meshes_targets_names_and_deltas_load() {
    let mut spec = two_meshes();
    spec.meshes[1].targets[0].delta = [3.0, 4.0, 0.0];
    spec.skinned = true;
    let face = Face::from_slice(&spec.to_glb()).unwrap();
    assert_eq!(face.format(), SourceFormat::Glb);
    let [head, teeth] = face.meshes() else {
        panic!("two meshes")
    };
    assert_eq!(head.name.as_deref(), Some("head"));
    assert_eq!(
        head.target_names,
        ["jawOpen", "mouthSmile_L", "eyeBlinkLeft", "browInnerUp"]
    );
    assert_eq!(head.primitives[0].vertex_count, 3);
    let deltas: Vec<Option<f32>> = head.primitives[0]
        .targets
        .iter()
        .map(|t| t.max_displacement)
        .collect();
    assert_eq!(
        deltas,
        [
            Some(1.0 / 64.0),
            Some(2.0 / 64.0),
            Some(3.0 / 64.0),
            Some(4.0 / 64.0)
        ]
    );
    assert_eq!(teeth.primitives[0].targets[0].max_displacement, Some(5.0));
    assert_eq!(face.nodes().len(), 2);
    assert_eq!(face.nodes()[0].skin, Some(0));
    assert_eq!(face.nodes()[1].translation, [0.0, 0.0, 0.1]);
    assert_eq!(face.skin_count(), 1);
    assert!(face.warnings().is_empty());
}

#[test]
fn gltf_json_with_a_data_uri_or_a_buffer_file_loads() {
    let spec = two_meshes();
    let face = Face::from_slice(&spec.to_gltf()).unwrap();
    assert_eq!(face.format(), SourceFormat::Json);
    assert_eq!(face.meshes()[0].target_count, 4);

    let (json, bin) = spec.to_gltf_with_buffer_file("face data.bin");
    let err = Face::from_slice(&json).unwrap_err();
    assert!(matches!(err, LoadError::Buffer { index: 0, .. }), "{err}");
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("load_buffer_file");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("face.gltf"), &json).unwrap();
    std::fs::write(dir.join("face data.bin"), &bin).unwrap();
    let face = Face::open(&dir.join("face.gltf").with_file_name("face.gltf"))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(face.meshes()[1].target_names, ["jawOpen"]);
    std::fs::write(dir.join("face data.bin"), &bin[..bin.len() - 4]).unwrap();
    let err = Face::open(&dir.join("face.gltf")).unwrap_err();
    assert!(matches!(err, LoadError::Truncated(_)), "{err}");
}

#[test]
fn unnamed_targets_load_with_a_warning() {
    let mut spec = two_meshes();
    spec.meshes[0].named = false;
    let face = Face::from_slice(&spec.to_glb()).unwrap();
    assert!(face.meshes()[0].target_names.is_empty());
    assert!(
        face.warnings()[0].contains("no `extras.targetNames`"),
        "{:?}",
        face.warnings()
    );
}

#[test]
fn a_face_without_morph_targets_is_refused() {
    let spec = SyntheticFace::new(vec![SyntheticMesh::new("statue", &[])]);
    assert_eq!(
        Face::from_slice(&spec.to_glb()).unwrap_err(),
        LoadError::NoMorphTargets
    );
}

#[test]
fn unsupported_required_extensions_are_named() {
    for ext in ["EXT_mesh_gpu_instancing", "EXT_texture_video"] {
        let mut spec = two_meshes();
        spec.required_extensions = vec!["KHR_texture_transform".to_owned(), ext.to_owned()];
        let err = Face::from_slice(&spec.to_glb()).unwrap_err();
        assert_eq!(err, LoadError::RequiredExtension(ext.to_owned()));
        assert!(err.to_string().contains(ext));
    }
    let mut spec = two_meshes();
    // Meshopt compression and quantization are read (see rewrite.rs for real
    // compressed faces), as are material extensions.
    spec.required_extensions = vec![
        "KHR_materials_unlit".to_owned(),
        "EXT_meshopt_compression".to_owned(),
        "KHR_mesh_quantization".to_owned(),
    ];
    assert!(Face::from_slice(&spec.to_glb()).is_ok());
}

#[test]
fn truncated_and_foreign_files_are_told_apart() {
    let glb = two_meshes().to_glb();
    for cut in [3, 8, 20, 100, glb.len() - 1] {
        let err = Face::from_slice(&glb[..cut]).unwrap_err();
        assert!(
            matches!(err, LoadError::Truncated(_) | LoadError::NotGltf),
            "cut {cut}: {err}"
        );
    }
    assert_eq!(
        Face::from_slice(b"\x89PNG\r\n\x1a\n").unwrap_err(),
        LoadError::NotGltf
    );
    assert_eq!(Face::from_slice(b"hello").unwrap_err(), LoadError::NotGltf);
    let json = two_meshes().to_gltf();
    assert!(matches!(
        Face::from_slice(&json[..json.len() / 2]).unwrap_err(),
        LoadError::Truncated(_)
    ));
    let err = Face::from_slice(br#"{"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 7}}]}]}"#).unwrap_err();
    assert!(matches!(err, LoadError::Invalid(_)), "{err}");
    let err =
        Face::from_slice(br#"{"asset": {"version": "2.0"}, "nodes": [{"mesh": 4}]}"#).unwrap_err();
    assert!(matches!(err, LoadError::Invalid(_)), "{err}");
}

#[test]
fn names_that_do_not_match_the_target_count_are_ignored_with_a_warning() {
    let mut spec = two_meshes();
    spec.meshes[0].targets.push(SyntheticTarget {
        name: "extra".to_owned(),
        delta: [0.0, 0.0, 1.0],
    });
    let mut glb_json: serde_json::Value = serde_json::from_slice(&spec.to_gltf()).unwrap();
    glb_json["meshes"][0]["extras"]["targetNames"] = serde_json::json!(["only", "two"]);
    let face = Face::from_slice(glb_json.to_string().as_bytes()).unwrap();
    assert!(face.meshes()[0].target_names.is_empty());
    assert!(
        face.warnings()[0].contains("names 2 targets"),
        "{:?}",
        face.warnings()
    );
}

#[test]
fn a_draco_compressed_face_reads_as_the_plain_one() {
    // tests/fixtures/faces/draco_face.glb: the shipped head with eight targets and
    // its hair a static mesh of its own, every primitive compressed by Google's Draco
    // encoder (through glTF Transform): the face's in order, the hair's reordered.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let draco = Face::open(&root.join("tests/fixtures/faces/draco_face.glb")).unwrap();
    let plain = Face::open(&root.join("assets/faces/head.glb")).unwrap();
    let (face, hair) = (&draco.model().meshes[0], &draco.model().meshes[1]);
    let p = &plain.model().meshes[0];
    assert_eq!((face.len(), hair.len(), p.len()), (9, 1, 10));
    // Draco quantizes positions to 14 bits of the mesh's box (a few microns here)
    // and normals to 10 bits.
    let far = |x: &[f32; 3], y: &[f32; 3]| (0..3).map(|c| (x[c] - y[c]).abs()).fold(0.0, f32::max);
    let most = |pairs: &mut dyn Iterator<Item = f32>| pairs.fold(0.0, f32::max);
    let names = &plain.meshes()[0].target_names;
    for (k, (a, b)) in face.iter().zip(p).enumerate() {
        assert_eq!(a.positions.len(), b.positions.len(), "primitive {k}");
        let positions = most(&mut a.positions.iter().zip(&b.positions).map(|(x, y)| far(x, y)));
        assert!(
            positions < 1e-4,
            "primitive {k}: positions off by {positions}"
        );
        let (an, bn) = (a.normals.as_ref().unwrap(), b.normals.as_ref().unwrap());
        let normals = most(&mut an.iter().zip(bn).map(|(x, y)| far(x, y)));
        assert!(normals < 0.01, "primitive {k}: normals off by {normals}");
        // The same triangles (an encoder may start each at another corner).
        let triangles = |indices: &[u32]| {
            let mut t: Vec<[u32; 3]> = indices
                .chunks_exact(3)
                .map(|t| {
                    let r = (0..3).min_by_key(|&i| t[i]).unwrap();
                    [t[r], t[(r + 1) % 3], t[(r + 2) % 3]]
                })
                .collect();
            t.sort_unstable();
            t
        };
        assert_eq!(
            triangles(&a.indices),
            triangles(&b.indices),
            "primitive {k}"
        );
        // The uncompressed (sparse) targets line up with the decoded vertices.
        for (t, name) in draco.meshes()[0].target_names.iter().enumerate() {
            let u = names.iter().position(|n| n == name).unwrap();
            let deltas = most(
                &mut a.targets[t]
                    .positions
                    .iter()
                    .zip(&b.targets[u].positions)
                    .map(|(x, y)| far(x, y)),
            );
            assert!(
                deltas < 1e-6,
                "primitive {k}, {name}: deltas off by {deltas}"
            );
        }
    }
    // The hair's vertices come in another order: each of its triangles has the
    // corners of one of the plain hair's, within Draco's quantization, in the same
    // turning order (its facing kept).
    let corners = |q: &mien_rig::model::Primitive| -> Vec<[[f32; 3]; 3]> {
        q.indices
            .chunks_exact(3)
            .map(|t| std::array::from_fn(|k| q.positions[t[k] as usize]))
            .collect()
    };
    let (decoded, expected) = (corners(&hair[0]), corners(&p[9]));
    assert_eq!(decoded.len(), expected.len());
    let same = decoded
        .iter()
        .filter(|t| {
            expected
                .iter()
                .any(|e| (0..3).any(|r| (0..3).all(|k| far(&t[k], &e[(k + r) % 3]) < 1e-4)))
        })
        .count();
    assert_eq!(
        same,
        decoded.len(),
        "hair triangles found in the plain hair"
    );
}
