//! What the viewer exports: the figure of the scene (SVG or PNG, built by `apf_figure`, the same
//! code as `apf render`), the path of the current run and the rows of a sweep (CSV, formatted by
//! `apf_core`). This module only picks the options and the file names; `platform::download`
//! delivers the bytes.

use apf_core::Scene;

use crate::app::Layers;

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
    pub fn parse(name: &str) -> Result<Self, String> {
        match name {
            "svg" => Ok(Self::Svg),
            "png" => Ok(Self::Png),
            other => Err(format!("export: format `{other}` is not svg or png")),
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

/// The figure layers matching the canvas's visible layers. Obstacles, attractors, the goal and the
/// start are always in a figure.
pub fn figure_layers(layers: &Layers) -> apf_figure::Layers {
    apf_figure::Layers {
        heatmap: layers.heatmap,
        isolines: layers.isolines,
        streamlines: layers.streamlines,
        path: layers.robot || layers.holonomic,
        critical: layers.critical_points,
    }
}

/// The figure options for a scene shown with `layers`, at `size` pixels, with a sweep's family:
/// `apf render` with `--layers` set to the same layers, `--size WxH` and the same `--sweep`
/// makes the same figure, byte for byte.
pub fn figure_options(
    layers: &Layers,
    size: [u32; 2],
    family: Option<apf_figure::PathFamily>,
) -> apf_figure::Figure {
    apf_figure::Figure {
        width: size[0],
        height: size[1],
        layers: figure_layers(layers),
        family,
        ..apf_figure::Figure::default()
    }
}

/// The figure of `scene` as a file, with a sweep's family if given.
pub fn figure(
    scene: &Scene,
    layers: &Layers,
    size: [u32; 2],
    family: Option<apf_figure::PathFamily>,
    format: FigureFormat,
) -> Result<ExportFile, String> {
    let svg = apf_figure::figure_svg(scene, &figure_options(layers, size, family))
        .map_err(|e| format!("export: {e}"))?;
    Ok(match format {
        FigureFormat::Svg => ExportFile {
            name: "apf-figure.svg",
            mime: "image/svg+xml",
            bytes: svg.into_bytes(),
        },
        FigureFormat::Png => ExportFile {
            name: "apf-figure.png",
            mime: "image/png",
            bytes: apf_figure::svg_to_png(&svg).map_err(|e| format!("export: {e}"))?,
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
        let layers = Layers {
            streamlines: false,
            ..Layers::default()
        };
        let file = figure(&scene, &layers, [800, 600], None, FigureFormat::Svg).expect("svg");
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
        let png = figure(&scene, &layers, [400, 300], None, FigureFormat::Png).expect("png");
        assert_eq!(&png.bytes[..8], b"\x89PNG\r\n\x1a\n");
        // The IHDR chunk holds the width and height, big-endian, at bytes 16..24.
        assert_eq!(&png.bytes[16..24], &[0, 0, 1, 144, 0, 0, 1, 44]);
        assert!(FigureFormat::parse("gif").is_err());
    }
}
