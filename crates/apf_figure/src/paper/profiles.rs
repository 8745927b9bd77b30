//! The paper's figures that are profiles, as line plots: Figure 5 (U_da and the graphical
//! solution of eq. (14) on the x' axis for α_a below, at and above α̃), Figure 7b (the obstacle's
//! Gaussian through its centre) and Figure B1 (the three roots of the cubic (17)). Every value
//! comes from `apf_core::bounds`; this module only picks the samples and the styles.

use apf_core::bounds::{self, CubicRoots, SaddleBound};
use apf_core::field::gamma_for_gradient_fraction;
use apf_core::{DVec2, Field, Scene};

use super::scenes::obstacle_alone;
use crate::FigureError;
use crate::line_plot::{Guide, LineDash, LinePlot, PointMark, Series, line_plot_svg};
use crate::style::{Rgba, Symbol};

/// The change of Figure B1 from its preset.
pub(super) const B1_CHANGE: &str = "the attractor moved along its x' axis to x'_a = 0.8 m (test 1's 1.915 m gives α_II ≈ 6.6·10⁹, off any common scale), σ and γ_a as in test 1";

/// x'_a of Figure B1, in metres: near the limit √(27/(4γ_a)) = 0.63 m of condition (18), where
/// the three α_a are of one size.
const B1_X_PRIME: f64 = 0.8;

/// Samples along each curve.
const SAMPLES: usize = 601;

const BLACK: Rgba = Rgba::rgb(0, 0, 0);
/// −A = −σx' in the graphical solution (the paper's blue).
const BLUE: Rgba = Rgba::rgb(20, 90, 200);
/// B in the graphical solution (the paper's green).
const GREEN: Rgba = Rgba::rgb(0, 140, 60);

/// σ, x'_a and γ_a of the scene's first attractor, with its saddle bound.
struct Axis {
    sigma: f64,
    x_prime: f64,
    gamma: f64,
    bound: SaddleBound,
}

impl Axis {
    fn of(scene: &Scene) -> Result<Self, FigureError> {
        let attractor = scene
            .attractors
            .first()
            .ok_or_else(|| FigureError::Render("the preset has no attractor".to_owned()))?;
        let sigma = scene.goal.sigma;
        let x_prime = attractor.position.distance(scene.goal.position);
        let bound = SaddleBound::new(sigma, x_prime, attractor.gamma)
            .ok_or_else(|| FigureError::Render("condition (18) fails for the preset".to_owned()))?;
        Ok(Self {
            sigma,
            x_prime,
            gamma: attractor.gamma,
            bound,
        })
    }

    /// `SAMPLES` values of x' from `from` to `to` times x'_a.
    fn xs(&self, from: f64, to: f64) -> Vec<f64> {
        (0..SAMPLES)
            .map(|k| self.x_prime * (from + (to - from) * k as f64 / (SAMPLES - 1) as f64))
            .collect()
    }

    /// U_da(x', 0) at `alpha`, eq. (10).
    fn u_da(&self, alpha: f64, x: f64) -> f64 {
        bounds::axis_potential(self.sigma, self.x_prime, self.gamma, alpha, x)
    }

    /// B at `alpha`, eq. (15).
    fn b(&self, alpha: f64, x: f64) -> f64 {
        bounds::axis_b(self.x_prime, self.gamma, alpha, x)
    }
}

/// The plot of a figure: its size, heading and axis titles.
fn plot(size: (u32, u32), heading: &str, x_label: &str, y_label: &str) -> LinePlot {
    LinePlot {
        width: size.0,
        height: size.1,
        title: Some(heading.to_owned()),
        x_label: x_label.to_owned(),
        y_label: y_label.to_owned(),
        ..LinePlot::default()
    }
}

fn curve(label: String, xs: &[f64], y: impl Fn(f64) -> f64, color: Rgba, dash: LineDash) -> Series {
    Series {
        label,
        points: xs.iter().map(|&x| [x, y(x)]).collect(),
        color,
        width: 2.2,
        dash,
    }
}

/// The α_a / α̃ of Figure 5 with their line styles: below (the preset's 0.8), at (dashed: the
/// saddle) and above (1.5, Figure 2b's) the bound.
const FIGURE_5_RATIOS: [(f64, LineDash); 3] = [
    (0.8, LineDash::Solid),
    (1.0, LineDash::Dashed),
    (1.5, LineDash::Dotted),
];

fn ratio_label(ratio: f64) -> String {
    if ratio == 1.0 {
        "α_a = α̃".to_owned()
    } else {
        format!("α_a = {ratio} α̃")
    }
}

