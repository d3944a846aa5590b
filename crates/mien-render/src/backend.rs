//! Choosing the graphics backend and adapter, and asking it for only what the
//! renderer uses: storage buffers in the vertex stage for GPU morphing (where
//! the adapter has them) and the image sizes the adapter allows.

use std::fmt;
use std::str::FromStr;

use crate::RenderError;

/// The environment variable that chooses the backend: `auto`, `gl`, `vulkan`, `metal` or `dx12`.
pub const BACKEND_ENV: &str = "MIEN_RENDER_BACKEND";

/// The storage buffers GPU morphing binds in the vertex stage: deltas and the active list.
const MORPH_STORAGE_BUFFERS: u32 = 2;

/// Which graphics API the renderer runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Backend {
    /// The platform's native API (Vulkan, Metal, DX12) where an adapter answers, else OpenGL.
    #[default]
    Auto,
    /// OpenGL / GLES through EGL (on a machine without a GPU: Mesa's llvmpipe).
    Gl,
    /// Vulkan (on a machine without a GPU: Mesa's lavapipe).
    Vulkan,
    /// Metal.
    Metal,
    /// Direct3D 12.
    Dx12,
}

impl Backend {
    /// The backend named by `MIEN_RENDER_BACKEND`, or `default` when it is unset.
    pub fn from_env_or(default: Backend) -> Result<Backend, RenderError> {
        match std::env::var(BACKEND_ENV) {
            Ok(name) if !name.trim().is_empty() => name.trim().parse(),
            _ => Ok(default),
        }
    }

    /// The backend's name, as `MIEN_RENDER_BACKEND` takes it.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Auto => "auto",
            Backend::Gl => "gl",
            Backend::Vulkan => "vulkan",
            Backend::Metal => "metal",
            Backend::Dx12 => "dx12",
        }
    }

    /// The wgpu backend sets to try, in order.
    fn attempts(self) -> Vec<wgpu::Backends> {
        match self {
            Backend::Auto => vec![wgpu::Backends::PRIMARY, wgpu::Backends::GL],
            Backend::Gl => vec![wgpu::Backends::GL],
            Backend::Vulkan => vec![wgpu::Backends::VULKAN],
            Backend::Metal => vec![wgpu::Backends::METAL],
            Backend::Dx12 => vec![wgpu::Backends::DX12],
        }
    }
}

impl fmt::Display for Backend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Backend {
    type Err = RenderError;

    fn from_str(s: &str) -> Result<Backend, RenderError> {
        match s.to_ascii_lowercase().as_str() {
            "auto" => Ok(Backend::Auto),
            "gl" | "gles" | "opengl" => Ok(Backend::Gl),
            "vulkan" | "vk" => Ok(Backend::Vulkan),
            "metal" => Ok(Backend::Metal),
            "dx12" | "d3d12" => Ok(Backend::Dx12),
            _ => Err(RenderError::UnknownBackend(s.to_owned())),
        }
    }
}

/// What the renderer learnt about its adapter.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AdapterSummary {
    /// The adapter's name (`llvmpipe (LLVM 15.0.6, 256 bits)`, a GPU's model).
    pub name: String,
    /// The backend it runs on (`Gl`, `Vulkan`, …).
    pub backend: String,
    /// The driver and its version, where the adapter says.
    pub driver: String,
    /// Whether it is a software rasteriser.
    pub software: bool,
    /// Whether morph targets can be applied on the GPU (storage buffers in the vertex stage).
    pub gpu_morph: bool,
    /// The largest storage buffer binding the device was given, in bytes (0 without GPU morphing).
    pub max_storage_binding: u64,
    /// The largest image side.
    pub max_side: u32,
    /// The MSAA sample count used.
    pub samples: u32,
}

/// A device and queue with what the renderer knows about them.
pub(crate) struct Gpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub summary: AdapterSummary,
}

