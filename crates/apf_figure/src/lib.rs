//! `apf_figure`: publication figures of a scene, as self-contained SVG, with axes in metres, a
//! colorbar and a legend; rasterised to PNG with resvg. The CLI (`apf render`) and the viewer's
//! export share this code, so a scene renders identically in both.
//!
//! Besides the 2D scene figure ([`figure_svg`]) it draws the scene's surface U_t seen from a
//! camera ([`surface_svg`], `apf render --view 3d`), line plots ([`line_plot_svg`]) and every
//! figure of the paper that is made of data ([`paper`], `apf figure`).
//!
//! Every number drawn comes from `apf_core`; this crate only lays it out. It has no GUI, no I/O
//! and no clock. [`style`] is the one table of how each symbol is drawn and named, which the
//! viewer's canvas draws from too; the heatmap's colour scale is the caller's choice
//! ([`HeatmapScale`]), so that an export shows the canvas's colours.

mod axes3d;
pub mod camera;
pub mod clip;
pub mod colormap;
pub mod decimate;
mod family;
mod file;
pub mod height_ray;
mod layout;
pub mod line_plot;
mod overlay;
pub mod paper;
#[cfg(feature = "png")]
mod raster;
mod scene_marks;
pub mod style;
pub mod surface;
mod surface_figure;
mod symbols;
pub mod ticks;

pub use camera::Camera;
pub use family::{MAX_MEMBERS, PathFamily};
pub use file::{FigureFile, FigureFormat};
pub use layout::{Figure, HeatmapScale, colorbar_title, figure_svg};
pub use line_plot::{LinePlot, line_plot_svg};
#[cfg(feature = "png")]
pub use raster::svg_to_png;
pub use surface::SurfaceClip;
pub use surface_figure::{SurfaceFigure, surface_svg};

use apf_core::SceneError;

/// The DejaVu Sans font (Bitstream Vera licence, `assets/fonts/LICENSE-DejaVu.txt`), used for
/// every label, so that PNGs look the same on every machine.
#[cfg(feature = "png")]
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
        Self::all(true)
    }
}

/// A layer's flag in [`Layers`].
type Flag = fn(&mut Layers) -> &mut bool;

/// Each layer's name in `--layers` and its flag: the one place the names are spelled.
const LAYER_FLAGS: [(&str, Flag); 5] = [
    ("heatmap", |l| &mut l.heatmap),
    ("isolines", |l| &mut l.isolines),
    ("streamlines", |l| &mut l.streamlines),
    ("path", |l| &mut l.path),
    ("critical", |l| &mut l.critical),
];

/// The names accepted by [`Layers::parse`], in drawing order.
pub const LAYER_NAMES: [&str; LAYER_FLAGS.len()] = {
    let mut names = [""; LAYER_FLAGS.len()];
    let mut i = 0;
    while i < names.len() {
        names[i] = LAYER_FLAGS[i].0;
        i += 1;
    }
    names
};

impl Layers {
    /// Every layer on, or every layer off.
    pub fn all(on: bool) -> Self {
        Self {
            heatmap: on,
            isolines: on,
            streamlines: on,
            path: on,
            critical: on,
        }
    }

    /// Parses a comma-separated list such as `heatmap,isolines,path`.
    pub fn parse(list: &str) -> Result<Self, FigureError> {
        let mut layers = Self::all(false);
        for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
            let (_, flag) = LAYER_FLAGS
                .iter()
                .find(|(known, _)| *known == name)
                .ok_or_else(|| FigureError::UnknownLayer(name.to_owned()))?;
            *flag(&mut layers) = true;
        }
        Ok(layers)
    }

    /// The names of the layers that are on, in drawing order: what [`Layers::parse`] reads back.
    pub fn names(&self) -> Vec<&'static str> {
        let mut copy = *self;
        LAYER_FLAGS
            .iter()
            .filter(|(_, flag)| *flag(&mut copy))
            .map(|(name, _)| *name)
            .collect()
    }
}

/// Why a figure cannot be made.
///
/// The messages name the figure's own fields (`layers`, `size`, `count`), never a caller's
/// option: `apf render` puts its flags in front of [`FigureError::problem`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FigureError {
    /// The scene is invalid.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// The list of layers names an unknown layer.
    #[error("layers: {}", unknown_layer(.0))]
    UnknownLayer(String),
    /// The size is out of range.
    #[error("size: {0}")]
    BadSize(String),
    /// Rasterisation or PNG encoding failed.
    #[error("rendering the PNG failed: {0}")]
    Render(String),
    /// The family of paths cannot be built (bad parameter path, range, count or member).
    #[error(transparent)]
    Sweep(apf_core::sweep::SweepError),
    /// The family asks for more paths than a figure draws.
    #[error("count: {}", too_many_paths(*.0))]
    TooManyPaths(usize),
    /// A surface figure's view is out of range: `field` is `azimuth`, `elevation` or `clip`.
    #[error("{field}: {problem}")]
    BadView {
        /// The option of the view that is wrong.
        field: &'static str,
        /// What is wrong with it.
        problem: String,
    },
    /// No figure of the paper has this ID.
    #[error("figure: {}", unknown_figure(.0))]
    UnknownFigure(String),
}

