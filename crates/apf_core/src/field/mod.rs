//! The total potential U_t of eq. (7), summed over every obstacle and attractor, with its analytic
//! gradient and Hessian.

mod design;
mod gaussian;
mod hessian;

pub use design::gamma_for_gradient_fraction;
pub use gaussian::Gaussian;
pub use hessian::Hessian;

use glam::DVec2;

use crate::scene::{Region, Scene, SceneError};

/// U_t, ∇U_t and the Hessian of U_t at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FieldSample {
    /// U_t.
    pub value: f64,
    /// ∇U_t.
    pub gradient: DVec2,
    /// The Hessian of U_t.
    pub hessian: Hessian,
}

/// A validated obstacle: its Gaussian, eq. (2), and its physical disc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObstacleTerm {
    /// β_o e^{−γ_o/2 ‖x − x_o‖²}.
    pub gaussian: Gaussian,
    /// The physical radius R_c, in metres.
    pub radius: f64,
}

/// The total potential field U_t = U_d + ΣU_o + ΣU_a of a validated scene, eq. (7).
///
/// Built with [`Field::new`], which validates the scene and resolves each attractor's α_a. Each
/// Gaussian is evaluated only where it is above [`TRUNCATION`] σ (in value, gradient and
/// curvature), so that a point costs only the terms near it.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    goal: DVec2,
    sigma: f64,
    obstacles: Vec<ObstacleTerm>,
    attractors: Vec<Gaussian>,
    zero_threshold: f64,
    /// For each term of [`Field::gaussians`], the squared distance beyond which its value,
    /// gradient and curvature are all below [`TRUNCATION`] σ and it is not evaluated.
    cutoffs_sq: Vec<f64>,
}

/// The relative size (to σ) below which a Gaussian term's value, gradient and curvature are
/// left out of an evaluation: 10⁻¹³ σ, far below the searches' tolerances, so that a point pays
/// only for the terms near it.
pub const TRUNCATION: f64 = 1e-13;

impl Field {
    /// Validates `scene` and builds its field.
    pub fn new(scene: &Scene) -> Result<Self, SceneError> {
        let alphas = scene.resolved_alphas()?;
        Ok(Self::with_cutoffs(Self {
            goal: scene.goal.position,
            sigma: scene.goal.sigma,
            obstacles: scene
                .obstacles
                .iter()
                .map(|o| ObstacleTerm {
                    gaussian: Gaussian::new(o.position, o.beta, o.gamma),
                    radius: o.radius,
                })
                .collect(),
            attractors: scene
                .attractors
                .iter()
                .zip(alphas)
                .map(|(a, alpha)| Gaussian::new(a.position, -alpha, a.gamma))
                .collect(),
            zero_threshold: scene.zero_threshold,
            cutoffs_sq: Vec::new(),
        }))
    }

    /// `field` with its truncation radii computed.
    fn with_cutoffs(mut field: Self) -> Self {
        let floor = TRUNCATION * field.sigma;
        field.cutoffs_sq = field
            .gaussians()
            .map(|g| {
                let curvature = Self::influence_radius(g, floor);
                let value = if g.amplitude.abs() > floor {
                    (2.0 * (g.amplitude.abs() / floor).ln() / g.gamma).sqrt()
                } else {
                    0.0
                };
                curvature.max(value).powi(2)
            })
            .collect();
        field
    }

    /// Each term with its squared truncation radius.
    fn terms(&self) -> impl Iterator<Item = (&Gaussian, f64)> {
        self.gaussians().zip(self.cutoffs_sq.iter().copied())
    }

    /// x_d.
    pub fn goal(&self) -> DVec2 {
        self.goal
    }

    /// σ of eq. (1).
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// s_ε.
    pub fn zero_threshold(&self) -> f64 {
        self.zero_threshold
    }

    /// The obstacles, in scene order.
    pub fn obstacles(&self) -> &[ObstacleTerm] {
        &self.obstacles
    }

    /// The local attractors, in scene order. Their Gaussians have amplitude −α_a.
    pub fn attractors(&self) -> &[Gaussian] {
        &self.attractors
    }

    /// α_a of attractor `index` (the negated amplitude of its Gaussian).
    pub fn attractor_alpha(&self, index: usize) -> Option<f64> {
        self.attractors.get(index).map(|g| -g.amplitude)
    }

    /// A copy of this field with attractor `index` set to intensity `alpha`.
    /// An out-of-range index returns an unchanged copy.
    pub fn with_attractor_alpha(&self, index: usize, alpha: f64) -> Self {
        let mut field = self.clone();
        if let Some(g) = field.attractors.get_mut(index) {
            g.amplitude = -alpha;
        }
        Self::with_cutoffs(field)
    }