/// The colour format of the offscreen target: sRGB, so the shader works in linear light.
pub(crate) const COLOUR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The format of the drawing style's edge target: normal x and y, distance, material.
pub(crate) const EDGE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;
/// The format of the drawing style's crease target: how far the expression turned
/// the normal from the rest shape's, along the image's right and up.
pub(crate) const CREASE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rg16Float;
/// The depth format.
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// Opens a device on the first adapter `backend` finds; `samples` is the MSAA
/// count wanted (lowered to 1 where the adapter lacks it).
pub(crate) fn open(backend: Backend, samples: u32) -> Result<Gpu, RenderError> {
    let mut tried = Vec::new();
    for backends in backend.attempts() {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = backends;
        desc.flags = wgpu::InstanceFlags::empty();
        let instance = wgpu::Instance::new(desc);
        let options = wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: None,
            apply_limit_buckets: false,
        };
        match pollster::block_on(instance.request_adapter(&options)) {
            Ok(adapter) => return open_adapter(&adapter, samples),
            Err(_) => tried.push(format!("{backends:?}")),
        }
    }
    Err(RenderError::NoAdapter {
        backends: format!("backend {backend} (tried {})", tried.join(", ")),
    })
}

/// Asks `adapter` for a device with only the limits the renderer needs.
fn open_adapter(adapter: &wgpu::Adapter, samples: u32) -> Result<Gpu, RenderError> {
    let info = adapter.get_info();
    let available = adapter.limits();
    let downlevel = adapter.get_downlevel_capabilities();
    let gpu_morph = downlevel
        .flags
        .contains(wgpu::DownlevelFlags::VERTEX_STORAGE)
        && available.max_storage_buffers_per_shader_stage >= MORPH_STORAGE_BUFFERS
        && available.max_storage_buffer_binding_size >= 1 << 16;
    let mut limits = wgpu::Limits::downlevel_webgl2_defaults()
        .using_resolution(available.clone())
        .using_alignment(available.clone());
    limits.max_buffer_size = available.max_buffer_size;
    if gpu_morph {
        limits.max_storage_buffers_per_shader_stage = MORPH_STORAGE_BUFFERS;
        limits.max_storage_buffer_binding_size = available.max_storage_buffer_binding_size;
    }
    let supports = |format: wgpu::TextureFormat, n: u32| {
        adapter
            .get_texture_format_features(format)
            .flags
            .sample_count_supported(n)
    };
    let samples = if samples > 1
        && supports(COLOUR_FORMAT, samples)
        && supports(EDGE_FORMAT, samples)
        && supports(CREASE_FORMAT, samples)
        && supports(DEPTH_FORMAT, samples)
    {
        samples
    } else {
        1
    };
    let descriptor = wgpu::DeviceDescriptor {
        label: Some("mien-render"),
        required_features: wgpu::Features::empty(),
        required_limits: limits.clone(),
        experimental_features: wgpu::ExperimentalFeatures::disabled(),
        memory_hints: wgpu::MemoryHints::Performance,
        trace: wgpu::Trace::Off,
    };
    let (device, queue) = pollster::block_on(adapter.request_device(&descriptor)).map_err(|e| {
        RenderError::Device {
            adapter: info.name.clone(),
            reason: e.to_string(),
        }
    })?;
    let driver = if info.driver_info.is_empty() {
        info.driver.clone()
    } else {
        format!("{} {}", info.driver, info.driver_info)
            .trim()
            .to_owned()
    };
    Ok(Gpu {
        device,
        queue,
        summary: AdapterSummary {
            name: info.name.clone(),
            backend: format!("{:?}", info.backend),
            driver,
            software: info.device_type == wgpu::DeviceType::Cpu,
            gpu_morph,
            max_storage_binding: if gpu_morph {
                limits.max_storage_buffer_binding_size
            } else {
                0
            },
            max_side: limits.max_texture_dimension_2d,
            samples,
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backend_names_parse() {
        for b in [
            Backend::Auto,
            Backend::Gl,
            Backend::Vulkan,
            Backend::Metal,
            Backend::Dx12,
        ] {
            assert_eq!(b.name().parse::<Backend>().unwrap(), b);
        }
        assert!(matches!(
            "glide".parse::<Backend>(),
            Err(RenderError::UnknownBackend(_))
        ));
    }
}
