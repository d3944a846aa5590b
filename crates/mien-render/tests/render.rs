//! The renderer on the shipped head at 256×256: golden images (neutral, jaw
//! open, left smile, drawing) compared with a tolerance, and the properties
//! behind them — the jaw moves only the lower face, a left smile lifts the
//! image-right mouth corner only, drawings have outlines, renders are
//! deterministic, and the CPU morph path agrees with the GPU's.
//!
//! All tests share one device, on the GL backend (Mesa's llvmpipe where there is
//! no GPU) unless `MIEN_RENDER_BACKEND` names another.
//!
//! After an intended change of the look, regenerate the goldens with
//!
//! ```text
//! MIEN_UPDATE_GOLDEN=1 cargo test -p mien-render --test render
//! ```
//!
//! and look at every image in `crates/mien-render/tests/golden/` before committing
//! them. On a mismatch the actual image and a diff (differing pixels in red) are
//! written to `target/tmp/mien-render-golden/`.

use std::path::{Path, PathBuf};
use std::sync::LazyLock;

use mien_core::{Channel, Frame};
use mien_render::{
    Backend, FaceScene, Image, MorphChoice, MorphPath, RenderError, RenderOptions, Renderer, Style,
    View,
};
use mien_rig::synthetic::{SyntheticFace, SyntheticMesh};
use mien_rig::{Face, RigBinding};

/// The image side in the tests: small, so the whole binary stays fast on llvmpipe.
const SIZE: u32 = 256;
/// A pixel differs from its golden when a channel differs by more than this.
const CHANNEL_TOLERANCE: u8 = 12;
/// A render matches its golden when at most this fraction of its pixels differ.
const MAX_DIFFERING: f64 = 0.005;

/// The one renderer of this test binary.
static RENDERER: LazyLock<Renderer> = LazyLock::new(|| {
    let backend = Backend::from_env_or(Backend::Gl).expect("MIEN_RENDER_BACKEND names a backend");
    Renderer::new(&RenderOptions {
        backend,
        samples: 4,
    })
    .expect("a graphics adapter (Mesa's llvmpipe through GL/EGL on a machine without a GPU)")
});

/// The shipped head, loaded once.
struct Head {
    face: Face,
    binding: RigBinding,
    scene: FaceScene,
}

static HEAD: LazyLock<Head> = LazyLock::new(|| {
    let bytes = std::fs::read(head_path()).expect("the shipped head assets/faces/head.glb");
    let face = Face::from_slice(&bytes).expect("the head loads");
    let binding = RigBinding::automatic(&face).expect("the head binds");
    let scene = RENDERER.load(&face, &binding).expect("the head renders");
    Head {
        face,
        binding,
        scene,
    }
});

fn head_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/faces/head.glb")
}

fn jaw_open() -> Frame {
    let mut frame = Frame::NEUTRAL;
    frame[Channel::OpenCloseJaw] = -80.0;
    frame
}

fn left_smile() -> Frame {
    let mut frame = Frame::NEUTRAL;
    frame[Channel::LowerRaiseMouthCornerLeft] = 80.0;
    frame
}

fn render(frame: &Frame, style: Style) -> Image {
    RENDERER
        .render_frame(&HEAD.scene, frame, &View::square(style, SIZE))
        .expect("the frame renders")
}

fn channel_diff(a: [u8; 4], b: [u8; 4]) -> u8 {
    (0..4).map(|k| a[k].abs_diff(b[k])).max().unwrap_or(0)
}

/// The pixels where `a` and `b` differ beyond the tolerance, as (x, y).
fn differing(a: &Image, b: &Image) -> Vec<(u32, u32)> {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    let mut out = Vec::new();
    for y in 0..a.height() {
        for x in 0..a.width() {
            if channel_diff(a.pixel(x, y).unwrap(), b.pixel(x, y).unwrap()) > CHANNEL_TOLERANCE {
                out.push((x, y));
            }
        }
    }
    out
}

/// Compares `image` with the golden `name`, or writes it under `MIEN_UPDATE_GOLDEN=1`.
fn check_golden(name: &str, image: &Image) {
    let golden_path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(format!("{name}.png"));
    if std::env::var_os("MIEN_UPDATE_GOLDEN").is_some_and(|v| v == "1") {
        image.save_png(&golden_path).expect("the golden is written");
        return;
    }
    let golden = std::fs::read(&golden_path)
        .map_err(|e| e.to_string())
        .and_then(|bytes| Image::from_png(&bytes).map_err(|e| e.to_string()))
        .unwrap_or_else(|e| {
            panic!(
                "cannot read {} ({e}); regenerate with MIEN_UPDATE_GOLDEN=1",
                golden_path.display()
            )
        });
    let different = differing(image, &golden);
    let fraction = different.len() as f64 / f64::from(image.width() * image.height());
    if fraction > MAX_DIFFERING {
        let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("mien-render-golden");
        std::fs::create_dir_all(&out).expect("the output folder is made");
        image
            .save_png(&out.join(format!("{name}.actual.png")))
            .expect("the actual image is written");
        let mut diff = golden.clone();
        for y in 0..diff.height() {
            for x in 0..diff.width() {
                let p = diff.pixel(x, y).unwrap();
                diff.set_pixel(x, y, [p[0] / 3, p[1] / 3, p[2] / 3, 255]);
            }
        }
        for &(x, y) in &different {
            diff.set_pixel(x, y, [255, 0, 0, 255]);
        }
        diff.save_png(&out.join(format!("{name}.diff.png")))
            .expect("the diff image is written");
        panic!(
            "{name}: {:.2}% of pixels differ from {} by more than {CHANNEL_TOLERANCE} (at most {:.2}% may); \
             see {}",
            fraction * 100.0,
            golden_path.display(),
            MAX_DIFFERING * 100.0,
            out.display()
        );
    }
}

