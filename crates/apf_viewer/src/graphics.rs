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
