//! Edits of a scene, as an interactive editor makes them: move an element, set an attractor's
//! intensity, add and remove elements. Each returns the edited scene, checked; the scene given is
//! never changed.
//!
//! One rule lives here and nowhere else: an attractor given as `alpha_ratio` needs α̃, which
//! stops existing when condition (18) fails (the attractor too near the goal). An edit that
//! takes α̃ away switches such an attractor to an absolute `alpha` equal to the intensity it had
//! before the edit, so that dragging, typing and the slider never make the scene invalid and
//! never change α_a behind the user's back. A new attractor has no intensity before; it gets
//! its ratio times the reference α ([`crate::bounds::reference_alpha`]).

use glam::DVec2;

use crate::bounds::{self, SaddleBound};
use crate::scene::{Attractor, Obstacle, Scene, SceneError};
use crate::shape::Shape;

/// A movable element of a scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Element {
    /// The robot's start x_s.
    Start,
    /// The goal x_d.
    Goal,
    /// `obstacles[i]`, moved whole by its anchor ([`crate::Shape::anchor`]).
    Obstacle(usize),
    /// `attractors[i]`.
    Attractor(usize),
    /// Point `k` of `obstacles[i]`'s core: a wall's end or a polygon's vertex.
    ObstaclePoint(usize, usize),
}

/// Why an edit was refused; the scene is unchanged.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EditError {
    /// The element does not exist.
    #[error("{0}: no such element in the scene")]
    NoSuchElement(String),
    /// α/α̃ cannot be held where α̃ does not exist.
    #[error("{0}: α̃ does not exist here (condition 18 fails), so α/α̃ cannot be held; α_a is held")]
    NoBound(String),
    /// Vertices can only be added to a polygon.
    #[error("{0}: not a polygon, so it has no vertices to add")]
    NotAPolygon(String),
    /// A polygon keeps at least three vertices.
    #[error("{0}: a polygon keeps at least 3 vertices")]
    TooFewVertices(String),
    /// The edited scene is invalid.
    #[error(transparent)]
    Scene(#[from] SceneError),
}

/// What an attractor keeps when it or the goal moves: its absolute depth α_a (`alpha` in the
/// scene file), or its ratio α/α̃ to the bound (`alpha_ratio`), in which case α_a follows α̃.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlphaHold {
    /// α_a stays; α/α̃ changes with α̃.
    Alpha,
    /// α/α̃ stays; α_a changes with α̃.
    Ratio,
}

impl AlphaHold {
    /// What attractor `attractor` holds in its scene file.
    pub fn of(attractor: &Attractor) -> Self {
        if attractor.alpha_ratio.is_some() {
            Self::Ratio
        } else {
            Self::Alpha
        }
    }
}

impl Element {
    /// The element's name in the scene schema, e.g. `obstacles[1]`.
    pub fn field_name(self) -> String {
        match self {
            Self::Start => "robot.start".to_owned(),
            Self::Goal => "goal.position".to_owned(),
            Self::Obstacle(i) => format!("obstacles[{i}]"),
            Self::Attractor(i) => format!("attractors[{i}]"),
            Self::ObstaclePoint(i, k) => format!("obstacles[{i}] point {k}"),
        }
    }

    /// Where the element is in `scene`; `None` if it does not exist.
    pub fn position(self, scene: &Scene) -> Option<DVec2> {
        match self {
            Self::Start => Some(scene.robot.start),
            Self::Goal => Some(scene.goal.position),
            Self::Obstacle(i) => scene.obstacles.get(i).map(Obstacle::position),
            Self::Attractor(i) => scene.attractors.get(i).map(|a| a.position),
            Self::ObstaclePoint(i, k) => scene
                .obstacles
                .get(i)
                .filter(|o| !o.shape.is_disc())
                .and_then(|o| o.shape.points().get(k).copied()),
        }
    }
}