#[test]
fn neutral_matches_its_golden() {
    check_golden("neutral", &render(&Frame::NEUTRAL, Style::Realistic));
}

#[test]
fn jaw_open_matches_its_golden() {
    check_golden("jaw_open", &render(&jaw_open(), Style::Realistic));
}

#[test]
fn left_smile_matches_its_golden() {
    check_golden("left_smile", &render(&left_smile(), Style::Realistic));
}

#[test]
fn drawing_matches_its_golden() {
    check_golden("drawing_neutral", &render(&Frame::NEUTRAL, Style::Drawing));
}

#[test]
fn drawing_left_smile_matches_its_golden() {
    check_golden("drawing_left_smile", &render(&left_smile(), Style::Drawing));
}

#[test]
fn jaw_open_changes_only_the_lower_half_of_the_face() {
    let view = View::square(Style::Realistic, SIZE);
    let face = HEAD
        .scene
        .pixel_rect(&HEAD.scene.expression_bounds(), &view);
    let middle = (face.top + face.bottom) / 2.0;
    let changed = differing(
        &render(&Frame::NEUTRAL, Style::Realistic),
        &render(&jaw_open(), Style::Realistic),
    );
    assert!(
        changed.len() > 300,
        "the open jaw changes {} pixels",
        changed.len()
    );
    let above: Vec<_> = changed
        .iter()
        .filter(|(_, y)| (*y as f32) < middle)
        .collect();
    assert!(
        above.is_empty(),
        "{} changed pixels lie above the middle of the face (row {middle:.1}), e.g. {:?}",
        above.len(),
        &above[..above.len().min(5)]
    );
}

/// Whether a pixel of the realistic style shows the lips: red well above green,
/// brighter than hair and the mouth interior, and pink (blue about as strong as
/// green) rather than the orange of skin in shade.
fn is_lip(p: [u8; 4]) -> bool {
    let [r, g, b, _] = p.map(f32::from);
    r > 120.0 && g < 0.63 * r && b < 0.75 * r && b > 0.85 * g
}

/// The pixels of the lips in `image` within `columns` and `rows`.
fn lip_pixels(image: &Image, columns: (u32, u32), rows: (u32, u32)) -> Vec<(u32, u32)> {
    let mut out = Vec::new();
    for y in rows.0..rows.1 {
        for x in columns.0..columns.1 {
            if image.pixel(x, y).is_some_and(is_lip) {
                out.push((x, y));
            }
        }
    }
    out
}

fn centroid_row(pixels: &[(u32, u32)]) -> f64 {
    pixels.iter().map(|(_, y)| f64::from(*y)).sum::<f64>() / pixels.len().max(1) as f64
}

/// Whether a pixel shows the teeth: bright and nearly grey (skin and lips are
/// warm, the mouth's inside dark).
fn is_tooth(p: [u8; 4]) -> bool {
    let [r, g, b, _] = p.map(f32::from);
    r.min(g).min(b) > 150.0 && r.max(g).max(b) - r.min(g).min(b) < 45.0
}

/// The tooth pixels of `image` in the lower half.
fn tooth_pixels(image: &Image) -> usize {
    (SIZE / 2..SIZE)
        .flat_map(|y| (0..SIZE).map(move |x| (x, y)))
        .filter(|&(x, y)| image.pixel(x, y).is_some_and(is_tooth))
        .count()
}

#[test]
fn lips_meet_at_a_p_b_m_said_over_an_open_jaw() {
    // A smiling p, b or m as the coarticulation's closure makes it: the jaw open
    // 20 %, the lips pressed, the bottom lip raised until LipAperture is 0.
    let mut open = Frame::NEUTRAL;
    open[Channel::OpenCloseJaw] = -20.0;
    open[Channel::LowerRaiseMouthCornerLeft] = 47.0;
    open[Channel::LowerRaiseMouthCornerRight] = 47.0;
    let mut closed = open;
    closed[Channel::PressLips] = 30.0;
    closed[Channel::LowerRaiseBottomLip] = mien_core::bottom_lip_to_close(&closed);
    assert_eq!(mien_core::lip_aperture(&closed), 0.0);
    let teeth_open = tooth_pixels(&render(&open, Style::Realistic));
    assert!(
        teeth_open > 20,
        "the open jaw shows the teeth ({teeth_open} pixels)"
    );
    let teeth_closed = tooth_pixels(&render(&closed, Style::Realistic));
    assert_eq!(teeth_closed, 0, "the lips meet over the teeth");
    // The same before a rounded vowel: the lips pushed forward (ARKit's mouthFunnel,
    // which parts them) and the corners drawn in.
    let mut rounded = closed;
    rounded[Channel::PushPullTopLip] = 47.0;
    rounded[Channel::PushPullBottomLip] = 43.0;
    rounded[Channel::StretchMouthCornerLeft] = -43.0;
    rounded[Channel::StretchMouthCornerRight] = -43.0;
    assert_eq!(mien_core::lip_aperture(&rounded), 0.0);
    let teeth_rounded = tooth_pixels(&render(&rounded, Style::Realistic));
    assert_eq!(teeth_rounded, 0, "rounded lips meet too");
}

