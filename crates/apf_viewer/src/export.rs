//! What the viewer exports: the figure of the scene (SVG or PNG, built by `apf_figure`, the same
//! code as `apf render`), the path of the current run and the rows of a sweep (CSV, formatted by
//! `apf_core`). This module only picks the options and the file names; `platform::download`
//! delivers the bytes.

use apf_core::Scene;

use crate::error::ViewerError;

pub use apf_figure::FigureFormat;

/// Parses `svg` or `png` (the test hook's argument).
pub fn parse_format(name: &str) -> Result<FigureFormat, ViewerError> {
    match name {
        "svg" => Ok(FigureFormat::Svg),
        "png" => Ok(FigureFormat::Png),
        other => Err(ViewerError::Export(format!(
            "format `{}` is not svg or png",
            apf_core::text::sanitize(other, 40)
        ))),
    }
}

/// A file ready to download.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExportFile {
    /// The suggested file name.
    pub name: String,
    /// Its MIME type.
    pub mime: &'static str,
    /// Its content.
    pub bytes: Vec<u8>,
}

/// A figure to deliver: its SVG and the format asked for. SVG is delivered as it is; PNG is
/// rasterised by resvg natively ([`FigureExport::into_file`], the bytes of `apf render`) and by
/// the browser's own canvas on the web (`platform::download_svg_as_png`), which keeps resvg and
/// its font out of the wasm.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FigureExport {
    /// The suggested file name, with the format's extension.
    pub name: String,
    /// The figure as SVG.
    pub svg: String,
    /// The format of the file to deliver.
    pub format: FigureFormat,
}

impl FigureExport {
    /// The file in its format: the SVG's bytes, or the SVG rasterised by resvg (a build without
    /// `apf_figure`'s `png` feature, the browser's, refuses PNG here in one line).
    pub fn into_file(self) -> Result<ExportFile, ViewerError> {
        Ok(ExportFile {
            name: self.name,
            mime: self.format.mime(),
            bytes: self.format.encode(self.svg)?,
        })
    }
}

/// The figure options for a scene with these figure `layers` (see
/// [`crate::canvas::layers::Layers::figure_layers`]), at `size` pixels, with a sweep's family
/// and the canvas's heat scale (see [`canvas_heat_scale`]): `apf render` with the same
/// `--layers`, `--size WxH`, `--sweep` and `--heat-scale` makes the same figure, byte for byte.
pub fn figure_options(
    layers: apf_figure::Layers,
    size: [u32; 2],
    family: Option<apf_figure::PathFamily>,
    heat_scale: apf_figure::HeatmapScale,
) -> apf_figure::Figure {
    apf_figure::Figure {
        width: size[0],
        height: size[1],
        layers,
        family,
        heat_scale,
        ..apf_figure::Figure::default()
    }
}

/// The heat scale the canvas draws with in `ctx` (the scene's, with the chosen scaling), for
/// the figure: the same colours for the same values on screen and on paper. Before the scene is
/// analysed, the figure fits the same scale itself.
pub fn canvas_heat_scale(ctx: &crate::context::ViewerContext<'_>) -> apf_figure::HeatmapScale {
    let scaling = ctx.settings.heat_scale;
    ctx.outputs()
        .map_or(apf_figure::HeatmapScale::Fitted(scaling), |outputs| {
            apf_figure::HeatmapScale::Fixed(outputs.heat_scale(scaling))
        })
}

/// The figure of `scene`, with a sweep's family if given and the heatmap drawn with
/// `heat_scale` (the canvas's: [`canvas_heat_scale`]).
pub fn figure(
    scene: &Scene,
    layers: apf_figure::Layers,
    size: [u32; 2],
    family: Option<apf_figure::PathFamily>,
    heat_scale: apf_figure::HeatmapScale,
    format: FigureFormat,
) -> Result<FigureExport, ViewerError> {
    let options = figure_options(layers, size, family, heat_scale);
    Ok(FigureExport {
        name: format!("apf-figure.{}", format.extension()),
        svg: apf_figure::figure_svg(scene, &options)?,
        format,
    })
}

/// The 3D view's camera as the surface figure's: the figure's azimuth is MATLAB's (0 looks
/// along +y from the −y side), the view's the direction of the eye from the target (0 along
/// +x), so the figure's is the view's plus 90°; the elevation is the same.
pub fn figure_camera(orbit: &crate::settings::Orbit) -> apf_figure::Camera {
    // To the microdegree, so that the caption reads "azimuth 2°", not the float noise of
    // orbiting ("1.9999999999998863°").
    let microdegrees = |degrees: f64| (degrees * 1e6).round() / 1e6;
    apf_figure::Camera {
        azimuth: microdegrees((orbit.azimuth + 90.0).rem_euclid(360.0)),
        elevation: microdegrees(orbit.elevation),
    }
}

/// The surface figure of `scene` (`apf render --view 3d`) from `camera`, clipped at `clip` (the
/// 3D view's height, in U_t), with the same layers, family and heat scale as [`figure`].
pub fn surface_figure(
    scene: &Scene,
    layers: apf_figure::Layers,
    size: [u32; 2],
    family: Option<apf_figure::PathFamily>,
    ((camera, clip), heat_scale): ((apf_figure::Camera, f64), apf_figure::HeatmapScale),
    format: FigureFormat,
) -> Result<FigureExport, ViewerError> {
    let options = apf_figure::SurfaceFigure {
        width: size[0],
        height: size[1],
        layers,
        camera,
        clip: apf_figure::SurfaceClip::At(clip),
        family,
        heat_scale,
        ..apf_figure::SurfaceFigure::default()
    };
    Ok(FigureExport {
        name: format!("apf-surface.{}", format.extension()),
        svg: apf_figure::surface_svg(scene, &options)?,
        format,
    })
}