/// `edited` made from `before` by an edit, with the `alpha_ratio` rule of this module applied
/// and checked. Attractors are matched by index, so an edit must not reorder them (removing the
/// last ones is fine).
pub fn settle(before: &Scene, mut edited: Scene) -> Result<Scene, SceneError> {
    let previous = before.resolved_alphas().unwrap_or_default();
    let goal = edited.goal.position;
    let sigma = edited.goal.sigma;
    for (i, attractor) in edited.attractors.iter_mut().enumerate() {
        let Some(ratio) = attractor.alpha_ratio else {
            continue;
        };
        let x_prime = attractor.position.distance(goal);
        if SaddleBound::new(sigma, x_prime, attractor.gamma).is_some() {
            continue;
        }
        let alpha = previous
            .get(i)
            .copied()
            .unwrap_or_else(|| ratio * bounds::reference_alpha(sigma, x_prime, None));
        attractor.alpha_ratio = None;
        attractor.alpha = Some(alpha);
    }
    edited.validate()?;
    Ok(edited)
}

/// The scene with `element` moved to `to`.
pub fn moved(scene: &Scene, element: Element, to: DVec2) -> Result<Scene, EditError> {
    let mut edited = scene.clone();
    let missing = || EditError::NoSuchElement(element.field_name());
    let slot = match element {
        Element::Start => Some(&mut edited.robot.start),
        Element::Goal => Some(&mut edited.goal.position),
        Element::Obstacle(i) => {
            let obstacle = edited.obstacles.get_mut(i).ok_or_else(missing)?;
            let shift = to - obstacle.position();
            obstacle.shape = obstacle.shape.translated(shift);
            if let Shape::Disc(center) = &mut obstacle.shape {
                // Exactly `to`, not the rounding of a translation.
                *center = to;
            }
            // The attractors attached to it keep their place on it.
            for attractor in &mut edited.attractors {
                if attractor.attached_to == Some(i) {
                    attractor.position = to_nanometre(attractor.position + shift);
                }
            }
            None
        }
        Element::Attractor(i) => edited.attractors.get_mut(i).map(|a| &mut a.position),
        Element::ObstaclePoint(i, k) => edited
            .obstacles
            .get_mut(i)
            .filter(|o| !o.shape.is_disc())
            .and_then(|o| o.shape.points_mut().get_mut(k)),
    };
    match (element, slot) {
        (Element::Obstacle(_), _) => {}
        (_, Some(slot)) => *slot = to,
        (_, None) => return Err(missing()),
    }
    Ok(settle(scene, edited)?)
}

/// The scene with the start heading pointing from the start towards `towards` (unchanged when
/// the two coincide).
pub fn heading_towards(scene: &Scene, towards: DVec2) -> Result<Scene, EditError> {
    let mut edited = scene.clone();
    let d = towards - scene.robot.start;
    if d.length_squared() > 0.0 {
        edited.robot.heading = Some(d.y.atan2(d.x));
    }
    Ok(settle(scene, edited)?)
}

/// The scene with attractor `index` at intensity `alpha`, kept in the form the scene gives it:
/// `alpha_ratio` when α̃ exists and the attractor is given that way, else an absolute `alpha`.
pub fn with_alpha(scene: &Scene, index: usize, alpha: f64) -> Result<Scene, EditError> {
    let mut edited = scene.clone();
    let goal = scene.goal.position;
    let sigma = scene.goal.sigma;
    let attractor = edited
        .attractors
        .get_mut(index)
        .ok_or_else(|| EditError::NoSuchElement(Element::Attractor(index).field_name()))?;
    let x_prime = attractor.position.distance(goal);
    let bound = SaddleBound::new(sigma, x_prime, attractor.gamma);
    match (attractor.alpha_ratio, bound) {
        (Some(_), Some(bound)) => attractor.alpha_ratio = Some(alpha / bound.alpha_tilde),
        _ => {
            attractor.alpha = Some(alpha);
            attractor.alpha_ratio = None;
        }
    }
    Ok(settle(scene, edited)?)
}

