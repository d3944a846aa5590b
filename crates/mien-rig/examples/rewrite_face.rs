//! Writes a face again in the encodings web-delivered faces use, to look at or
//! to try mien on: `cargo run -p mien-rig --example rewrite_face -- IN.glb OUT.glb
//! [--quantize] [--meshopt] [--sparse] [--minus-z-up] [--vrm] [--unlit] [--double-sided]
//! [--without-materials] [--texture FILE.png|FILE.ktx2|FILE.webp]`.

use mien_rig::Face;
use mien_rig::rewrite::{Rewrite, rewrite};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let input = args
        .next()
        .ok_or("usage: rewrite_face IN.glb OUT.glb [options]")?;
    let output = args
        .next()
        .ok_or("usage: rewrite_face IN.glb OUT.glb [options]")?;
    let mut options = Rewrite::default();
    while let Some(a) = args.next() {
        match a.as_str() {
            "--quantize" => options.quantize = true,
            "--meshopt" => options.meshopt = true,
            "--sparse" => options.sparse = true,
            "--minus-z-up" => options.minus_z_up = true,
            "--vrm" => options.vrm = true,
            "--unlit" => options.unlit = true,
            "--double-sided" => options.double_sided = true,
            "--without-materials" => options.without_materials = true,
            "--texture" => {
                options.texture = Some(std::fs::read(
                    args.next().ok_or("--texture needs a PNG, KTX2 or WebP")?,
                )?)
            }
            other => return Err(format!("unknown option {other}").into()),
        }
    }
    let face = Face::open(input.as_ref())?;
    std::fs::write(&output, rewrite(&face, &options))?;
    Ok(())
}