/// Figure `id` of the paper, regenerated as `apf figure ID` does (the same SVG; natively the
/// same PNG).
pub fn paper_figure(id: &str, format: FigureFormat) -> Result<FigureExport, ViewerError> {
    let figure = apf_figure::paper::find(id)
        .ok_or_else(|| apf_figure::FigureError::UnknownFigure(apf_core::text::sanitize(id, 40)))?;
    Ok(FigureExport {
        name: figure.file_name(format),
        svg: figure.svg(None)?,
        format,
    })
}

/// The path of a run on `field` as CSV (`t,x,y,theta,v,omega`, then each moving obstacle's
/// position: the format of `apf simulate --csv`).
pub fn path_csv(run: &apf_core::sim::Simulation, field: &apf_core::Field) -> ExportFile {
    ExportFile {
        name: "apf-path.csv".to_owned(),
        mime: "text/csv",
        bytes: run.to_csv(field).into_bytes(),
    }
}

/// The rows of a sweep as CSV (the format of `apf sweep --out FILE.csv`).
pub fn sweep_csv(param: &str, rows: &[apf_core::sweep::SweepRow]) -> ExportFile {
    ExportFile {
        name: "apf-sweep.csv".to_owned(),
        mime: "text/csv",
        bytes: apf_core::sweep::rows_to_csv(param, rows).into_bytes(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_figure_s_camera_looks_from_where_the_3d_view_s_eye_is() {
        for azimuth in [0.0, 45.0, 300.0, 359.0] {
            let orbit = crate::settings::Orbit {
                azimuth,
                elevation: 35.0,
                ..crate::settings::Orbit::default()
            };
            let camera = figure_camera(&orbit);
            // The view's eye lies along (cos az, sin az) from its target (as
            // `gpu_field::surface::camera` places it); the figure's viewer along toward_viewer().
            let eye = apf_core::DVec2::new(azimuth.to_radians().cos(), azimuth.to_radians().sin());
            let toward = camera.toward_viewer();
            let toward = apf_core::DVec2::new(toward.x, toward.y).normalize();
            assert!(
                (eye - toward).length() < 1e-9,
                "{azimuth}: {eye:?} against {toward:?}"
            );
            assert_eq!(camera.elevation, 35.0);
            assert!((0.0..360.0).contains(&camera.azimuth));
        }
        // The view's first camera, at 300°, is the figure's 30° (its default is 20°).
        assert_eq!(
            figure_camera(&crate::settings::Orbit::default()).azimuth,
            30.0
        );
    }

    /// `apf render --layers heatmap,isolines,path,critical --size 800x600` with `heat_scale`.
    fn cli_figure(scene: &Scene, heat_scale: apf_figure::HeatmapScale) -> String {
        let figure = apf_figure::Figure {
            width: 800,
            height: 600,
            layers: apf_figure::Layers::parse("heatmap,isolines,path,critical").expect("ok"),
            heat_scale,
            ..apf_figure::Figure::default()
        };
        apf_figure::figure_svg(scene, &figure).expect("svg")
    }

    #[test]
    fn the_figure_is_the_cli_figure() {
        let scene = Scene::paper_default();
        // The canvas without streamlines maps to `apf render --layers heatmap,isolines,path,critical`.
        let layers = crate::canvas::layers::Layers::default()
            .with("streamlines", false)
            .figure_layers();
        let file = figure(
            &scene,
            layers,
            [800, 600],
            None,
            apf_figure::HeatmapScale::default(),
            FigureFormat::Svg,
        )
        .and_then(FigureExport::into_file)
        .expect("svg");
        let cli = cli_figure(&scene, apf_figure::HeatmapScale::default());
        assert_eq!(String::from_utf8(file.bytes).expect("utf-8"), cli);
        let png = figure(
            &scene,
            layers,
            [400, 300],
            None,
            apf_figure::HeatmapScale::default(),
            FigureFormat::Png,
        )
        .and_then(FigureExport::into_file)
        .expect("png");
        assert_eq!(&png.bytes[..8], b"\x89PNG\r\n\x1a\n");
        // The IHDR chunk holds the width and height, big-endian, at bytes 16..24.
        assert_eq!(&png.bytes[16..24], &[0, 0, 1, 144, 0, 0, 1, 44]);
        assert!(parse_format("gif").is_err());
        // With the canvas's clamped scale: `apf render --heat-scale clamped`.
        let outputs = crate::derived::SceneOutputs::new(&scene, 0).expect("valid");
        let canvas = apf_figure::HeatmapScale::Fixed(
            outputs.heat_scale(apf_core::analysis::HeatScaling::Clamped),
        );
        let file = figure(&scene, layers, [800, 600], None, canvas, FigureFormat::Svg)
            .and_then(FigureExport::into_file)
            .expect("svg");
        let clamped = apf_figure::HeatmapScale::Fitted(apf_core::analysis::HeatScaling::Clamped);
        let cli = cli_figure(&scene, clamped);
        assert_eq!(String::from_utf8(file.bytes).expect("utf-8"), cli);
        // Too small a figure: the figure's own error, one line.
        let error = figure(
            &scene,
            layers,
            [10, 10],
            None,
            apf_figure::HeatmapScale::default(),
            FigureFormat::Svg,
        )
        .expect_err("small");
        let message = error.to_string();
        assert!(
            message.contains("size: ") && !message.contains('\n'),
            "{message}"
        );
    }
}
