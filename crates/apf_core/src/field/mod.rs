//! The total potential U_t of eq. (7), summed over every obstacle and attractor, with its analytic
//! gradient and Hessian.

mod design;
mod gaussian;
mod hessian;

pub use design::gamma_for_gradient_fraction;
pub use gaussian::Gaussian;
pub use hessian::Hessian;

use glam::DVec2;

use crate::motion::Motion;
use crate::scene::{Region, Scene, SceneError};
use crate::shape::Shape;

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

/// A validated obstacle: its Gaussian, eq. (2), its core and its physical radius.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleTerm {
    /// β_o e^{−γ_o/2 ‖x − x_o‖²} for a disc. For a wall or a polygon the amplitude β_o and decay
    /// γ_o of its Gaussian of the distance to the core, centred on the core's bounding circle.
    pub gaussian: Gaussian,
    /// The core the Gaussian measures distance to.
    pub shape: Shape,
    /// The physical radius around the core (R_c of a disc), in metres.
    pub radius: f64,
    /// For a wall or a polygon, the squared distance from the core beyond which its value,
    /// gradient and curvature are all below [`TRUNCATION`] σ, so that its exponential is not
    /// evaluated there (set by the field; infinite until then).
    pub reach_sq: f64,
}

impl ObstacleTerm {
    /// β_o e^{−γ_o d(x)²/2}, its gradient and Hessian at `p`, where d is the distance to the core
    /// (exactly eq. (2) for a disc). With q = d²/2, ∇q the offset from the nearest point and ∇²q
    /// its curvature ([`crate::shape::Nearest`]): ∇U = −γ U ∇q and ∇²U = γ U (γ ∇q ∇qᵀ − ∇²q).
    pub fn sample(&self, p: DVec2) -> FieldSample {
        if self.shape.is_disc() {
            return self.gaussian.sample(p);
        }
        let nearest = self.shape.nearest(p);
        let (r, c) = (nearest.offset, nearest.curvature);
        if r.length_squared() > self.reach_sq {
            return FieldSample {
                value: 0.0,
                gradient: DVec2::ZERO,
                hessian: Hessian::default(),
            };
        }
        let gamma = self.gaussian.gamma;
        let value = self.gaussian.amplitude * (-0.5 * gamma * r.length_squared()).exp();
        let k = gamma * value;
        FieldSample {
            value,
            gradient: -k * r,
            hessian: Hessian {
                xx: k * (gamma * r.x * r.x - c.xx),
                xy: k * (gamma * r.x * r.y - c.xy),
                yy: k * (gamma * r.y * r.y - c.yy),
            },
        }
    }

    /// U_o at `p`.
    pub fn value(&self, p: DVec2) -> f64 {
        if self.shape.is_disc() {
            return self.gaussian.value(p);
        }
        let d_sq = self.shape.nearest(p).offset.length_squared();
        if d_sq > self.reach_sq {
            return 0.0;
        }
        self.gaussian.amplitude * (-0.5 * self.gaussian.gamma * d_sq).exp()
    }

    /// ∇U_o at `p`.
    pub fn gradient(&self, p: DVec2) -> DVec2 {
        if self.shape.is_disc() {
            return self.gaussian.gradient(p);
        }
        let r = self.shape.nearest(p).offset;
        if r.length_squared() > self.reach_sq {
            return DVec2::ZERO;
        }
        let gamma = self.gaussian.gamma;
        -gamma * self.gaussian.amplitude * (-0.5 * gamma * r.length_squared()).exp() * r
    }

    /// What an evaluation of this term costs beyond one Gaussian's, in Gaussian evaluations (the
    /// unit of the work budgets): a polygon's nearest edge and inside test take half of one
    /// per vertex; a disc and a wall nothing more.
    pub fn extra_cost(&self) -> usize {
        match &self.shape {
            Shape::Polygon(vertices) => vertices.len().div_ceil(2),
            _ => 0,
        }
    }

    /// How far beyond the core's bounding circle centre the core reaches (0 for a disc).
    fn extent(&self) -> f64 {
        match self.shape {
            Shape::Disc(_) => 0.0,
            _ => self.shape.bounding_circle().1,
        }
    }

    /// The gap between the body (the core grown by the radius) and `p`: negative inside.
    pub fn gap(&self, p: DVec2) -> f64 {
        self.shape.distance(p) - self.radius
    }