/// The scene with attractor `index` at intensity `ratio` α̃ (eq. 20), kept in the form the
/// scene gives it: `alpha_ratio` itself, exactly, when the attractor is given that way, else
/// the absolute α it makes. Needs α̃ to exist.
pub fn with_alpha_ratio(scene: &Scene, index: usize, ratio: f64) -> Result<Scene, EditError> {
    let name = || Element::Attractor(index).field_name();
    let mut edited = scene.clone();
    let attractor = edited
        .attractors
        .get_mut(index)
        .ok_or_else(|| EditError::NoSuchElement(name()))?;
    let x_prime = attractor.position.distance(scene.goal.position);
    let bound = SaddleBound::new(scene.goal.sigma, x_prime, attractor.gamma)
        .ok_or_else(|| EditError::NoBound(name()))?;
    if attractor.alpha_ratio.is_some() {
        attractor.alpha_ratio = Some(ratio);
    } else {
        attractor.alpha = Some(ratio * bound.alpha_tilde);
    }
    Ok(settle(scene, edited)?)
}

/// The scene with attractor `index` holding `hold`, at the intensity it has now: the same U_t,
/// only what later moves keep changes. Holding α/α̃ needs α̃ to exist.
pub fn holding(scene: &Scene, index: usize, hold: AlphaHold) -> Result<Scene, EditError> {
    let name = || Element::Attractor(index).field_name();
    let alpha = *scene
        .resolved_alphas()?
        .get(index)
        .ok_or_else(|| EditError::NoSuchElement(name()))?;
    let mut edited = scene.clone();
    let attractor = &mut edited.attractors[index];
    match hold {
        AlphaHold::Alpha => {
            attractor.alpha = Some(alpha);
            attractor.alpha_ratio = None;
        }
        AlphaHold::Ratio => {
            let x_prime = attractor.position.distance(scene.goal.position);
            let bound = SaddleBound::new(scene.goal.sigma, x_prime, attractor.gamma)
                .ok_or_else(|| EditError::NoBound(name()))?;
            attractor.alpha = None;
            attractor.alpha_ratio = Some(alpha / bound.alpha_tilde);
        }
    }
    Ok(settle(scene, edited)?)
}

/// The kinds of obstacle an editor adds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObstacleKind {
    /// A disc: a copy of the last disc in the scene, or the paper's.
    Disc,
    /// A wall 1 m long, upright, [`crate::scene::DEFAULT_WALL_HALF_THICKNESS`] thick each side,
    /// with the β and γ of [`NEW_SHAPE_BETA`] and [`NEW_SHAPE_GAMMA`].
    Wall,
    /// A square 0.4 m a side, with no margin and the same β and γ; drag its vertices to shape
    /// it, add vertices with [`insert_vertex`].
    Polygon,
}

impl ObstacleKind {
    /// How far from its centre a new obstacle of this kind added to `scene` reaches, with a
    /// margin of 0.1 m: what [`free_spot`] keeps clear. A disc is a copy of the scene's last
    /// disc (see [`add_obstacle`]), so it reaches that disc's radius.
    pub fn reach(self, scene: &Scene) -> f64 {
        let margin = 0.1;
        match self {
            Self::Disc => {
                let radius = scene
                    .obstacles
                    .iter()
                    .rev()
                    .find(|o| o.shape.is_disc())
                    .map_or(crate::paper::OBSTACLE_RADIUS, |o| o.radius);
                radius + margin
            }
            // Half its 1 m length.
            Self::Wall => 0.5 + margin,
            // Half the diagonal of its 0.4 m square.
            Self::Polygon => 0.2 * std::f64::consts::SQRT_2 + margin,
        }
    }
}

