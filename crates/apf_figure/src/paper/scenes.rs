//! The paper's figures that are scenes: the 2D scene figures (1, 4, 8, 10, 11, 12) through
//! [`crate::figure_svg`] with the layers each caption shows, and the surfaces (2, 3, 7a) through
//! [`crate::surface_svg`].

use apf_core::analysis::LevelSpacing;
use apf_core::sim::Model;
use apf_core::sweep::START_ANGLE;
use apf_core::{DVec2, Region, Scene};

use super::FigureSweep;
use crate::camera::Camera;
use crate::family::PathFamily;
use crate::surface::SurfaceClip;
use crate::{Figure, FigureError, Layers, SurfaceFigure, figure_svg, surface_svg};

/// The layers named, the others off.
fn layers(names: &str) -> Result<Layers, FigureError> {
    Layers::parse(names)
}

/// The 2D figure of `scene` with `layers` and an optional family of paths.
fn scene_figure(
    scene: &Scene,
    (width, height): (u32, u32),
    heading: &str,
    layers: Layers,
    family: Option<PathFamily>,
) -> Result<String, FigureError> {
    let figure = Figure {
        width,
        height,
        layers,
        title: Some(heading.to_owned()),
        family,
        ..Figure::default()
    };
    figure_svg(scene, &figure)
}

/// The surface figure of `scene` seen from `camera`, clipped at `clip`.
fn surface_figure(
    scene: &Scene,
    (width, height): (u32, u32),
    heading: &str,
    camera: Camera,
    clip: SurfaceClip,
) -> Result<String, FigureError> {
    let figure = SurfaceFigure {
        width,
        height,
        layers: layers("heatmap,isolines,critical")?,
        camera,
        clip,
        title: Some(heading.to_owned()),
        ..SurfaceFigure::default()
    };
    surface_svg(scene, &figure)
}

/// The view of the paper's surfaces: the default camera, from the front (the attractor's side)
/// and a little from the goal's, looking into the goal's bowl.
fn paper_view() -> Result<Camera, FigureError> {
    Ok(Camera::default())
}

/// Figure 1a: test 2's gradient lines, the saddle in front of the obstacle, and a run on each
/// side of it.
pub(super) fn figure_1a(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let family = simulate(scene, FIGURE_1A_SWEEP)?;
    scene_figure(
        scene,
        size,
        heading,
        layers("streamlines,critical")?,
        Some(family),
    )
}

/// Figure 1a's runs: one from each side of the x axis.
pub const FIGURE_1A_SWEEP: FigureSweep = FigureSweep {
    path: "robot.start.1",
    from: -0.05,
    to: 0.05,
    count: 2,
    drawn: None,
};

/// Figure 1b's runs: three approaches, 2.5 m from the goal at 182°, 190° and 198° around it.
pub const FIGURE_1B_SWEEP: FigureSweep = FigureSweep {
    path: START_ANGLE,
    from: 182.0,
    to: 198.0,
    count: 3,
    drawn: None,
};

/// Figure 10a's runs: test 1's three starts, y_s = 0.05, 0.10 and 0.15 m.
pub const FIGURE_10A_SWEEP: FigureSweep = FigureSweep {
    path: "robot.start.1",
    from: 0.05,
    to: 0.15,
    count: 3,
    drawn: None,
};

/// Figure 12a's family as a sweep: α_a from 0.4 to 0.9 α̃ in six, which holds the paper's three
/// (0.4, 0.6 and 0.9 α̃, the presets of test 3), the figure's runs.
pub const FIGURE_12A_SWEEP: FigureSweep = FigureSweep {
    path: "attractors.0.alpha_ratio",
    from: 0.4,
    to: 0.9,
    count: 6,
    drawn: Some(&[0.4, 0.6, 0.9]),
};

/// The unicycle runs of `sweep` on `scene`.
fn simulate(scene: &Scene, sweep: FigureSweep) -> Result<PathFamily, FigureError> {
    PathFamily::simulate(
        scene,
        sweep.path,
        sweep.from,
        sweep.to,
        sweep.count,
        Model::Unicycle,
    )
}

/// Figure 1b: test 1's gradient lines and runs from three directions around the goal.
pub(super) fn figure_1b(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let family = simulate(scene, FIGURE_1B_SWEEP)?;
    // The start marked is the lowest run's, clear of the legend's corner.
    let scene = apf_core::sweep::apply_parameter(scene, START_ANGLE, FIGURE_1B_SWEEP.to)
        .map_err(FigureError::Sweep)?;
    scene_figure(
        &scene,
        size,
        heading,
        layers("streamlines,critical")?,
        Some(family),
    )
}

/// Figures 2a, 2b and 3: the surface of the figure's preset (test 2 without the attractor,
/// α_a = 1.5 α̃, test 1 with α_a = 0.8 α̃), from the paper's view, clipped at the bowl's rim.
pub(super) fn rim_surface(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    surface_figure(scene, size, heading, paper_view()?, SurfaceClip::Rim)
}

