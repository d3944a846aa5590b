//! The renderer: one device and queue, created once and reused for every frame,
//! an offscreen colour and depth target, and readback into an [`Image`].

use std::sync::{Arc, Mutex};

use mien_core::Frame;
use mien_rig::{Face, RigBinding};

use crate::backend::{
    self, AdapterSummary, Backend, COLOUR_FORMAT, CREASE_FORMAT, DEPTH_FORMAT, EDGE_FORMAT, Gpu,
};
use crate::camera::Camera;
use crate::geometry::{Blend, Geometry};
use crate::looks::Looks;
use crate::pipelines::{
    self, EDGE_PARAMS_SIZE, EdgePass, MorphPath, Pipelines, ROWS_FORMAT, Shading,
};
use crate::scene::FaceScene;
use crate::style::{self, GLOBALS_SIZE, Style, View};
use crate::{Image, RenderError, morph};

/// wgpu's row alignment for texture-to-buffer copies.
const ROW_ALIGNMENT: u32 = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;

/// How the renderer is set up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RenderOptions {
    /// The graphics backend.
    pub backend: Backend,
    /// MSAA samples per pixel (4 smooths edges; lowered to 1 where the adapter lacks it).
    pub samples: u32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            backend: Backend::Auto,
            samples: 4,
        }
    }
}

/// Which morph path a face is loaded for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MorphChoice {
    /// The GPU where the adapter can, else the CPU.
    #[default]
    Auto,
    /// Always the CPU.
    Cpu,
    /// Always the GPU; an error where the adapter cannot.
    Gpu,
}

/// The offscreen target of one size.
struct Targets {
    width: u32,
    height: u32,
    /// The multisampled colour target (none with one sample).
    msaa: Option<wgpu::TextureView>,
    /// The single-sampled colour texture (read back in the realistic style).
    colour: wgpu::Texture,
    colour_view: wgpu::TextureView,
    /// The multisampled edge target (none with one sample).
    msaa_edges: Option<wgpu::TextureView>,
    /// The single-sampled edge target the edge pass reads.
    edges_view: wgpu::TextureView,
    /// The multisampled crease target (none with one sample).
    msaa_creases: Option<wgpu::TextureView>,
    /// The single-sampled crease target the rows pass reads.
    creases_view: wgpu::TextureView,
    /// The drawing style's image: the colour with edge lines (read back in the drawing style).
    inked: wgpu::Texture,
    inked_view: wgpu::TextureView,
    /// The edge pass's inputs.
    edge_group: wgpu::BindGroup,
    /// The rows pass's target (the first step of the silhouette test).
    rows_view: wgpu::TextureView,
    /// The rows pass's inputs.
    rows_group: wgpu::BindGroup,
    depth: wgpu::TextureView,
    readback: wgpu::Buffer,
    padded_row: u32,
}

/// Which pipelines a primitive draws with.
type PipelineKey = (MorphPath, Style, Shading);

/// What renders hold in turn: the target of the last size, the pipelines
/// each morph path, style and shading has needed (built on first use), and the
/// bytes each frame's morph step is written into before it is uploaded (with the
/// CPU path's list of the targets that move).
#[derive(Default)]
struct FrameState {
    targets: Option<Targets>,
    pipelines: Vec<(PipelineKey, Pipelines)>,
    morph_bytes: Vec<u8>,
    morph_targets: Vec<(usize, f32)>,
}

/// The renderer: a device, its pipelines and an offscreen target.
pub struct Renderer {
    gpu: Gpu,
    globals: wgpu::Buffer,
    globals_group: wgpu::BindGroup,
    globals_layout: wgpu::BindGroupLayout,
    /// Group 1's layout on the GPU morph path, where the adapter has it.
    gpu_layout: Option<wgpu::BindGroupLayout>,
    /// Group 1's layout on the CPU morph path.
    cpu_layout: wgpu::BindGroupLayout,
    edge_pass: EdgePass,
    edge_params: wgpu::Buffer,
    /// The target and the pipelines built so far, held for the whole of a
    /// render so frames never interleave.
    state: Mutex<FrameState>,
    /// Errors the device reported outside an error scope.
    uncaptured: Arc<Mutex<Vec<String>>>,
}