#[test]
fn left_smile_lifts_the_image_right_mouth_corner_only() {
    let neutral = render(&Frame::NEUTRAL, Style::Realistic);
    let smile = render(&left_smile(), Style::Realistic);
    // The lips of the neutral face, found in the lower half of the image.
    let lips = lip_pixels(&neutral, (0, SIZE), (SIZE / 2, SIZE));
    assert!(lips.len() > 100, "the lips show ({} pixels)", lips.len());
    let left = lips.iter().map(|p| p.0).min().unwrap();
    let right = lips.iter().map(|p| p.0).max().unwrap();
    let top = lips.iter().map(|p| p.1).min().unwrap();
    let bottom = lips.iter().map(|p| p.1).max().unwrap();
    let width = right - left;
    let height = bottom - top;
    let rows = (top - height, bottom + height);
    // Windows around each corner: the outer quarter of the mouth and a little beyond.
    let right_window = (right - width / 4, right + width / 8 + 2);
    let left_window = (left - width / 8 - 2, left + width / 4);
    let before = centroid_row(&lip_pixels(&neutral, right_window, rows));
    let after = centroid_row(&lip_pixels(&smile, right_window, rows));
    assert!(
        after < before - 1.0,
        "the image-right corner (the character's left) rises: lip rows {before:.2} → {after:.2}"
    );
    let before = centroid_row(&lip_pixels(&neutral, left_window, rows));
    let after = centroid_row(&lip_pixels(&smile, left_window, rows));
    assert!(
        (after - before).abs() < 0.35,
        "the image-left corner stays: lip rows {before:.2} → {after:.2}"
    );
    let changed = differing(&neutral, &smile)
        .into_iter()
        .filter(|(x, y)| (left_window.0..left_window.1).contains(x) && (rows.0..rows.1).contains(y))
        .count();
    let area = (left_window.1 - left_window.0) * (rows.1 - rows.0);
    assert!(
        changed * 50 <= area as usize,
        "{changed} of {area} pixels change around the image-left corner"
    );
}

fn luma(p: [u8; 4]) -> f32 {
    0.2126 * f32::from(p[0]) + 0.7152 * f32::from(p[1]) + 0.0722 * f32::from(p[2])
}

/// The fraction of rows whose outermost figure pixels (from the left and from
/// the right) are, within three pixels, dark ink. Rows count from `from` (a
/// fraction of the figure's height) down to the figure's last tenth; the top
/// and bottom tenths, where the silhouette runs along the rows, do not count.
fn inked_silhouette(image: &Image, from: f64) -> f64 {
    let background = image.pixel(0, 0).unwrap();
    let is_figure = |x: u32, y: u32| {
        let p = image.pixel(x, y).unwrap();
        (0..3)
            .map(|k| u32::from(p[k].abs_diff(background[k])))
            .sum::<u32>()
            > 40
    };
    let figure_rows: Vec<u32> = (0..image.height())
        .filter(|&y| (0..image.width()).any(|x| is_figure(x, y)))
        .collect();
    let (Some(&top), Some(&bottom)) = (figure_rows.first(), figure_rows.last()) else {
        return 0.0;
    };
    let height = f64::from(bottom - top);
    let first_row = top + (height * from.max(0.1)) as u32;
    let last_row = bottom - (height * 0.1) as u32;
    let (mut sides, mut inked) = (0, 0);
    for y in first_row..last_row {
        let first = (0..image.width()).find(|&x| is_figure(x, y));
        let last = (0..image.width()).rev().find(|&x| is_figure(x, y));
        for (edge, inward) in [(first, 1i64), (last, -1)] {
            let Some(edge) = edge else { continue };
            sides += 1;
            let dark = (0..3).any(|k| {
                let x = i64::from(edge) + inward * k;
                (0..i64::from(image.width())).contains(&x)
                    && luma(image.pixel(x as u32, y).unwrap()) < 90.0
            });
            inked += usize::from(dark);
        }
    }
    inked as f64 / sides.max(1) as f64
}

#[test]
fn the_drawing_has_outlines_along_the_silhouette() {
    let drawing = render(&Frame::NEUTRAL, Style::Drawing);
    let realistic = render(&Frame::NEUTRAL, Style::Realistic);
    let inked = inked_silhouette(&drawing, 0.1);
    assert!(
        inked > 0.97,
        "{:.1}% of the silhouette is inked",
        inked * 100.0
    );
    // Below the hair the realistic style's silhouette is skin against grey.
    let plain = inked_silhouette(&realistic, 0.5);
    assert!(
        plain < 0.2,
        "the realistic style has no outline ({:.1}%)",
        plain * 100.0
    );
}

/// How many pixels of the face's middle (the eyes to the mouth, away from the
/// silhouette) are darker than `luma_below`.
fn dark_inside(image: &Image, luma_below: f32) -> usize {
    (SIZE / 4..SIZE * 3 / 4)
        .flat_map(|y| (SIZE / 3..SIZE * 2 / 3).map(move |x| (x, y)))
        .filter(|&(x, y)| luma(image.pixel(x, y).unwrap()) < luma_below)
        .count()
}