/// The point nearest `near` where an element reaching `reach` metres about it touches no
/// obstacle's body, nor the goal or the start: where the toolbar adds an obstacle, so that a
/// new wall does not land across the obstacle at the view's centre. Candidates lie on rings of
/// `reach` / 2 about `near`, twelve rings out; `near` itself when none is free (or `reach` is
/// not a positive finite number).
pub fn free_spot(scene: &Scene, near: DVec2, reach: f64) -> DVec2 {
    if !(reach.is_finite() && reach > 0.0) {
        return near;
    }
    let free = |p: DVec2| {
        scene
            .obstacles
            .iter()
            .all(|o| o.shape.distance(p) - o.radius >= reach)
            && p.distance(scene.goal.position) >= reach
            && p.distance(scene.robot.start) >= reach
    };
    let step = 0.5 * reach;
    std::iter::once(near)
        .chain((1..=12).flat_map(|ring| {
            // Six more candidates a ring, starting straight below, in a fixed order.
            let count = 6 * ring;
            (0..count).map(move |k| {
                let angle =
                    -std::f64::consts::FRAC_PI_2 + std::f64::consts::TAU * k as f64 / count as f64;
                near + f64::from(ring) * step * DVec2::new(angle.cos(), angle.sin())
            })
        }))
        .find(|p| free(*p))
        .unwrap_or(near)
}

/// β_o of a new wall or polygon.
pub const NEW_SHAPE_BETA: f64 = 1.0;
/// γ_o of a new wall or polygon, in 1/m²: the active region reaches about 0.5 m.
pub const NEW_SHAPE_GAMMA: f64 = 60.0;