impl Renderer {
    /// Opens a device as `options` say and builds the pipelines.
    pub fn new(options: &RenderOptions) -> Result<Renderer, RenderError> {
        let gpu = backend::open(options.backend, options.samples.max(1))?;
        let uncaptured = Arc::new(Mutex::new(Vec::new()));
        let sink = Arc::clone(&uncaptured);
        gpu.device
            .on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
                if let Ok(mut errors) = sink.lock() {
                    errors.push(e.to_string());
                }
            }));
        let device = &gpu.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let globals_layout = pipelines::globals_layout(device);
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("globals"),
            size: GLOBALS_SIZE as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let globals_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("globals"),
            layout: &globals_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            }],
        });
        let gpu_layout = gpu
            .summary
            .gpu_morph
            .then(|| pipelines::primitive_layout(device, MorphPath::Gpu));
        let cpu_layout = pipelines::primitive_layout(device, MorphPath::Cpu);
        let edge_pass = EdgePass::new(device);
        let edge_params = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("edge parameters"),
            size: EDGE_PARAMS_SIZE,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        check(scope, "building the pipelines")?;
        Ok(Renderer {
            gpu,
            globals,
            globals_group,
            globals_layout,
            gpu_layout,
            cpu_layout,
            edge_pass,
            edge_params,
            state: Mutex::new(FrameState::default()),
            uncaptured,
        })
    }

    /// What the renderer runs on.
    pub fn adapter(&self) -> &AdapterSummary {
        &self.gpu.summary
    }

    /// Loads `face` (read by mien-rig, once) for `binding`, morphing on the GPU
    /// where the adapter can.
    pub fn load(&self, face: &Face, binding: &RigBinding) -> Result<FaceScene, RenderError> {
        self.load_with(face, binding, MorphChoice::Auto)
    }

    /// Loads `face` for `binding` on the morph path `choice`.
    pub fn load_with(
        &self,
        face: &Face,
        binding: &RigBinding,
        choice: MorphChoice,
    ) -> Result<FaceScene, RenderError> {
        let geometry = Geometry::from_face(face, binding)?;
        self.upload(geometry, binding, choice)
    }

    /// Puts `geometry` on the device for the morph path `choice`.
    fn upload(
        &self,
        geometry: Geometry,
        binding: &RigBinding,
        choice: MorphChoice,
    ) -> Result<FaceScene, RenderError> {
        let fits = |g: &Geometry| {
            g.primitives.iter().all(|p| {
                (p.target_count() * p.positions.len() * 24) as u64
                    <= self.gpu.summary.max_storage_binding
            })
        };
        let path = match (choice, &self.gpu_layout) {
            (MorphChoice::Cpu, _) => MorphPath::Cpu,
            (MorphChoice::Auto, Some(_)) if fits(&geometry) => MorphPath::Gpu,
            (MorphChoice::Auto, _) => MorphPath::Cpu,
            (MorphChoice::Gpu, Some(_)) if fits(&geometry) => MorphPath::Gpu,
            (MorphChoice::Gpu, _) => {
                return Err(RenderError::GpuMorphUnsupported {
                    adapter: self.gpu.summary.name.clone(),
                });
            }
        };
        let layout = match (path, &self.gpu_layout) {
            (MorphPath::Gpu, Some(layout)) => layout,
            _ => &self.cpu_layout,
        };
        let scope = self
            .gpu
            .device
            .push_error_scope(wgpu::ErrorFilter::Validation);
        let scene = FaceScene::upload(
            &self.gpu.device,
            &self.gpu.queue,
            layout,
            geometry,
            binding,
            path,
        );
        check(scope, "uploading the face")?;
        Ok(scene)
    }

    /// Renders `scene` with the morph weights `weights` (laid out as the
    /// scene's binding writes them, [`RigBinding::weights`]).
    pub fn render(
        &self,
        scene: &FaceScene,
        weights: &[f32],
        view: &View,
    ) -> Result<Image, RenderError> {
        if weights.len() != scene.binding.weight_count() {
            return Err(RenderError::WeightCount {
                expected: scene.binding.weight_count(),
                given: weights.len(),
            });
        }
        self.draw(Some((scene, weights)), view)
    }

    /// Renders `scene` showing `frame`, through the scene's binding.
    pub fn render_frame(
        &self,
        scene: &FaceScene,
        frame: &Frame,
        view: &View,
    ) -> Result<Image, RenderError> {
        let mut weights = vec![0.0; scene.binding.weight_count()];
        scene
            .binding
            .weights(frame, &mut weights)
            .map_err(|e| RenderError::WeightCount {
                expected: e.expected,
                given: e.given,
            })?;
        // Eyes their bones turn follow the gaze channels through the weights
        // after the binding's.
        weights.extend(
            crate::gaze_weights(&scene.binding, frame)
                .into_iter()
                .flatten(),
        );
        self.draw(Some((scene, &weights)), view)
    }

    /// Clears a frame of `view`'s size and reads it back, drawing nothing: the
    /// floor under every render's cost.
    pub fn render_empty(&self, view: &View) -> Result<Image, RenderError> {
        self.draw(None, view)
    }

    /// Draws `content` (or nothing) into the target and reads it back.
    fn draw(
        &self,
        content: Option<(&FaceScene, &[f32])>,
        view: &View,
    ) -> Result<Image, RenderError> {
        let max = self.gpu.summary.max_side;
        if view.width == 0 || view.height == 0 || view.width > max || view.height > max {
            return Err(RenderError::Size {
                width: view.width,
                height: view.height,
                max,
            });
        }
        let mut guard = self
            .state
            .lock()
            .map_err(|_| RenderError::Readback("an earlier render panicked".to_owned()))?;
        let state = &mut *guard;
        let device = &self.gpu.device;
        let queue = &self.gpu.queue;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        if state
            .targets
            .as_ref()
            .is_none_or(|t| (t.width, t.height) != (view.width, view.height))
        {
            state.targets = Some(self.make_targets(view.width, view.height));
        }
        if let Some((scene, _)) = content {
            for p in &scene.primitives {
                let key = (scene.path, view.style, p.shading);
                if state.pipelines.iter().any(|(k, _)| *k == key) {
                    continue;
                }
                let layout = match (scene.path, &self.gpu_layout) {
                    (MorphPath::Gpu, Some(layout)) => layout,
                    _ => &self.cpu_layout,
                };
                let pipelines = Pipelines::new(
                    device,
                    &self.globals_layout,
                    layout,
                    scene.path,
                    self.gpu.summary.samples,
                    view.style == Style::Drawing,
                    p.shading,
                );
                state.pipelines.push((key, pipelines));
            }
        }
        let Some(targets) = state.targets.as_ref() else {
            return Err(RenderError::Readback("no render target".to_owned()));
        };
        let aspect = view.width as f32 / view.height as f32;
        let camera = content.map(|(scene, _)| {
            Camera::framing(
                &scene.portrait_bounds,
                &scene.scene_bounds,
                aspect,
                &view.camera,
            )
        });
        if let (Some((scene, weights)), Some(camera)) = (content, &camera) {
            queue.write_buffer(&self.globals, 0, &style::globals(view, camera));
            let (scratch, active) = (&mut state.morph_bytes, &mut state.morph_targets);
            for p in &scene.primitives {
                match (&p.active, scene.path) {
                    (Some(active), MorphPath::Gpu) => {
                        morph::active_list(&p.geometry, weights, scratch);
                        queue.write_buffer(active, 0, scratch);
                    }
                    _ if p.geometry.target_count() > 0 => {
                        morph::vertices(&p.geometry, weights, active, scratch);
                        queue.write_buffer(&p.vertices, 0, scratch);
                    }
                    _ => {}
                }
            }
        }
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("frame"),
        });
        {
            let [r, g, b] = view.style.background();
            let (view_target, resolve) = match &targets.msaa {
                Some(msaa) => (msaa, Some(&targets.colour_view)),
                None => (&targets.colour_view, None),
            };
            let (edges_target, edges_resolve) = match &targets.msaa_edges {
                Some(msaa) => (msaa, Some(&targets.edges_view)),
                None => (&targets.edges_view, None),
            };
            let (creases_target, creases_resolve) = match &targets.msaa_creases {
                Some(msaa) => (msaa, Some(&targets.creases_view)),
                None => (&targets.creases_view, None),
            };
            let drawing = view.style == Style::Drawing;
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("face"),
                color_attachments: &[
                    Some(wgpu::RenderPassColorAttachment {
                        view: view_target,
                        depth_slice: None,
                        resolve_target: resolve,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a: 1.0 }),
                            store: wgpu::StoreOp::Store,
                        },
                    }),
                    Some(wgpu::RenderPassColorAttachment {
                        view: edges_target,
                        depth_slice: None,
                        resolve_target: edges_resolve,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                            store: wgpu::StoreOp::Store,
                        },
                    }),
                    Some(wgpu::RenderPassColorAttachment {
                        view: creases_target,
                        depth_slice: None,
                        resolve_target: creases_resolve,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                            store: wgpu::StoreOp::Store,
                        },
                    }),
                ][..if drawing { 3 } else { 1 }],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &targets.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            if let Some((scene, _)) = content {
                let pipelines = |p: &crate::scene::GpuPrimitive| {
                    let key = (scene.path, view.style, p.shading);
                    state
                        .pipelines
                        .iter()
                        .find(|(k, _)| *k == key)
                        .map(|(_, pipelines)| pipelines)
                };
                pass.set_bind_group(0, &self.globals_group, &[]);
                let opaque = |p: &&crate::scene::GpuPrimitive| p.geometry.material.is_opaque();
                let draw = |pass: &mut wgpu::RenderPass,
                            p: &crate::scene::GpuPrimitive,
                            pipeline: &wgpu::RenderPipeline| {
                    pass.set_pipeline(pipeline);
                    pass.set_bind_group(1, &p.bind_group, &[]);
                    pass.set_vertex_buffer(0, p.vertices.slice(..));
                    pass.set_index_buffer(p.indices.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..p.index_count, 0, 0..1);
                };
                // Opaque surfaces near to far (by their boxes' nearest corners):
                // with the depth test before the shader, fragments hidden behind
                // one already drawn cost no shading. Depth LESS and no blending
                // make the image independent of the order.
                let mut near_first: Vec<_> = scene.primitives.iter().filter(opaque).collect();
                if let Some(camera) = &camera {
                    near_first.sort_by(|a, b| {
                        camera
                            .nearest_depth(&a.bounds)
                            .total_cmp(&camera.nearest_depth(&b.bounds))
                    });
                }
                for p in near_first.iter().copied() {
                    let Some(set) = pipelines(p) else { continue };
                    let masked = matches!(p.geometry.material.blend, Blend::Mask(_));
                    let pipeline = match (masked, p.geometry.material.double_sided) {
                        (false, false) => &set.one_sided,
                        (false, true) => &set.two_sided,
                        (true, false) => &set.masked_one_sided,
                        (true, true) => &set.masked_two_sided,
                    };
                    draw(&mut pass, p, pipeline);
                }
                if drawing {
                    for p in near_first
                        .iter()
                        .copied()
                        .filter(|p| !p.geometry.material.double_sided)
                    {
                        if let Some(set) = pipelines(p) {
                            let masked = matches!(p.geometry.material.blend, Blend::Mask(_));
                            let outline = if masked {
                                &set.masked_outline
                            } else {
                                &set.outline
                            };
                            draw(&mut pass, p, outline);
                        }
                    }
                }
                for p in scene.primitives.iter().filter(|p| !opaque(p)) {
                    if let Some(set) = pipelines(p) {
                        draw(&mut pass, p, &set.blended);
                    }
                }
            }
        }
        let inked = content.is_some() && view.style == Style::Drawing;
        if inked {
            // The silhouette against the background is searched for only where the
            // outline pass cannot draw it (it widens the edge pass to the outline's
            // width): round two-sided surfaces and open shells.
            let silhouette_width = if content.is_some_and(|(scene, _)| scene.silhouette_by_edges) {
                crate::style::outline_width(view)
            } else {
                0.0
            };
            let fov_y = camera.as_ref().map_or(0.0, |c| c.fov_y);
            let params = edge_params(view, fov_y, silhouette_width);
            queue.write_buffer(&self.edge_params, 0, &params);
            // Lines are found only where the scene can be under any frame (and a
            // line's reach round it); elsewhere the image is the background as
            // drawn, copied (its alpha untouched: no surface lies there).
            let scissor = content
                .zip(camera.as_ref())
                .and_then(|((scene, _), camera)| {
                    camera.pixel_box(
                        &scene.reach_bounds,
                        view.width,
                        view.height,
                        edge_reach(view).max((silhouette_width + 0.5).ceil()) as u32 + 2,
                    )
                });
            let whole = (0, 0, view.width, view.height);
            let load = match scissor {
                Some(rect) if rect != whole => {
                    encoder.copy_texture_to_texture(
                        targets.colour.as_image_copy(),
                        targets.inked.as_image_copy(),
                        wgpu::Extent3d {
                            width: view.width,
                            height: view.height,
                            depth_or_array_layers: 1,
                        },
                    );
                    wgpu::LoadOp::Load
                }
                _ => wgpu::LoadOp::Clear(wgpu::Color::BLACK),
            };
            // Outside the box every pixel is background: cleared to 0, the rows there
            // read as near the silhouette, as they are, and as far from any
            // two-sided surface as the search reaches (1).
            fullscreen_pass(
                &mut encoder,
                "edge rows",
                &targets.rows_view,
                wgpu::LoadOp::Clear(wgpu::Color {
                    r: 0.0,
                    g: 1.0,
                    b: 0.0,
                    a: 0.0,
                }),
                scissor,
                &self.edge_pass.rows,
                &targets.rows_group,
            );
            fullscreen_pass(
                &mut encoder,
                "edges",
                &targets.inked_view,
                load,
                scissor,
                &self.edge_pass.pipeline,
                &targets.edge_group,
            );
        }
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: if inked {
                    &targets.inked
                } else {
                    &targets.colour
                },
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &targets.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(targets.padded_row),
                    rows_per_image: Some(view.height),
                },
            },
            wgpu::Extent3d {
                width: view.width,
                height: view.height,
                depth_or_array_layers: 1,
            },
        );
        queue.submit([encoder.finish()]);
        check(scope, "rendering")?;
        let image = self.read_back(targets)?;
        if let Ok(mut errors) = self.uncaptured.lock()
            && !errors.is_empty()
        {
            let message = errors.join("; ");
            errors.clear();
            return Err(RenderError::Gpu {
                during: "rendering",
                message,
            });
        }
        Ok(image)
    }

    /// Creates the target textures and readback buffer for one size.
    fn make_targets(&self, width: u32, height: u32) -> Targets {
        let device = &self.gpu.device;
        let samples = self.gpu.summary.samples;
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let texture = |label, format, samples, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let colour = texture(
            "colour",
            COLOUR_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let colour_view = colour.create_view(&wgpu::TextureViewDescriptor::default());
        // A target the edge pass reads, single-sampled, and the multisampled one it
        // is resolved from (none with one sample).
        let resolved = |label: &'static str, format| {
            let single = texture(
                label,
                format,
                1,
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            )
            .create_view(&wgpu::TextureViewDescriptor::default());
            let multi = (samples > 1).then(|| {
                texture(
                    label,
                    format,
                    samples,
                    wgpu::TextureUsages::RENDER_ATTACHMENT,
                )
                .create_view(&wgpu::TextureViewDescriptor::default())
            });
            (single, multi)
        };
        let (edges_view, msaa_edges) = resolved("edges", EDGE_FORMAT);
        let (creases_view, msaa_creases) = resolved("creases", CREASE_FORMAT);
        let inked = texture(
            "inked",
            COLOUR_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::COPY_DST,
        );
        let inked_view = inked.create_view(&wgpu::TextureViewDescriptor::default());
        let rows_view = texture(
            "edge rows",
            ROWS_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        )
        .create_view(&wgpu::TextureViewDescriptor::default());
        let view_entry = |binding, view| wgpu::BindGroupEntry {
            binding,
            resource: wgpu::BindingResource::TextureView(view),
        };
        let params_entry = || wgpu::BindGroupEntry {
            binding: 2,
            resource: self.edge_params.as_entire_binding(),
        };
        let rows_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("edge rows"),
            layout: &self.edge_pass.rows_layout,
            entries: &[
                view_entry(1, &edges_view),
                params_entry(),
                view_entry(4, &creases_view),
            ],
        });
        let edge_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("edges"),
            layout: &self.edge_pass.layout,
            entries: &[
                view_entry(0, &colour_view),
                view_entry(1, &edges_view),
                params_entry(),
                view_entry(3, &rows_view),
            ],
        });
        let msaa = (samples > 1).then(|| {
            texture(
                "colour msaa",
                COLOUR_FORMAT,
                samples,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
            .create_view(&wgpu::TextureViewDescriptor::default())
        });
        let depth = texture(
            "depth",
            DEPTH_FORMAT,
            samples,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        )
        .create_view(&wgpu::TextureViewDescriptor::default());
        let padded_row = (width * 4).div_ceil(ROW_ALIGNMENT) * ROW_ALIGNMENT;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Targets {
            width,
            height,
            colour_view,
            colour,
            msaa,
            msaa_edges,
            edges_view,
            msaa_creases,
            creases_view,
            inked,
            inked_view,
            edge_group,
            rows_view,
            rows_group,
            depth,
            readback,
            padded_row,
        }
    }

    /// Maps the readback buffer and copies its rows, dropping the row padding.
    fn read_back(&self, targets: &Targets) -> Result<Image, RenderError> {
        let slice = targets.readback.slice(..);
        let (sender, receiver) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |result| {
            // The receiver waits below; a send can only fail if it is gone.
            let _ = sender.send(result);
        });
        self.gpu
            .device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        receiver
            .recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let row = targets.width as usize * 4;
        let mut pixels = Vec::with_capacity(row * targets.height as usize);
        {
            let mapped = slice
                .get_mapped_range()
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            for y in 0..targets.height as usize {
                let start = y * targets.padded_row as usize;
                pixels.extend_from_slice(&mapped[start..start + row]);
            }
        }
        targets.readback.unmap();
        Image::from_rgba(targets.width, targets.height, pixels)
            .ok_or_else(|| RenderError::Readback("the image has the wrong size".to_owned()))
    }
}

