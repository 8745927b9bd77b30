//! Critical points of the full field: the shallow pair above α̃, and Poincaré–Hopf on random scenes.

use apf_core::analysis::{CriticalKind, SearchOptions, find_critical_points};
use apf_core::{Attractor, DVec2, Field, Goal, Obstacle, Region, Scene};

fn attractor_only(ratio: f64) -> Scene {
    Scene::from_json(&format!(
        r#"{{"goal": {{"position": [2.5, 0.0]}},
            "attractors": [{{"position": [0.64, -0.46], "alpha_ratio": {ratio}}}],
            "robot": {{"start": [0.0, 0.05]}}}}"#
    ))
    .expect("valid")
}

fn search(scene: &Scene) -> apf_core::analysis::CriticalPoints {
    let field = Field::new(scene).expect("valid");
    find_critical_points(&field, scene.default_region(), SearchOptions::default())
}

#[test]
fn the_shallow_pair_just_above_the_bound_is_found() {
    for with_obstacle in [false, true] {
        let mut scene = attractor_only(1.05);
        if with_obstacle {
            scene = {
                let mut s = Scene::paper_default();
                s.attractors[0].alpha_ratio = Some(1.05);
                s
            };
        }
        let found = search(&scene);
        assert_eq!(
            found.spurious_minima, 1,
            "obstacle {with_obstacle}: {:?}",
            found.points
        );
        assert_eq!(found.index_sum(), 1);
        let minimum = found
            .spurious()
            .next()
            .expect("one spurious minimum")
            .position;
        let saddle = found
            .points
            .iter()
            .filter(|p| p.kind == CriticalKind::Saddle)
            .map(|p| p.position)
            .min_by(|a, b| a.distance(minimum).total_cmp(&b.distance(minimum)))
            .expect("the saddle of the pair");
        let gap = minimum.distance(saddle);
        assert!(gap > 0.05 && gap < 0.25, "the pair is {gap} m apart");
        // Both lie between the goal and the attractor, near the x' axis.
        let goal = scene.goal.position;
        let attractor = scene.attractors[0].position;
        for p in [minimum, saddle] {
            assert!(p.distance(attractor) < 0.4 && p.distance(goal) < attractor.distance(goal));
        }
    }
}

#[test]
fn just_below_the_bound_there_is_no_spurious_minimum() {
    for ratio in [0.5, 0.9, 0.99] {
        let found = search(&attractor_only(ratio));
        assert_eq!(
            found.spurious_minima, 0,
            "ratio {ratio}: {:?}",
            found.points
        );
        assert_eq!(found.points.len(), 1);
    }
}

/// A small deterministic generator (64-bit LCG), so the random scenes are the same on every run.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

fn random_scene(rng: &mut Lcg) -> Scene {
    let point = |rng: &mut Lcg| DVec2::new(rng.range(-1.5, 1.5), rng.range(-1.5, 1.5));
    let obstacles = (0..1 + (rng.next() * 3.0) as usize)
        .map(|_| Obstacle {
            shape: apf_core::Shape::Disc(point(rng)),
            radius: 0.1,
            beta: rng.range(0.2, 2.0),
            gamma: rng.range(5.0, 80.0),
            motion: None,
        })
        .collect();
    let attractors = (0..(rng.next() * 3.0) as usize)
        .map(|_| Attractor {
            position: point(rng),
            gamma: rng.range(5.0, 40.0),
            alpha: Some(rng.range(0.05, 1.0)),
            alpha_ratio: None,
            attached_to: None,
        })
        .collect();
    let mut scene = Scene {
        goal: Goal {
            position: point(rng),
            sigma: rng.range(0.2, 2.0),
        },
        obstacles,
        attractors,
        ..Scene::paper_default()
    };
    scene.robot.start = point(rng);
    // Every feature sits well inside the region, so every critical point does too.
    scene.region = Some(Region {
        min: DVec2::splat(-3.5),
        max: DVec2::splat(3.5),
    });
    scene
}