#[test]
fn two_sided_surfaces_are_outlined_in_the_drawing_as_one_sided_ones_are() {
    // Hair cards, lashes and cloth are two-sided: a card has no back for the outline
    // pass to push out round its edge, so the edge pass inks their silhouettes.
    let (_, two_sided) = rewritten(&mien_rig::rewrite::Rewrite {
        double_sided: true,
        ..Default::default()
    });
    let view = View::square(Style::Drawing, SIZE);
    let drawing = RENDERER
        .render_frame(&two_sided, &Frame::NEUTRAL, &view)
        .unwrap();
    let inked = inked_silhouette(&drawing, 0.1);
    assert!(
        inked > 0.97,
        "{:.1}% of the two-sided silhouette is inked",
        inked * 100.0
    );
    // Nothing else is inked: the figure's inside matches the one-sided head's.
    let one_sided = render(&Frame::NEUTRAL, Style::Drawing);
    let (two, one) = (dark_inside(&drawing, 90.0), dark_inside(&one_sided, 90.0));
    assert!(
        two.abs_diff(one) <= one / 10 + 5,
        "dark pixels inside the face: {two} two-sided, {one} one-sided"
    );
}

#[test]
fn an_open_shell_is_outlined_in_the_drawing() {
    // One triangle, as the edge of a face mask or a sleeve: it has no back faces for
    // the outline pass to push out, so the edge pass draws its outline.
    let glb = SyntheticFace::new(vec![SyntheticMesh::new("mask", &["jawOpen"])]).to_glb();
    let face = Face::from_slice(&glb).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    let scene = RENDERER.load(&face, &binding).unwrap();
    // From farther than the portrait's distance, so that two of its edges are in view.
    let view = View {
        camera: mien_render::Orbit {
            distance: 3.0,
            ..mien_render::Orbit::FRONT
        },
        ..View::square(Style::Drawing, 64)
    };
    let drawing = RENDERER.render(&scene, &[0.0], &view).unwrap();
    let background = drawing.pixel(0, 0).unwrap();
    let (mut figure, mut ink) = (0, 0);
    for y in 0..64 {
        for x in 0..64 {
            let p = drawing.pixel(x, y).unwrap();
            figure += usize::from(p != background);
            ink += usize::from(luma(p) < 90.0);
        }
    }
    assert!(figure > 500, "the triangle is drawn ({figure} pixels)");
    // Its edges in view are inked (73 pixels when this was written; none from the
    // outline pass alone).
    assert!(ink > 40, "{ink} of {figure} pixels are ink");
}

#[test]
fn unlit_materials_show_their_colour_unshaded_in_both_styles() {
    // KHR_materials_unlit (toon and VRM avatars' materials): the base colour as it is,
    // as a glTF viewer shows it, not lit by mien's lights.
    let (_, unlit) = rewritten(&mien_rig::rewrite::Rewrite {
        unlit: true,
        ..Default::default()
    });
    // The spread of the cheeks' and nose's brightness, which light and shade vary.
    let spread = |image: &Image| {
        let values: Vec<f32> = (SIZE * 9 / 20..SIZE * 12 / 20)
            .flat_map(|y| (SIZE * 7 / 20..SIZE * 13 / 20).map(move |x| (x, y)))
            .map(|(x, y)| luma(image.pixel(x, y).unwrap()))
            .collect();
        let mean = values.iter().sum::<f32>() / values.len() as f32;
        (values.iter().map(|v| (v - mean).powi(2)).sum::<f32>() / values.len() as f32).sqrt()
    };
    for style in Style::ALL {
        let view = View::square(style, SIZE);
        let flat = RENDERER
            .render_frame(&unlit, &Frame::NEUTRAL, &view)
            .unwrap();
        let lit = render(&Frame::NEUTRAL, style);
        let (flat, lit) = (spread(&flat), spread(&lit));
        assert!(flat * 3.0 < lit, "{style}: unlit {flat:.2}, lit {lit:.2}");
    }
}

#[test]
fn a_face_without_materials_shows_its_folds_in_the_drawing() {
    // glTF's default material is a surface like any other: the edge pass inks its
    // folds and depth jumps (the lips' seam, the eyes in their sockets).
    let (_, plain) = rewritten(&mien_rig::rewrite::Rewrite {
        without_materials: true,
        ..Default::default()
    });
    let view = View::square(Style::Drawing, SIZE);
    let drawing = RENDERER.render_frame(&plain, &left_smile(), &view).unwrap();
    let dark = dark_inside(&drawing, 120.0);
    // 62 when this was written; 4 when the default material read as background.
    assert!(dark > 30, "{dark} dark pixels inside the face");
}

#[test]
fn renders_are_deterministic() {
    let frame = {
        let mut f = left_smile();
        f[Channel::OpenCloseJaw] = -30.0;
        f
    };
    for style in Style::ALL {
        let a = render(&frame, style).to_png().unwrap();
        let b = render(&frame, style).to_png().unwrap();
        assert!(a == b, "two {style} renders give the same PNG bytes");
    }
}