/// Figure 5a: U_da on the x' axis for three α_a, with the saddle at x̃' for α_a = α̃.
pub(super) fn figure_5a(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let axis = Axis::of(scene)?;
    let xs = axis.xs(-0.25, 1.25);
    let alpha_tilde = axis.bound.alpha_tilde;
    let mut figure = plot(size, heading, "x' [m]", "U_da(x', 0)");
    for (ratio, dash) in FIGURE_5_RATIOS {
        let alpha = ratio * alpha_tilde;
        figure.series.push(curve(
            ratio_label(ratio),
            &xs,
            |x| axis.u_da(alpha, x),
            BLACK,
            dash,
        ));
    }
    let x_tilde = axis.bound.x_tilde_prime;
    figure.marks.push(PointMark {
        legend: "saddle at x̃' (eq. 19), α_a = α̃".to_owned(),
        at: [x_tilde, axis.u_da(alpha_tilde, x_tilde)],
        text: Some("x̃'".to_owned()),
    });
    figure.guides.push(attractor_guide(axis.x_prime));
    line_plot_svg(&figure)
}

/// The attractor's place on the x' axis.
fn attractor_guide(x_prime: f64) -> Guide {
    Guide {
        legend: "x'_a (the attractor)".to_owned(),
        x: x_prime,
        color: Symbol::Attractor.style().fill.unwrap_or(BLACK),
        dash: LineDash::Dashed,
    }
}

/// Figure 5b: −A and B of eq. (15) for the three α_a; B at α̃ touches −A at x̃'.
pub(super) fn figure_5b(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let axis = Axis::of(scene)?;
    let xs = axis.xs(-0.25, 1.25);
    let mut figure = plot(size, heading, "x' [m]", "−A = −σx' and B");
    figure.series.push(curve(
        "−A = −σx'".to_owned(),
        &xs,
        |x| -axis.sigma * x,
        BLUE,
        LineDash::Solid,
    ));
    for (ratio, dash) in FIGURE_5_RATIOS {
        let alpha = ratio * axis.bound.alpha_tilde;
        figure.series.push(curve(
            format!("B, {}", ratio_label(ratio)),
            &xs,
            |x| axis.b(alpha, x),
            GREEN,
            dash,
        ));
    }
    let x_tilde = axis.bound.x_tilde_prime;
    figure.marks.push(PointMark {
        legend: "tangency at x̃' (eq. 19), α_a = α̃".to_owned(),
        at: [x_tilde, -axis.sigma * x_tilde],
        text: Some("x̃'".to_owned()),
    });
    figure.guides.push(attractor_guide(axis.x_prime));
    line_plot_svg(&figure)
}

/// Figure 7b: U_o along x through x_o (σ negligible, as in Figure 7a), with the obstacle's
/// radius R_c, the design distance R_o at which |∇U_o| is 30 % of its peak (Section 3), and the
/// active radius R_o* (eq. 3), each on both sides.
pub(super) fn figure_7b(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let scene = obstacle_alone(scene)?;
    let field = Field::new(&scene)?;
    let (obstacle, term) = scene
        .obstacles
        .first()
        .zip(field.obstacles().first())
        .ok_or_else(|| FigureError::Render("the preset has no obstacle".to_owned()))?;
    let half = 0.55;
    let rs: Vec<f64> = (0..SAMPLES)
        .map(|k| -half + 2.0 * half * k as f64 / (SAMPLES - 1) as f64)
        .collect();
    let mut figure = plot(size, heading, "x − x_o [m]", "U_o");
    figure.series.push(curve(
        format!("U_o, β_o = {}, γ_o = {}", obstacle.beta, obstacle.gamma),
        &rs,
        |r| term.value(obstacle.position() + DVec2::new(r, 0.0)),
        BLACK,
        LineDash::Solid,
    ));
    // u = γ r² where |∇U_o| is 30 % of its peak: γ_o for a distance of 1 m.
    let design = gamma_for_gradient_fraction(1.0, 0.3)
        .map(|u| (u / obstacle.gamma).sqrt())
        .ok_or_else(|| FigureError::Render("the design rule has no solution".to_owned()))?;
    let mut guides = vec![
        (
            format!("R_c = {:.3} m (the obstacle)", obstacle.radius),
            obstacle.radius,
            Rgba::rgb(90, 90, 90),
            LineDash::Solid,
        ),
        (
            format!("R_o = {design:.3} m: |∇U_o| = 0.3 max"),
            design,
            BLUE,
            LineDash::Dashed,
        ),
    ];
    if let Some(active) = bounds::active_radius(obstacle.beta, obstacle.gamma, scene.zero_threshold)
    {
        guides.push((
            format!("R_o* = {active:.3} m (eq. 3)"),
            active,
            Symbol::ObstacleActiveRegion.style().stroke,
            LineDash::Dotted,
        ));
    }
    for (legend, r, color, dash) in guides {
        for side in [-1.0, 1.0] {
            figure.guides.push(Guide {
                legend: legend.clone(),
                x: side * r,
                color,
                dash,
            });
        }
    }
    figure.x_range = Some([-half, half]);
    line_plot_svg(&figure)
}

