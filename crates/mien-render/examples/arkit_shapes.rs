//! Renders a face with raw ARKit blend-shape weights, for looking at single
//! targets and mixes of them without a rig map in between.
//!
//! ```text
//! cargo run -p mien-render --example arkit_shapes -- OUT_DIR [--face F.glb] [--size N] \
//!     neutral= smile=mouthSmileLeft:1,mouthSmileRight:1 …
//! ```
//!
//! With more than one image per style, `OUT_DIR/sheet-STYLE.png` shows them all,
//! four to a row. `--crop X,Y,W,H` keeps that part of each image (fractions of its size).
//! Each `NAME=SHAPE:W,SHAPE:W` argument writes `OUT_DIR/NAME-realistic.png` and
//! `OUT_DIR/NAME-drawing.png`; a shape without `:W` gets weight 1, and a shape
//! named without its `Left`/`Right` ending sets both sides when the face has
//! them. Weights go straight to the targets of every driven mesh that carries
//! the named target (the rig map is not consulted).

use std::error::Error;
use std::path::PathBuf;

use mien_render::{Image, RenderOptions, Renderer, Style, View, contact_sheet};
use mien_rig::{Face, RigBinding};

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args().skip(1);
    let out = PathBuf::from(
        args.next()
            .ok_or("usage: OUT_DIR [--face F] [--size N] NAME=SHAPES…")?,
    );
    let mut face_path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/faces/head.glb");
    let mut size = 384;
    let mut specs = Vec::new();
    let mut crop: Option<[f32; 4]> = None;
    while let Some(a) = args.next() {
        match a.as_str() {
            "--face" => face_path = PathBuf::from(args.next().ok_or("--face needs a path")?),
            "--crop" => {
                let v: Vec<f32> = args
                    .next()
                    .ok_or("--crop needs X,Y,W,H")?
                    .split(',')
                    .map(str::parse)
                    .collect::<Result<_, _>>()?;
                crop = Some(<[f32; 4]>::try_from(v).map_err(|_| "--crop needs four numbers")?);
            }
            "--size" => size = args.next().ok_or("--size needs a number")?.parse()?,
            _ => specs.push(a),
        }
    }
    std::fs::create_dir_all(&out)?;
    let face = Face::open(face_path.as_ref())?;
    let binding = RigBinding::automatic(&face)?;
    let renderer = Renderer::new(&RenderOptions::default())?;
    let scene = renderer.load(&face, &binding)?;
    // Where each target name lands in the weight buffer.
    let mut slots: Vec<(String, usize)> = Vec::new();
    for (mesh, offset) in binding.driven_meshes() {
        let m = &face.meshes()[mesh.mesh];
        for (i, name) in m.target_names.iter().enumerate() {
            slots.push((name.clone(), offset + i));
        }
    }
    let mut sheets: [Vec<Image>; 2] = [Vec::new(), Vec::new()];
    for spec in specs {
        let (name, shapes) = spec.split_once('=').ok_or("expected NAME=SHAPE:W,…")?;
        let mut weights = vec![0.0f32; binding.weight_count()];
        for item in shapes.split(',').filter(|s| !s.is_empty()) {
            let (shape, w) = match item.split_once(':') {
                Some((s, w)) => (s, w.parse::<f32>()?),
                None => (item, 1.0),
            };
            let mut hit = false;
            for (n, slot) in &slots {
                let base = n.strip_suffix("Left").or_else(|| n.strip_suffix("Right"));
                if n == shape || base == Some(shape) {
                    weights[*slot] = w;
                    hit = true;
                }
            }
            if !hit {
                return Err(format!("no target named {shape}").into());
            }
        }
        for (k, style) in Style::ALL.into_iter().enumerate() {
            let mut image = renderer.render(&scene, &weights, &View::square(style, size))?;
            if let Some(c) = crop {
                image = cut(&image, c);
            }
            let path = out.join(format!("{name}-{style}.png"));
            image.save_png(&path)?;
            sheets[k].push(image);
            println!("{}", path.display());
        }
    }
    for (k, style) in Style::ALL.into_iter().enumerate() {
        if sheets[k].len() > 1 {
            let path = out.join(format!("sheet-{style}.png"));
            contact_sheet(&sheets[k], &[], 4)?.save_png(&path)?;
            println!("{}", path.display());
        }
    }
    Ok(())
}

/// The part of `image` at fractions `[x, y, w, h]` of its size.
fn cut(image: &Image, c: [f32; 4]) -> Image {
    let px = |f: f32, n: u32| ((f * n as f32) as u32).min(n - 1);
    let (x0, y0) = (px(c[0], image.width()), px(c[1], image.height()));
    let w = px(c[2], image.width()).clamp(1, image.width() - x0);
    let h = px(c[3], image.height()).clamp(1, image.height() - y0);
    let mut out = Image::filled(w, h, [0, 0, 0, 255]);
    for y in 0..h {
        for x in 0..w {
            if let Some(p) = image.pixel(x0 + x, y0 + y) {
                out.set_pixel(x, y, p);
            }
        }
    }
    out
}