impl FigureError {
    /// Whether the error is about what was asked for (the scene, the layers, the size, the
    /// family of paths), so that the caller should change its input; `false` when drawing the
    /// asked figure failed ([`FigureError::Render`]: rasterising or encoding the PNG), which no
    /// input is meant to cause. `apf render` exits with 2 for the first kind and 1 for the second.
    pub fn is_input_error(&self) -> bool {
        match self {
            Self::Scene(_)
            | Self::UnknownLayer(_)
            | Self::BadSize(_)
            | Self::Sweep(_)
            | Self::TooManyPaths(_)
            | Self::BadView { .. }
            | Self::UnknownFigure(_) => true,
            Self::Render(_) => false,
        }
    }

    /// What is wrong, without the name of the field it is about: the message after `layers: `,
    /// `size: ` or `count: `; for [`FigureError::Sweep`], [`SweepError::problem`]; otherwise
    /// the whole message.
    ///
    /// [`SweepError::problem`]: apf_core::sweep::SweepError::problem
    pub fn problem(&self) -> String {
        match self {
            Self::UnknownLayer(name) => unknown_layer(name),
            Self::BadSize(problem) => problem.clone(),
            Self::TooManyPaths(count) => too_many_paths(*count),
            Self::BadView { problem, .. } => problem.clone(),
            Self::UnknownFigure(id) => unknown_figure(id),
            Self::Sweep(error) => error.problem(),
            Self::Scene(_) | Self::Render(_) => self.to_string(),
        }
    }
}

fn unknown_layer(name: &str) -> String {
    format!(
        "unknown layer `{name}`; the layers are {}",
        LAYER_NAMES.join(", ")
    )
}

fn unknown_figure(id: &str) -> String {
    format!(
        "unknown figure `{id}`; the figures are {}",
        paper::FIGURES
            .iter()
            .map(|f| f.id)
            .collect::<Vec<_>>()
            .join(", ")
    )
}

fn too_many_paths(count: usize) -> String {
    format!("must be between 1 and {MAX_MEMBERS} (the paths a figure draws), got {count}")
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layer_names_parse_back() {
        assert_eq!(Layers::parse(&LAYER_NAMES.join(",")), Ok(Layers::default()));
        assert_eq!(Layers::parse(""), Ok(Layers::all(false)));
        let some = Layers::parse(" path , heatmap ").expect("known");
        assert_eq!(
            some,
            Layers {
                heatmap: true,
                path: true,
                ..Layers::all(false)
            }
        );
        assert_eq!(some.names(), ["heatmap", "path"]);
        assert_eq!(Layers::parse(&some.names().join(",")), Ok(some));
    }

    #[test]
    fn only_a_failed_rendering_is_not_about_the_input() {
        let sweep = apf_core::sweep::sweep_values(0.0, 1.0, 0).expect_err("no runs");
        let scene = apf_core::Scene::from_json("{}").expect_err("no goal");
        let input = [
            FigureError::Scene(scene),
            FigureError::UnknownLayer("colour".to_owned()),
            FigureError::BadSize("`x` is not WIDTHxHEIGHT".to_owned()),
            FigureError::Sweep(sweep),
            FigureError::TooManyPaths(500),
        ];
        for error in &input {
            assert!(error.is_input_error(), "{error}");
        }
        assert!(!FigureError::Render("empty image".to_owned()).is_input_error());
    }

    #[test]
    fn messages_name_the_fields_not_a_callers_flags() {
        let layer = Layers::parse("heatmap,colour").expect_err("unknown");
        assert_eq!(
            layer.to_string(),
            "layers: unknown layer `colour`; the layers are heatmap, isolines, streamlines, path, critical"
        );
        assert_eq!(layer.to_string(), format!("layers: {}", layer.problem()));
        let size = parse_size("8000x8000").expect_err("too many pixels");
        assert_eq!(
            size.to_string(),
            "size: at most 16000000 pixels (e.g. 4000x4000) are drawn, got 8000x8000 = 64000000"
        );
        let paths = FigureError::TooManyPaths(500);
        assert_eq!(
            paths.to_string(),
            format!(
                "count: must be between 1 and {MAX_MEMBERS} (the paths a figure draws), got 500"
            )
        );
        let scene = apf_core::Scene::paper_default();
        let path = PathFamily::simulate(
            &scene,
            "robot.strat.1",
            0.0,
            1.0,
            2,
            apf_core::sim::Model::Point,
        )
        .expect_err("bad path");
        assert_eq!(
            path.to_string(),
            "parameter robot.strat.1: `robot` has no field `strat`"
        );
        assert_eq!(path.problem(), "`robot` has no field `strat`");
        for error in [layer, size, paths, path] {
            assert!(!error.to_string().contains("--"), "{error}");
        }
    }
}
