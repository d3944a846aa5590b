//! Faces: a glTF file's meshes, their morph targets and target names, and the
//! nodes that show them, loaded with every byte of the source kept for export.

use std::path::Path;

use mien_core::limits;
use mien_files::FileAccess;

use serde_json::Value;

use crate::LoadError;
use crate::accessor::{self, ViewBytes};
use crate::container;
use crate::model::{self, Model};
use crate::picture::{self, Picture};
use crate::vrm::{self, Vrm};

/// The glTF extensions a face may require and mien still reads: meshopt and
/// Draco compression and quantization it decodes; the others change nothing of
/// how meshes and morph targets are stored (textures mien cannot decode are drawn
/// in their material's colour, with a warning).
const READABLE_EXTENSIONS: &[&str] = &[
    "EXT_meshopt_compression",
    "KHR_meshopt_compression",
    crate::draco_primitive::DRACO_EXTENSION,
    "KHR_lights_punctual",
    "KHR_materials_anisotropy",
    "KHR_materials_clearcoat",
    "KHR_materials_dispersion",
    "KHR_materials_emissive_strength",
    "KHR_materials_ior",
    "KHR_materials_iridescence",
    "KHR_materials_pbrSpecularGlossiness",
    "KHR_materials_sheen",
    "KHR_materials_specular",
    "KHR_materials_transmission",
    "KHR_materials_unlit",
    "KHR_materials_variants",
    "KHR_materials_volume",
    "KHR_mesh_quantization",
    "KHR_texture_basisu",
    "KHR_texture_transform",
    "EXT_texture_webp",
    "EXT_texture_avif",
];

/// The container a face was read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SourceFormat {
    /// Binary glTF (`.glb`).
    Glb,
    /// glTF JSON (`.gltf`), its buffers in data URIs or files beside it.
    Json,
}

/// One morph target of one primitive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MorphTarget {
    /// The largest vertex displacement of the target in the mesh's own units,
    /// sparse, quantized or compressed alike; `Some(0.0)` is a target that
    /// moves nothing, `None` one whose deltas cannot be read.
    pub max_displacement: Option<f32>,
    /// Whether the target also moves normals.
    pub has_normals: bool,
}

/// One primitive of a mesh: its vertex count and morph targets.
#[derive(Debug, Clone, PartialEq)]
pub struct FacePrimitive {
    /// The number of vertices (the count of its `POSITION` accessor).
    pub vertex_count: usize,
    /// The primitive's morph targets, in target order.
    pub targets: Vec<MorphTarget>,
}

/// One mesh of a face.
#[derive(Debug, Clone, PartialEq)]
pub struct FaceMesh {
    /// The mesh's index in the file.
    pub index: usize,
    /// The mesh's name, where it has one.
    pub name: Option<String>,
    /// The number of morph targets every primitive of the mesh has.
    pub target_count: usize,
    /// The targets' names from `extras.targetNames` (one per target), or empty
    /// when the file names none.
    pub target_names: Vec<String>,
    /// The mesh's primitives.
    pub primitives: Vec<FacePrimitive>,
}

impl FaceMesh {
    /// The mesh's name, or `mesh <index>` when it has none.
    pub fn label(&self) -> String {
        self.name
            .clone()
            .unwrap_or_else(|| format!("mesh {}", self.index))
    }

    /// Whether target `index` moves a vertex of some primitive (a target whose
    /// deltas cannot be read counts as moving).
    pub fn target_moves(&self, index: usize) -> bool {
        self.primitives.iter().any(|p| {
            p.targets
                .get(index)
                .is_some_and(|t| t.max_displacement != Some(0.0))
        })
    }
}

/// One node that shows a mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct FaceNode {
    /// The node's index in the file.
    pub index: usize,
    /// The node's name, where it has one.
    pub name: Option<String>,
    /// The index of the node's mesh.
    pub mesh: usize,
    /// The index of the node's skin, where it is skinned.
    pub skin: Option<usize>,
    /// The node's local translation.
    pub translation: [f32; 3],
    /// The node's local rotation, a quaternion `[x, y, z, w]`.
    pub rotation: [f32; 4],
    /// The node's local scale.
    pub scale: [f32; 3],
}

impl FaceNode {
    /// The node's name, or `node <index>` when it has none.
    pub fn label(&self) -> String {
        self.name
            .clone()
            .unwrap_or_else(|| format!("node {}", self.index))
    }
}