/// The edge pass's uniform for `view`: the ink, the line's reach in pixels, the
/// thresholds of a depth jump (relative) and a fold (normal change), and the
/// width of the outline it draws against the background where the outline pass
/// cannot (round cards and open shells; 0 elsewhere, which spares the search); and
/// the crease lines' threshold, baseline and darkness, with the size on the surface
/// of a pixel at distance 1 times the image's height (from the field of view `fov_y`).
fn edge_params(view: &View, fov_y: f32, silhouette_width: f32) -> [u8; EDGE_PARAMS_SIZE as usize] {
    let looks = Looks::shipped();
    let creases = looks.crease_lines;
    let baseline = (view.height as f32 / creases.baseline_per_height)
        .round()
        .max(2.0);
    let [r, g, b] = looks.ink;
    let values = [
        r,
        g,
        b,
        1.0,
        edge_reach(view),
        looks.edge_lines.depth_jump,
        looks.edge_lines.fold,
        silhouette_width,
        creases.curvature_per_m,
        baseline,
        creases.darkness,
        2.0 * (fov_y / 2.0).tan(),
    ];
    let mut out = [0u8; EDGE_PARAMS_SIZE as usize];
    for (chunk, v) in out.chunks_exact_mut(4).zip(values) {
        chunk.copy_from_slice(&v.to_le_bytes());
    }
    out
}