/// The scene of Figure B1: the attractor moved along its x' axis to [`B1_X_PRIME`].
fn b1_axis(scene: &Scene) -> Result<Axis, FigureError> {
    let mut scene = scene.clone();
    let goal = scene.goal.position;
    let attractor = scene
        .attractors
        .first_mut()
        .ok_or_else(|| FigureError::Render("the preset has no attractor".to_owned()))?;
    let direction = (attractor.position - goal)
        .try_normalize()
        .ok_or_else(|| FigureError::Render("the attractor is on the goal".to_owned()))?;
    attractor.position = goal + B1_X_PRIME * direction;
    scene.validate()?;
    Axis::of(&scene)
}

/// The three roots of (17) with their α_a (eq. 14 solved for α_a) and line styles: x'_I dashed,
/// x'_II dotted, x'_III solid, as the paper draws them.
fn b1_roots(axis: &Axis) -> Result<[(&'static str, f64, f64, LineDash); 3], FigureError> {
    let roots = CubicRoots::new(axis.x_prime, axis.gamma)
        .ok_or_else(|| FigureError::Render("condition (18) fails for Figure B1".to_owned()))?;
    let alpha = |x: f64| bounds::stationary_alpha(axis.sigma, axis.x_prime, axis.gamma, x);
    Ok([
        ("x'_I", roots.first, alpha(roots.first), LineDash::Dashed),
        ("x'_II", roots.second, alpha(roots.second), LineDash::Dotted),
        ("x'_III", roots.third, alpha(roots.third), LineDash::Solid),
    ])
}

/// Figure B1a: U_da along x' for the α_a of each root, with the stationary inflection of each.
pub(super) fn figure_b1a(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let axis = b1_axis(scene)?;
    let xs = axis.xs(-0.25, 1.5);
    let mut figure = plot(size, heading, "x' [m]", "U_da(x', 0)");
    for (name, x, alpha, dash) in b1_roots(&axis)? {
        figure.series.push(curve(
            format!("{name} = {x:.3} m: α_a = {alpha:.3}"),
            &xs,
            |x| axis.u_da(alpha, x),
            BLACK,
            dash,
        ));
        figure.marks.push(PointMark {
            legend: "stationary inflection at the root".to_owned(),
            at: [x, axis.u_da(alpha, x)],
            text: Some(name.to_owned()),
        });
    }
    figure.guides.push(attractor_guide(axis.x_prime));
    line_plot_svg(&figure)
}

/// Figure B1b: −A and the B of each root's α_a, tangent to −A at the root.
pub(super) fn figure_b1b(
    scene: &Scene,
    size: (u32, u32),
    heading: &str,
) -> Result<String, FigureError> {
    let axis = b1_axis(scene)?;
    let xs = axis.xs(-0.25, 1.5);
    let mut figure = plot(size, heading, "x' [m]", "−A = −σx' and B");
    figure.series.push(curve(
        "−A = −σx'".to_owned(),
        &xs,
        |x| -axis.sigma * x,
        BLUE,
        LineDash::Solid,
    ));
    for (name, x, alpha, dash) in b1_roots(&axis)? {
        figure.series.push(curve(
            format!("B for {name}: α_a = {alpha:.3}"),
            &xs,
            |x| axis.b(alpha, x),
            GREEN,
            dash,
        ));
        figure.marks.push(PointMark {
            legend: "tangency of −A and B".to_owned(),
            at: [x, -axis.sigma * x],
            text: Some(name.to_owned()),
        });
    }
    figure.guides.push(attractor_guide(axis.x_prime));
    line_plot_svg(&figure)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_b1_roots_are_tangencies_and_the_third_is_the_bound() {
        let scene = apf_core::presets::preset("paper-test1")
            .expect("preset")
            .scene()
            .expect("valid");
        let axis = b1_axis(&scene).expect("axis");
        assert!((axis.x_prime - B1_X_PRIME).abs() < 1e-12);
        let roots = b1_roots(&axis).expect("roots");
        assert!(roots[0].2 < 0.0, "x'_I gives a negative α_a");
        assert!(roots[1].2 > roots[2].2, "x'_II gives the larger α_a");
        assert_eq!(roots[2].1, axis.bound.x_tilde_prime);
        assert_eq!(roots[2].2, axis.bound.alpha_tilde);
        for (_, x, alpha, _) in roots {
            // −A = B at the root, and their slopes agree there (a tangency).
            let gap = |x: f64| axis.b(alpha, x) + axis.sigma * x;
            let h = 1e-5;
            assert!(gap(x).abs() < 1e-10, "{}", gap(x));
            assert!(((gap(x + h) - gap(x - h)) / (2.0 * h)).abs() < 1e-6);
        }
    }
}
