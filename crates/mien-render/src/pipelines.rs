//! The render pipelines: for each morph path (GPU-summed or CPU-applied), the
//! surface pass (one-sided, two-sided, blended) and the drawing style's outline.

use crate::backend::{COLOUR_FORMAT, CREASE_FORMAT, DEPTH_FORMAT, EDGE_FORMAT};
use crate::style::GLOBALS_SIZE;

/// The face shader without its morph step.
const FACE_WGSL: &str = include_str!("shaders/face.wgsl");
/// The morph step that sums deltas from storage buffers.
const MORPH_GPU_WGSL: &str = include_str!("shaders/morph_gpu.wgsl");
/// The morph step for vertices the CPU has already morphed.
const MORPH_CPU_WGSL: &str = include_str!("shaders/morph_cpu.wgsl");
/// The drawing style's edge-line pass.
const EDGES_WGSL: &str = include_str!("shaders/edges.wgsl");

/// The size of the edge pass's uniform in bytes.
pub(crate) const EDGE_PARAMS_SIZE: u64 = 48;

/// The size of a primitive's material uniform in bytes.
pub(crate) const MATERIAL_SIZE: u64 = 48;
/// The stride of a vertex: position and normal (three floats each), texture
/// coordinates (two), colour (four) and the rest shape's normal (three).
pub(crate) const VERTEX_STRIDE: u64 = 60;

/// Where a primitive's morph targets are applied.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MorphPath {
    /// Summed in the vertex shader from storage buffers, only the non-zero weights.
    Gpu,
    /// Applied on the CPU and uploaded as the vertex buffer, for adapters
    /// without storage buffers in the vertex stage.
    Cpu,
}

/// What a surface's shader samples, fixed per pipeline (its override constants).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub(crate) struct Shading {
    /// A base colour texture.
    pub textured: bool,
    /// A normal map with a non-zero scale.
    pub normal_mapped: bool,
    /// Drawn without lighting (`KHR_materials_unlit`).
    pub unlit: bool,
}

/// The pipelines of one morph path, style and [`Shading`].
pub(crate) struct Pipelines {
    /// Opaque, back faces culled.
    pub one_sided: wgpu::RenderPipeline,
    /// Opaque, both faces drawn.
    pub two_sided: wgpu::RenderPipeline,
    /// Masked (glTF `MASK`), back faces culled: the only surfaces that discard.
    pub masked_one_sided: wgpu::RenderPipeline,
    /// Masked, both faces drawn.
    pub masked_two_sided: wgpu::RenderPipeline,
    /// Alpha-blended, both faces, no depth writes.
    pub blended: wgpu::RenderPipeline,
    /// The drawing style's outline: back faces pushed out, in ink.
    pub outline: wgpu::RenderPipeline,
    /// The outline of a masked surface, hidden where the surface is.
    pub masked_outline: wgpu::RenderPipeline,
}

/// The layout of group 0: the globals.
pub(crate) fn globals_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("globals"),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: wgpu::BufferSize::new(GLOBALS_SIZE as u64),
            },
            count: None,
        }],
    })
}

/// The layout of group 1 on `path`: the material, its base colour texture and
/// sampler, its normal map and sampler (and, on the GPU path, the deltas and the
/// active-target list).
pub(crate) fn primitive_layout(device: &wgpu::Device, path: MorphPath) -> wgpu::BindGroupLayout {
    let storage = |binding| wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only: true },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    };
    let mut entries = vec![wgpu::BindGroupLayoutEntry {
        binding: 0,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: wgpu::BufferSize::new(MATERIAL_SIZE),
        },
        count: None,
    }];
    // The base colour (3, 4) and normal map (5, 6): a texture and its sampler each.
    for binding in [3, 5] {
        entries.extend([
            wgpu::BindGroupLayoutEntry {
                binding,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: binding + 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
        ]);
    }
    if path == MorphPath::Gpu {
        entries.extend([storage(1), storage(2)]);
    }
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("primitive"),
        entries: &entries,
    })
}