/// A face loaded from glTF: what mien drives, and the whole source kept intact.
#[derive(Debug, Clone)]
pub struct Face {
    pub(crate) format: SourceFormat,
    pub(crate) document: serde_json::Map<String, Value>,
    pub(crate) buffers: Vec<Vec<u8>>,
    /// Images the source keeps in files beside it: index, MIME type and bytes,
    /// embedded into the BIN chunk on export so the bake stands alone.
    pub(crate) external_images: Vec<(usize, &'static str, Vec<u8>)>,
    meshes: Vec<FaceMesh>,
    nodes: Vec<FaceNode>,
    model: Model,
    vrm: Option<Vrm>,
    skin_count: usize,
    animation_count: usize,
    warnings: Vec<String>,
}

impl Face {
    /// Loads a face from the bytes of a `.glb` or a self-contained `.gltf`; a
    /// buffer in a separate file is an error (use [`Face::open`] for those).
    pub fn from_slice(bytes: &[u8]) -> Result<Face, LoadError> {
        Face::from_slice_with(bytes, |_| {
            Err("it is a separate file; load the face from its path to read it".to_owned())
        })
    }

    /// Loads the face in the file at `path`, reading buffers it names relative to it.
    pub fn open(path: &Path) -> Result<Face, LoadError> {
        Face::open_with(path, &FileAccess::unrestricted())
    }

    /// Loads the face at `path` through `access` (regular files of bounded size, inside
    /// its sandbox if any), and the buffers it names relative to it the same way.
    pub fn open_with(path: &Path, access: &FileAccess) -> Result<Face, LoadError> {
        let bytes = access
            .read(path, limits::MAX_BINARY_BYTES, "the face")
            .map_err(|e| LoadError::Io(e.to_string()))?;
        Face::from_slice_with(&bytes, |uri| {
            access
                .read_beside(path, uri, limits::MAX_BINARY_BYTES, "the glTF buffer")
                .map_err(|e| e.to_string())
        })
    }

    /// Loads a face from `bytes`, asking `resolve` for the bytes of every buffer
    /// whose URI is not a data URI.
    pub fn from_slice_with(
        bytes: &[u8],
        mut resolve: impl FnMut(&str) -> Result<Vec<u8>, String>,
    ) -> Result<Face, LoadError> {
        let parts = container::read(bytes)?;
        let format = if parts.bin.is_some() || bytes.starts_with(b"glTF") {
            SourceFormat::Glb
        } else {
            SourceFormat::Json
        };
        let value: Value = serde_json::from_slice(parts.json).map_err(|e| {
            if e.is_eof() {
                LoadError::Truncated(format!("the JSON ends early ({e})"))
            } else if format == SourceFormat::Json && e.line() == 1 && e.column() <= 1 {
                LoadError::NotGltf
            } else {
                LoadError::Invalid(format!("the JSON is malformed: {e}"))
            }
        })?;
        let Value::Object(document) = value else {
            return Err(LoadError::Invalid(
                "the JSON document is not an object".to_owned(),
            ));
        };
        check_required_extensions(&document)?;
        // The gltf crate wants every texture's `source`; one that names its image
        // only through an extension (a KTX2-only texture) gets that image in the
        // crate's copy; mien reads textures from the document itself.
        let mut for_crate = document.clone();
        if let Some(Value::Array(textures)) = for_crate.get_mut("textures") {
            for t in textures.iter_mut() {
                let first = crate::material::texture_images(t).first().copied();
                if let (Value::Object(t), Some(image)) = (t, first) {
                    t.entry("source").or_insert(Value::from(image));
                }
            }
        }
        let mut root: gltf::json::Root =
            serde_json::from_value(Value::Object(for_crate)).map_err(|e| {
                LoadError::Invalid(format!("the document does not follow glTF 2.0: {e}"))
            })?;
        // mien has checked the required extensions itself; the gltf crate knows
        // none of them without its extension features.
        root.extensions_required.clear();
        check_position_indices(&root)?;
        let gltf = validated(root)?;
        let buffers = resolve_buffers(&gltf, &document, parts.bin, &mut resolve)?;
        let mut warnings = Vec::new();
        let external_images = resolve_images(&gltf, &mut resolve, &mut warnings);
        let views = model::view_bytes(&gltf, &document, &buffers).map_err(LoadError::Invalid)?;
        let meshes = read_meshes(&gltf, &views, &mut warnings)?;
        let shape = vrm::FileShape {
            node_meshes: gltf.nodes().map(|n| n.mesh().map(|m| m.index())).collect(),
            target_counts: meshes.iter().map(|m| m.target_count).collect(),
        };
        let vrm = vrm::read(&document, &shape, &mut warnings);
        let declared_eyes = vrm.as_ref().map_or(&[][..], |v| v.eyes.as_slice());
        let model =
            model::read(&gltf, &document, &views, declared_eyes).map_err(LoadError::Invalid)?;
        drop(views);
        if meshes.iter().all(|m| m.target_count == 0) {
            return Err(LoadError::NoMorphTargets);
        }
        let nodes = gltf
            .nodes()
            .filter_map(|node| {
                let mesh = node.mesh()?;
                let (translation, rotation, scale) = node.transform().decomposed();
                Some(FaceNode {
                    index: node.index(),
                    name: node.name().map(str::to_owned),
                    mesh: mesh.index(),
                    skin: node.skin().map(|s| s.index()),
                    translation,
                    rotation,
                    scale,
                })
            })
            .collect();
        Ok(Face {
            format,
            document,
            buffers,
            external_images,
            meshes,
            nodes,
            model,
            vrm,
            skin_count: gltf.skins().len(),
            animation_count: gltf.animations().len(),
            warnings,
        })
    }