    /// A copy of this field without attractor `index`.
    pub fn without_attractor(&self, index: usize) -> Self {
        let mut field = self.clone();
        if index < field.attractors.len() {
            field.attractors.remove(index);
        }
        Self::with_cutoffs(field)
    }

    /// Every Gaussian term: the obstacles, then the attractors.
    pub fn gaussians(&self) -> impl Iterator<Item = &Gaussian> {
        self.obstacles
            .iter()
            .map(|o| &o.gaussian)
            .chain(self.attractors.iter())
    }

    /// U_t at `p`, eq. (7).
    pub fn value(&self, p: DVec2) -> f64 {
        self.value_counting(p, &mut 0)
    }

    /// [`Field::value`], adding to `terms` the cost of the evaluation in term evaluations: one for
    /// the goal, one for each Gaussian near `p`, and one for every 8 Gaussians passed over (a
    /// distance check costs about an eighth of an evaluation). The cost measure of the searches'
    /// work budgets.
    pub fn value_counting(&self, p: DVec2, terms: &mut usize) -> f64 {
        let mut value = 0.5 * self.sigma * p.distance_squared(self.goal);
        let mut evaluated = 0;
        for (g, cutoff) in self.terms() {
            if p.distance_squared(g.center) <= cutoff {
                value += g.value(p);
                evaluated += 1;
            }
        }
        *terms += self.cost(evaluated);
        value
    }

    /// ∇U_t at `p`.
    pub fn gradient(&self, p: DVec2) -> DVec2 {
        self.gradient_counting(p, &mut 0)
    }

    /// [`Field::gradient`], counting its cost as [`Field::value_counting`] does.
    pub fn gradient_counting(&self, p: DVec2, terms: &mut usize) -> DVec2 {
        let mut gradient = self.sigma * (p - self.goal);
        let mut evaluated = 0;
        for (g, cutoff) in self.terms() {
            if p.distance_squared(g.center) <= cutoff {
                gradient += g.gradient(p);
                evaluated += 1;
            }
        }
        *terms += self.cost(evaluated);
        gradient
    }

    /// U_t, ∇U_t and the Hessian at `p`, sharing the exponentials.
    pub fn sample(&self, p: DVec2) -> FieldSample {
        self.sample_counting(p, &mut 0)
    }

    /// [`Field::sample`], counting its cost as [`Field::value_counting`] does.
    pub fn sample_counting(&self, p: DVec2, terms: &mut usize) -> FieldSample {
        let d = p - self.goal;
        let mut sample = FieldSample {
            value: 0.5 * self.sigma * d.length_squared(),
            gradient: self.sigma * d,
            hessian: Hessian::scaled_identity(self.sigma),
        };
        let mut evaluated = 0;
        for (g, cutoff) in self.terms() {
            if p.distance_squared(g.center) > cutoff {
                continue;
            }
            evaluated += 1;
            let s = g.sample(p);
            sample.value += s.value;
            sample.gradient += s.gradient;
            sample.hessian = sample.hessian + s.hessian;
        }
        *terms += self.cost(evaluated);
        sample
    }

    /// The cost of one evaluation that computed `evaluated` Gaussians (see
    /// [`Field::value_counting`]).
    fn cost(&self, evaluated: usize) -> usize {
        1 + evaluated + (self.cutoffs_sq.len() - evaluated).div_ceil(8)
    }

    /// The distance from a Gaussian's centre beyond which its curvature and gradient stay below
    /// `floor`: the r where |A| γ (1 + γ r²) e^{−γ r²/2} = `floor` (0 when the peak is below it).
    pub fn influence_radius(gaussian: &Gaussian, floor: f64) -> f64 {
        let peak = gaussian.amplitude.abs() * gaussian.gamma;
        if !(peak > floor && floor > 0.0) {
            return 0.0;
        }
        // u = γ r²/2 solves u = ln(peak (1 + 2u) / floor); the iteration contracts for u > 1/2.
        let mut u = (peak / floor).ln().max(0.5);
        for _ in 0..30 {
            u = (peak * (1.0 + 2.0 * u) / floor).ln();
        }
        (2.0 * u / gaussian.gamma).sqrt()
    }

