//! `mien rig inspect`: a face's meshes, morph targets and nodes, and which channel
//! or viseme drives which target under the rig maps mien picks for it.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use mien_files::FileAccess;
use mien_rig::vrm::{VrmGroup, VrmOverride};
use mien_rig::{Drive, ExpressionStatus, Face, Input, Part, RigBinding, TargetStatus};
use serde_json::{Value, json};

use crate::error::CliError;
use crate::face_arg::{self, FaceSource};
use crate::output_format::OutputFormat;

/// Arguments of `mien rig`.
#[derive(Debug, clap::Args)]
#[command(about = "Inspect the faces mien drives: glTF meshes, morph targets and rig maps")]
pub struct RigArgs {
    #[command(subcommand)]
    command: RigCommand,
}

/// The subcommands of `mien rig`.
#[derive(Debug, clap::Subcommand)]
enum RigCommand {
    Inspect(InspectArgs),
}

/// Arguments of `mien rig inspect`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Show a face's meshes, morph targets and nodes, and which channels drive which targets",
    long_about = "Show a face's meshes, morph targets and nodes, and which channels drive which targets.\n\n\
The face is a .glb, a .gltf (buffers in data URIs or files beside it) or a VRM avatar (.vrm). Without --map, mien picks its shipped \
maps: assets/rigs/arkit52.ron for ARKit 52 blend shapes (eyeBlinkLeft, eyeBlink_L, any case) and, when the face \
has no ARKit jaw or lip targets that move (or its jawOpen moves nothing while its viseme targets move), \
assets/rigs/oculus15.ron for the 15 Oculus visemes (viseme_aa, aa, I/O/U), which then carry speech; \
assets/rigs/vroid.ron for VRoid Studio's expression shapes (Fcl_BRW_Angry, Fcl_EYE_Joy_L, Fcl_MTH_A, ...) in the \
regions where no ARKit target moves, their jaw and lips only where no visemes carry speech; assets/rigs/rpm.ron \
for Ready Player Me's own shapes (mouthSmile, eyesClosed, mouthOpen), by the same rule; and for a VRM avatar \
(a .vrm, VRM 1.0 or 0.x), assets/rigs/vrm.ron for the preset expressions the file declares (happy, aa, blinkLeft, \
lookUp, ...: the targets they bind may have any names) in the regions no target named for another map moves. The \
\"rig maps\" lines say which were used and why; a VRM avatar's presets are listed with what drives each, or why it \
rests.",
    after_help = "Examples:\n  mien rig inspect my_character.glb\n  mien rig inspect avatar.glb --format json\n  \
mien rig inspect vtuber.vrm\n  mien rig inspect creature.gltf --map creature_rig.ron"
)]
struct InspectArgs {
    /// The face: a .glb, .gltf or .vrm file.
    #[arg(value_name = "FILE")]
    file: PathBuf,

    /// A rig map in RON (repeatable); replaces the shipped maps.
    #[arg(long, value_name = "FILE")]
    map: Vec<PathBuf>,

    /// Output format: table, json, or csv (one row per morph target: mesh, target,
    /// largest displacement and what drives it or why it rests).
    #[arg(long, value_enum, default_value_t)]
    format: OutputFormat,
}

/// Runs `mien rig`.
pub fn run(args: RigArgs, access: &FileAccess) -> Result<(), CliError> {
    match args.command {
        RigCommand::Inspect(args) => inspect(args, access),
    }
}

fn inspect(args: InspectArgs, access: &FileAccess) -> Result<(), CliError> {
    let source = FaceSource::File(args.file.clone());
    let face = face_arg::load_face(&source, access)?;
    let binding = face_arg::bind(&face, &source, &args.map, access)?;
    let warnings = binding.warnings();
    let text = match args.format {
        OutputFormat::Json => {
            let mut text =
                serde_json::to_string_pretty(&report_json(&args.file, &face, &binding, &warnings))
                    .map_err(|e| CliError::internal(format!("cannot write JSON: {e}")))?;
            text.push('\n');
            text
        }
        OutputFormat::Csv => report_csv(&face, &binding),
        OutputFormat::Table => report_table(&args.file, &face, &binding),
    };
    crate::write_stdout(&text)
}

/// A node's label, by index.
fn node_label(face: &Face, index: usize) -> String {
    face.nodes()
        .iter()
        .find(|n| n.index == index)
        .map_or_else(|| format!("node {index}"), |n| n.label())
}