    /// The container the face was read from.
    pub fn format(&self) -> SourceFormat {
        self.format
    }

    /// Every mesh of the file, with or without morph targets, in file order.
    pub fn meshes(&self) -> &[FaceMesh] {
        &self.meshes
    }

    /// Every node that shows a mesh, in file order.
    pub fn nodes(&self) -> &[FaceNode] {
        &self.nodes
    }

    /// The face's drawable contents: meshes decoded, nodes with their world
    /// transforms, materials.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// What the file declares as a VRM avatar (its expressions and eye bones), if it is one.
    pub fn vrm(&self) -> Option<&Vrm> {
        self.vrm.as_ref()
    }

    /// Decodes image `index` of the file (embedded, in a data URI or in a file
    /// beside the face) to RGBA; the error says why it cannot be had.
    pub fn picture(&self, index: usize) -> Result<Picture, String> {
        let image = self
            .document
            .get("images")
            .and_then(|i| i.get(index))
            .ok_or_else(|| format!("image {index} does not exist"))?;
        let mime = image.get("mimeType").and_then(Value::as_str);
        let uri = image.get("uri").and_then(Value::as_str);
        let bytes: std::borrow::Cow<'_, [u8]> = if let Some(view) =
            image.get("bufferView").and_then(Value::as_u64)
        {
            let view = self
                .document
                .get("bufferViews")
                .and_then(|v| v.get(view as usize))
                .ok_or_else(|| {
                    format!("image {index} names buffer view {view}, which the file lacks")
                })?;
            let field = |name: &str| view.get(name).and_then(Value::as_u64).unwrap_or(0) as usize;
            let (buffer, offset, length) =
                (field("buffer"), field("byteOffset"), field("byteLength"));
            self.buffers
                .get(buffer)
                .and_then(|b| b.get(offset..offset.checked_add(length)?))
                .map(std::borrow::Cow::Borrowed)
                .ok_or_else(|| format!("image {index}: its buffer view runs past its buffer"))?
        } else if let Some(uri) = uri.filter(|u| u.starts_with("data:")) {
            std::borrow::Cow::Owned(
                container::decode_data_uri(uri)
                    .ok_or_else(|| format!("image {index}: its data URI is not valid base64"))?,
            )
        } else if let Some((_, _, bytes)) =
            self.external_images.iter().find(|(i, _, _)| *i == index)
        {
            std::borrow::Cow::Borrowed(bytes.as_slice())
        } else {
            return Err(format!(
                "image {index} (`{}`) could not be read",
                uri.map_or_else(|| "no URI".to_owned(), abbreviate)
            ));
        };
        picture::decode(&bytes, mime).map_err(|e| format!("image {index}: {e}"))
    }

    /// The number of skins in the file (kept intact on export).
    pub fn skin_count(&self) -> usize {
        self.skin_count
    }

    /// The number of animations the file already has (kept on export).
    pub fn animation_count(&self) -> usize {
        self.animation_count
    }

