//! Rendering the shipped head at 512×512 with a mid-expression frame (a warm
//! smile while talking) in both styles, and the floor under every render in the
//! same run: clearing an empty frame and reading it back; and the PNG encoding that
//! `mien render` adds to every frame.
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
    let scene = renderer.load(&face, &binding).expect("the head renders");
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
    // What mien render does with every frame besides drawing it.
    let image = renderer
        .render_frame(&scene, &frame, &view)
        .expect("the frame renders");
    group.bench_function("png_encode", |b| {
        b.iter(|| black_box(&image).to_png().expect("the frame encodes"))
    });
    group.finish();

    // The ratios the renderer is held to: a frame against the floor, and a frame as
    // `mien render` makes it (drawn, encoded, written) against the frame alone.
    // Wall-clock and CPU milliseconds per frame (CPU time: the process's, all
    // its threads, where /proc has it; a busy machine disturbs it less).
    let per_frame = |f: &mut dyn FnMut()| {
        for _ in 0..5 {
            f();
        }
        let start = std::time::Instant::now();
        let cpu_start = cpu_ms();
        for _ in 0..RATIO_FRAMES {
            f();
        }
        let cpu = cpu_start
            .zip(cpu_ms())
            .map(|(a, b)| (b - a) / RATIO_FRAMES as f64);
        (
            start.elapsed().as_secs_f64() * 1000.0 / RATIO_FRAMES as f64,
            cpu,
        )
    };
    let dir = std::env::temp_dir().join(format!("mien-render-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    for style in Style::ALL {
        let view = View::square(style, SIZE);
        let floor = per_frame(&mut || {
            black_box(renderer.render_empty(&view).expect("the frame clears"));
        });
        let frame_ms = per_frame(&mut || {
            black_box(
                renderer
                    .render_frame(&scene, &frame, &view)
                    .expect("renders"),
            );
        });
        let mut i = 0;
        let end_to_end = per_frame(&mut || {
            let image = renderer
                .render_frame(&scene, &frame, &view)
                .expect("renders");
            let png = image.to_png().expect("encodes");
            std::fs::write(dir.join(format!("{i:06}.png")), png).expect("writes");
            i += 1;
        });
        let ((floor, floor_cpu), (frame_ms, frame_cpu), (end_to_end, end_cpu)) =
            (floor, frame_ms, end_to_end);
        println!(
            "{style} at {SIZE}²: frame {frame_ms:.1} ms = {:.2}× the floor ({floor:.1} ms); drawn, encoded and written {end_to_end:.1} ms = {:.2}× the frame",
            frame_ms / floor,
            end_to_end / frame_ms
        );
        if let (Some(floor), Some(frame), Some(end)) = (floor_cpu, frame_cpu, end_cpu) {
            println!(
                "{style} at {SIZE}², CPU time: frame {frame:.1} ms = {:.2}× the floor ({floor:.1} ms); drawn, encoded and written {end:.1} ms = {:.2}× the frame",
                frame / floor,
                end / frame
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The process's CPU time so far (user and system, all threads) in
/// milliseconds, from /proc/self/stat (in clock ticks of 10 ms); `None` elsewhere.
fn cpu_ms() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The fields after the command name (which is in parentheses): utime and
    // stime are the 12th and 13th.
    let fields: Vec<&str> = stat.rsplit(')').next()?.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks * 10.0)
}

/// Frames timed for each ratio.
const RATIO_FRAMES: usize = 40;

criterion_group!(benches, render);
criterion_main!(benches);