/// The scene with an obstacle of `kind` added, centred at `at`.
pub fn add_obstacle(scene: &Scene, at: DVec2, kind: ObstacleKind) -> Result<Scene, EditError> {
    let mut edited = scene.clone();
    let shaped = |shape: Shape, radius: f64| Obstacle {
        shape,
        radius,
        beta: NEW_SHAPE_BETA,
        gamma: NEW_SHAPE_GAMMA,
        motion: None,
    };
    let obstacle = match kind {
        ObstacleKind::Disc => Obstacle {
            shape: Shape::Disc(at),
            ..scene
                .obstacles
                .iter()
                .rev()
                .find(|o| o.shape.is_disc())
                .cloned()
                .unwrap_or_else(|| Obstacle::disc(at))
        },
        ObstacleKind::Wall => shaped(
            Shape::Wall([
                to_nanometre(at - DVec2::new(0.0, 0.5)),
                to_nanometre(at + DVec2::new(0.0, 0.5)),
            ]),
            crate::scene::DEFAULT_WALL_HALF_THICKNESS,
        ),
        ObstacleKind::Polygon => shaped(
            Shape::Polygon(
                [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                    .iter()
                    .map(|&(x, y)| to_nanometre(at + 0.2 * DVec2::new(x, y)))
                    .collect(),
            ),
            0.0,
        ),
    };
    edited.obstacles.push(obstacle);
    Ok(settle(scene, edited)?)
}

/// `p` rounded to the nanometre, so that a new shape's corners around a point of the millimetre
/// are written as such (−0.6, not −0.6000000000000001, for −0.4 − 0.2).
fn to_nanometre(p: DVec2) -> DVec2 {
    (p * 1e9).round() / 1e9
}

/// The scene with a vertex added to polygon `obstacle` at `at`, in the edge nearest `at` (so a
/// vertex added on an edge splits it). Refused when the obstacle is not a polygon, when it has
/// [`crate::shape::MAX_POLYGON_VERTICES`] already, or when the polygon would cross itself.
pub fn insert_vertex(scene: &Scene, obstacle: usize, at: DVec2) -> Result<Scene, EditError> {
    let mut edited = scene.clone();
    let element = Element::Obstacle(obstacle);
    let Some(Shape::Polygon(vertices)) = edited.obstacles.get_mut(obstacle).map(|o| &mut o.shape)
    else {
        return Err(EditError::NotAPolygon(element.field_name()));
    };
    let n = vertices.len();
    let nearest = (0..n)
        .min_by(|&a, &b| {
            let d = |k: usize| {
                crate::shape::point_segment_distance(at, vertices[k], vertices[(k + 1) % n])
            };
            d(a).total_cmp(&d(b))
        })
        .unwrap_or(0);
    vertices.insert(nearest + 1, at);
    Ok(settle(scene, edited)?)
}

/// The scene with the paper's attractor added at `at` (its `alpha_ratio`, or an absolute α by
/// the rule of this module where α̃ does not exist).
pub fn add_attractor(scene: &Scene, at: DVec2) -> Result<Scene, EditError> {
    let mut edited = scene.clone();
    let mut attractor: Attractor = Scene::paper_default().attractors[0].clone();
    attractor.position = at;
    edited.attractors.push(attractor);
    Ok(settle(scene, edited)?)
}

/// The scene without `element`: an obstacle (an attractor attached to it is let go, where the
/// scene places it), an attractor, or a polygon's vertex (while the polygon keeps at least 3);
/// the start and the goal cannot be removed.
pub fn removed(scene: &Scene, element: Element) -> Result<Scene, EditError> {
    let mut edited = scene.clone();
    let missing = || EditError::NoSuchElement(element.field_name());
    match element {
        Element::Obstacle(i) if i < edited.obstacles.len() => {
            edited.obstacles.remove(i);
            // An attractor that rode on obstacle i stays where the scene places it, still; those
            // on later obstacles follow their obstacle's new index.
            for attractor in &mut edited.attractors {
                attractor.attached_to = match attractor.attached_to {
                    Some(k) if k == i => None,
                    Some(k) if k > i => Some(k - 1),
                    other => other,
                };
            }
        }
        Element::Attractor(i) if i < edited.attractors.len() => {
            edited.attractors.remove(i);
        }
        Element::ObstaclePoint(i, k) => match edited.obstacles.get_mut(i).map(|o| &mut o.shape) {
            Some(Shape::Polygon(vertices)) if k < vertices.len() => {
                if vertices.len() <= 3 {
                    return Err(EditError::TooFewVertices(element.field_name()));
                }
                vertices.remove(k);
            }
            _ => return Err(missing()),
        },
        _ => return Err(missing()),
    }
    // Removing attractor i shifts the later ones: settle them against the same shift.
    let mut before = scene.clone();
    if let Element::Attractor(i) = element {
        before.attractors.remove(i);
    }
    Ok(settle(&before, edited)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn alphas(scene: &Scene) -> Vec<f64> {
        scene.resolved_alphas().expect("valid")
    }

    #[test]
    fn holding_alpha_or_the_ratio_keeps_the_field_and_changes_what_a_move_keeps() {
        let scene = Scene::paper_default();
        let alpha = alphas(&scene)[0];
        let absolute = holding(&scene, 0, AlphaHold::Alpha).expect("valid");
        assert_eq!(AlphaHold::of(&absolute.attractors[0]), AlphaHold::Alpha);
        assert_eq!(alphas(&absolute)[0], alpha, "the same field");
        let to = DVec2::new(0.6, -0.5);
        let kept = moved(&absolute, Element::Attractor(0), to).expect("valid");
        assert_eq!(alphas(&kept)[0], alpha, "α_a held through a move");
        let ratio = moved(&scene, Element::Attractor(0), to).expect("valid");
        assert_ne!(alphas(&ratio)[0], alpha, "α/α̃ held: α_a follows α̃");
        let back = holding(&absolute, 0, AlphaHold::Ratio).expect("valid");
        assert_eq!(AlphaHold::of(&back.attractors[0]), AlphaHold::Ratio);
        let ratio_back = back.attractors[0].alpha_ratio.expect("a ratio");
        assert!((ratio_back - 0.8).abs() < 1e-12, "{ratio_back}");
        assert!((alphas(&back)[0] - alpha).abs() < 1e-15);
        // Next to the goal α̃ does not exist: the ratio cannot be held, and the scene is kept.
        let near = moved(&absolute, Element::Attractor(0), DVec2::new(2.4, 0.0)).expect("valid");
        let error = holding(&near, 0, AlphaHold::Ratio).expect_err("no α̃");
        assert_eq!(error, EditError::NoBound("attractors[0]".to_owned()));
        assert!(holding(&scene, 5, AlphaHold::Alpha).is_err());
    }

    #[test]
    fn a_new_shape_has_round_corners_and_a_moved_obstacle_takes_its_attractors_along() {
        let scene = Scene::paper_default();
        let square =
            add_obstacle(&scene, DVec2::new(-0.4, 0.123), ObstacleKind::Polygon).expect("valid");
        let corners = square.obstacles[1].shape.points();
        assert_eq!(corners[0], DVec2::new(-0.6, -0.077), "{corners:?}");
        let mut attached = scene.clone();
        attached.attractors[0].attached_to = Some(0);
        attached.attractors.push(Attractor {
            attached_to: None,
            ..attached.attractors[0].clone()
        });
        let offset = attached.attractors[0].position - attached.obstacles[0].position();
        let to = DVec2::new(1.5, 0.25);
        let moved = moved(&attached, Element::Obstacle(0), to).expect("valid");
        let kept = moved.attractors[0].position - to;
        assert!((kept - offset).length() < 1e-9, "{kept} vs {offset}");
        assert_eq!(
            moved.attractors[1].position,
            attached.attractors[1].position
        );
    }

    #[test]
    fn moving_a_ratio_attractor_onto_the_goal_keeps_its_alpha() {
        let scene = Scene::paper_default();
        let before = alphas(&scene)[0];
        let near = scene.goal.position + DVec2::new(0.1, 0.0);
        let edited = moved(&scene, Element::Attractor(0), near).expect("valid");
        assert_eq!(edited.attractors[0].alpha_ratio, None);
        assert_eq!(edited.attractors[0].alpha, Some(before));
        // Away again it stays absolute: the user's α_a, not a ratio of a new α̃.
        let back =
            moved(&edited, Element::Attractor(0), scene.attractors[0].position).expect("valid");
        assert_eq!(alphas(&back)[0], before);
        // A move that keeps α̃ keeps the ratio.
        let nudged = moved(&scene, Element::Attractor(0), DVec2::new(0.6, -0.5)).expect("valid");
        assert_eq!(nudged.attractors[0].alpha_ratio, Some(0.8));
    }

    #[test]
    fn removing_an_obstacle_lets_go_of_its_attractors_and_renumbers_the_others() {
        let mut scene = crate::presets::preset("crossing-obstacle")
            .expect("a preset")
            .scene()
            .expect("valid");
        assert_eq!(scene.attractors[0].attached_to, Some(0));
        // Before it, a still disc; a second attractor on the moving obstacle, now index 1.
        scene
            .obstacles
            .insert(0, Obstacle::disc(DVec2::new(-1.0, 2.0)));
        let mut second = scene.attractors[0].clone();
        second.position += DVec2::new(0.0, 0.3);
        scene.attractors.push(second);
        for attractor in &mut scene.attractors {
            attractor.attached_to = Some(1);
        }
        scene.validate().expect("valid");
        let without_disc = removed(&scene, Element::Obstacle(0)).expect("valid");
        let links =
            |scene: &Scene| -> Vec<_> { scene.attractors.iter().map(|a| a.attached_to).collect() };
        assert_eq!(links(&without_disc), [Some(0), Some(0)]);
        // A link to an obstacle before the one removed stays: a disc pushed to the end.
        let mut appended = without_disc.clone();
        appended
            .obstacles
            .push(Obstacle::disc(DVec2::new(-2.0, 2.0)));
        let without_last = removed(&appended, Element::Obstacle(1)).expect("valid");
        assert_eq!(links(&without_last), [Some(0), Some(0)]);
        let without_mover = removed(&without_disc, Element::Obstacle(0)).expect("valid");
        assert!(without_mover.obstacles.is_empty());
        for (kept, was) in without_mover.attractors.iter().zip(&scene.attractors) {
            assert_eq!(kept.attached_to, None);
            assert_eq!(kept.position, was.position);
        }
    }

    #[test]
    fn a_new_obstacle_goes_to_the_free_spot_nearest_where_it_was_asked() {
        let scene = Scene::paper_default();
        let obstacle = scene.obstacles[0].position();
        // On the obstacle: moved off it, clear of its body, and no farther than it must.
        for kind in [
            ObstacleKind::Disc,
            ObstacleKind::Wall,
            ObstacleKind::Polygon,
        ] {
            let reach = kind.reach(&scene);
            let at = free_spot(&scene, obstacle, reach);
            let clearance = scene.obstacles[0].shape.distance(at) - scene.obstacles[0].radius;
            assert!(clearance >= reach, "{kind:?} at {at:?}: {clearance}");
            assert!(
                at.distance(obstacle) <= reach + scene.obstacles[0].radius + reach,
                "{at:?}"
            );
        }
        // A free spot is kept as it is; a degenerate reach changes nothing.
        let open = DVec2::new(1.5, 1.5);
        assert_eq!(free_spot(&scene, open, 0.3), open);
        assert_eq!(free_spot(&scene, obstacle, f64::NAN), obstacle);
        // A new disc copies the last one: its reach grows with that disc's radius.
        let mut big = scene.clone();
        big.obstacles[0].radius = 0.5;
        assert!((ObstacleKind::Disc.reach(&big) - 0.6).abs() < 1e-12);
        assert!(ObstacleKind::Disc.reach(&scene) < 0.3);
    }

    #[test]
    fn the_slider_keeps_the_form_and_new_attractors_use_the_reference() {
        let scene = Scene::paper_default();
        let alpha_tilde = alphas(&scene)[0] / 0.8;
        let edited = with_alpha(&scene, 0, 0.5 * alpha_tilde).expect("valid");
        assert!((edited.attractors[0].alpha_ratio.expect("ratio") - 0.5).abs() < 1e-12);
        assert!(with_alpha(&scene, 3, 0.1).is_err());
        // A ratio set as a ratio is kept exactly; an attractor given by α gets the α it makes.
        let edited = with_alpha_ratio(&scene, 0, 1.412).expect("valid");
        assert_eq!(edited.attractors[0].alpha_ratio, Some(1.412));
        let absolute = holding(&scene, 0, AlphaHold::Alpha).expect("valid");
        let edited = with_alpha_ratio(&absolute, 0, 0.5).expect("valid");
        let alpha = edited.attractors[0].alpha.expect("absolute");
        assert!((alpha - 0.5 * alpha_tilde).abs() < 1e-12, "{alpha}");
        assert_eq!(edited.attractors[0].alpha_ratio, None);
        assert!(with_alpha_ratio(&scene, 3, 0.5).is_err());
        let near = moved(
            &absolute,
            Element::Attractor(0),
            scene.goal.position + DVec2::new(0.0, 0.05),
        )
        .expect("valid");
        assert!(matches!(
            with_alpha_ratio(&near, 0, 0.5),
            Err(EditError::NoBound(_))
        ));
        // Near the goal there is no α̃: the new attractor gets 0.8 σ x'² / 2.
        let at = scene.goal.position + DVec2::new(0.0, 0.2);
        let added = add_attractor(&scene, at).expect("valid");
        let new = &added.attractors[1];
        assert_eq!(new.alpha_ratio, None);
        let expected = 0.8 * 0.5 * scene.goal.sigma * 0.2 * 0.2;
        assert!((new.alpha.expect("alpha") - expected).abs() < 1e-12);
        // Far from it the paper's ratio stays.
        let far = add_attractor(&scene, DVec2::new(0.5, 1.0)).expect("valid");
        assert_eq!(far.attractors[1].alpha_ratio, Some(0.8));
    }

    #[test]
    fn bad_edits_name_the_element_and_change_nothing() {
        let scene = Scene::paper_default();
        let error = moved(&scene, Element::Obstacle(4), DVec2::ZERO).expect_err("missing");
        assert_eq!(
            error.to_string(),
            "obstacles[4]: no such element in the scene"
        );
        assert!(removed(&scene, Element::Start).is_err());
        let far = DVec2::new(1e9, 0.0);
        let error = moved(&scene, Element::Goal, far).expect_err("out of the world");
        assert!(error.to_string().starts_with("goal.position"), "{error}");
        assert_eq!(scene, Scene::paper_default());
        let fewer = removed(&scene, Element::Obstacle(0)).expect("valid");
        assert!(fewer.obstacles.is_empty());
        let added = add_obstacle(&fewer, DVec2::new(1.0, 1.0), ObstacleKind::Disc).expect("valid");
        assert_eq!(added.obstacles[0].gamma, scene.obstacles[0].gamma);
    }

    #[test]
    fn shapes_are_added_moved_whole_reshaped_by_their_points_and_lose_vertices_to_three() {
        let scene = Scene::paper_default();
        let at = DVec2::new(1.0, 1.0);
        let walled = add_obstacle(&scene, at, ObstacleKind::Wall).expect("valid");
        assert_eq!(walled.obstacles[1].position(), at);
        let moved_whole = moved(&walled, Element::Obstacle(1), DVec2::new(2.0, 1.0)).expect("ok");
        assert_eq!(
            moved_whole.obstacles[1].shape,
            Shape::Wall([DVec2::new(2.0, 0.5), DVec2::new(2.0, 1.5)])
        );
        let bent = moved(&walled, Element::ObstaclePoint(1, 1), DVec2::new(1.5, 1.5)).expect("ok");
        assert_eq!(bent.obstacles[1].shape.points()[1], DVec2::new(1.5, 1.5));
        // A wall cannot be made of zero length, and a disc has no points to drag.
        let error = moved(&walled, Element::ObstaclePoint(1, 1), DVec2::new(1.0, 0.5));
        assert!(matches!(error, Err(EditError::Scene(_))), "{error:?}");
        assert!(moved(&walled, Element::ObstaclePoint(0, 0), at).is_err());

        let square = add_obstacle(&scene, at, ObstacleKind::Polygon).expect("valid");
        let five = insert_vertex(&square, 1, DVec2::new(1.0, 0.75)).expect("valid");
        assert_eq!(five.obstacles[1].shape.points().len(), 5);
        // Split the bottom edge: the new vertex comes right after the first.
        assert_eq!(five.obstacles[1].shape.points()[1], DVec2::new(1.0, 0.75));
        let crossing = moved(&five, Element::ObstaclePoint(1, 1), DVec2::new(1.0, 1.5));
        assert!(crossing.is_err(), "a self-intersecting polygon is refused");
        let four = removed(&five, Element::ObstaclePoint(1, 1)).expect("valid");
        assert_eq!(four.obstacles[1], square.obstacles[1]);
        let three = removed(&four, Element::ObstaclePoint(1, 0)).expect("valid");
        assert_eq!(
            removed(&three, Element::ObstaclePoint(1, 0)),
            Err(EditError::TooFewVertices("obstacles[1] point 0".to_owned()))
        );
        assert_eq!(
            insert_vertex(&scene, 0, at),
            Err(EditError::NotAPolygon("obstacles[0]".to_owned()))
        );
    }
}