    /// A lower bound on [`ObstacleTerm::gap`] at `p` from the core's bounding circle alone, in
    /// O(1): exact for a disc.
    pub fn gap_at_least(&self, p: DVec2) -> f64 {
        p.distance(self.gaussian.center) - self.extent() - self.radius
    }

    /// [`ObstacleTerm::gap`] at `p` when it is below `limit`, else some value of at least
    /// `limit` (found in O(1) for a far polygon).
    pub fn gap_below(&self, p: DVec2, limit: f64) -> f64 {
        let bound = self.gap_at_least(p);
        if bound >= limit { bound } else { self.gap(p) }
    }
}

/// The steps of [`Field::obstacle_ways`]: enough for a way of a few turns to look smooth.
pub const TRAJECTORY_STEPS: usize = 200;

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
    /// For each term (the obstacles, then the attractors), the squared distance from its
    /// Gaussian's centre beyond which its value, gradient and curvature are all below
    /// [`TRUNCATION`] σ and it is not evaluated.
    cutoffs_sq: Vec<f64>,
    /// Each obstacle's motion and the anchor it starts from (`None` for a still one).
    motions: Vec<Option<(Motion, DVec2)>>,
    /// Each attractor's obstacle, for an attractor that moves with one.
    attachments: Vec<Option<usize>>,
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
                    gaussian: Gaussian::new(
                        match &o.shape {
                            Shape::Disc(center) => *center,
                            shape => shape.bounding_circle().0,
                        },
                        o.beta,
                        o.gamma,
                    ),
                    shape: o.shape.clone(),
                    radius: o.radius,
                    reach_sq: f64::INFINITY,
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
            motions: scene
                .obstacles
                .iter()
                .map(|o| o.motion.clone().map(|m| (m, o.position())))
                .collect(),
            attachments: scene.attractors.iter().map(|a| a.attached_to).collect(),
        }))
    }

    /// Whether some obstacle moves, so that the field depends on time.
    pub fn is_dynamic(&self) -> bool {
        self.motions.iter().any(Option::is_some)
    }

    /// The field at time `t`, U_t(·, t): each moving obstacle (and each attractor attached to
    /// it) moved by its displacement then, every term still; the truncation radii carry over, as
    /// a translation leaves them unchanged. It equals [`Field::new`] of
    /// [`Scene::frozen_at`] to rounding (which also drops the attachments, kept here). A still
    /// field is returned as a copy.
    pub fn frozen_at(&self, t: f64) -> Self {
        let mut frozen = self.clone();
        if !self.is_dynamic() {
            return frozen;
        }
        let displacements: Vec<Option<DVec2>> = self
            .motions
            .iter()
            .map(|m| {
                m.as_ref()
                    .map(|(motion, anchor)| motion.displacement(*anchor, t))
            })
            .collect();
        for (term, d) in frozen.obstacles.iter_mut().zip(&displacements) {
            if let Some(d) = d {
                term.shape = term.shape.translated(*d);
                term.gaussian.center = match &term.shape {
                    Shape::Disc(center) => *center,
                    shape => shape.bounding_circle().0,
                };
            }
        }
        for (gaussian, attached) in frozen.attractors.iter_mut().zip(&self.attachments) {
            if let Some(d) = attached.and_then(|k| displacements[k]) {
                gaussian.center += d;
            }
        }
        // Still now; the attachments stay.
        frozen.motions = vec![None; frozen.obstacles.len()];
        frozen
    }

    /// Makes `out` this field with obstacle `i` moved by `shifts[i]`, or silenced (amplitude 0)
    /// where that is `None`, and each attached attractor moved or silenced with its obstacle,
    /// reusing `out`'s storage: the per-tick field of a run ([`crate::sim::Run`]) with moving
    /// obstacles or limited sensing, without allocating. `out` must be a copy of this field
    /// (or an earlier result of this call on it); anything else is first replaced by a copy.
    /// Missing entries of `shifts` count as zero shifts. The result has no motion of its own.
    pub fn moved_into(&self, shifts: &[Option<DVec2>], out: &mut Self) {
        let same_shapes = out.obstacles.len() == self.obstacles.len()
            && out.attractors.len() == self.attractors.len()
            && out
                .obstacles
                .iter()
                .zip(&self.obstacles)
                .all(|(a, b)| a.shape.points().len() == b.shape.points().len());
        if !same_shapes {
            *out = self.clone();
        }
        let shift = |i: usize| shifts.get(i).copied().unwrap_or(Some(DVec2::ZERO));
        for (i, (term, base)) in out.obstacles.iter_mut().zip(&self.obstacles).enumerate() {
            let d = shift(i);
            let d_or_zero = d.unwrap_or(DVec2::ZERO);
            for (q, p) in term.shape.points_mut().iter_mut().zip(base.shape.points()) {
                *q = *p + d_or_zero;
            }
            term.gaussian.center = base.gaussian.center + d_or_zero;
            term.gaussian.amplitude = if d.is_some() {
                base.gaussian.amplitude
            } else {
                0.0
            };
        }
        for ((gaussian, base), attached) in out
            .attractors
            .iter_mut()
            .zip(&self.attractors)
            .zip(&self.attachments)
        {
            let d = attached.map_or(Some(DVec2::ZERO), shift);
            gaussian.center = base.center + d.unwrap_or(DVec2::ZERO);
            gaussian.amplitude = if d.is_some() { base.amplitude } else { 0.0 };
        }
        out.motions.iter_mut().for_each(|m| *m = None);
    }

    /// The displacement at time `t` of obstacle `index` from where the scene places it (zero for
    /// a still one).
    pub fn obstacle_displacement(&self, index: usize, t: f64) -> DVec2 {
        self.motions
            .get(index)
            .and_then(Option::as_ref)
            .map_or(DVec2::ZERO, |(motion, anchor)| {
                motion.displacement(*anchor, t)
            })
    }

    /// Where obstacle `index`'s anchor ([`Shape::anchor`], a disc's centre) is at time `t`.
    pub fn obstacle_position(&self, index: usize, t: f64) -> DVec2 {
        match self.motions.get(index).and_then(Option::as_ref) {
            Some((motion, anchor)) => *anchor + motion.displacement(*anchor, t),
            None => self
                .obstacles
                .get(index)
                .map_or(DVec2::ZERO, |o| o.shape.anchor()),
        }
    }

    /// The fastest obstacle `index` ever moves, in m/s ([`Motion::max_speed`]; 0 for a still one
    /// or in a field frozen at one time).
    pub fn obstacle_speed(&self, index: usize) -> f64 {
        self.motions
            .get(index)
            .and_then(Option::as_ref)
            .map_or(0.0, |(motion, _)| motion.max_speed())
    }

    /// Whether obstacle `index` moves.
    pub fn obstacle_moves(&self, index: usize) -> bool {
        self.motions.get(index).is_some_and(Option::is_some)
    }

    /// The way each moving obstacle's anchor goes from t = 0 to `until`, in
    /// [`TRAJECTORY_STEPS`] equal steps, as (obstacle index, points), by index.
    pub fn obstacle_ways(&self, until: f64) -> Vec<(usize, Vec<DVec2>)> {
        (0..self.obstacles.len())
            .filter(|&i| self.obstacle_moves(i))
            .map(|i| {
                let points = (0..=TRAJECTORY_STEPS)
                    .map(|k| self.obstacle_position(i, until * k as f64 / TRAJECTORY_STEPS as f64))
                    .collect();
                (i, points)
            })
            .collect()
    }

    /// `field` with its truncation radii computed.
    fn with_cutoffs(mut field: Self) -> Self {
        let floor = TRUNCATION * field.sigma;
        let reach = |g: &Gaussian| {
            let curvature = Self::influence_radius(g, floor);
            let value = if g.amplitude.abs() > floor {
                (2.0 * (g.amplitude.abs() / floor).ln() / g.gamma).sqrt()
            } else {
                0.0
            };
            curvature.max(value)
        };
        for o in &mut field.obstacles {
            o.reach_sq = reach(&o.gaussian).powi(2);
        }
        field.cutoffs_sq = field
            .obstacles
            .iter()
            .map(|o| (o.reach_sq.sqrt() + o.extent()).powi(2))
            .chain(field.attractors.iter().map(|g| reach(g).powi(2)))
            .collect();
        field
    }

    /// Each term with its squared truncation radius about its Gaussian's centre.
    fn terms(&self) -> impl Iterator<Item = (Term<'_>, f64)> {
        self.obstacles
            .iter()
            .map(Term::Obstacle)
            .chain(self.attractors.iter().map(Term::Attractor))
            .zip(self.cutoffs_sq.iter().copied())
    }

    /// How many terms the field sums besides the goal: the obstacles and the attractors.
    pub fn term_count(&self) -> usize {
        self.obstacles.len() + self.attractors.len()
    }

    /// What evaluating every term once costs, in Gaussian evaluations: one per term, plus each
    /// polygon's [`ObstacleTerm::extra_cost`].
    pub fn term_cost(&self) -> usize {
        self.term_count()
            + self
                .obstacles
                .iter()
                .map(ObstacleTerm::extra_cost)
                .sum::<usize>()
    }

    /// Whether some obstacle is a wall or a polygon rather than the paper's disc.
    pub fn has_shaped_obstacles(&self) -> bool {
        self.shaped_obstacles().next().is_some()
    }

    /// The obstacles that are walls or polygons, in scene order, each with the distance from its
    /// Gaussian's centre beyond which it is left out of an evaluation (see [`TRUNCATION`]).
    pub fn shaped_obstacles(&self) -> impl Iterator<Item = (&ObstacleTerm, f64)> {
        self.obstacles
            .iter()
            .zip(&self.cutoffs_sq)
            .filter(|(o, _)| !o.shape.is_disc())
            .map(|(o, cutoff_sq)| (o, cutoff_sq.sqrt()))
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

    /// Every Gaussian of the distance to a point: the disc obstacles, then the attractors. Walls
    /// and polygons are left out ([`Field::shaped_obstacles`]).
    pub fn gaussians(&self) -> impl Iterator<Item = &Gaussian> {
        self.obstacles
            .iter()
            .filter(|o| o.shape.is_disc())
            .map(|o| &o.gaussian)
            .chain(self.attractors.iter())
    }

    /// The decay γ of every term, obstacles then attractors.
    pub fn gammas(&self) -> impl Iterator<Item = f64> + '_ {
        self.obstacles
            .iter()
            .map(|o| o.gaussian.gamma)
            .chain(self.attractors.iter().map(|a| a.gamma))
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
        let (mut evaluated, mut extra) = (0, 0);
        for (term, cutoff) in self.terms() {
            if p.distance_squared(term.center()) <= cutoff {
                value += term.value(p);
                evaluated += 1;
                extra += term.extra_cost();
            }
        }
        *terms += self.cost(evaluated) + extra;
        value
    }

    /// ∇U_t at `p`.
    pub fn gradient(&self, p: DVec2) -> DVec2 {
        self.gradient_counting(p, &mut 0)
    }

    /// [`Field::gradient`], counting its cost as [`Field::value_counting`] does.
    pub fn gradient_counting(&self, p: DVec2, terms: &mut usize) -> DVec2 {
        let mut gradient = self.sigma * (p - self.goal);
        let (mut evaluated, mut extra) = (0, 0);
        for (term, cutoff) in self.terms() {
            if p.distance_squared(term.center()) <= cutoff {
                gradient += term.gradient(p);
                evaluated += 1;
                extra += term.extra_cost();
            }
        }
        *terms += self.cost(evaluated) + extra;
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
        let (mut evaluated, mut extra) = (0, 0);
        for (term, cutoff) in self.terms() {
            if p.distance_squared(term.center()) > cutoff {
                continue;
            }
            evaluated += 1;
            extra += term.extra_cost();
            let s = term.sample(p);
            sample.value += s.value;
            sample.gradient += s.gradient;
            sample.hessian = sample.hessian + s.hessian;
        }
        *terms += self.cost(evaluated) + extra;
        sample
    }

    /// Whether obstacle `index`'s term is taken into an evaluation at `p` (its truncation radius
    /// reaches `p`); `false` for an index past the obstacles.
    pub(crate) fn obstacle_reaches(&self, index: usize, p: DVec2) -> bool {
        match (self.obstacles.get(index), self.cutoffs_sq.get(index)) {
            (Some(term), Some(cutoff)) => p.distance_squared(term.gaussian.center) <= *cutoff,
            _ => false,
        }
    }

    /// [`Field::sample_counting`] with obstacle `index`'s Gaussian measuring the distance to
    /// `core` instead of to its own shape (a polygon's edge, as a [`Shape::Wall`], for the
    /// smooth side of a crease of its distance), counting the two more evaluations of that
    /// term. An index past the obstacles gives the field as it is.
    pub(crate) fn sample_with_core_counting(
        &self,
        p: DVec2,
        index: usize,
        core: &Shape,
        terms: &mut usize,
    ) -> FieldSample {
        let mut sample = self.sample_counting(p, terms);
        // Exactly when the sum took the obstacle in, so that taking it out again is exact.
        if let Some(term) = self.obstacles.get(index)
            && self.obstacle_reaches(index, p)
        {
            let own = term.sample(p);
            let replaced = ObstacleTerm {
                gaussian: term.gaussian,
                shape: core.clone(),
                radius: term.radius,
                reach_sq: term.reach_sq,
            }
            .sample(p);
            *terms += 2 + term.extra_cost();
            sample.value += replaced.value - own.value;
            sample.gradient += replaced.gradient - own.gradient;
            sample.hessian = sample.hessian + replaced.hessian + own.hessian.scaled(-1.0);
        }
        sample
    }

    /// The cost of one evaluation that computed `evaluated` Gaussians, before the extra cost of
    /// polygons ([`ObstacleTerm::extra_cost`]) (see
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
        let obstacles: Vec<ObstacleTerm> = self
            .obstacles
            .iter()
            .filter(|o| {
                o.shape.distance_to_box_at_least(window.min, window.max)
                    <= Self::influence_radius(&o.gaussian, floor)
            })
            .cloned()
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
        let (obstacles_len, attractors_len) = (obstacles.len(), attractors.len());
        Some((
            Self::with_cutoffs(Self {
                goal: self.goal,
                sigma: self.sigma,
                obstacles,
                attractors,
                zero_threshold: self.zero_threshold,
                cutoffs_sq: Vec::new(),
                motions: vec![None; obstacles_len],
                attachments: vec![None; attractors_len],
            }),
            index,
        ))
    }

    /// A scale for curvatures: σ plus Σ|amplitude|·γ over the Gaussians. Used for tolerances.
    pub fn curvature_scale(&self) -> f64 {
        self.sigma
            + self
                .obstacles
                .iter()
                .map(|o| &o.gaussian)
                .chain(&self.attractors)
                .map(|g| g.amplitude.abs() * g.gamma)
                .sum::<f64>()
    }
}