impl Pipelines {
    /// Builds the pipelines of `path` for `samples` MSAA samples and `shading`;
    /// with `edges` (the drawing style) they draw its tones and also write the
    /// edge target.
    pub fn new(
        device: &wgpu::Device,
        globals: &wgpu::BindGroupLayout,
        primitive_layout: &wgpu::BindGroupLayout,
        path: MorphPath,
        samples: u32,
        edges: bool,
        shading: Shading,
    ) -> Pipelines {
        let flag = |on: bool| if on { 1.0 } else { 0.0 };
        let constants = [
            ("DRAWING", flag(edges)),
            ("TEXTURED", flag(shading.textured)),
            ("NORMAL_MAPPED", flag(shading.normal_mapped)),
            ("UNLIT", flag(shading.unlit)),
        ];
        let options = wgpu::PipelineCompilationOptions {
            constants: &constants,
            ..wgpu::PipelineCompilationOptions::default()
        };
        let morph = match path {
            MorphPath::Gpu => MORPH_GPU_WGSL,
            MorphPath::Cpu => MORPH_CPU_WGSL,
        };
        let source = format!("{FACE_WGSL}\n{morph}");
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("face"),
            source: wgpu::ShaderSource::Wgsl(source.into()),
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("face"),
            bind_group_layouts: &[Some(globals), Some(primitive_layout)],
            immediate_size: 0,
        });
        let attributes = [
            wgpu::VertexAttribute {
                format: wgpu::VertexFormat::Float32x3,
                offset: 0,
                shader_location: 0,
            },
            wgpu::VertexAttribute {
                format: wgpu::VertexFormat::Float32x3,
                offset: 12,
                shader_location: 1,
            },
            wgpu::VertexAttribute {
                format: wgpu::VertexFormat::Float32x2,
                offset: 24,
                shader_location: 2,
            },
            wgpu::VertexAttribute {
                format: wgpu::VertexFormat::Float32x4,
                offset: 32,
                shader_location: 3,
            },
            wgpu::VertexAttribute {
                format: wgpu::VertexFormat::Float32x3,
                offset: 48,
                shader_location: 4,
            },
        ];
        let buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: VERTEX_STRIDE,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &attributes,
        })];
        // The drawing's targets for the edge pass, written by surfaces (not outlines).
        let edge_target = |format, writes: bool| {
            Some(wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: if writes {
                    wgpu::ColorWrites::ALL
                } else {
                    wgpu::ColorWrites::empty()
                },
            })
        };
        let targets = |blend: Option<wgpu::BlendState>, writes_edges| {
            [
                Some(wgpu::ColorTargetState {
                    format: COLOUR_FORMAT,
                    blend,
                    // With edges, the colour's alpha is the pixel's share of
                    // background (the surfaces write 0): a blended surface keeps it.
                    write_mask: if edges && blend.is_some() {
                        wgpu::ColorWrites::COLOR
                    } else {
                        wgpu::ColorWrites::ALL
                    },
                }),
                edge_target(EDGE_FORMAT, writes_edges),
                edge_target(CREASE_FORMAT, writes_edges),
            ]
        };
        let (surface, masked, outline, masked_outline) = if edges {
            (
                "fs_surface_edges",
                "fs_surface_edges_masked",
                "fs_outline_edges",
                "fs_outline_edges_masked",
            )
        } else {
            (
                "fs_surface",
                "fs_surface_masked",
                "fs_outline",
                "fs_outline_masked",
            )
        };
        let make = |label: &str,
                    vertex: &str,
                    fragment: &str,
                    cull: Option<wgpu::Face>,
                    blend: Option<wgpu::BlendState>,
                    depth_write: bool,
                    writes_edges: bool| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some(vertex),
                    compilation_options: options.clone(),
                    buffers: &buffers,
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    strip_index_format: None,
                    front_face: wgpu::FrontFace::Ccw,
                    cull_mode: cull,
                    unclipped_depth: false,
                    polygon_mode: wgpu::PolygonMode::Fill,
                    conservative: false,
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(depth_write),
                    depth_compare: Some(wgpu::CompareFunction::LessEqual),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: samples,
                    mask: !0,
                    alpha_to_coverage_enabled: false,
                },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(fragment),
                    compilation_options: options.clone(),
                    targets: &targets(blend, writes_edges)[..if edges { 3 } else { 1 }],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        Pipelines {
            one_sided: make(
                "one-sided",
                "vs_surface",
                surface,
                Some(wgpu::Face::Back),
                None,
                true,
                true,
            ),
            two_sided: make("two-sided", "vs_surface", surface, None, None, true, true),
            masked_one_sided: make(
                "masked one-sided",
                "vs_surface",
                masked,
                Some(wgpu::Face::Back),
                None,
                true,
                true,
            ),
            masked_two_sided: make(
                "masked two-sided",
                "vs_surface",
                masked,
                None,
                None,
                true,
                true,
            ),
            // Its alpha blends; it writes no edges (whatever lies under it keeps them).
            blended: make(
                "blended",
                "vs_surface",
                "fs_surface",
                None,
                Some(wgpu::BlendState::ALPHA_BLENDING),
                false,
                false,
            ),
            outline: make(
                "outline",
                "vs_outline",
                outline,
                Some(wgpu::Face::Front),
                None,
                true,
                false,
            ),
            masked_outline: make(
                "masked outline",
                "vs_outline",
                masked_outline,
                Some(wgpu::Face::Front),
                None,
                true,
                false,
            ),
        }
    }
}

/// The drawing style's edge pass: reads the resolved colour and edge targets,
/// writes the colour with ink along material changes, folds and depth jumps.
pub(crate) struct EdgePass {
    /// The layout of its one bind group.
    pub layout: wgpu::BindGroupLayout,
    /// The full-screen pipeline.
    pub pipeline: wgpu::RenderPipeline,
    /// The layout of the rows pass's bind group (the edge target, the parameters and
    /// the crease target).
    pub rows_layout: wgpu::BindGroupLayout,
    /// The rows pass: the silhouette test along each row, into [`ROWS_FORMAT`].
    pub rows: wgpu::RenderPipeline,
}

/// The rows pass's target: 1 where a row's reach is all surface (r), how far the
/// nearest surface along the row is (g), and how deep in a valley across the row
/// (b) and the column (a) the pixel lies.
pub(crate) const ROWS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

impl EdgePass {
    /// Builds the edge pass.
    pub fn new(device: &wgpu::Device) -> EdgePass {
        let texture = |binding| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: false },
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        };
        let params = wgpu::BindGroupLayoutEntry {
            binding: 2,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: wgpu::BufferSize::new(EDGE_PARAMS_SIZE),
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("edges"),
            entries: &[texture(0), texture(1), params, texture(3)],
        });
        let rows_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("edge rows"),
            entries: &[texture(1), params, texture(4)],
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("edges"),
            source: wgpu::ShaderSource::Wgsl(EDGES_WGSL.into()),
        });
        let build = |label, layout: &wgpu::BindGroupLayout, entry_point, format| {
            let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(label),
                bind_group_layouts: &[Some(layout)],
                immediate_size: 0,
            });
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_fullscreen"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: &[],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(entry_point),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let pipeline = build("edges", &layout, "fs_edges", COLOUR_FORMAT);
        let rows = build("edge rows", &rows_layout, "fs_rows", ROWS_FORMAT);
        EdgePass {
            layout,
            pipeline,
            rows_layout,
            rows,
        }
    }
}
