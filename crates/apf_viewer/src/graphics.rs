//! Which graphics backend draws the app, in words for the help window.

/// "wgpu on WebGL2 (adapter name)" and the like, from the adapter wgpu chose.
pub fn describe(info: &eframe::wgpu::AdapterInfo) -> String {
    use eframe::wgpu::Backend;
    let backend = match info.backend {
        Backend::Gl if cfg!(target_arch = "wasm32") => "WebGL2",
        Backend::Gl => "OpenGL",
        Backend::BrowserWebGpu => "WebGPU",
        Backend::Vulkan => "Vulkan",
        Backend::Metal => "Metal",
        Backend::Dx12 => "Direct3D 12",
        Backend::Noop => "no GPU",
    };
    if info.name.is_empty() {
        format!("wgpu on {backend}")
    } else {
        format!("wgpu on {backend} ({})", info.name)
    }
}

/// Whether the adapter is a software rasteriser (SwiftShader, llvmpipe, lavapipe, WARP): its
/// cost follows the pixels filled, so the canvas's GPU passes render at a lower resolution there.
pub fn is_software(info: &eframe::wgpu::AdapterInfo) -> bool {
    let name = info.name.to_lowercase();
    info.device_type == eframe::wgpu::DeviceType::Cpu
        || [
            "swiftshader",
            "llvmpipe",
            "lavapipe",
            "softpipe",
            "basic render",
        ]
        .iter()
        .any(|soft| name.contains(soft))
}

/// The fraction of the canvas's resolution the GPU passes render at on a software rasteriser.
pub const SOFTWARE_RESOLUTION: f32 = 0.5;