/// One term of the sum, for evaluation.
#[derive(Clone, Copy)]
enum Term<'a> {
    Obstacle(&'a ObstacleTerm),
    Attractor(&'a Gaussian),
}

impl Term<'_> {
    /// The centre its truncation radius is measured from.
    #[inline]
    fn center(self) -> DVec2 {
        match self {
            Self::Obstacle(o) => o.gaussian.center,
            Self::Attractor(g) => g.center,
        }
    }

    #[inline]
    fn extra_cost(self) -> usize {
        match self {
            Self::Obstacle(o) => o.extra_cost(),
            Self::Attractor(_) => 0,
        }
    }

    #[inline]
    fn value(self, p: DVec2) -> f64 {
        match self {
            Self::Obstacle(o) => o.value(p),
            Self::Attractor(g) => g.value(p),
        }
    }

    #[inline]
    fn gradient(self, p: DVec2) -> DVec2 {
        match self {
            Self::Obstacle(o) => o.gradient(p),
            Self::Attractor(g) => g.gradient(p),
        }
    }

    #[inline]
    fn sample(self, p: DVec2) -> FieldSample {
        match self {
            Self::Obstacle(o) => o.sample(p),
            Self::Attractor(g) => g.sample(p),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene_with_two_of_each() -> Scene {
        let mut scene = Scene::paper_default();
        scene.obstacles.push(crate::Obstacle {
            shape: Shape::Disc(DVec2::new(1.8, 0.4)),
            radius: 0.1,
            beta: 0.7,
            gamma: 40.0,
            motion: None,
        });
        scene.attractors.push(crate::Attractor {
            position: DVec2::new(1.9, 0.9),
            gamma: 9.0,
            alpha: Some(0.2),
            alpha_ratio: None,
            attached_to: None,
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