/// `Channel+ ×gain` or `viseme aa ×gain`; `(expression)` after a channel the
/// face shows from the expression layer alone (its visemes carry speech).
fn drive_text(d: &Drive) -> String {
    match d.part {
        Part::Mixed => format!("{} ×{}", d.input, d.gain),
        Part::Expression => format!("{} ×{} (expression)", d.input, d.gain),
    }
}

/// The JSON of one drive: its input, gain, map and part of the frame (`mixed`, or
/// `expression` where the face's visemes carry speech).
fn drive_json(d: &Drive) -> Value {
    let mut v = input_json(d.input);
    v["gain"] = json!(d.gain);
    v["map"] = json!(d.map);
    v["part"] = json!(match d.part {
        Part::Mixed => "mixed",
        Part::Expression => "expression",
    });
    v
}

/// For every input that drives something: the `mesh/target` (or `VRM/preset`) it
/// drives, in channel order.
fn inputs(binding: &RigBinding) -> BTreeMap<Input, Vec<(String, String, f64)>> {
    let mut out: BTreeMap<Input, Vec<(String, String, f64)>> = BTreeMap::new();
    for mesh in binding.meshes() {
        for target in &mesh.targets {
            if let TargetStatus::Driven(drives) = &target.status {
                for d in drives {
                    out.entry(d.input).or_default().push((
                        mesh.label.clone(),
                        target.name.clone(),
                        d.gain,
                    ));
                }
            }
        }
    }
    for bound in binding.expressions() {
        if let ExpressionStatus::Driven(drives) = &bound.status {
            for d in drives {
                out.entry(d.input).or_default().push((
                    "VRM".to_owned(),
                    bound.preset.name().to_owned(),
                    d.gain,
                ));
            }
        }
    }
    out
}

/// The largest displacement of target `index` over `mesh`'s primitives, where readable.
fn max_delta(mesh: &mien_rig::FaceMesh, index: usize) -> Option<f32> {
    mesh.primitives
        .iter()
        .filter_map(|p| p.targets.get(index).and_then(|x| x.max_displacement))
        .reduce(f32::max)
}

/// What drives a target (`OpenCloseJaw- ×1 + …`, `VRM happy ×1`), or why it rests.
fn target_text(status: &TargetStatus) -> String {
    match status {
        TargetStatus::Driven(drives) => drives
            .iter()
            .map(drive_text)
            .collect::<Vec<_>>()
            .join(" + "),
        TargetStatus::WithoutChannel { map } => {
            format!("(at rest: {map} knows it, mien has no channel for it)")
        }
        TargetStatus::NotChosen { map, reason } => {
            format!("(at rest: {map} matches it, but {reason})")
        }
        TargetStatus::Expressions(list) => list
            .iter()
            .map(|(preset, weight)| format!("VRM {} ×{weight}", preset.name()))
            .collect::<Vec<_>>()
            .join(" + "),
        TargetStatus::Unmapped => "(at rest: no map matches it)".to_owned(),
    }
}

/// One row per morph target: its mesh, index and name, its largest displacement (full
/// precision; empty where unreadable) and what drives it or why it rests, as the table.
fn report_csv(face: &Face, binding: &RigBinding) -> String {
    use crate::play::csv_field;
    let mut t = String::from("mesh,mesh_index,target_index,target,max_delta,driven_by\n");
    for mesh in binding.meshes() {
        let source = &face.meshes()[mesh.mesh];
        for target in &mesh.targets {
            let delta = max_delta(source, target.index).map_or(String::new(), |d| d.to_string());
            let _ = writeln!(
                t,
                "{},{},{},{},{delta},{}",
                csv_field(&mesh.label),
                mesh.mesh,
                target.index,
                csv_field(&target.name),
                csv_field(&target_text(&target.status))
            );
        }
    }
    t
}

