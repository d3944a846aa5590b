//! A face on the GPU: each primitive's vertex and index buffers, material,
//! morph deltas and active-target list, with the camera that frames the face.

use mien_rig::RigBinding;
use wgpu::util::DeviceExt;

use crate::camera::Camera;
use crate::geometry::{Blend, Geometry, Primitive, Texture};
use crate::math::Bounds;
use crate::morph;
use crate::pipelines::{MATERIAL_SIZE, MorphPath, Shading};
use crate::style::View;

/// One primitive's GPU resources.
pub(crate) struct GpuPrimitive {
    /// The CPU-side geometry (the CPU morph path reads it every frame).
    pub geometry: Primitive,
    /// Position and normal per vertex (rest shape, or morphed on the CPU path).
    pub vertices: wgpu::Buffer,
    /// The triangle list.
    pub indices: wgpu::Buffer,
    /// The number of indices.
    pub index_count: u32,
    /// The active-target list (GPU path only).
    pub active: Option<wgpu::Buffer>,
    /// Group 1: material (and deltas and active list on the GPU path).
    pub bind_group: wgpu::BindGroup,
    /// What its shader samples.
    pub shading: Shading,
    /// The box of its rest positions (for drawing near primitives first).
    pub bounds: Bounds,
}

/// A face loaded onto the renderer's device, ready to render any frame.
pub struct FaceScene {
    pub(crate) primitives: Vec<GpuPrimitive>,
    pub(crate) binding: RigBinding,
    pub(crate) path: MorphPath,
    pub(crate) face_bounds: Bounds,
    pub(crate) scene_bounds: Bounds,
    /// The box the scene can reach under any frame (the drawing's edge pass runs there).
    pub(crate) reach_bounds: Bounds,
    /// Whether the drawing's edge pass draws the silhouette against the background.
    pub(crate) silhouette_by_edges: bool,
    pub(crate) expression_bounds: Bounds,
    pub(crate) portrait_bounds: Bounds,
    pub(crate) warnings: Vec<String>,
}

/// A rectangle in image pixels: columns `left..right`, rows `top..bottom` (row 0 at the top).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PixelRect {
    /// The leftmost column.
    pub left: f32,
    /// The top row.
    pub top: f32,
    /// The column past the right edge.
    pub right: f32,
    /// The row past the bottom edge.
    pub bottom: f32,
}