#[test]
fn the_cpu_morph_path_agrees_with_the_gpu_path() {
    if RENDERER.adapter().gpu_morph {
        assert_eq!(HEAD.scene.morph_path(), MorphPath::Gpu);
    }
    let cpu = RENDERER
        .load_with(&HEAD.face, &HEAD.binding, MorphChoice::Cpu)
        .unwrap();
    assert_eq!(cpu.morph_path(), MorphPath::Cpu);
    let mut frame = left_smile();
    frame[Channel::OpenCloseJaw] = -60.0;
    frame[Channel::LowerRaiseEyebrowInnerRight] = 50.0;
    // In the drawing too: its crease lines read the rest shape's normals, which each
    // path keeps its own way.
    frame[Channel::RaiseNose] = 80.0;
    let mut on_cpu = None;
    for style in Style::ALL {
        let view = View::square(style, SIZE);
        let on_gpu = RENDERER.render_frame(&HEAD.scene, &frame, &view).unwrap();
        let cpu_image = RENDERER.render_frame(&cpu, &frame, &view).unwrap();
        let changed = differing(&on_gpu, &cpu_image).len();
        assert!(
            changed <= 20,
            "{style}: {changed} pixels differ between the morph paths"
        );
        on_cpu.get_or_insert(cpu_image);
    }
    let on_cpu = on_cpu.unwrap();
    assert!(
        differing(&on_cpu, &render(&Frame::NEUTRAL, Style::Realistic)).len() > 300,
        "the CPU path morphs"
    );
}

#[test]
fn bad_requests_are_errors() {
    let view = View::square(Style::Realistic, SIZE);
    let short = vec![0.0; HEAD.binding.weight_count() - 1];
    assert!(matches!(
        RENDERER.render(&HEAD.scene, &short, &view),
        Err(RenderError::WeightCount { .. })
    ));
    assert!(matches!(
        RENDERER.render_frame(
            &HEAD.scene,
            &Frame::NEUTRAL,
            &View::square(Style::Drawing, 0)
        ),
        Err(RenderError::Size { .. })
    ));
    let other = SyntheticFace::new(vec![SyntheticMesh::new("head", &["jawOpen"])]).to_glb();
    let other_binding = RigBinding::automatic(&Face::from_slice(&other).unwrap()).unwrap();
    assert!(matches!(
        RENDERER.load(&HEAD.face, &other_binding),
        Err(RenderError::BindingMismatch(_))
    ));
}

#[test]
fn a_drawing_inks_and_fills_what_a_target_moves_far_beyond_the_rest_shape() {
    // A triangle whose one target pulls a corner four times its size away: drawn at
    // full weight, the pulled part is surface, opaque, in the drawing as in the
    // realistic style (the edge pass runs over what the scene can reach, not its rest).
    let mut mesh = SyntheticMesh::new("head", &["jawOpen"]);
    mesh.targets[0].delta = [0.0, -4.0, 0.0];
    let glb = SyntheticFace::new(vec![mesh]).to_glb();
    let face = Face::from_slice(&glb).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    let scene = RENDERER.load(&face, &binding).unwrap();
    let empty = RENDERER
        .render_empty(&View::square(Style::Drawing, 64))
        .unwrap();
    for style in Style::ALL {
        let view = View::square(style, 64);
        let pulled = RENDERER.render(&scene, &[1.0], &view).unwrap();
        let rest = RENDERER.render(&scene, &[0.0], &view).unwrap();
        assert!(
            pulled.pixels().chunks(4).all(|p| p[3] == 255),
            "{style}: every pixel is opaque"
        );
        if style == Style::Drawing {
            assert!(
                differing(&pulled, &empty).len() > differing(&rest, &empty).len() * 2,
                "{style}: the pulled triangle covers more than the rest one"
            );
        }
    }
}

#[test]
fn a_face_without_normals_or_indices_renders() {
    let glb = SyntheticFace::new(vec![SyntheticMesh::new(
        "head",
        &["jawOpen", "mouthSmileLeft"],
    )])
    .to_glb();
    let face = Face::from_slice(&glb).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    let scene = RENDERER.load(&face, &binding).unwrap();
    let view = View::square(Style::Drawing, 64);
    let rest = RENDERER.render(&scene, &[0.0, 0.0], &view).unwrap();
    let empty = RENDERER.render_empty(&view).unwrap();
    assert!(
        differing(&rest, &empty).len() > 500,
        "the triangle is drawn"
    );
    let moved = RENDERER.render(&scene, &[1.0, 0.0], &view).unwrap();
    assert!(!differing(&rest, &moved).is_empty(), "its target moves it");
}

/// On Linux no Metal adapter exists: the error says what to install instead.
#[cfg(target_os = "linux")]
#[test]
fn a_missing_adapter_names_what_to_install() {
    let error = Renderer::new(&RenderOptions {
        backend: Backend::Metal,
        samples: 1,
    })
    .err()
    .expect("no Metal adapter on Linux");
    assert!(matches!(error, RenderError::NoAdapter { .. }), "{error}");
    let message = error.to_string();
    assert!(
        message.contains("mesa-vulkan-drivers") && message.contains("libegl1"),
        "{message}"
    );
}

/// The shipped head written again as `options` say, loaded and bound.
fn rewritten(options: &mien_rig::rewrite::Rewrite) -> (Face, FaceScene) {
    let glb = mien_rig::rewrite::rewrite(&HEAD.face, options);
    let face = Face::from_slice(&glb).expect("the rewritten head loads");
    let binding = RigBinding::automatic(&face).expect("the rewritten head binds");
    let scene = RENDERER
        .load(&face, &binding)
        .expect("the rewritten head renders");
    (face, scene)
}