    /// The field seen inside `window`: the goal, attractor `attractor`, and every other term whose
    /// [`Field::influence_radius`] at `floor` reaches the window. Returns the field and the
    /// attractor's index in it; `None` for an out-of-range index. Terms left out change U_t, ∇U_t
    /// and the Hessian in the window by less than `floor` each.
    pub fn local_field(
        &self,
        window: Region,
        floor: f64,
        attractor: usize,
    ) -> Option<(Self, usize)> {
        self.attractors.get(attractor)?;
        let reaches = |g: &Gaussian| {
            let nearest = g.center.clamp(window.min, window.max);
            nearest.distance(g.center) <= Self::influence_radius(g, floor)
        };
        let obstacles = self
            .obstacles
            .iter()
            .filter(|o| reaches(&o.gaussian))
            .copied()
            .collect();
        let mut index = 0;
        let mut attractors = Vec::new();
        for (i, g) in self.attractors.iter().enumerate() {
            if i == attractor {
                index = attractors.len();
                attractors.push(*g);
            } else if reaches(g) {
                attractors.push(*g);
            }
        }
        Some((
            Self::with_cutoffs(Self {
                goal: self.goal,
                sigma: self.sigma,
                obstacles,
                attractors,
                zero_threshold: self.zero_threshold,
                cutoffs_sq: Vec::new(),
            }),
            index,
        ))
    }

    /// A scale for curvatures: σ plus Σ|amplitude|·γ over the Gaussians. Used for tolerances.
    pub fn curvature_scale(&self) -> f64 {
        self.sigma
            + self
                .gaussians()
                .map(|g| g.amplitude.abs() * g.gamma)
                .sum::<f64>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene_with_two_of_each() -> Scene {
        let mut scene = Scene::paper_default();
        scene.obstacles.push(crate::Obstacle {
            position: DVec2::new(1.8, 0.4),
            radius: 0.1,
            beta: 0.7,
            gamma: 40.0,
        });
        scene.attractors.push(crate::Attractor {
            position: DVec2::new(1.9, 0.9),
            gamma: 9.0,
            alpha: Some(0.2),
            alpha_ratio: None,
        });
        scene
    }

    #[test]
    fn gradient_and_hessian_match_finite_differences() {
        let field = Field::new(&scene_with_two_of_each()).expect("valid scene");
        let h = 1e-6;
        for &(x, y) in &[
            (0.0, 0.05),
            (1.1, -0.1),
            (0.64, -0.4),
            (1.8, 0.5),
            (2.4, 0.01),
            (1.3, 0.2),
        ] {
            let p = DVec2::new(x, y);
            let s = field.sample(p);
            assert!((s.value - field.value(p)).abs() < 1e-14);
            assert!((s.gradient - field.gradient(p)).length() < 1e-13);
            let fd = DVec2::new(
                (field.value(p + DVec2::X * h) - field.value(p - DVec2::X * h)) / (2.0 * h),
                (field.value(p + DVec2::Y * h) - field.value(p - DVec2::Y * h)) / (2.0 * h),
            );
            assert!(
                (fd - s.gradient).length() < 1e-7,
                "gradient at {p}: {fd} vs {}",
                s.gradient
            );
            let gx =
                (field.gradient(p + DVec2::X * h) - field.gradient(p - DVec2::X * h)) / (2.0 * h);
            let gy =
                (field.gradient(p + DVec2::Y * h) - field.gradient(p - DVec2::Y * h)) / (2.0 * h);
            assert!(
                (gx.x - s.hessian.xx).abs() < 1e-6,
                "Hxx at {p}: {} vs {}",
                gx.x,
                s.hessian.xx
            );
            assert!(
                (gy.y - s.hessian.yy).abs() < 1e-6,
                "Hyy at {p}: {} vs {}",
                gy.y,
                s.hessian.yy
            );
            assert!(
                (gx.y - s.hessian.xy).abs() < 1e-6,
                "Hxy at {p}: {} vs {}",
                gx.y,
                s.hessian.xy
            );
            assert!(
                (gy.x - s.hessian.xy).abs() < 1e-6,
                "Hyx at {p}: {} vs {}",
                gy.x,
                s.hessian.xy
            );
        }
    }

    #[test]
    fn attractor_alpha_resolves_from_ratio() {
        let field = Field::new(&Scene::paper_default()).expect("valid scene");
        let alpha = field.attractor_alpha(0).expect("one attractor");
        assert!((alpha - 0.266).abs() < 1e-3, "alpha = {alpha}");
        let changed = field.with_attractor_alpha(0, 0.1);
        assert_eq!(changed.attractor_alpha(0), Some(0.1));
        assert!(field.without_attractor(0).attractors().is_empty());
    }
}