#[test]
fn poincare_hopf_holds_on_random_scenes() {
    let mut rng = Lcg(0x5eed_2026);
    let mut totals = [0usize; 4];
    for case in 0..120 {
        let scene = random_scene(&mut rng);
        let found = search(&scene);
        assert_eq!(
            found.count(CriticalKind::Degenerate),
            0,
            "case {case}: {:?}",
            found.points
        );
        assert_eq!(
            found.index_sum(),
            1,
            "case {case}: {}\n{:?}",
            scene.to_json(),
            found.points
        );
        let field = Field::new(&scene).expect("valid");
        for p in &found.points {
            let tolerance = 1e-9 * field.curvature_scale() * 7.0;
            assert!(
                field.gradient(p.position).length() < tolerance,
                "case {case}: not stationary"
            );
        }
        // Sorted by kind, then x, then y; no duplicates.
        assert!(
            found
                .points
                .windows(2)
                .all(|w| (w[0].kind, w[0].position.x) <= (w[1].kind, w[1].position.x))
        );
        for (i, a) in found.points.iter().enumerate() {
            for b in &found.points[i + 1..] {
                assert!(
                    a.position.distance(b.position) > 1e-5,
                    "case {case}: duplicate"
                );
            }
        }
        for p in &found.points {
            totals[p.kind as usize] += 1;
        }
    }
    // The random scenes exercise every kind of point.
    assert!(
        totals[0] > 120 && totals[1] > 50 && totals[2] > 50,
        "{totals:?}"
    );
}

/// A point run on `scene` ends stuck within 3 cm of `minimum`.
fn assert_the_robot_stops_near(scene: &Scene, minimum: DVec2) {
    let sim = apf_tests::run(scene, apf_core::sim::Model::Point);
    assert_eq!(sim.outcome, apf_core::sim::Outcome::Stuck);
    assert!(
        sim.final_position.distance(minimum) < 0.03,
        "{:?}",
        sim.final_position
    );
}

/// The L-shaped polygon preset without its attractor: the goal pulls the robot into the
/// polygon's concave corner, onto the crease where its two edges there are equally near.
fn l_shape_without_attractor() -> Scene {
    let mut scene = apf_tests::preset("polygon-l-shape");
    scene.attractors.clear();
    scene
}

#[test]
fn the_minimum_on_a_concave_corner_s_crease_is_found_and_is_one() {
    let scene = l_shape_without_attractor();
    let field = Field::new(&scene).expect("valid");
    let found = search(&scene);
    // Counted, it makes Poincaré–Hopf hold, which failed while the search missed it.
    assert!(found.trustworthy(), "{:?}", found.points);
    let on_crease: Vec<_> = found.points.iter().filter(|p| p.crease.is_some()).collect();
    assert_eq!(on_crease.len(), 1, "{on_crease:?}");
    let point = on_crease[0];
    assert_eq!(point.kind, CriticalKind::Minimum);
    assert_eq!(point.eigenvalues, None);
    assert_eq!(found.spurious_minima, 1);
    assert_ne!(found.global_minimum, Some(point.position));
    // Independently: U_t is lower there than anywhere on small circles around it, and ∇U_t
    // does not vanish nearby (a kink, not a smooth minimum).
    for radius in [1e-2, 1e-3, 1e-4] {
        for k in 0..72 {
            let angle = f64::from(k) * std::f64::consts::TAU / 72.0;
            let q = point.position + radius * DVec2::from_angle(angle);
            assert!(
                field.value(q) > point.potential,
                "r {radius}, angle {angle}"
            );
        }
        let slope = field
            .gradient(point.position + DVec2::splat(radius))
            .length();
        assert!(slope > 0.1, "r {radius}: |∇U| {slope}");
    }
    // And the robot stops there.
    assert_the_robot_stops_near(&scene, point.position);
}