#[test]
fn a_quantized_meshopt_compressed_head_renders_as_the_plain_one() {
    let (_, scene) = rewritten(&mien_rig::rewrite::Rewrite {
        quantize: true,
        meshopt: true,
        ..Default::default()
    });
    let view = View::square(Style::Realistic, SIZE);
    for frame in [Frame::NEUTRAL, jaw_open()] {
        let compressed = RENDERER.render_frame(&scene, &frame, &view).unwrap();
        let plain = render(&frame, Style::Realistic);
        let changed = differing(&compressed, &plain).len();
        assert!(
            changed * 200 < (SIZE * SIZE) as usize,
            "{changed} pixels differ from the plain head"
        );
    }
}

#[test]
fn a_draco_compressed_head_renders_as_the_plain_one() {
    // tests/fixtures/faces/draco_face.glb: the shipped head with eight of its targets
    // (the jaw's and the smile's among them), compressed by Google's Draco encoder.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/fixtures/faces/draco_face.glb"
    );
    let face = Face::from_slice(&std::fs::read(path).unwrap()).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    let scene = RENDERER.load(&face, &binding).unwrap();
    let mut smiling = jaw_open();
    smiling[Channel::LowerRaiseMouthCornerLeft] = 40.0;
    for style in Style::ALL {
        let view = View::square(style, SIZE);
        for frame in [Frame::NEUTRAL, smiling] {
            let compressed = RENDERER.render_frame(&scene, &frame, &view).unwrap();
            let plain = render(&frame, style);
            let changed = differing(&compressed, &plain).len();
            assert!(
                changed * 200 < (SIZE * SIZE) as usize,
                "{style}: {changed} pixels differ from the plain head"
            );
        }
    }
}

#[test]
fn a_minus_z_up_head_without_node_rotation_renders_upright() {
    let (face, scene) = rewritten(&mien_rig::rewrite::Rewrite {
        minus_z_up: true,
        sparse: true,
        ..Default::default()
    });
    assert_eq!(
        face.nodes()[0].rotation,
        [0.0, 0.0, 0.0, 1.0],
        "no node rotation"
    );
    let view = View::square(Style::Realistic, SIZE);
    let turned = RENDERER.render_frame(&scene, &jaw_open(), &view).unwrap();
    let upright = render(&jaw_open(), Style::Realistic);
    let changed = differing(&turned, &upright).len();
    assert!(
        changed * 200 < (SIZE * SIZE) as usize,
        "{changed} pixels differ from the upright head: the −Z-up file is shown as the +Y-up one"
    );
    // The eyes are above the mouth: the open jaw changes only the image's lower half.
    let neutral = RENDERER
        .render_frame(&scene, &Frame::NEUTRAL, &view)
        .unwrap();
    let moved = differing(&neutral, &turned);
    assert!(moved.len() > 300);
    assert!(
        moved.iter().all(|(_, y)| *y > SIZE / 3),
        "the jaw moves below the eyes"
    );
}

#[test]
fn a_vrm_head_with_its_own_target_names_renders_upright_through_its_presets() {
    // The head declared a VRM 1.0 avatar, every target renamed (no shipped map
    // knows `Shape_0_17`), turned −Z up: its presets drive it and find its up.
    let (face, scene) = rewritten(&mien_rig::rewrite::Rewrite {
        vrm: true,
        minus_z_up: true,
        ..Default::default()
    });
    assert!(
        face.meshes()[0]
            .target_names
            .iter()
            .all(|n| n.starts_with("Shape_"))
    );
    let view = View::square(Style::Realistic, SIZE);
    // The jaw at 50 % is `aa` 0.8 (assets/rigs/vrm.ron's gain 1.6), the open jaw's
    // jawOpen 0.8 on the ARKit head at 80 %.
    let mut half_open = Frame::NEUTRAL;
    half_open[Channel::OpenCloseJaw] = -50.0;
    let vrm = RENDERER.render_frame(&scene, &half_open, &view).unwrap();
    let arkit = render(&jaw_open(), Style::Realistic);
    let changed = differing(&vrm, &arkit).len();
    assert!(
        changed * 200 < (SIZE * SIZE) as usize,
        "{changed} pixels differ from the ARKit head with the same jaw"
    );
}

/// A texture whose left half (the character's right) is red and right half blue.
fn halves_png() -> Vec<u8> {
    let mut image = Image::from_rgba(64, 64, vec![0; 64 * 64 * 4]).unwrap();
    for y in 0..64 {
        for x in 0..64 {
            let p = if x < 32 {
                [220, 40, 40, 255]
            } else {
                [40, 60, 220, 255]
            };
            image.set_pixel(x, y, p);
        }
    }
    image.to_png().unwrap()
}

#[test]
fn a_textured_head_shows_its_texture_in_both_styles() {
    let (_, scene) = rewritten(&mien_rig::rewrite::Rewrite {
        texture: Some(halves_png()),
        quantize: true,
        ..Default::default()
    });
    for style in Style::ALL {
        let image = RENDERER
            .render_frame(&scene, &Frame::NEUTRAL, &View::square(style, SIZE))
            .unwrap();
        let (mut red, mut blue) = (0, 0);
        let (mut misplaced_red, mut misplaced_blue) = (0, 0);
        for y in 0..SIZE {
            for x in 0..SIZE {
                let [r, g, b, _] = image.pixel(x, y).unwrap().map(i32::from);
                let left = x < SIZE / 2;
                if r > b + 60 && r > g + 60 {
                    red += 1;
                    misplaced_red += usize::from(!left);
                }
                if b > r + 60 && b > g + 30 {
                    blue += 1;
                    misplaced_blue += usize::from(left);
                }
            }
        }
        assert!(
            red > 2000 && blue > 2000,
            "{style}: {red} red and {blue} blue pixels"
        );
        assert!(
            misplaced_red * 20 < red && misplaced_blue * 20 < blue,
            "{style}: red on the image's left, blue on its right ({misplaced_red}, {misplaced_blue} astray)"
        );
    }
}

