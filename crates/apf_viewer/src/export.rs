//! What the viewer exports: the figure of the scene (SVG or PNG, built by `apf_figure`, the same
//! code as `apf render`), the path of the current run and the rows of a sweep (CSV, formatted by
//! `apf_core`). This module only picks the options and the file names; `platform::download`
//! delivers the bytes.

use apf_core::Scene;

use crate::error::ViewerError;

/// The file format of a figure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FigureFormat {
    /// A self-contained SVG document.
    Svg,
    /// A PNG rasterised by resvg with the bundled font.
    Png,
}

impl FigureFormat {
    /// Parses `svg` or `png` (the test hook's argument).
    pub fn parse(name: &str) -> Result<Self, ViewerError> {
        match name {
            "svg" => Ok(Self::Svg),
            "png" => Ok(Self::Png),
            other => Err(ViewerError::Export(format!(
                "format `{}` is not svg or png",
                apf_core::text::sanitize(other, 40)
            ))),
        }
    }
}

/// A file ready to download.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExportFile {
    /// The suggested file name.
    pub name: &'static str,
    /// Its MIME type.
    pub mime: &'static str,
    /// Its content.
    pub bytes: Vec<u8>,
}

/// The figure options for a scene with these figure `layers` (see
/// [`crate::canvas::layers::Layers::figure_layers`]), at `size` pixels, with a sweep's family:
/// `apf render` with the same `--layers`, `--size WxH` and `--sweep` makes the same figure,
/// byte for byte.
pub fn figure_options(
    layers: apf_figure::Layers,
    size: [u32; 2],
    family: Option<apf_figure::PathFamily>,
) -> apf_figure::Figure {
    apf_figure::Figure {
        width: size[0],
        height: size[1],
        layers,
        family,
        ..apf_figure::Figure::default()
    }
}

/// The figure of `scene` as a file, with a sweep's family if given.
pub fn figure(
    scene: &Scene,
    layers: apf_figure::Layers,
    size: [u32; 2],
    family: Option<apf_figure::PathFamily>,
    format: FigureFormat,
) -> Result<ExportFile, ViewerError> {
    let svg = apf_figure::figure_svg(scene, &figure_options(layers, size, family))?;
    Ok(match format {
        FigureFormat::Svg => ExportFile {
            name: "apf-figure.svg",
            mime: "image/svg+xml",
            bytes: svg.into_bytes(),
        },
        FigureFormat::Png => ExportFile {
            name: "apf-figure.png",
            mime: "image/png",
            bytes: apf_figure::svg_to_png(&svg)?,
        },
    })
}

/// The path of a run as CSV (`t,x,y,theta,v,omega`, the format of `apf simulate --csv`).
pub fn path_csv(run: &apf_core::sim::Simulation) -> ExportFile {
    ExportFile {
        name: "apf-path.csv",
        mime: "text/csv",
        bytes: run.to_csv().into_bytes(),
    }
}

/// The rows of a sweep as CSV (the format of `apf sweep --out FILE.csv`).
pub fn sweep_csv(param: &str, rows: &[apf_core::sweep::SweepRow]) -> ExportFile {
    ExportFile {
        name: "apf-sweep.csv",
        mime: "text/csv",
        bytes: apf_core::sweep::rows_to_csv(param, rows).into_bytes(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_figure_is_the_cli_figure() {
        let scene = Scene::paper_default();
        // The canvas without streamlines maps to `apf render --layers heatmap,isolines,path,critical`.
        let layers = crate::canvas::layers::Layers::default()
            .with("streamlines", false)
            .figure_layers();
        let file = figure(&scene, layers, [800, 600], None, FigureFormat::Svg).expect("svg");
        let cli = apf_figure::figure_svg(
            &scene,
            &apf_figure::Figure {
                width: 800,
                height: 600,
                layers: apf_figure::Layers::parse("heatmap,isolines,path,critical").expect("ok"),
                ..apf_figure::Figure::default()
            },
        )
        .expect("svg");
        assert_eq!(String::from_utf8(file.bytes).expect("utf-8"), cli);
        let png = figure(&scene, layers, [400, 300], None, FigureFormat::Png).expect("png");
        assert_eq!(&png.bytes[..8], b"\x89PNG\r\n\x1a\n");
        // The IHDR chunk holds the width and height, big-endian, at bytes 16..24.
        assert_eq!(&png.bytes[16..24], &[0, 0, 1, 144, 0, 0, 1, 44]);
        assert!(FigureFormat::parse("gif").is_err());
        // Too small a figure: the figure's own error, one line.
        let error = figure(&scene, layers, [10, 10], None, FigureFormat::Svg).expect_err("small");
        assert!(error.to_string().starts_with("export: "), "{error}");
    }
}