/// Figure 4: the design of test 1, on white: the discs and active regions, the x' axis and x̃',
/// with the isolines.
pub(super) fn figure_4(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    scene_figure(scene, size, heading, layers("isolines")?, None)
}

/// Figure 7a: U_o alone, σ made negligible, over a square about the obstacle, unclipped.
pub(super) fn figure_7a(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let scene = obstacle_alone(scene)?;
    // A lone Gaussian: evenly spaced levels ring it; quantile levels would crowd the flat foot.
    let figure = SurfaceFigure {
        width: size.0,
        height: size.1,
        layers: layers("heatmap,isolines,critical")?,
        isolines: 9,
        level_spacing: LevelSpacing::Linear,
        camera: Camera::new(-37.5, 30.0)?,
        clip: SurfaceClip::None,
        title: Some(heading.to_owned()),
        ..SurfaceFigure::default()
    };
    surface_svg(&scene, &figure)
}

/// Test 2's scene with σ at the smallest value a scene accepts, so that U_t is U_o to within
/// 10⁻⁵ over a 1.2 m square about the obstacle, which is the region.
pub(super) fn obstacle_alone(scene: &Scene) -> Result<Scene, FigureError> {
    let mut scene = scene.clone();
    let obstacle = scene
        .obstacles
        .first()
        .ok_or_else(|| FigureError::Render("the preset has no obstacle".to_owned()))?
        .position();
    scene.goal.sigma = apf_core::scene::SIGMA_RANGE.0;
    scene.region = Some(Region {
        min: obstacle - DVec2::splat(0.6),
        max: obstacle + DVec2::splat(0.6),
    });
    scene.validate()?;
    Ok(scene)
}

/// Figure 8: test 1's layout over U_t.
pub(super) fn figure_8(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    scene_figure(
        scene,
        size,
        heading,
        layers("heatmap,isolines,critical")?,
        None,
    )
}

/// Figure 10a: test 1's three starts.
pub(super) fn figure_10a(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let family = simulate(scene, FIGURE_10A_SWEEP)?;
    scene_figure(
        scene,
        size,
        heading,
        layers("heatmap,isolines")?,
        Some(family),
    )
}

/// Figures 10b and 11b: the gradient lines and the run.
fn gradient_lines(scene: &Scene, size: (u32, u32), heading: &str) -> Result<String, FigureError> {
    scene_figure(
        scene,
        size,
        heading,
        layers("streamlines,path,critical")?,
        None,
    )
}

/// Figure 10b: test 1's gradient lines and run.
pub(super) fn figure_10b(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    gradient_lines(scene, size, heading)
}

/// Figure 11a: test 2's run over U_do.
pub(super) fn figure_11a(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    scene_figure(scene, size, heading, layers("heatmap,isolines,path")?, None)
}

/// Figure 11b: test 2's gradient lines and run.
pub(super) fn figure_11b(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    gradient_lines(scene, size, heading)
}

/// Figure 12a: test 3's family of intensities.
pub(super) fn figure_12a(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let family = PathFamily::simulate_values(
        scene,
        FIGURE_12A_SWEEP.path,
        &FIGURE_12A_SWEEP.drawn_values(),
        Model::Unicycle,
    )?;
    scene_figure(
        scene,
        size,
        heading,
        layers("heatmap,isolines")?,
        Some(family),
    )
}

/// Figure 12b: test 3's run near x̃, zoomed.
pub(super) fn figure_12b(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let mut zoomed = scene.clone();
    let x_tilde = x_tilde(scene)?;
    // From the attractor's side of x̃ to past the obstacle, with room below the path (towards
    // the goal, up and to the right) for the legend.
    zoomed.region = Some(Region {
        min: x_tilde - DVec2::new(0.75, 0.85),
        max: x_tilde + DVec2::new(1.05, 0.55),
    });
    scene_figure(
        &zoomed,
        size,
        heading,
        layers("heatmap,isolines,streamlines,path,critical")?,
        None,
    )
}

/// x̃ of the scene's first attractor in the world: the point x̃' (eq. 19) of its x' axis.
fn x_tilde(scene: &Scene) -> Result<DVec2, FigureError> {
    let attractor = scene
        .attractors
        .first()
        .ok_or_else(|| FigureError::Render("the preset has no attractor".to_owned()))?;
    let goal = scene.goal.position;
    let x_prime = attractor.position.distance(goal);
    let bound = apf_core::bounds::SaddleBound::new(scene.goal.sigma, x_prime, attractor.gamma)
        .ok_or_else(|| FigureError::Render("condition (18) fails for the preset".to_owned()))?;
    Ok(goal + (attractor.position - goal) * (bound.x_tilde_prime / x_prime))
}
