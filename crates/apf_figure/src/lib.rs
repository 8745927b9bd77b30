//! `apf_figure`: publication figures of a scene, as self-contained SVG, with axes in metres, a
//! colorbar and a legend; rasterised to PNG with resvg. The CLI (`apf render`) and the viewer's
//! export share this code, so a scene renders identically in both.
//!
//! Every number drawn comes from `apf_core`; this crate only lays it out. It has no GUI, no I/O
//! and no clock.

pub mod clip;
pub mod colormap;
pub mod decimate;
mod family;
mod layout;
#[cfg(feature = "png")]
mod raster;
mod ticks;

pub use family::{MAX_MEMBERS, PathFamily};
pub use layout::{Figure, figure_svg};
#[cfg(feature = "png")]
pub use raster::svg_to_png;

use apf_core::SceneError;

/// The DejaVu Sans font (Bitstream Vera licence, `assets/fonts/LICENSE-DejaVu.txt`), used for
/// every label, so that PNGs look the same on every machine.
pub const FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

/// Which layers a figure draws. Obstacles, attractors, the goal and the start are always drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layers {
    /// The U_t heatmap, with its colorbar.
    pub heatmap: bool,
    /// Isolines of U_t.
    pub isolines: bool,
    /// Gradient streamlines.
    pub streamlines: bool,
    /// The robot paths (unicycle, and the holonomic point as a thinner line).
    pub path: bool,
    /// The critical points.
    pub critical: bool,
}

impl Default for Layers {
    fn default() -> Self {
        Self {
            heatmap: true,
            isolines: true,
            streamlines: true,
            path: true,
            critical: true,
        }
    }
}

/// The names accepted by [`Layers::parse`].
pub const LAYER_NAMES: [&str; 5] = ["heatmap", "isolines", "streamlines", "path", "critical"];

impl Layers {
    /// Parses a comma-separated list such as `heatmap,isolines,path`.
    pub fn parse(list: &str) -> Result<Self, FigureError> {
        let mut layers = Self {
            heatmap: false,
            isolines: false,
            streamlines: false,
            path: false,
            critical: false,
        };
        for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
            match name {
                "heatmap" => layers.heatmap = true,
                "isolines" => layers.isolines = true,
                "streamlines" => layers.streamlines = true,
                "path" => layers.path = true,
                "critical" => layers.critical = true,
                other => return Err(FigureError::UnknownLayer(other.to_owned())),
            }
        }
        Ok(layers)
    }
}

/// Why a figure cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FigureError {
    /// The scene is invalid.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// `--layers` names an unknown layer.
    #[error(
        "--layers: unknown layer `{0}`; the layers are heatmap, isolines, streamlines, path, critical"
    )]
    UnknownLayer(String),
    /// The size is out of range.
    #[error("--size: {0}")]
    BadSize(String),
    /// Rasterisation failed.
    #[error("rendering the PNG failed: {0}")]
    Render(String),
    /// The family of paths cannot be built (bad parameter path, range, count or member).
    #[error("{}", sweep_message(.0))]
    Sweep(apf_core::sweep::SweepError),
    /// The family asks for more paths than a figure draws.
    #[error("--count: a figure draws at most {MAX_MEMBERS} paths, got {0}")]
    TooManyPaths(usize),
}

/// `apf render` names the parameter path `--sweep`.
fn sweep_message(error: &apf_core::sweep::SweepError) -> String {
    match error {
        apf_core::sweep::SweepError::BadPath { path, problem } => {
            format!("--sweep {path}: {problem}")
        }
        other => other.to_string(),
    }
}

/// Parses `WxH`, e.g. `1600x1200`; each side between 200 and 8000 pixels, at most
/// [`MAX_FIGURE_PIXELS`] in all.
pub fn parse_size(text: &str) -> Result<(u32, u32), FigureError> {
    let bad = || FigureError::BadSize(format!("`{text}` is not WIDTHxHEIGHT, e.g. 1600x1200"));
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    );
    if !(200..=8000).contains(&w) || !(200..=8000).contains(&h) {
        return Err(FigureError::BadSize(format!(
            "each side must be between 200 and 8000 pixels, got {w}x{h}"
        )));
    }
    if u64::from(w) * u64::from(h) > MAX_FIGURE_PIXELS {
        return Err(FigureError::BadSize(format!(
            "at most {MAX_FIGURE_PIXELS} pixels (e.g. 4000x4000) are drawn, got {w}x{h} = {}",
            u64::from(w) * u64::from(h)
        )));
    }
    Ok((w, h))
}

/// The most pixels a figure may have: a 4000 × 4000 PNG takes about 1.3 s and 200 MB.
pub const MAX_FIGURE_PIXELS: u64 = 16_000_000;