impl FaceScene {
    /// Uploads `geometry` for `path`, its bind groups made with `layout`.
    pub(crate) fn upload(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        layout: &wgpu::BindGroupLayout,
        geometry: Geometry,
        binding: &RigBinding,
        path: MorphPath,
    ) -> FaceScene {
        let expression_bounds = geometry.expression_bounds();
        let portrait_bounds = geometry.portrait_bounds();
        let mut primitives = Vec::with_capacity(geometry.primitives.len());
        let mut scratch = Vec::new();
        let white = Texture {
            picture: mien_rig::picture::Picture {
                width: 1,
                height: 1,
                rgba: vec![255; 4],
            },
            sampler: mien_rig::material::Sampler {
                wrap_s: mien_rig::material::Wrap::Repeat,
                wrap_t: mien_rig::material::Wrap::Repeat,
                nearest: false,
            },
            srgb: true,
        };
        let flat = Texture {
            picture: mien_rig::picture::Picture {
                width: 1,
                height: 1,
                rgba: vec![128, 128, 255, 255],
            },
            srgb: false,
            ..white.clone()
        };
        let white = upload_texture(device, queue, &white);
        let flat = upload_texture(device, queue, &flat);
        let textures: Vec<(wgpu::TextureView, wgpu::Sampler)> = geometry
            .textures
            .iter()
            .map(|t| upload_texture(device, queue, t))
            .collect();
        for p in geometry.primitives {
            let shading = Shading {
                textured: p.material.texture.is_some_and(|t| t < textures.len()),
                normal_mapped: p
                    .material
                    .normal_map
                    .is_some_and(|(t, scale)| t < textures.len() && scale != 0.0),
                unlit: p.material.unlit,
            };
            let (texture_view, sampler) = p
                .material
                .texture
                .and_then(|t| textures.get(t))
                .unwrap_or(&white);
            let (normal_view, normal_sampler) = p
                .material
                .normal_map
                .and_then(|(t, _)| textures.get(t))
                .unwrap_or(&flat);
            morph::vertices(&p, &[], &mut Vec::new(), &mut scratch);
            let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("vertices"),
                contents: &scratch,
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            });
            let mut index_bytes: Vec<u8> = p.indices.iter().flat_map(|i| i.to_le_bytes()).collect();
            // Buffers are padded to 4 bytes; u32 indices always are.
            if index_bytes.is_empty() {
                index_bytes.extend_from_slice(&[0; 4]);
            }
            let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("indices"),
                contents: &index_bytes,
                usage: wgpu::BufferUsages::INDEX,
            });
            let mut material = [0u8; MATERIAL_SIZE as usize];
            // The highlight's sharpness and strength (the shader's once per material).
            let [shininess, strength] = p.material.shine();
            let values = [
                p.material.base_colour[0],
                p.material.base_colour[1],
                p.material.base_colour[2],
                p.material.base_colour[3],
                p.material.roughness,
                p.material.id as f32,
                match p.material.blend {
                    Blend::Opaque => -1.0,
                    Blend::Transparent => -2.0,
                    Blend::Mask(cutoff) => cutoff,
                },
                p.material.normal_map.map_or(0.0, |(_, scale)| scale),
                shininess,
                strength,
                0.0,
                0.0,
            ];
            for (chunk, v) in material.chunks_exact_mut(4).zip(values) {
                chunk.copy_from_slice(&v.to_le_bytes());
            }
            let material = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("material"),
                contents: &material,
                usage: wgpu::BufferUsages::UNIFORM,
            });
            // The GPU morph path adds the deltas and the active targets to the bind group.
            let morph_buffers = match path {
                MorphPath::Gpu => {
                    let mut deltas = morph::delta_bytes(&p);
                    if deltas.is_empty() {
                        deltas.extend_from_slice(&[0; 16]);
                    }
                    let deltas = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some("morph deltas"),
                        contents: &deltas,
                        usage: wgpu::BufferUsages::STORAGE,
                    });
                    let active = device.create_buffer(&wgpu::BufferDescriptor {
                        label: Some("active targets"),
                        size: (8 + 8 * p.target_count().max(1)) as u64,
                        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
                        mapped_at_creation: false,
                    });
                    Some((deltas, active))
                }
                MorphPath::Cpu => None,
            };
            let mut entries = vec![wgpu::BindGroupEntry {
                binding: 0,
                resource: material.as_entire_binding(),
            }];
            if let Some((deltas, active)) = &morph_buffers {
                entries.push(wgpu::BindGroupEntry {
                    binding: 1,
                    resource: deltas.as_entire_binding(),
                });
                entries.push(wgpu::BindGroupEntry {
                    binding: 2,
                    resource: active.as_entire_binding(),
                });
            }
            entries.extend([
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: wgpu::BindingResource::TextureView(texture_view),
                },
                wgpu::BindGroupEntry {
                    binding: 4,
                    resource: wgpu::BindingResource::Sampler(sampler),
                },
                wgpu::BindGroupEntry {
                    binding: 5,
                    resource: wgpu::BindingResource::TextureView(normal_view),
                },
                wgpu::BindGroupEntry {
                    binding: 6,
                    resource: wgpu::BindingResource::Sampler(normal_sampler),
                },
            ]);
            let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("primitive"),
                layout,
                entries: &entries,
            });
            let active = morph_buffers.map(|(_, active)| active);
            let mut bounds = Bounds::EMPTY;
            for position in &p.positions {
                bounds.grow(*position);
            }
            primitives.push(GpuPrimitive {
                bounds,
                index_count: p.indices.len() as u32,
                geometry: p,
                vertices,
                indices,
                active,
                bind_group,
                shading,
            });
        }
        FaceScene {
            primitives,
            binding: binding.clone(),
            path,
            face_bounds: geometry.face_bounds,
            scene_bounds: geometry.scene_bounds,
            reach_bounds: geometry.reach_bounds,
            silhouette_by_edges: geometry.silhouette_by_edges,
            expression_bounds,
            portrait_bounds,
            warnings: geometry.warnings,
        }
    }

    /// What loading could not show as the file asks (a texture in a format mien
    /// cannot decode is drawn in its material's colour), for the user to see.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The box of every vertex a driven target moves, at rest and at full
    /// weight: the part of the face that expressions and speech move.
    pub fn expression_bounds(&self) -> Bounds {
        self.expression_bounds
    }

    /// Where `bounds` appears in an image of `view`: the rectangle around its projected corners.
    pub fn pixel_rect(&self, bounds: &Bounds, view: &View) -> PixelRect {
        let camera = Camera::framing(
            &self.portrait_bounds,
            &self.scene_bounds,
            view.width as f32 / view.height as f32,
            &view.camera,
        );
        let mut rect = PixelRect {
            left: f32::INFINITY,
            top: f32::INFINITY,
            right: f32::NEG_INFINITY,
            bottom: f32::NEG_INFINITY,
        };
        for corner in 0..8 {
            let pick = |k: usize| {
                if corner >> k & 1 == 0 {
                    bounds.min[k]
                } else {
                    bounds.max[k]
                }
            };
            let [x, y] = camera.pixel_of([pick(0), pick(1), pick(2)], view.width, view.height);
            rect.left = rect.left.min(x);
            rect.right = rect.right.max(x);
            rect.top = rect.top.min(y);
            rect.bottom = rect.bottom.max(y);
        }
        rect
    }

    /// Where this scene's morph targets are applied.
    pub fn morph_path(&self) -> MorphPath {
        self.path
    }

    /// The rig binding the scene was loaded with (its weight layout is what
    /// [`Renderer::render`](crate::Renderer::render) takes).
    pub fn binding(&self) -> &RigBinding {
        &self.binding
    }

    /// The box of the meshes that carry driven face targets, in world space
    /// (for a head mesh with a neck, the neck too).
    pub fn face_bounds(&self) -> Bounds {
        self.face_bounds
    }

    /// The box the camera frames, a portrait: the [expression
    /// box](Self::expression_bounds) grown to the whole head's width and the
    /// top of its hair (whatever of the scene lies at the head's height near
    /// the face), with a little room below the chin; not the neck or a body.
    pub fn portrait_bounds(&self) -> Bounds {
        self.portrait_bounds
    }

    /// The number of primitives drawn.
    pub fn primitive_count(&self) -> usize {
        self.primitives.len()
    }

    /// The number of vertices drawn.
    pub fn vertex_count(&self) -> usize {
        self.primitives
            .iter()
            .map(|p| p.geometry.positions.len())
            .sum()
    }
}