/// How far in pixels an edge line reaches: one pixel per 384 of the image's shorter side.
fn edge_reach(view: &View) -> f32 {
    (view.width.min(view.height) as f32 / 384.0)
        .round()
        .max(1.0)
}

/// Turns the error an error scope caught into a [`RenderError`].
fn check(scope: wgpu::ErrorScopeGuard, during: &'static str) -> Result<(), RenderError> {
    match pollster::block_on(scope.pop()) {
        Some(e) => Err(RenderError::Gpu {
            during,
            message: e.to_string(),
        }),
        None => Ok(()),
    }
}

/// One full-screen triangle drawn by `pipeline` with `group` into `view` (cleared or
/// kept as `load` says), limited to `scissor` where given.
fn fullscreen_pass(
    encoder: &mut wgpu::CommandEncoder,
    label: &str,
    view: &wgpu::TextureView,
    load: wgpu::LoadOp<wgpu::Color>,
    scissor: Option<(u32, u32, u32, u32)>,
    pipeline: &wgpu::RenderPipeline,
    group: &wgpu::BindGroup,
) {
    let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load,
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    if let Some((x, y, w, h)) = scissor {
        pass.set_scissor_rect(x, y, w, h);
    }
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, group, &[]);
    pass.draw(0..3, 0..1);
}
