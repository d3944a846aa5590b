//! Rendering the shipped head at 512×512 with a mid-expression frame (a warm
//! smile while talking) in both styles, and the floor under every render in the
//! same run: clearing an empty frame and reading it back.
//!
//! The backend is `MIEN_RENDER_BACKEND` (default: auto, a real GPU where there
//! is one); the adapter is printed first so figures can be compared.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use mien_core::{Channel, Frame};
use mien_render::{Backend, RenderOptions, Renderer, Style, View};
use mien_rig::{Face, RigBinding};

/// The image side.
const SIZE: u32 = 512;

/// A smile while talking: corners up, the jaw a little open, brows and cheeks raised.
fn mid_expression() -> Frame {
    let mut frame = Frame::NEUTRAL;
    frame[Channel::LowerRaiseMouthCornerLeft] = 55.0;
    frame[Channel::LowerRaiseMouthCornerRight] = 55.0;
    frame[Channel::OpenCloseJaw] = -30.0;
    frame[Channel::LiftCheekLeft] = 30.0;
    frame[Channel::LiftCheekRight] = 30.0;
    frame[Channel::LowerRaiseEyebrowInnerLeft] = 20.0;
    frame[Channel::LowerRaiseEyebrowInnerRight] = 20.0;
    frame
}

fn render(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/faces/head.glb");
    let bytes = std::fs::read(path).expect("the shipped head assets/faces/head.glb");
    let face = Face::from_slice(&bytes).expect("the head loads");
    let binding = RigBinding::automatic(&face).expect("the head binds");
    let backend = Backend::from_env_or(Backend::Auto).expect("MIEN_RENDER_BACKEND names a backend");
    let renderer = Renderer::new(&RenderOptions {
        backend,
        ..RenderOptions::default()
    })
    .expect("a graphics adapter");
    let scene = renderer
        .load_face(&bytes, &binding)
        .expect("the head renders");
    let adapter = renderer.adapter();
    eprintln!(
        "adapter: {} on {} ({}), {}x MSAA, morphs on the {:?}; {} vertices",
        adapter.name,
        adapter.backend,
        adapter.driver,
        adapter.samples,
        scene.morph_path(),
        scene.vertex_count()
    );
    let frame = mid_expression();
    let mut group = c.benchmark_group("render_512");
    for style in Style::ALL {
        let view = View::square(style, SIZE);
        group.bench_function(style.name(), |b| {
            b.iter(|| {
                renderer
                    .render_frame(&scene, black_box(&frame), &view)
                    .expect("the frame renders")
            })
        });
    }
    let view = View::square(Style::Realistic, SIZE);
    group.bench_function("floor_clear_and_readback", |b| {
        b.iter(|| {
            renderer
                .render_empty(black_box(&view))
                .expect("the frame clears")
        })
    });
    group.finish();
}

criterion_group!(benches, render);
criterion_main!(benches);