#[test]
fn an_attractor_that_first_removes_the_corner_s_minimum_has_its_onset_where_it_makes_its_own() {
    let scene = apf_tests::preset("polygon-l-shape");
    let report = apf_core::analysis::analyze(&scene, Default::default()).expect("valid");
    let onset = report.attractors[0].numeric_alpha_onset.expect("an onset");
    let spurious = |alpha: f64| {
        let mut scene = scene.clone();
        scene.attractors[0].alpha_ratio = None;
        scene.attractors[0].alpha = Some(alpha);
        search(&scene).spurious_minima
    };
    // At α = 0 the corner traps (above); a weak attractor keeps a minimum near it, a stronger one
    // pulls the robot out of the corner, and just past the onset it makes its own.
    assert_eq!(spurious(0.1 * onset), 1);
    assert_eq!(spurious(0.99 * onset), 0);
    assert_eq!(spurious(1.01 * onset), 1);
}

#[test]
fn the_minimum_where_a_u_notch_s_creases_meet_is_found() {
    // A U-shaped polygon open towards the start, the goal behind it: the robot is pulled into
    // the notch, to where its two corners' bisectors meet the midline, three edges equally near.
    let scene = Scene::from_json(
        r#"{"goal": {"position": [3, 0], "sigma": 0.5},
            "obstacles": [{"polygon": [[1.0, -0.9], [2.2, -0.9], [2.2, 0.9], [1.0, 0.9],
                                       [1.0, 0.3], [1.8, 0.3], [1.8, -0.3], [1.0, -0.3]],
                           "radius": 0.05, "gamma": 60}],
            "robot": {"start": [0, 0]}}"#,
    )
    .expect("valid");
    let field = Field::new(&scene).expect("valid");
    let found = search(&scene);
    assert!(found.trustworthy(), "{:?}", found.points);
    let meeting: Vec<_> = found
        .points
        .iter()
        .filter(|p| p.crease.as_ref().is_some_and(|c| c.edges.len() == 3))
        .collect();
    assert_eq!(meeting.len(), 1, "{:?}", found.points);
    let point = meeting[0];
    assert_eq!(point.kind, CriticalKind::Minimum);
    assert_eq!(
        point.crease.as_ref().map(|c| c.edges.clone()),
        Some(vec![4, 5, 6])
    );
    // By symmetry on the midline; 0.3 m from the notch's two side edges and its end.
    assert!(
        point.position.distance(DVec2::new(1.5, 0.0)) < 1e-9,
        "{:?}",
        point.position
    );
    for radius in [1e-2, 1e-3, 1e-4] {
        for k in 0..72 {
            let q = point.position + radius * DVec2::from_angle(f64::from(k) * 5f64.to_radians());
            assert!(field.value(q) > point.potential, "r {radius}, k {k}");
        }
    }
    assert_the_robot_stops_near(&scene, point.position);
}

#[test]
fn the_steepest_obstacle_allowed_leaves_one_minimum_at_the_goal() {
    // γ_o = 10⁸, the most validation takes: the solve's tolerance scales with that curvature,
    // and the goal's gentle bowl gave three "minima" millimetres apart until they were polished.
    let scene = Scene::from_json(
        r#"{"goal": {"position": [3, 0], "sigma": 0.5},
            "obstacles": [{"polygon": [[0.9, 0.15], [1.4, 0.15], [1.4, -0.8], [1.6, -0.8],
                                       [1.6, 0.35], [0.9, 0.35]], "gamma": 1e8}],
            "robot": {"start": [0, 0]}}"#,
    )
    .expect("valid");
    let found = search(&scene);
    let minima: Vec<_> = found
        .points
        .iter()
        .filter(|p| p.kind == CriticalKind::Minimum)
        .collect();
    assert_eq!(minima.len(), 1, "{minima:?}");
    assert!(minima[0].position.distance(DVec2::new(3.0, 0.0)) < 1e-9);
    assert_eq!(found.spurious_minima, 0);
}