fn report_table(path: &Path, face: &Face, binding: &RigBinding) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "face {}: {} meshes, {} nodes with meshes, {} skins, {} animations",
        path.display(),
        face.meshes().len(),
        face.nodes().len(),
        face.skin_count(),
        face.animation_count()
    );
    let _ = writeln!(t, "\nrig maps:");
    for m in binding.maps() {
        let used = if m.used { "used" } else { "not used" };
        let _ = writeln!(
            t,
            "  {:<10} {:<9} {:>3} targets matched  {}",
            m.name, used, m.matched, m.reason
        );
    }
    for (side, name) in binding.eye_bones() {
        let side = side.name();
        let _ = writeln!(
            t,
            "  eye bone   {name} turns the {side} eye with its gaze channels (in renders, bakes and the studio)"
        );
    }
    for mesh in binding.meshes() {
        let source = &face.meshes()[mesh.mesh];
        let nodes: Vec<String> = mesh
            .nodes
            .iter()
            .map(|&n| {
                let node = face.nodes().iter().find(|x| x.index == n);
                let skin = node
                    .and_then(|x| x.skin)
                    .map_or(String::new(), |s| format!(", skin {s}"));
                let at = node.map_or(String::new(), |x| {
                    let [a, b, c] = x.translation;
                    format!(" at ({a}, {b}, {c})")
                });
                format!("{}{at}{skin}", node_label(face, n))
            })
            .collect();
        let vertices: usize = source.primitives.iter().map(|p| p.vertex_count).sum();
        let _ = writeln!(
            t,
            "\nmesh {} (index {}): {} morph targets, {} primitives, {} vertices; {}",
            mesh.label,
            mesh.mesh,
            source.target_count,
            source.primitives.len(),
            vertices,
            if nodes.is_empty() {
                "shown by no node".to_owned()
            } else {
                format!("nodes: {}", nodes.join("; "))
            }
        );
        let width = mesh
            .targets
            .iter()
            .map(|x| x.name.len())
            .max()
            .unwrap_or(0)
            .max(6);
        let _ = writeln!(
            t,
            "  {:>3}  {:<width$}  {:>9}  driven by",
            "#", "target", "max delta"
        );
        for target in &mesh.targets {
            let delta =
                max_delta(source, target.index).map_or("-".to_owned(), |d| format!("{d:.4}"));
            let what = target_text(&target.status);
            let name = if target.name.is_empty() {
                "(unnamed)"
            } else {
                target.name.as_str()
            };
            let _ = writeln!(
                t,
                "  {:>3}  {name:<width$}  {delta:>9}  {what}",
                target.index
            );
        }
    }
    if let Some(vrm) = face.vrm() {
        let _ = writeln!(
            t,
            "\nVRM {} preset expressions (preset: inputs -> mesh/target ×bind weight):",
            vrm.version
        );
        for bound in binding.expressions() {
            let binds: Vec<String> = bound
                .binds
                .iter()
                .map(|b| {
                    let mesh = &face.meshes()[b.mesh];
                    let name = mesh.target_names.get(b.target).cloned().unwrap_or_default();
                    format!("{}/{name} ×{}", mesh.label(), b.weight)
                })
                .collect();
            let how = match &bound.status {
                ExpressionStatus::Driven(drives) => drives
                    .iter()
                    .map(drive_text)
                    .collect::<Vec<_>>()
                    .join(" + "),
                ExpressionStatus::Rests(reason) => format!("(at rest: {reason})"),
            };
            let binds = if binds.is_empty() {
                "no morph target".to_owned()
            } else {
                binds.join(", ")
            };
            let mut traits = Vec::new();
            if let Some(declared) = vrm.expression(bound.preset) {
                if declared.binary {
                    traits.push("binary".to_owned());
                }
                for group in VrmGroup::ALL {
                    let key = group.override_key();
                    match declared.override_of(group) {
                        VrmOverride::None => {}
                        VrmOverride::Block => traits.push(format!("{key}: block")),
                        VrmOverride::Blend => traits.push(format!("{key}: blend")),
                    }
                }
            }
            let traits = if traits.is_empty() {
                String::new()
            } else {
                format!(" [{}]", traits.join(", "))
            };
            let _ = writeln!(t, "  {:<11} {how} -> {binds}{traits}", bound.preset.name());
        }
    }
    let _ = writeln!(t, "\ninputs (channel side or viseme -> mesh/target ×gain):");
    for (input, targets) in inputs(binding) {
        let list: Vec<String> = targets
            .iter()
            .map(|(m, n, g)| format!("{m}/{n} ×{g}"))
            .collect();
        let _ = writeln!(t, "  {:<32} {}", input.to_string(), list.join(", "));
    }
    let unmapped = binding.unmapped_channels();
    if !unmapped.is_empty() {
        let names: Vec<&str> = unmapped.iter().map(|c| c.name()).collect();
        let _ = writeln!(
            t,
            "\nchannels that drive nothing here: {}",
            names.join(", ")
        );
    }
    let visemes = binding.unmapped_visemes();
    if binding.reads_visemes() && !visemes.is_empty() {
        let names: Vec<&str> = visemes.iter().map(|v| v.name()).collect();
        let _ = writeln!(t, "visemes that drive nothing here: {}", names.join(", "));
    }
    t
}