/// The most mip levels a texture gets.
const MAX_MIPS: u32 = 14;

/// Puts `texture` on the device (sRGB for colours, linear for normals) with a
/// box-filtered mip chain (made on the CPU, so it is the same on every
/// adapter), with its sampler.
fn upload_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &Texture,
) -> (wgpu::TextureView, wgpu::Sampler) {
    let picture = &texture.picture;
    let levels = (32 - picture.width.max(picture.height).leading_zeros()).clamp(1, MAX_MIPS);
    let gpu = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("surface texture"),
        size: wgpu::Extent3d {
            width: picture.width,
            height: picture.height,
            depth_or_array_layers: 1,
        },
        mip_level_count: levels,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: if texture.srgb {
            wgpu::TextureFormat::Rgba8UnormSrgb
        } else {
            wgpu::TextureFormat::Rgba8Unorm
        },
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    let (mut w, mut h) = (picture.width, picture.height);
    let mut level = picture.rgba.clone();
    for mip in 0..levels {
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &gpu,
                mip_level: mip,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            &level,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * w),
                rows_per_image: Some(h),
            },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        );
        if mip + 1 < levels {
            (level, w, h) = half(&level, w, h);
        }
    }
    let wrap = |w: mien_rig::material::Wrap| match w {
        mien_rig::material::Wrap::Repeat => wgpu::AddressMode::Repeat,
        mien_rig::material::Wrap::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
        mien_rig::material::Wrap::ClampToEdge => wgpu::AddressMode::ClampToEdge,
    };
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("base colour"),
        address_mode_u: wrap(texture.sampler.wrap_s),
        address_mode_v: wrap(texture.sampler.wrap_t),
        mag_filter: if texture.sampler.nearest {
            wgpu::FilterMode::Nearest
        } else {
            wgpu::FilterMode::Linear
        },
        min_filter: wgpu::FilterMode::Linear,
        mipmap_filter: wgpu::MipmapFilterMode::Linear,
        ..wgpu::SamplerDescriptor::default()
    });
    (
        gpu.create_view(&wgpu::TextureViewDescriptor::default()),
        sampler,
    )
}

/// The next mip level of `rgba` (`w` × `h`): each texel the mean of up to four.
fn half(rgba: &[u8], w: u32, h: u32) -> (Vec<u8>, u32, u32) {
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let mut out = Vec::with_capacity((nw * nh * 4) as usize);
    for y in 0..nh {
        for x in 0..nw {
            for c in 0..4 {
                let mut sum = 0u32;
                let mut count = 0u32;
                for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                    let (sx, sy) = ((2 * x + dx).min(w - 1), (2 * y + dy).min(h - 1));
                    sum += u32::from(rgba[((sy * w + sx) * 4 + c) as usize]);
                    count += 1;
                }
                out.push(((sum + count / 2) / count) as u8);
            }
        }
    }
    (out, nw, nh)
}