    /// What loading noticed but could work around (target names that do not
    /// match the target count, for instance).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

/// Refuses a file that requires an extension mien cannot read, naming it.
fn check_required_extensions(document: &serde_json::Map<String, Value>) -> Result<(), LoadError> {
    let Some(required) = document.get("extensionsRequired") else {
        return Ok(());
    };
    let Value::Array(required) = required else {
        return Err(LoadError::Invalid(
            "`extensionsRequired` is not a list".to_owned(),
        ));
    };
    for name in required {
        let Value::String(name) = name else {
            return Err(LoadError::Invalid(
                "`extensionsRequired` holds something other than names".to_owned(),
            ));
        };
        if !READABLE_EXTENSIONS.contains(&name.as_str()) {
            return Err(LoadError::RequiredExtension(name.clone()));
        }
    }
    Ok(())
}

/// The document as the gltf crate reads it, once it follows glTF 2.0: every
/// problem its validation finds, joined, is the error, except an accessor's missing
/// `bufferView`: glTF allows one without (its values are zeros, unless sparse values
/// or a Draco stream give them; morph targets that move nothing are written so),
/// where the crate asks for it.
fn validated(root: gltf::json::Root) -> Result<gltf::Document, LoadError> {
    use gltf::json::validation::{Error, Validate};
    let mut problems = Vec::new();
    root.validate(&root, gltf::json::Path::new, &mut |path, error| {
        let path = path().to_string();
        let zeros = matches!(error, Error::Missing)
            && path.starts_with("accessors[")
            && path.ends_with("].bufferView");
        if !zeros {
            problems.push(format!("{path}: {error}"));
        }
    });
    if problems.is_empty() {
        Ok(gltf::Document::from_json_without_validation(root))
    } else {
        Err(LoadError::Invalid(problems.join("; ")))
    }
}

/// Refuses a `POSITION` attribute that names a missing accessor, which the gltf
/// crate's validation would index without checking.
fn check_position_indices(root: &gltf::json::Root) -> Result<(), LoadError> {
    let semantic = gltf::json::validation::Checked::Valid(gltf::json::mesh::Semantic::Positions);
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            if let Some(index) = primitive.attributes.get(&semantic)
                && index.value() >= root.accessors.len()
            {
                return Err(LoadError::Invalid(format!(
                    "meshes[{m}].primitives[{p}].attributes.POSITION: accessor {} does not exist",
                    index.value()
                )));
            }
        }
    }
    Ok(())
}

/// The bytes of every buffer, cut to its `byteLength`.
fn resolve_buffers(
    gltf: &gltf::Document,
    document: &serde_json::Map<String, Value>,
    bin: Option<&[u8]>,
    resolve: &mut impl FnMut(&str) -> Result<Vec<u8>, String>,
) -> Result<Vec<Vec<u8>>, LoadError> {
    let mut buffers = Vec::new();
    for buffer in gltf.buffers() {
        let index = buffer.index();
        let fallback = document
            .get("buffers")
            .and_then(|b| b.get(index))
            .and_then(|b| b.get("extensions"))
            .is_some_and(|e| {
                crate::meshopt_view::MESHOPT_EXTENSIONS.iter().any(|name| {
                    e.get(name).and_then(|x| x.get("fallback")) == Some(&Value::Bool(true))
                })
            });
        let (uri, mut data) = match buffer.source() {
            // The uncompressed stand-in of meshopt streams: never read, its
            // views are decoded from their streams; kept as zeros for export.
            gltf::buffer::Source::Bin if fallback && !(index == 0 && bin.is_some()) => {
                if buffer.length() as u64 > limits::MAX_BINARY_BYTES {
                    return Err(LoadError::Invalid(format!(
                        "buffer {index} (a meshopt fallback) claims {} bytes, more than mien reads",
                        buffer.length()
                    )));
                }
                ("meshopt fallback".to_owned(), vec![0; buffer.length()])
            }
            gltf::buffer::Source::Bin => {
                let data = match (index, bin) {
                    (0, Some(bin)) => bin.to_vec(),
                    (0, None) => {
                        return Err(LoadError::Truncated(
                            "buffer 0 refers to the .glb BIN chunk, which the file lacks"
                                .to_owned(),
                        ));
                    }
                    _ => {
                        return Err(LoadError::Invalid(format!(
                            "buffer {index} has no URI; only buffer 0 may use the BIN chunk"
                        )));
                    }
                };
                ("BIN chunk".to_owned(), data)
            }
            gltf::buffer::Source::Uri(uri) => {
                let data = if uri.starts_with("data:") {
                    container::decode_data_uri(uri).ok_or_else(|| LoadError::Buffer {
                        index,
                        uri: abbreviate(uri),
                        reason: "the data URI is not valid base64".to_owned(),
                    })?
                } else {
                    resolve(uri).map_err(|reason| LoadError::Buffer {
                        index,
                        uri: uri.to_owned(),
                        reason,
                    })?
                };
                (abbreviate(uri), data)
            }
        };
        let length = buffer.length();
        if data.len() < length {
            return Err(LoadError::Truncated(format!(
                "buffer {index} ({uri}) should hold {length} bytes but has {}",
                data.len()
            )));
        }
        data.truncate(length);
        buffers.push(data);
    }
    Ok(buffers)
}