/// An input as JSON: `{"channel", "side"}`, `{"viseme"}` or `{"derived": "lip_seal"}`.
fn input_json(input: Input) -> Value {
    match input {
        Input::Channel(c, side) => json!({"channel": c.name(), "side": match side {
            mien_rig::Side::Positive => "positive",
            mien_rig::Side::Negative => "negative",
        }}),
        Input::Viseme(v) => json!({"viseme": v.name()}),
        Input::LipSeal => json!({"derived": "lip_seal"}),
    }
}

fn report_json(path: &Path, face: &Face, binding: &RigBinding, warnings: &[String]) -> Value {
    let maps: Vec<Value> = binding
        .maps()
        .iter()
        .map(|m| json!({"name": m.name, "used": m.used, "reason": m.reason, "matched": m.matched}))
        .collect();
    let meshes: Vec<Value> = binding
        .meshes()
        .iter()
        .map(|mesh| {
            let source = &face.meshes()[mesh.mesh];
            let nodes: Vec<Value> = face
                .nodes()
                .iter()
                .filter(|n| n.mesh == mesh.mesh)
                .map(|n| {
                    json!({"index": n.index, "name": n.name, "skin": n.skin, "translation": n.translation,
                           "rotation": n.rotation, "scale": n.scale})
                })
                .collect();
            let primitives: Vec<Value> = source
                .primitives
                .iter()
                .map(|p| {
                    json!({"vertices": p.vertex_count,
                           "max_displacement": p.targets.iter().map(|x| x.max_displacement).collect::<Vec<_>>()})
                })
                .collect();
            let targets: Vec<Value> = mesh
                .targets
                .iter()
                .map(|t| {
                    let (status, extra) = match &t.status {
                        TargetStatus::Driven(drives) => (
                            "driven",
                            json!(drives.iter().map(drive_json).collect::<Vec<_>>()),
                        ),
                        TargetStatus::WithoutChannel { map } => ("without_channel", json!(map)),
                        TargetStatus::NotChosen { map, .. } => ("not_chosen", json!(map)),
                        TargetStatus::Expressions(list) => (
                            "expressions",
                            json!(list.iter().map(|(preset, weight)| json!({
                                "preset": preset.name(),
                                "weight": weight,
                            })).collect::<Vec<_>>()),
                        ),
                        TargetStatus::Unmapped => ("unmapped", Value::Null),
                    };
                    let mut v = json!({"index": t.index, "name": t.name, "status": status});
                    match status {
                        "driven" => v["drives"] = extra,
                        "expressions" => v["expressions"] = extra,
                        "unmapped" => {}
                        _ => v["map"] = extra,
                    }
                    if let TargetStatus::NotChosen { reason, .. } = &t.status {
                        v["reason"] = json!(reason);
                    }
                    v
                })
                .collect();
            json!({"index": mesh.mesh, "name": source.name, "target_count": source.target_count,
                   "weights_offset": mesh.offset, "nodes": nodes, "primitives": primitives, "targets": targets})
        })
        .collect();
    json!({
        "file": path.display().to_string(),
        "format": match face.format() { mien_rig::SourceFormat::Glb => "glb", mien_rig::SourceFormat::Json => "gltf" },
        "skins": face.skin_count(),
        "animations": face.animation_count(),
        "maps": maps,
        "eye_bones": binding.eye_bones().iter().map(|(side, name)| json!({
            "side": side.name(),
            "bone": name,
        })).collect::<Vec<_>>(),
        "meshes": meshes,
        "vrm": face.vrm().map(|vrm| json!({
            "version": vrm.version,
            "expressions": binding.expressions().iter().map(|bound| {
                let mut v = json!({
                    "preset": bound.preset.name(),
                    "binds": bound.binds.iter().map(|b| json!({
                        "mesh": b.mesh,
                        "target": b.target,
                        "weight": b.weight,
                    })).collect::<Vec<_>>(),
                });
                match &bound.status {
                    ExpressionStatus::Driven(drives) => {
                        v["status"] = json!("driven");
                        v["drives"] = json!(drives.iter().map(drive_json).collect::<Vec<_>>());
                    }
                    ExpressionStatus::Rests(reason) => {
                        v["status"] = json!("at_rest");
                        v["reason"] = json!(reason);
                    }
                }
                v
            }).collect::<Vec<_>>(),
        })),
        "weight_count": binding.weight_count(),
        "unmapped_channels": binding.unmapped_channels().iter().map(|c| c.name()).collect::<Vec<_>>(),
        "unmapped_visemes": binding.unmapped_visemes().iter().map(|v| v.name()).collect::<Vec<_>>(),
        "warnings": warnings,
        "notes": binding.notes(),
    })
}