/// A skin-toned texture, opaque on its top half and with alpha `lower` on its bottom half.
fn half_alpha_png(lower: u8) -> Vec<u8> {
    let mut image = Image::from_rgba(64, 64, vec![0; 64 * 64 * 4]).unwrap();
    for y in 0..64 {
        for x in 0..64 {
            let alpha = if y < 32 { 255 } else { lower };
            image.set_pixel(x, y, [230, 180, 150, alpha]);
        }
    }
    image.to_png().unwrap()
}

#[test]
fn masked_and_blended_materials_hide_and_show_through_where_their_alpha_says() {
    use mien_rig::material::AlphaMode;
    // The skin's texture runs from the top of the head (opaque) to the neck
    // (alpha 0 to mask away, 128 to blend half over what is behind).
    let scene = |alpha_mode, lower| {
        rewritten(&mien_rig::rewrite::Rewrite {
            texture: Some(half_alpha_png(lower)),
            alpha_mode,
            ..Default::default()
        })
        .1
    };
    let opaque = scene(None, 0);
    let masked = scene(Some(AlphaMode::Mask { cutoff: 0.5 }), 0);
    let blended = scene(Some(AlphaMode::Blend), 128);
    let (neck, forehead) = ((SIZE / 2, SIZE - 4), (SIZE / 2, SIZE / 4));
    for style in Style::ALL {
        let view = View::square(style, SIZE);
        let draw = |s: &FaceScene| RENDERER.render_frame(s, &Frame::NEUTRAL, &view).unwrap();
        let (opaque, masked, blended) = (draw(&opaque), draw(&masked), draw(&blended));
        let at = |image: &Image, (x, y): (u32, u32)| image.pixel(x, y).unwrap().map(i32::from);
        let far = |a: [i32; 4], b: [i32; 4]| (0..3).map(|c| (a[c] - b[c]).abs()).max().unwrap();
        let background = at(&opaque, (0, 0));
        assert!(
            far(at(&opaque, neck), background) > 20,
            "{style}: the opaque neck is drawn"
        );
        assert!(
            far(at(&masked, neck), background) <= 2,
            "{style}: the masked neck is gone"
        );
        assert!(
            far(at(&masked, forehead), at(&opaque, forehead)) <= 2,
            "{style}: above the mask the skin is as opaque"
        );
        let half = at(&blended, neck);
        assert!(
            far(half, background) > 10 && far(half, at(&opaque, neck)) > 10,
            "{style}: the blended neck ({half:?}) lies between the background ({background:?}) and the skin ({:?})",
            at(&opaque, neck)
        );
    }
}

/// A 64×64 normal map: flat (every texel straight out), or with ridges whose
/// normals lean far to either side.
fn normal_map_png(ridged: bool) -> Vec<u8> {
    let mut image = Image::from_rgba(64, 64, vec![0; 64 * 64 * 4]).unwrap();
    for y in 0..64 {
        for x in 0..64 {
            let lean = if ridged && (x / 4) % 2 == 0 {
                230
            } else if ridged {
                25
            } else {
                128
            };
            image.set_pixel(x, y, [lean, 128, if ridged { 150 } else { 255 }, 255]);
        }
    }
    image.to_png().unwrap()
}

#[test]
fn normal_maps_bend_the_light_and_a_flat_one_changes_nothing() {
    let textured = |normal: Option<Vec<u8>>| {
        let (_, scene) = rewritten(&mien_rig::rewrite::Rewrite {
            texture: Some(halves_png()),
            normal_png: normal,
            ..Default::default()
        });
        RENDERER
            .render_frame(
                &scene,
                &Frame::NEUTRAL,
                &View::square(Style::Realistic, SIZE),
            )
            .unwrap()
    };
    let none = textured(None);
    let flat = textured(Some(normal_map_png(false)));
    let ridged = textured(Some(normal_map_png(true)));
    let flat_changes = differing(&none, &flat).len();
    assert!(
        flat_changes * 500 < (SIZE * SIZE) as usize,
        "a flat normal map changes {flat_changes} pixels"
    );
    let ridged_changes = differing(&none, &ridged).len();
    assert!(
        ridged_changes > 3000,
        "a ridged normal map changes only {ridged_changes} pixels"
    );
}

/// A face whose one eye is a triangle skinned to a bone named as Ready Player Me
/// names the left eye's, beside a head triangle with a jaw.
fn bone_eyed_face() -> (Face, RigBinding, FaceScene) {
    let face = Face::from_slice(&SyntheticFace::bone_eyed("EyeLeft", "LeftEye").to_glb()).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    let scene = RENDERER.load(&face, &binding).unwrap();
    (face, binding, scene)
}