/// The bytes and MIME type of every image kept in a file beside the source; an
/// image that cannot be read stays a reference by URI, with a warning.
fn resolve_images(
    gltf: &gltf::Document,
    resolve: &mut impl FnMut(&str) -> Result<Vec<u8>, String>,
    warnings: &mut Vec<String>,
) -> Vec<(usize, &'static str, Vec<u8>)> {
    let mut out = Vec::new();
    for image in gltf.images() {
        let gltf::image::Source::Uri { uri, mime_type } = image.source() else {
            continue;
        };
        if uri.starts_with("data:") {
            continue;
        }
        match resolve(uri) {
            Ok(bytes) => match picture::sniff(&bytes).or(mime_type.and_then(picture::known_mime)) {
                Some(mime) => out.push((image.index(), mime, bytes)),
                None => warnings.push(format!(
                    "image {} (`{uri}`) is of a kind mien does not know; the bake refers to it by its URI",
                    image.index()
                )),
            },
            Err(reason) => warnings.push(format!(
                "image {} (`{uri}`) is not embedded ({reason}); the bake refers to it by its URI",
                image.index()
            )),
        }
    }
    out
}

/// A URI short enough for a message.
fn abbreviate(uri: &str) -> String {
    if uri.len() > 40 {
        let cut = (0..=40)
            .rev()
            .find(|i| uri.is_char_boundary(*i))
            .unwrap_or(0);
        format!("{}…", &uri[..cut])
    } else {
        uri.to_owned()
    }
}

/// Reads every mesh: target counts, names and displacements.
fn read_meshes(
    gltf: &gltf::Document,
    views: &ViewBytes<'_>,
    warnings: &mut Vec<String>,
) -> Result<Vec<FaceMesh>, LoadError> {
    let mut meshes = Vec::new();
    for mesh in gltf.meshes() {
        let mut primitives = Vec::new();
        for primitive in mesh.primitives() {
            let vertex_count = primitive
                .get(&gltf::Semantic::Positions)
                .map_or(0, |a| a.count());
            let targets = primitive
                .morph_targets()
                .map(|t| MorphTarget {
                    max_displacement: t
                        .positions()
                        .map_or(Some(0.0), |a| max_displacement(&a, views)),
                    has_normals: t.normals().is_some(),
                })
                .collect();
            primitives.push(FacePrimitive {
                vertex_count,
                targets,
            });
        }
        let target_count = primitives.first().map_or(0, |p| p.targets.len());
        if primitives.iter().any(|p| p.targets.len() != target_count) {
            return Err(LoadError::Invalid(format!(
                "the primitives of mesh {} have different numbers of morph targets",
                mesh.index()
            )));
        }
        let label = mesh
            .name()
            .map_or_else(|| format!("mesh {}", mesh.index()), str::to_owned);
        let names = target_names(mesh.extras())
            .or_else(|| mesh.primitives().find_map(|p| target_names(p.extras())))
            .unwrap_or_default();
        let target_names = if names.is_empty() || names.len() == target_count {
            if names.is_empty() && target_count > 0 {
                warnings.push(format!("{label} has {target_count} morph targets but no `extras.targetNames`; its targets cannot be matched by name"));
            }
            names
        } else {
            warnings.push(format!(
                "{label} names {} targets in `extras.targetNames` but has {target_count}; its names are ignored",
                names.len()
            ));
            Vec::new()
        };
        meshes.push(FaceMesh {
            index: mesh.index(),
            name: mesh.name().map(str::to_owned),
            target_count,
            target_names,
            primitives,
        });
    }
    Ok(meshes)
}

/// The strings of `extras.targetNames`, where the extras hold such a list.
fn target_names(extras: &gltf::json::Extras) -> Option<Vec<String>> {
    let raw = extras.as_ref()?;
    let value: Value = serde_json::from_str(raw.get()).ok()?;
    let list = value.get("targetNames")?.as_array()?;
    list.iter().map(|v| v.as_str().map(str::to_owned)).collect()
}

/// The largest displacement of a target's position accessor, however it is
/// stored; `None` where it cannot be read.
fn max_displacement(accessor: &gltf::Accessor<'_>, views: &ViewBytes<'_>) -> Option<f32> {
    let deltas = accessor::read_vectors::<3>(accessor, views, 0.0).ok()?;
    Some(
        deltas
            .iter()
            .map(|d| (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
            .fold(0.0f32, f32::max),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_uris_are_cut_for_messages() {
        let long = format!("data:application/octet-stream;base64,{}", "A".repeat(100));
        assert!(abbreviate(&long).ends_with('…'));
        assert_eq!(abbreviate("face.bin"), "face.bin");
    }
}