#[test]
fn eyes_their_bones_turn_follow_the_gaze_channels() {
    let (_, binding, scene) = bone_eyed_face();
    assert_eq!(binding.eye_bones().len(), 1, "{:?}", binding.eye_bones());
    assert!(
        binding
            .notes()
            .iter()
            .any(|w| w.contains("the gaze channels turn the eye bones LeftEye (in renders")),
        "{:?}",
        binding.notes()
    );
    let view = View::square(Style::Realistic, 128);
    let rest = RENDERER
        .render_frame(&scene, &Frame::NEUTRAL, &view)
        .unwrap();
    let mut frame = Frame::NEUTRAL;
    frame[Channel::YawEyeballLeft] = 100.0;
    let turned = RENDERER.render_frame(&scene, &frame, &view).unwrap();
    assert!(
        differing(&rest, &turned).len() > 50,
        "the left eye turns with its yaw"
    );
    let mut frame = Frame::NEUTRAL;
    frame[Channel::PitchEyeballLeft] = -60.0;
    let lowered = RENDERER.render_frame(&scene, &frame, &view).unwrap();
    assert!(!differing(&rest, &lowered).is_empty(), "and with its pitch");
    // The face has no right eye bone: the right eye's channels move nothing.
    let mut frame = Frame::NEUTRAL;
    frame[Channel::YawEyeballRight] = 100.0;
    let right = RENDERER.render_frame(&scene, &frame, &view).unwrap();
    assert!(differing(&rest, &right).is_empty());
    // A weight buffer alone (no frame) leaves the eye at rest.
    let weights = vec![0.0; binding.weight_count()];
    let plain = RENDERER.render(&scene, &weights, &view).unwrap();
    assert!(differing(&rest, &plain).is_empty());
}

#[test]
fn eyes_with_gaze_shapes_are_not_turned_by_their_bones() {
    let mut synthetic = SyntheticFace::bone_eyed("EyeLeft", "LeftEye");
    synthetic.meshes[0] = SyntheticMesh::new("EyeLeft", &["eyeLookOutLeft", "eyeLookInLeft"]);
    let face = Face::from_slice(&synthetic.to_glb()).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    assert!(binding.eye_bones().is_empty(), "{:?}", binding.eye_bones());
}

#[test]
fn a_vrm_avatars_eye_bones_turn_as_its_look_at_declares() {
    // A VRM avatar whose look-at ranges say 10° of bone at 90° of gaze (UniVRM's
    // default) turns its eye 10 × 30 / 90 of yaw and 10 × 25 / 90 of pitch at the
    // gaze model's full scale, not by the stylised-eye rule.
    let mut face = SyntheticFace::bone_eyed("EyeLeft", "Bone_7");
    let plain = Face::from_slice(&face.to_glb()).unwrap();
    let joint = face.joint_node().unwrap();
    let range = serde_json::json!({"inputMaxValue": 90.0, "outputScale": 10.0});
    face.extensions = Some(serde_json::json!({"VRMC_vrm": {
        "humanoid": {"humanBones": {"leftEye": {"node": joint}}},
        "lookAt": {"type": "bone", "rangeMapHorizontalInner": range, "rangeMapHorizontalOuter": range,
                   "rangeMapVerticalDown": range, "rangeMapVerticalUp": range},
    }}));
    let declared = Face::from_slice(&face.to_glb()).unwrap();
    let turn = |f: &Face| {
        let binding = RigBinding::automatic(f).unwrap();
        let turns = mien_render::eye_turns(f, &binding).unwrap();
        assert_eq!(turns.len(), 1, "one eye bone");
        (turns[0].yaw_full_deg, turns[0].pitch_full_deg)
    };
    // The synthetic bone isn't named as an eye bone: only the humanoid finds it.
    let binding = RigBinding::automatic(&plain).unwrap();
    assert!(binding.eye_bones().is_empty());
    let (yaw, pitch) = turn(&declared);
    assert!(
        (yaw - 10.0 / 3.0).abs() < 1e-4 && (pitch - 250.0 / 90.0).abs() < 1e-4,
        "{yaw} {pitch}"
    );
}

#[test]
fn a_wrinkled_nose_is_drawn_with_crease_lines_and_a_face_at_rest_with_none() {
    // The drawing inks the creases an expression makes (looks.ron's crease_lines):
    // the nose wrinkle's folds across the bridge, between the eyes. The rest shape's
    // own valleys (where the nose meets the cheeks) get no line.
    let mut wrinkled = Frame::NEUTRAL;
    wrinkled[Channel::RaiseNose] = 80.0;
    let view = View::square(Style::Drawing, SIZE);
    let face = HEAD
        .scene
        .pixel_rect(&HEAD.scene.expression_bounds(), &view);
    let (w, h) = (face.right - face.left, face.bottom - face.top);
    let ink_in_bridge = |image: &Image| {
        let mut ink = 0;
        for y in (face.top + 0.2 * h) as u32..(face.top + 0.45 * h) as u32 {
            for x in (face.left + 0.4 * w) as u32..(face.left + 0.6 * w) as u32 {
                ink += usize::from(luma(image.pixel(x, y).unwrap()) < 150.0);
            }
        }
        ink
    };
    let rest = ink_in_bridge(&render(&Frame::NEUTRAL, Style::Drawing));
    let creased = ink_in_bridge(&render(&wrinkled, Style::Drawing));
    // 0 and 39 when this was written; 0 and 0 without the crease lines.
    assert_eq!(rest, 0, "ink between the eyes at rest");
    assert!(creased >= 20, "{creased} pixels of ink between the eyes");
}
